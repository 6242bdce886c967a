"""acrg-bench: an open 3D benchmark for object-goal visual navigation (simulator side)."""
