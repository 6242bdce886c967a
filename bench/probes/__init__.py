"""Diagnostic probes: what a trained model, a feature store or the room set holds (correctness, not speed)."""
