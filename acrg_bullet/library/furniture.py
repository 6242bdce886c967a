"""Asset builders for non-target furniture; registered on import.

Kitchen counters and ranges, tables, seating, storage, beds, bathroom fixtures, house plants and
cardboard boxes. Every builder follows the frame convention of :mod:`acrg_bullet.library.parts`
(origin at the footprint centre on the floor, front at ``+y``). Receptacles carry their
:class:`SurfaceInfo` list (inset ~3 cm from the edges) and mount-point ``anchors``.

Cabinet-like assets are one collision carcass plus thin non-colliding fronts (doors, drawer
fronts, handles), so the collision geometry stays a handful of boxes.
"""

from __future__ import annotations

import math

from acrg_bullet.library.kit import bar_handle, box, cylinder, knob, shade, surface
from acrg_bullet.library.palettes import (  # the same colours recur across kinds: colour never gives a kind away
    BLACK,
    BLUE,
    CARDBOARD,
    CHARCOAL,
    CREAM,
    DARK_STEEL,
    GLASS_DARK,
    GLASS_LIGHT,
    GRANITE,
    GREEN,
    GREY,
    LEAF,
    MIRROR,
    OAK,
    PINE,
    RED,
    SAND,
    SOIL,
    STEEL,
    STONE,
    TERRACOTTA,
    WALNUT,
    WHITE,
)
from acrg_bullet.library.parts import (
    RGBA,
    AssetSpec,
    Mesh,
    Part,
    Placement,
    Vec3,
    lathe,
    torus,
    variant_rng,
)
from acrg_bullet.library.registry import register
from acrg_bullet.library.textures import FABRIC, MARBLE, METAL, WOOD
from acrg_bullet.roomspec.catalog import SurfaceInfo

# --- small geometry helpers of furniture (the shared ones are in .kit) --------------------------


# the texture of the big surfaces (carcasses, tops, fronts) of a given body colour; other colours
# (painted, lacquered, enamelled) stay flat
_TEXTURE_OF = {OAK: WOOD, WALNUT: WOOD, PINE: WOOD, STONE: MARBLE, GRANITE: MARBLE, STEEL: METAL}


def _tex(c: RGBA) -> str | None:
    """The texture of a big surface of colour ``c`` (None: flat)."""
    return _TEXTURE_OF.get(c)


def _front(
    a: float,
    b: float,
    zb: float,
    zt: float,
    y: float,
    kind: str,
    face: RGBA,
    handle: RGBA,
    knobs: bool,
    side: int,
    gap: float = 0.004,
    t: float = 0.018,
) -> list[Part]:
    """One door or drawer front on the +y face at ``y`` covering ``[a, b] x [zb, zt]``."""
    parts = [box(a + gap, b - gap, y, y + t, zb + gap, zt - gap, face, False, tex=_tex(face))]
    yf = y + t
    if kind == "drawer":
        zc = (zb + zt) / 2 if zt - zb < 0.22 else zt - 0.07
        if knobs:
            parts.append(knob((a + b) / 2, yf, zc, handle))
        else:
            parts += bar_handle((a + b) / 2, zc, yf, min(0.32, 0.45 * (b - a)), handle)
    else:
        xc = b - 0.045 if side > 0 else a + 0.045
        zc = max(zb + 0.12, min(zt - 0.1, 1.05))
        if knobs:
            parts.append(knob(xc, yf, zc, handle))
        else:
            parts += bar_handle(xc, zc, yf, min(0.2, 0.5 * (zt - zb)), handle, vertical=True)
    return parts


def _fronts(
    x0: float,
    x1: float,
    z0: float,
    z1: float,
    y: float,
    cols: int,
    rows: list[tuple[float, str]],
    face: RGBA,
    handle: RGBA,
    knobs: bool = False,
) -> list[Part]:
    """Tile ``[x0, x1] x [z0, z1]`` of a +y face with fronts.

    ``rows`` lists ``(relative height, "door" | "drawer")`` from the top down; every row is
    split into ``cols`` equal columns. Door handles sit on the edges where door pairs meet.
    """
    parts: list[Part] = []
    total = sum(f for f, _ in rows)
    cw = (x1 - x0) / cols
    zt = z1
    for frac, kind in rows:
        zb = zt - (z1 - z0) * frac / total
        for i in range(cols):
            side = 1 if (i % 2 == 0 and not (cols % 2 == 1 and i == cols - 1 and cols > 1)) else -1
            parts += _front(x0 + i * cw, x0 + (i + 1) * cw, zb, zt, y, kind, face, handle, knobs, side)
        zt = zb
    return parts


def _legs(
    hx: float, hy: float, z0: float, z1: float, s: float, rgba: RGBA, round_: bool = False
) -> list[Part]:
    """Four legs with centres at ``(+-hx, +-hy)`` (square side or diameter ``s``)."""
    out = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            x, y = sx * hx, sy * hy
            if round_:
                out.append(cylinder(s / 2, z0, z1, x, y, rgba))
            else:
                out.append(box(x - s / 2, x + s / 2, y - s / 2, y + s / 2, z0, z1, rgba))
    return out


def _xform(
    mesh: Mesh,
    sx: float = 1.0,
    sy: float = 1.0,
    sz: float = 1.0,
    dx: float = 0.0,
    dy: float = 0.0,
    dz: float = 0.0,
    roll: float = 0.0,
    pivot: tuple[float, float] = (0.0, 0.0),
) -> Mesh:
    """Scale ``mesh`` about the origin, rotate it about the x axis at ``pivot`` (y, z), shift it."""
    c, s = math.cos(roll), math.sin(roll)

    def move(v: Vec3) -> Vec3:
        x, y, z = v[0] * sx, v[1] * sy, v[2] * sz
        if roll:
            yy, zz = y - pivot[0], z - pivot[1]
            y, z = pivot[0] + yy * c - zz * s, pivot[1] + yy * s + zz * c
        return (x + dx, y + dy, z + dz)

    return mesh.transformed(move)


def _spec(kind: str, v: int, placement: Placement, parts: list[Part], mass: float, **kw) -> AssetSpec:
    return AssetSpec(kind=kind, variant=v, placement=placement, parts=parts, mass=mass, **kw)


# --- kitchen ---------------------------------------------------------------------------------

COUNTER_H = 0.9


@register("CounterCabinet", 6)
def counter_cabinet(v: int) -> AssetSpec:
    """Build a base cabinet with a countertop, lined up side by side along a wall into a counter run."""
    w = [0.6, 0.8, 1.0, 0.6, 0.8, 1.0][v]
    style = v // 3
    face, handle, top = [(WHITE, STEEL, STONE), (OAK, BLACK, GRANITE)][style]
    hw = w / 2
    parts = [
        box(-hw, hw, -0.30, 0.28, 0.10, 0.86, shade(face, 0.8), tex=_tex(face)),  # carcass
        box(-hw, hw, -0.30, 0.22, 0.0, 0.10, CHARCOAL),  # recessed toe kick
        box(-hw, hw, -0.30, 0.32, 0.86, COUNTER_H, top, tex=_tex(top)),  # countertop, 2 cm front overhang
    ]
    cols = 1 if w < 0.7 else 2
    if style == 0:
        rows = [(0.14, "drawer"), (0.58, "door")]
        parts += _fronts(-hw, hw, 0.10, 0.86, 0.28, cols, rows, face, handle)
    elif cols == 1:
        parts += _fronts(-hw, hw, 0.10, 0.86, 0.28, 1, [(1, "drawer")] * 3, face, handle, knobs=True)
    else:
        parts += _fronts(-hw, hw, 0.10, 0.86, 0.28, cols, [(1, "door")], face, handle, knobs=True)
    anchors = {"Sink": [(0.0, 0.0, COUNTER_H)]} if w >= 0.8 else {}
    return _spec(
        "CounterCabinet",
        v,
        Placement.FLOOR_WALL,
        parts,
        40.0 + 30 * w,
        surfaces=[surface("top", COUNTER_H, -hw, hw, -0.30, 0.32)],
        anchors=anchors,
    )


@register("Stove", 3)
def stove(v: int) -> AssetSpec:
    """Free-standing range: oven door with a window, knobs, a dark cooktop at counter height."""
    w = [0.76, 0.6, 0.76][v]
    body, trim = [(STEEL, BLACK), (WHITE, CHARCOAL), (BLACK, STEEL)][v]
    hw = w / 2
    parts = [
        box(-hw, hw, -0.30, 0.28, 0.0, 0.87, body, tex=_tex(body)),
        box(-hw, hw, -0.30, 0.30, 0.87, COUNTER_H, GLASS_DARK),  # cooktop slab
        box(-hw + 0.02, hw - 0.02, 0.28, 0.30, 0.14, 0.70, shade(body, 0.93), False, tex=_tex(body)),  # oven door
        box(-hw + 0.09, hw - 0.09, 0.30, 0.303, 0.27, 0.56, GLASS_DARK, False),  # door window
        box(-hw + 0.02, hw - 0.02, 0.28, 0.295, 0.025, 0.125, shade(body, 0.88), False),  # drawer
    ]
    parts += bar_handle(0.0, 0.65, 0.30, w - 0.16, trim)
    parts += bar_handle(0.0, 0.10, 0.295, 0.3, trim, out=0.015)
    n_knobs = 4 if w < 0.7 else 5
    xs = [(-hw + 0.08) + i * (w - 0.16) / (n_knobs - 1) for i in range(n_knobs)]
    anchors_y = (-0.13, 0.13)
    top_y0 = -0.30
    if v == 1:  # back guard with the knobs on it
        parts.append(box(-hw, hw, -0.30, -0.24, COUNTER_H, 1.02, body))
        parts += [knob(x, -0.24, 0.96, trim, r=0.016) for x in xs if abs(x) > 0.05]
        parts.append(box(-0.05, 0.05, -0.24, -0.238, 0.94, 0.98, GLASS_DARK, False))  # clock
        parts.append(box(-hw + 0.02, hw - 0.02, 0.28, 0.295, 0.73, 0.85, shade(body, 0.9), False))
        anchors_y = (-0.11, 0.14)
        top_y0 = -0.24
    else:  # control strip on the front
        parts.append(box(-hw + 0.01, hw - 0.01, 0.28, 0.29, 0.73, 0.86, trim, False))
        parts += [
            knob(x, 0.29, 0.795, body if v == 2 else STEEL, r=0.018, length=0.025)
            for x in xs
            if abs(x) > 0.05
        ]
        parts.append(box(-0.06, 0.06, 0.29, 0.292, 0.775, 0.815, (0.2, 0.5, 0.55, 1.0), False))  # display
    ax = 0.18 * w / 0.76
    anchors = {"StoveBurner": [(sx * ax, sy, COUNTER_H) for sy in anchors_y for sx in (-1, 1)]}
    return _spec(
        "Stove",
        v,
        Placement.FLOOR_WALL,
        parts,
        60.0,
        surfaces=[surface("top", COUNTER_H, -hw, hw, top_y0, 0.30)],
        anchors=anchors,
    )


@register("KitchenIsland", 3)
def kitchen_island(v: int) -> AssetSpec:
    """Free-standing cabinet block with a countertop; drawers and doors on the +y face."""
    w, d = [(1.2, 0.8), (1.5, 0.9), (1.8, 0.9)][v]
    face, handle, top = [(BLUE, STEEL, STONE), (WHITE, BLACK, WALNUT), (GREEN, STEEL, GRANITE)][v]
    overhang = [0.03, 0.2, 0.25][v]  # seating overhang at the back for stools
    hw, hd = w / 2, d / 2
    y0, y1 = -hd + overhang, hd - 0.03
    parts = [
        box(-hw + 0.03, hw - 0.03, y0, y1 - 0.018, 0.10, 0.86, shade(face, 0.8), tex=_tex(face)),
        box(-hw + 0.06, hw - 0.06, y0 + 0.03, y1 - 0.08, 0.0, 0.10, CHARCOAL),
        box(-hw, hw, -hd, hd, 0.86, COUNTER_H, top, tex=_tex(top)),
    ]
    cols = 2 * round((w - 0.06) / 0.9)
    parts += _fronts(
        -hw + 0.03, hw - 0.03, 0.10, 0.86, y1 - 0.018, cols, [(0.15, "drawer"), (0.57, "door")], face, handle
    )
    # back panelling
    n = max(2, round(w / 0.5))
    for i in range(n):
        a = -hw + 0.03 + i * (w - 0.06) / n
        parts.append(
            box(a + 0.02, a + (w - 0.06) / n - 0.02, y0 - 0.01, y0, 0.16, 0.80, shade(face, 0.95), False)
        )
    return _spec(
        "KitchenIsland",
        v,
        Placement.FLOOR_FREE,
        parts,
        80.0 + 40 * w,
        surfaces=[surface("top", COUNTER_H, -hw, hw, -hd, hd)],
    )


# --- tables ----------------------------------------------------------------------------------


@register("DiningTable", 4)
def dining_table(v: int) -> AssetSpec:
    """Four-legged rectangular table, or a round pedestal table."""
    h, t = 0.75, 0.035
    if v == 2:  # round pedestal
        r = 0.5
        parts = [
            cylinder(r, h - t, h, 0, 0, WALNUT, tex=WOOD),
            cylinder(0.42, h - t - 0.05, h - t, 0, 0, shade(WALNUT, 0.85), False),
            cylinder(0.06, 0.06, h - t - 0.05, 0, 0, WALNUT),
            cylinder(0.26, 0.0, 0.03, 0, 0, shade(WALNUT, 0.8)),
            cylinder(0.12, 0.03, 0.08, 0, 0, shade(WALNUT, 0.8), False),
        ]
        half = r / math.sqrt(2)
        return _spec(
            "DiningTable",
            v,
            Placement.FLOOR_FREE,
            parts,
            35.0,
            surfaces=[surface("top", h, -half, half, -half, half)],
        )
    w, d = [(1.2, 0.8), (1.6, 0.9), None, (1.4, 0.85)][v]
    top_c, leg_c, leg_s, round_legs = [
        (OAK, OAK, 0.06, False),
        (WHITE, BLACK, 0.04, False),
        None,
        (CREAM, WALNUT, 0.065, True),
    ][v]
    hw, hd = w / 2, d / 2
    inset = 0.07
    parts = [box(-hw, hw, -hd, hd, h - t, h, top_c, tex=_tex(top_c))]
    parts += _legs(hw - inset, hd - inset, 0.0, h - t, leg_s, leg_c, round_legs)
    ap = 0.08 if v != 1 else 0.04
    a = leg_s / 2
    parts += [  # apron
        box(-hw + inset, hw - inset, hd - inset - a, hd - inset + a - 0.01, h - t - ap, h - t, leg_c, False),
        box(
            -hw + inset, hw - inset, -hd + inset - a + 0.01, -hd + inset + a, h - t - ap, h - t, leg_c, False
        ),
        box(hw - inset - a, hw - inset + a - 0.01, -hd + inset, hd - inset, h - t - ap, h - t, leg_c, False),
        box(
            -hw + inset - a + 0.01, -hw + inset + a, -hd + inset, hd - inset, h - t - ap, h - t, leg_c, False
        ),
    ]
    return _spec(
        "DiningTable",
        v,
        Placement.FLOOR_FREE,
        parts,
        30.0 + 10 * w,
        surfaces=[surface("top", h, -hw, hw, -hd, hd)],
    )


@register("CoffeeTable", 3)
def coffee_table(v: int) -> AssetSpec:
    """Low table: wood with a lower shelf, glass top on a steel frame, or a white block."""
    w, d, h = [(1.0, 0.55, 0.42), (1.1, 0.6, 0.40), (1.2, 0.6, 0.45)][v]
    hw, hd = w / 2, d / 2
    surfaces = [surface("top", h, -hw, hw, -hd, hd)]
    if v == 0:
        parts = [box(-hw, hw, -hd, hd, h - 0.035, h, OAK, tex=WOOD)]
        parts += _legs(hw - 0.05, hd - 0.05, 0.0, h - 0.035, 0.05, shade(OAK, 0.85))
        parts.append(box(-hw + 0.075, hw - 0.075, -hd + 0.04, hd - 0.04, 0.10, 0.12, shade(OAK, 0.92), tex=WOOD))
        surfaces.append(
            surface(
                "shelf",
                0.12,
                -hw + 0.075,
                hw - 0.075,
                -hd + 0.04,
                hd - 0.04,
                clearance=h - 0.035 - 0.12,
                inset=0.02,
            )
        )
    elif v == 1:
        ft = 0.025
        parts = [box(-hw, hw, -hd, hd, h - 0.012, h, GLASS_LIGHT)]
        parts += _legs(hw - ft / 2, hd - ft / 2, 0.0, h - 0.012, ft, STEEL)
        for z in (h - 0.012 - ft, 0.08):
            parts += [
                box(-hw, hw, hd - ft, hd, z, z + ft, STEEL, False),
                box(-hw, hw, -hd, -hd + ft, z, z + ft, STEEL, False),
                box(hw - ft, hw, -hd, hd, z, z + ft, STEEL, False),
                box(-hw, -hw + ft, -hd, hd, z, z + ft, STEEL, False),
            ]
        parts.append(box(-hw + ft, hw - ft, -hd + ft, hd - ft, 0.08 + ft - 0.015, 0.08 + ft, WALNUT, tex=WOOD))
        surfaces.append(
            surface(
                "shelf",
                0.08 + ft,
                -hw + ft,
                hw - ft,
                -hd + ft,
                hd - ft,
                clearance=h - 0.012 - ft - (0.08 + ft),
                inset=0.02,
            )
        )
    else:
        parts = [
            box(-hw, hw, -hd, hd, h - 0.04, h, WHITE),
            box(-hw + 0.04, hw - 0.04, -hd + 0.04, hd - 0.04, 0.05, h - 0.04, shade(WHITE, 0.85)),
            box(-hw + 0.08, hw - 0.08, -hd + 0.08, hd - 0.08, 0.0, 0.05, CHARCOAL),
        ]
        parts += _fronts(
            -hw + 0.06, hw - 0.06, 0.12, h - 0.06, hd - 0.04, 2, [(1, "drawer")], WALNUT, BLACK, knobs=True
        )
    return _spec("CoffeeTable", v, Placement.FLOOR_FREE, parts, 20.0, surfaces=surfaces)


@register("SideTable", 3)
def side_table(v: int) -> AssetSpec:
    """Small table: square on legs, round pedestal, or a cube with a drawer and open shelf."""
    if v == 0:
        s, h = 0.45, 0.55
        parts = [box(-s / 2, s / 2, -s / 2, s / 2, h - 0.03, h, PINE, tex=WOOD)]
        parts += _legs(s / 2 - 0.035, s / 2 - 0.035, 0.0, h - 0.03, 0.04, shade(PINE, 0.85))
        parts.append(
            box(-s / 2 + 0.05, s / 2 - 0.05, -s / 2 + 0.05, s / 2 - 0.05, 0.14, 0.16, shade(PINE, 0.92))
        )
        half = s / 2
    elif v == 1:
        r, h = 0.23, 0.6
        parts = [
            cylinder(r, h - 0.025, h, 0, 0, STONE, tex=MARBLE),
            cylinder(0.02, 0.02, h - 0.025, 0, 0, BLACK),
            cylinder(0.17, 0.0, 0.02, 0, 0, BLACK),
        ]
        half = r / math.sqrt(2)
    else:
        s, h = 0.42, 0.5
        parts = [
            box(-s / 2, s / 2, -s / 2, s / 2, 0.0, h - 0.025, shade(WHITE, 0.85)),
            box(-s / 2, s / 2, -s / 2, s / 2, h - 0.025, h, WHITE),
        ]
        parts.append(
            box(-s / 2 + 0.03, s / 2 - 0.03, s / 2, s / 2 + 0.002, 0.05, 0.27, CHARCOAL, False)
        )  # niche
        parts += _fronts(
            -s / 2 + 0.02, s / 2 - 0.02, 0.30, h - 0.03, s / 2, 1, [(1, "drawer")], WHITE, OAK, knobs=True
        )
        half = s / 2
    return _spec(
        "SideTable", v, Placement.FLOOR_FREE, parts, 8.0, surfaces=[surface("top", h, -half, half, -half, half)]
    )


@register("Desk", 3)
def desk(v: int) -> AssetSpec:
    """Build a writing desk; the knee space at +y stays open for a chair."""
    w, d, h = [(1.2, 0.6, 0.75), (1.4, 0.7, 0.75), (1.1, 0.55, 0.75)][v]
    hw, hd = w / 2, d / 2
    t = 0.03
    if v == 0:
        parts = [box(-hw, hw, -hd, hd, h - t, h, OAK, tex=WOOD)]
        parts += _legs(hw - 0.04, hd - 0.04, 0.0, h - t, 0.05, OAK)
        parts.append(
            box(-hw + 0.065, hw - 0.065, -hd + 0.02, -hd + 0.04, h - t - 0.25, h - t, shade(OAK, 0.9), tex=WOOD)
        )
        parts += _fronts(
            -0.25, 0.25, h - t - 0.08, h - t, hd - 0.06, 1, [(1, "drawer")], OAK, BLACK, knobs=True
        )
        parts.append(box(-0.25, 0.25, -hd + 0.04, hd - 0.06, h - t - 0.08, h - t, shade(OAK, 0.8), False))
    elif v == 1:
        pw = 0.42
        parts = [
            box(-hw, hw, -hd, hd, h - t, h, WHITE),
            box(hw - pw, hw - 0.01, -hd + 0.01, hd - 0.04, 0.0, h - t, shade(WHITE, 0.85)),  # pedestal
            box(-hw + 0.01, -hw + 0.04, -hd + 0.01, hd - 0.02, 0.0, h - t, WHITE),  # panel leg
            box(-hw + 0.04, hw - pw, -hd + 0.01, -hd + 0.03, 0.35, h - t, shade(WHITE, 0.9)),
        ]  # modesty
        parts += _fronts(hw - pw, hw - 0.01, 0.02, h - t, hd - 0.04, 1, [(1, "drawer")] * 3, WHITE, STEEL)
    else:
        parts = [box(-hw, hw, -hd, hd, h - 0.025, h, WALNUT, tex=WOOD)]
        ft = 0.03
        for sx in (-1, 1):  # sled frame legs
            x = sx * (hw - 0.05)
            parts += [
                box(x - ft / 2, x + ft / 2, -hd + 0.04, -hd + 0.04 + ft, 0.0, h - 0.025, BLACK),
                box(x - ft / 2, x + ft / 2, hd - 0.04 - ft, hd - 0.04, 0.0, h - 0.025, BLACK),
                box(x - ft / 2, x + ft / 2, -hd + 0.04, hd - 0.04, 0.0, 0.02, BLACK),
                box(x - ft / 2, x + ft / 2, -hd + 0.04, hd - 0.04, h - 0.025 - ft, h - 0.025, BLACK, False),
            ]
        parts.append(
            box(-hw + 0.05, hw - 0.05, -hd + 0.04, -hd + 0.04 + ft, h - 0.025 - 0.06, h - 0.025, BLACK, False)
        )
    return _spec("Desk", v, Placement.FLOOR_WALL, parts, 30.0, surfaces=[surface("top", h, -hw, hw, -hd, hd)])


# --- seating ---------------------------------------------------------------------------------

SEAT_Z = 0.45


def _seating(
    w: float,
    d: float,
    h: float,
    seats: int,
    fabric: RGBA,
    feet: RGBA,
    arm_w: float,
    leg_h: float,
    round_arms: bool,
) -> tuple[list[Part], SurfaceInfo]:
    """Upholstered sofa or armchair: base, arms, back, seat and back cushions."""
    hw, hd = w / 2, d / 2
    back_t, cush_d = 0.16, 0.17
    seat_z0 = SEAT_Z - 0.14
    arm_top = SEAT_Z + 0.18
    frame = shade(fabric, 0.85)
    cushion = shade(fabric, 1.08)
    parts: list[Part] = []
    foot = 0.045
    for sx in (-1, 1):
        for sy in (-1, 1):
            x, y = sx * (hw - 0.07), sy * (hd - 0.07)
            parts.append(box(x - foot / 2, x + foot / 2, y - foot / 2, y + foot / 2, 0.0, leg_h, feet))
    parts += [
        box(-hw + arm_w, hw - arm_w, -hd, hd - 0.02, leg_h, seat_z0, frame, tex=FABRIC),  # base
        box(-hw, hw, -hd, -hd + back_t, leg_h, h, frame, tex=FABRIC),  # back frame
    ]
    atop = arm_top - (arm_w / 2 if round_arms else 0.0)
    for sx in (-1, 1):
        x0, x1 = (hw - arm_w, hw) if sx > 0 else (-hw, -hw + arm_w)
        parts.append(box(x0, x1, -hd, hd, leg_h, atop, frame, tex=FABRIC))
        if round_arms:
            parts.append(
                Part("cylinder", (arm_w / 2, d), ((x0 + x1) / 2, 0.0, atop), frame, rpy=(math.pi / 2, 0, 0),
                     texture=FABRIC)
            )
    inner = w - 2 * arm_w
    cw = inner / seats
    gap = 0.008
    for i in range(seats):
        a = -hw + arm_w + i * cw
        parts.append(box(a + gap / 2, a + cw - gap / 2, -hd + back_t, hd, seat_z0, SEAT_Z, cushion, tex=FABRIC))
        parts.append(
            box(
                a + gap / 2,
                a + cw - gap / 2,
                -hd + back_t,
                -hd + back_t + cush_d,
                SEAT_Z,
                h - 0.05,
                cushion,
                rpy=(0.08, 0.0, 0.0),
                tex=FABRIC,
            )
        )
    seat = surface("seat", SEAT_Z, -hw + arm_w, hw - arm_w, -hd + back_t + cush_d + 0.03, hd)
    return parts, seat


@register("Sofa", 4)
def sofa(v: int) -> AssetSpec:
    """Two- or three-seat sofa, back against the wall."""
    w, d, h, seats = [(2.0, 0.9, 0.85, 3), (1.8, 0.85, 0.8, 2), (2.3, 0.95, 0.9, 3), (2.1, 0.9, 0.82, 2)][v]
    fabric, feet, arm_w, leg_h, round_arms = [
        (BLUE, WALNUT, 0.18, 0.08, False),
        (GREY, BLACK, 0.14, 0.12, False),
        (GREEN, OAK, 0.22, 0.06, True),
        (CREAM, WALNUT, 0.2, 0.08, True),
    ][v]
    parts, seat = _seating(w, d, h, seats, fabric, feet, arm_w, leg_h, round_arms)
    return _spec("Sofa", v, Placement.FLOOR_WALL, parts, 60.0, surfaces=[seat])


@register("Armchair", 3)
def armchair(v: int) -> AssetSpec:
    """Single-seat upholstered chair."""
    w, d, h = [(0.8, 0.8, 0.85), (0.75, 0.8, 0.82), (0.85, 0.85, 0.88)][v]
    fabric, feet, arm_w, leg_h, round_arms = [
        (RED, WALNUT, 0.14, 0.1, False),
        (GREY, OAK, 0.12, 0.16, False),
        (CREAM, BLACK, 0.16, 0.06, True),
    ][v]
    parts, seat = _seating(w, d, h, 1, fabric, feet, arm_w, leg_h, round_arms)
    return _spec("Armchair", v, Placement.FLOOR_FREE, parts, 25.0, surfaces=[seat])


# --- storage ---------------------------------------------------------------------------------


@register("TVStand", 3)
def tv_stand(v: int) -> AssetSpec:
    """Low media cabinet: doors with an open shelf, drawers on legs, or open cubbies."""
    w, d, h = [(1.4, 0.42, 0.5), (1.6, 0.4, 0.45), (1.2, 0.45, 0.55)][v]
    body, face, handle = [(WALNUT, WALNUT, BLACK), (WHITE, WHITE, OAK), (BLACK, CHARCOAL, STEEL)][v]
    hw, hd = w / 2, d / 2
    yf = hd - 0.018
    base = 0.12 if v == 1 else 0.04
    t = 0.022
    parts = [
        box(-hw, hw, -hd, hd, h - t, h, body, tex=_tex(body)),  # top
        box(-hw, hw, -hd, -hd + 0.02, base, h - t, shade(body, 0.7), tex=_tex(body)),  # back
        box(-hw, -hw + t, -hd, yf, base, h - t, body, tex=_tex(body)),  # sides
        box(hw - t, hw, -hd, yf, base, h - t, body, tex=_tex(body)),
        box(-hw, hw, -hd, yf, base, base + t, body),  # bottom
    ]
    surfaces = [surface("top", h, -hw, hw, -hd, hd)]
    if v == 1:
        parts += _legs(hw - 0.06, hd - 0.06, 0.0, base, 0.035, OAK, round_=True)
    else:
        parts.append(box(-hw + 0.04, hw - 0.04, -hd + 0.04, hd - 0.06, 0.0, base, CHARCOAL))
    inner_w = w - 2 * t
    if v == 0:  # door | open shelf | door
        third = inner_w / 3
        zb = base + t
        parts += _fronts(-hw + t, -hw + t + third, zb, h - t, yf, 1, [(1, "door")], face, handle)
        parts += _fronts(hw - t - third, hw - t, zb, h - t, yf, 1, [(1, "door")], face, handle)
        for x in (-hw + t + third, hw - t - third):
            parts.append(box(x - 0.01, x + 0.01, -hd + 0.02, yf, zb, h - t, body))
        mid = (zb + h - t) / 2
        parts.append(box(-third / 2 + 0.01, third / 2 - 0.01, -hd + 0.02, yf, mid - 0.01, mid + 0.01, body))
        for z0, z1 in ((zb, mid - 0.01), (mid + 0.01, h - t)):
            surfaces.append(
                surface(
                    "shelf",
                    z0,
                    -third / 2 + 0.01,
                    third / 2 - 0.01,
                    -hd + 0.02,
                    yf,
                    clearance=z1 - z0,
                    inset=0.02,
                )
            )
    elif v == 1:  # three drawers
        parts += _fronts(-hw + t, hw - t, base + t, h - t, yf, 3, [(1, "drawer")], face, handle)
    else:  # open cubbies
        zb = base + t
        for i in (1, 2):
            x = -hw + t + i * inner_w / 3
            parts.append(box(x - 0.01, x + 0.01, -hd + 0.02, yf, zb, h - t, body))
        for i in range(3):
            a = -hw + t + i * inner_w / 3 + (0.01 if i else 0.0)
            b = -hw + t + (i + 1) * inner_w / 3 - (0.01 if i < 2 else 0.0)
            surfaces.append(surface("shelf", zb, a, b, -hd + 0.02, yf, clearance=h - t - zb, inset=0.02))
        parts.append(box(-hw + t, hw - t, yf, yf + 0.004, zb - 0.02, zb, STEEL, False))  # lip
    return _spec("TVStand", v, Placement.FLOOR_WALL, parts, 35.0, surfaces=surfaces)


@register("Bookshelf", 3)
def bookshelf(v: int) -> AssetSpec:
    """Open bookcase: side panels, back panel, evenly spaced shelves; one surface per shelf."""
    w, d, h, n = [(0.8, 0.3, 1.8, 5), (0.9, 0.32, 1.6, 4), (1.0, 0.35, 2.0, 5)][v]
    wood = [OAK, WHITE, BLACK][v]
    hw, hd = w / 2, d / 2
    side, board, plinth = 0.02, 0.022, 0.07
    parts = [
        box(-hw, -hw + side, -hd, hd, 0.0, h, wood, tex=_tex(wood)),
        box(hw - side, hw, -hd, hd, 0.0, h, wood, tex=_tex(wood)),
        box(-hw + side, hw - side, -hd, -hd + 0.012, 0.0, h - board, shade(wood, 0.75), tex=_tex(wood)),  # back
        box(-hw + side, hw - side, -hd + 0.012, hd - 0.02, 0.0, plinth, shade(wood, 0.9)),  # plinth
        box(-hw, hw, -hd, hd, h - board, h, wood, tex=_tex(wood)),  # top
    ]
    x0, x1 = -hw + side, hw - side
    y0, y1 = -hd + 0.012, hd
    tops = [plinth + board + i * (h - board - plinth - board) / n for i in range(n)]
    surfaces = []
    for i, z in enumerate(tops):
        parts.append(box(x0, x1, y0, y1 - 0.005, z - board, z, wood, tex=_tex(wood)))
        nxt = tops[i + 1] - board if i + 1 < n else h - board
        surfaces.append(surface(f"shelf{i}", z, x0, x1, y0, y1, clearance=nxt - z, inset=0.02))
    surfaces.append(surface("top", h, -hw, hw, -hd, hd))
    return _spec("Bookshelf", v, Placement.FLOOR_WALL, parts, 45.0, surfaces=surfaces)


@register("Nightstand", 3)
def nightstand(v: int) -> AssetSpec:
    """Bedside cabinet with a drawer and knob."""
    w, d, h = [(0.45, 0.38, 0.55), (0.4, 0.35, 0.5), (0.5, 0.4, 0.6)][v]
    body, knob_c = [(OAK, BLACK), (WHITE, STEEL), (WALNUT, STEEL)][v]
    hw, hd = w / 2, d / 2
    yf = hd - 0.018
    parts = [box(-hw, hw, -hd, hd, h - 0.025, h, body, tex=_tex(body))]
    if v == 0:  # drawer over an open shelf, on legs
        parts += _legs(hw - 0.02, hd - 0.02, 0.0, h - 0.025, 0.035, body)
        parts.append(box(-hw + 0.035, hw - 0.035, -hd + 0.035, yf, h - 0.2, h - 0.025, shade(body, 0.8)))
        parts += _fronts(
            -hw + 0.035, hw - 0.035, h - 0.2, h - 0.025, yf, 1, [(1, "drawer")], body, knob_c, knobs=True
        )
        parts.append(box(-hw + 0.035, hw - 0.035, -hd + 0.035, hd - 0.035, 0.12, 0.14, body))
    else:
        parts.append(box(-hw, hw, -hd, yf, 0.0, h - 0.025, shade(body, 0.82), tex=_tex(body)))
        rows = [(1, "drawer"), (1, "drawer")] if v == 1 else [(0.35, "drawer"), (0.65, "door")]
        parts += _fronts(-hw + 0.01, hw - 0.01, 0.05, h - 0.03, yf, 1, rows, body, knob_c, knobs=True)
        parts.append(box(-hw + 0.01, hw - 0.01, yf, yf + 0.01, 0.0, 0.05, shade(body, 0.6), False))
    return _spec(
        "Nightstand", v, Placement.FLOOR_WALL, parts, 12.0, surfaces=[surface("top", h, -hw, hw, -hd, hd)]
    )


@register("Dresser", 3)
def dresser(v: int) -> AssetSpec:
    """Chest of drawers: 2-3 rows with handles."""
    w, d, h = [(1.2, 0.48, 0.85), (1.0, 0.45, 0.92), (1.4, 0.5, 0.8)][v]
    body, handle, cols, rows, leg_h = [
        (WHITE, STEEL, 2, 3, 0.06),
        (WALNUT, STEEL, 1, 3, 0.08),
        (PINE, BLACK, 3, 2, 0.18),
    ][v]
    hw, hd = w / 2, d / 2
    yf = hd - 0.018
    parts = [
        box(-hw, hw, -hd, hd, h - 0.03, h, body, tex=_tex(body)),
        box(-hw, hw, -hd, yf, leg_h, h - 0.03, shade(body, 0.8), tex=_tex(body)),
    ]
    if v == 2:
        parts += _legs(hw - 0.05, hd - 0.05, 0.0, leg_h, 0.04, BLACK, round_=True)
    else:
        parts.append(box(-hw + 0.03, hw - 0.03, -hd + 0.03, yf - 0.02, 0.0, leg_h, shade(body, 0.6)))
    parts += _fronts(
        -hw + 0.01, hw - 0.01, leg_h + 0.01, h - 0.035, yf, cols, [(1, "drawer")] * rows, body, handle
    )
    return _spec(
        "Dresser", v, Placement.FLOOR_WALL, parts, 50.0, surfaces=[surface("top", h, -hw, hw, -hd, hd)]
    )


@register("Wardrobe", 3)
def wardrobe(v: int) -> AssetSpec:
    """Tall two-door wardrobe (one variant with a mirror door, one with drawers below)."""
    w, d, h = [(1.0, 0.58, 2.0), (1.2, 0.6, 2.1), (1.3, 0.55, 1.9)][v]
    body, handle = [(WHITE, DARK_STEEL), (WALNUT, STEEL), (OAK, BLACK)][v]
    hw, hd = w / 2, d / 2
    yf = hd - 0.02
    parts = [
        box(-hw, hw, -hd, yf, 0.08, h - 0.04, shade(body, 0.8), tex=_tex(body)),
        box(-hw + 0.02, hw - 0.02, -hd, yf - 0.03, 0.0, 0.08, shade(body, 0.6)),
        box(-hw - 0.015, hw + 0.015, -hd, hd + 0.015, h - 0.04, h, body, tex=_tex(body)),  # crown
    ]
    if v == 2:
        parts += _fronts(-hw, hw, 0.08, h - 0.04, yf, 2, [(0.78, "door"), (0.22, "drawer")], body, handle)
    else:
        parts += _fronts(-hw, hw, 0.08, h - 0.04, yf, 2, [(1, "door")], body, handle)
    if v == 1:  # mirror on the left door
        parts.append(box(-hw + 0.06, -0.06, yf + 0.018, yf + 0.021, 0.25, h - 0.2, MIRROR, False))
    return _spec("Wardrobe", v, Placement.FLOOR_WALL, parts, 90.0)


# --- bedroom ---------------------------------------------------------------------------------


@register("Bed", 3)
def bed(v: int) -> AssetSpec:
    """Double bed: frame, mattress, headboard at -y, two pillows and a duvet over the foot part."""
    w, length, head_h = [(1.4, 2.0, 1.0), (1.6, 2.05, 1.15), (1.8, 2.1, 1.1)][v]
    frame, duvet, pillow = [(WALNUT, BLUE, WHITE), (WHITE, SAND, WHITE), (GREY, GREEN, CREAM)][v]
    hw, hl = w / 2, length / 2
    rail_z, mat_z = 0.32, 0.54
    head_t = 0.06
    parts = [
        box(-hw, hw, -hl + head_t, hl, 0.10, rail_z, frame, tex=_tex(frame)),  # frame box
        box(-hw, hw, -hl, -hl + head_t, 0.0, head_h, frame, tex=_tex(frame)),  # headboard
        box(-hw + 0.03, hw - 0.03, -hl + head_t, hl - 0.02, rail_z, mat_z, shade(STONE, 0.95),
            tex=FABRIC),  # mattress
    ]
    parts += _legs(hw - 0.04, hl - 0.04, 0.0, 0.10, 0.06, shade(frame, 0.7))
    if v == 1:  # upholstered headboard panel
        parts.append(
            box(
                -hw + 0.06,
                hw - 0.06,
                -hl + head_t,
                -hl + head_t + 0.01,
                0.62,
                head_h - 0.06,
                shade(frame, 0.9),
                False,
            )
        )
    if v == 2:  # footboard
        parts.append(box(-hw, hw, hl - 0.04, hl, 0.0, 0.62, frame))
        hl_in = hl - 0.04
    else:
        hl_in = hl
    pillow_y0 = -hl + head_t + 0.04
    pw = (w - 0.2) / 2
    for sx in (-1, 1):
        xc = sx * (pw / 2 + 0.04)
        parts.append(
            box(
                xc - pw / 2,
                xc + pw / 2,
                pillow_y0,
                pillow_y0 + 0.36,
                mat_z,
                mat_z + 0.14,
                pillow,
                rpy=(0.15, 0.0, 0.0),
                tex=FABRIC,
            )
        )
    d_y0 = pillow_y0 + 0.45
    d_top = mat_z + 0.04
    drape = 0.015
    parts += [
        box(-hw + 0.03 - drape, hw - 0.03 + drape, d_y0, hl_in - 0.02 + drape, mat_z, d_top, duvet, tex=FABRIC),
        box(-hw + 0.03 - drape, -hw + 0.03, d_y0, hl_in - 0.02, 0.36, mat_z, duvet, False),
        box(hw - 0.03, hw - 0.03 + drape, d_y0, hl_in - 0.02, 0.36, mat_z, duvet, False),
        box(
            -hw + 0.03 - drape,
            hw - 0.03 + drape,
            d_y0 + 0.05,
            d_y0 + 0.3,
            d_top,
            d_top + 0.008,
            shade(duvet, 1.15),
            False,
        ),  # folded-back band
    ]
    if v != 2:
        parts.append(
            box(-hw + 0.03, hw - 0.03, hl_in - 0.02, hl_in - 0.02 + drape, 0.38, mat_z, duvet, False)
        )
    surf = surface("mattress", d_top, -hw + 0.03, hw - 0.03, d_y0, hl_in - 0.02)
    return _spec("Bed", v, Placement.FLOOR_WALL, parts, 70.0, surfaces=[surf])


# --- bathroom --------------------------------------------------------------------------------


@register("Toilet", 3)
def toilet(v: int) -> AssetSpec:
    """Toilet: tank at -y, pedestal bowl with seat ring and lid at +y (lid up on variant 1)."""
    w, d, h = [(0.38, 0.68, 0.78), (0.40, 0.70, 0.76), (0.42, 0.72, 0.80)][v]
    china = [WHITE, WHITE, CREAM][v]
    seat_c = [WHITE, shade(WHITE, 0.97), BLACK][v]
    hw, hd = w / 2, d / 2
    tank_d = 0.19
    ax, ay = hw - 0.01, 0.25
    yc = hd - ay
    bowl_top = 0.40
    prof = [(0.52, 0.0), (0.50, 0.04), (0.46, 0.16), (0.62, 0.28), (0.92, 0.36), (1.0, bowl_top)]
    meshes = {
        "bowl": _xform(lathe(prof, 28), ax, ay, 1.0, dy=yc),
        "ring": _xform(torus(0.86, 0.14, 0.0, 28, 8), ax, ay, 0.09, dy=yc, dz=bowl_top + 0.013),
        "water": _xform(lathe([(0.7, 0.0), (0.7, 0.004)], 28), ax, ay, 1.0, dy=yc, dz=bowl_top - 0.01),
    }
    lid = _xform(lathe([(0.98, 0.0), (0.98, 0.018)], 28), ax, ay, 1.0, dy=yc, dz=bowl_top + 0.026)
    if v == 1:  # lid up, leaning against the tank
        hinge = (yc - ay + 0.02, bowl_top + 0.03)
        lid = _xform(lid, roll=math.radians(100), pivot=hinge)
    meshes["lid"] = lid
    parts = [
        Part("mesh", (), (0, 0, 0), china, mesh="bowl"),
        Part("mesh", (), (0, 0, 0), seat_c, mesh="ring", collide=False),
        Part("mesh", (), (0, 0, 0), (0.78, 0.84, 0.86, 1.0), mesh="water", collide=False),
        Part("mesh", (), (0, 0, 0), seat_c, mesh="lid", collide=v != 1),
        box(-hw, hw, -hd, -hd + tank_d, bowl_top - 0.02, h - 0.03, china),  # tank
        box(-hw - 0.005, hw + 0.005, -hd, -hd + tank_d + 0.01, h - 0.03, h, shade(china, 0.97)),  # tank lid
        box(-0.1, 0.1, -hd + 0.05, yc - ay + 0.1, 0.0, bowl_top, shade(china, 0.97)),  # base under the tank
    ]
    if v == 0:
        parts.append(cylinder(0.025, h, h + 0.006, 0, -hd + tank_d / 2, STEEL, False))  # push button
    else:
        parts.append(
            box(
                -hw + 0.02,
                -hw + 0.09,
                -hd + tank_d + 0.0,
                -hd + tank_d + 0.015,
                h - 0.09,
                h - 0.075,
                STEEL,
                False,
            )
        )  # lever
    return _spec("Toilet", v, Placement.FLOOR_WALL, parts, 30.0, meshes=meshes)


@register("Bathtub", 3)
def bathtub(v: int) -> AssetSpec:
    """Built-in or claw-foot tub: outer walls, lighter inner basin, faucet at the -x end."""
    length, width, h = [(1.6, 0.75, 0.55), (1.5, 0.7, 0.5), (1.7, 0.8, 0.6)][v]
    shell = WHITE
    apron = [WHITE, BLUE, BLACK][v]
    basin = (0.86, 0.90, 0.92, 1.0)
    hl, hw = length / 2, width / 2
    z0 = 0.1 if v == 2 else 0.0  # claw-foot tub stands on feet
    t = 0.08
    parts = [
        box(-hl, hl, -hw, hw, z0, z0 + 0.07, shell),  # bottom
        box(-hl + t, hl - t, -hw + t, hw - t, z0 + 0.07, z0 + 0.09, basin),  # basin floor
        box(-hl, hl, hw - t, hw, z0, h, shell),  # walls
        box(-hl, hl, -hw, -hw + t, z0, h, shell),
        box(-hl, -hl + t, -hw + t, hw - t, z0, h, shell),
        box(hl - t, hl, -hw + t, hw - t, z0, h, shell),
        box(-hl + t, hl - t, hw - t - 0.004, hw - t, z0 + 0.09, h - 0.015, basin, False),  # inner liners
        box(-hl + t, hl - t, -hw + t, -hw + t + 0.004, z0 + 0.09, h - 0.015, basin, False),
        box(hl - t - 0.004, hl - t, -hw + t, hw - t, z0 + 0.09, h - 0.015, basin, False),
        box(-hl + t, -hl + t + 0.004, -hw + t, hw - t, z0 + 0.09, h - 0.015, basin, False),
        box(-hl + 0.01, hl - 0.01, hw, hw + 0.004, z0 + 0.01, h - 0.03, apron, False),  # front apron
        cylinder(0.025, z0 + 0.09, z0 + 0.093, -hl + t + 0.12, 0, CHARCOAL, False),  # drain
    ]
    if v == 2:
        for sx in (-1, 1):
            for sy in (-1, 1):
                x, y = sx * (hl - 0.15), sy * (hw - 0.1)
                parts.append(cylinder(0.035, 0.0, z0, x, y, STEEL))
                parts.append(Part("sphere", (0.04,), (x, y, 0.04), STEEL, collide=False))
    fx = -hl + t / 2
    parts += [
        cylinder(0.02, h, h + 0.11, fx, 0.0, STEEL, False),
        Part(
            "cylinder",
            (0.017, 0.15),
            (fx + 0.075, 0.0, h + 0.095),
            STEEL,
            rpy=(0, math.pi / 2, 0),
            collide=False,
        ),
        cylinder(0.02, h, h + 0.05, fx, -0.1, STEEL, False),
        cylinder(0.02, h, h + 0.05, fx, 0.1, STEEL, False),
        box(fx - 0.005, fx + 0.005, -0.13, -0.07, h + 0.045, h + 0.055, STEEL, False),
        box(fx - 0.005, fx + 0.005, 0.07, 0.13, h + 0.045, h + 0.055, STEEL, False),
    ]
    return _spec("Bathtub", v, Placement.FLOOR_WALL, parts, 60.0)


@register("Vanity", 3)
def vanity(v: int) -> AssetSpec:
    """Bathroom sink cabinet with a top slab; the Sink goes on its anchor."""
    w, d, h = [(0.6, 0.46, 0.82), (0.8, 0.48, 0.85), (1.0, 0.5, 0.80)][v]
    body, handle, top = [(WHITE, DARK_STEEL, STONE), (GREY, STEEL, WHITE), (OAK, BLACK, GRANITE)][v]
    hw, hd = w / 2, d / 2
    yf = hd - 0.04
    leg_h = 0.2 if v == 2 else 0.08
    parts = [
        box(-hw + 0.01, hw - 0.01, -hd, yf, leg_h, h - 0.03, shade(body, 0.8), tex=_tex(body)),
        box(-hw, hw, -hd, hd, h - 0.03, h, top, tex=_tex(top)),
    ]
    if v == 2:
        parts += _legs(hw - 0.04, hd - 0.06, 0.0, leg_h, 0.04, BLACK)
        parts.append(box(-hw + 0.04, hw - 0.04, -hd + 0.06, yf - 0.04, 0.30, 0.32, body))
    else:
        parts.append(box(-hw + 0.04, hw - 0.04, -hd + 0.02, yf - 0.05, 0.0, leg_h, CHARCOAL))
    if v == 0:
        parts += _fronts(-hw + 0.01, hw - 0.01, leg_h, h - 0.03, yf, 1, [(1, "door")], body, handle)
    elif v == 1:
        parts += _fronts(
            -hw + 0.01, hw - 0.01, leg_h, h - 0.03, yf, 2, [(0.25, "drawer"), (0.75, "door")], body, handle
        )
    else:
        parts += _fronts(-hw + 0.01, hw - 0.01, h - 0.25, h - 0.03, yf, 2, [(1, "drawer")], body, handle)
    return _spec(
        "Vanity",
        v,
        Placement.FLOOR_WALL,
        parts,
        35.0,
        surfaces=[surface("top", h, -hw, hw, -hd, hd)],
        anchors={"Sink": [(0.0, 0.0, h)]},
    )


# --- decoration ------------------------------------------------------------------------------


def _pot(r: float, ph: float, rgba: RGBA, tapered: bool) -> tuple[dict[str, Mesh], list[Part]]:
    """Make a flower pot (lathe) with a soil disc; return its meshes and parts."""
    r0 = 0.72 * r if tapered else 0.95 * r
    prof = (
        [(r0, 0.0), (r, ph - 0.03), (r * 1.06, ph - 0.03), (r * 1.06, ph)]
        if tapered
        else [(r0, 0.0), (r, 0.02), (r, ph)]
    )
    meshes = {"pot": lathe(prof, 24)}
    parts = [
        Part("mesh", (), (0, 0, 0), rgba, mesh="pot"),
        cylinder(r * 0.95, ph - 0.03, ph - 0.015, 0, 0, SOIL, False),
    ]
    return meshes, parts


@register("HousePlant", 5)
def house_plant(v: int) -> AssetSpec:
    """Potted floor plant: leafy bush, snake plant, small tree, a spiky rosette or a tall fiddle-leaf fig."""
    rng = variant_rng("HousePlant", v)
    if v == 0:  # bushy
        meshes, parts = _pot(0.14, 0.3, TERRACOTTA, True)
        for i in range(11):
            a = rng.uniform(0, 2 * math.pi)
            rr = rng.uniform(0.0, 0.1)
            rad = rng.uniform(0.07, 0.1)
            z = rng.uniform(0.4, 0.58)
            parts.append(
                Part("sphere", (rad,), (rr * math.cos(a), rr * math.sin(a), z), LEAF[i % 3], collide=False)
            )
    elif v == 1:  # snake plant: tall leaves as thin tilted boxes
        meshes, parts = _pot(0.13, 0.3, WHITE, False)
        for i in range(9):
            a = 2 * math.pi * i / 9 + rng.uniform(-0.2, 0.2)
            tilt = rng.uniform(0.05, 0.22)
            ln = rng.uniform(0.5, 0.75)
            cx = math.cos(a) * (0.04 + math.sin(tilt) * ln / 2)
            cy = math.sin(a) * (0.04 + math.sin(tilt) * ln / 2)
            parts.append(
                Part(
                    "box",
                    (0.06, 0.012, ln),
                    (cx, cy, 0.28 + ln / 2 * math.cos(tilt)),
                    LEAF[i % 3],
                    rpy=(0.0, tilt, a),
                    collide=False,
                )
            )
    elif v == 2:  # small tree
        meshes, parts = _pot(0.17, 0.36, CHARCOAL, True)
        parts.append(cylinder(0.022, 0.33, 0.9, 0, 0, WALNUT, False))
        for i in range(12):
            a = rng.uniform(0, 2 * math.pi)
            rr = rng.uniform(0.0, 0.1)
            parts.append(
                Part(
                    "sphere",
                    (rng.uniform(0.08, 0.11),),
                    (rr * math.cos(a), rr * math.sin(a), rng.uniform(0.92, 1.18)),
                    LEAF[i % 3],
                    collide=False,
                )
            )
    elif v == 3:  # rosette of arching leaves
        meshes, parts = _pot(0.15, 0.26, BLUE, False)
        for i in range(12):
            a = 2 * math.pi * i / 12
            tilt = 0.55 if i % 2 else 0.3
            ln = 0.36 if i % 2 else 0.44
            cx = math.cos(a) * (math.sin(tilt) * ln / 2)
            cy = math.sin(a) * (math.sin(tilt) * ln / 2)
            parts.append(
                Part(
                    "box",
                    (0.07, 0.01, ln),
                    (cx, cy, 0.24 + ln / 2 * math.cos(tilt)),
                    LEAF[i % 3],
                    rpy=(0.0, tilt, a),
                    collide=False,
                )
            )
    else:  # fiddle-leaf fig, about 1.6 m: a bare trunk and big leathery leaves spiralling up it
        meshes, parts = _pot(0.19, 0.42, STONE, True)
        parts.append(cylinder(0.024, 0.39, 1.2, 0, 0, WALNUT, False))
        parts.append(Part("cylinder", (0.014, 0.4), (0.06, 0.0, 1.12), WALNUT, rpy=(0.0, 0.3, 0.0), collide=False))
        for i in range(26):
            z = 0.66 + i * 0.036 + rng.uniform(-0.02, 0.02)
            ang = i * 2.4 + rng.uniform(-0.2, 0.2)
            size = 1.0 - 0.35 * i / 25
            rr = 0.1 + 0.1 * size
            parts.append(
                Part(
                    "box",
                    (0.32 * size, 0.2 * size, 0.008),
                    (rr * math.cos(ang), rr * math.sin(ang), z),
                    LEAF[i % 3],
                    rpy=(rng.uniform(-0.2, 0.2), -rng.uniform(0.35, 0.75), ang),
                    collide=False,
                )
            )
    return _spec("HousePlant", v, Placement.FLOOR_FREE, parts, 6.0 if v < 4 else 12.0, meshes=meshes)


def _carton(sx: float, sy: float, sz: float, z0: float, yaw: float = 0.0) -> list[Part]:
    """Make a taped cardboard carton with its bottom at ``z0``, rotated ``yaw`` about z."""
    c, s = math.cos(yaw), math.sin(yaw)

    def at(x: float, y: float, z: float) -> tuple[float, float, float]:
        return (x * c - y * s, x * s + y * c, z0 + z)

    rpy = (0.0, 0.0, yaw)
    tape = (0.80, 0.70, 0.52, 1.0)
    line = shade(CARDBOARD, 0.7)
    return [
        Part("box", (sx, sy, sz), at(0, 0, sz / 2), CARDBOARD, rpy=rpy),
        Part(
            "box", (0.05, sy + 0.002, 0.002), at(0, 0, sz + 0.001), tape, rpy=rpy, collide=False
        ),  # top seam
        Part("box", (0.05, 0.002, 0.08), at(0, sy / 2 + 0.001, sz - 0.04), tape, rpy=rpy, collide=False),
        Part("box", (0.05, 0.002, 0.08), at(0, -sy / 2 - 0.001, sz - 0.04), tape, rpy=rpy, collide=False),
        Part(
            "box",
            (0.004, sy + 0.002, 0.003),
            at(sx / 2 - 0.002, 0, sz - 0.0005),
            line,
            rpy=rpy,
            collide=False,
        ),  # flap folds
        Part(
            "box",
            (0.004, sy + 0.002, 0.003),
            at(-sx / 2 + 0.002, 0, sz - 0.0005),
            line,
            rpy=rpy,
            collide=False,
        ),
        Part(
            "box",
            (0.12, 0.002, 0.07),
            at(sx / 2 - 0.1, sy / 2 + 0.001, sz - 0.09),
            WHITE,
            rpy=rpy,
            collide=False,
        ),  # label
    ]


@register("Box", 3)
def cardboard_box(v: int) -> AssetSpec:
    """Build cardboard moving boxes with tape and flap lines; variant 2 is a stack of two."""
    if v == 0:
        parts = _carton(0.5, 0.4, 0.36, 0.0)
    elif v == 1:
        parts = _carton(0.6, 0.45, 0.45, 0.0, 0.0)
    else:
        parts = _carton(0.55, 0.45, 0.4, 0.0) + _carton(0.4, 0.35, 0.32, 0.4, 0.25)
    return _spec("Box", v, Placement.FLOOR_FREE, parts, 5.0 * (2 if v == 2 else 1))
