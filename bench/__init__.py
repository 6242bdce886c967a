"""The benchmark scripts, run from the repository root as ``python -m bench.<folder>.<name>`` (bench/README.md)."""
