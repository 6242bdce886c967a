"""The generator's working state: walls, placed bodies and the free-space tests between them.

Floor furniture only ever stands at yaw 0/90/180/270 degrees, so footprints are axis-aligned
rectangles ``(x0, y0, x1, y1)``. Each placed body also has a *zone*: its footprint grown by the
space it needs in front (to be reached, opened, sat on) or around (tables). A new body may not
overlap an old body's zone and vice versa; zones may overlap each other (a shared walkway).

Wall furniture that reaches into the room (wall cabinets, wall shelves, towel rails) leaves an
*overhead* rectangle with its bottom height: floor bodies and surface objects under it must stay
lower.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from acrg_bullet.config import AGENT_HEIGHT, AGENT_RADIUS, MIN_WALKABLE_CELLS
from acrg_bullet.roomspec.catalog import WALK_ON_KINDS, AssetInfo, Catalog, SurfaceInfo
from acrg_bullet.roomspec.geometry import point_in_polygon
from acrg_bullet.sim.grid import FLOOR_CLEARANCE, candidate_cells, cell_xy, components

Rect = tuple[float, float, float, float]
MIN_SURFACE_HEIGHT = 0.3  # lower shelves hide objects from a camera at 1.5 m: not used for objects
MAX_SURFACE_HEIGHT = 1.5  # nor surfaces above the camera, where what stands on them cannot be seen
FLOOR_MARGIN = 4  # estimated walkable cells kept above the minimum when an optional piece is placed
OVERHEAD_GAP = 0.03  # metres between the top of a thing and the bottom of what hangs above it


class PlacementError(RuntimeError):
    """A stage could not place what the room needs within its bounded tries."""


@dataclass(frozen=True)
class Wall:
    """Polygon edge ``index`` from ``a``; ``u`` runs along it, ``n`` points into the room."""

    index: int
    a: tuple[float, float]
    u: tuple[float, float]
    n: tuple[float, float]
    length: float

    def point(self, s: float, d: float = 0.0) -> tuple[float, float]:
        return (self.a[0] + self.u[0] * s + self.n[0] * d, self.a[1] + self.u[1] * s + self.n[1] * d)

    @property
    def yaw(self) -> float:
        """Yaw that turns an asset's back to this wall (local x along ``u``, +y along ``n``)."""
        return math.atan2(self.u[1], self.u[0])


def walls_of(polygon) -> list[Wall]:
    walls = []
    for i, (a, b) in enumerate(zip(polygon, polygon[1:] + polygon[:1])):
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dx, dy)
        u = (dx / length, dy / length)
        walls.append(Wall(i, a, u, (-u[1], u[0]), length))
    return walls


@dataclass
class Placed:
    """A body in the making: its asset, world pose (yaw only) and floor footprint."""

    id: str
    info: AssetInfo
    x: float
    y: float
    z: float
    yaw: float
    parent: str | None = None
    surface: str | None = None
    rect: Rect | None = None  # floor footprint (floor bodies only)
    zone: Rect | None = None
    dynamic: bool = False  # dropped and settled by physics
    wall: int | None = None  # the wall it stands against or hangs on
    local: Rect | None = None  # footprint in the parent's frame (surface objects)
    clutter: bool = False  # a non-target object the generator may drop when it does not settle

    @property
    def top(self) -> float:
        return self.z + self.info.bounds[1][2]

    def to_world(self, lx: float, ly: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * lx - s * ly, self.y + s * lx + c * ly


def footprint(info: AssetInfo, x: float, y: float, yaw: float) -> Rect:
    """World AABB of the asset's footprint at ``(x, y, yaw)``."""
    (x0, y0, _), (x1, y1, _) = info.bounds
    c, s = math.cos(yaw), math.sin(yaw)
    xs, ys = [], []
    for lx in (x0, x1):
        for ly in (y0, y1):
            xs.append(x + c * lx - s * ly)
            ys.append(y + s * lx + c * ly)
    return (min(xs), min(ys), max(xs), max(ys))


def grow(r: Rect, front: float, back: float, left: float, right: float, yaw: float) -> Rect:
    """Grow a footprint by margins given in the body frame (front = local +y)."""
    # local +y in world after yaw, for yaw a multiple of 90 degrees
    fx, fy = round(-math.sin(yaw)), round(math.cos(yaw))
    rx, ry = fy, -fx  # local +x
    x0, y0, x1, y1 = r
    for (dx, dy), m in (((fx, fy), front), ((-fx, -fy), back), ((rx, ry), right), ((-rx, -ry), left)):
        if dx > 0:
            x1 += m
        elif dx < 0:
            x0 -= m
        if dy > 0:
            y1 += m
        elif dy < 0:
            y0 -= m
    return (x0, y0, x1, y1)


def grow_all(r: Rect, m: float) -> Rect:
    return (r[0] - m, r[1] - m, r[2] + m, r[3] + m)


def overlap(a: Rect, b: Rect, tol: float = 1e-6) -> bool:
    return a[0] < b[2] - tol and b[0] < a[2] - tol and a[1] < b[3] - tol and b[1] < a[3] - tol


def rect_in_polygon(poly, r: Rect, margin: float = 0.0) -> bool:
    x0, y0, x1, y1 = r[0] - margin, r[1] - margin, r[2] + margin, r[3] + margin
    if not all(point_in_polygon(poly, x, y) for x in (x0, x1) for y in (y0, y1)):
        return False
    return not any(x0 < vx < x1 and y0 < vy < y1 for vx, vy in poly)  # no notch corner inside


@dataclass
class Plan:
    """Everything placed so far in one room, plus the random stream it draws from."""

    room_type: str
    polygon: tuple[tuple[float, float], ...]
    rng: np.random.Generator
    catalog: Catalog
    wall_height: float = 2.5
    bodies: list[Placed] = field(default_factory=list)
    keepout: list[Rect] = field(default_factory=list)  # no floor furniture here (door)
    tall_keepout: list[tuple[Rect, float]] = field(default_factory=list)  # (rect, max height): windows
    wall_spans: list[tuple[int, float, float, float, float]] = field(default_factory=list)  # wall, s0, s1, z0, z1
    counts: dict[str, int] = field(default_factory=dict)
    reserved: list[tuple[str, str, Rect]] = field(default_factory=list)  # (parent, surface, local rect)
    overhead: list[tuple[Rect, float, str]] = field(default_factory=list)  # (world rect, bottom z, wall body id)

    def __post_init__(self) -> None:
        self.walls = walls_of(self.polygon)
        self.cells = candidate_cells(self.polygon)

    # --- the agent's floor, estimated from footprints -------------------------------------------
    def free_cells(self) -> list:
        """Lattice cells whose agent disc misses every footprint that reaches into the agent's
        cylinder (floor bodies, and wall bodies hanging below its top): an estimate, from
        rectangles, of the walkable cells the checks find on the collision shapes."""
        rects = []
        hung = {b.id for b in self.bodies if b.wall is not None and b.rect is None}
        for b in self.bodies:
            if b.info.kind in WALK_ON_KINDS or b.info.placement == "floor_cover":
                continue
            if b.rect is not None and b.top > FLOOR_CLEARANCE:
                rects.append(b.rect)
            elif (b.id in hung or b.parent in hung) and b.z < AGENT_HEIGHT:  # on a wall, or hung from it
                rects.append(footprint(b.info, b.x, b.y, b.yaw))
        r2 = AGENT_RADIUS ** 2
        out = []
        for c in self.cells:
            x, y = cell_xy(c)
            if not any((x - min(max(x, r[0]), r[2])) ** 2 + (y - min(max(y, r[1]), r[3])) ** 2 < r2 for r in rects):
                out.append(c)
        return out

    def floor_pieces(self) -> tuple[int, int]:
        """How many estimated walkable cells, in how many 4-connected pieces. The estimate errs
        on the blocked side, so it may see two pieces where the checks find one; a piece that
        the room can do without is refused only when it adds a piece (or leaves too few cells)."""
        cells = self.free_cells()
        return len(cells), len(components(cells))

    # --- undo --------------------------------------------------------------------------------
    def snapshot(self) -> tuple:
        return (len(self.bodies), dict(self.counts), len(self.reserved), len(self.wall_spans), len(self.overhead))

    def restore(self, snap: tuple) -> None:
        n, counts, nres, nspans, nover = snap
        del self.bodies[n:]
        del self.reserved[nres:]
        del self.wall_spans[nspans:]
        del self.overhead[nover:]
        self.counts = counts

    def optional(self, place, *args, **kwargs):
        """``place(self, *args, **kwargs)`` for a piece the room can do without: undone when it
        would cut the estimated walkable floor into more pieces or leave too little of it."""
        before = self.floor_pieces()
        snap = self.snapshot()
        out = place(self, *args, **kwargs)
        if out:
            cells, pieces = self.floor_pieces()
            if pieces > max(1, before[1]) or cells < MIN_WALKABLE_CELLS + FLOOR_MARGIN:
                self.restore(snap)
                return None
        return out

    # --- ids and assets ----------------------------------------------------------------------
    def new_id(self, kind: str) -> str:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        return f"{kind}_{self.counts[kind]}"

    def pick(self, kind: str, tag: str | None = None) -> AssetInfo:
        """A random variant of ``kind``: one tagged ``tag`` if any is, else any."""
        vs = self.catalog.variants(kind, tag) or self.catalog.variants(kind)
        return vs[int(self.rng.integers(len(vs)))]

    def available(self, kind: str, tag: str | None = None) -> bool:
        """Whether the catalog has ``kind`` (with ``tag``, some variant tagged so or none tagged at all)."""
        vs = self.catalog.by_kind.get(kind)
        if not vs:
            return False
        return tag is None or not any(v.tags for v in vs) or any(tag in v.tags for v in vs)

    def shuffled(self, items: list) -> list:
        return [items[i] for i in self.rng.permutation(len(items))]

    def has(self, kind: str) -> list[Placed]:
        return [b for b in self.bodies if b.info.kind == kind]

    # --- floor tests -------------------------------------------------------------------------
    def floor_free(self, rect: Rect, zone: Rect, height: float, ignore: tuple[str, ...] = ()) -> bool:
        if not rect_in_polygon(self.polygon, rect, margin=-0.001):
            return False
        if any(overlap(rect, k) for k in self.keepout):
            return False
        if any(overlap(rect, k) and height > hmax for k, hmax in self.tall_keepout):
            return False
        if not self.below_overhead(rect, height):
            return False
        for b in self.bodies:
            if b.rect is None or b.id in ignore:
                continue
            if overlap(rect, b.zone or b.rect) or overlap(zone, b.rect):
                return False
        return True

    def add_floor(self, info: AssetInfo, x: float, y: float, yaw: float, zone_margins: tuple[float, ...],
                  wall: int | None = None, ignore: tuple[str, ...] = (), z: float = 0.0) -> Placed | None:
        """Place a floor body if it fits; ``zone_margins`` = (front, back, left, right)."""
        rect = footprint(info, x, y, yaw)
        zone = grow(rect, *zone_margins, yaw)
        if not self.floor_free(rect, zone, info.height, ignore):
            return None
        b = Placed(self.new_id(info.kind), info, x, y, z, yaw, rect=rect, zone=zone, wall=wall)
        self.bodies.append(b)
        return b

    def against_wall(self, info: AssetInfo, front: float = 0.5, side: float = 0.0, gap: float = 0.02,
                     walls: list[Wall] | None = None, s: float | None = None, tries: int = 40,
                     corner_bias: float = 0.3) -> Placed | None:
        """Stand ``info`` with its back to a wall at a random free spot."""
        (x0, y0, _), (x1, _, _) = info.bounds
        walls = walls if walls is not None else self.walls
        cands = [w for w in walls if w.length >= x1 - x0 + 0.02]
        if not cands:
            return None
        for _ in range(tries):
            w = cands[int(self.rng.integers(len(cands)))]
            lo, hi = -x0 + 0.01, w.length - x1 - 0.01
            if hi < lo:
                continue
            if s is not None:
                ss = s
            elif self.rng.random() < corner_bias:
                ss = lo if self.rng.random() < 0.5 else hi
            else:
                ss = float(self.rng.uniform(lo, hi))
            ss = round(ss / 0.05) * 0.05 if s is None else ss
            ss = min(max(ss, lo), hi)
            px, py = w.point(ss, gap - y0)
            b = self.add_floor(info, px, py, w.yaw, (front, 0.0, side, side), wall=w.index)
            if b is not None:
                return b
        return None

    def free_standing(self, info: AssetInfo, margin: float, yaw: float | None = None, tries: int = 60,
                      near: tuple[float, float, float] | None = None) -> Placed | None:
        """Stand ``info`` free on the floor with ``margin`` all round (optionally within ``near`` = x, y, r)."""
        xs = [v[0] for v in self.polygon]
        ys = [v[1] for v in self.polygon]
        for _ in range(tries):
            a = yaw if yaw is not None else float(self.rng.integers(4)) * math.pi / 2
            if near is None:
                x = float(self.rng.uniform(min(xs), max(xs)))
                y = float(self.rng.uniform(min(ys), max(ys)))
            else:
                x = near[0] + float(self.rng.uniform(-near[2], near[2]))
                y = near[1] + float(self.rng.uniform(-near[2], near[2]))
            x, y = round(x / 0.05) * 0.05, round(y / 0.05) * 0.05
            b = self.add_floor(info, x, y, a, (margin,) * 4)
            if b is not None:
                return b
        return None

    # --- surfaces ----------------------------------------------------------------------------
    def surface_items(self, parent: Placed, surface: str) -> list[Placed]:
        return [b for b in self.bodies if b.parent == parent.id and b.surface == surface]

    def on_surface(self, info: AssetInfo, parent: Placed, face_front: bool, tries: int = 25,
                   surfaces: list[SurfaceInfo] | None = None, region: Rect | None = None,
                   keepout: list[Rect] = (), clutter: bool = False,
                   min_height: float = MIN_SURFACE_HEIGHT, avoid: list[Rect] = ()) -> Placed | None:
        """Put ``info`` on one of ``parent``'s surfaces, clear of what stands there already.

        ``region`` limits the spot to a rectangle of the parent's frame (pillows at the head of
        a bed), ``keepout`` rectangles of that frame stay free (the view onto a target), and so
        do the world rectangles ``avoid`` (a pan's handle over the next counter); clutter, which
        need not be seen, may go on surfaces lower than :data:`MIN_SURFACE_HEIGHT`.
        """
        (bx0, by0, _), (bx1, by1, bz1) = info.bounds
        surfaces = [s for s in (surfaces or parent.info.surfaces)
                    if (s.clearance is None or s.clearance > bz1 + 0.01)
                    and min_height <= parent.z + s.z <= MAX_SURFACE_HEIGHT]
        if not surfaces:
            return None
        for _ in range(tries):
            sf = surfaces[int(self.rng.integers(len(surfaces)))]
            if face_front:
                local_yaw = float(self.rng.uniform(-0.08, 0.08))
            else:
                local_yaw = float(self.rng.uniform(-math.pi, math.pi))
            c, s = abs(math.cos(local_yaw)), abs(math.sin(local_yaw))
            hx = c * (bx1 - bx0) / 2 + s * (by1 - by0) / 2
            hy = s * (bx1 - bx0) / 2 + c * (by1 - by0) / 2
            ux0, ux1 = sf.xmin + hx, sf.xmax - hx
            uy0, uy1 = sf.ymin + hy, sf.ymax - hy
            if region is not None:
                ux0, uy0 = max(ux0, region[0] + hx), max(uy0, region[1] + hy)
                ux1, uy1 = min(ux1, region[2] - hx), min(uy1, region[3] - hy)
            if ux1 < ux0 or uy1 < uy0:
                continue
            u = float(self.rng.uniform(ux0, ux1))
            v = float(self.rng.uniform(uy0, uy1))
            # the object's own footprint centre is offset from its origin by the bounds' centre
            ox, oy = (bx0 + bx1) / 2, (by0 + by1) / 2
            cl, sl = math.cos(local_yaw), math.sin(local_yaw)
            u0, v0 = u - (cl * ox - sl * oy), v - (sl * ox + cl * oy)
            mine = (u - hx, v - hy, u + hx, v + hy)
            if any(overlap(mine, other) for other in self._local_rects(parent, sf.name)):
                continue
            if any(overlap(mine, k) for k in keepout):
                continue
            z = parent.z + sf.z + 0.004
            world = self._world_rect(parent, mine)
            if any(overlap(world, a) for a in avoid):
                continue
            if not self.below_overhead(world, z + bz1, ignore=parent.id):
                continue
            wx, wy = parent.to_world(u0, v0)
            b = Placed(self.new_id(info.kind), info, wx, wy, z, parent.yaw + local_yaw, parent=parent.id,
                       surface=sf.name, dynamic=True, clutter=clutter)
            b.local = mine
            self.bodies.append(b)
            return b
        return None

    @staticmethod
    def _world_rect(parent: Placed, local: Rect) -> Rect:
        pts = [parent.to_world(x, y) for x in (local[0], local[2]) for y in (local[1], local[3])]
        return (min(q[0] for q in pts), min(q[1] for q in pts), max(q[0] for q in pts), max(q[1] for q in pts))

    def _local_rects(self, parent: Placed, surface: str) -> list[Rect]:
        rects = [b.local for b in self.surface_items(parent, surface)]
        rects += [r for pid, sf, r in self.reserved if pid == parent.id and sf == surface]
        return [(r[0] - 0.02, r[1] - 0.02, r[2] + 0.02, r[3] + 0.02) for r in rects if r is not None]

    def on_anchor(self, info: AssetInfo, parent: Placed, anchor: tuple[float, float, float],
                  surface: str = "top") -> Placed:
        """Mount ``info`` at a fixed anchor of ``parent`` (a sink in a counter, a burner on a stove)."""
        (bx0, by0, _), (bx1, by1, _) = info.bounds
        ox, oy = (bx0 + bx1) / 2, (by0 + by1) / 2
        wx, wy = parent.to_world(anchor[0] - ox, anchor[1] - oy)
        b = Placed(self.new_id(info.kind), info, wx, wy, parent.z + anchor[2] + 0.001, parent.yaw,
                   parent=parent.id, surface=f"anchor:{info.kind}")
        hx, hy = (bx1 - bx0) / 2, (by1 - by0) / 2
        b.local = (anchor[0] - hx, anchor[1] - hy, anchor[0] + hx, anchor[1] + hy)
        self.bodies.append(b)
        # what stands on the parent's top must keep clear of the mounted part
        self.reserved.append((parent.id, surface, b.local))
        return b

    # --- walls and what hangs on them ----------------------------------------------------------
    def below_overhead(self, rect: Rect, top: float, ignore: str | None = None) -> bool:
        """Whether something reaching up to ``top`` over ``rect`` stays under the wall furniture
        (but ``ignore``, the wall shelf it stands on)."""
        return not any(overlap(rect, r) and top > z0 - OVERHEAD_GAP
                       for r, z0, owner in self.overhead if owner != ignore)

    def covered(self, rect: Rect, below: float) -> bool:
        """Whether ``rect`` lies over floor furniture lower than ``below`` (sampled every 4 cm):
        a wall body hanging there takes no floor space the agent could have used."""
        feet = [grow_all(b.rect, 0.01) for b in self.bodies if b.rect is not None and b.top < below]
        nx = max(2, int(math.ceil((rect[2] - rect[0]) / 0.04)) + 1)
        ny = max(2, int(math.ceil((rect[3] - rect[1]) / 0.04)) + 1)
        for i in range(nx):
            x = rect[0] + 0.001 + (rect[2] - rect[0] - 0.002) * i / (nx - 1)
            for j in range(ny):
                y = rect[1] + 0.001 + (rect[3] - rect[1] - 0.002) * j / (ny - 1)
                if not any(f[0] <= x <= f[2] and f[1] <= y <= f[3] for f in feet):
                    return False
        return True

    def wall_free(self, wall: Wall, s0: float, s1: float, z0: float, z1: float) -> bool:
        """Nothing on ``wall`` between ``s0..s1`` and heights ``z0..z1`` (floor furniture included)."""
        for w, a0, a1, b0, b1 in self.wall_spans:
            if w == wall.index and a0 < s1 and s0 < a1 and b0 < z1 and z0 < b1:
                return False
        p0, p1 = wall.point(s0, 0.0), wall.point(s1, 0.75)
        strip = (min(p0[0], p1[0]), min(p0[1], p1[1]), max(p0[0], p1[0]), max(p0[1], p1[1]))
        for b in self.bodies:
            if b.rect is not None and overlap(strip, b.rect) and b.top > z0 - 0.05:
                return False
        return True
