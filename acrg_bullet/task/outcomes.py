"""How an evaluated episode ended: the failure modes behind a success rate.

Every record (:class:`~acrg_bullet.task.metrics.EpisodeResult`) ends in one of :data:`OUTCOMES`,
read from its last action and last state against the room's cache:

* ``success``: a Done where the success rule holds;
* ``stop_near``: a wrong Done at most ``near`` moves (path-table distance) from a success state: a
  near miss, usually a Done one step early or facing slightly off;
* ``stop_seen``: a wrong Done farther away, with an instance of the target in view (any pixel of it
  in the frame): the agent saw the target and misjudged its distance;
* ``stop_unseen``: a wrong Done farther away with no instance of the target in view: a stop the frame
  does not explain (memory, or the wrong object);
* ``step_limit``: no Done before the evaluation's step limit.

Measured on the mini test split, the split between the last three is what tells a reactive policy
from a recurrent one that stops by habit (``docs/log/2026-12-13-first-test-table.md``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np

from acrg_bullet.data.cache import CacheSettings, RoomCache, cache_path
from acrg_bullet.sim.states import DONE
from acrg_bullet.task.metrics import EpisodeResult

OUTCOMES = ("success", "stop_near", "stop_seen", "stop_unseen", "step_limit")
NEAR_MOVES = 2  # a wrong Done within this many moves of a success state is a near miss


def episode_outcome(record: EpisodeResult, cache: RoomCache, near: int = NEAR_MOVES) -> str:
    """The outcome (one of :data:`OUTCOMES`) of one recorded episode in its room's cache.

    Raises:
        ValueError: the record has no trajectory and actions (hand-built), or its room is not the cache's.
        KeyError: its target is not one of the cache's categories (the message names the cache).
    """
    if not record.actions or not record.trajectory:
        raise ValueError(f"episode {record.episode_id}: no actions and states recorded; outcomes need them")
    if record.room != cache.room:
        raise ValueError(f"episode {record.episode_id} is in room {record.room}, the cache is {cache.room}'s")
    if record.success:
        return "success"
    if record.actions[-1] != DONE:
        return "step_limit"
    state = cache.graph.index(record.trajectory[-1])
    distance = int(cache.dist[state, cache.category_column(record.target)])
    if 0 <= distance <= near:
        return "stop_near"
    of_target = np.array([k == record.target for k in cache.kinds])
    in_view = bool((np.asarray(cache.pixels[state])[of_target] > 0).any())
    return "stop_seen" if in_view else "stop_unseen"


def outcome_fractions(records: Iterable[EpisodeResult], cache_of: Callable[[str], RoomCache],
                      near: int = NEAR_MOVES) -> dict[str, float]:
    """The fraction of ``records`` in each outcome (all of :data:`OUTCOMES`, summing to 1), and ``n``.

    Args:
        records: evaluated episodes (with trajectories and actions).
        cache_of: room name -> its cache (e.g. a :class:`RoomCaches`, or a dict's ``__getitem__``).
        near: see :func:`episode_outcome`.
    """
    counts, n = Counter(), 0
    for r in records:
        counts[episode_outcome(r, cache_of(r.room), near)] += 1
        n += 1
    return {**{k: counts[k] / n if n else float("nan") for k in OUTCOMES}, "n": n}


class RoomCaches:
    """Room name -> its opened cache, opened on first use and all closed on exit (a context manager).

    Args:
        root: the preset's cache folder (``<data>/<preset>``).
        settings: the preset's cache settings (checked against each cache's stamps); None skips the check.
    """

    def __init__(self, root: Path | str, settings: CacheSettings | None = None):
        self._root = Path(root)
        self._settings = settings
        self._open: dict[str, RoomCache] = {}

    def __call__(self, room: str) -> RoomCache:
        if room not in self._open:
            self._open[room] = RoomCache(cache_path(self._root, room), self._settings)
        return self._open[room]

    def __enter__(self) -> RoomCaches:
        return self

    def __exit__(self, *exc) -> None:
        for c in self._open.values():
            c.close()
        self._open = {}
