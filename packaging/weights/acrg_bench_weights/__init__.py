"""The acrg-bench model zoo as an installed distribution: ``ZOO`` is its folder (a copy of ``weights/``)."""

from pathlib import Path

ZOO = Path(__file__).resolve().parent / "zoo"
