"""The reachable-position grid: cells on a 0.25 m lattice where the agent's cylinder fits.

Cells are integer pairs ``(i, j)`` at world position ``(i * GRID_SIZE, j * GRID_SIZE)``; rooms
have their vertices on the lattice, so the grid lines up with the walls.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

import numpy as np
import pybullet as p

from acrg_bullet.config import AGENT_HEIGHT, AGENT_RADIUS, GRID_SIZE
from acrg_bullet.roomspec.catalog import WALK_ON_KINDS
from acrg_bullet.roomspec.geometry import inside_with_margin
from acrg_bullet.sim.world import LoadedRoom

Cell = tuple[int, int]
FLOOR_CLEARANCE = 0.05  # the cylinder starts this high: rugs and thresholds do not block


def cell_xy(cell: Cell) -> tuple[float, float]:
    return cell[0] * GRID_SIZE, cell[1] * GRID_SIZE


def walk_on_ids(room: LoadedRoom) -> list[str]:
    """Ids of the bodies the agent walks over (rugs)."""
    return [b.id for b in room.spec.bodies if b.kind in WALK_ON_KINDS]


def candidate_cells(polygon) -> list[Cell]:
    """Lattice cells inside the polygon at least one agent radius from every wall."""
    xs = [v[0] for v in polygon]
    ys = [v[1] for v in polygon]
    i0, i1 = int(np.floor(min(xs) / GRID_SIZE)), int(np.ceil(max(xs) / GRID_SIZE))
    j0, j1 = int(np.floor(min(ys) / GRID_SIZE)), int(np.ceil(max(ys) / GRID_SIZE))
    return [(i, j) for j in range(j0, j1 + 1) for i in range(i0, i1 + 1)
            if inside_with_margin(polygon, i * GRID_SIZE, j * GRID_SIZE, AGENT_RADIUS)]


class AgentProbe:
    """A collision-only cylinder used to test where the agent fits."""

    def __init__(self, client: int):
        self.client = client
        length = AGENT_HEIGHT - FLOOR_CLEARANCE
        shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=AGENT_RADIUS, height=length,
                                       physicsClientId=client)
        self.z = FLOOR_CLEARANCE + length / 2
        self.uid = p.createMultiBody(0, shape, -1, [0, 0, -10], physicsClientId=client)

    def blocked(self, x: float, y: float, ignore: set[int]) -> bool:
        c = self.client
        p.resetBasePositionAndOrientation(self.uid, [x, y, self.z], [0, 0, 0, 1], physicsClientId=c)
        lo = [x - AGENT_RADIUS, y - AGENT_RADIUS, FLOOR_CLEARANCE]
        hi = [x + AGENT_RADIUS, y + AGENT_RADIUS, AGENT_HEIGHT]
        near = {u for u, _ in (p.getOverlappingObjects(lo, hi, physicsClientId=c) or ())}
        for uid in near - ignore - {self.uid}:
            if p.getClosestPoints(self.uid, uid, 0.0, physicsClientId=c):
                return True
        return False

    def remove(self) -> None:
        p.removeBody(self.uid, physicsClientId=self.client)


def walkable_cells(room: LoadedRoom, walk_on: Iterable[str] = ()) -> list[Cell]:
    """Cells where the agent stands free of every body but the floor and ``walk_on`` ones (rugs)."""
    ignore = {room.uids["Floor"], room.uids["Ceiling"]} | {room.uids[n] for n in walk_on}
    probe = AgentProbe(room.client)
    try:
        return [c for c in candidate_cells(room.spec.polygon) if not probe.blocked(*cell_xy(c), ignore)]
    finally:
        probe.remove()


def components(cells: Iterable[Cell]) -> list[list[Cell]]:
    """4-connected components, largest first (ties broken by the smallest cell)."""
    todo = set(cells)
    comps = []
    for start in sorted(todo):
        if start not in todo:
            continue
        todo.discard(start)
        comp, queue = [start], deque([start])
        while queue:
            i, j = queue.popleft()
            for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
                if n in todo:
                    todo.discard(n)
                    comp.append(n)
                    queue.append(n)
        comps.append(sorted(comp))
    comps.sort(key=lambda c: (-len(c), c[0]))
    return comps
