"""Shared fixtures: the committed asset library and room set."""

from __future__ import annotations

from pathlib import Path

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


@pytest.fixture()
def scenes_copy(tmp_path):
    """A private copy of the committed room set (specs and manifest), to break or regenerate."""
    import shutil

    from acrg_bullet.roomspec.store import scenes_dir

    return Path(shutil.copytree(scenes_dir(), tmp_path / "scenes"))


@pytest.fixture(scope="session")
def assets_copy(tmp_path_factory):
    """A private copy of the committed asset library, read-only by convention."""
    import shutil

    from acrg_bullet.roomspec.catalog import assets_dir

    return Path(shutil.copytree(assets_dir(), tmp_path_factory.mktemp("lib") / "assets"))


@pytest.fixture(scope="session")
def alter_spec():
    """A function that regenerates a room of a room set as a valid spec with another hash."""
    return _alter_spec


def _alter_spec(root: Path, room: str) -> None:
    """Regenerate ``room`` in the room set ``root`` as a valid spec with another content hash.

    The walls get another material, and the manifest entry is rewritten to match, so the spec
    loads cleanly: only the hash stored in the room's cache tells it apart from the original.
    """
    from dataclasses import replace

    from acrg_bullet.roomspec.materials import MATERIALS
    from acrg_bullet.roomspec.store import load_spec, read_manifest, save_spec, write_manifest

    spec = load_spec(room, root)
    other = next(m for m in sorted(MATERIALS) if m != spec.materials["wall"])
    manifest = read_manifest(root)
    manifest["rooms"][room] = save_spec(replace(spec, materials={**spec.materials, "wall": other}), root)
    write_manifest(root, manifest["rooms"], manifest["generator_version"], manifest["library_version"])


@pytest.fixture()
def catalog_roots(monkeypatch) -> list[str]:
    """Every folder the asset catalog is read from during the test (cached reads included)."""
    from acrg_bullet.roomspec import catalog

    roots: list[str] = []
    real = catalog._load
    monkeypatch.setattr(catalog, "_load", lambda root: roots.append(root) or real(root))
    return roots


@pytest.fixture(scope="session")
def tiny_store(tiny_data):
    """``tiny_data`` with a synthetic ``oracle`` feature store (the training and evaluation tests share it)."""
    import torch

    from agents.perception.synthetic import write_synthetic_store

    torch.set_num_threads(1)
    write_synthetic_store(tiny_data)
    return tiny_data


@pytest.fixture(scope="session")
def perception_run(tiny_data, tmp_path_factory):
    """SARPN trained for a few steps on tiny (``tests/runs.py``): (data, run folder, metrics)."""
    import torch

    from agents.perception.pretrain import pretrain
    from tests.runs import pretrain_args

    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("perception") / "sarpn"
    result = pretrain(pretrain_args(tiny_data, out), progress=False)
    return tiny_data, out, result


# `make test` runs two pytest-xdist workers with --dist loadfile, which hands out whole files in collection order:
# the files that take a minute or more (each builds feature stores over a tiny room) go first, so that none of them
# starts last and leaves one worker running alone. The rest keep their order (a stable sort).
HEAVY_FILES = ("test_zoo.py", "test_pretrain.py", "test_train.py", "test_detr.py")


def pytest_collection_modifyitems(session, config, items) -> None:
    rank = {name: i for i, name in enumerate(HEAVY_FILES)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))
