"""Evaluation and comparison: fixed episodes -> records (``run``), then tables and figures (issue 11)."""
