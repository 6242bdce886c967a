"""The directed state graph of a room: an edge per successful action (SPEC 1, 3).

States are every (reachable cell, rotation, horizon), enumerated in lexicographic
``(i, j, rotation, horizon)`` order, so index ``c * R * H + r * H + h`` is cell ``c`` (sorted),
rotation ``ROTATIONS[r]`` and horizon ``horizons[h]``. The graph is two arrays:

* ``next_state[n, 6]`` (int32): the index after each action. A failed action maps to the same
  index; Done (column 5) is terminal and holds -1.
* ``failed[n, 6]`` (bool): the action was refused (MoveAhead into an obstacle or off the
  reachable grid, LookUp at the top horizon, LookDown at the bottom); Done is never failed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from acrg_bullet.config import ACTIONS, HORIZONS_DEG
from acrg_bullet.sim.grid import AgentProbe, Cell, cell_xy, components, walk_on_ids, walkable_cells
from acrg_bullet.sim.states import DONE, LOOK_DOWN, LOOK_UP, MOVE_AHEAD, ROTATIONS, State, apply, parse_key, state_key
from acrg_bullet.sim.world import LoadedRoom

SWEEP_STEP = 0.05  # metres between collision probes along a move
N_ACTIONS = len(ACTIONS)
GRAPH_FORMAT = 1


@dataclass(frozen=True, eq=False)
class StateGraph:
    """States and transitions of one room (see the module docstring for the conventions)."""

    states: np.ndarray  # int32 [n, 4]: i, j, rotation, horizon
    next_state: np.ndarray  # int32 [n, 6]
    failed: np.ndarray  # bool [n, 6]
    horizons: tuple[int, ...] = HORIZONS_DEG

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def n_edges(self) -> int:
        return int((~self.failed[:, :DONE]).sum())

    @cached_property
    def cells(self) -> np.ndarray:
        """Reachable cells ``int32 [c, 2]``, sorted."""
        return np.unique(self.states[:, :2], axis=0).astype(np.int32)

    @cached_property
    def _index(self) -> dict[State, int]:
        return {State(*map(int, s)): k for k, s in enumerate(self.states)}

    def index(self, state: State | str) -> int:
        """Index of a state (or its key); ``KeyError`` naming it when it is not in the graph."""
        if isinstance(state, str):
            state = parse_key(state, self.horizons)
        try:
            return self._index[State(*state)]
        except KeyError:
            raise KeyError(f"state {state_key(state)!r} not in the graph (unreachable)") from None

    def state(self, index: int) -> State:
        return State(*map(int, self.states[index]))

    def key(self, index: int) -> str:
        return state_key(self.state(index))

    def keys(self) -> list[str]:
        return [state_key(State(*map(int, s))) for s in self.states]

    def step(self, index: int, action: int) -> tuple[int, bool]:
        """``(next index, success)``; Done gives ``(-1, True)``."""
        return int(self.next_state[index, action]), not bool(self.failed[index, action])

    def edges(self) -> np.ndarray:
        """``int32 [m, 3]`` rows ``(source, action, target)`` of the successful non-Done actions,
        ordered by source then action."""
        src, act = np.nonzero(~self.failed[:, :DONE])
        return np.stack([src, act, self.next_state[src, act]], axis=1).astype(np.int32)

    def to_arrays(self) -> dict[str, np.ndarray]:
        """Plain arrays for a cache (HDF5 datasets); :meth:`from_arrays` reads them back."""
        return {"format": np.array(GRAPH_FORMAT, dtype=np.int32), "states": self.states,
                "next_state": self.next_state, "failed": self.failed,
                "horizons": np.asarray(self.horizons, dtype=np.int32)}

    @classmethod
    def from_arrays(cls, arrays: Mapping[str, np.ndarray]) -> StateGraph:
        """Rebuild from :meth:`to_arrays`; ``ValueError`` naming the bad array."""
        missing = [k for k in ("format", "states", "next_state", "failed", "horizons") if k not in arrays]
        if missing:
            raise ValueError(f"state graph arrays: missing {missing}")
        fmt = int(np.asarray(arrays["format"]))
        if fmt != GRAPH_FORMAT:
            raise ValueError(f"state graph arrays: format {fmt}, expected {GRAPH_FORMAT}")
        states = np.asarray(arrays["states"], dtype=np.int32)
        nxt = np.asarray(arrays["next_state"], dtype=np.int32)
        failed = np.asarray(arrays["failed"], dtype=bool)
        n = len(states)
        if states.shape != (n, 4) or nxt.shape != (n, N_ACTIONS) or failed.shape != (n, N_ACTIONS):
            raise ValueError(f"state graph arrays: shapes states {states.shape}, next_state {nxt.shape}, "
                             f"failed {failed.shape}; expected (n, 4), (n, {N_ACTIONS}), (n, {N_ACTIONS})")
        if n and (nxt[:, :DONE].min() < 0 or nxt[:, :DONE].max() >= n or (nxt[:, DONE] != -1).any()):
            raise ValueError(f"state graph arrays: next_state holds indices outside 0..{n - 1} "
                             "(or Done is not -1)")
        horizons = tuple(int(h) for h in np.asarray(arrays["horizons"]).ravel())
        return cls(states, nxt, failed, horizons)


def build_state_graph(cells: Iterable[Cell], can_move: Callable[[Cell, Cell], bool],
                      horizons: tuple[int, ...] = HORIZONS_DEG) -> StateGraph:
    """The state graph over ``cells``.

    Args:
        cells: the reachable cells.
        can_move: ``can_move(a, b)`` says whether the agent sweeps freely from cell ``a`` to the
            neighbouring reachable cell ``b``; called once per unordered pair (symmetric).
        horizons: camera horizons, increasing (LookDown goes to the next one).

    Returns:
        The graph; a MoveAhead succeeds only into a reachable cell ``can_move`` allows.
    """
    cells = sorted(set((int(i), int(j)) for i, j in cells))
    cell_index = {c: k for k, c in enumerate(cells)}
    n_rot, n_hor = len(ROTATIONS), len(horizons)
    states = np.array([(i, j, r, h) for i, j in cells for r in ROTATIONS for h in horizons],
                      dtype=np.int32).reshape(-1, 4)
    n = len(states)
    idx = np.arange(n, dtype=np.int32)
    c_of, r_of, h_of = idx // (n_rot * n_hor), (idx // n_hor) % n_rot, idx % n_hor
    nxt = np.empty((n, N_ACTIONS), dtype=np.int32)
    failed = np.zeros((n, N_ACTIONS), dtype=bool)
    base = c_of * n_rot * n_hor
    nxt[:, 1] = base + ((r_of - 1) % n_rot) * n_hor + h_of  # RotateLeft
    nxt[:, 2] = base + ((r_of + 1) % n_rot) * n_hor + h_of  # RotateRight
    for action, dh in ((LOOK_UP, -1), (LOOK_DOWN, 1)):
        ok = (h_of + dh >= 0) & (h_of + dh < n_hor)
        nxt[:, action] = np.where(ok, idx + dh, idx)
        failed[:, action] = ~ok
    nxt[:, DONE] = -1
    move_target = np.empty((len(cells), n_rot), dtype=np.int64)  # target cell index or -1
    allowed: dict[frozenset[Cell], bool] = {}
    for c, cell in enumerate(cells):
        for r, rot in enumerate(ROTATIONS):
            i, j, _, _ = apply(State(*cell, rot, horizons[0]), MOVE_AHEAD, horizons)
            t = cell_index.get((i, j), -1)
            if t >= 0:
                pair = frozenset((cell, (i, j)))
                if pair not in allowed:
                    allowed[pair] = bool(can_move(cell, (i, j)))
                t = t if allowed[pair] else -1
            move_target[c, r] = t
    t = move_target[c_of, r_of]
    nxt[:, MOVE_AHEAD] = np.where(t >= 0, t * n_rot * n_hor + r_of * n_hor + h_of, idx)
    failed[:, MOVE_AHEAD] = t < 0
    return StateGraph(states, nxt, failed, tuple(horizons))


def sweep_free(probe: AgentProbe, a: Cell, b: Cell, ignore: set[int], step: float = SWEEP_STEP) -> bool:
    """Whether the agent cylinder passes from cell ``a`` to ``b`` without touching anything.

    Probes the points strictly between the two cells every ``step`` metres or closer (the
    cells themselves are walkable already); on diagonals this catches corners the two end
    cells clear.
    """
    (x0, y0), (x1, y1) = cell_xy(a), cell_xy(b)
    n = max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / step - 1e-9))
    for k in range(1, n):
        t = k / n
        if probe.blocked(x0 + t * (x1 - x0), y0 + t * (y1 - y0), ignore):
            return False
    return True


def reachable_cells(room: LoadedRoom, walk_on: Iterable[str] | None = None) -> list[Cell]:
    """Walkable cells of the 4-connected component holding most cells (sorted)."""
    walk_on = walk_on_ids(room) if walk_on is None else list(walk_on)
    comps = components(walkable_cells(room, walk_on))
    return comps[0] if comps else []


def room_graph(room: LoadedRoom, walk_on: Iterable[str] | None = None,
               horizons: tuple[int, ...] = HORIZONS_DEG, step: float = SWEEP_STEP) -> StateGraph:
    """Build the state graph of a loaded room (rugs are walked over unless ``walk_on`` says else)."""
    walk_on = walk_on_ids(room) if walk_on is None else list(walk_on)
    cells = reachable_cells(room, walk_on)
    if not cells:
        raise ValueError(f"room {room.spec.name}: no walkable cell; expected at least one")
    ignore = {room.uids["Floor"], room.uids["Ceiling"]} | {room.uids[n] for n in walk_on}
    probe = AgentProbe(room.client)
    try:
        return build_state_graph(cells, lambda a, b: sweep_free(probe, a, b, ignore, step), horizons)
    finally:
        probe.remove()
