import numpy as np
import pybullet as p
import pytest

from acrg_bullet.config import HORIZONS_DEG
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.graph import StateGraph, build_state_graph, reachable_cells, room_graph, sweep_free
from acrg_bullet.sim.grid import AgentProbe
from acrg_bullet.sim.states import DONE, MOVE_AHEAD, ROTATIONS, State, apply, state_key
from acrg_bullet.sim.world import connect, load_room


def random_cells(rng, n=40, size=8):
    flat = rng.choice(size * size, n, replace=False)
    return [(int(k % size) - 2, int(k // size) - 3) for k in flat]


def reference(cells, can_move, horizons=HORIZONS_DEG):
    """Slow per-state transitions: {state: [(next state or None, failed)] * 6}."""
    out = {}
    cellset = set(cells)
    for i, j in cells:
        for r in ROTATIONS:
            for h in horizons:
                s = State(i, j, r, h)
                row = []
                for a in range(6):
                    t = apply(s, a, horizons)
                    if a == MOVE_AHEAD and not ((t.i, t.j) in cellset and can_move((i, j), (t.i, t.j))):
                        t = s
                    row.append((t, t == s))
                out[s] = row
    return out


@pytest.mark.parametrize("seed", range(4))
def test_build_matches_reference(seed):
    rng = np.random.default_rng(seed)
    cells = random_cells(rng)
    blocked = {frozenset(map(tuple, rng.choice(cells, 2))) for _ in range(30)}
    calls = []

    def can_move(a, b):
        calls.append(frozenset((a, b)))
        return frozenset((a, b)) not in blocked

    g = build_state_graph(cells, can_move)
    assert len(calls) == len(set(calls))  # once per unordered pair
    ref = reference(cells, can_move)
    assert g.n_states == len(ref) == len(cells) * len(ROTATIONS) * len(HORIZONS_DEG)
    assert [tuple(s) for s in g.states.tolist()] == sorted(ref)  # lexicographic order
    for k in range(g.n_states):
        s = g.state(k)
        for a in range(DONE):
            t, failed = ref[s][a]
            assert g.state(g.next_state[k, a]) == t and g.failed[k, a] == failed, (s, a)
        assert g.next_state[k, DONE] == -1 and not g.failed[k, DONE]
        assert g.index(s) == k == g.index(state_key(s)) and g.key(k) == state_key(s)
    e = g.edges()
    assert len(e) == g.n_edges == int((~g.failed[:, :DONE]).sum())
    assert (e[:, 0] != e[:, 2]).all()  # successful actions change the state
    assert (g.next_state[e[:, 0], e[:, 1]] == e[:, 2]).all()
    assert np.array_equal(g.cells, np.array(sorted(cells)))


def test_order_and_determinism_do_not_depend_on_input_order():
    rng = np.random.default_rng(0)
    cells = random_cells(rng)
    a = build_state_graph(cells, lambda x, y: True)
    b = build_state_graph(cells[::-1], lambda x, y: True)
    for k, v in a.to_arrays().items():
        assert np.array_equal(v, b.to_arrays()[k])


def test_arrays_round_trip_and_errors():
    g = build_state_graph([(0, 0), (0, 1), (1, 1)], lambda a, b: True)
    h = StateGraph.from_arrays({k: np.array(v) for k, v in g.to_arrays().items()})
    assert np.array_equal(h.next_state, g.next_state) and np.array_equal(h.failed, g.failed)
    assert h.horizons == g.horizons and h.keys() == g.keys()
    arrays = g.to_arrays()
    with pytest.raises(ValueError, match="missing"):
        StateGraph.from_arrays({k: v for k, v in arrays.items() if k != "failed"})
    with pytest.raises(ValueError, match="format"):
        StateGraph.from_arrays({**arrays, "format": np.array(99)})
    with pytest.raises(ValueError, match="shapes"):
        StateGraph.from_arrays({**arrays, "failed": arrays["failed"][:, :5]})
    bad = arrays["next_state"].copy()
    bad[0, 0] = 10_000
    with pytest.raises(ValueError, match="outside"):
        StateGraph.from_arrays({**arrays, "next_state": bad})
    with pytest.raises(KeyError, match="not in the graph"):
        g.index(State(5, 5, 0, 0))


def test_sweep_catches_a_corner_between_free_cells():
    client = connect()
    try:
        half = [0.03, 0.03, 0.5]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        p.createMultiBody(0, col, -1, [0.25, 0.0, 0.5], physicsClientId=client)  # a post by cell (1, 0)
        probe = AgentProbe(client)
        assert not probe.blocked(0.0, 0.0, set()) and not probe.blocked(0.25, 0.25, set())
        assert not sweep_free(probe, (0, 0), (1, 1), set())  # the diagonal clips the post
        assert sweep_free(probe, (0, 0), (0, 1), set())
        assert sweep_free(probe, (0, 1), (1, 1), set())
        g = build_state_graph([(0, 0), (0, 1), (1, 1)], lambda a, b: sweep_free(probe, a, b, set()))
        k = g.index(State(0, 0, 45, 0))
        assert g.step(k, MOVE_AHEAD) == (k, False)
        k = g.index(State(0, 0, 0, 0))
        assert g.step(k, MOVE_AHEAD) == (g.index(State(0, 1, 0, 0)), True)
    finally:
        p.disconnect(client)


def test_real_room_graph():
    spec = load_spec("Bathroom_01")
    client = connect()
    try:
        room = load_room(spec, client)
        n_bodies = p.getNumBodies(physicsClientId=client)
        g = room_graph(room)
        assert p.getNumBodies(physicsClientId=client) == n_bodies  # the probe is removed
        cells = reachable_cells(room)
        assert [tuple(c) for c in g.cells.tolist()] == cells
        assert g.n_states == 16 * len(cells)
        assert not g.failed[:, 1:3].any()  # rotations always succeed
        fail = g.failed[:, MOVE_AHEAD].mean()
        assert 0.02 < fail < 0.6, fail  # walls block some moves, not most
        # a move either leaves the cell by its heading's step or fails in place
        for k in range(0, g.n_states, 7):
            s, (t, ok) = g.state(k), g.step(k, MOVE_AHEAD)
            assert (g.state(t) == apply(s, MOVE_AHEAD)) if ok else t == k
    finally:
        p.disconnect(client)
