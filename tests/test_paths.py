from collections import deque

import numpy as np
import pytest

from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.sim.graph import StateGraph
from acrg_bullet.sim.paths import distances, optimal_actions, path_table
from acrg_bullet.sim.states import DONE
from acrg_bullet.sim.visibility import VisibilityTable


def random_graph(rng, n=60, p_fail=0.4):
    nxt = rng.integers(0, n, size=(n, 6)).astype(np.int32)
    failed = rng.random((n, 6)) < p_fail
    idx = np.arange(n)
    nxt[failed] = np.broadcast_to(idx[:, None], (n, 6))[failed]
    failed |= nxt == idx[:, None]  # a self-loop is a failed action
    nxt[:, DONE], failed[:, DONE] = -1, False
    return StateGraph(np.zeros((n, 4), np.int32), nxt, failed)


def forward_bfs(g, start, goal):
    """Slow reference: actions from ``start`` to the nearest goal, -1 if none."""
    seen, queue = {start: 0}, deque([start])
    while queue:
        s = queue.popleft()
        if goal[s]:
            return seen[s]
        for a in range(DONE):
            t = int(g.next_state[s, a])
            if not g.failed[s, a] and t not in seen:
                seen[t] = seen[s] + 1
                queue.append(t)
    return -1


@pytest.mark.parametrize("seed", range(8))
def test_distances_and_actions_match_reference(seed):
    rng = np.random.default_rng(seed)
    g = random_graph(rng, n=int(rng.integers(5, 80)), p_fail=float(rng.uniform(0.2, 0.8)))
    goal = rng.random(g.n_states) < 0.08
    d = distances(g, goal)
    assert d.dtype == np.int32
    assert d.tolist() == [forward_bfs(g, s, goal) for s in range(g.n_states)]
    assert np.array_equal(d, distances(g, np.flatnonzero(goal)))  # indices work as well
    act = optimal_actions(g, d)
    assert act.dtype == np.int8
    for s in range(g.n_states):
        if d[s] < 0:
            assert act[s] == -1
            continue
        if d[s] == 0:
            assert act[s] == DONE
        else:  # lowest index among actions one step closer
            best = [a for a in range(DONE) if not g.failed[s, a] and d[g.next_state[s, a]] == d[s] - 1]
            assert act[s] == best[0]
        k, steps = s, 0
        while act[k] != DONE:
            k, steps = int(g.next_state[k, act[k]]), steps + 1
        assert goal[k] and steps == d[s]


def test_no_goal_and_errors():
    g = random_graph(np.random.default_rng(0), n=10)
    d = distances(g, np.zeros(10, bool))
    assert (d == -1).all() and (optimal_actions(g, d) == -1).all()
    with pytest.raises(ValueError, match="goal mask shape"):
        distances(g, np.zeros(9, bool))
    with pytest.raises(ValueError, match="outside"):
        distances(g, np.array([10]))


def test_path_table():
    rng = np.random.default_rng(3)
    g = random_graph(rng, n=50)
    goals = {"Sink": rng.random(50) < 0.1, "Bowl": np.zeros(50, bool)}
    t = path_table(g, goals)
    assert t.categories == ("Bowl", "Sink")
    assert np.array_equal(t.distances("Sink"), distances(g, goals["Sink"]))
    assert t.unreachable_fraction()["Bowl"] == 1.0
    assert t.unreachable_fraction()["Sink"] == pytest.approx((t.distances("Sink") < 0).mean())
    lo = t.l_opt("Sink")
    assert np.array_equal(lo[t.distances("Sink") >= 0], t.distances("Sink")[t.distances("Sink") >= 0] + 1)
    with pytest.raises(KeyError, match="Toaster"):
        t.distances("Toaster")


def test_real_room_end_to_end(tiny_data):
    """Graph, visibility and paths of a real room, as the cache build made them (every state rendered once):
    the stored paths are the ones its visibility implies, and each reaches a state where its goal is visible."""
    cache = RoomCache(cache_path(tiny_data / "tiny", "Bathroom_01"))
    try:
        g, s = cache.graph, cache.settings
        vis = VisibilityTable(tuple(cache.instances), cache.pixels, cache.boxes, cache.mean_depth, cache.nearest,
                              s.min_pixels, s.visibility_distance)
        goals = vis.goals(dict(zip(cache.instances, cache.kinds)))
        stored_dist, stored_actions, categories = cache.dist, cache.actions, cache.categories
    finally:
        cache.close()
    assert set(goals) == {"CellPhone", "GarbageCan", "LightSwitch", "Sink"}
    table = path_table(g, goals)
    assert list(table.categories) == categories
    assert np.array_equal(table.dist, stored_dist) and np.array_equal(table.actions, stored_actions)
    for cat, frac in table.unreachable_fraction().items():
        assert goals[cat].any() and frac < 0.1, (cat, frac)
        d, act = table.distances(cat), table.actions[:, table.column(cat)]
        for start in np.flatnonzero(d >= 0)[::5]:
            k, steps = int(start), 0
            while act[k] != DONE:
                k, ok = g.step(k, int(act[k]))
                assert ok
                steps += 1
            assert goals[cat][k] and steps == d[start]
