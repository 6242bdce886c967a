"""Offline caches: contents, settings checks, atomic and resumable builds."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from acrg_bullet.data.cache import (
    BLOCK,
    CacheError,
    CacheSettings,
    RoomCache,
    build_room_cache,
    cache_path,
    dequantise_depth,
    quantise_depth,
)
from acrg_bullet.data.presets import get_preset
from acrg_bullet.roomspec.store import load_spec

SIZE = 32


class Stop(Exception):
    pass


def _arrays(path):
    with h5py.File(path, "r") as f:
        out = {}
        f.visititems(lambda k, v: out.__setitem__(k, v[()]) if isinstance(v, h5py.Dataset) else None)
        return out


def test_tiny_cache_contents(tiny_data):
    preset = get_preset("tiny")
    cache = RoomCache(cache_path(tiny_data / "tiny", "Bathroom_01"), CacheSettings.for_size(preset.size))
    n = cache.graph.n_states
    assert n > 100 and cache.rgb(0).shape == (preset.size, preset.size, 3)
    assert set(cache.categories) == {"CellPhone", "GarbageCan", "LightSwitch", "Sink"}
    assert (cache.dist >= 0).mean() > 0.95  # every category reachable from (almost) everywhere
    goal = cache.dist == 0
    assert (cache.actions[goal] == 5).all() and (cache.actions[cache.dist > 0] < 5).all()
    cache.close()


def test_settings_mismatch_is_named(tiny_data):
    path = cache_path(tiny_data / "tiny", "Bathroom_01")
    with pytest.raises(CacheError, match="size: cache 48 vs expected 64"):
        RoomCache(path, CacheSettings.for_size(64))
    with pytest.raises(CacheError, match="another version of room spec Bathroom_21"):
        RoomCache(path, CacheSettings.for_size(48), load_spec("Bathroom_21"))


def test_build_is_resumable_and_atomic(tmp_path):
    spec = load_spec("Bathroom_05")
    settings = CacheSettings.for_size(SIZE)
    done = []

    def stop_after_two_blocks(n):
        done.append(n)
        if len(done) == 2:
            raise Stop

    with pytest.raises(Stop):
        build_room_cache(spec, tmp_path / "a", settings, renderer="tiny", on_frames=stop_after_two_blocks)
    part = cache_path(tmp_path / "a", spec.name).with_suffix(".h5.part")
    assert part.exists() and not cache_path(tmp_path / "a", spec.name).exists()
    with h5py.File(part, "r") as f:
        assert f.attrs["n_done"] == 2 * BLOCK and not f.attrs["complete"]
    resumed = []
    r = build_room_cache(spec, tmp_path / "a", settings, renderer="tiny", on_frames=resumed.append)
    assert sum(resumed) == r["states"] - 2 * BLOCK and not part.exists()
    build_room_cache(spec, tmp_path / "b", settings, renderer="tiny")
    a = _arrays(cache_path(tmp_path / "a", spec.name))
    b = _arrays(cache_path(tmp_path / "b", spec.name))
    assert a.keys() == b.keys()
    for k in a:
        assert np.array_equal(a[k], b[k], equal_nan=a[k].dtype.kind == "f"), k


def test_a_partial_build_is_not_read(tmp_path):
    path = cache_path(tmp_path, "Bathroom_05")
    path.with_suffix(".h5.part").write_bytes(b"")
    with pytest.raises(CacheError, match="a partial build exists"):
        RoomCache(path)


def test_depth_quantisation_round_trip():
    d = np.array([[0.0504, 1.2345], [29.9, 70.0]], np.float32)
    q = quantise_depth(d)
    assert q.dtype == np.uint16 and q.tolist() == [[50, 1234], [29900, 65535]]
    assert np.allclose(dequantise_depth(q)[:1], [[0.050, 1.234]])


def test_dataset_reads_specs_and_catalog_from_the_given_folders(tmp_path, scenes_copy, assets_copy, catalog_roots):
    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.scenes.build import build_specs

    assert build_specs(scenes_copy, ["Bathroom_01"], assets=str(assets_copy), progress=False) == []  # up to date
    results, _ = build_dataset(get_preset("tiny"), ["Bathroom_01"], override=tmp_path / "data", renderer="tiny",
                               progress=False, scenes_dir=scenes_copy, assets_dir=assets_copy)
    assert [r["room"] for r in results] == ["Bathroom_01"]
    assert catalog_roots and set(catalog_roots) == {str(assets_copy)}
    (scenes_copy / "Bathroom_22.json").unlink()
    with pytest.raises(ValueError, match="Bathroom_22.json: no such scene spec"):
        build_dataset(get_preset("tiny"), ["Bathroom_22"], override=tmp_path / "data", scenes_dir=scenes_copy)
