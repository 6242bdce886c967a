"""Shared fixtures: the committed asset library and room set."""

from __future__ import annotations

import pytest

from acrg_bullet.catalog import load_catalog
from acrg_bullet.scenes.store import load_room_set


@pytest.fixture(scope="session")
def catalog():
    return load_catalog()


@pytest.fixture(scope="session")
def room_set():
    return load_room_set()
