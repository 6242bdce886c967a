"""Data that detects its own damage: one error type, `acrg-bench verify`, build locks, a full disk."""

from __future__ import annotations

import errno
import json
import logging
import multiprocessing as mp
import os
import shutil
import threading
import time

import h5py
import pytest

from acrg_bullet.cli import main
from acrg_bullet.data import cache as cache_mod
from acrg_bullet.data.cache import CacheError, CacheSettings, RoomCache, build_lock, build_room_cache, cache_path
from acrg_bullet.data.episodes import EpisodeFileError, load_episodes
from acrg_bullet.data.presets import get_preset
from acrg_bullet.roomspec.io import DataFileError, DiskFullError, atomic_write
from acrg_bullet.roomspec.store import load_spec

TINY = get_preset("tiny")
SETTINGS = CacheSettings.for_size(TINY.size)
REBUILD = "acrg-bench build-scenes --preset tiny --rooms Bathroom_01 --force"


@pytest.fixture()
def data(tiny_data, tmp_path):
    """A private copy of the tiny dataset's caches and episodes (``<tmp>/data/tiny/...``), to damage.

    Feature stores are left out: other tests may have written one into the shared ``tiny_data``.
    """
    shutil.copytree(tiny_data / "tiny", tmp_path / "data" / "tiny", ignore=shutil.ignore_patterns("features"))
    return tmp_path / "data"


def _refused(path, match):
    with pytest.raises(CacheError, match=match) as err:
        RoomCache(path, SETTINGS)
    e = err.value
    assert isinstance(e, DataFileError) and isinstance(e, ValueError) and e.path == path
    assert str(path) in str(e) and REBUILD in str(e)
    return e


def test_a_truncated_cache_is_named(data):
    path = cache_path(data / "tiny", "Bathroom_01")
    size = path.stat().st_size
    os.truncate(path, size // 2)
    e = _refused(path, "truncated")
    assert f"{size // 2} bytes on disk" in e.problem and isinstance(e.__cause__, OSError)


def test_not_an_hdf5_file(data):
    path = cache_path(data / "tiny", "Bathroom_01")
    path.write_bytes(b"x" * 4096)
    _refused(path, "not an HDF5 file")


def test_a_missing_dataset_or_attribute_is_named(data):
    path = cache_path(data / "tiny", "Bathroom_01")
    with h5py.File(path, "a") as f:
        del f["vis/pixels"]
    _refused(path, "missing dataset vis/pixels")
    path = cache_path(data / "tiny", "Bathroom_21")
    with h5py.File(path, "a") as f:
        del f.attrs["room"]
    with pytest.raises(CacheError, match="missing attribute room"):
        RoomCache(path)


def test_a_cache_without_table_checksums_is_refused(data):
    path = cache_path(data / "tiny", "Bathroom_22")
    with h5py.File(path, "a") as f:
        del f.attrs["table_sha256"]
    with pytest.raises(CacheError, match="missing attribute table_sha256"):
        RoomCache(path, SETTINGS)


def test_a_flipped_byte_in_a_table_fails_its_checksum(data):
    path = cache_path(data / "tiny", "Bathroom_01")
    with h5py.File(path, "r") as f:
        assert set(json.loads(f.attrs["table_sha256"])) == set(cache_mod.TABLES)
        offset = f["paths/dist"].id.get_offset()  # contiguous: the table's bytes are here
    with open(path, "r+b") as fh:
        fh.seek(offset + 5)
        b = fh.read(1)[0]
        fh.seek(offset + 5)
        fh.write(bytes([b ^ 0x01]))
    _refused(path, "checksum mismatch in paths/dist")


def test_episode_files_name_what_is_wrong(data):
    path = data / "tiny" / "episodes_val.json"
    text = path.read_text()
    hint = "acrg-bench build-scenes --preset tiny"
    for broken, match in [(text[: len(text) // 2], "truncated"), ("{not json}", "not valid JSON"),
                          (text.replace('"version": 1', '"version": 7'), "field 'version' = 7"),
                          (b"\xff\xfe\x00", "not valid UTF-8")]:
        (path.write_bytes if isinstance(broken, bytes) else path.write_text)(broken)
        with pytest.raises(EpisodeFileError, match=match) as err:
            load_episodes(path, "val")
        assert isinstance(err.value, DataFileError) and str(path) in str(err.value) and hint in str(err.value)


def test_the_cli_prints_a_damaged_file_as_an_error(data, tmp_path, capsys):
    path = cache_path(data / "tiny", "Bathroom_21")  # the val room
    os.truncate(path, path.stat().st_size // 3)
    argv = ["show-episode", "--preset", "tiny", "--split", "val", "--out", str(tmp_path / "x.png"),
            "--data-dir", str(data)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "acrg-bench show-episode: error: " in err and str(path) in err and "truncated" in err
    assert "Traceback" not in err


def _flip_frame(path, state=3):
    with h5py.File(path, "r") as f:
        chunk = f["frames/rgb"].id.get_chunk_info(state)
    with open(path, "r+b") as fh:
        fh.seek(chunk.byte_offset)
        fh.write(bytes(chunk.size))


def test_verify_finds_every_damaged_file_and_repairs_them(data, capsys):
    argv = ["verify", "--preset", "tiny", "--data-dir", str(data), "--weights-dir", str(data / "no-zoo")]  # no entries
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert out.count("ok   ") == len(TINY.rooms) + 2 and "BAD" not in out
    tiny = data / "tiny"
    os.truncate(cache_path(tiny, "Bathroom_01"), 1000)
    _flip_frame(cache_path(tiny, "Bathroom_22"), 3)
    val = json.loads((tiny / "episodes_val.json").read_text())
    val["episodes"][0]["l_opt"] += 1
    (tiny / "episodes_val.json").write_text(json.dumps(val))
    assert main(argv) == 1
    out = capsys.readouterr().out
    lines = {ln.split()[1].rstrip(":"): ln for ln in out.splitlines() if ln.startswith(("ok", "BAD"))}
    assert "truncated" in lines[str(cache_path(tiny, "Bathroom_01"))]
    b22 = lines[str(cache_path(tiny, "Bathroom_22"))]
    assert "1 damaged frame chunks: frames/rgb state 3" in b22 and "--rooms Bathroom_22 --force" in b22
    ev = lines[str(tiny / "episodes_val.json")]
    assert f"stored L_opt {val['episodes'][0]['l_opt']}, the cache's path tables give" in ev
    assert lines[str(cache_path(tiny, "Bedroom_02"))].startswith("ok")
    assert "2 with problems" not in out and "3 with problems" in out
    assert main(argv + ["--repair", "--renderer", "tiny"]) == 0
    out = capsys.readouterr().out
    assert "rebuilt caches ['Bathroom_01', 'Bathroom_22']" in out
    assert out.strip().endswith(f"0 with problems, in {tiny}")
    with RoomCache(cache_path(tiny, "Bathroom_22"), SETTINGS) as c:
        assert c.check_frames() == []


def test_verify_checks_the_spec_hash(data, scenes_copy, alter_spec, capsys):
    alter_spec(scenes_copy, "Bedroom_02")
    assert main(["verify", "--preset", "tiny", "--data-dir", str(data), "--scenes-dir", str(scenes_copy)]) == 1
    out = capsys.readouterr().out
    assert "another version of room spec Bedroom_02" in out and out.count("BAD") == 1


# --- two builds of one file -----------------------------------------------------------------------


def test_a_second_build_waits_for_the_lock_then_reuses_the_cache(tiny_data, tmp_path, caplog):
    out = tmp_path / "tiny"
    out.mkdir()
    final = cache_path(out, "Bathroom_01")
    result = {}
    spec = load_spec("Bathroom_01")
    with build_lock(final):  # "another build" holds the file
        t = threading.Thread(target=lambda: result.update(build_room_cache(spec, out, SETTINGS, renderer="tiny")))
        with caplog.at_level(logging.WARNING, logger="acrg_bullet.data.cache"):
            t.start()
            for _ in range(200):
                if "another build is writing this cache" in caplog.text:
                    break
                time.sleep(0.05)
        assert f"{final}: another build is writing this cache (it holds {final}.lock); waiting" in caplog.text
        assert t.is_alive() and not final.exists()
        shutil.copyfile(cache_path(tiny_data / "tiny", "Bathroom_01"), final)  # what the other build wrote
    t.join(60)
    with RoomCache(final, SETTINGS) as c:
        assert result["reused"] and result["states"] == c.graph.n_states


def _build(out):
    return build_room_cache(load_spec("Bathroom_05"), out, CacheSettings.for_size(32), renderer="tiny")


def test_two_processes_building_one_room_do_not_corrupt_it(tmp_path):
    with mp.get_context("spawn").Pool(2, maxtasksperchild=1) as pool:  # two processes, one build each
        results = pool.map(_build, [tmp_path, tmp_path], chunksize=1)
    assert sum(bool(r.get("reused")) for r in results) <= 1  # usually exactly one waited
    with RoomCache(cache_path(tmp_path, "Bathroom_05"), CacheSettings.for_size(32)) as c:
        assert c.check_frames() == [] and c.graph.n_states == results[0]["states"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["Bathroom_05.h5"]  # no .part, no stray .lock


# --- a full disk ----------------------------------------------------------------------------------


def _no_space(*a, **k):
    raise OSError(errno.ENOSPC, "No space left on device")


def test_atomic_write_on_a_full_disk_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "a.json"
    atomic_write(path, "old\n")
    real = os.fdopen

    class HalfWriter:
        def __init__(self, *a, **k):
            self.f = real(*a, **k)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

        def write(self, text):
            self.f.write(text[: len(text) // 2])
            _no_space()

    monkeypatch.setattr(os, "fdopen", HalfWriter)
    with pytest.raises(DiskFullError) as err:
        atomic_write(path, "new " * 1000)
    assert f"{path}: the disk is full" in str(err.value) and "the previous file is unchanged" in str(err.value)
    assert path.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["a.json"]


def test_atomic_write_gives_the_mode_of_a_plain_open_and_keeps_an_old_files(tmp_path):
    """Not mkstemp's 0600: results written for a group stay readable by it."""
    old = os.umask(0o022)
    try:
        atomic_write(tmp_path / "new.json", "{}\n")
        assert (tmp_path / "new.json").stat().st_mode & 0o777 == 0o644
        (tmp_path / "kept.json").write_text("old\n")
        (tmp_path / "kept.json").chmod(0o640)
        atomic_write(tmp_path / "kept.json", "new\n")
        assert (tmp_path / "kept.json").stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(old)


def test_a_cache_build_on_a_full_disk_keeps_the_old_cache(tiny_data, tmp_path, monkeypatch):
    out = tmp_path / "tiny"
    out.mkdir()
    final = cache_path(out, "Bathroom_01")
    shutil.copyfile(cache_path(tiny_data / "tiny", "Bathroom_01"), final)
    before = final.read_bytes()
    real, calls = cache_mod._render_block, []

    def half_then_full(*a, **k):
        calls.append(1)
        if len(calls) > 1:
            _no_space()
        real(*a, **k)

    monkeypatch.setattr(cache_mod, "_render_block", half_then_full)
    with pytest.raises(DiskFullError) as err:
        build_room_cache(load_spec("Bathroom_01"), out, SETTINGS, renderer="tiny", force=True)
    msg = str(err.value)
    assert msg.startswith(f"{final}: the disk is full") and "the previous cache is unchanged" in msg
    assert final.read_bytes() == before and final.with_suffix(".h5.part").exists()
