"""Shortest paths to a target category: one multi-source reverse BFS per category (SPEC 3).

``distances`` counts the actions before the final Done, so ``L_opt = distance + 1``. The optimal
first action breaks ties by the lowest action index; at a goal state it is Done (5).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from acrg_bullet.sim.graph import StateGraph
from acrg_bullet.sim.states import DONE

UNREACHABLE = -1


def _goal_mask(graph: StateGraph, goals: np.ndarray) -> np.ndarray:
    goals = np.asarray(goals)
    if goals.dtype == bool:
        if goals.shape != (graph.n_states,):
            raise ValueError(f"goal mask shape {goals.shape}; expected ({graph.n_states},)")
        return goals
    mask = np.zeros(graph.n_states, dtype=bool)
    if goals.size and (goals.min() < 0 or goals.max() >= graph.n_states):
        raise ValueError(f"goal indices outside 0..{graph.n_states - 1}")
    mask[goals.astype(np.int64)] = True
    return mask


def distances(graph: StateGraph, goals: np.ndarray) -> np.ndarray:
    """Actions from each state to the nearest goal state (-1 where none can be reached).

    Args:
        graph: the state graph.
        goals: bool mask over states, or an array of goal state indices.

    Returns:
        ``int32 [n_states]``.
    """
    goal = _goal_mask(graph, goals)
    edges = graph.edges()
    src, dst = edges[:, 0], edges[:, 2]
    dist = np.full(graph.n_states, UNREACHABLE, dtype=np.int32)
    dist[goal] = 0
    frontier = goal.copy()
    level = 0
    while frontier.any():
        level += 1
        hit = frontier[dst] & (dist[src] == UNREACHABLE)  # edges into the frontier from unseen states
        new = np.unique(src[hit])
        dist[new] = level
        frontier = np.zeros_like(frontier)
        frontier[new] = True
    return dist


def optimal_actions(graph: StateGraph, dist: np.ndarray) -> np.ndarray:
    """The first action of a shortest path from each state (``int8 [n_states]``).

    Lowest action index among successful actions into a state one step closer; Done at goal
    states; -1 where the goal is unreachable.
    """
    dist = np.asarray(dist)
    moves = graph.next_state[:, :DONE]
    nd = dist[moves]
    ok = ~graph.failed[:, :DONE] & (nd == (dist - 1)[:, None]) & (dist > 0)[:, None]
    out = np.where(ok.any(1), ok.argmax(1), UNREACHABLE).astype(np.int8)
    out[dist == 0] = DONE
    if (out[dist > 0] < 0).any():  # every state at distance d > 0 has a neighbour at d - 1
        raise AssertionError("distances inconsistent with the graph")
    return out


@dataclass(frozen=True, eq=False)
class PathTable:
    """Per target category of a room: distances and optimal first actions over all states."""

    categories: tuple[str, ...]
    dist: np.ndarray  # int32 [n_states, n_categories]
    actions: np.ndarray  # int8 [n_states, n_categories]

    def column(self, category: str) -> int:
        try:
            return self.categories.index(category)
        except ValueError:
            raise KeyError(f"category {category!r} not in this room; present: {self.categories}") from None

    def distances(self, category: str) -> np.ndarray:
        return self.dist[:, self.column(category)]

    def l_opt(self, category: str) -> np.ndarray:
        """Shortest episode length including Done (0 where unreachable)."""
        d = self.distances(category)
        return np.where(d >= 0, d + 1, 0).astype(np.int32)

    def unreachable_fraction(self) -> dict[str, float]:
        """Per category, the fraction of states from which no goal can be reached; a category
        unreachable from most states points to a generator bug."""
        frac = (self.dist < 0).mean(axis=0) if len(self.dist) else np.ones(len(self.categories))
        return {c: float(f) for c, f in zip(self.categories, frac)}


def path_table(graph: StateGraph, goals: Mapping[str, np.ndarray]) -> PathTable:
    """Distances and optimal actions for each category's goal mask (categories sorted)."""
    cats = tuple(sorted(goals))
    dist = np.empty((graph.n_states, len(cats)), dtype=np.int32)
    acts = np.empty((graph.n_states, len(cats)), dtype=np.int8)
    for k, c in enumerate(cats):
        dist[:, k] = distances(graph, goals[c])
        acts[:, k] = optimal_actions(graph, dist[:, k])
    return PathTable(cats, dist, acts)
