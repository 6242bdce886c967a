"""Checks a room must pass before it is accepted (all on the loaded PyBullet room).

* no two bodies interpenetrate by more than ``MAX_PENETRATION``;
* every body with a parent rests on it;
* the walkable cells form one 4-connected region of at least ``MIN_WALKABLE_CELLS``;
* every target instance is seen, unobstructed, from camera height at a walkable cell within
  ``VISIBILITY_DISTANCE`` of the camera.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import pybullet as p

from acrg_bullet.config import (
    CAMERA_HEIGHT,
    MAX_PENETRATION,
    MIN_WALKABLE_CELLS,
    TARGET_CATEGORIES,
    VISIBILITY_DISTANCE,
)
from acrg_bullet.grid import Cell, cell_xy, components, walkable_cells
from acrg_bullet.world import LoadedRoom

WALK_ON = ("Rug",)  # kinds the agent walks over


@dataclass
class CheckReport:
    penetrations: list[tuple[str, str, float]] = field(default_factory=list)
    unsupported: list[str] = field(default_factory=list)
    walkable: list[Cell] = field(default_factory=list)
    n_components: int = 0
    unseen_targets: list[str] = field(default_factory=list)
    seen_from: dict[str, int] = field(default_factory=dict)  # target id -> number of cells

    @property
    def failures(self) -> list[str]:
        out = [f"{a} and {b} interpenetrate by {d * 100:.1f} cm" for a, b, d in self.penetrations]
        out += [f"{b} does not rest on its receptacle" for b in self.unsupported]
        if self.n_components != 1:
            out.append(f"walkable area in {self.n_components} pieces")
        if len(self.walkable) < MIN_WALKABLE_CELLS:
            out.append(f"only {len(self.walkable)} walkable cells (< {MIN_WALKABLE_CELLS})")
        out += [f"target {t} not visible from any walkable cell" for t in self.unseen_targets]
        return out

    @property
    def ok(self) -> bool:
        return not self.failures


def penetrations(room: LoadedRoom) -> list[tuple[str, str, float]]:
    """Pairs of bodies overlapping deeper than ``MAX_PENETRATION`` (walls and floor included)."""
    c = room.client
    names = room.names
    out = []
    for a, b in itertools.combinations(sorted(room.uids.values()), 2):
        na, nb = names[a], names[b]
        if na in room.structure and nb in room.structure:
            continue
        pts = p.getClosestPoints(a, b, 0.0, physicsClientId=c)
        if pts:
            depth = -min(pt[8] for pt in pts)
            if depth > MAX_PENETRATION:
                out.append((na, nb, round(depth, 4)))
    return out


def unsupported(room: LoadedRoom, tol: float = 0.01) -> list[str]:
    """Bodies with a parent that do not touch it."""
    c = room.client
    return [b.id for b in room.spec.bodies if b.parent is not None
            and not p.getClosestPoints(room.uids[b.id], room.uids[b.parent], tol, physicsClientId=c)]


def sample_points(room: LoadedRoom, body_id: str) -> list[tuple[float, float, float]]:
    """Points on a body to aim rays at: its AABB centre and the centres of its top and side faces."""
    lo, hi = p.getAABB(room.uids[body_id], physicsClientId=room.client)
    cx, cy, cz = ((a + b) / 2 for a, b in zip(lo, hi))
    hx, hy, hz = ((b - a) / 2 * 0.8 for a, b in zip(lo, hi))
    return [(cx, cy, cz), (cx, cy, cz + hz), (cx + hx, cy, cz), (cx - hx, cy, cz),
            (cx, cy + hy, cz), (cx, cy - hy, cz)]


def visible_from(room: LoadedRoom, cells: list[Cell], targets: list[str]) -> dict[str, int]:
    """For each target, the number of walkable cells whose camera sees it within range."""
    c = room.client
    rays_from, rays_to, owners = [], [], []
    for t in targets:
        pts = sample_points(room, t)
        tx, ty = pts[0][0], pts[0][1]
        for cell in cells:
            x, y = cell_xy(cell)
            if math.hypot(x - tx, y - ty) > VISIBILITY_DISTANCE + 0.5:
                continue
            eye = (x, y, CAMERA_HEIGHT)
            for pt in pts:
                dist = math.dist(eye, pt)
                if dist <= VISIBILITY_DISTANCE + 0.3:
                    # aim through the point and on to the visibility range: the first body hit
                    # within range must be the target (aiming only *at* a point can end in air)
                    k = VISIBILITY_DISTANCE / max(dist, 1e-6)
                    rays_from.append(eye)
                    rays_to.append(tuple(e + (q - e) * k for e, q in zip(eye, pt)))
                    owners.append((t, cell))
    seen: dict[str, set[Cell]] = {t: set() for t in targets}
    for start in range(0, len(rays_from), 4000):
        hits = p.rayTestBatch(rays_from[start:start + 4000], rays_to[start:start + 4000], physicsClientId=c)
        for (t, cell), hit in zip(owners[start:start + 4000], hits):
            if hit[0] == room.uids[t]:
                seen[t].add(cell)
    return {t: len(s) for t, s in seen.items()}


def check_room(room: LoadedRoom) -> CheckReport:
    """Run every check on a loaded room."""
    spec = room.spec
    rep = CheckReport()
    rep.penetrations = penetrations(room)
    rep.unsupported = unsupported(room)
    walk_on = [b.id for b in spec.bodies if b.kind in WALK_ON]
    cells = walkable_cells(room, walk_on)
    comps = components(cells)
    rep.walkable = cells
    rep.n_components = len(comps)
    targets = [b.id for b in spec.bodies if b.kind in TARGET_CATEGORIES]
    rep.seen_from = visible_from(room, cells, targets)
    rep.unseen_targets = [t for t, n in rep.seen_from.items() if n == 0]
    return rep
