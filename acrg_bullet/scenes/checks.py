"""Checks a room must pass before it is accepted (all on the loaded PyBullet room).

* no two bodies interpenetrate by more than ``MAX_PENETRATION``;
* every body with a parent rests on it;
* the walkable cells form one 4-connected region of at least ``MIN_WALKABLE_CELLS``;
* every target instance is visible by the success rule (enough pixels, nearest pixel within
  ``VISIBILITY_DISTANCE``) in a rendered frame from some walkable cell, heading and horizon.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import pybullet as p

from acrg_bullet.config import (
    HORIZONS_DEG,
    MAX_PENETRATION,
    MIN_WALKABLE_CELLS,
    TARGET_CATEGORIES,
    VISIBILITY_DISTANCE,
)
from acrg_bullet.sim.grid import Cell, cell_xy, components, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import render, view_matrix
from acrg_bullet.sim.visibility import min_pixels, ray_factors
from acrg_bullet.sim.world import LoadedRoom

CHECK_SIZE = 128  # frame size of the visibility check
CHECK_PIXEL_MARGIN = 2.0  # the check asks for this many times the minimum pixel count
CHECK_DISTANCE_MARGIN = 0.1  # metres inside the visibility distance



@dataclass
class CheckReport:
    penetrations: list[tuple[str, str, float]] = field(default_factory=list)
    unsupported: list[str] = field(default_factory=list)
    walkable: list[Cell] = field(default_factory=list)
    n_components: int = 0
    unseen_targets: list[str] = field(default_factory=list)
    seen_from: dict[str, int] = field(default_factory=dict)  # target id -> 1 when some state sees it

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


def _views_towards(x: float, y: float, tx: float, ty: float) -> list[int]:
    """The two 45-degree headings closest to the direction from (x, y) to (tx, ty), nearest first."""
    ang = math.degrees(math.atan2(tx - x, ty - y)) % 360
    near = int(round(ang / 45)) * 45 % 360
    other = (near + 45) % 360 if (ang - near) % 360 < 180 else (near - 45) % 360
    return [near, other]


def visible_from(room: LoadedRoom, cells: list[Cell], targets: list[str]) -> dict[str, int]:
    """For each target, 1 when some state (walkable cell, heading, horizon) sees it, else 0.

    "Sees" is the success rule itself, measured on a rendered frame at ``CHECK_SIZE`` px with a
    margin (twice the minimum pixel count, nearest pixel at least ``CHECK_DISTANCE_MARGIN`` inside
    the visibility distance), so that the offline caches at any preset resolution agree. Cells are
    tried nearest first and the search stops at the first view that sees the target.
    """
    c = room.client
    rays = ray_factors(CHECK_SIZE, CHECK_SIZE)
    need_px = CHECK_PIXEL_MARGIN * min_pixels(CHECK_SIZE)
    out = {}
    for t in targets:
        uid = room.uids[t]
        lo, hi = p.getAABB(uid, physicsClientId=c)
        tx, ty = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2
        reach = VISIBILITY_DISTANCE + 0.5 * math.hypot(hi[0] - lo[0], hi[1] - lo[1])
        near = sorted((math.hypot(cell_xy(k)[0] - tx, cell_xy(k)[1] - ty), k) for k in cells)
        out[t] = 0
        for dist, cell in near:
            if dist > reach or out[t]:
                break
            x, y = cell_xy(cell)
            for rot in _views_towards(x, y, tx, ty):
                for hor in HORIZONS_DEG:
                    frame = render(c, view_matrix(x, y, rot, hor), CHECK_SIZE)
                    mask = frame.seg == uid
                    if mask.sum() >= need_px and (frame.depth * rays)[mask].min() <= \
                            VISIBILITY_DISTANCE - CHECK_DISTANCE_MARGIN:
                        out[t] = 1
                        break
                if out[t]:
                    break
    return out


def check_room(room: LoadedRoom) -> CheckReport:
    """Run every check on a loaded room."""
    spec = room.spec
    rep = CheckReport()
    rep.penetrations = penetrations(room)
    rep.unsupported = unsupported(room)
    cells = walkable_cells(room, walk_on_ids(room))
    comps = components(cells)
    rep.walkable = cells
    rep.n_components = len(comps)
    targets = [b.id for b in spec.bodies if b.kind in TARGET_CATEGORIES]
    rep.seen_from = visible_from(room, cells, targets)
    rep.unseen_targets = [t for t, n in rep.seen_from.items() if n == 0]
    return rep
