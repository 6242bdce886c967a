"""Asset builders of the furniture added in library v2: ottomans, open and wall shelves, wall cabinets, towel rails.

The same conventions as :mod:`.furniture`: origin at the footprint centre on the floor, front at
``+y``; wall assets (:attr:`Placement.WALL`) have their back face at ``y = -depth / 2`` and their
bottom at ``z = 0``, and ``mount_height`` is the height of that bottom above the floor. Receptacles
carry their :class:`SurfaceInfo` list (shelves below another shelf with their clearance). Every
variant is tagged with the room types it belongs to.
"""

from __future__ import annotations

import math
from dataclasses import replace

from acrg_bullet.library.kit import ALONG_X, ALONG_Y, bar_handle, box, cylinder, knob, shade, surface
from acrg_bullet.library.palettes import (
    BLACK,
    BLUE,
    CHARCOAL,
    DARK_STEEL,
    GLASS_LIGHT,
    OAK,
    OCHRE,
    PINE,
    STEEL,
    TEAL,
    WALNUT,
    WHITE,
)
from acrg_bullet.library.parts import RGBA, AssetSpec, Mesh, Part, Placement, Vec3, lathe, torus
from acrg_bullet.library.registry import register
from acrg_bullet.library.shapes import puffy, puffy_top
from acrg_bullet.roomspec.catalog import SurfaceInfo

ALL_ROOMS = ("kitchen", "livingroom", "bedroom", "bathroom")


def _finish(kind: str, v: int, placement: Placement, parts: list[Part], mass: float,
            meshes: dict[str, Mesh] | None = None, surfaces: list[SurfaceInfo] | None = None,
            anchors: dict[str, list[Vec3]] | None = None, **kw) -> AssetSpec:
    """Return the asset moved so that its footprint is centred and its lowest point is at z = 0
    (parts, meshes, surfaces and anchors alike)."""
    meshes = meshes or {}
    raw = AssetSpec(kind, v, placement, parts, meshes)
    lo, hi = raw.bounds()
    dx, dy, dz = -(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]
    moved = [q if q.shape == "mesh" else replace(q, xyz=(q.xyz[0] + dx, q.xyz[1] + dy, q.xyz[2] + dz)) for q in parts]
    meshes = {k: m.transformed(lambda v: (v[0] + dx, v[1] + dy, v[2] + dz)) for k, m in meshes.items()}
    surfaces = [SurfaceInfo(s.name, s.z + dz, s.xmin + dx, s.xmax + dx, s.ymin + dy, s.ymax + dy, s.clearance)
                for s in surfaces or []]
    anchors = {k: [(x + dx, y + dy, z + dz) for x, y, z in pts] for k, pts in (anchors or {}).items()}
    return AssetSpec(kind, v, placement, moved, meshes, surfaces, anchors, mass=mass, **kw)


def _mesh(meshes: dict[str, Mesh], name: str, mesh: Mesh, rgba: RGBA, collide: bool = True) -> Part:
    meshes[name] = mesh
    return Part("mesh", (), (0.0, 0.0, 0.0), rgba, mesh=name, collide=collide)


# --- ottoman --------------------------------------------------------------------------------------


@register("Ottoman", 3)
def ottoman(v: int) -> AssetSpec:
    """Upholstered footstool with a top surface: square on legs, a round knitted pouf, a tufted bench."""
    meshes: dict[str, Mesh] = {}
    if v == 0:
        w, d, h, fabric, wood = 0.5, 0.5, 0.43, TEAL, OAK
        legs = 0.07
        parts = [cylinder(0.018, 0.0, legs, sx * (w / 2 - 0.05), sy * (d / 2 - 0.05), wood) for sx in (-1, 1)
                 for sy in (-1, 1)]
        parts.append(box(-w / 2, w / 2, -d / 2, d / 2, legs, h - 0.09, shade(fabric, 0.9)))
        parts.append(_mesh(meshes, "top", puffy(w + 0.01, d + 0.01, 0.1, 5.0, 0.45, 0.2, h - 0.1), fabric))
        parts.append(box(-w / 2 - 0.003, w / 2 + 0.003, -d / 2 - 0.003, d / 2 + 0.003, h - 0.097, h - 0.09,
                         shade(fabric, 0.7), False))  # piping
        top = surface("top", h, -w / 2, w / 2, -d / 2, d / 2, inset=0.06)
        mass = 9.0
    elif v == 1:
        r, h, fabric = 0.25, 0.4, OCHRE
        prof = [(0.0, 0.0), (0.2, 0.0), (0.235, 0.035), (r, 0.12), (r, 0.26), (0.235, 0.35), (0.2, 0.39),
                (0.1, h), (0.0, h)]
        parts = [_mesh(meshes, "pouf", lathe([(q * 1.0, z) for q, z in prof], 40), fabric)]
        for k in range(6):  # knitted ribs
            z = 0.06 + k * 0.055
            rr = max(q for q, zz in prof if abs(zz - z) < 0.09) - 0.004
            parts.append(_mesh(meshes, f"rib{k}", torus(rr, 0.006, z, 40, 6), shade(fabric, 0.85 if k % 2 else 0.92),
                               False))
        parts.append(cylinder(0.02, h - 0.004, h + 0.004, 0.0, 0.0, shade(fabric, 0.75), False))
        top = surface("top", h, -0.13, 0.13, -0.13, 0.13, inset=0.0)
        mass = 6.0
    else:
        w, d, h, fabric, wood = 0.9, 0.45, 0.45, BLUE, WALNUT
        legs = 0.1
        parts = []
        for sx in (-1, 1):
            for sy in (-1, 1):
                parts.append(Part("cylinder", (0.016, legs), (sx * (w / 2 - 0.06), sy * (d / 2 - 0.06), legs / 2),
                                  wood, rpy=(sy * 0.08, -sx * 0.08, 0.0)))
        parts.append(box(-w / 2, w / 2, -d / 2, d / 2, legs, h - 0.08, shade(fabric, 0.9)))
        parts.append(_mesh(meshes, "top", puffy(w + 0.008, d + 0.008, 0.09, 6.0, 0.4, 0.2, h - 0.09), fabric))
        for i in range(4):
            for j in range(2):
                x, y = -0.3 + i * 0.2, -0.09 + j * 0.18
                z = h - 0.09 + puffy_top(w + 0.008, d + 0.008, 0.09, x, y, 6.0, 0.4)
                parts.append(cylinder(0.012, z - 0.008, z + 0.001, x, y, shade(fabric, 0.7), False))
        top = surface("top", h, -w / 2, w / 2, -d / 2, d / 2, inset=0.06)
        mass = 14.0
    return _finish("Ottoman", v, Placement.FLOOR_FREE, parts, mass, meshes, [top], tags=("livingroom", "bedroom"))


# --- shelving -------------------------------------------------------------------------------------


@register("OpenShelf", 4)
def open_shelf(v: int) -> AssetSpec:
    """Open shelving, lighter than a bookcase (no back panel): steel frame, white boards, pipes, a low unit.

    One surface per board (``shelf0`` .. with the clearance to the board above) and the top.
    """
    w, d, h, n_boards = [(0.8, 0.35, 1.5, 4), (0.6, 0.3, 1.2, 4), (1.0, 0.3, 1.75, 4), (0.9, 0.35, 0.95, 3)][v]
    hw, hd = w / 2, d / 2
    parts: list[Part] = []
    if v == 0:  # four square steel posts, wooden boards, X bracing at the back
        board, post, frame, wood = 0.025, 0.025, DARK_STEEL, OAK
        tops = [0.15 + i * (h - 0.15) / (n_boards - 1) for i in range(n_boards)]
        for sx in (-1, 1):
            for sy in (-1, 1):
                x, y = sx * (hw - post / 2), sy * (hd - post / 2)
                parts.append(box(x - post / 2, x + post / 2, y - post / 2, y + post / 2, 0.0, h, frame))
        x0, x1 = -hw + post, hw - post
        for i in range(n_boards - 1):
            za, zb = tops[i], tops[i + 1] - board
            for a, b in (((-hw, za), (hw, zb)), ((-hw, zb), (hw, za))):
                mid = ((a[0] + b[0]) / 2, -hd + 0.006, (a[1] + b[1]) / 2)
                length = math.hypot(b[0] - a[0], b[1] - a[1])
                parts.append(Part("box", (length, 0.004, 0.012), mid, frame,
                                  rpy=(0.0, -math.atan2(b[1] - a[1], b[0] - a[0]), 0.0), collide=False))
    elif v == 1:  # two white side panels, boards between them, a rail under the top at the back
        board, side, wood = 0.022, 0.018, WHITE
        tops = [0.08 + i * (h - 0.08) / (n_boards - 1) for i in range(n_boards)]
        for sx in (-1, 1):
            parts.append(box(sx * hw - (side if sx > 0 else 0), sx * hw + (side if sx < 0 else 0), -hd, hd, 0.0, h,
                             wood))
        x0, x1 = -hw + side, hw - side
        parts.append(box(x0, x1, -hd, -hd + 0.018, h - board - 0.08, h - board, shade(wood, 0.9)))
        parts.append(box(x0, x1, hd - 0.03, hd - 0.012, 0.0, tops[0] - board, shade(wood, 0.9)))  # kick plate
    elif v == 2:  # black pipes with floor flanges, walnut boards
        board, wood = 0.035, WALNUT
        tops = [0.32 + i * (h - 0.32) / (n_boards - 1) for i in range(n_boards)]
        for sx in (-1, 1):
            for y in (-hd + 0.05, hd - 0.05):
                x = sx * (hw - 0.06)
                parts.append(cylinder(0.013, 0.0, h - board, x, y, BLACK))
                parts.append(cylinder(0.03, 0.0, 0.008, x, y, BLACK, False))
                for z in tops[:-1]:
                    parts.append(cylinder(0.02, z - board - 0.012, z - board, x, y, BLACK, False))
                    parts.append(cylinder(0.02, z, z + 0.012, x, y, BLACK, False))
        x0, x1 = -hw, hw
    else:  # a low open unit: pine frame on four legs with three boards
        board, leg, wood = 0.024, 0.04, PINE
        tops = [0.15, 0.15 + (h - 0.15) / 2, h]
        for sx in (-1, 1):
            for sy in (-1, 1):
                x, y = sx * (hw - leg / 2), sy * (hd - leg / 2)
                parts.append(box(x - leg / 2, x + leg / 2, y - leg / 2, y + leg / 2, 0.0, h, shade(wood, 0.9)))
        x0, x1 = -hw + leg, hw - leg
        parts.append(box(x0, x1, -hd, -hd + 0.015, h - board - 0.06, h - board, shade(wood, 0.9)))
    y0, y1 = -hd, hd
    surfaces = []
    for i, z in enumerate(tops):
        bx0, bx1 = (-hw, hw) if v in (0, 2) else (x0, x1)
        if i == len(tops) - 1 and v in (1, 3):
            bx0, bx1 = -hw, hw  # the top board covers the sides
        parts.append(box(bx0, bx1, y0, y1, z - board, z, wood))
        if i + 1 < len(tops):
            surfaces.append(surface(f"shelf{i}", z, x0, x1, y0, y1, clearance=tops[i + 1] - board - z, inset=0.02))
        else:
            surfaces.append(surface("top", z, bx0, bx1, y0, y1, inset=0.02))
    tags = ALL_ROOMS if v != 2 else ("kitchen", "livingroom", "bedroom")
    return _finish("OpenShelf", v, Placement.FLOOR_WALL, parts, [14.0, 10.0, 22.0, 12.0][v], surfaces=surfaces,
                   tags=tags)


@register("WallShelf", 3)
def wall_shelf(v: int) -> AssetSpec:
    """A single shelf on the wall: a floating oak board, a white board on black brackets, a walnut ledge with a lip."""
    parts: list[Part] = []
    if v == 0:
        w, d, t, wood, mount = 0.8, 0.22, 0.04, OAK, 1.25
        parts.append(box(-w / 2, w / 2, 0.0, d, 0.0, t, wood))
        parts.append(box(-w / 2 + 0.002, w / 2 - 0.002, d - 0.0005, d + 0.0005, 0.004, t - 0.004, shade(wood, 0.85),
                         False))  # the end grain of the front edge
        top = surface("top", t, -w / 2, w / 2, 0.0, d, inset=0.02)
    elif v == 1:
        w, d, t, wood, mount = 0.6, 0.2, 0.025, WHITE, 1.1
        bh = 0.16
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.1)
            parts.append(box(x - 0.012, x + 0.012, 0.0, 0.006, 0.0, bh, BLACK))  # on the wall
            parts.append(box(x - 0.012, x + 0.012, 0.0, d - 0.02, bh - 0.006, bh, BLACK))  # under the board
            ln = math.hypot(d - 0.06, bh - 0.03)
            parts.append(Part("box", (0.02, ln, 0.006), (x, (d - 0.06) / 2 + 0.003, 0.015 + (bh - 0.03) / 2), BLACK,
                              rpy=(math.atan2(bh - 0.03, d - 0.06), 0.0, 0.0), collide=False))  # the strut
        parts.append(box(-w / 2, w / 2, 0.0, d, bh, bh + t, wood))
        top = surface("top", bh + t, -w / 2, w / 2, 0.0, d, inset=0.02)
    else:
        w, d, t, wood, mount = 1.0, 0.25, 0.03, WALNUT, 1.35
        lip = 0.025
        parts.append(box(-w / 2, w / 2, 0.0, d, 0.0, t, wood))
        parts.append(box(-w / 2, w / 2, d - 0.012, d, t, t + lip, wood))
        parts.append(box(-w / 2, w / 2, 0.0, 0.012, t, t + 0.05, shade(wood, 0.85)))  # back rail
        top = SurfaceInfo("top", t, -w / 2 + 0.02, w / 2 - 0.02, 0.02, d - 0.02, None)
    return _finish("WallShelf", v, Placement.WALL, parts, 3.0 + 4 * w * d, surfaces=[top], mount_height=mount,
                   tags=ALL_ROOMS)


# --- kitchen upper cabinet ------------------------------------------------------------------------

WALL_CABINET_BOTTOM = 1.45  # metres above the floor: the usual gap over a 0.9 m counter


@register("WallCabinet", 3)
def wall_cabinet(v: int) -> AssetSpec:
    """Kitchen upper cabinet: one door, two oak doors with knobs, two glazed doors; handles near the bottom."""
    w, d, h = [(0.6, 0.3, 0.7), (0.8, 0.31, 0.72), (0.9, 0.32, 0.65)][v]  # d: carcass and doors; handles add ~2 cm
    body, face, handle = [(WHITE, WHITE, STEEL), (OAK, OAK, BLACK), (CHARCOAL, CHARCOAL, STEEL)][v]
    t, gap = 0.018, 0.004
    yf = d - t
    parts = [box(-w / 2, w / 2, 0.0, yf, 0.0, h, body)]
    doors = [(-w / 2, w / 2)] if v == 0 else [(-w / 2, 0.0), (0.0, w / 2)]
    for i, (a, b) in enumerate(doors):
        side = 1 if (v == 0 or i == 0) else -1  # where the handle goes: the edge away from the hinge
        if v == 2:  # a glazed door: frame bars around a glass panel
            bar = 0.055
            parts += [
                box(a + gap, b - gap, yf, yf + t, gap, gap + bar, face, False),
                box(a + gap, b - gap, yf, yf + t, h - gap - bar, h - gap, face, False),
                box(a + gap, a + gap + bar, yf, yf + t, gap + bar, h - gap - bar, face, False),
                box(b - gap - bar, b - gap, yf, yf + t, gap + bar, h - gap - bar, face, False),
                box(a + gap + bar, b - gap - bar, yf + 0.006, yf + 0.01, gap + bar, h - gap - bar, GLASS_LIGHT, False),
                box(a + gap + bar, b - gap - bar, yf + 0.004, yf + 0.006, h / 2 - 0.008, h / 2 + 0.008,
                    shade(GLASS_LIGHT, 0.8), False),  # the shelf seen through the glass
            ]
        else:
            parts.append(box(a + gap, b - gap, yf, yf + t, gap, h - gap, face, False))
            if v == 1:  # a raised panel
                parts.append(box(a + 0.06, b - 0.06, yf + t, yf + t + 0.004, 0.06, h - 0.06, shade(face, 1.08), False))
        xh = b - 0.04 if side > 0 else a + 0.04
        if v == 1:
            parts.append(knob(xh, yf + t, 0.06, handle))
        else:
            parts += bar_handle(xh, 0.1, yf + t, 0.12, handle, vertical=True)
    return _finish("WallCabinet", v, Placement.WALL, parts, 15.0 + 10 * w, mount_height=WALL_CABINET_BOTTOM,
                   tags=("kitchen",))


# --- towel rail -----------------------------------------------------------------------------------


@register("TowelRail", 3)
def towel_rail(v: int) -> AssetSpec:
    """Bathroom towel rail: a chrome bar on round posts, a black double rail, an oak bar on square steel brackets.

    The anchors ``{"Towel": [...]}`` are the top centre of each bar: where a towel hung over it rests.
    """
    meshes: dict[str, Mesh] = {}
    parts: list[Part] = []
    if v == 0:
        length, r, out, metal, mount = 0.6, 0.0095, 0.075, STEEL, 1.0
        zc = 0.027
        bars = [(out, zc)]
        for sx in (-1, 1):
            x = sx * (length / 2 - 0.02)
            parts.append(Part("cylinder", (0.027, 0.01), (x, 0.005, zc), metal, rpy=ALONG_Y))  # rosette
            parts.append(Part("cylinder", (0.009, out), (x, out / 2, zc), metal, rpy=ALONG_Y))
            parts.append(Part("sphere", (0.014,), (x, out, zc), metal, collide=False))
    elif v == 1:
        length, r, metal, mount = 0.65, 0.008, BLACK, 0.95
        bars = [(0.055, 0.03), (0.105, 0.03)]
        for sx in (-1, 1):
            x = sx * (length / 2 - 0.025)
            parts.append(box(x - 0.015, x + 0.015, 0.0, 0.01, 0.0, 0.06, metal))  # wall plate
            parts.append(box(x - 0.006, x + 0.006, 0.01, 0.115, 0.024, 0.036, metal))  # arm
    else:
        length, r, metal, mount = 0.5, 0.014, DARK_STEEL, 1.05
        bars = [(0.07, 0.035)]
        for sx in (-1, 1):
            x = sx * (length / 2 - 0.04)
            parts.append(box(x - 0.02, x + 0.02, 0.0, 0.008, 0.0, 0.07, metal))
            parts.append(box(x - 0.008, x + 0.008, 0.008, 0.08, 0.012, 0.024, metal))
            parts.append(box(x - 0.008, x + 0.008, 0.07, 0.08, 0.012, 0.035 - r + 0.002, metal))
    colour = OAK if v == 2 else metal
    for y, z in bars:
        parts.append(Part("cylinder", (r, length), (0.0, y, z), colour, rpy=ALONG_X))
        if v != 0:
            for sx in (-1, 1):
                parts.append(Part("cylinder", (r + 0.002, 0.006), (sx * length / 2, y, z), shade(colour, 0.8),
                                  rpy=ALONG_X, collide=False))  # end caps
    anchors = {"Towel": [(0.0, y, z + r) for y, z in bars]}
    return _finish("TowelRail", v, Placement.WALL, parts, 1.0 + 0.6 * len(bars), meshes, anchors=anchors,
                   mount_height=mount, tags=("bathroom",))

