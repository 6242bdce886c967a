"""Offline caches: every state of a room rendered once, with its graph, visibility and shortest paths.

One HDF5 file per room and preset, ``<data>/<preset>/<Room>.h5``:

* ``graph/{states,next_state,failed}``: the state graph (:mod:`acrg_bullet.sim.graph`);
* ``instances/{ids,kinds}``: the room's instances, in index order (sorted ids);
* ``frames/rgb`` uint8 ``[n, H, W, 3]`` and ``frames/depth`` uint16 millimetres ``[n, H, W]``,
  one chunk per frame, Zstd-compressed (lossless: live and offline observations are identical) and
  Fletcher-32 checksummed, so that a damaged chunk fails on read (:class:`CacheError`);
* ``vis/{pixels,boxes,mean_depth,nearest}`` ``[n, n_instances(, 4)]``: the ground-truth detections
  of every instance in every state (boxes x1, y1 inclusive, x2, y2 exclusive, in pixels);
* ``paths/{categories,dist,actions}``: per target category present, actions to a state where it is
  visible and the optimal first action (:mod:`acrg_bullet.sim.paths`).

The tables (all but the frames) are read whole on open and checked against SHA-256 digests stored
at build time (attribute ``table_sha256``, required). Whatever is wrong with a cache (truncated, not
HDF5, missing dataset or attribute, checksum mismatch, other format) is a :class:`CacheError` naming
the file and the command that rebuilds it. Attributes hold the cache format, the settings, the room
spec's content hash and the frame codec (for information); a cache of another format or built for
other settings is rebuilt by
``build-scenes`` and refused by readers. The Zstd filter comes from :mod:`hdf5plugin`, imported
here so that every reader has it registered before h5py opens a cache. A build writes
``<Room>.h5.part`` and renames it when complete; a killed build resumes from the frames done. Two
builds of one file take turns (:class:`build_lock`); a full disk keeps the previous cache.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import h5py
import hdf5plugin  # registers the Zstd HDF5 filter that the frame datasets need, for writers and readers
import numpy as np
import pybullet as p
from tqdm import tqdm

from acrg_bullet.config import FOV_DEG, GRID_SIZE, HORIZONS_DEG, TARGET_CATEGORIES, VISIBILITY_DISTANCE
from acrg_bullet.data.locks import LockFile
from acrg_bullet.data.parallel import Backend, map_rooms
from acrg_bullet.roomspec.catalog import library_hash, load_catalog
from acrg_bullet.roomspec.io import DataFileError, disk_full, is_disk_full
from acrg_bullet.roomspec.spec import RoomSpec, content_hash, dumps
from acrg_bullet.sim.graph import StateGraph, room_graph
from acrg_bullet.sim.grid import cell_xy
from acrg_bullet.sim.paths import path_table
from acrg_bullet.sim.render import connect_rendering, view_matrix
from acrg_bullet.sim.visibility import InstanceLabels, VisibilityTable, instance_ids, is_visible, min_pixels
from acrg_bullet.sim.world import load_room

# 2: frames Zstd-9 + Fletcher-32 (1: gzip-4, no checksum). Bumping it rebuilds every cache; the
# episode files need no new version: they are made from the graph and path tables only
# (RoomTable.from_cache), which a codec change leaves identical, so the codec is deliberately kept
# out of CacheSettings and out of anything the episodes are derived from.
CACHE_FORMAT = 2
# Filters of the frame datasets. HDF5 runs Fletcher-32 last on write, over the compressed chunk, so
# a flipped or zeroed byte is caught before decompression. Against gzip-4, Zstd-9 took 19 % fewer
# bytes per state (300 px, TinyRenderer, bench/speed/cache.py's four rooms), built as fast, and read
# frames 3x faster; the checksum costs 2-6 % of a frame read and nothing measurable in a build.
# Blosc-zstd-5+shuffle was 2 % smaller still but slower to encode and one layer more.
FRAME_FILTERS = {**hdf5plugin.Zstd(clevel=9), "fletcher32": True}
FRAME_CODEC = "zstd-9+fletcher32"  # recorded in the cache attributes, for information only
DEPTH_SCALE = 1000  # depth stored in millimetres
BLOCK = 32  # frames rendered between flushes (the resume granularity)
UNREACHABLE_WARN = 0.5  # a category unreachable from more states than this is a generator bug

log = logging.getLogger(__name__)


# the tables (every dataset but the frames): read whole when a cache is opened, and checked
# against the SHA-256 digests the build stored in the attribute ``table_sha256``
TABLES = ("graph/format", "graph/states", "graph/next_state", "graph/failed", "graph/horizons", "instances/ids",
          "instances/kinds", "vis/pixels", "vis/boxes", "vis/mean_depth", "vis/nearest", "paths/categories",
          "paths/dist", "paths/actions")
REQUIRED_ATTRS = ("format", "settings", "spec_hash", "library_hash", "room", "complete")


class CacheError(DataFileError):
    """A cache that is missing, incomplete, damaged, or built for other settings.

    ``CacheError(path, problem)`` names the rebuild command of the cache's room and preset (the
    folder ``<data>/<preset>/`` names the preset); pass ``remedy`` to say something else.
    """

    def __init__(self, path: str | os.PathLike, problem: str, remedy: str | None = None):
        super().__init__(path, problem, rebuild_hint(Path(path)) if remedy is None else remedy)


def rebuild_hint(path: Path, room: str | None = None) -> str:
    """The command that rebuilds the cache ``<data>/<preset>/<Room>.h5``."""
    room = room or path.name.removesuffix(".part").removesuffix(".h5")
    return f"rebuild it with `acrg-bench build-scenes --preset {path.parent.name} --rooms {room} --force`"


def table_digest(array: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()


@dataclass(frozen=True)
class CacheSettings:
    """What a cache depends on besides the room spec."""

    size: int
    fov_deg: float = FOV_DEG
    grid: float = GRID_SIZE
    horizons: tuple[int, ...] = HORIZONS_DEG
    min_pixels: int = 0
    visibility_distance: float = VISIBILITY_DISTANCE
    format: int = CACHE_FORMAT

    @classmethod
    def for_size(cls, size: int) -> CacheSettings:
        return cls(size=size, min_pixels=min_pixels(size))

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)


def cache_path(root: Path, room: str) -> Path:
    return Path(root) / f"{room}.h5"


def quantise_depth(depth: np.ndarray) -> np.ndarray:
    """Metres -> uint16 millimetres (what the cache stores)."""
    return np.clip(np.rint(depth * DEPTH_SCALE), 0, 65535).astype(np.uint16)


def dequantise_depth(depth_mm: np.ndarray) -> np.ndarray:
    return depth_mm.astype(np.float32) / DEPTH_SCALE


def spec_hash(spec: RoomSpec) -> str:
    return content_hash(dumps(spec))


def check_format(f: h5py.File, path: Path) -> None:
    """The format version and the attributes every cache has (:class:`CacheError` naming a missing one)."""
    fmt = int(f.attrs.get("format", -1))
    if fmt != CACHE_FORMAT:
        raise CacheError(path, f"cache format {fmt}, this code reads format {CACHE_FORMAT}")
    missing = [a for a in REQUIRED_ATTRS if a not in f.attrs]
    if missing:
        raise CacheError(path, f"missing attribute{'s' * (len(missing) > 1)} {', '.join(missing)}")


def check_attrs(f: h5py.File, path: Path, settings: CacheSettings, spec: RoomSpec | None,
                library: str | None = None) -> None:
    """Raise :class:`CacheError` naming what differs between a cache and what is expected.

    The stamps name content: the settings, the spec's hash and (``library``) the asset library's hash.
    """
    check_format(f, path)
    have = json.loads(f.attrs["settings"])
    want = json.loads(settings.to_json())
    diff = [f"{k}: cache {have.get(k)!r} vs expected {v!r}" for k, v in want.items() if have.get(k) != v]
    if diff:
        raise CacheError(path, f"built for different settings ({'; '.join(diff)})",
                         "rebuild with `acrg-bench build-scenes`")
    if spec is not None and f.attrs["spec_hash"] != spec_hash(spec):
        raise CacheError(path, f"built from another version of room spec {spec.name} (spec hash "
                               f"{spec_hash(spec)[:12]}, cache built from {str(f.attrs['spec_hash'])[:12]})")
    if library is not None and f.attrs["library_hash"] != library:
        raise CacheError(path, f"rendered from another asset library (library hash {library[:12]}, cache "
                               f"rendered from {str(f.attrs['library_hash'])[:12]})")


def open_h5(path: Path, mode: str = "r") -> h5py.File:
    """``h5py.File``, with a file that HDF5 cannot open reported as :class:`CacheError` (truncated, not HDF5)."""
    try:
        return h5py.File(path, mode)
    except OSError as err:
        if isinstance(err, FileNotFoundError) or not path.exists():
            raise
        msg = str(err)
        if "truncated file" in msg:
            problem = f"truncated ({path.stat().st_size} bytes on disk; HDF5: {msg})"
        elif "file signature not found" in msg:
            problem = "not an HDF5 file (no HDF5 signature)"
        else:
            problem = f"cannot be opened as HDF5 ({msg})"
        raise CacheError(path, problem) from err


# --- building -------------------------------------------------------------------------------------


def _open_part(part: Path, spec: RoomSpec, settings: CacheSettings, graph: StateGraph, ids: list[str],
               kinds: list[str], library: str) -> h5py.File:
    """Open the partial file to resume, or start a fresh one."""
    if part.exists():
        try:
            f = h5py.File(part, "a")
            check_attrs(f, part, settings, spec, library)
            if np.array_equal(f["graph/states"][()], graph.states):
                return f
            f.close()
        except (OSError, KeyError, CacheError):
            pass
        part.unlink()
    f = h5py.File(part, "w")
    from acrg_bullet import __version__

    f.attrs.update(format=CACHE_FORMAT, settings=settings.to_json(), spec_hash=spec_hash(spec), library_hash=library,
                   room=spec.name, code_version=__version__, codec=FRAME_CODEC, n_done=0, complete=False)
    for k, v in graph.to_arrays().items():
        f.create_dataset(f"graph/{k}", data=v)
    f.create_dataset("instances/ids", data=np.array(ids, dtype="S"))
    f.create_dataset("instances/kinds", data=np.array(kinds, dtype="S"))
    n, s, m = graph.n_states, settings.size, len(ids)
    f.create_dataset("frames/rgb", (n, s, s, 3), np.uint8, chunks=(1, s, s, 3), **FRAME_FILTERS)
    f.create_dataset("frames/depth", (n, s, s), np.uint16, chunks=(1, s, s), **FRAME_FILTERS)
    f.create_dataset("vis/pixels", (n, m), np.int32)
    f.create_dataset("vis/boxes", (n, m, 4), np.int16)
    f.create_dataset("vis/mean_depth", (n, m), np.float32)
    f.create_dataset("vis/nearest", (n, m), np.float32)
    return f


class build_lock:  # noqa: N801 (a context manager, used like a function)
    """Exclusive lock on ``<Room>.h5.lock`` while a build writes ``<Room>.h5.part`` and renames it.

    Taken without blocking first; when another build (another process, or another ``build-scenes``)
    holds it, a warning names the file and the build **waits** for the other to finish, then
    :func:`build_room_cache` reuses the cache that build wrote if it is current. Waiting (not
    skipping) lets both builds end with a complete dataset. The lock file exists only while held
    (:class:`~acrg_bullet.data.locks.LockFile`), so a finished build leaves none beside the cache;
    the kernel drops the lock when its holder exits, even when killed.
    """

    def __init__(self, final: Path):
        self.final, self.path = final, final.with_suffix(".h5.lock")
        self.waited = False
        self._lock = LockFile(self.path)

    def __enter__(self) -> build_lock:
        if not self._lock.acquire(wait=False):
            log.warning("%s: another build is writing this cache (it holds %s); waiting for it to finish",
                        self.final, self.path)
            self.waited = True
            self._lock.acquire()
        return self

    def __exit__(self, *exc) -> None:
        self._lock.release()


def build_room_cache(spec: RoomSpec, out_dir: Path, settings: CacheSettings, renderer: str | None = None,
                     on_frames=None, assets_dir: str | os.PathLike | None = None, force: bool = False) -> dict:
    """Render every state of ``spec`` and write its cache; returns a summary (states, seconds, warnings).

    ``assets_dir`` is the asset library to load the room from (default: :func:`load_catalog`'s).
    The cache is written under :class:`build_lock`: a second build of the same file waits, then
    returns the summary of the first one's cache (``"reused": True``) unless ``force``. A full disk
    raises :class:`~acrg_bullet.roomspec.io.DiskFullError`; the previous cache, if any, is kept.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    final = cache_path(out_dir, spec.name)
    with build_lock(final) as lock:
        if lock.waited and not force and cache_is_current(final, spec, settings, library_hash(assets_dir)):
            return _summary_of(final, spec.name)
        try:
            return _build_room_cache(spec, out_dir, settings, renderer, on_frames, assets_dir)
        except OSError as err:
            if is_disk_full(err):
                kept = "the previous cache is unchanged" if final.exists() else "no cache was written"
                raise disk_full(final, err, f"{kept}; the partial build {final.name}.part is kept "
                                            f"and resumes when rerun") from err
            raise


def _summary_of(final: Path, room: str) -> dict:
    """The summary of a cache another build just wrote."""
    with h5py.File(final, "r") as f:
        graph = StateGraph.from_arrays({k: f[f"graph/{k}"][()] for k in f["graph"]})
    return {"room": room, "states": graph.n_states, "edges": graph.n_edges, "seconds": 0.0,
            "bytes": final.stat().st_size, "warnings": [], "reused": True}


def _build_room_cache(spec: RoomSpec, out_dir: Path, settings: CacheSettings, renderer: str | None,
                      on_frames, assets_dir: str | os.PathLike | None) -> dict:
    final, part = cache_path(out_dir, spec.name), cache_path(out_dir, spec.name).with_suffix(".h5.part")
    t0 = time.perf_counter()
    client, rend = connect_rendering(renderer, settings.size)
    try:
        room = load_room(spec, client, load_catalog(assets_dir))
        graph = room_graph(room, horizons=settings.horizons)
        ids = instance_ids(room)
        kinds = [spec.body(i).kind for i in ids]
        expected = list(room.uids.values())
        with _open_part(part, spec, settings, graph, ids, kinds, library_hash(assets_dir)) as f:
            done = int(f.attrs["n_done"])
            labels = InstanceLabels(room, ids)
            for start in range(done, graph.n_states, BLOCK):
                stop = min(start + BLOCK, graph.n_states)
                _render_block(f, labels, rend, graph, settings, start, stop, expected)
                f.attrs["n_done"] = stop
                f.flush()
                if on_frames:
                    on_frames(stop - start)
            vis = VisibilityTable(tuple(ids), f["vis/pixels"][()], f["vis/boxes"][()], f["vis/mean_depth"][()],
                                  f["vis/nearest"][()], settings.min_pixels, settings.visibility_distance)
            goals = vis.goals(dict(zip(ids, kinds)), TARGET_CATEGORIES)
            paths = path_table(graph, goals)
            for k in ("categories", "dist", "actions"):
                if f"paths/{k}" in f:
                    del f[f"paths/{k}"]
            f.create_dataset("paths/categories", data=np.array(paths.categories, dtype="S"))
            f.create_dataset("paths/dist", data=paths.dist.astype(np.int16))
            f.create_dataset("paths/actions", data=paths.actions)
            unreachable = paths.unreachable_fraction()
            f.attrs["unreachable"] = json.dumps(unreachable, sort_keys=True)
            f.attrs["renderer"] = rend.backend  # live observations equal cached ones only with the same backend
            f.attrs["table_sha256"] = json.dumps({k: table_digest(f[k][()]) for k in TABLES}, sort_keys=True)
            f.attrs["complete"] = True
        os.replace(part, final)
    finally:
        rend.close()
        p.disconnect(client)
    missing = sorted({k for k in kinds if k in TARGET_CATEGORIES} - set(paths.categories))
    warnings = [f"{spec.name}: {c} unreachable from {frac:.0%} of states (a generator bug)"
                for c, frac in unreachable.items() if frac > UNREACHABLE_WARN]
    warnings += [f"{spec.name}: {c} is never visible from any reachable state" for c in missing]
    return {"room": spec.name, "states": graph.n_states, "edges": graph.n_edges,
            "seconds": time.perf_counter() - t0, "bytes": final.stat().st_size, "warnings": warnings}


def _render_block(f: h5py.File, labels: InstanceLabels, rend, graph: StateGraph, settings: CacheSettings,
                  start: int, stop: int, expected: list[int]) -> None:
    s = settings.size
    rgb = np.empty((stop - start, s, s, 3), np.uint8)
    depth = np.empty((stop - start, s, s), np.uint16)
    stats = []
    for k, (i, j, rot, hor) in enumerate(graph.states[start:stop]):
        x, y = cell_xy((int(i), int(j)))
        frame = rend.render(view_matrix(x, y, int(rot), int(hor)), s, settings.fov_deg, expected_uids=expected)
        rgb[k] = frame.rgb
        depth[k] = quantise_depth(frame.depth)
        stats.append(labels.stats(frame, dequantise_depth(depth[k]), settings.fov_deg))
    f["frames/rgb"][start:stop] = rgb
    f["frames/depth"][start:stop] = depth
    f["vis/pixels"][start:stop] = np.stack([st.pixels for st in stats])
    f["vis/boxes"][start:stop] = np.stack([st.boxes for st in stats])
    f["vis/mean_depth"][start:stop] = np.stack([st.mean_depth for st in stats])
    f["vis/nearest"][start:stop] = np.stack([st.nearest for st in stats])


def cache_is_current(path: Path, spec: RoomSpec, settings: CacheSettings, library: str | None = None) -> bool:
    if not path.exists():
        return False
    try:
        with h5py.File(path, "r") as f:
            check_attrs(f, path, settings, spec, library)
            return bool(f.attrs["complete"])
    except (OSError, KeyError, CacheError):
        return False


def _build_one(args):
    spec, out_dir, settings, renderer, assets_dir, force = args
    return build_room_cache(spec, out_dir, settings, renderer, assets_dir=assets_dir, force=force)


def build_caches(specs: list[RoomSpec], out_dir: Path, settings: CacheSettings, workers: int = 1,
                 renderer: str | None = None, progress: bool = True,
                 assets_dir: str | os.PathLike | None = None, force: bool = False,
                 backend: Backend | None = None) -> list[dict]:
    """Build (or resume) the caches of ``specs`` from the library ``assets_dir``; up-to-date ones are
    skipped unless ``force`` (a forced rebuild replaces the old cache only once the new one is complete).

    ``backend`` runs one room per job (:func:`~acrg_bullet.data.parallel.map_rooms`: local processes
    or Ray tasks); the default is ``workers`` local processes.
    """
    backend = backend or Backend("local", workers)
    library = library_hash(assets_dir)
    todo = [s for s in specs if force or not cache_is_current(cache_path(out_dir, s.name), s, settings, library)]
    results: list[dict] = []
    bar = tqdm(total=len(todo), unit="room", desc="caches", disable=not progress)
    t0, frames = time.perf_counter(), 0
    try:
        if backend.name == "ray" or (backend.workers > 1 and len(todo) > 1):
            jobs = [(s, out_dir, settings, renderer, assets_dir, force) for s in todo]
            for r in map_rooms(_build_one, jobs, backend):
                results.append(r)
                frames += r["states"]
                bar.set_postfix_str(f"{frames / (time.perf_counter() - t0):.0f} states/s")
                bar.update()
        else:
            for s in todo:
                def tick(n: int) -> None:
                    nonlocal frames
                    frames += n
                    bar.set_postfix_str(f"{s.name}: {frames / (time.perf_counter() - t0):.0f} states/s")
                results.append(build_room_cache(s, out_dir, settings, renderer, on_frames=tick, assets_dir=assets_dir,
                                                force=force))
                bar.update()
    finally:
        bar.close()
    for r in results:
        for w in r["warnings"]:
            log.warning(w)
    return sorted(results, key=lambda r: r["room"])


# --- reading --------------------------------------------------------------------------------------


class RoomCache:
    """A built room cache, read-only: tables in memory, frames read on demand."""

    def __init__(self, path: Path, settings: CacheSettings | None = None, spec: RoomSpec | None = None,
                 library: str | None = None):
        self.path = Path(path)
        if not self.path.exists():
            part = self.path.with_suffix(".h5.part")
            hint = " (a partial build exists: rerun build-scenes to resume)" if part.exists() else ""
            raise CacheError(self.path, f"no cache{hint}", "build it with `acrg-bench build-scenes`")
        self.file = open_h5(self.path)
        try:
            self._read(self.file, settings, spec, library)
        except BaseException:
            self.file.close()  # a refused cache leaves no open handle behind
            raise

    def _read(self, f: h5py.File, settings: CacheSettings | None, spec: RoomSpec | None, library: str | None) -> None:
        """Check the stamps, read the tables and check their digests; :class:`CacheError` for what is wrong."""
        if settings is not None:
            check_attrs(f, self.path, settings, spec, library)
        else:
            check_format(f, self.path)  # the layout and the frame filters, whatever the settings
        if not f.attrs["complete"]:
            raise CacheError(self.path, "incomplete cache", "rerun `acrg-bench build-scenes` to finish it")
        missing = [k for k in (*TABLES, "frames/rgb", "frames/depth") if k not in f]
        if missing:
            raise CacheError(self.path, f"missing dataset{'s' * (len(missing) > 1)} {', '.join(missing)}")
        t = {}
        for k in TABLES:
            try:
                t[k] = f[k][()]
            except OSError as err:  # a truncated or damaged table (HDF5 read error)
                raise CacheError(self.path, f"dataset {k} cannot be read ({err})") from err
        if "table_sha256" not in f.attrs:
            raise CacheError(self.path, "missing attribute table_sha256 (the tables' checksums)")
        digests = json.loads(f.attrs["table_sha256"])
        bad = [k for k in TABLES if digests.get(k) != table_digest(t[k])]
        if bad:
            raise CacheError(self.path, f"checksum mismatch in {', '.join(bad)} (the stored data is damaged)")
        self.room = str(f.attrs["room"])
        self.renderer = str(f.attrs.get("renderer", "tiny"))
        self._content = {"settings": {k: v for k, v in json.loads(f.attrs["settings"]).items() if k != "format"},
                         "spec_hash": str(f.attrs["spec_hash"]), "library_hash": str(f.attrs["library_hash"]),
                         "renderer": self.renderer, "table_sha256": digests}
        self.settings = CacheSettings(**{k: tuple(v) if isinstance(v, list) else v
                                         for k, v in json.loads(f.attrs["settings"]).items()})
        try:
            self.graph = StateGraph.from_arrays({k.removeprefix("graph/"): t[k] for k in TABLES if k[:6] == "graph/"})
        except (KeyError, ValueError) as err:
            raise CacheError(self.path, f"the state graph is inconsistent ({err})") from err
        self.instances = [s.decode() for s in t["instances/ids"]]
        self.kinds = [s.decode() for s in t["instances/kinds"]]
        self.pixels = t["vis/pixels"]
        self.boxes = t["vis/boxes"]
        self.mean_depth = t["vis/mean_depth"]
        self.nearest = t["vis/nearest"]
        self.categories = [s.decode() for s in t["paths/categories"]]
        self.dist = t["paths/dist"].astype(np.int32)
        self.actions = t["paths/actions"]
        self._rgb, self._depth = f["frames/rgb"], f["frames/depth"]
        n = self.graph.n_states
        shapes = {"frames/rgb": self._rgb.shape[:1], "frames/depth": self._depth.shape[:1],
                  **{k: t[k].shape[:1] for k in ("vis/pixels", "vis/boxes", "vis/mean_depth", "vis/nearest",
                                                  "paths/dist", "paths/actions")}}
        wrong = [f"{k} has {s[0] if s else 0} rows" for k, s in shapes.items() if s != (n,)]
        if wrong:
            raise CacheError(self.path, f"tables disagree with the graph's {n} states ({'; '.join(wrong)})")

    @property
    def content_stamp(self) -> str:
        """SHA-256 of what this cache holds: settings, spec and library hashes, renderer, table digests.

        What data derived from the cache (feature stores) records and readers compare. The cache
        format (the frame codec) is left out: it changes the storage, not the content.
        """
        return hashlib.sha256(json.dumps(self._content, sort_keys=True).encode()).hexdigest()

    @property
    def visible(self) -> np.ndarray:
        """Bool [n_states, n_instances] (the success rule's visibility)."""
        s = self.settings
        return is_visible(self.pixels, self.nearest, s.min_pixels, s.visibility_distance)

    def check_spec(self, spec: RoomSpec) -> None:
        """Raise :class:`CacheError` unless this cache was built from ``spec`` (same content hash)."""
        check_attrs(self.file, self.path, self.settings, spec)

    def __enter__(self) -> RoomCache:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def category_column(self, category: str) -> int:
        try:
            return self.categories.index(category)
        except ValueError:
            raise KeyError(f"{self.path}: category {category!r} not reachable in room {self.room}; "
                           f"present: {self.categories}") from None

    def rgb(self, state: int) -> np.ndarray:
        return self._frame(self._rgb, state)

    def depth(self, state: int) -> np.ndarray:
        return dequantise_depth(self._frame(self._depth, state))

    def _frame(self, dataset: h5py.Dataset, state: int) -> np.ndarray:
        try:
            return dataset[state]
        except OSError as err:  # h5py reports a failed checksum (or decompression) as "filter returned failure"
            raise CacheError(self.path, f"{dataset.name} of room {self.room}, state {state}, is damaged ({err})",
                             rebuild_hint(self.path, self.room)) from err

    def check_frames(self, block: int = BLOCK) -> list[str]:
        """Read every frame chunk (so HDF5 checks each Fletcher-32 checksum); the problems found, one per frame."""
        problems = []
        for name, ds in (("rgb", self._rgb), ("depth", self._depth)):
            for start in range(0, ds.shape[0], block):
                stop = min(start + block, ds.shape[0])
                try:
                    ds[start:stop]
                except OSError:  # find which frames of the block
                    for s in range(start, stop):
                        try:
                            ds[s]
                        except OSError as err:
                            problems.append(f"frames/{name} state {s} is damaged ({err})")
        return problems

    def close(self) -> None:
        self.file.close()
