"""One-off experiments: the measurements behind a design decision, kept to rerun them (docs/ cite their outputs)."""
