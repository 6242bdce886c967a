"""Asset builders for room structure and wall decoration; registered on import.

Rugs lie flat on the floor (one thin collision slab, pattern parts just on top without
collision). Wall assets (paintings, windows, doors, mirrors) have their back face at
``y = -depth / 2`` and their bottom at ``z = 0``; ``mount_height`` lifts them on the wall.
"""

from __future__ import annotations

import math

from acrg_bullet.library.kit import box
from acrg_bullet.library.palettes import (
    BLACK,
    BLUE,
    CHARCOAL,
    CREAM,
    GOLD,
    GREEN,
    MIRROR,
    OAK,
    OCHRE,
    RED,
    SAND,
    STEEL,
    WALNUT,
    WHITE,
    WINDOW_GLASS,
)
from acrg_bullet.library.parts import RGBA, AssetSpec, Part, Placement, variant_rng
from acrg_bullet.library.registry import register
from acrg_bullet.library.textures import WOOD

RUG_T = 0.005  # rug slab thickness
LAYER = 0.001  # thickness of one pattern layer lying on a rug


def _disc_y(r: float, y0: float, y1: float, x: float, z: float, rgba: RGBA, collide: bool = False) -> Part:
    """Make a cylinder whose axis runs along y, from ``y0`` to ``y1`` (a disc facing +y)."""
    return Part(
        "cylinder", (r, y1 - y0), (x, (y0 + y1) / 2, z), rgba, rpy=(math.pi / 2, 0.0, 0.0), collide=collide
    )


def _frame(w: float, h: float, bar: float, y0: float, y1: float, rgba: RGBA, z0: float = 0.0) -> list[Part]:
    """Four bars framing a ``w`` x ``h`` rectangle centred on x = 0, bottom at ``z0``."""
    hw = w / 2
    return [
        box(-hw, hw, y0, y1, z0, z0 + bar, rgba),
        box(-hw, hw, y0, y1, z0 + h - bar, z0 + h, rgba),
        box(-hw, -hw + bar, y0, y1, z0 + bar, z0 + h - bar, rgba),
        box(hw - bar, hw, y0, y1, z0 + bar, z0 + h - bar, rgba),
    ]


# --- rug -------------------------------------------------------------------------------------


def _layer(x0: float, x1: float, y0: float, y1: float, k: int, rgba: RGBA, yaw: float = 0.0) -> Part:
    """Make a pattern patch on pattern layer ``k`` (1 or 2) of a rug."""
    z0 = RUG_T + (k - 1) * LAYER
    return box(x0, x1, y0, y1, z0, z0 + LAYER, rgba, collide=False, rpy=(0.0, 0.0, yaw))


def _border(hx: float, hy: float, b: float, k: int, rgba: RGBA) -> list[Part]:
    """Make a rectangular band of width ``b`` whose outer edge is at ``(+-hx, +-hy)``."""
    return [
        _layer(-hx, hx, hy - b, hy, k, rgba),
        _layer(-hx, hx, -hy, -hy + b, k, rgba),
        _layer(-hx, -hx + b, -hy + b, hy - b, k, rgba),
        _layer(hx - b, hx, -hy + b, hy - b, k, rgba),
    ]


@register("Rug", 4)
def rug(v: int) -> AssetSpec:
    """Area rug: one thin slab plus a border / stripes / medallion pattern."""
    w, d = [(2.0, 1.4), (1.6, 1.0), (2.4, 1.7), (1.4, 1.0)][v]
    base, accent, second = [
        (RED, CREAM, BLUE),
        (SAND, CHARCOAL, OCHRE),
        (BLUE, CREAM, RED),
        (GREEN, CREAM, SAND),
    ][v]
    hx, hy = w / 2, d / 2
    parts = [box(-hx, hx, -hy, hy, 0.0, RUG_T, base)]
    if v == 0:  # double border and a medallion
        parts += _border(hx - 0.06, hy - 0.06, 0.08, 1, accent)
        parts += _border(hx - 0.2, hy - 0.2, 0.03, 1, second)
        parts.append(_layer(-0.32, 0.32, -0.32, 0.32, 1, accent, yaw=math.pi / 4))
        parts.append(_layer(-0.18, 0.18, -0.18, 0.18, 2, second, yaw=math.pi / 4))
    elif v == 1:  # stripes across the short side
        n = 7
        for i in range(n):
            x = -hx + (i + 0.5) * w / n
            parts.append(_layer(x - 0.05, x + 0.05, -hy + 0.04, hy - 0.04, 1, accent if i % 2 else second))
    elif v == 2:  # medallion with a border
        parts += _border(hx - 0.05, hy - 0.05, 0.12, 1, accent)
        parts.append(Part("cylinder", (0.45, LAYER), (0, 0, RUG_T + LAYER / 2), accent, collide=False))
        parts.append(Part("cylinder", (0.28, LAYER), (0, 0, RUG_T + 1.5 * LAYER), second, collide=False))
        for sx in (-1, 1):
            parts.append(_layer(sx * 0.62 - 0.12, sx * 0.62 + 0.12, -0.12, 0.12, 1, second, yaw=math.pi / 4))
    else:  # border and a few stripes along the long side
        parts += _border(hx - 0.04, hy - 0.04, 0.05, 1, accent)
        for y in (-0.2, 0.0, 0.2):
            parts.append(_layer(-hx + 0.15, hx - 0.15, y - 0.03, y + 0.03, 1, second))
    return AssetSpec("Rug", v, Placement.FLOOR_COVER, parts, mass=3.0 * w * d)


# --- wall decoration --------------------------------------------------------------------------


@register("Painting", 4)
def painting(v: int) -> AssetSpec:
    """Framed canvas with a few abstract coloured shapes."""
    w, h, bar, mount = [
        (0.6, 0.45, 0.04, 1.3),
        (0.9, 0.6, 0.05, 1.25),
        (0.4, 0.55, 0.035, 1.4),
        (1.0, 0.7, 0.06, 1.2),
    ][v]
    frame, canvas = [(WALNUT, CREAM), (BLACK, WHITE), (GOLD, SAND), (OAK, (0.78, 0.84, 0.86, 1.0))][v]
    d = 0.03
    y0 = -d / 2
    rng = variant_rng("Painting", v)
    palette = [RED, BLUE, GREEN, OCHRE, CHARCOAL, WALNUT, (0.85, 0.55, 0.45, 1.0)]
    parts = _frame(w, h, bar, y0, d / 2, frame)
    parts.append(box(-w / 2 + bar, w / 2 - bar, y0, 0.0, bar, h - bar, canvas))
    iw, ih = w - 2 * bar, h - 2 * bar
    ys = 0.0
    if v % 2 == 0:  # blocks of colour
        parts.append(
            box(
                -iw / 2 + 0.02,
                iw / 2 - 0.02,
                ys,
                ys + 0.001,
                bar + 0.02,
                bar + ih * 0.35,
                palette[int(rng.integers(len(palette)))],
                False,
            )
        )
    for i in range(4):
        c = palette[int(rng.integers(len(palette)))]
        x = rng.uniform(-0.3, 0.3) * iw
        z = bar + ih * rng.uniform(0.3, 0.7)
        s = min(iw, ih) * rng.uniform(0.15, 0.3)
        yy = ys + 0.001 * (i + 2)
        if i % 2 == 0:
            parts.append(_disc_y(s, yy - 0.001, yy, x, z, c))
        else:
            parts.append(
                box(x - s, x + s * rng.uniform(0.5, 1.0), yy - 0.001, yy, z - s * 0.8, z + s * 0.6, c, False)
            )
    return AssetSpec("Painting", v, Placement.WALL, parts, mount_height=mount, mass=2.0 + 3 * w * h)


@register("Window", 3)
def window(v: int) -> AssetSpec:
    """Window: frame, pale blue glass panes, mullions and a sill."""
    w, h, d = [(1.0, 1.2, 0.07), (1.4, 1.3, 0.08), (0.8, 1.0, 0.06)][v]
    frame_c = [WHITE, OAK, CHARCOAL][v]
    hw, y0 = w / 2, -d / 2
    sill_h, bar = 0.035, 0.06
    fy1 = y0 + d * 0.6
    parts = [box(-hw - 0.04, hw + 0.04, y0, d / 2, 0.0, sill_h, frame_c)]  # sill
    parts += _frame(w, h - sill_h, bar, y0, fy1, frame_c, z0=sill_h)
    gz0, gz1 = sill_h + bar, h - bar
    parts.append(box(-hw + bar, hw - bar, y0, y0 + d * 0.35, gz0, gz1, WINDOW_GLASS))
    mb = 0.035
    my0, my1 = y0 + d * 0.3, fy1 - 0.005
    if v == 0:  # two casements, each with a transom bar
        parts.append(box(-mb / 2, mb / 2, my0, my1, gz0, gz1, frame_c, False))
        zt = gz0 + (gz1 - gz0) * 0.7
        parts.append(box(-hw + bar, hw - bar, my0, my1, zt - mb / 2, zt + mb / 2, frame_c, False))
    elif v == 1:  # three lights, fixed top strip
        for x in (-w / 6 + bar / 3, w / 6 - bar / 3):
            parts.append(box(x - mb / 2, x + mb / 2, my0, my1, gz0, gz1, frame_c, False))
        zt = gz1 - 0.3
        parts.append(box(-hw + bar, hw - bar, my0, my1, zt - mb / 2, zt + mb / 2, frame_c, False))
    else:  # sash window: a 2 x 2 grid of panes per sash
        zm = (gz0 + gz1) / 2
        parts.append(box(-hw + bar, hw - bar, my0, my1, zm - 0.025, zm + 0.025, frame_c, False))
        parts.append(box(-0.012, 0.012, my0, my1, gz0, gz1, frame_c, False))
        for zz in ((gz0 + zm) / 2, (zm + gz1) / 2):
            parts.append(box(-hw + bar, hw - bar, my0, my1, zz - 0.012, zz + 0.012, frame_c, False))
    return AssetSpec("Window", v, Placement.WALL, parts, mount_height=0.9, mass=15.0 + 10 * w * h)


@register("Door", 3)
def door(v: int) -> AssetSpec:
    """Interior door: leaf with panel detail inside a casing, lever handle at 1 m."""
    lw, lh = [(0.8, 2.0), (0.85, 2.03), (0.9, 2.05)][v]
    leaf_c, casing_c, handle_c = [
        (WHITE, WHITE, STEEL),
        (OAK, WHITE, BLACK),
        ((0.55, 0.6, 0.62, 1.0), WHITE, STEEL),
    ][v]
    cw = 0.07
    y0 = -0.03
    hw = lw / 2
    leaf_y1 = 0.01
    parts = [
        box(-hw, hw, y0, leaf_y1, 0.0, lh, leaf_c, tex=WOOD if leaf_c == OAK else None),  # leaf
        box(-hw - cw, -hw, y0, 0.015, 0.0, lh + cw, casing_c),  # casing
        box(hw, hw + cw, y0, 0.015, 0.0, lh + cw, casing_c),
        box(-hw, hw, y0, 0.015, lh, lh + cw, casing_c),
    ]
    py0, py1 = leaf_y1, leaf_y1 + 0.004
    panel = tuple(min(1.0, c * 0.9) for c in leaf_c[:3]) + (1.0,)
    if v == 0:  # four raised panels
        for x0, x1 in ((-hw + 0.1, -0.04), (0.04, hw - 0.1)):
            parts.append(box(x0, x1, py0, py1, 0.15, 0.85, panel, False))
            parts.append(box(x0, x1, py0, py1, 1.15, lh - 0.15, panel, False))
    elif v == 1:  # horizontal grooves
        for z in (0.4, 0.8, 1.2, 1.6):
            parts.append(
                box(
                    -hw + 0.08,
                    hw - 0.08,
                    py0,
                    py0 + 0.002,
                    z - 0.006,
                    z + 0.006,
                    tuple(c * 0.7 for c in leaf_c[:3]) + (1.0,),
                    False,
                )
            )
    else:  # glass light over a low panel
        parts.append(box(-hw + 0.14, hw - 0.14, py0, py1, 1.1, lh - 0.15, WINDOW_GLASS, False))
        parts.append(box(-hw + 0.14, hw - 0.14, py0, py1, 0.2, 0.9, panel, False))
    hx = hw - 0.07
    parts += [
        _disc_y(0.025, leaf_y1, leaf_y1 + 0.008, hx, 1.0, handle_c),
        box(hx - 0.012, hx + 0.012, leaf_y1 + 0.008, leaf_y1 + 0.02, 0.988, 1.012, handle_c, False),
        box(hx - 0.12, hx, leaf_y1 + 0.012, 0.03, 0.99, 1.01, handle_c, False),  # lever
        _disc_y(0.008, leaf_y1, leaf_y1 + 0.004, hx, 0.93, handle_c),  # keyhole rose
    ]
    return AssetSpec("Door", v, Placement.WALL, parts, mount_height=0.0, mass=25.0)


@register("Mirror", 3)
def mirror(v: int) -> AssetSpec:
    """Bathroom mirror: thin frame and light silver-blue glass (round on variant 2)."""
    d = 0.03
    y0 = -d / 2
    if v == 2:
        r = 0.35
        parts = [
            _disc_y(r, y0, d / 2 - 0.004, 0.0, r, BLACK, collide=True),
            _disc_y(r - 0.03, d / 2 - 0.004, d / 2, 0.0, r, MIRROR),
        ]
        return AssetSpec("Mirror", v, Placement.WALL, parts, mount_height=1.1, mass=6.0)
    w, h, bar, frame_c = [(0.6, 0.8, 0.03, STEEL), (0.5, 0.7, 0.05, WALNUT)][v]
    parts = _frame(w, h, bar, y0, d / 2, frame_c)
    parts.append(box(-w / 2 + bar, w / 2 - bar, y0, d / 2 - 0.006, bar, h - bar, MIRROR))
    parts.append(
        box(
            -w / 2 + bar + 0.04,
            -w / 2 + bar + 0.07,
            d / 2 - 0.006,
            d / 2 - 0.005,
            h * 0.55,
            h - bar - 0.05,
            (0.92, 0.95, 0.97, 1.0),
            False,
        )
    )  # highlight
    return AssetSpec("Mirror", v, Placement.WALL, parts, mount_height=1.1, mass=5.0)
