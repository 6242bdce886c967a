"""Episodes: random ones for training, fixed versioned files for val and test (SPEC 1-2).

An episode is a room, a target category, a start state and the start's shortest length
``L_opt`` (actions including Done). Starts are reachable states from which the target is not
already visible (``L_opt >= 2``) where the room allows; the rotation is drawn uniformly first,
then the cell. Training starts at horizon 0; val and test episodes start half at horizon 0 and
half at 30 (a balanced shuffle per room). Categories go round robin per room, in a seeded order.

**Frozen episode files.** The val/test episodes are the benchmark, and they depend on what the
caches say is visible (the renderer), so they are not regenerated from each user's caches: a
maintainer freezes them once (``acrg-bench build-scenes --preset P --freeze-episodes``) into the
committed folder ``episodes/<preset>/episodes_{val,test}.json`` (found like ``assets/`` and
``scenes/``, :func:`episodes_dir`). A frozen file's header ``made_from`` records what it was made
from (:func:`~acrg_bullet.data.dataset.provenance`). ``build-scenes`` then copies the frozen files
into the data folder after checking every episode against the user's caches
(:func:`check_episodes`) and writes the check report ``<data>/<preset>/episodes_check.json``; the
val/test env refuses episodes that the report calls mismatching unless told otherwise
(:func:`evaluation_check`). Files without ``made_from`` (generated, or written before it existed)
read as before.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from acrg_bullet.config import SPLITS, TARGET_CATEGORIES, parse_room_name
from acrg_bullet.roomspec.folders import PACKAGED, data_folder
from acrg_bullet.roomspec.io import DataFileError, atomic_write
from acrg_bullet.sim.graph import StateGraph
from acrg_bullet.sim.paths import PathTable
from acrg_bullet.sim.states import ROTATIONS, parse_key

EPISODES_FORMAT = "acrg-episodes"
EPISODES_VERSION = 1  # the header field ``made_from`` is optional, so frozen files are still version 1
SAMPLER_VERSION = 1  # of make_episodes: bump it when a change would draw other episodes from the same tables
EPISODES_ENV = "ACRG_EPISODES_DIR"
EVAL_SPLITS = ("val", "test")
CHECK_REPORT = "episodes_check.json"  # beside the episode files in <data>/<preset>/
CHECK_FORMAT = "acrg-episodes-check"
CHECK_VERSION = 1
ALLOW_FLAG = "allow_episode_mismatch"  # the ObjectNavEnv keyword that accepts mismatching episodes
SPECS_PROBLEM = "made from other room specs than your scenes': "
MIN_L_OPT = 2  # a start where the target is already visible teaches nothing
START_HORIZONS: dict[str, tuple[int, ...]] = {"train": (0,), "val": (0, 30), "test": (0, 30)}
if TYPE_CHECKING:
    from acrg_bullet.data.cache import RoomCache

PAPER_EPISODES_PER_ROOM = 50  # 250 per room type and split over 5 rooms

log = logging.getLogger(__name__)


class EpisodeFileError(DataFileError):
    """An episode file that is missing, malformed, truncated or of another version.

    ``EpisodeFileError(path, problem)`` names the command that rewrites the file: for
    ``<data>/<preset>/episodes_<split>.json``, ``build-scenes`` of that preset.
    """

    def __init__(self, path: str | Path, problem: str, remedy: str | None = None):
        super().__init__(path, problem, rewrite_hint(Path(path)) if remedy is None else remedy)


def rewrite_hint(path: Path) -> str:
    if path.name.startswith("episodes_"):
        return (f"rewrite it with `acrg-bench build-scenes --preset {path.parent.name}` "
                f"(or `acrg-bench verify --preset {path.parent.name} --repair`)")
    return "regenerate the episode file"


@dataclass(frozen=True)
class Episode:
    episode_id: str
    room: str
    target: str
    start: str  # state key "x|z|rotation|horizon"
    l_opt: int  # shortest length in actions, the final Done included


@dataclass(frozen=True, eq=False)
class RoomTable:
    """What episodes need of one room: its graph, per category the distances (paths.distances),
    and per category the number of instances (training draws targets in proportion)."""

    room: str
    graph: StateGraph
    distances: Mapping[str, np.ndarray]
    instances: Mapping[str, int] = field(default_factory=dict)

    @classmethod
    def from_paths(cls, room: str, graph: StateGraph, paths: PathTable,
                   instances: Mapping[str, int] | None = None) -> RoomTable:
        return cls(room, graph, {c: paths.distances(c) for c in paths.categories}, dict(instances or {}))

    @classmethod
    def from_cache(cls, cache: RoomCache) -> RoomTable:
        """The table of a built room cache (its graph, distance columns and instance counts)."""
        counts = {c: sum(k == c for k in cache.kinds) for c in cache.categories}
        return cls(cache.room, cache.graph, {c: cache.dist[:, j] for j, c in enumerate(cache.categories)}, counts)

    def categories(self) -> list[str]:
        """Categories present with at least one reachable goal, sorted."""
        return sorted(c for c, d in self.distances.items() if (np.asarray(d) >= 0).any())


def _room_rng(seed: int, room: str, salt: int = 0) -> np.random.Generator:
    """A generator per room that does not depend on which other rooms are in the list."""
    return np.random.default_rng([int(seed), zlib.crc32(room.encode()), salt])


def _starts(table: RoomTable, category: str, horizon: int, min_l_opt: int) -> list[np.ndarray]:
    """Candidate start indices per rotation (horizon ``horizon``, ``L_opt >= min_l_opt``)."""
    g = table.graph
    d = np.asarray(table.distances[category])
    ok = (g.states[:, 3] == horizon) & (d + 1 >= min_l_opt) & (d >= 0)
    return [np.flatnonzero(ok & (g.states[:, 2] == r)) for r in ROTATIONS]


def _draw_start(rng: np.random.Generator, by_rot: list[np.ndarray]) -> int | None:
    """Rotation uniform among those with a candidate, then a uniform candidate."""
    rots = [k for k, c in enumerate(by_rot) if len(c)]
    if not rots:
        return None
    cand = by_rot[rots[rng.integers(len(rots))]]
    return int(cand[rng.integers(len(cand))])


def _episode(eid: str, table: RoomTable, category: str, index: int) -> Episode:
    d = int(np.asarray(table.distances[category])[index])
    return Episode(eid, table.room, category, table.graph.key(index), d + 1)


class TrainingSampler:
    """Random training episodes: room uniform, target by instance count, start at horizon 0.

    Args:
        rooms: the train rooms.
        seed: seeds the sampler's own ``numpy`` generator.
        min_l_opt: starts need at least this ``L_opt`` (targets with no such start are skipped).
    """

    def __init__(self, rooms: Sequence[RoomTable], seed: int, min_l_opt: int = MIN_L_OPT):
        self.rng = np.random.default_rng(seed)
        self.rooms = list(rooms)
        self.count = 0
        self._choices = []  # per room: (categories, weights, starts per category)
        for t in self.rooms:
            cats, weights, starts = [], [], []
            for c in t.categories():
                by_rot = _starts(t, c, 0, min_l_opt)
                if any(len(s) for s in by_rot):
                    cats.append(c)
                    weights.append(max(1, int(t.instances.get(c, 1))))
                    starts.append(by_rot)
            if not cats:
                raise ValueError(f"room {t.room}: no target category has a start with L_opt >= {min_l_opt}")
            w = np.asarray(weights, dtype=float)
            self._choices.append((cats, w / w.sum(), starts))
        if not self.rooms:
            raise ValueError("no training rooms; expected at least one RoomTable")

    def sample(self, room: str | None = None, target: str | None = None) -> Episode:
        """A random episode; ``room`` and ``target`` fix those draws (``ValueError`` naming a bad one)."""
        if room is None:
            r = int(self.rng.integers(len(self.rooms)))
        else:
            names = [t.room for t in self.rooms]
            if room not in names:
                raise ValueError(f"room {room!r} is not one of the sampler's rooms {names}")
            r = names.index(room)
        cats, weights, starts = self._choices[r]
        if target is None:
            k = int(self.rng.choice(len(cats), p=weights))
        elif target not in TARGET_CATEGORIES:
            raise ValueError(f"unknown target category {target!r}; expected one of {TARGET_CATEGORIES}")
        elif target not in cats:
            raise ValueError(f"target {target!r} has no start in room {self.rooms[r].room}; expected one of {cats}")
        else:
            k = cats.index(target)
        index = _draw_start(self.rng, starts[k])
        self.count += 1
        return _episode(f"train_{self.count:08d}", self.rooms[r], cats[k], index)


def make_episodes(room_tables: Sequence[RoomTable], n_per_room: int, seed: int, split: str,
                  min_l_opt: int = MIN_L_OPT) -> list[Episode]:
    """Fixed episodes for ``split``: ``n_per_room`` per room, deterministic in ``seed``.

    Categories go round robin (a seeded order per room); start horizons are balanced over
    ``START_HORIZONS[split]``; a (target, start) pair is not repeated while unused ones remain;
    where no start has ``L_opt >= min_l_opt`` any reachable start is taken.
    """
    if split not in START_HORIZONS:
        raise ValueError(f"split {split!r}; expected one of {tuple(START_HORIZONS)}")
    if n_per_room < 1:
        raise ValueError(f"n_per_room {n_per_room}; expected at least 1")
    out = []
    for table in room_tables:
        cats = table.categories()
        if not cats:
            raise ValueError(f"room {table.room}: no reachable target category")
        rng = _room_rng(seed, table.room)
        order = [cats[k] for k in rng.permutation(len(cats))]
        horizons = rng.permutation(np.resize(START_HORIZONS[split], n_per_room))
        used: set[tuple[str, int]] = set()
        for k in range(n_per_room):
            cat, hor = order[k % len(order)], int(horizons[k])
            index = None
            for min_l in (min_l_opt, 1):
                by_rot = [np.array([s for s in c if (cat, s) not in used], dtype=np.int64)
                          for c in _starts(table, cat, hor, min_l)]
                index = _draw_start(rng, by_rot)
                if index is None:  # all used: allow repeats before lowering the bar
                    index = _draw_start(rng, _starts(table, cat, hor, min_l))
                if index is not None:
                    break
            if index is None:
                raise ValueError(f"room {table.room}: no reachable start at horizon {hor} for {cat}")
            used.add((cat, index))
            out.append(_episode(f"{split}_{table.room}_{k:03d}", table, cat, index))
    return out


def save_episodes(path: str | Path, episodes: Sequence[Episode], split: str, seed: int | None = None,
                  made_from: Mapping | None = None) -> None:
    """Write an episode file atomically (temp file + rename); ``made_from`` is a frozen file's provenance header."""
    if split not in SPLITS:
        raise ValueError(f"split {split!r}; expected one of {SPLITS}")
    data: dict = {"format": EPISODES_FORMAT, "version": EPISODES_VERSION, "split": split, "seed": seed}
    if made_from is not None:
        data["made_from"] = dict(made_from)
    data.update(count=len(episodes), episodes=[asdict(e) for e in episodes])
    atomic_write(Path(path), json.dumps(data, indent=1) + "\n")


_FIELDS = {"episode_id": str, "room": str, "target": str, "start": str, "l_opt": int}


def _check_episode(path: Path, k: int, e: object) -> Episode:
    where = f"episodes[{k}]"
    if not isinstance(e, dict) or set(e) != set(_FIELDS):
        raise EpisodeFileError(path, f"{where}: expected an object with fields {sorted(_FIELDS)}")
    for name, typ in _FIELDS.items():
        if not isinstance(e[name], typ) or isinstance(e[name], bool):
            raise EpisodeFileError(path, f"{where}: field {name!r} = {e[name]!r}; expected {typ.__name__}")
    try:
        parse_room_name(e["room"])
        parse_key(e["start"])
    except ValueError as err:
        raise EpisodeFileError(path, f"{where}: {err}") from None
    if e["target"] not in TARGET_CATEGORIES:
        raise EpisodeFileError(path, f"{where}: target {e['target']!r} not a target category")
    if e["l_opt"] < 1:
        raise EpisodeFileError(path, f"{where}: l_opt {e['l_opt']}; expected >= 1")
    return Episode(**e)


@dataclass(frozen=True)
class EpisodeFile:
    """An episode file as read: its episodes, header and text (what a copy writes and a digest covers)."""

    path: Path
    split: str
    seed: int | None
    episodes: list[Episode]
    made_from: dict | None  # a frozen file's provenance (None: generated, or written before frozen files)
    text: str

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()


def load_episodes(path: str | Path, split: str | None = None) -> list[Episode]:
    """Read and check an episode file; ``EpisodeFileError`` naming the file and the bad field."""
    return load_episode_file(path, split).episodes


def load_episode_file(path: str | Path, split: str | None = None) -> EpisodeFile:
    """:func:`load_episodes` with the header and text (:class:`EpisodeFile`)."""
    path = Path(path)
    try:
        text = path.read_bytes().decode()
    except FileNotFoundError:
        raise EpisodeFileError(path, "no such episode file") from None
    except UnicodeDecodeError as err:
        raise EpisodeFileError(path, f"not valid UTF-8 text, so not an episode file ({err})") from None
    except OSError as err:
        raise EpisodeFileError(path, f"cannot be read ({err})") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        # save_episodes ends every file with "}\n": a valid start with no end is a cut-off file
        cut = text.lstrip().startswith("{") and not text.rstrip().endswith("}")
        what = f"truncated ({len(text.encode())} bytes; not valid JSON: {err})" if cut else f"not valid JSON ({err})"
        raise EpisodeFileError(path, what) from None
    if not isinstance(data, dict) or data.get("format") != EPISODES_FORMAT:
        raise EpisodeFileError(path, f"field 'format': expected {EPISODES_FORMAT!r}")
    if data.get("version") != EPISODES_VERSION:
        raise EpisodeFileError(path, f"field 'version' = {data.get('version')!r}; expected {EPISODES_VERSION} "
                                     f"(episode file format version)")
    if split is not None and data.get("split") != split:
        raise EpisodeFileError(path, f"field 'split' = {data.get('split')!r}; expected {split!r}")
    eps = data.get("episodes")
    if not isinstance(eps, list) or data.get("count") != len(eps):
        raise EpisodeFileError(path, "field 'episodes': expected a list of 'count' episodes")
    out = [_check_episode(path, k, e) for k, e in enumerate(eps)]
    ids = [e.episode_id for e in out]
    if len(set(ids)) != len(ids):
        dup = next(i for i in ids if ids.count(i) > 1)
        raise EpisodeFileError(path, f"episode id {dup!r} appears twice")
    made_from = data.get("made_from")
    if made_from is not None and not (isinstance(made_from, dict) and isinstance(made_from.get("rooms", {}), dict)):
        raise EpisodeFileError(path, "field 'made_from': expected an object (with 'rooms' an object per room)")
    return EpisodeFile(path, str(data.get("split")), data.get("seed"), out, made_from, text)


# --- frozen episode files, their check against a user's caches, and the check report ---------------


def episodes_dir(override: str | os.PathLike | None = None) -> Path:
    """The frozen episode files' folder: ``override``, ``$ACRG_EPISODES_DIR``, the checkout's or the packaged
    ``episodes/`` (:mod:`acrg_bullet.roomspec.folders`); one subfolder per preset."""
    return data_folder("episodes", EPISODES_ENV, override)


def frozen_paths(preset: str, override: str | os.PathLike | None = None) -> dict[str, Path] | None:
    """``{split: path}`` of the preset's frozen val/test files, or None when the preset has none.

    A preset with one of the two files is returned too, so that reading the other names it as missing.
    A preset with ``frozen_from`` (``demo``) takes that preset's files.
    """
    folder = episodes_dir(override) / _frozen_owner(preset)
    paths = {s: folder / f"episodes_{s}.json" for s in EVAL_SPLITS}
    return paths if any(p.is_file() for p in paths.values()) else None


def _frozen_owner(preset: str) -> str:
    """The preset whose ``episodes/`` subfolder holds ``preset``'s frozen files."""
    from acrg_bullet.data.presets import PRESETS

    known = PRESETS.get(preset)
    return (known.frozen_from if known is not None else None) or preset


def freeze_folder(preset: str, override: str | os.PathLike | None = None) -> Path:
    """Where ``--freeze-episodes`` writes the preset's files; refuses the copy inside an installed package,
    and a preset that takes another's frozen files."""
    if _frozen_owner(preset) != preset:
        raise ValueError(f"preset {preset!r} takes the frozen episodes of preset {_frozen_owner(preset)!r}; "
                         f"freeze that one (--preset {_frozen_owner(preset)})")
    root = episodes_dir(override)
    if root.resolve() == (PACKAGED / "episodes").resolve():
        raise ValueError(f"{root}: the frozen episodes inside the installed package are not written; freeze into "
                         f"a checkout's episodes/ folder (--episodes-dir DIR or ${EPISODES_ENV})")
    return root / preset


@dataclass(frozen=True)
class EpisodeMismatch:
    """An episode that a room's cache contradicts.

    ``problem``: ``start`` (not a state of the room's graph), ``target`` (no path table for it),
    ``unreachable`` (from the start) or ``l_opt`` (the path tables give another ``L_opt``);
    ``recomputed_l_opt`` is None unless the tables give one.
    """

    episode_id: str
    room: str
    target: str
    start: str
    stored_l_opt: int
    recomputed_l_opt: int | None
    problem: str

    def message(self) -> str:
        e = self
        return {"start": f"{e.episode_id}: start {e.start} is not a state of {e.room}'s graph",
                "target": f"{e.episode_id}: target {e.target} has no path table in {e.room}",
                "unreachable": f"{e.episode_id}: target {e.target} is unreachable from start {e.start}",
                "l_opt": f"{e.episode_id}: stored L_opt {e.stored_l_opt}, the cache's path tables give "
                         f"{e.recomputed_l_opt}"}[e.problem]


def check_episodes(episodes: Sequence[Episode], tables: Mapping[str, RoomTable]) -> tuple[list[EpisodeMismatch],
                                                                                          set[str]]:
    """Each episode against its room's table: the start is a state of the graph and ``L_opt`` is the
    tables' (distance + 1). Returns the mismatches, in episode order, and the rooms with no table (unchecked)."""
    out, unchecked = [], set()
    for e in episodes:
        table = tables.get(e.room)
        if table is None:
            unchecked.add(e.room)
            continue

        def bad(problem: str, recomputed: int | None = None, e: Episode = e) -> None:
            out.append(EpisodeMismatch(e.episode_id, e.room, e.target, e.start, e.l_opt, recomputed, problem))

        try:
            index = table.graph.index(e.start)
        except (KeyError, ValueError):
            bad("start")
            continue
        if e.target not in table.distances:
            bad("target")
            continue
        d = int(np.asarray(table.distances[e.target])[index])
        if d < 0:
            bad("unreachable")
        elif d + 1 != e.l_opt:
            bad("l_opt", d + 1)
    return out, unchecked


def check_frozen_split(frozen: EpisodeFile, rooms: Sequence[str], tables: Mapping[str, RoomTable],
                       current: Mapping, episodes_per_room: int) -> dict:
    """The check report's entry for one split: ``frozen`` against the user's caches.

    Args:
        frozen: the frozen file.
        rooms: the preset's rooms of the split.
        tables: their tables, from the user's caches.
        current: what the user's caches were made from, in the shape of a frozen header (``provenance``).
        episodes_per_room: the preset's.

    Returns:
        ``frozen`` (its path), ``episodes``, ``mismatching`` (episodes), ``mismatches`` (one object per
        mismatching episode: room, episode_id, target, start, stored_l_opt, recomputed_l_opt, problem),
        ``problems`` (what differs in what the file was made from: other room specs, other cache settings,
        another count), ``other_specs`` (room, frozen_spec_hash, spec_hash), ``renderer`` (frozen, yours).
    """
    made = frozen.made_from or {}
    problems: list[str] = []
    other_specs = []
    made_rooms, now_rooms = made.get("rooms", {}), current.get("rooms", {})
    for r in rooms:
        want, have = (made_rooms.get(r) or {}).get("spec_hash"), (now_rooms.get(r) or {}).get("spec_hash")
        if made and want != have:
            other_specs.append({"room": r, "frozen_spec_hash": want, "spec_hash": have})
    if other_specs:
        problems.append(other_specs_problem(other_specs))
    if made:
        for key in ("cache_settings", "episodes_per_room", "seed", "sampler_version"):
            if key in made and made[key] != current.get(key):
                problems.append(f"made with {key} {made[key]!r}; yours is {current.get(key)!r}")
    outside = sorted({e.room for e in frozen.episodes} - set(rooms))
    if outside:
        problems.append(f"has episodes of rooms {outside}, which are not {frozen.split} rooms of the preset")
    want = episodes_per_room * len(rooms)
    if len(frozen.episodes) != want:
        problems.append(f"has {len(frozen.episodes)} episodes; the preset has {want} ({episodes_per_room} per room)")
    mismatches, _ = check_episodes(frozen.episodes, tables)
    entry = {"frozen": str(frozen.path), "frozen_sha256": frozen.sha256, "episodes": len(frozen.episodes),
             "mismatching": len(mismatches), "problems": problems,
             "other_specs": other_specs, "renderer": {"frozen": made.get("renderer"), "yours": current.get("renderer")},
             "caches": {r: (now_rooms.get(r) or {}).get("cache_stamp") for r in rooms},
             "mismatches": [asdict(m) for m in mismatches]}
    if not made:
        entry["note"] = "no 'made_from' header: the room specs and settings it was made from are unchecked"
    return entry


def other_specs_problem(other_specs: Sequence[Mapping]) -> str:
    """The problem line of a frozen set made from other room specs than the user's scenes."""
    return SPECS_PROBLEM + ", ".join(f"{o['room']} (frozen from spec {str(o['frozen_spec_hash'])[:12]}, your "
                                     f"scenes' spec is {str(o['spec_hash'])[:12]})" for o in other_specs)


def check_report_path(root: Path) -> Path:
    return Path(root) / CHECK_REPORT


def write_check_report(root: Path, preset: str, splits: Mapping[str, dict]) -> dict:
    """Write ``<root>/episodes_check.json`` (atomically); returns the report."""
    report = {"format": CHECK_FORMAT, "version": CHECK_VERSION, "preset": preset,
              "ok": all(not s["mismatching"] and not s["problems"] for s in splits.values()),
              "mismatching": sum(s["mismatching"] for s in splits.values()), "splits": dict(splits)}
    atomic_write(check_report_path(root), json.dumps(report, indent=1) + "\n")
    return report


def read_check_report(root: Path) -> dict | None:
    """The check report of ``root`` (None if there is none); :class:`EpisodeFileError` if it is unreadable."""
    path = check_report_path(root)
    try:
        report = json.loads(path.read_text())
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise EpisodeFileError(path, f"episode check report cannot be read ({err})",
                               f"rewrite it with `acrg-bench build-scenes --preset {path.parent.name}`") from None
    if not isinstance(report, dict) or report.get("format") != CHECK_FORMAT or report.get("version") != CHECK_VERSION:
        raise EpisodeFileError(path, f"not an episode check report of version {CHECK_VERSION}",
                               f"rewrite it with `acrg-bench build-scenes --preset {path.parent.name}`")
    return report


def report_lines(report: Mapping, root: Path | None = None, limit: int | None = None) -> list[str]:
    """Human lines for a check report: per split a summary, its problems, then one line per mismatching episode."""
    lines = []
    for split, s in report["splits"].items():
        verdict = "ok" if not s["mismatching"] and not s["problems"] else "MISMATCH"
        rend = s.get("renderer", {})
        lines.append(f"episodes {split}: {verdict}: {s['episodes']} frozen episodes from {s['frozen']}, "
                     f"{s['mismatching']} mismatching your caches (frozen from {rend.get('frozen')} renders, "
                     f"yours {rend.get('yours')})")
        lines += [f"  PROBLEM frozen set: {p}" for p in s["problems"]]
        if s.get("note"):
            lines.append(f"  note: {s['note']}")
        shown = s["mismatches"] if limit is None else s["mismatches"][:limit]
        for m in shown:
            lines.append(f"  MISMATCH {m['room']} {EpisodeMismatch(**m).message()}")
        if len(shown) < len(s["mismatches"]):
            lines.append(f"  ... and {len(s['mismatches']) - len(shown)} more")
    if not report["ok"] and root is not None:
        lines.append(f"episodes: the report is {check_report_path(root)}; evaluation on these episodes is refused "
                     f"unless ObjectNavEnv(..., {ALLOW_FLAG}=True)")
    return lines


class EpisodeMismatchError(DataFileError):
    """Evaluation refused: the check report says the frozen episodes do not match the caches."""


def evaluation_check(root: Path, preset: str, file: EpisodeFile, stamps: Mapping[str, str], allow: bool = False,
                     override: str | os.PathLike | None = None) -> dict:
    """What the val/test env records about its episodes (``ObjectNavEnv.episode_check``), refusing a mismatch.

    Args:
        root: ``<data>/<preset>``.
        preset: the preset's name.
        file: the episode file the env loaded (``<root>/episodes_<split>.json``).
        stamps: the env's rooms, each with its cache's ``content_stamp``.
        allow: evaluate even on mismatching episodes (``allow_episode_mismatch``; recorded).
        override: the frozen episodes' folder (default :func:`episodes_dir`).

    Returns:
        ``status`` (``ok``; ``mismatch`` or ``stale`` when allowed; ``unchecked``: the preset has frozen files
        but ``root`` has no report; ``generated``: the preset has no frozen files), ``report``, ``episodes``,
        ``mismatching`` (of the env's rooms), ``problems``, ``renderer``, ``frozen``, ``allow_episode_mismatch``
        and ``overridden`` (the flag let a refused set through).

    Raises:
        EpisodeMismatchError: naming the report, the number of mismatching episodes and the flag.
    """
    path = check_report_path(root)
    split = file.split
    n = sum(e.room in stamps for e in file.episodes)  # the env's episodes
    out = {"status": "ok", "report": str(path), "split": split, "episodes": n, "mismatching": 0,
           "problems": [], "renderer": None, "frozen": None, ALLOW_FLAG: bool(allow), "overridden": False}
    report = read_check_report(root)
    if report is None:
        if frozen_paths(preset, override) is None:
            return {**out, "status": "generated", "report": None}
        log.warning("%s: no episode check report, so the episodes in %s are not checked against the frozen set of "
                    "preset %s; rerun `acrg-bench build-scenes --preset %s`", path, root, preset, preset)
        return {**out, "status": "unchecked", "report": None}
    entry = report.get("splits", {}).get(split)
    stale = []
    if entry is None:
        stale.append(f"it has no {split} entry")
    else:
        if entry.get("frozen_sha256") != file.sha256:
            stale.append(f"{file.path} is not the file it checked")
        moved = sorted(r for r, st in stamps.items() if entry.get("caches", {}).get(r) != st)
        if moved:
            stale.append(f"the caches of {', '.join(moved)} changed since")
    if stale:
        why = "; ".join(stale)
        problem = f"the episode check report is out of date ({why})"
        out.update(status="stale", problems=[problem])
        return _refuse_or_record(path, out, allow, problem, f"rerun `acrg-bench build-scenes --preset {preset}`")
    mine = [m for m in entry["mismatches"] if m["room"] in stamps]
    problems = [p for p in entry["problems"] if not p.startswith(SPECS_PROBLEM)]  # other specs: only the env's rooms
    other = [o for o in entry.get("other_specs", []) if o["room"] in stamps]
    if other:
        problems.insert(0, other_specs_problem(other))
    out.update(mismatching=len(mine), problems=problems, renderer=entry.get("renderer"), frozen=entry.get("frozen"))
    if not mine and not problems:
        return out
    out["status"] = "mismatch"
    shown = "; ".join(f"{m['room']} {EpisodeMismatch(**m).message()}" for m in mine[:3])
    problem = (f"{len(mine)} of the {n} frozen {split} episodes mismatch your caches"
               + (f" ({shown}{'; ...' if len(mine) > 3 else ''})" if mine else "")
               + (f"; frozen set: {'; '.join(problems)}" if problems else ""))
    return _refuse_or_record(path, out, allow, problem, "the report lists every one")


def _refuse_or_record(path: Path, out: dict, allow: bool, problem: str, remedy: str) -> dict:
    flag = f"pass {ALLOW_FLAG}=True to ObjectNavEnv to evaluate on them anyway (recorded in env.episode_check)"
    if not allow:
        raise EpisodeMismatchError(path, f"evaluation refused: {problem}", f"{remedy}; {flag}")
    log.warning("%s: %s; evaluating anyway (%s=True)", path, problem, ALLOW_FLAG)
    return {**out, "overridden": True}
