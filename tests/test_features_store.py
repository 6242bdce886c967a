"""Feature stores: round trip, resume after a kill, stale stamps, damage, a full disk, the env serving them."""

from __future__ import annotations

import errno
import json
import logging
import multiprocessing as mp
import os
import shutil
import signal
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import acrg_bullet  # noqa: F401  (registers the env)
from acrg_bullet.cli import main
from acrg_bullet.data import features as fmod
from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.features import (
    FeatureSpec,
    FeatureStore,
    FeatureStoreError,
    FeatureWriter,
    list_stores,
    store_folder,
    store_is_current,
    store_stamp,
)
from acrg_bullet.data.presets import get_preset
from acrg_bullet.roomspec.io import DataFileError, DiskFullError
from acrg_bullet.task.env import ObjectNavEnv

TINY = get_preset("tiny")
ROOM = "Bathroom_01"
STORE = "oracle"
REBUILD = "acrg-bench features --preset tiny --detector oracle"
PAD = np.zeros(16, np.float32)
PAD[5] = 23  # like a DETR row's "no object" label
SPECS = [FeatureSpec("feat", "dense", "float16", (8, 4, 4)),
         FeatureSpec("detr", "rows", "float32", (16,), max_rows=12, pad=PAD),
         FeatureSpec("org", "rows", "float16", (6,), max_rows=22)]


def _content(room: str, n: int) -> dict:
    """Random arrays for every state of ``room``: the dense map, packed rows and per-category slotted rows."""
    rng = np.random.default_rng(list(room.encode()))
    feat = rng.standard_normal((n, 8, 4, 4)).astype(np.float16)
    detr, org = [], []
    for _ in range(n):
        k = int(rng.integers(0, 13))
        detr.append(rng.standard_normal((k, 16)).astype(np.float32))
        slots = np.sort(rng.choice(22, size=int(rng.integers(0, 5)), replace=False))
        org.append((rng.standard_normal((len(slots), 6)).astype(np.float16), slots))
    return {"feat": feat, "detr": detr, "org": org}


def _write(folder: Path, content: dict, stamps: dict, states=None, block: int = 200,
           finish: bool = True) -> FeatureWriter:
    n = len(content["feat"])
    w = FeatureWriter(folder, n, SPECS, stamps)
    todo = w.pending() if states is None else states
    for start in range(0, len(todo), block):
        s = todo[start:start + block]
        w.write(s, {"feat": content["feat"][s]},
                {"detr": [content["detr"][i] for i in s], "org": [content["org"][i] for i in s]})
    if finish:
        w.finish()
    return w


def _expected(content: dict, name: str, state: int) -> np.ndarray:
    if name == "feat":
        return content["feat"][state]
    if name == "detr":
        out = np.tile(PAD, (12, 1))
        out[: len(content["detr"][state])] = content["detr"][state]
        return out
    rows, slots = content["org"][state]
    out = np.zeros((22, 6), np.float16)
    out[slots] = rows
    return out


def _link_caches(tiny_data: Path, root: Path) -> Path:
    """``<root>/tiny/`` with the session's caches and episode files linked in (read-only by convention)."""
    (root / "tiny").mkdir(parents=True)
    for f in (tiny_data / "tiny").iterdir():
        if f.is_file():
            (root / "tiny" / f.name).symlink_to(f)
    return root


@pytest.fixture(scope="module")
def base(tiny_data, tmp_path_factory) -> Path:
    """Linked tiny caches, and a store ``oracle`` for every tiny room, stamped with its cache."""
    root = _link_caches(tiny_data, tmp_path_factory.mktemp("features"))
    for room in TINY.rooms:
        with RoomCache(cache_path(root / "tiny", room)) as c:
            _write(store_folder(root / "tiny", STORE, room), _content(room, c.graph.n_states),
                   {"cache": c.content_stamp, "detector": "test"})
    return root


@pytest.fixture()
def data(base, tiny_data, tmp_path) -> Path:
    """A private copy of ``base``'s store (caches still linked), to damage."""
    root = _link_caches(tiny_data, tmp_path / "data")
    shutil.copytree(base / "tiny" / "features", root / "tiny" / "features")
    return root


def _n(data: Path, room: str = ROOM) -> int:
    return FeatureStore(store_folder(data / "tiny", STORE, room)).n_states


# --- the store --------------------------------------------------------------------------------------


def test_round_trip_dense_packed_and_slotted_rows(data):
    folder = store_folder(data / "tiny", STORE, ROOM)
    store = FeatureStore(folder, verify=True)
    content = _content(ROOM, store.n_states)
    assert store.names == ("detr", "feat", "org") and store.room == ROOM and store.stamps["detector"] == "test"
    assert store.space_shape("detr") == (12, 16) and store.space_shape("org") == (22, 6)
    assert store.dtype("feat") == np.float16 and store.dtype("org") == np.float16
    for name in store.names:
        got = [store.get(name, s) for s in range(store.n_states)]
        assert all(np.array_equal(g, _expected(content, name, s)) for s, g in enumerate(got)), name
        states = np.random.default_rng(0).integers(0, store.n_states, 50)
        assert np.array_equal(store.get_batch(name, states), np.stack([got[s] for s in states])), name
    assert not store.get("feat", 3).flags.writeable  # a view of the shared map
    assert store.get("detr", 3).flags.writeable  # rows: a padded copy
    meta = json.loads((folder / "meta.json").read_text())
    assert meta["format"] == 1 and meta["complete"] is True and meta["n_states"] == store.n_states
    assert meta["arrays"]["detr"]["pad"][5] == 23 and meta["arrays"]["detr"]["max_rows"] == 12
    assert sorted(meta["sha256"]) == sorted(p.name for p in folder.glob("*.npy"))
    # the rooms' folders only: no .part, and no .lock left by the finished writers
    assert list_stores(data / "tiny") == [STORE]
    assert sorted(p.name for p in folder.parent.iterdir()) == sorted(TINY.rooms)
    with pytest.raises(IndexError):
        store.get("feat", -1)
    with pytest.raises(KeyError, match="no array 'resnet'"):
        store.get("resnet", 0)


def test_a_killed_write_resumes_to_the_same_files(tmp_path, caplog):
    n = 700
    content = _content(ROOM, n)
    one_go = store_folder(tmp_path / "a" / "tiny", STORE, ROOM)
    _write(one_go, content, {"cache": "c1"})
    folder = store_folder(tmp_path / "b" / "tiny", STORE, ROOM)

    def killed_after_three_blocks():
        _write(folder, content, {"cache": "c1"}, states=list(range(n))[::-1][:300], block=100, finish=False)
        os.kill(os.getpid(), signal.SIGKILL)  # no cleanup, no lock release: as if killed

    child = mp.get_context("fork").Process(target=killed_after_three_blocks)
    child.start()
    child.join()
    assert child.exitcode == -signal.SIGKILL
    with caplog.at_level(logging.INFO, logger="acrg_bullet.data.features"):
        w = FeatureWriter(folder, n, SPECS, {"cache": "c1"})
    assert "resuming, 300 of 700 states done" in caplog.text
    assert w.pending() == list(range(400))
    w.close()
    _write(folder, content, {"cache": "c1"}, block=150)
    assert sorted(os.listdir(folder)) == sorted(os.listdir(one_go))
    for f in os.listdir(folder):
        assert (folder / f).read_bytes() == (one_go / f).read_bytes(), f
    assert not folder.with_name(f"{ROOM}.part").exists()


def test_a_part_for_other_stamps_is_discarded(tmp_path, caplog):
    folder = store_folder(tmp_path / "tiny", STORE, ROOM)
    content = _content(ROOM, 300)
    _write(folder, content, {"cache": "c1"}, states=list(range(100)), finish=False).close()
    with caplog.at_level(logging.WARNING, logger="acrg_bullet.data.features"):
        w = FeatureWriter(folder, 300, SPECS, {"cache": "c2"})
    assert "discarding the partial write" in caplog.text and len(w.pending()) == 300
    w.close()
    _write(folder, content, {"cache": "c2"})
    assert FeatureStore(folder, expect={"cache": "c2"}).n_states == 300
    again = FeatureWriter(folder, 300, SPECS, {"cache": "c2"})  # complete and current: nothing to do
    assert again.complete and again.pending() == [] and again.finish() == folder
    assert store_is_current(folder, {"cache": "c2"}) and not store_is_current(folder, {"cache": "c1"})


def test_a_dense_only_write_resumes_and_rows_may_all_be_empty(tmp_path):
    folder = store_folder(tmp_path / "tiny", STORE, ROOM)
    specs = [FeatureSpec("depth", "dense", "float32", (3,)), FeatureSpec("none", "rows", "int8", (2,), max_rows=4,
                                                                          pad=-1)]
    values = np.arange(30, dtype=np.float32).reshape(10, 3)
    with FeatureWriter(folder, 10, specs, {"cache": "c"}) as w:
        w.write(range(5), {"depth": values[:5]}, {"none": [np.zeros((0, 2))] * 5})
    with FeatureWriter(folder, 10, specs, {"cache": "c"}) as w:
        assert w.pending() == [5, 6, 7, 8, 9]
        w.write(range(5, 10), {"depth": values[5:]}, {"none": [np.zeros((0, 2))] * 5})
        w.finish()
    store = FeatureStore(folder, verify=True)
    assert np.array_equal(store.get_batch("depth", range(10)), values)
    assert np.array_equal(store.get_batch("none", [0, 9]), np.full((2, 4, 2), -1, np.int8))


def test_stale_missing_incomplete_and_other_format_stores_are_refused(data):
    folder = store_folder(data / "tiny", STORE, ROOM)
    with pytest.raises(FeatureStoreError, match="stamp 'cache' is [0-9a-f]{12}, expected 'abc'") as err:
        FeatureStore(folder, expect={"cache": "abc"})
    e = err.value
    assert isinstance(e, DataFileError) and e.path == folder / "meta.json" and REBUILD in str(e)
    with pytest.raises(FeatureStoreError, match="stamp 'checkpoint' is missing, expected 'def'"):
        FeatureStore(folder, expect={"checkpoint": "def"})
    with pytest.raises(FeatureStoreError, match="no feature store") as err:
        FeatureStore(store_folder(data / "tiny", "noisy", ROOM))
    assert "acrg-bench features --preset tiny --detector noisy" in str(err.value)
    meta = json.loads((folder / "meta.json").read_text())
    for change, match in [({"complete": False}, "incomplete store"), ({"format": 9}, "store format 9"),
                          ({"room": "Kitchen_01"}, "written for room 'Kitchen_01'")]:
        (folder / "meta.json").write_text(json.dumps({**meta, **change}))
        with pytest.raises(FeatureStoreError, match=match):
            FeatureStore(folder)
    (folder / "meta.json").write_text("{trunc")
    with pytest.raises(FeatureStoreError, match="not a valid JSON file"):
        FeatureStore(folder)


def test_damage_is_found_by_verify_true(data):
    folder = store_folder(data / "tiny", STORE, ROOM)
    path = folder / "detr.rows.npy"
    raw = bytearray(path.read_bytes())
    raw[-7] ^= 0x01
    path.write_bytes(bytes(raw))
    FeatureStore(folder, verify=False)  # digests are not read when told not to
    with pytest.raises(FeatureStoreError, match="checksum mismatch in detr.rows.npy"):
        FeatureStore(folder, verify=True)
    os.truncate(folder / "feat.npy", 1000)
    with pytest.raises(FeatureStoreError, match="feat.npy: cannot be read as .npy"):
        FeatureStore(folder)


def test_acrg_bench_verify_reports_every_store_room(data, capsys):
    argv = ["verify", "--preset", "tiny", "--data-dir", str(data), "--weights-dir", str(data / "no-zoo")]  # no entries
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert out.count("ok   ") == 2 * len(TINY.rooms) + 2 and "BAD" not in out
    tiny = data / "tiny"
    path = store_folder(tiny, STORE, "Bedroom_02") / "feat.npy"
    raw = bytearray(path.read_bytes())
    raw[-3] ^= 0x10
    path.write_bytes(bytes(raw))
    other = store_folder(tiny, STORE, "Bathroom_22") / "meta.json"
    meta = json.loads(other.read_text())
    other.write_text(json.dumps({**meta, "stamps": {**meta["stamps"], "cache": "0" * 64}}))
    assert main(argv) == 1
    out = capsys.readouterr().out
    lines = {ln.split()[1].rstrip(":"): ln for ln in out.splitlines() if ln.startswith(("ok", "BAD"))}
    bad = lines[str(path.parent)]
    assert bad.startswith("BAD") and "checksum mismatch in feat.npy" in bad and REBUILD in bad
    assert "made from another version of the room cache" in lines[str(other.parent)]
    assert lines[str(store_folder(tiny, STORE, ROOM))].startswith("ok") and "2 with problems" in out


def test_writer_checks_its_input_and_takes_a_lock(tmp_path):
    folder = store_folder(tmp_path / "tiny", STORE, ROOM)
    w = FeatureWriter(folder, 10, SPECS, {"cache": "c"})
    feat = np.zeros((2, 8, 4, 4))
    ok_rows = {"detr": [np.zeros((1, 16))] * 2, "org": [(np.zeros((1, 6)), [3])] * 2}
    for dense, rows, match in [({}, ok_rows, "needs dense arrays"),
                               ({"feat": feat[:1]}, ok_rows, "shape"),
                               ({"feat": feat}, {**ok_rows, "org": [(np.zeros((2, 6)), [3, 3])] * 2}, "distinct"),
                               ({"feat": feat}, {**ok_rows, "org": [(np.zeros((1, 6)), [22])] * 2}, "0..21"),
                               ({"feat": feat}, {**ok_rows, "detr": [np.zeros((13, 16))] * 2}, "0..11")]:
        with pytest.raises(ValueError, match=match):
            w.write([0, 1], dense, rows)
    with pytest.raises(ValueError, match="distinct indices"):
        w.write([0, 10], {"feat": feat}, ok_rows)
    with pytest.raises(FeatureStoreError, match="another writer holds"):
        FeatureWriter(folder, 10, SPECS, {"cache": "c"})
    with pytest.raises(ValueError, match="10 of 10 states not written"):
        w.finish()
    w.close()
    with pytest.raises(ValueError, match="pad of shape"):
        FeatureSpec("x", "rows", "float32", (4,), max_rows=2, pad=[1, 2])
    with pytest.raises(ValueError, match="array name"):
        FeatureSpec("x.rows", "dense", "float32", (4,))


def test_a_full_disk_keeps_the_previous_store(tmp_path, monkeypatch):
    folder = store_folder(tmp_path / "tiny", STORE, ROOM)
    content = _content(ROOM, 100)
    _write(folder, content, {"cache": "v1"})

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(fmod, "_save_npy", full)
    with pytest.raises(DiskFullError, match="the previous store is unchanged") as err:
        _write(folder, content, {"cache": "v2"})
    assert err.value.path == folder
    assert FeatureStore(folder, expect={"cache": "v1"}, verify=True).n_states == 100


def test_a_finish_killed_between_its_renames_is_completed(tmp_path, monkeypatch):
    folder = store_folder(tmp_path / "tiny", STORE, ROOM)
    content = _content(ROOM, 50)
    _write(folder, content, {"cache": "v1"})
    real, calls = os.rename, []

    def dies_after_the_first(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise SystemExit("killed")
        real(src, dst)

    monkeypatch.setattr(fmod.os, "rename", dies_after_the_first)
    with pytest.raises(SystemExit):
        _write(folder, content, {"cache": "v2"})
    monkeypatch.setattr(fmod.os, "rename", real)
    assert not folder.exists() and folder.with_name(f"{ROOM}.old").exists()
    w = FeatureWriter(folder, 50, SPECS, {"cache": "v2"})
    assert w.complete and FeatureStore(folder, expect={"cache": "v2"}, verify=True)
    assert not folder.with_name(f"{ROOM}.old").exists()


# --- the env ----------------------------------------------------------------------------------------

ENV_ID = "acrg_bullet/ObjectNav-v0"
OBS = ("target", "feat", "detr", "org", "detections")


@pytest.mark.parametrize("split", ["train", "val"])
def test_env_serves_the_store_and_the_checker_is_clean(base, split):
    env = gym.make(ENV_ID, preset="tiny", split=split, data_dir=base, features=STORE, observations=OBS).unwrapped
    space = env.observation_space
    assert space["feat"].shape == (8, 4, 4) and space["feat"].dtype == np.float16
    assert space["detr"].shape == (12, 16) and space["org"].shape == (22, 6)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env)
    obs, info = env.reset(seed=3)
    for a in np.random.default_rng(0).integers(0, 5, 30):
        content = _content(info["room"], env.room_cache.graph.n_states)
        for name in ("feat", "detr", "org"):
            assert np.array_equal(obs[name], _expected(content, name, env.state_index)), name
        assert space.contains(obs)
        obs, _, term, trunc, info = env.step(int(a))
        if term or trunc:
            obs, info = env.reset()
    env.close()


def test_two_envs_with_one_seed_see_the_same_features(base):
    a, b = (ObjectNavEnv("tiny", "train", data_dir=base, features=STORE, observations=OBS) for _ in range(2))
    oa, ob = a.reset(seed=11)[0], b.reset(seed=11)[0]
    for act in np.random.default_rng(5).integers(0, 5, 60):
        assert oa.keys() == ob.keys() and all(np.array_equal(oa[k], ob[k]) for k in oa)
        ra, rb = a.step(int(act)), b.step(int(act))
        oa, ob = ra[0], rb[0]
        if ra[2] or ra[3]:
            oa, ob = a.reset()[0], b.reset()[0]


def test_env_refuses_unknown_names_and_stale_stores(data):
    with pytest.raises(ValueError, match=r"observations \['feat'\].*features=NAME.*\['oracle'\]"):
        ObjectNavEnv("tiny", "train", data_dir=data, observations=("feat",))
    with pytest.raises(ValueError, match=r"observations \['resnet'\].*'detections'.*\['detr', 'feat', 'org'\]"):
        ObjectNavEnv("tiny", "train", data_dir=data, features=STORE, observations=("resnet",))
    meta_path = store_folder(data / "tiny", STORE, "Bedroom_02") / "meta.json"
    meta = json.loads(meta_path.read_text())
    meta_path.write_text(json.dumps({**meta, "stamps": {**meta["stamps"], "cache": "f" * 64}}))
    with pytest.raises(FeatureStoreError, match=f"Bedroom_02/meta.json: stamp 'cache' is ffffffffffff, expected "
                                                f"[0-9a-f]{{12}}; rebuild it with `{REBUILD}`"):
        ObjectNavEnv("tiny", "train", data_dir=data, features=STORE, observations=("feat",))
    folder = store_folder(data / "tiny", STORE, ROOM)
    with RoomCache(cache_path(data / "tiny", ROOM)) as c:
        _write(folder, _content(ROOM, 20), {"cache": c.content_stamp})
    with pytest.raises(FeatureStoreError, match=r"20 states, but the room cache .*Bathroom_01.h5 has \d+"):
        ObjectNavEnv("tiny", "train", data_dir=data, features=STORE, rooms=[ROOM])


def test_get_is_microseconds(base):
    """A loose bound (a shared machine): per-state reads must not loop over rows in Python."""
    import time

    store = FeatureStore(store_folder(base / "tiny", STORE, ROOM))
    for name in store.names:
        get, n = store.getter(name), store.n_states
        t0 = time.perf_counter()
        for s in range(2000):
            get(s % n)
        assert (time.perf_counter() - t0) / 2000 < 100e-6, name


def test_store_stamp_names_what_the_rooms_were_made_from(tmp_path):
    root = tmp_path / "tiny"
    assert store_stamp(root, STORE) == ""  # no room yet
    content = _content(ROOM, 20)
    _write(store_folder(root, STORE, ROOM), content, {"cache": "c1", "checkpoint": "w1"})
    first = store_stamp(root, STORE)
    _write(store_folder(root, STORE, "Kitchen_01"), _content("Kitchen_01", 20), {"cache": "k1", "checkpoint": "w1"},
           finish=False).close()  # an unfinished room (.part) does not count
    assert store_stamp(root, STORE) == first and len(first) == 64
    _write(store_folder(root, STORE, ROOM), content, {"cache": "c1", "checkpoint": "w2"})  # other weights
    assert store_stamp(root, STORE) != first
