"""Feature stores: named per-state arrays of one room, written once, memory-mapped by every reader.

A store is one folder per room, ``<data>/<preset>/features/<store>/<Room>/`` (:func:`store_folder`);
the store is named after what produced it (e.g. ``oracle``, the detector). It knows nothing of
models: it holds arrays, each one of two kinds (:class:`FeatureSpec`):

* ``dense``: one value of a fixed shape per state, ``<name>.npy`` ``[n_states, *shape]``
  (e.g. a ResNet map, float16 ``[512, 7, 7]``);
* ``rows``: a variable number of rows per state, padded on read to ``max_rows`` rows with the
  ``pad`` row. Only real rows are stored: ``<name>.rows.npy`` ``[total_rows, *shape]``,
  ``<name>.slots.npy`` int16 ``[total_rows]`` (each row's position in the padded output) and
  ``<name>.offsets.npy`` int64 ``[n_states + 1]``; state ``i`` owns rows ``offsets[i]:offsets[i+1]``.
  Slots ``0..k-1`` pack the rows (DETR-style detections), one slot per category gives per-category
  rows (ORG-style).

``meta.json`` holds the format, the room, ``n_states``, ``complete``, the ``stamps`` (what the content
was made from, e.g. the room cache's :attr:`~acrg_bullet.data.cache.RoomCache.content_stamp`, a
checkpoint's hash, the detector's settings: content, never the storage layout), one entry per
array and the SHA-256 of every ``.npy`` file. :class:`FeatureStore` refuses a missing, incomplete or
other-format store, stamps other than the expected ones and a file whose SHA-256 is not the one in
``meta.json``, with a :class:`FeatureStoreError` naming the file and what differs. A file is hashed
once per process and version (:func:`verified_digest` remembers its digest by path, inode, size,
mtime and ctime), so reopening a store (another env in the same process) reads nothing again;
``verify=True`` (what ``acrg-bench verify`` does) hashes every file again, ``verify=False`` not at all.
Arrays are opened with ``np.load(mmap_mode="r")``, so the processes of a vector env share one copy in
the page cache.

:class:`FeatureWriter` writes ``<Room>.part/`` block by block and resumes a killed job from the
blocks done; :meth:`FeatureWriter.finish` checksums the files, writes ``meta.json`` and swaps the
folder in for the previous store. A full disk raises
:class:`~acrg_bullet.roomspec.io.DiskFullError` and keeps the previous store.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
import shutil
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from acrg_bullet.data.locks import LockFile
from acrg_bullet.roomspec.io import DataFileError, DiskFullError, atomic_write, disk_full, is_disk_full

FORMAT = 1
KINDS = ("dense", "rows")
FEATURES_DIR = "features"
META = "meta.json"
PROGRESS = "progress.json"  # in a .part folder: what it was started for (the meta without digests)
DONE = "done.npy"  # in a .part folder: int32 [n_states], the block holding each state, -1 if none yet
MAX_SLOTS = np.iinfo(np.int16).max + 1  # slots are stored as int16
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*\Z")  # no dots: array names become file names

log = logging.getLogger(__name__)


class FeatureStoreError(DataFileError):
    """A feature store that is missing, incomplete, damaged, of another format or made from other inputs.

    ``FeatureStoreError(path, problem)`` names the command that rebuilds the store of ``path``
    (a room folder or a file in one); pass ``remedy`` to say something else.
    """

    def __init__(self, path: str | os.PathLike, problem: str, remedy: str | None = None):
        super().__init__(path, problem, rebuild_hint(Path(path)) if remedy is None else remedy)


def rebuild_hint(path: Path) -> str:
    """The command that rebuilds the store holding ``path`` (``<preset>/features/<store>/<Room>[/file]``)."""
    folder = path.parent if path.suffix in (".json", ".npy", ".npz") else path
    preset, store = folder.parent.parent.parent.name, folder.parent.name
    return f"rebuild it with `acrg-bench features --preset {preset} --detector {store}`"


def features_root(preset_root: str | os.PathLike, store: str) -> Path:
    """``<preset_root>/features/<store>``: the folder of one store, one subfolder per room."""
    if not _NAME.match(store):
        raise ValueError(f"feature store name {store!r}; expected letters, digits, '_' and '-'")
    return Path(preset_root) / FEATURES_DIR / store


def store_folder(preset_root: str | os.PathLike, store: str, room: str) -> Path:
    """``<preset_root>/features/<store>/<room>``: where one room's arrays of a store live."""
    return features_root(preset_root, store) / room


def list_stores(preset_root: str | os.PathLike) -> list[str]:
    """The names of the feature stores under ``<preset_root>/features/``, sorted."""
    root = Path(preset_root) / FEATURES_DIR
    return sorted(d.name for d in root.iterdir() if d.is_dir() and _NAME.match(d.name)) if root.is_dir() else []


@dataclass(frozen=True)
class FeatureSpec:
    """One named per-state array of a store.

    Attributes:
        name: the array's name (letters, digits, ``_``, ``-``), also its observation name in the env.
        kind: ``dense`` (one value per state) or ``rows`` (up to ``max_rows`` rows per state).
        dtype: a numeric numpy dtype name, e.g. ``float16``.
        shape: per state (dense) or per row (rows).
        max_rows: rows only: the number of rows a state is padded to on read (at most 32768).
        pad: rows only: the padding row, ``None`` (zeros), a scalar or an array of ``shape``; kept
            as a nested list of ``dtype`` values.
    """

    name: str
    kind: str
    dtype: str
    shape: tuple[int, ...]
    max_rows: int | None = None
    pad: Any = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not _NAME.match(self.name):
            raise ValueError(f"array name {self.name!r}; expected letters, digits, '_' and '-'")
        if self.kind not in KINDS:
            raise ValueError(f"array {self.name}: kind {self.kind!r}; expected one of {KINDS}")
        dt = np.dtype(self.dtype)
        if dt.kind not in "iuf":
            raise ValueError(f"array {self.name}: dtype {dt}; expected an integer or floating-point type")
        shape = tuple(int(s) for s in self.shape)
        if any(s < 1 for s in shape):
            raise ValueError(f"array {self.name}: shape {shape}; every size must be at least 1")
        object.__setattr__(self, "dtype", dt.name)
        object.__setattr__(self, "shape", shape)
        if self.kind == "dense":
            if self.max_rows is not None or self.pad is not None:
                raise ValueError(f"array {self.name}: max_rows and pad are for rows arrays only")
            return
        if not isinstance(self.max_rows, int | np.integer) or not 1 <= self.max_rows <= MAX_SLOTS:
            raise ValueError(f"array {self.name}: max_rows {self.max_rows!r}; expected an int in 1..{MAX_SLOTS}")
        pad = np.zeros(shape, dt) if self.pad is None else np.asarray(self.pad)
        try:
            pad = np.broadcast_to(pad, shape).astype(dt)
        except ValueError:
            raise ValueError(f"array {self.name}: pad of shape {pad.shape}; expected a row of shape {shape}") from None
        if dt.kind == "f" and not np.isfinite(pad).all():
            raise ValueError(f"array {self.name}: pad holds inf or NaN")
        object.__setattr__(self, "max_rows", int(self.max_rows))
        object.__setattr__(self, "pad", _nested_tuple(pad.tolist()))  # hashable, like the rest of the spec

    @property
    def padded_shape(self) -> tuple[int, ...]:
        """The shape of one state's value as read: ``shape`` (dense) or ``(max_rows, *shape)`` (rows)."""
        return self.shape if self.kind == "dense" else (self.max_rows, *self.shape)

    @property
    def files(self) -> tuple[str, ...]:
        """The ``.npy`` files of this array in a store folder."""
        if self.kind == "dense":
            return (f"{self.name}.npy",)
        return tuple(f"{self.name}.{part}.npy" for part in ("rows", "slots", "offsets"))

    def to_json(self) -> dict:
        out: dict[str, Any] = {"kind": self.kind, "dtype": self.dtype, "shape": list(self.shape)}
        if self.kind == "rows":
            out.update(max_rows=self.max_rows, pad=np.asarray(self.pad).tolist())
        return out

    @classmethod
    def from_json(cls, name: str, entry: Mapping[str, Any]) -> FeatureSpec:
        return cls(name, entry["kind"], entry["dtype"], tuple(entry["shape"]), entry.get("max_rows"),
                   entry.get("pad"))


def _nested_tuple(value: Any) -> Any:
    return tuple(_nested_tuple(v) for v in value) if isinstance(value, list) else value


def _header(room: str, n_states: int, specs: Mapping[str, FeatureSpec], stamps: Mapping[str, str]) -> dict:
    """What a store is, digests aside: compared to resume a partial write or to skip a complete one."""
    return {"format": FORMAT, "room": room, "n_states": n_states, "stamps": dict(sorted(stamps.items())),
            "arrays": {n: s.to_json() for n, s in specs.items()}}


def _same_header(meta: Mapping[str, Any] | None, header: Mapping[str, Any]) -> bool:
    return meta is not None and all(meta.get(k) == v for k, v in header.items())


def _is_complete(meta: Mapping[str, Any] | None) -> bool:
    return meta is not None and meta.get("complete") is True


def _read_json(path: Path) -> dict | None:
    """A JSON object from ``path``, or ``None`` if it is missing or not one."""
    try:
        out = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return out if isinstance(out, dict) else None


def store_stamp(preset_root: str | os.PathLike, store: str) -> str:
    """One digest of what a store's rooms were made from (their ``stamps``: checkpoint, detector, caches).

    Two stores with the same stamp hold features of the same weights, detector and caches; ``""`` when
    the store has no room yet.
    """
    root = features_root(preset_root, store)
    rooms = sorted(d for d in root.iterdir() if d.is_dir() and not d.name.endswith(".part")) if root.is_dir() else []
    stamps = {d.name: (_read_json(d / META) or {}).get("stamps") for d in rooms}
    if not stamps:
        return ""
    return hashlib.sha256(json.dumps(stamps, sort_keys=True).encode()).hexdigest()


def file_digest(path: Path) -> str:
    """SHA-256 of a file's bytes (hex), read in chunks."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


_DIGESTS: dict[Path, tuple[tuple[int, ...], str]] = {}  # resolved path -> (its version, its SHA-256)


def _version(path: Path) -> tuple[int, ...]:
    """What changes when a file is rewritten, replaced or touched: inode, size, mtime and ctime."""
    st = path.stat()
    return st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns


def verified_digest(path: Path, force: bool = False) -> str:
    """:func:`file_digest`, remembered for this process until the file changes (``force``: hash it again).

    Raises:
        OSError: the file is missing or cannot be read.
    """
    key = path.resolve()
    version = _version(key)
    seen = _DIGESTS.get(key)
    if seen is not None and seen[0] == version and not force:
        return seen[1]
    digest = file_digest(key)
    if _version(key) == version:  # not remembered if the file changed while it was read
        _DIGESTS[key] = (version, digest)
    else:
        _DIGESTS.pop(key, None)
    return digest


def _save_npy(path: Path, arrays: Mapping[str, np.ndarray] | np.ndarray) -> None:
    """Write one array (``.npy``) or several (``.npz``) atomically: a temp file, fsync, rename."""
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "wb") as f:
            if isinstance(arrays, np.ndarray):
                np.save(f, arrays)
            else:
                np.savez(f, **arrays)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _preallocated_memmap(path: Path, dtype: str, shape: tuple[int, ...]) -> np.memmap:
    """A zero-filled ``.npy`` memory map whose blocks are allocated now.

    A write into a sparse map on a full disk kills the process with SIGBUS; allocating first
    turns a full disk into an ``OSError`` here, which the writer reports as a full disk.
    """
    np.lib.format.open_memmap(path, "w+", dtype, shape).flush()
    fd = os.open(path, os.O_RDWR)
    try:
        os.posix_fallocate(fd, 0, os.fstat(fd).st_size)
    except OSError as err:
        if is_disk_full(err):
            raise
    finally:
        os.close(fd)
    return np.load(path, mmap_mode="r+")


def _finite(spec: FeatureSpec, values: np.ndarray) -> np.ndarray:
    """``values``, refused if they hold inf or NaN (after the cast: a float32 too large for float16 is inf).

    Readers declare the dtype's finite range as the observation bounds, so every value must be in it.
    """
    if values.dtype.kind == "f" and not np.isfinite(values).all():
        raise ValueError(f"array {spec.name}: inf or NaN values (or values outside the {spec.dtype} range)")
    return values


class FeatureWriter:
    """Writes one room's store block by block into ``<Room>.part/``; resumable; :meth:`finish` publishes it.

    Each :meth:`write` persists its block before returning (dense arrays into preallocated memory
    maps, the block's rows into one ``.npz``, then the ``done.npy`` map of which block holds each
    state), so a killed job loses at most the block in flight: a new writer with the same
    arguments reopens the part and :meth:`pending` lists the states still to write. A part started
    for other stamps, specs or state count is discarded (logged) and restarted. A complete store
    with the same stamps and specs needs nothing (:attr:`complete`; ``force`` rewrites it). The
    writer holds an exclusive lock on ``<Room>.lock`` until :meth:`finish` or :meth:`close`, which
    remove it (:class:`~acrg_bullet.data.locks.LockFile`); a second writer of the same room is
    refused. Use it as a context manager to release the lock whatever happens.

    Args:
        folder: the store's room folder, ``store_folder(preset_root, store, room)``.
        n_states: the room's state count (the room cache's graph).
        specs: the arrays, each written for every state.
        stamps: what the content was made from (``str -> str``), e.g. ``{"cache": cache.content_stamp}``.
        force: rewrite even a complete, current store (and discard any partial write).

    Raises:
        FeatureStoreError: another writer holds the room.
        DiskFullError: the disk filled up; the previous store is kept, the part resumes when rerun.
    """

    def __init__(self, folder: str | os.PathLike, n_states: int, specs: Sequence[FeatureSpec],
                 stamps: Mapping[str, str], force: bool = False):
        self._lockfile: LockFile | None = None  # first: close() (and __del__) need it whatever fails below
        self._maps: dict[str, np.memmap] = {}
        self.folder = Path(folder)
        self.part = self.folder.with_name(self.folder.name + ".part")
        names = [s.name for s in specs]
        if len(set(names)) != len(names):
            raise ValueError(f"array names {names} repeat a name")
        if not all(isinstance(k, str) and isinstance(v, str) for k, v in stamps.items()):
            raise ValueError(f"stamps {dict(stamps)!r}; expected str -> str")
        if int(n_states) < 0:
            raise ValueError(f"n_states {n_states}; expected >= 0")
        self.n_states = int(n_states)
        self.specs = {s.name: s for s in specs}
        self._header = _header(self.folder.name, self.n_states, self.specs, stamps)
        self._done = np.zeros(0, np.int32)
        self._next_block = 0
        self.complete = False
        try:
            self._lock()
            self._recover()
            final = _read_json(self.folder / META)
            if not force and _is_complete(final) and _same_header(final, self._header):
                self.complete = True  # nothing to do
                self.close()
                return
            self._open_part(force)
        except OSError as err:
            self.close()
            if is_disk_full(err):
                raise self._disk_full(err) from err
            raise
        except BaseException:
            self.close()
            raise

    # --- state of the .part folder ------------------------------------------------------------
    def _lock(self) -> None:
        self.folder.parent.mkdir(parents=True, exist_ok=True)
        lock = LockFile(self.folder.with_name(self.folder.name + ".lock"))
        if not lock.acquire(wait=False):
            raise FeatureStoreError(self.folder, f"another writer holds {lock.path}",
                                    "wait for it to finish (the kernel drops the lock when it exits)")
        self._lockfile = lock

    def _recover(self) -> None:
        """Finish or undo a :meth:`finish` killed between its two renames (``<Room>.old`` left behind)."""
        old = self.folder.with_name(self.folder.name + ".old")
        if _is_complete(_read_json(self.part / META)):
            log.warning("%s: completing an interrupted write (a finished %s)", self.folder, self.part.name)
            self._swap()
        elif old.exists() and not self.folder.exists():
            log.warning("%s: restoring the previous store from %s (a write was interrupted)", self.folder, old.name)
            os.rename(old, self.folder)
        shutil.rmtree(old, ignore_errors=True)

    def _open_part(self, force: bool) -> None:
        if self.part.exists():
            if not force and self._resume():
                return
            log.warning("%s: discarding the partial write %s (%s)", self.folder, self.part.name,
                        "forced" if force else "started for other stamps, arrays or state count, or unreadable")
            self._release_maps()
            shutil.rmtree(self.part)
        self.part.mkdir()
        for s in self._dense_specs():
            self._maps[s.name] = _preallocated_memmap(self.part / s.files[0], s.dtype, (self.n_states, *s.shape))
        self._done = np.full(self.n_states, -1, np.int32)
        _save_npy(self.part / DONE, self._done)
        atomic_write(self.part / PROGRESS, json.dumps(self._header, sort_keys=True))  # last: the part is set up

    def _resume(self) -> bool:
        """Reopen a part started for the same header; False if it is for something else or unreadable."""
        if not _same_header(_read_json(self.part / PROGRESS), self._header):
            return False
        try:
            done = np.load(self.part / DONE)
            for s in self._dense_specs():
                mm = np.load(self.part / s.files[0], mmap_mode="r+")
                self._maps[s.name] = mm
                if mm.shape != (self.n_states, *s.shape) or mm.dtype != np.dtype(s.dtype):
                    return False
        except (OSError, ValueError):
            return False
        if done.shape != (self.n_states,) or done.dtype != np.int32:
            return False
        blocks = self._block_ids()
        if self._rows_specs() and not set(np.unique(done[done >= 0]).tolist()) <= set(blocks):
            return False  # a block file the map names is gone
        self._next_block = max([*blocks, *done.tolist()], default=-1) + 1
        for b in set(blocks) - set(done.tolist()):  # a block killed before done.npy named it
            self._block_path(b).unlink()
        self._done = done
        log.info("%s: resuming, %d of %d states done", self.folder, int((done >= 0).sum()), self.n_states)
        return True

    def _block_ids(self) -> list[int]:
        return sorted(int(p.stem.removeprefix("block-")) for p in self.part.glob("block-*.npz"))

    def _block_path(self, block: int) -> Path:
        return self.part / f"block-{block:06d}.npz"

    def _dense_specs(self) -> list[FeatureSpec]:
        return [s for s in self.specs.values() if s.kind == "dense"]

    def _rows_specs(self) -> list[FeatureSpec]:
        return [s for s in self.specs.values() if s.kind == "rows"]

    def _disk_full(self, err: OSError) -> Exception:
        kept = "the previous store is unchanged" if self.folder.exists() else "no store was written"
        return disk_full(self.folder, err, f"{kept}; the partial write {self.part.name} is kept and resumes "
                                           f"when rerun")

    # --- writing --------------------------------------------------------------------------------
    def pending(self) -> list[int]:
        """The state indices not written yet, ascending (empty once complete)."""
        return [] if self.complete else np.flatnonzero(self._done < 0).tolist()

    def write(self, states: Sequence[int], dense: Mapping[str, np.ndarray] | None = None,
              rows: Mapping[str, Sequence[tuple[np.ndarray, np.ndarray | None] | np.ndarray]] | None = None) -> None:
        """Write the arrays of a block of ``states``, persisted when this returns.

        Args:
            states: distinct state indices (written before or not).
            dense: per dense array, ``[len(states), *shape]`` (cast to its dtype).
            rows: per rows array, one entry per state: ``(rows [k, *shape], slots [k])`` with
                distinct slots in ``0..max_rows-1``, or ``rows`` alone (or ``(rows, None)``) for
                slots ``0..k-1``.

        Raises:
            ValueError: an array missing, of another shape, with inf or NaN, or slots out of range or repeated.
            DiskFullError: the disk filled up (the previous store and the blocks written are kept).
        """
        if self._lockfile is None:
            raise RuntimeError(f"{self.folder}: the writer is closed")
        idx = np.asarray(states, np.int64).reshape(-1)
        if idx.size and (idx.min() < 0 or idx.max() >= self.n_states or len(np.unique(idx)) != idx.size):
            raise ValueError(f"states must be distinct indices in 0..{self.n_states - 1}")
        dense, rows = dict(dense or {}), dict(rows or {})
        want_d, want_r = {s.name for s in self._dense_specs()}, {s.name for s in self._rows_specs()}
        if set(dense) != want_d or set(rows) != want_r:
            raise ValueError(f"write() needs dense arrays {sorted(want_d)} and rows arrays {sorted(want_r)}; "
                             f"got {sorted(dense)} and {sorted(rows)}")
        block = {"states": idx}
        for s in self._rows_specs():
            block.update(self._pack_rows(s, rows[s.name], len(idx)))
        values = {}
        for s in self._dense_specs():
            v = np.asarray(dense[s.name])
            if v.shape != (len(idx), *s.shape):
                raise ValueError(f"dense array {s.name}: shape {v.shape}; expected {(len(idx), *s.shape)}")
            values[s.name] = _finite(s, v.astype(s.dtype, copy=False))
        try:
            for name, v in values.items():
                self._maps[name][idx] = v
                self._maps[name].flush()
            if want_r:
                _save_npy(self._block_path(self._next_block), block)
            done = self._done.copy()
            done[idx] = self._next_block
            _save_npy(self.part / DONE, done)  # last: the block counts once the map names it
        except OSError as err:
            if is_disk_full(err):
                raise self._disk_full(err) from err
            raise
        self._done = done
        self._next_block += 1

    @staticmethod
    def _pack_rows(spec: FeatureSpec, per_state: Sequence, n: int) -> dict[str, np.ndarray]:
        """One block's rows of ``spec``, concatenated: ``{name.rows, name.slots, name.counts}``."""
        if len(per_state) != n:
            raise ValueError(f"rows array {spec.name}: {len(per_state)} entries for {n} states")
        rows, slots = [], []
        for entry in per_state:
            r, sl = entry if isinstance(entry, tuple) else (entry, None)
            r = np.asarray(r)
            if r.ndim != len(spec.shape) + 1 or r.shape[1:] != spec.shape:
                raise ValueError(f"rows array {spec.name}: rows of shape {r.shape}; expected [k, *{spec.shape}]")
            sl = np.arange(len(r)) if sl is None else np.asarray(sl).reshape(-1)
            if (len(sl) != len(r) or (sl.size and (sl.min() < 0 or sl.max() >= spec.max_rows))
                    or len(np.unique(sl)) != sl.size):
                raise ValueError(f"rows array {spec.name}: slots {sl.tolist()} for {len(r)} rows; expected "
                                 f"distinct slots in 0..{spec.max_rows - 1}")
            rows.append(_finite(spec, r.astype(spec.dtype, copy=False)))
            slots.append(sl.astype(np.int16))
        empty = np.zeros((0, *spec.shape), spec.dtype)
        return {f"{spec.name}.rows": np.concatenate([empty, *rows]),
                f"{spec.name}.slots": np.concatenate([np.zeros(0, np.int16), *slots]),
                f"{spec.name}.counts": np.array([len(r) for r in rows], np.int64)}

    def finish(self) -> Path:
        """Assemble the rows, checksum every file, write ``meta.json`` and publish the folder.

        The previous store of the room, if any, is replaced (two renames; a job killed between
        them is completed by the next writer). Returns the store's folder.

        Raises:
            ValueError: states are still pending.
            DiskFullError: the disk filled up; the previous store is kept, the part resumes.
        """
        if self.complete:
            return self.folder
        left = self.pending()
        if left:
            raise ValueError(f"{self.folder}: {len(left)} of {self.n_states} states not written (first: {left[0]})")
        try:
            self._release_maps()
            for s in self._rows_specs():
                self._assemble_rows(s)
            digests = {f: file_digest(self.part / f) for s in self.specs.values() for f in s.files}
            meta = {**self._header, "complete": True, "sha256": dict(sorted(digests.items()))}
            atomic_write(self.part / META, json.dumps(meta, sort_keys=True, indent=1))  # the part is complete
            self._swap()
        except DiskFullError as err:  # from atomic_write: say what is kept of the store, not of meta.json
            raise self._disk_full(err.__cause__) from err.__cause__
        except OSError as err:
            if is_disk_full(err):
                raise self._disk_full(err) from err
            raise
        self.complete = True
        self.close()
        return self.folder

    def _assemble_rows(self, spec: FeatureSpec) -> None:
        """The blocks' rows of ``spec`` in state order: ``rows``, ``slots``, ``offsets`` files."""
        counts = np.zeros(self.n_states, np.int64)
        pieces = []
        for b in np.unique(self._done).tolist():
            with np.load(self._block_path(b)) as z:
                st, c = z["states"], z[f"{spec.name}.counts"]
                rows, slots = z[f"{spec.name}.rows"], z[f"{spec.name}.slots"]
            mine = self._done[st] == b  # states a later block rewrote are not this block's any more
            counts[st[mine]] = c[mine]
            pieces.append((st[mine], (np.cumsum(c) - c)[mine], c[mine], rows, slots))
        offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        total = int(offsets[-1])
        out_rows = _preallocated_memmap(self.part / spec.files[0], spec.dtype, (total, *spec.shape))
        out_slots = _preallocated_memmap(self.part / spec.files[1], "int16", (total,))
        for st, starts, c, rows, slots in pieces:  # copy each state's run of rows to its place, vectorised
            within = np.arange(int(c.sum())) - np.repeat(np.cumsum(c) - c, c)
            src, dst = np.repeat(starts, c) + within, np.repeat(offsets[st], c) + within
            out_rows[dst], out_slots[dst] = rows[src], slots[src]
        out_rows.flush()
        out_slots.flush()
        del out_rows, out_slots
        _save_npy(self.part / spec.files[2], offsets)

    def _swap(self) -> None:
        """Rename the finished part to the folder, moving a previous store aside first."""
        for p in [self.part / PROGRESS, self.part / DONE, *self.part.glob("block-*.npz")]:
            p.unlink(missing_ok=True)  # the writer's working files
        old = self.folder.with_name(self.folder.name + ".old")
        shutil.rmtree(old, ignore_errors=True)
        if self.folder.exists():
            os.rename(self.folder, old)
        os.rename(self.part, self.folder)
        shutil.rmtree(old, ignore_errors=True)

    def _release_maps(self) -> None:
        for mm in self._maps.values():
            mm.flush()
        self._maps.clear()

    def close(self) -> None:
        """Release the lock; a part not finished stays, and a new writer resumes it."""
        self._release_maps()
        if self._lockfile is not None:
            self._lockfile.release()  # removes <Room>.lock: a finished or closed writer leaves none
            self._lockfile = None

    def __enter__(self) -> FeatureWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        self.close()


# --- reading --------------------------------------------------------------------------------------


def _short(value: str | None) -> str:
    """A stamp as messages show it: digests cut to 12 characters."""
    if value is None:
        return "missing"
    return value[:12] if len(value) > 16 and re.fullmatch(r"[0-9a-f]+", value) else repr(value)


class FeatureStore:
    """One room's folder of a feature store, read-only and memory-mapped.

    Args:
        folder: ``store_folder(preset_root, store, room)``.
        expect: stamps the store must carry with these values (others are not checked).
        verify: ``None``: check every file's SHA-256 once per process and file version (see
            :func:`verified_digest`); ``True``: hash every file again first, all problems in one error
            (``acrg-bench verify``); ``False``: do not read the digests.

    Raises:
        FeatureStoreError: no store, an incomplete one or one of another format; a stamp that
            differs from ``expect``; a file missing, truncated, of another shape or whose digest
            differs; offsets or slots that are inconsistent.
    """

    def __init__(self, folder: str | os.PathLike, expect: Mapping[str, str] | None = None,
                 verify: bool | None = None):
        self.folder = Path(folder)
        self.meta_path = self.folder / META
        meta = self._read_meta()
        self.room: str = meta["room"]
        self.n_states: int = int(meta["n_states"])
        self.stamps: dict[str, str] = dict(meta["stamps"])
        self.sha256: dict[str, str] = dict(meta.get("sha256", {}))
        try:
            self.specs = {n: FeatureSpec.from_json(n, e) for n, e in meta["arrays"].items()}
        except (KeyError, TypeError, ValueError) as err:
            raise FeatureStoreError(self.meta_path, f"an array entry is invalid ({err})") from err
        for key, want in (expect or {}).items():
            have = self.stamps.get(key)
            if have != want:
                raise FeatureStoreError(self.meta_path, f"stamp {key!r} is {_short(have)}, expected {_short(want)}")
        if verify:
            bad = self.check_files()
            if bad:
                raise FeatureStoreError(self.folder, "; ".join(bad))
        self._get: dict[str, Callable[[int], np.ndarray]] = {}
        self._arrays: dict[str, tuple] = {}
        for spec in self.specs.values():
            self._open(spec)
        if verify is None:  # after the opens: a missing or truncated file is named as such, not as a mismatch
            try:
                self._check_digests()
            except FeatureStoreError:
                self.close()
                raise

    def _read_meta(self) -> dict:
        if not self.meta_path.exists():
            part = self.folder.with_name(self.folder.name + ".part")
            if not self.folder.exists():
                hint = " (a partial write exists: rerun to resume it)" if part.exists() else ""
                raise FeatureStoreError(self.folder, f"no feature store{hint}")
            raise FeatureStoreError(self.meta_path, "missing (an incomplete store)")
        try:
            meta = json.loads(self.meta_path.read_text())
        except (OSError, ValueError) as err:
            raise FeatureStoreError(self.meta_path, f"not a valid JSON file ({err})") from err
        if not isinstance(meta, dict) or meta.get("format") != FORMAT:
            fmt = meta.get("format") if isinstance(meta, dict) else None
            raise FeatureStoreError(self.meta_path, f"store format {fmt!r}, this code reads format {FORMAT}")
        missing = [k for k in ("room", "n_states", "complete", "stamps", "arrays", "sha256") if k not in meta]
        if missing:
            raise FeatureStoreError(self.meta_path, f"missing field{'s' * (len(missing) > 1)} {', '.join(missing)}")
        if meta["complete"] is not True:
            raise FeatureStoreError(self.meta_path, "incomplete store")
        if meta["room"] != self.folder.name:
            raise FeatureStoreError(self.meta_path, f"written for room {meta['room']!r}, in folder {self.folder.name}")
        return meta

    def check_files(self) -> list[str]:
        """Every file's SHA-256 against ``meta.json``; the problems found, one per file."""
        problems = []
        for spec in self.specs.values():
            for f in spec.files:
                path = self.folder / f
                if not path.exists():
                    problems.append(f"{f} is missing")
                elif verified_digest(path, force=True) != self.sha256.get(f):
                    problems.append(f"checksum mismatch in {f} (the stored data is damaged)")
        return problems

    def _check_digests(self) -> None:
        """Every file's SHA-256 (:func:`verified_digest`, remembered) against ``meta.json``; a mismatch raises."""
        for spec in self.specs.values():
            for f in spec.files:
                path = self.folder / f
                try:
                    have = verified_digest(path)
                except OSError as err:
                    raise FeatureStoreError(path, f"cannot be read ({err})") from err
                want = self.sha256.get(f)
                if have != want:
                    raise FeatureStoreError(path, f"checksum mismatch: SHA-256 {_short(have)}, meta.json says "
                                                  f"{_short(want)} (the stored data is damaged)")

    def _load(self, spec: FeatureSpec, file: str, dtype: str, shape: tuple[int | None, ...],
              mmap: bool = True) -> np.ndarray:
        """Open ``file`` (memory-mapped) and check its dtype and shape (``None``: any size)."""
        path = self.folder / file
        try:
            arr = np.load(path, mmap_mode="r" if mmap else None)
        except FileNotFoundError:
            raise FeatureStoreError(path, "missing") from None
        except (OSError, ValueError) as err:  # truncated: the map is longer than the file; a bad header
            raise FeatureStoreError(path, f"cannot be read as .npy ({err})") from err
        ok = arr.dtype == np.dtype(dtype) and arr.ndim == len(shape)
        if not ok or any(w is not None and w != h for w, h in zip(shape, arr.shape)):
            raise FeatureStoreError(path, f"{arr.dtype} {list(arr.shape)}; meta.json says {dtype} "
                                          f"{['*' if s is None else s for s in shape]}")
        return arr.view(np.ndarray) if mmap else arr  # a plain read-only view: pickles and indexes like an array

    def _open(self, spec: FeatureSpec) -> None:
        n = self.n_states
        if spec.kind == "dense":
            arr = self._load(spec, spec.files[0], spec.dtype, (n, *spec.shape))
            self._arrays[spec.name] = (arr,)
            self._get[spec.name] = _dense_getter(arr, n)
            return
        offsets = self._load(spec, spec.files[2], "int64", (n + 1,), mmap=False)
        total = int(offsets[-1])
        rows = self._load(spec, spec.files[0], spec.dtype, (total, *spec.shape))
        slots = self._load(spec, spec.files[1], "int16", (total,))
        if offsets[0] != 0 or (np.diff(offsets) < 0).any():
            raise FeatureStoreError(self.folder / spec.files[2], "offsets do not start at 0 or decrease")
        if total and (slots.min() < 0 or slots.max() >= spec.max_rows):
            raise FeatureStoreError(self.folder / spec.files[1], f"slots outside 0..{spec.max_rows - 1}")
        counts = np.diff(offsets)
        packed = bool(np.array_equal(slots, np.arange(total) - np.repeat(offsets[:-1], counts)))
        tile = np.broadcast_to(np.asarray(spec.pad, spec.dtype), spec.padded_shape).copy()
        self._arrays[spec.name] = (rows, slots, offsets, tile)
        self._get[spec.name] = _rows_getter(rows, slots, offsets, tile, packed)

    # --- access ---------------------------------------------------------------------------------
    @property
    def names(self) -> tuple[str, ...]:
        """The arrays' names, sorted."""
        return tuple(self.specs)

    def space_shape(self, name: str) -> tuple[int, ...]:
        """The shape of one state's value as :meth:`get` returns it (rows padded to ``max_rows``)."""
        return self._spec(name).padded_shape

    def dtype(self, name: str) -> np.dtype:
        return np.dtype(self._spec(name).dtype)

    def _spec(self, name: str) -> FeatureSpec:
        try:
            return self.specs[name]
        except KeyError:
            raise KeyError(f"{self.folder}: no array {name!r}; arrays: {list(self.specs)}") from None

    def get(self, name: str, state: int) -> np.ndarray:
        """The value of array ``name`` at ``state``.

        Dense arrays give a read-only view of the memory map (zero-copy, the same pages in every
        process); rows arrays give a new padded ``[max_rows, *shape]`` array.
        """
        try:
            return self._get[name](state)
        except KeyError:
            self._spec(name)
            raise

    def getter(self, name: str, copy: bool = False) -> Callable[[int], np.ndarray]:
        """``get`` for one array as a function of the state, skipping the name lookup (hot loops).

        ``copy``: dense values are copied too, so that no two calls share memory (what Gymnasium
        asks of observations).
        """
        if copy and self._spec(name).kind == "dense":
            return _dense_getter(self._arrays[name][0], self.n_states, copy=True)
        self._spec(name)
        return self._get[name]

    def get_batch(self, name: str, states: Sequence[int] | np.ndarray) -> np.ndarray:
        """The values at ``states``, stacked: ``[len(states), *space_shape(name)]`` (a new array)."""
        spec = self._spec(name)
        idx = np.asarray(states, np.int64).reshape(-1)
        if idx.size and (idx.min() < 0 or idx.max() >= self.n_states):
            raise IndexError(f"{self.folder}: states outside 0..{self.n_states - 1}")
        if spec.kind == "dense":
            return self._arrays[name][0][idx]
        rows, slots, offsets, tile = self._arrays[name]
        out = np.empty((len(idx), *tile.shape), tile.dtype)
        out[:] = tile
        starts, counts = offsets[idx], offsets[idx + 1] - offsets[idx]
        total = int(counts.sum())
        if total:
            which = np.repeat(np.arange(len(idx)), counts)
            first = np.repeat(np.cumsum(counts) - counts, counts)  # where each state's rows begin in the batch
            src = np.arange(total) - first + np.repeat(starts, counts)
            out[which, slots[src]] = rows[src]
        return out

    def close(self) -> None:
        """Drop the maps (pages stay valid for arrays already handed out)."""
        self._get.clear()
        self._arrays.clear()

    def __enter__(self) -> FeatureStore:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _dense_getter(arr: np.ndarray, n: int, copy: bool = False) -> Callable[[int], np.ndarray]:
    def get(state: int) -> np.ndarray:
        if not 0 <= state < n:  # a negative index would wrap around silently
            raise IndexError(f"state {state} outside 0..{n - 1}")
        return arr[state]

    def get_copy(state: int) -> np.ndarray:
        if not 0 <= state < n:
            raise IndexError(f"state {state} outside 0..{n - 1}")
        return arr[state].copy()

    return get_copy if copy else get


def _rows_getter(rows: np.ndarray, slots: np.ndarray, offsets: np.ndarray, tile: np.ndarray,
                 packed: bool) -> Callable[[int], np.ndarray]:
    """A state's padded rows; packed slots (``0..k-1`` in every state) need no index array."""
    off = offsets.tolist()  # Python ints index faster than numpy scalars
    n = len(off) - 1

    def get_packed(state: int) -> np.ndarray:
        if not 0 <= state < n:
            raise IndexError(f"state {state} outside 0..{n - 1}")
        a, b = off[state], off[state + 1]
        out = tile.copy()
        out[: b - a] = rows[a:b]
        return out

    def get_slotted(state: int) -> np.ndarray:
        if not 0 <= state < n:
            raise IndexError(f"state {state} outside 0..{n - 1}")
        a, b = off[state], off[state + 1]
        out = tile.copy()
        out[slots[a:b]] = rows[a:b]
        return out

    return get_packed if packed else get_slotted


def store_is_current(folder: str | os.PathLike, stamps: Mapping[str, str]) -> bool:
    """Whether ``folder`` holds a complete store with these ``stamps`` (its files not read)."""
    meta = _read_json(Path(folder) / META)
    return _is_complete(meta) and meta.get("format") == FORMAT and meta.get("stamps") == dict(stamps)
