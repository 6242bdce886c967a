"""Shared fixtures: the committed asset library and room set."""

from __future__ import annotations

import pytest

from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.store import load_room_set


@pytest.fixture(scope="session")
def catalog():
    return load_catalog()


@pytest.fixture(scope="session")
def room_set():
    return load_room_set()


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory):
    """The ``tiny`` preset's caches and episode files, built once per test session (TinyRenderer)."""
    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import get_preset

    root = tmp_path_factory.mktemp("data")
    results, episodes = build_dataset(get_preset("tiny"), override=root, renderer="tiny", progress=False)
    assert episodes == {"val": 6, "test": 6}
    return root
