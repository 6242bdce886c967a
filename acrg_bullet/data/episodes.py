"""Episodes: random ones for training, fixed versioned files for val and test (SPEC 1-2).

An episode is a room, a target category, a start state and the start's shortest length
``L_opt`` (actions including Done). Starts are reachable states from which the target is not
already visible (``L_opt >= 2``) where the room allows; the rotation is drawn uniformly first,
then the cell. Training starts at horizon 0; val and test episodes start half at horizon 0 and
half at 30 (a balanced shuffle per room). Categories go round robin per room, in a seeded order.
"""

from __future__ import annotations

import json
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from acrg_bullet.config import SPLITS, TARGET_CATEGORIES, parse_room_name
from acrg_bullet.roomspec.io import DataFileError, atomic_write
from acrg_bullet.sim.graph import StateGraph
from acrg_bullet.sim.paths import PathTable
from acrg_bullet.sim.states import ROTATIONS, parse_key

EPISODES_FORMAT = "acrg-episodes"
EPISODES_VERSION = 1
MIN_L_OPT = 2  # a start where the target is already visible teaches nothing
START_HORIZONS: dict[str, tuple[int, ...]] = {"train": (0,), "val": (0, 30), "test": (0, 30)}
if TYPE_CHECKING:
    from acrg_bullet.data.cache import RoomCache

PAPER_EPISODES_PER_ROOM = 50  # 250 per room type and split over 5 rooms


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


def save_episodes(path: str | Path, episodes: Sequence[Episode], split: str, seed: int | None = None) -> None:
    """Write an episode file atomically (temp file + rename)."""
    if split not in SPLITS:
        raise ValueError(f"split {split!r}; expected one of {SPLITS}")
    data = {"format": EPISODES_FORMAT, "version": EPISODES_VERSION, "split": split, "seed": seed,
            "count": len(episodes), "episodes": [asdict(e) for e in episodes]}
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


def load_episodes(path: str | Path, split: str | None = None) -> list[Episode]:
    """Read and check an episode file; ``EpisodeFileError`` naming the file and the bad field."""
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
    return out
