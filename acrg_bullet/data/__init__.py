"""Stored data: presets, per-room offline caches, episode files, a preset's dataset."""
