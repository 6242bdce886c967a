"""Agent states on the grid and what each action does to them, ignoring obstacles (SPEC 1).

A state is a cell ``(i, j)`` (world ``(i * GRID_SIZE, j * GRID_SIZE)``), a THOR rotation in
``{0, 45, ..., 315}`` (0 faces world +y, 90 faces +x, clockwise seen from above) and a horizon in
``HORIZONS_DEG`` (0 level, 30 looking down). Keys follow AI2-THOR's ``"x|z|rotation|horizon"``
where THOR's z is our world y.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from acrg_bullet.config import ACTIONS, GRID_SIZE, HORIZONS_DEG, ROTATION_STEP_DEG

ROTATIONS: tuple[int, ...] = tuple(range(0, 360, ROTATION_STEP_DEG))
MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT, LOOK_UP, LOOK_DOWN, DONE = range(6)
assert ACTIONS[DONE] == "Done" and ACTIONS[MOVE_AHEAD] == "MoveAhead" and ACTIONS[LOOK_DOWN] == "LookDown"


class State(NamedTuple):
    """Grid indices, rotation (degrees) and horizon (degrees, positive looks down)."""

    i: int
    j: int
    rotation: int
    horizon: int


def move_delta(rotation: int) -> tuple[int, int]:
    """Cell step ``(di, dj)`` of a MoveAhead at ``rotation``; diagonals change both indices."""
    check_rotation(rotation)
    a = math.radians(rotation)
    return round(math.sin(a)), round(math.cos(a))


def check_rotation(rotation: int) -> None:
    if rotation not in ROTATIONS:
        raise ValueError(f"rotation {rotation!r} not one of {ROTATIONS}")


def check_horizon(horizon: int, horizons: tuple[int, ...] = HORIZONS_DEG) -> None:
    if horizon not in horizons:
        raise ValueError(f"horizon {horizon!r} not one of {horizons}")


def apply(state: State, action: int, horizons: tuple[int, ...] = HORIZONS_DEG) -> State | None:
    """The state an action leads to when nothing blocks it.

    A LookUp at the top horizon or a LookDown at the bottom one returns ``state`` unchanged
    (the caller marks it failed); a MoveAhead returns the target cell whether or not it is free.

    Returns:
        The next state, or None for Done (terminal, not an edge).
    """
    i, j, rot, hor = state
    if action == MOVE_AHEAD:
        di, dj = move_delta(rot)
        return State(i + di, j + dj, rot, hor)
    if action == ROTATE_LEFT:
        return State(i, j, (rot - ROTATION_STEP_DEG) % 360, hor)
    if action == ROTATE_RIGHT:
        return State(i, j, (rot + ROTATION_STEP_DEG) % 360, hor)
    if action in (LOOK_UP, LOOK_DOWN):
        k = horizons.index(hor) + (1 if action == LOOK_DOWN else -1)
        return State(i, j, rot, horizons[k]) if 0 <= k < len(horizons) else state
    if action == DONE:
        return None
    raise ValueError(f"action {action!r} not an index into {ACTIONS}")


def state_key(state: State) -> str:
    """THOR-style key ``"x|z|rot|hor"``, e.g. ``"1.25|0.50|90|30"``."""
    i, j, rot, hor = state
    return f"{i * GRID_SIZE:.2f}|{j * GRID_SIZE:.2f}|{int(rot):d}|{int(hor):d}"


def parse_key(key: str, horizons: tuple[int, ...] = HORIZONS_DEG) -> State:
    """Inverse of :func:`state_key`; raises ``ValueError`` naming the bad part."""
    parts = key.split("|") if isinstance(key, str) else []
    if len(parts) != 4:
        raise ValueError(f"state key {key!r}: expected 'x|z|rotation|horizon'")
    try:
        x, z, rot, hor = float(parts[0]), float(parts[1]), int(parts[2]), int(parts[3])
    except ValueError:
        raise ValueError(f"state key {key!r}: expected numbers 'x|z|rotation|horizon'") from None
    i, j = round(x / GRID_SIZE), round(z / GRID_SIZE)
    if abs(i * GRID_SIZE - x) > 1e-6 or abs(j * GRID_SIZE - z) > 1e-6:
        raise ValueError(f"state key {key!r}: position off the {GRID_SIZE} m grid")
    check_rotation(rot)
    check_horizon(hor, horizons)
    return State(int(i), int(j), rot, hor)
