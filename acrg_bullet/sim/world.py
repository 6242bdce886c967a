"""Load a room spec into PyBullet: walls with the door opening, floor, ceiling and every body.

Structural bodies get the names ``Floor``, ``Ceiling`` and ``Wall_<edge>_<piece>``; everything
else is loaded from its URDF, fixed at its stored pose unless it is asked to be dynamic (the
generator settles small objects that way). :func:`connect` (from :mod:`acrg_bullet.sim.client`)
makes the client to load into.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import pybullet as p

from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.materials import MATERIALS
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.sim.client import connect as connect  # where load_room's users get their client

WALL_THICKNESS = 0.1
SLAB = 0.05  # floor and ceiling slab thickness


@dataclass
class LoadedRoom:
    """PyBullet handles of a loaded room."""

    client: int
    spec: RoomSpec
    uids: dict[str, int] = field(default_factory=dict)  # body / structure name -> unique id
    structure: set[str] = field(default_factory=set)

    @property
    def names(self) -> dict[int, str]:
        return {u: n for n, u in self.uids.items()}


def wall_pieces(spec: RoomSpec) -> list[tuple[str, tuple[float, float, float], tuple[float, float, float]]]:
    """Boxes ``(name, centre, half_extents)`` of the walls, axis-aligned, outside the polygon."""
    poly = spec.polygon
    pieces = []
    t = WALL_THICKNESS
    h = spec.wall_height
    n = len(poly)
    for i, (a, b) in enumerate(zip(poly, poly[1:] + poly[:1])):
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = abs(dx) + abs(dy)
        ux, uy = dx / length, dy / length
        nx, ny = -uy, ux  # inward normal of a counter-clockwise polygon
        # walls run on past convex corners to close them; at a reflex (L-notch) corner that would
        # poke into the room, so they stop there
        s0 = -t if _convex(poly[i - 1], a, b) else 0.0
        s1 = length + t if _convex(a, b, poly[(i + 2) % n]) else length
        spans = [(s0, s1, 0.0, h)]
        if i == spec.door.wall:
            d = spec.door
            lo, hi = d.offset - d.width / 2, d.offset + d.width / 2
            spans = [(s0, lo, 0.0, h), (hi, s1, 0.0, h), (lo, hi, d.height, h)]
        for k, (s0, s1, z0, z1) in enumerate(spans):
            sm = (s0 + s1) / 2
            cx = a[0] + ux * sm - nx * t / 2
            cy = a[1] + uy * sm - ny * t / 2
            half_len = (s1 - s0) / 2
            hx = abs(ux) * half_len + abs(nx) * t / 2
            hy = abs(uy) * half_len + abs(ny) * t / 2
            pieces.append((f"Wall_{i}_{k}", (cx, cy, (z0 + z1) / 2), (hx, hy, (z1 - z0) / 2)))
    return pieces


def _convex(a, b, c) -> bool:
    """True when the polygon turns left at ``b`` (a convex corner of a counter-clockwise polygon)."""
    return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0


def _box(client: int, centre, half, rgba) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    return p.createMultiBody(0, col, vis, centre, physicsClientId=client)


def load_room(spec: RoomSpec, client: int, catalog: Catalog | None = None,
              dynamic: Iterable[str] = (), skip: Iterable[str] = ()) -> LoadedRoom:
    """Load ``spec`` into ``client``; bodies named in ``dynamic`` get mass, those in ``skip`` are left out."""
    catalog = catalog or load_catalog()
    dynamic, skip = set(dynamic), set(skip)
    room = LoadedRoom(client, spec)
    xs = [v[0] for v in spec.polygon]
    ys = [v[1] for v in spec.polygon]
    cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
    hx, hy = (max(xs) - min(xs)) / 2 + WALL_THICKNESS, (max(ys) - min(ys)) / 2 + WALL_THICKNESS
    mats = spec.materials
    room.uids["Floor"] = _box(client, (cx, cy, -SLAB / 2), (hx, hy, SLAB / 2), MATERIALS[mats["floor"]])
    room.uids["Ceiling"] = _box(client, (cx, cy, spec.wall_height + SLAB / 2), (hx, hy, SLAB / 2),
                                MATERIALS[mats["ceiling"]])
    for name, centre, half in wall_pieces(spec):
        room.uids[name] = _box(client, centre, half, MATERIALS[mats["wall"]])
    room.structure = set(room.uids)
    for body in spec.bodies:
        if body.id in skip:
            continue
        info = catalog[body.asset]
        room.uids[body.id] = p.loadURDF(
            str(info.urdf_path(catalog.root)), body.pose.xyz, body.pose.quat,
            useFixedBase=body.id not in dynamic, physicsClientId=client,
            flags=p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES,
        )
    return room

