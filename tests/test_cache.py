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


def test_a_build_leaves_no_lock_files(tiny_data):
    """build_dataset (what build-scenes runs) takes a lock per cache; none stays beside the caches."""
    caches = sorted(p.name for p in (tiny_data / "tiny").glob("*.h5"))
    assert caches == [f"{r}.h5" for r in get_preset("tiny").rooms]
    assert sorted(tiny_data.rglob("*.lock")) == []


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


def _damaged_copy(tiny_data, tmp_path, how):
    """A copy of the tiny Bathroom_01 cache (in a folder named after its preset) with RGB chunk 3 damaged."""
    import shutil

    path = cache_path(tmp_path / "tiny", "Bathroom_01")
    path.parent.mkdir()
    shutil.copyfile(cache_path(tiny_data / "tiny", "Bathroom_01"), path)
    with h5py.File(path, "r") as f:
        chunk = f["frames/rgb"].id.get_chunk_info(3)  # one chunk per frame: chunk 3 is state 3
    assert chunk.size > 8
    with open(path, "r+b") as fh:
        if how == "flip":
            fh.seek(chunk.byte_offset + chunk.size // 2)
            b = fh.read(1)[0]
            fh.seek(chunk.byte_offset + chunk.size // 2)
            fh.write(bytes([b ^ 0x10]))
        else:
            fh.seek(chunk.byte_offset)
            fh.write(bytes(chunk.size))
    return path


def test_frames_are_zstd_with_checksums(tiny_data):
    with h5py.File(cache_path(tiny_data / "tiny", "Bathroom_01"), "r") as f:
        assert f.attrs["codec"] == "zstd-9+fletcher32"
        for name in ("frames/rgb", "frames/depth"):
            ds = f[name]
            plist = ds.id.get_create_plist()
            assert [plist.get_filter(i)[0] for i in range(plist.get_nfilters())] == [32015, h5py.h5z.FILTER_FLETCHER32]
            assert ds.fletcher32 and ds.chunks[0] == 1


@pytest.mark.parametrize("how", ["flip", "zero"])
def test_a_damaged_frame_chunk_fails_clearly(tiny_data, tmp_path, how):
    path = _damaged_copy(tiny_data, tmp_path, how)
    good = RoomCache(cache_path(tiny_data / "tiny", "Bathroom_01"))
    cache = RoomCache(path, CacheSettings.for_size(get_preset("tiny").size))
    try:
        for s in (2, 4):  # the other frames still read, unchanged
            assert np.array_equal(cache.rgb(s), good.rgb(s)) and np.array_equal(cache.depth(s), good.depth(s))
        assert np.array_equal(cache.depth(3), good.depth(3))  # only the RGB chunk was damaged
        with pytest.raises(CacheError) as err:
            cache.rgb(3)
        msg = str(err.value)
        assert str(path) in msg and "frames/rgb of room Bathroom_01, state 3, is damaged" in msg
        assert "acrg-bench build-scenes --preset tiny --rooms Bathroom_01 --force" in msg
        assert isinstance(err.value, ValueError) and isinstance(err.value.__cause__, OSError)
    finally:
        cache.close()
        good.close()


def test_a_cache_of_the_old_format_is_refused_and_rebuilt(tiny_data, tmp_path):
    import shutil

    from acrg_bullet.data.cache import cache_is_current

    path = cache_path(tmp_path, "Bathroom_01")
    shutil.copyfile(cache_path(tiny_data / "tiny", "Bathroom_01"), path)
    with h5py.File(path, "a") as f:
        f.attrs["format"] = 1  # what a gzip-4 cache without checksums says
    settings = CacheSettings.for_size(get_preset("tiny").size)
    for given in (settings, None):
        with pytest.raises(CacheError, match="cache format 1, this code reads format 2; rebuild it"):
            RoomCache(path, given)
    assert not cache_is_current(path, load_spec("Bathroom_01"), settings)
