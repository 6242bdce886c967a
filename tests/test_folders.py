"""Where the asset library and the room set are found: argument, environment, checkout, packaged copy."""

from __future__ import annotations

from pathlib import Path

import pytest

from acrg_bullet.data.episodes import EPISODES_ENV, episodes_dir
from acrg_bullet.roomspec import folders
from acrg_bullet.roomspec.catalog import ASSETS_ENV, assets_dir
from acrg_bullet.roomspec.store import SCENES_ENV, scenes_dir

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize(("find", "env", "name"),
                         [(assets_dir, ASSETS_ENV, "assets"), (scenes_dir, SCENES_ENV, "scenes"),
                          (episodes_dir, EPISODES_ENV, "episodes")])
def test_resolution_order(find, env, name, tmp_path, monkeypatch):
    monkeypatch.delenv(env, raising=False)
    assert find() == REPO / name  # a source checkout (or editable install) uses its own folder
    monkeypatch.setenv(env, str(tmp_path / "from_env"))
    assert find() == tmp_path / "from_env"
    assert find(tmp_path / "given") == tmp_path / "given"  # an explicit folder beats the environment
    monkeypatch.delenv(env)
    monkeypatch.setattr(folders, "CHECKOUT", tmp_path)  # as installed from a wheel: no pyproject.toml above
    assert find() == folders.PACKAGED / name
