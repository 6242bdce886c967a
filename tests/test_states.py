import math

import pytest

from acrg_bullet.config import HORIZONS_DEG
from acrg_bullet.sim.render import heading
from acrg_bullet.sim.states import (
    DONE,
    LOOK_DOWN,
    LOOK_UP,
    MOVE_AHEAD,
    ROTATE_LEFT,
    ROTATE_RIGHT,
    ROTATIONS,
    State,
    apply,
    move_delta,
    parse_key,
    state_key,
)


def test_move_delta_follows_thor_headings():
    expected = {0: (0, 1), 45: (1, 1), 90: (1, 0), 135: (1, -1), 180: (0, -1), 225: (-1, -1),
                270: (-1, 0), 315: (-1, 1)}
    assert {r: move_delta(r) for r in ROTATIONS} == expected
    for r in ROTATIONS:  # the camera looks where the agent moves
        hx, hy = heading(r)
        di, dj = move_delta(r)
        assert (di, dj) == (round(hx / max(abs(hx), abs(hy))), round(hy / max(abs(hx), abs(hy))))
    with pytest.raises(ValueError, match="rotation 30"):
        move_delta(30)


def test_apply_actions():
    s = State(2, 3, 0, 0)
    assert apply(s, MOVE_AHEAD) == State(2, 4, 0, 0)
    assert apply(State(2, 3, 135, 30), MOVE_AHEAD) == State(3, 2, 135, 30)
    assert apply(s, ROTATE_RIGHT) == State(2, 3, 45, 0)  # clockwise from above
    assert apply(s, ROTATE_LEFT) == State(2, 3, 315, 0)
    assert apply(s, LOOK_DOWN) == State(2, 3, 0, 30)
    assert apply(s, LOOK_UP) == s  # fails: already level
    assert apply(State(2, 3, 0, 30), LOOK_UP) == s
    assert apply(State(2, 3, 0, 30), LOOK_DOWN) == State(2, 3, 0, 30)
    assert apply(s, DONE) is None
    with pytest.raises(ValueError, match="action 6"):
        apply(s, 6)
    # eight right turns come back; a left undoes a right
    t = s
    for _ in range(8):
        t = apply(t, ROTATE_RIGHT)
    assert t == s and apply(apply(s, ROTATE_RIGHT), ROTATE_LEFT) == s


def test_key_round_trip():
    assert state_key(State(5, 2, 90, 30)) == "1.25|0.50|90|30"
    assert state_key(State(-3, 0, 315, 0)) == "-0.75|0.00|315|0"
    for s in [State(i, j, r, h) for i in (-2, 0, 7) for j in (-1, 4) for r in ROTATIONS for h in HORIZONS_DEG]:
        assert parse_key(state_key(s)) == s
    assert math.isclose(float(state_key(State(41, 0, 0, 0)).split("|")[0]), 10.25)


@pytest.mark.parametrize("key, msg", [
    ("1.00|2.00|90", "expected 'x|z|rotation|horizon'"),
    ("a|2.00|90|0", "expected numbers"),
    ("1.10|2.00|90|0", "off the 0.25 m grid"),
    ("1.00|2.00|30|0", "rotation 30"),
    ("1.00|2.00|90|60", "horizon 60"),
])
def test_parse_key_errors(key, msg):
    with pytest.raises(ValueError, match=msg):
        parse_key(key)
