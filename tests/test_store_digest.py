"""Feature store digests checked on open (issue 37): damage refused, each file hashed once per version."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from acrg_bullet.data import features as fmod
from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.features import FeatureStore, FeatureStoreError, store_folder
from acrg_bullet.task.env import ObjectNavEnv
from tests.test_features_store import REBUILD, ROOM, STORE, _content, _link_caches, _write

FILES = {"feat.npy", "detr.rows.npy", "detr.slots.npy", "detr.offsets.npy", "org.rows.npy", "org.slots.npy",
         "org.offsets.npy"}


@pytest.fixture()
def folder(tmp_path) -> Path:
    """One room of a fresh store (no cache needed)."""
    out = store_folder(tmp_path / "tiny", STORE, ROOM)
    _write(out, _content(ROOM, 50), {"cache": "c1"})
    return out


@pytest.fixture()
def hashed(monkeypatch) -> list[str]:
    """The names of the files hashed from now on."""
    names: list[str] = []
    real = fmod.file_digest
    monkeypatch.setattr(fmod, "file_digest", lambda path: names.append(path.name) or real(path))
    return names


def _flip(path: Path) -> None:
    """Flip one byte in the middle of ``path``, in place (same size)."""
    with open(path, "r+b") as f:
        f.seek(path.stat().st_size // 2)
        byte = f.read(1)[0]
        f.seek(-1, os.SEEK_CUR)
        f.write(bytes([byte ^ 0xFF]))


def _touch(path: Path) -> None:
    """Move the file's mtime a second on (file times tick coarsely: a rewrite may keep the old one)."""
    st = path.stat()
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000_000))


def test_a_flipped_byte_is_refused_at_open(folder):
    path = folder / "feat.npy"
    _flip(path)
    with pytest.raises(FeatureStoreError, match=r"checksum mismatch: SHA-256 [0-9a-f]{12}, meta.json says "
                                                r"[0-9a-f]{12} \(the stored data is damaged\)") as err:
        FeatureStore(folder)
    assert err.value.path == path and f"{ROOM}/feat.npy" in str(err.value) and REBUILD in str(err.value)
    FeatureStore(folder, verify=False).close()  # digests not read when told not to
    with pytest.raises(FeatureStoreError, match="checksum mismatch in feat.npy"):
        FeatureStore(folder, verify=True)


def test_an_unchanged_file_is_hashed_once(folder, hashed):
    FeatureStore(folder).close()
    assert sorted(hashed) == sorted(FILES)
    FeatureStore(folder, expect={"cache": "c1"}).close()
    FeatureStore(folder, verify=False).close()
    assert len(hashed) == len(FILES)
    FeatureStore(folder, verify=True).close()  # acrg-bench verify reads every file again
    assert len(hashed) == 2 * len(FILES)
    FeatureStore(folder).close()
    assert len(hashed) == 2 * len(FILES)


def test_a_changed_file_is_hashed_again(folder, hashed):
    FeatureStore(folder).close()
    hashed.clear()
    _touch(folder / "org.rows.npy")
    FeatureStore(folder).close()  # same bytes: accepted, after one read
    assert hashed == ["org.rows.npy"]
    path = folder / "detr.rows.npy"
    _flip(path)
    _touch(path)
    with pytest.raises(FeatureStoreError, match=f"{ROOM}/detr.rows.npy: checksum mismatch"):
        FeatureStore(folder)
    assert hashed == ["org.rows.npy", "detr.rows.npy"]
    with pytest.raises(FeatureStoreError, match="checksum mismatch"):  # still refused, without a new read
        FeatureStore(folder)
    assert len(hashed) == 2
    _write(folder, _content(ROOM, 50), {"cache": "c2"})  # rebuilt: new files
    hashed.clear()
    assert FeatureStore(folder, expect={"cache": "c2"}).n_states == 50
    assert sorted(hashed) == sorted(FILES)


def test_the_env_refuses_a_damaged_store(tiny_data, tmp_path):
    root = _link_caches(tiny_data, tmp_path / "data")
    folder = store_folder(root / "tiny", STORE, ROOM)
    with RoomCache(cache_path(root / "tiny", ROOM)) as c:
        _write(folder, _content(ROOM, c.graph.n_states), {"cache": c.content_stamp})
    ObjectNavEnv("tiny", "train", data_dir=root, features=STORE, rooms=[ROOM], observations=("feat",)).close()
    _flip(folder / "feat.npy")
    _touch(folder / "feat.npy")  # the open above hashed it in this process
    with pytest.raises(FeatureStoreError, match=f"{ROOM}/feat.npy: checksum mismatch.*rebuild it with `{REBUILD}`"):
        ObjectNavEnv("tiny", "train", data_dir=root, features=STORE, rooms=[ROOM], observations=("feat",))
