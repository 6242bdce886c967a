"""Asset builders of the 22 target categories (:data:`acrg_bullet.config.TARGET_CATEGORIES`).

Every builder follows the frame convention of :mod:`acrg_bullet.library.parts` (front at +y,
lowest point at z = 0). The collector :class:`~acrg_bullet.library.kit.Asset` gathers parts and
meshes and, when the spec is made, moves everything so that the footprint is centred on the origin
and the lowest point lies at z = 0. Colours come from palettes shared with other kinds so that
colour alone never gives a category away.
"""

from __future__ import annotations

import math

from acrg_bullet.library.kit import ALONG_X, ALONG_Y, ZERO, Asset, moved, tint
from acrg_bullet.library.palettes import (
    COPPER,
    GREY,
    LIT_GREEN,
    LIT_RED,
    MUSTARD,
    OFF_WHITE,
    SCREEN,
    WARM_LIGHT,
    WHITE,
    WOOD_DARK,
    WOOD_LIGHT,
    WOOD_MID,
)

# the objects' own shades of these names (see acrg_bullet.library.palettes)
from acrg_bullet.library.palettes import OBJECT_BLACK as BLACK
from acrg_bullet.library.palettes import OBJECT_BLUE as BLUE
from acrg_bullet.library.palettes import OBJECT_CHARCOAL as CHARCOAL
from acrg_bullet.library.palettes import OBJECT_CREAM as CREAM
from acrg_bullet.library.palettes import OBJECT_DARK_STEEL as DARK_STEEL
from acrg_bullet.library.palettes import OBJECT_GLASS as GLASS
from acrg_bullet.library.palettes import OBJECT_GREEN as GREEN
from acrg_bullet.library.palettes import OBJECT_RED as RED
from acrg_bullet.library.palettes import OBJECT_STEEL as STEEL
from acrg_bullet.library.parts import (
    RGBA,
    AssetSpec,
    Placement,
    Vec3,
    add,
    lathe,
    rotate_rpy,
    torus,
)
from acrg_bullet.library.registry import register
from acrg_bullet.library.textures import METAL


def _profile(r0: float, r1: float, z0: float, z1: float, power: float,
             n: int = 8) -> list[tuple[float, float]]:
    """Return a vessel wall from radius ``r0`` at ``z0`` to ``r1`` at ``z1``; power > 1 bulges out."""
    pts = []
    for i in range(n + 1):
        s = i / n
        pts.append((r0 + (r1 - r0) * (1 - (1 - s) ** power), z0 + (z1 - z0) * s))
    return pts


def _vessel(r_base: float, r_rim: float, height: float, wall: float, power: float = 2.0,
            foot: float = 0.0) -> list[tuple[float, float]]:
    """Return the closed lathe profile of an open vessel (bowl, basin, pan) with a hollow inside."""
    outer = [(0.0, 0.0), (r_base, 0.0)]
    if foot:
        outer += [(r_base, foot), (r_base * 1.08, foot)]
    outer += _profile(r_base * (1.08 if foot else 1.0), r_rim, foot, height, power)[1:]
    inner = [(max(r - wall, 0.0), max(z, foot + wall)) for r, z in reversed(outer[-9:])]
    return outer + inner + [(0.0, foot + wall)]


# --- shared details -----------------------------------------------------------------------------

_SEGMENTS = {"0": "abcdef", "1": "bc", "2": "abdeg", "3": "abcdg", "4": "bcfg", "5": "acdfg",
             "6": "acdefg", "7": "abc", "8": "abcdefg", "9": "abcdfg"}


def _digits(a: Asset, text: str, cx: float, y: float, cz: float, h: float, rgba: RGBA) -> None:
    """Add seven-segment ``text`` (digits and ':') on a face at depth ``y`` facing +y."""
    w, t = 0.5 * h, 0.14 * h
    step = 0.75 * h
    x = cx + step * (len(text) - 1) / 2  # the viewer at +y sees -x on the right
    seg = {"a": (0, h / 2, 1), "d": (0, -h / 2, 1), "g": (0, 0, 1), "f": (-w / 2, h / 4, 0),
           "b": (w / 2, h / 4, 0), "e": (-w / 2, -h / 4, 0), "c": (w / 2, -h / 4, 0)}
    for ch in text:
        if ch == ":":
            for dz in (-h / 4, h / 4):
                a.box((t, 0.001, t), (x, y, cz + dz), rgba, collide=False)
        for s in _SEGMENTS.get(ch, ""):
            dx, dz, horiz = seg[s]
            size = (w, 0.001, t) if horiz else (t, 0.001, h / 2)
            a.box(size, (x - dx, y, cz + dz), rgba, collide=False)
        x -= step


def _dial(a: Asset, name: str, centre: Vec3, r: float, face: RGBA, ink: RGBA, bezel: RGBA,
          time: tuple[float, float] = (10.1, 2.0)) -> None:
    """Add a round clock dial facing +y: face disc, bezel ring, hour marks and two hands.

    Seen from the front (+y) the viewer's right is -x, so clockwise angles go towards -x.
    """
    x, y, z = centre
    a.cyl(r, 0.002, (x, y + 0.001, z), face, collide=False, rpy=ALONG_Y)
    a.mesh(name, moved(torus(r, 0.004, 0.0, 32, 8), rpy=ALONG_Y, xyz=(x, y + 0.002, z)), bezel, False)
    for k in range(12):
        ang = 2 * math.pi * k / 12
        a.box((0.0025, 0.001, 0.008 if k % 3 == 0 else 0.004),
              (x - 0.82 * r * math.sin(ang), y + 0.0025, z + 0.82 * r * math.cos(ang)), ink,
              collide=False, rpy=(0.0, -ang, 0.0))
    for hours, length, width in ((time[0] / 12, 0.5 * r, 0.004), (time[1] / 12, 0.75 * r, 0.0025)):
        ang = 2 * math.pi * hours
        a.box((width, 0.001, length),
              (x - length / 2 * math.sin(ang), y + 0.003, z + length / 2 * math.cos(ang)), ink,
              collide=False, rpy=(0.0, -ang, 0.0))
    a.cyl(0.003, 0.003, (x, y + 0.003, z), ink, collide=False, rpy=ALONG_Y)


def _buttons(a: Asset, x0: float, y0: float, z: float, nx: int, ny: int, dx: float, dy: float,
             r: float, rgba: RGBA) -> None:
    """Add a grid of round buttons on a horizontal face at height ``z``."""
    for i in range(nx):
        for j in range(ny):
            a.cyl(r, 0.002, (x0 + i * dx, y0 - j * dy, z + 0.001), rgba, collide=False)


def _front_buttons(a: Asset, xs: list[float], zs: list[float], y: float, size: float, rgba: RGBA) -> None:
    """Add square push buttons on a face at depth ``y`` facing +y."""
    for x in xs:
        for z in zs:
            a.box((size, 0.004, size * 0.7), (x, y + 0.002, z), rgba, collide=False)


# --- small objects on surfaces ----------------------------------------------------------------


@register("AlarmClock", 4)
def alarm_clock(v: int) -> AssetSpec:
    """Build digital clocks (lit seven-segment digits), a twin-bell clock and an arched mantel clock."""
    a = Asset()
    if v in (0, 3):
        w, d, h, body, lit = ((0.15, 0.07, 0.10, WHITE, LIT_RED),
                              (0.13, 0.08, 0.11, WOOD_MID, LIT_GREEN))[v // 3]
        a.rounded_box((w, d, h), ZERO, 0.012, body)
        fw, fh = w - 0.022, h * 0.58
        a.box((fw, 0.002, fh), (0, d / 2 + 0.001, h * 0.47), BLACK, collide=False)
        _digits(a, "12:30", 0, d / 2 + 0.0025, h * 0.47, fh * 0.6, lit)
        a.box((w * 0.45, 0.025, 0.006), (0, -0.005, h + 0.003), tint(body, 0.8), collide=False)  # snooze
        a.cyl(0.005, 0.004, (w * 0.35, -0.01, h + 0.002), CHARCOAL, collide=False)
    elif v == 1:
        r, foot = 0.04, 0.012
        cz = foot + r
        for s in (-1, 1):  # feet and bells
            a.box((0.02, 0.065, foot), (s * 0.03, 0, foot / 2), CHARCOAL)
            a.rod((s * 0.022, 0, cz - r * 0.8), (s * 0.03, 0, foot), 0.004, STEEL)
            bell = lathe([(0.0, 0.026), (0.012, 0.024), (0.02, 0.016), (0.024, 0.006), (0.025, 0.0)], 20)
            a.mesh(f"bell{s + 1}", moved(bell, rpy=(0.0, s * 0.5, 0.0), xyz=(s * 0.032, 0, cz + r * 0.82)),
                   STEEL, collide=False)
        a.cyl(r, 0.04, (0, 0, cz), RED, rpy=ALONG_Y)
        a.rod((-0.034, 0, cz + r + 0.018), (0.034, 0, cz + r + 0.018), 0.0025, STEEL)  # bell bridge
        a.rod((0, 0, cz + r), (0, 0, cz + r + 0.024), 0.002, STEEL)
        a.sphere(0.005, (0, 0, cz + r + 0.026), STEEL, collide=False)  # hammer
        _dial(a, "bezel", (0, 0.02, cz), r * 0.88, WHITE, BLACK, STEEL)
    else:
        w, d, hb = 0.11, 0.065, 0.055  # the arch (radius w / 2) rests on a box as tall as hb
        a.box((w + 0.014, d + 0.01, 0.01), (0, 0, 0.005), WOOD_DARK)
        a.box((w, d, hb), (0, 0, 0.01 + hb / 2), WOOD_LIGHT)
        a.cyl(w / 2, d, (0, 0, 0.01 + hb), WOOD_LIGHT, rpy=ALONG_Y)
        _dial(a, "bezel", (0, d / 2, 0.01 + hb), 0.04, CREAM, BLACK, MUSTARD, time=(4.0, 9.0))
    return a.spec("AlarmClock", v, Placement.SURFACE, mass=0.3)


@register("Book", 4)
def book(v: int) -> AssetSpec:
    """Build a closed book lying flat: cover slabs, spine at -x, off-white page block on three sides."""
    w, d, t, cover, band = ((0.16, 0.24, 0.032, RED, MUSTARD), (0.19, 0.27, 0.045, BLUE, OFF_WHITE),
                            (0.15, 0.23, 0.02, GREEN, CREAM), (0.175, 0.25, 0.036, CHARCOAL, RED))[v]
    a = Asset()
    c, lip = 0.003, 0.004
    for z in (c / 2, t - c / 2):
        a.box((w, d, c), (0, 0, z), cover)
    a.box((0.006, d, t), (-w / 2 + 0.003, 0, t / 2), tint(cover, 0.85))  # spine
    a.box((w - 0.006 - lip, d - 2 * lip, t - 2 * c), (-lip / 2 + 0.003, 0, t / 2), OFF_WHITE)
    for dy in (-d * 0.35, d * 0.35):  # bands on the spine and a label on the cover
        a.box((0.001, 0.008, t * 0.8), (-w / 2 - 0.0005, dy, t / 2), band, collide=False)
    a.box((w * 0.55, d * 0.18, 0.001), (0.01, d * 0.2, t + 0.0005), band, collide=False)
    return a.spec("Book", v, Placement.SURFACE, mass=0.5)


@register("Bowl", 4)
def bowl(v: int) -> AssetSpec:
    """Build a lathed bowl with a foot ring, a hollow inside and a rounded rim."""
    r, h, power, colour, inside = ((0.08, 0.075, 2.2, WHITE, WHITE), (0.10, 0.065, 1.5, BLUE, OFF_WHITE),
                                   (0.07, 0.085, 2.8, CREAM, CREAM), (0.09, 0.07, 1.8, GREEN, WHITE))[v]
    a = Asset()
    base, wall, foot = r * 0.42, 0.005, 0.008
    a.lathe("body", _vessel(base, r, h, wall, power, foot), colour)
    if inside != colour:  # a differently glazed inside
        gap = wall + 0.0008
        wall_pts = _profile(base * 1.08, r, foot, h - 0.002, power)[1:]
        a.lathe("glaze", [(0.0, foot + gap)] + [(max(q - gap, 0), max(z, foot + gap)) for q, z in wall_pts],
                inside, collide=False)
    a.ring("rim", r - wall / 2, wall / 2, h, colour)
    return a.spec("Bowl", v, Placement.SURFACE, mass=0.3)


@register("CellPhone", 4)
def cell_phone(v: int) -> AssetSpec:
    """Build a phone lying flat: screen up (dark glass, bezel, front camera) or face down (camera island)."""
    w, d, t, body, bezel, style = ((0.07, 0.15, 0.008, BLACK, 0.003, "up"),
                                   (0.067, 0.138, 0.009, WHITE, 0.006, "home"),
                                   (0.072, 0.152, 0.008, DARK_STEEL, 0.0025, "down"),
                                   (0.078, 0.162, 0.0085, BLUE, 0.003, "up"))[v]
    a = Asset()
    a.box((w, d, t), (0, 0, t / 2), body)
    a.box((0.0008, 0.022, 0.003), (w / 2 + 0.0004, 0.03, t / 2), tint(body, 0.7), collide=False)
    if style == "down":  # the back: a camera island on the top corner, lenses and a logo
        cx, cy = -w / 2 + 0.017, d / 2 - 0.019
        a.box((0.026, 0.028, 0.0012), (cx, cy, t + 0.0006), tint(body, 0.6), collide=False)
        for dx, dy in ((-0.005, 0.006), (-0.005, -0.006), (0.006, 0.0)):
            a.cyl(0.0042, 0.001, (cx + dx, cy + dy, t + 0.0015), BLACK, collide=False)
            a.cyl(0.002, 0.0012, (cx + dx, cy + dy, t + 0.0018), GLASS, collide=False)
        a.cyl(0.006, 0.0004, (0, 0.0, t + 0.0002), tint(body, 1.3), collide=False)
    else:
        ends = 0.018 if style == "home" else bezel  # bezel above and below the screen
        a.box((w - 2 * bezel, d - 2 * ends, 0.0006), (0, 0, t + 0.0003), SCREEN, collide=False)
        cam = (0.012, d / 2 - ends / 2) if style == "home" else (0.0, d / 2 - bezel - 0.005)
        cam = (cam[0], cam[1], t + 0.0008)
        a.cyl(0.0018, 0.001, cam, CHARCOAL, collide=False)
        if style == "home":
            a.box((0.012, 0.0015, 0.0006), (0, d / 2 - 0.009, t + 0.0003), CHARCOAL, collide=False)
            a.cyl(0.0055, 0.0008, (0, -d / 2 + 0.009, t + 0.0004), tint(body, 0.85), collide=False)
    return a.spec("CellPhone", v, Placement.SURFACE, mass=0.2)


# --- furniture-sized targets ------------------------------------------------------------------


def _chair_legs(a: Asset, sw: float, sd: float, h_front: float, h_back: float, t: float, rgba: RGBA) -> None:
    """Add four square legs; the back pair rises to ``h_back`` to carry the backrest (back at -y)."""
    for sx in (-1, 1):
        x = sx * (sw / 2 - t / 2)
        a.box((t, t, h_front), (x, sd / 2 - t / 2, h_front / 2), rgba)
        a.box((t, t, h_back), (x, -sd / 2 + t / 2, h_back / 2), rgba)


def _star_base(a: Asset, r: float, hub: float, frame: RGBA, castor: RGBA) -> None:
    """Add a five-star swivel base of reach ``r`` on castors, its hub at height ``hub``."""
    for k in range(5):
        ang = 2 * math.pi * k / 5 + math.pi / 2
        end = (r * math.cos(ang), r * math.sin(ang))
        a.bar((0, 0, hub), (end[0], end[1], 0.06), 0.036, 0.022, frame, collide=True)
        a.box((0.028, 0.02, 0.02), (end[0], end[1], 0.05), frame, collide=False)
        a.sphere(0.024, (end[0], end[1], 0.024), castor)
        a.cyl(0.025, 0.014, (end[0], end[1], 0.024), tint(castor, 1.3), collide=False, rpy=(0.0, math.pi / 2, ang))


def _desk_chair(a: Asset, v: int) -> None:
    """Add a desk chair: five-star base, gas column, swivel seat and a backrest (variants 4-6 of Chair)."""
    if v == 4:  # task chair: mesh back in a frame, T armrests
        frame, seat_c, mesh = WHITE, CHARCOAL, GREY
        _star_base(a, 0.31, 0.085, DARK_STEEL, CHARCOAL)
        a.cyl(0.04, 0.06, (0, 0, 0.09), frame)
        a.cyl(0.024, 0.3, (0, 0, 0.27), DARK_STEEL)
        a.box((0.22, 0.24, 0.04), (0, 0, 0.42), frame, collide=False)  # the swivel mechanism
        a.rounded_box((0.49, 0.47, 0.07), (0, 0.01, 0.44), 0.025, seat_c)
        tilt = 0.14
        for sx in (-1, 1):  # back frame uprights and the arms
            a.bar((sx * 0.22, -0.22, 0.5), (sx * 0.215, -0.22 - math.sin(tilt) * 0.45, 0.5 + math.cos(tilt) * 0.45),
                  0.03, 0.03, frame, collide=True)
            a.box((0.03, 0.03, 0.2), (sx * 0.235, -0.05, 0.6), frame, collide=False)
            a.box((0.07, 0.25, 0.03), (sx * 0.235, -0.03, 0.705), CHARCOAL, collide=False)
        top_y, top_z = -0.22 - math.sin(tilt) * 0.45, 0.5 + math.cos(tilt) * 0.45
        a.box((0.46, 0.03, 0.035), (0, top_y, top_z), frame)
        a.box((0.41, 0.012, 0.4), (0, -0.22 - math.sin(tilt) * 0.22, 0.5 + math.cos(tilt) * 0.23), mesh,
              rpy=(tilt, 0, 0))
        a.box((0.42, 0.02, 0.06), (0, -0.24 - math.sin(tilt) * 0.1, 0.6), frame, collide=False, rpy=(tilt, 0, 0))
        a.box((0.05, 0.06, 0.1), (0, -0.2, 0.47), frame, collide=False)  # back to seat bracket
    elif v == 5:  # armless chair: polished base, fabric seat, small back on a curved spine
        frame, fabric = STEEL, BLUE
        _star_base(a, 0.3, 0.08, frame, BLACK)
        a.cyl(0.035, 0.05, (0, 0, 0.08), frame)
        a.cyl(0.022, 0.3, (0, 0, 0.25), BLACK)
        a.box((0.18, 0.2, 0.035), (0, 0, 0.41), BLACK, collide=False)
        a.rounded_box((0.46, 0.44, 0.08), (0, 0.0, 0.425), 0.03, fabric)
        a.path([(0, -0.08, 0.43), (0, -0.22, 0.44), (0, -0.265, 0.5), (0, -0.27, 0.62)], 0.016, BLACK)
        a.box((0.04, 0.02, 0.2), (0, -0.27, 0.6), BLACK)  # the spine's collision
        a.box((0.42, 0.07, 0.3), (0, -0.245, 0.74), fabric, rpy=(0.1, 0, 0))
        a.box((0.38, 0.01, 0.26), (0, -0.208, 0.74), tint(fabric, 1.1), collide=False, rpy=(0.1, 0, 0))
    else:  # high-back executive chair: chrome base, padded leather, headrest, padded arms
        frame, leather = STEEL, WOOD_MID
        _star_base(a, 0.33, 0.09, frame, BLACK)
        a.cyl(0.045, 0.06, (0, 0, 0.095), frame)
        a.cyl(0.026, 0.28, (0, 0, 0.27), frame)
        a.box((0.24, 0.26, 0.04), (0, 0, 0.41), BLACK, collide=False)
        a.rounded_box((0.52, 0.5, 0.1), (0, 0.0, 0.425), 0.04, leather)
        tilt = 0.16
        back_h = 0.5
        cy, cz = -0.25 - math.sin(tilt) * back_h / 2, 0.47 + math.cos(tilt) * back_h / 2
        a.box((0.5, 0.1, back_h), (0, cy, cz), leather, rpy=(tilt, 0, 0))
        for k in range(4):  # the padded ribs of the back
            z = 0.55 + k * 0.11
            a.box((0.44, 0.012, 0.085), (0, cy + 0.05 * math.cos(tilt) - (z - cz) * math.sin(tilt), z),
                  tint(leather, 1.12), collide=False, rpy=(tilt, 0, 0))
        a.rounded_box((0.34, 0.1, 0.08), (0, cy - (0.9 - cz) * math.sin(tilt) + 0.012, 0.89), 0.035,
                      tint(leather, 0.9))  # headrest
        for sx in (-1, 1):
            a.box((0.035, 0.035, 0.18), (sx * 0.27, -0.05, 0.58), frame, collide=False)
            a.rounded_box((0.09, 0.34, 0.05), (sx * 0.27, -0.04, 0.66), 0.02, leather)


@register("Chair", 7)
def chair(v: int) -> AssetSpec:
    """Build a slatted wooden chair, upholstered dining chair, office chair, tube-legged shell chair,
    and three desk chairs (task chair, armless chair, executive chair).

    A person sitting faces +y, so the backrest is at -y. Variants are tagged ``dining`` (for
    tables) or ``desk`` (five-star swivel base: for desks).
    """
    a = Asset()
    if v >= 4:
        _desk_chair(a, v)
    elif v == 0:  # wooden dining chair with vertical slats
        sw, sd, seat, top, t, wood = 0.44, 0.42, 0.45, 0.90, 0.036, WOOD_MID
        _chair_legs(a, sw, sd, seat - 0.03, top, t, wood)
        a.box((sw, sd, 0.03), (0, 0, seat - 0.015), tint(wood, 1.15))
        for z in (seat - 0.06, 0.16):  # apron and stretchers
            a.box((sw - 2 * t, 0.02, 0.05 if z > 0.3 else 0.02), (0, sd / 2 - t / 2, z), wood, collide=False)
            for sx in (-1, 1):
                a.box((0.02, sd - 2 * t, 0.05 if z > 0.3 else 0.02), (sx * (sw / 2 - t / 2), 0, z), wood,
                      collide=False)
        yb = -sd / 2 + t / 2
        a.box((sw, 0.03, 0.07), (0, yb, top - 0.045), wood)
        a.box((sw - 2 * t, 0.025, 0.03), (0, yb, seat + 0.1), wood, collide=False)
        for i in range(4):
            a.box((0.035, 0.015, top - seat - 0.2), (-0.12 + i * 0.08, yb, (top + seat + 0.05) / 2 - 0.03),
                  wood, collide=False)
    elif v == 1:  # upholstered dining chair on round tapered legs
        sw, sd, seat, fabric, wood = 0.46, 0.45, 0.46, GREEN, WOOD_DARK
        for sx in (-1, 1):
            for sy in (-1, 1):
                a.rod((sx * 0.19, sy * 0.18, 0.0), (sx * 0.2, sy * 0.19, seat - 0.08), 0.016, wood, True)
        a.box((sw - 0.02, sd - 0.02, 0.04), (0, 0, seat - 0.1), wood, collide=False)
        a.box((sw, sd, 0.08), (0, 0, seat - 0.04), fabric)
        a.box((sw - 0.02, sd - 0.02, 0.008), (0, 0, seat + 0.002), tint(fabric, 1.1), collide=False)
        tilt = 0.12
        back_h = 0.47
        y0, z0 = -sd / 2 + 0.03, seat - 0.02
        centre = (0.0, y0 - math.sin(tilt) * back_h / 2, z0 + math.cos(tilt) * back_h / 2)
        a.box((sw - 0.02, 0.06, back_h), centre, fabric, rpy=(tilt, 0, 0))
        a.box((sw - 0.06, 0.005, back_h - 0.06), (0, centre[1] + 0.03 * math.cos(tilt),
                                                  centre[2] + 0.03 * math.sin(tilt)), tint(fabric, 1.1),
              collide=False, rpy=(tilt, 0, 0))
    elif v == 2:  # office chair: five-star base, gas column, cushioned seat and back, armrests
        frame, cushion = BLACK, CHARCOAL
        for k in range(5):
            ang = 2 * math.pi * k / 5 + math.pi / 2
            end = (0.30 * math.cos(ang), 0.30 * math.sin(ang))
            a.bar((0, 0, 0.075), (end[0], end[1], 0.06), 0.04, 0.025, frame, collide=True)
            a.sphere(0.025, (end[0], end[1], 0.025), CHARCOAL)
            a.box((0.03, 0.02, 0.025), (end[0], end[1], 0.05), frame, collide=False)
        a.cyl(0.045, 0.05, (0, 0, 0.075), frame)
        a.cyl(0.028, 0.30, (0, 0, 0.25), DARK_STEEL)
        a.box((0.2, 0.2, 0.04), (0, 0, 0.40), frame, collide=False)
        a.box((0.48, 0.46, 0.08), (0, 0, 0.46), cushion)
        a.box((0.05, 0.05, 0.5), (0, -0.25, 0.55), frame, collide=False)
        a.box((0.44, 0.08, 0.42), (0, -0.27, 0.72), cushion, rpy=(0.1, 0, 0))
        for sx in (-1, 1):
            a.box((0.03, 0.03, 0.2), (sx * 0.22, -0.04, 0.58), frame, collide=False)
            a.box((0.06, 0.26, 0.03), (sx * 0.22, -0.02, 0.69), frame, collide=False)
    else:  # shell chair on splayed steel tubes
        shell, seat = (RED, 0.45)
        for sx in (-1, 1):
            for sy in (-1, 1):
                a.rod((sx * 0.22, sy * 0.21, 0.0), (sx * 0.15, sy * 0.14, seat - 0.035), 0.011, STEEL, True)
            a.rod((sx * 0.15, -0.14, seat - 0.035), (sx * 0.15, 0.14, seat - 0.035), 0.01, STEEL)
            a.rod((sx * 0.14, -0.19, seat - 0.02), (sx * 0.15, -0.24, seat + 0.2), 0.01, STEEL)
        a.box((0.45, 0.43, 0.025), (0, 0, seat - 0.0125), shell)
        a.box((0.45, 0.03, 0.03), (0, 0.2, seat - 0.01), shell, collide=False, rpy=(-0.4, 0, 0))
        a.box((0.46, 0.025, 0.36), (0, -0.25, seat + 0.24), shell, rpy=(0.2, 0, 0))
    tags = ("desk",) if v == 2 or v >= 4 else ("dining",)
    return a.spec("Chair", v, Placement.FLOOR_FREE, mass=5.0 if v < 4 else 11.0, tags=tags)


@register("CoffeeMachine", 3)
def coffee_machine(v: int) -> AssetSpec:
    """Build a drip machine with a glass carafe, espresso machine with a cup, pod machine with a mug.

    Each has a base with a drip tray, a tower at the back (-y) and a head overhanging the front.
    """
    w, d, h, body, trim = ((0.24, 0.32, 0.38, BLACK, STEEL), (0.28, 0.30, 0.36, STEEL, BLACK),
                           (0.20, 0.33, 0.35, WHITE, RED))[v]
    a = Asset()
    tower_d, base_h, head_h = 0.14, 0.035, 0.085
    a.box((w, d, base_h), (0, 0, base_h / 2), body)
    a.box((w, tower_d, h - base_h), (0, -d / 2 + tower_d / 2, (h + base_h) / 2), body)
    head_d = d - tower_d - 0.01
    head_y = -d / 2 + tower_d + head_d / 2
    a.box((w, head_d, head_h), (0, head_y, h - head_h / 2), body)
    a.box((w - 0.01, 0.004, 0.02), (0, -d / 2 + tower_d + head_d, h - head_h / 2), trim, collide=False)
    # drip tray with a grille
    tray_y = (-d / 2 + tower_d + d / 2) / 2
    a.box((w * 0.8, d - tower_d - 0.03, 0.012), (0, tray_y, base_h + 0.006), CHARCOAL, collide=False)
    for i in range(5):
        a.box((w * 0.76, 0.006, 0.002), (0, tray_y - 0.06 + i * 0.03, base_h + 0.013), GREY, collide=False)
    cup_y = tray_y + 0.005
    under = h - head_h  # free height under the head
    if v == 0:  # glass carafe on a warming plate, filter basket in the head
        carafe = [(0.0, 0.0), (0.055, 0.0), (0.065, 0.04), (0.06, 0.09), (0.045, 0.12), (0.048, 0.13),
                  (0.0, 0.13)]
        a.lathe("carafe", carafe, GLASS, collide=False, xy=(0, cup_y), z0=base_h + 0.012)
        a.cyl(0.05, 0.025, (0, cup_y, base_h + 0.012 + 0.12), BLACK, collide=False)
        a.bar((0, cup_y + 0.06, base_h + 0.13), (0, cup_y + 0.09, base_h + 0.05), 0.018, 0.012, BLACK)
        a.lathe("basket", [(0.0, 0.0), (0.03, 0.0), (0.07, 0.05), (0.0, 0.05)], CHARCOAL, collide=False,
                xy=(0, cup_y), z0=under - 0.045)
        a.box((0.06, 0.02, 0.2), (w / 2 + 0.005, -d / 2 + tower_d / 2, base_h + 0.15), GLASS, collide=False)
        _front_buttons(a, [-0.06, -0.03, 0.06], [h - head_h / 2], head_y + head_d / 2, 0.016, STEEL)
        _digits(a, "8:00", 0.01, head_y + head_d / 2 + 0.001, h - head_h / 2, 0.014, LIT_GREEN)
    elif v == 1:  # espresso: group head, portafilter with a handle, cup, gauge, steam wand
        a.cyl(0.035, 0.03, (0, cup_y, under - 0.015), trim, collide=False)
        a.cyl(0.033, 0.02, (0, cup_y, under - 0.04), DARK_STEEL, collide=False)
        a.rod((0, cup_y + 0.02, under - 0.04), (0, cup_y + 0.13, under - 0.045), 0.01, BLACK)
        a.lathe("cup", [(0.0, 0.0), (0.022, 0.0), (0.03, 0.055), (0.0, 0.055)], WHITE, collide=False,
                xy=(0, cup_y), z0=base_h + 0.013)
        a.cyl(0.028, 0.012, (-0.055, -d / 2 + tower_d + 0.002, h - 0.15), WHITE, collide=False, rpy=ALONG_Y)
        a.rod((w / 2 - 0.03, -d / 2 + tower_d + 0.02, under - 0.01),
              (w / 2 - 0.02, cup_y + 0.05, base_h + 0.08), 0.005, trim)  # steam wand
        for sx in (-1, 1):
            x = sx * (w / 2 - 0.01)
            a.rod((x, -d / 2 + 0.01, h + 0.01), (x, d / 2 - 0.03, h + 0.01), 0.004, trim)  # cup rail
        _front_buttons(a, [-0.06, -0.02, 0.02, 0.06], [h - head_h / 2], head_y + head_d / 2, 0.018, trim)
    else:  # pod machine: mug under a rounded head with a lever, water tank at the back
        a.lathe("mug", [(0.0, 0.0), (0.035, 0.0), (0.037, 0.09), (0.0, 0.09)], MUSTARD, collide=False,
                xy=(0, cup_y), z0=base_h + 0.013)
        a.bar((0, cup_y + 0.03, base_h + 0.07), (0, cup_y + 0.06, base_h + 0.04), 0.012, 0.02, MUSTARD)
        a.cyl(head_h / 2, w, (0, head_y + head_d / 2, h - head_h / 2), body, collide=False, rpy=ALONG_X)
        a.box((0.05, 0.12, 0.015), (0, head_y, h + 0.007), trim, collide=False)
        a.cyl(0.012, 0.004, (0, head_y + head_d / 2 + head_h / 2, h - head_h / 2), trim, collide=False,
              rpy=ALONG_Y)
        a.box((w - 0.03, 0.05, h * 0.7), (0, -d / 2 + 0.02, base_h + h * 0.35), GLASS, collide=False)
    return a.spec("CoffeeMachine", v, Placement.SURFACE, mass=3.0)


def _lampshade(name: str, a: Asset, tip: Vec3, tilt: float, r_mouth: float, length: float, rgba: RGBA,
           dome: bool = False) -> None:
    """Add a hollow lamp shade hanging from ``tip``, its mouth tilted ``tilt`` rad towards +y."""
    if dome:
        outer = [(r_mouth * math.sin(k * math.pi / 12), -length * (1 - math.cos(k * math.pi / 12)))
                 for k in range(6, -1, -1)]
        outer = [(r_mouth, -length)] + [(r, -length + (length + z) * 1.0) for r, z in outer[1:]]
        prof = [(0.0, -0.01), (r_mouth - 0.003, -length)] + outer
    else:
        prof = [(0.0, -0.012), (r_mouth - 0.003, -length), (r_mouth, -length), (r_mouth * 0.35, 0.0),
                (0.0, 0.0)]
    a.mesh(name, moved(lathe(prof, 32), rpy=(tilt, 0.0, 0.0), xyz=tip), rgba, collide=False)
    axis = rotate_rpy((0.0, 0.0, -length * 0.6), (tilt, 0.0, 0.0))
    a.sphere(r_mouth * 0.35, add(tip, axis), WARM_LIGHT, collide=False)


@register("DeskLamp", 3)
def desk_lamp(v: int) -> AssetSpec:
    """Build a two-arm architect lamp, single-stem dome lamp and a bent-arm cone lamp on weighted bases.

    Only the base disc and the stub of the stem collide, so the lamp always lands upright.
    """
    base_r, base_h, colour, shade_c = ((0.08, 0.025, BLACK, BLACK), (0.085, 0.03, DARK_STEEL, GREEN),
                                       (0.075, 0.022, WHITE, RED))[v]
    a = Asset()
    a.cyl(base_r, base_h, (0, 0, base_h / 2), colour)
    a.cyl(0.014, 0.05, (0, -0.02, base_h + 0.025), colour)
    a.cyl(base_r * 0.98, 0.003, (0, 0, base_h + 0.0015), tint(colour, 1.3), collide=False)
    a.box((0.015, 0.008, 0.006), (0.04, 0.04, base_h + 0.003), STEEL, collide=False)  # switch
    if v == 0:
        j1, j2 = (0, -0.09, 0.30), (0, 0.10, 0.40)
        a.path([(0, -0.02, base_h + 0.04), j1, j2], 0.008, colour)
        a.path([(0.015, -0.02, base_h + 0.04), (0.015, -0.09, 0.30)], 0.003, STEEL, joints=False)
        _lampshade("shade", a, (0, 0.11, 0.40), 0.65, 0.065, 0.11, shade_c)
    elif v == 1:
        top = (0, 0.05, 0.42)
        a.path([(0, -0.02, base_h + 0.04), (0, 0.0, 0.36), top, (0, 0.13, 0.42)], 0.007, colour)
        _lampshade("shade", a, (0, 0.13, 0.42), 0.15, 0.075, 0.08, shade_c, dome=True)
    else:
        a.path([(0, -0.02, base_h + 0.04), (0, -0.05, 0.26), (0, 0.05, 0.36)], 0.009, colour)
        _lampshade("shade", a, (0, 0.06, 0.36), 0.45, 0.06, 0.12, shade_c)
    return a.spec("DeskLamp", v, Placement.SURFACE, mass=1.5)


@register("FloorLamp", 3)
def floor_lamp(v: int) -> AssetSpec:
    """Build a pole lamp with a drum shade, wooden tripod lamp, arc lamp with a dome shade."""
    a = Asset()
    if v == 0:
        a.cyl(0.15, 0.03, (0, 0, 0.015), BLACK)
        a.cyl(0.012, 1.45, (0, 0, 0.03 + 0.725), BLACK)
        a.lathe("shade", [(0.0, 1.38), (0.21, 1.38), (0.19, 1.66), (0.0, 1.66)], CREAM)
        a.sphere(0.015, (0, 0, 1.68), BLACK, collide=False)
    elif v == 1:
        apex = 1.0
        for k in range(3):
            ang = 2 * math.pi * k / 3 + math.pi / 2
            a.rod((0.3 * math.cos(ang), 0.3 * math.sin(ang), 0.0),
                  (0.03 * math.cos(ang), 0.03 * math.sin(ang), apex), 0.016, WOOD_LIGHT, collide=True)
        a.cyl(0.035, 0.06, (0, 0, apex), STEEL)
        a.cyl(0.011, 0.35, (0, 0, apex + 0.2), STEEL)
        a.lathe("shade", [(0.0, 1.32), (0.2, 1.32), (0.2, 1.62), (0.0, 1.62)], WHITE)
    else:
        a.box((0.32, 0.32, 0.05), (0, 0, 0.025), WHITE)
        arc = [(0, 0, 0.05)] + [(0.45 - 0.45 * math.cos(t), 0, 1.3 + 0.55 * math.sin(t))
                                for t in (0.0, 0.35, 0.7, 1.05, 1.4, 1.75, 2.1, 2.45)]
        a.cyl(0.016, 1.25, (0, 0, 0.05 + 0.625), STEEL)
        a.path(arc[1:], 0.012, STEEL)
        tip = arc[-1]
        a.rod(tip, (tip[0] + 0.03, 0, tip[2] - 0.08), 0.01, STEEL)
        _lampshade("shade", a, (tip[0] + 0.03, 0, tip[2] - 0.08), 0.0, 0.2, 0.16, STEEL, dome=True)
    return a.spec("FloorLamp", v, Placement.FLOOR_FREE, mass=5.0)


def _handle(a: Asset, x: float, y: float, z0: float, z1: float, rgba: RGBA,
            horizontal: bool = False) -> None:
    """Add a bar handle on two stand-offs, in front of a face at depth ``y``."""
    if horizontal:
        a.box((z1 - z0, 0.02, 0.02), ((z0 + z1) / 2, y + 0.035, x), rgba, collide=False)
        for q in (z0 + 0.02, z1 - 0.02):
            a.box((0.02, 0.03, 0.015), (q, y + 0.015, x), rgba, collide=False)
        return
    a.box((0.022, 0.022, z1 - z0), (x, y + 0.035, (z0 + z1) / 2), rgba, collide=False)
    for q in (z0 + 0.02, z1 - 0.02):
        a.box((0.015, 0.03, 0.02), (x, y + 0.015, q), rgba, collide=False)


@register("Fridge", 4)
def fridge(v: int) -> AssetSpec:
    """Build a top-freezer, bottom-freezer, side-by-side and a compact retro fridge (doors on +y)."""
    w, d, h, body, handle, layout = ((0.70, 0.70, 1.80, WHITE, STEEL, "top"),
                                     (0.75, 0.72, 1.85, STEEL, DARK_STEEL, "bottom"),
                                     (0.90, 0.74, 1.78, DARK_STEEL, STEEL, "side"),
                                     (0.62, 0.66, 1.70, tint(GREEN, 1.35), STEEL, "top"))[v]
    a = Asset()
    door_t, toe = 0.05, 0.09
    metal = METAL if body in (STEEL, DARK_STEEL) else None  # brushed steel fronts; enamel stays flat
    if v == 3:  # retro: rounded top
        a.rounded_box((w, d - door_t, h), (0, -door_t / 2, 0), 0.07, body)
    else:
        a.box((w, d - door_t, h), (0, -door_t / 2, h / 2), body, texture=metal)
    a.box((w - 0.06, 0.01, toe - 0.02), (0, d / 2 - door_t - 0.004, toe / 2), CHARCOAL, collide=False)
    for i in range(6):  # toe grille slats
        x = -w / 2 + 0.08 + i * (w - 0.16) / 5
        a.box((0.008, 0.004, toe - 0.035), (x, d / 2 - door_t + 0.003, toe / 2), GREY, collide=False)
    yd = d / 2 - door_t / 2
    yf = d / 2
    gap = 0.006
    if layout == "side":
        split = -w / 2 + 0.42 * w
        for x0, x1 in ((-w / 2, split), (split, w / 2)):
            a.box((x1 - x0 - gap, door_t, h - toe), ((x0 + x1) / 2, yd, (h + toe) / 2), body, texture=metal)
        a.box((gap, door_t + 0.002, h - toe), (split, yd, (h + toe) / 2), BLACK, collide=False)
        for hx in (split - 0.04, split + 0.04):
            _handle(a, hx, yf, toe + 0.5, h - 0.35, handle)
        a.box((0.18, 0.008, 0.28), (split - 0.14, yf + 0.004, 1.15), CHARCOAL, collide=False)  # dispenser
        a.box((0.1, 0.003, 0.03), (split - 0.14, yf + 0.009, 1.24), SCREEN, collide=False)
    else:
        small = 0.45 if layout == "top" else 0.55  # freezer door height
        top = h - (0.07 if v == 3 else 0.0)
        zs = (top - small, top) if layout == "top" else (toe, toe + small)
        zf = (toe, top - small) if layout == "top" else (toe + small, top)
        for z0, z1 in (zs, zf):
            a.box((w - 0.004, door_t, z1 - z0 - gap), (0, yd, (z0 + z1) / 2), body, texture=metal)
        zg = zs[0] if layout == "top" else zs[1]
        a.box((w, door_t + 0.002, gap), (0, yd, zg), BLACK, collide=False)
        hx = -w / 2 + 0.06
        if layout == "top":
            _handle(a, hx, yf, zg + 0.04, zg + 0.3, handle)
            _handle(a, hx, yf, zg - 0.5, zg - 0.05, handle)
        else:
            _handle(a, hx, yf, zg + 0.05, zg + 0.75, handle)
            _handle(a, zg - 0.07, yf, -w / 2 + 0.15, w / 2 - 0.15, handle, horizontal=True)
    if v == 3:  # retro: chrome badge and a rounded top
        a.box((0.12, 0.004, 0.025), (0, yf + 0.002, h - 0.25), STEEL, collide=False)
    a.box((w - 0.04, 0.004, 0.012), (0, -d / 2 + 0.01, h + 0.006), GREY, collide=False)
    return a.spec("Fridge", v, Placement.FLOOR_WALL, mass=60.0)


@register("GarbageCan", 4)
def garbage_can(v: int) -> AssetSpec:
    """Build a round pedal bin, square swing-lid bin, open wire basket, tall rectangular step bin."""
    a = Asset()
    if v == 0:
        r, h, body = 0.14, 0.40, STEEL
        a.cyl(r + 0.004, 0.025, (0, 0, 0.0125), BLACK)
        a.cyl(r, h - 0.025, (0, 0, 0.025 + (h - 0.025) / 2), body)
        rl = r + 0.004
        a.lathe("lid", [(0.0, h), (rl, h), (rl, h + 0.012), (r * 0.7, h + 0.03), (0.0, h + 0.035)], body)
        a.ring("rim", r + 0.002, 0.004, h + 0.004, DARK_STEEL)
        a.box((0.1, 0.06, 0.015), (0, r + 0.02, 0.02), BLACK, collide=False)  # pedal
        a.box((0.06, 0.025, 0.03), (0, -r - 0.005, h), BLACK, collide=False)  # hinge
    elif v == 1:
        s, h, body, lid = 0.30, 0.50, WHITE, GREY
        a.box((s, s, h), (0, 0, h / 2), body)
        a.box((s + 0.008, s + 0.008, 0.03), (0, 0, h + 0.015), lid)
        a.box((s - 0.04, s * 0.55, 0.05), (0, -s * 0.2, h + 0.055), lid)
        a.box((s - 0.08, 0.006, 0.04), (0, s * 0.075 + 0.004, h + 0.055), CHARCOAL, collide=False,
              rpy=(0.15, 0, 0))  # the swing flap
        for z in (0.05, h - 0.06):
            a.box((s + 0.002, s + 0.002, 0.012), (0, 0, z), tint(body, 0.9), collide=False)
    elif v == 2:
        r0, r1, h, wire = 0.12, 0.15, 0.36, BLACK
        a.cyl(r0, 0.01, (0, 0, 0.005), wire)
        n = 18
        for k in range(n):
            ang = 2 * math.pi * k / n
            a.rod((r0 * math.cos(ang), r0 * math.sin(ang), 0.0), (r1 * math.cos(ang), r1 * math.sin(ang), h),
                  0.0025, wire)
        for i, z in enumerate((0.09, 0.18, 0.27)):
            a.ring(f"ring{i}", r0 + (r1 - r0) * z / h, 0.003, z, wire, collide=True)
        a.ring("top", r1, 0.007, h, wire, collide=True)
    else:
        w, d, h, body = 0.25, 0.33, 0.56, CHARCOAL
        a.rounded_box((w, d, h), ZERO, 0.03, body)
        a.box((w - 0.01, d - 0.01, 0.03), (0, 0, h + 0.015), DARK_STEEL)
        a.box((w * 0.5, 0.05, 0.018), (0, d / 2 + 0.02, 0.02), BLACK, collide=False)
        a.box((0.08, 0.004, 0.02), (0, d / 2 + 0.002, h - 0.08), STEEL, collide=False)
    return a.spec("GarbageCan", v, Placement.FLOOR_WALL, mass=2.0)


@register("Kettle", 3)
def kettle(v: int) -> AssetSpec:
    """Build an electric jug kettle on a base, a stove-top whistling kettle, a gooseneck kettle."""
    a = Asset()
    if v == 0:
        body, trim = WHITE, CHARCOAL
        a.lathe("plate", [(0.0, 0.0), (0.095, 0.0), (0.09, 0.02), (0.0, 0.02)], trim)
        a.lathe("body", [(0.0, 0.02), (0.082, 0.02), (0.082, 0.05), (0.075, 0.16), (0.062, 0.215),
                         (0.0, 0.215)], body)
        a.lathe("lid", [(0.0, 0.214), (0.055, 0.214), (0.03, 0.225), (0.0, 0.226)], trim, collide=False)
        a.bar((0, 0.05, 0.19), (0, 0.11, 0.215), 0.04, 0.025, body)  # spout lip
        a.box((0.025, 0.03, 0.03), (0, -0.078, 0.2), trim, collide=False)
        a.bar((0, -0.07, 0.2), (0, -0.12, 0.19), 0.026, 0.025, trim)  # handle
        a.bar((0, -0.12, 0.195), (0, -0.115, 0.06), 0.026, 0.025, trim)
        a.bar((0, -0.115, 0.065), (0, -0.075, 0.05), 0.026, 0.02, trim)
        a.box((0.012, 0.006, 0.09), (0.06, 0.052, 0.11), GLASS, collide=False, rpy=(0, 0, 0.7))  # window
    elif v == 1:
        body, trim = RED, BLACK
        a.lathe("body", [(0.0, 0.0), (0.09, 0.0), (0.1, 0.03), (0.095, 0.08), (0.07, 0.135), (0.04, 0.155),
                         (0.0, 0.155)], body)
        a.sphere(0.012, (0, 0, 0.165), trim, collide=False)
        a.rod((0, 0.06, 0.05), (0, 0.15, 0.14), 0.016, body)
        a.cyl(0.013, 0.025, (0, 0.155, 0.145), trim, collide=False, rpy=(-0.78, 0, 0))  # whistle
        for sy in (-1, 1):
            a.rod((0, sy * 0.04, 0.14), (0, sy * 0.05, 0.22), 0.005, STEEL)
        a.rod((0, -0.055, 0.22), (0, 0.055, 0.22), 0.013, trim)
    else:
        body, trim = CHARCOAL, WOOD_MID
        a.lathe("plate", [(0.0, 0.0), (0.085, 0.0), (0.082, 0.015), (0.0, 0.015)], BLACK)
        a.lathe("body", [(0.0, 0.015), (0.075, 0.015), (0.078, 0.03), (0.078, 0.12), (0.06, 0.15),
                         (0.0, 0.15)], body)
        a.lathe("lid", [(0.0, 0.149), (0.045, 0.149), (0.03, 0.16), (0.0, 0.16)], body, collide=False)
        a.sphere(0.01, (0, 0, 0.168), trim, collide=False)
        a.path([(0, 0.06, 0.035), (0, 0.1, 0.05), (0, 0.125, 0.1), (0, 0.135, 0.16), (0, 0.15, 0.185),
                (0, 0.185, 0.195)], 0.008, body)  # gooseneck spout
        a.bar((0, -0.06, 0.14), (0, -0.11, 0.135), 0.02, 0.02, trim)
        a.bar((0, -0.11, 0.14), (0, -0.1, 0.05), 0.02, 0.02, trim)
        a.bar((0, -0.1, 0.05), (0, -0.07, 0.04), 0.02, 0.02, trim)
    return a.spec("Kettle", v, Placement.SURFACE, mass=1.0)


@register("Laptop", 3)
def laptop(v: int) -> AssetSpec:
    """Build an open laptop: base with keyboard and touchpad, screen hinged at the back edge (-y)."""
    w, d, angle, shell, keys = ((0.33, 0.23, 110, STEEL, CHARCOAL), (0.36, 0.25, 105, BLACK, CHARCOAL),
                                (0.30, 0.21, 115, WHITE, GREY))[v]
    a = Asset()
    t, st = 0.018, 0.007
    a.box((w, d, t), (0, 0, t / 2), shell)
    a.box((w - 0.04, d * 0.42, 0.001), (0, -d * 0.1, t + 0.0005), keys, collide=False)
    for i in range(5):  # key rows
        a.box((w - 0.05, d * 0.055, 0.0012), (0, -d * 0.1 - d * 0.16 + i * d * 0.08, t + 0.0008),
              tint(keys, 0.6), collide=False)
    a.box((w * 0.3, d * 0.24, 0.0008), (0, d * 0.3, t + 0.0004), tint(shell, 0.9), collide=False)
    roll = math.radians(angle - 90)
    sh = d - 0.01
    up = (0.0, -math.sin(roll), math.cos(roll))
    normal = (0.0, math.cos(roll), math.sin(roll))
    hinge = (0.0, -d / 2 + st / 2, t - 0.003)
    centre = tuple(hinge[k] + up[k] * sh / 2 for k in range(3))
    a.box((w, st, sh), centre, shell, rpy=(roll, 0, 0))
    disp = tuple(centre[k] + normal[k] * (st / 2 + 0.0005) + up[k] * 0.004 for k in range(3))
    a.box((w - 0.02, 0.001, sh - 0.03), disp, SCREEN, collide=False, rpy=(roll, 0, 0))
    logo = tuple(centre[k] - normal[k] * (st / 2 + 0.0005) for k in range(3))
    a.cyl(0.012, 0.001, logo, tint(shell, 1.25), collide=False, rpy=(roll + math.pi / 2, 0, 0))
    a.cyl(0.006, w * 0.7, (0, -d / 2 + 0.004, t), tint(shell, 0.8), collide=False, rpy=ALONG_X)
    return a.spec("Laptop", v, Placement.SURFACE, mass=1.5)


@register("LightSwitch", 3)
def light_switch(v: int) -> AssetSpec:
    """Build a wall plate with one rocker, two rockers or a round toggle; back face at -y."""
    plate, rocker, style = ((WHITE, OFF_WHITE, 1), (CREAM, tint(CREAM, 0.95), 2), (STEEL, DARK_STEEL, 0))[v]
    a = Asset()
    pw, pd, ph = 0.08, 0.008, 0.12
    a.box((pw, pd, ph), (0, 0, ph / 2), plate)
    a.box((pw - 0.006, 0.001, ph - 0.006), (0, pd / 2 + 0.0005, ph / 2), tint(plate, 1.1), collide=False)
    if style == 0:
        a.box((0.022, 0.002, 0.04), (0, pd / 2 + 0.001, ph / 2), tint(rocker, 0.8), collide=False)
        a.rod((0, pd / 2 + 0.001, ph / 2), (0, pd / 2 + 0.0055, ph / 2 + 0.006), 0.003, rocker)
    else:
        rw = 0.03 if style == 1 else 0.024
        for k in range(style):
            x = 0.0 if style == 1 else (k - 0.5) * (rw + 0.004)
            a.box((rw, 0.005, 0.052), (x, pd / 2 + 0.0025, ph / 2), rocker, collide=False,
                  rpy=(0.08 if k == 0 else -0.08, 0, 0))
    for z in (0.012, ph - 0.012):
        a.cyl(0.0025, 0.001, (0, pd / 2 + 0.0012, z), tint(plate, 0.75), collide=False, rpy=ALONG_Y)
    return a.spec("LightSwitch", v, Placement.WALL, mass=0.1, mount_height=1.14)


@register("Microwave", 3)
def microwave(v: int) -> AssetSpec:
    """Build a microwave oven: door with a dark window on the left, control panel on the right."""
    w, d, h, body, door = ((0.50, 0.38, 0.30, WHITE, WHITE), (0.52, 0.40, 0.31, BLACK, STEEL),
                           (0.46, 0.36, 0.28, STEEL, DARK_STEEL))[v]
    a = Asset()
    feet = 0.01
    for sx in (-1, 1):
        for sy in (-1, 1):
            a.box((0.03, 0.03, feet), (sx * (w / 2 - 0.04), sy * (d / 2 - 0.05), feet / 2), BLACK)
    a.box((w, d - 0.02, h - feet), (0, -0.01, feet + (h - feet) / 2), body)
    dw = 0.7 * w
    yf = d / 2 - 0.01
    zc = feet + (h - feet) / 2
    # seen from the front the door is on the left (+x) and the panel on the right (-x)
    a.box((dw - 0.006, 0.02, h - feet - 0.012), (w / 2 - dw / 2, yf, zc), door, collide=False)
    a.box((dw - 0.1, 0.003, h - feet - 0.08), (w / 2 - dw / 2 + 0.015, yf + 0.011, zc), SCREEN, collide=False)
    a.box((0.018, 0.025, h - feet - 0.08), (w / 2 - dw + 0.03, yf + 0.02, zc), tint(door, 0.8),
          collide=False)  # handle
    px = -w / 2 + (w - dw) / 2
    pw = w - dw - 0.01
    a.box((pw, 0.012, h - feet - 0.012), (px, yf - 0.004, zc), tint(body, 0.85 if v != 1 else 1.6),
          collide=False)
    a.box((pw - 0.02, 0.003, 0.035), (px, yf + 0.003, h - 0.045), SCREEN, collide=False)
    _digits(a, "12:00", px, yf + 0.0048, h - 0.045, 0.015, LIT_GREEN)
    bx = [px - pw / 4, px, px + pw / 4]
    _front_buttons(a, bx, [h - 0.1, h - 0.13, h - 0.16, h - 0.19], yf + 0.001, 0.02, tint(body, 0.6))
    if v == 2:
        a.cyl(0.022, 0.015, (px, yf + 0.008, feet + 0.05), BLACK, collide=False, rpy=ALONG_Y)
    else:
        a.box((pw - 0.03, 0.004, 0.025), (px, yf + 0.002, feet + 0.04), GREEN if v == 0 else GREY,
              collide=False)  # start button
    return a.spec("Microwave", v, Placement.SURFACE, mass=12.0)


# --- kitchenware ------------------------------------------------------------------------------


@register("Pan", 4)
def pan(v: int) -> AssetSpec:
    """Build a frying pan with a long horizontal handle (+x); the light handle does not collide."""
    r, h, handle_l, body, inside, grip = ((0.13, 0.045, 0.2, CHARCOAL, BLACK, BLACK),
                                          (0.14, 0.05, 0.21, STEEL, tint(STEEL, 0.85), STEEL),
                                          (0.12, 0.04, 0.18, BLACK, tint(BLACK, 1.15), BLACK),
                                          (0.15, 0.055, 0.22, COPPER, STEEL, WOOD_MID))[v]
    a = Asset()
    base, wall = r * 0.78, 0.004
    a.lathe("body", _vessel(base, r, h, wall, 1.4), body)
    a.cyl(base - 0.004, 0.001, (0, 0, wall + 0.0006), inside, collide=False)
    hz = h * 0.85
    a.bar((r - 0.01, 0, hz - 0.006), (r + 0.05, 0, hz + 0.004), 0.018, 0.008, body)  # neck and rivets
    for dy in (-0.006, 0.006):
        a.sphere(0.003, (r - 0.012, dy, hz - 0.004), body, collide=False)
    a.bar((r + 0.045, 0, hz + 0.003), (r + handle_l, 0, hz + 0.012), 0.026, 0.016, grip)
    a.ring("hole", 0.007, 0.002, hz + 0.0125, tint(grip, 0.5), xy=(r + handle_l - 0.016, 0))
    if v == 2:  # cast iron: helper lug opposite the handle
        a.bar((-r + 0.01, 0, hz), (-r - 0.035, 0, hz), 0.04, 0.01, body)
    return a.spec("Pan", v, Placement.SURFACE, mass=1.0)


@register("Plate", 4)
def plate(v: int) -> AssetSpec:
    """Build a dinner plate: foot ring, raised rim and a recessed centre, some with a coloured band."""
    r, h, colour, band = ((0.13, 0.022, WHITE, None), (0.12, 0.02, CREAM, GREEN), (0.135, 0.025, BLUE, WHITE),
                          (0.115, 0.02, WHITE, BLUE))[v]
    a = Asset()
    rf, well = r * 0.45, r * 0.62
    prof = [(0.0, 0.003), (rf - 0.005, 0.003), (rf, 0.0), (rf + 0.004, 0.0), (well, 0.004),
            (r * 0.92, h - 0.006), (r, h - 0.002), (r - 0.002, h), (r - 0.008, h - 0.001), (well, 0.008),
            (0.0, 0.008)]
    a.lathe("plate", prof, colour, segments=40)
    if band:
        a.ring("band", r * 0.9, 0.0015, h - 0.0035, band, segments=40)
    return a.spec("Plate", v, Placement.SURFACE, mass=0.4)


@register("Pot", 3)
def pot(v: int) -> AssetSpec:
    """Build a cooking pot with a lid and knob and two side handles (loops or lugs at +-x)."""
    r, h, body, lid, knob = ((0.11, 0.15, STEEL, STEEL, BLACK), (0.12, 0.12, RED, RED, BLACK),
                             (0.10, 0.11, BLACK, GLASS, BLACK))[v]
    a = Asset()
    if v == 1:  # enamelled cast iron: rounded belly
        prof = [(0.0, 0.0), (r - 0.02, 0.0), (r - 0.004, 0.012), (r, 0.04), (r, h), (0.0, h)]
    else:
        prof = [(0.0, 0.0), (r - 0.006, 0.0), (r, 0.006), (r, h), (0.0, h)]
    a.lathe("body", prof, body)
    a.ring("rim", r, 0.003, h - 0.002, tint(body, 0.85) if v != 2 else STEEL)
    rl = r + 0.004
    a.lathe("lid", [(0.0, h), (rl, h), (rl, h + 0.006), (r * 0.8, h + 0.02), (r * 0.3, h + 0.03),
                    (0.0, h + 0.031)], lid, collide=False)
    a.ring("lidrim", rl, 0.003, h + 0.004, STEEL if v != 1 else RED)
    a.cyl(0.008, 0.018, (0, 0, h + 0.038), knob, collide=False)
    a.cyl(0.016, 0.012, (0, 0, h + 0.052), knob, collide=False)
    for s in (-1, 1):
        if v == 0:
            a.ring(f"handle{s + 1}", 0.032, 0.005, h - 0.03, STEEL, xy=(s * r, 0))
        else:
            a.bar((s * (r - 0.01), 0, h - 0.025), (s * (r + 0.035), 0, h - 0.02), 0.06, 0.014,
                  body if v == 1 else knob)
    return a.spec("Pot", v, Placement.SURFACE, mass=1.5)


@register("RemoteControl", 3)
def remote_control(v: int) -> AssetSpec:
    """Build a TV remote lying flat, pointing +y: power button, navigation ring, number grid, rockers."""
    w, d, t, body, keys = ((0.05, 0.19, 0.02, BLACK, GREY), (0.045, 0.17, 0.018, DARK_STEEL, BLACK),
                           (0.055, 0.21, 0.022, WHITE, CHARCOAL))[v]
    a = Asset()
    a.box((w, d, t * 0.75), (0, 0, t * 0.375), body)
    a.box((w - 0.01, d - 0.01, t * 0.25), (0, 0, t * 0.875), body)
    a.cyl(0.005, 0.002, (-w / 4, d / 2 - 0.016, t + 0.001), RED, collide=False)
    ny = d / 2 - 0.058
    a.ring("nav", 0.012, 0.0025, t + 0.001, keys, xy=(0, ny))
    a.cyl(0.0055, 0.002, (0, ny, t + 0.001), tint(keys, 1.3), collide=False)
    _buttons(a, -0.012, -0.005, t, 3, 4, 0.012, 0.012, 0.0035, keys)
    for sx in (-1, 1):
        a.box((0.008, 0.022, 0.003), (sx * (w / 2 - 0.011), ny - 0.03, t + 0.0015), keys, collide=False)
    if v != 1:
        for i, c in enumerate((RED, GREEN, MUSTARD, BLUE)):
            a.box((0.007, 0.004, 0.002), (-0.015 + i * 0.01, -d / 2 + 0.025, t + 0.001), c, collide=False)
    return a.spec("RemoteControl", v, Placement.SURFACE, mass=0.15)


def _faucet(a: Asset, y: float, z: float, reach: float, rise: float, rgba: RGBA, goose: bool) -> None:
    """Add a faucet standing at ``(0, y, z)``, spout reaching ``reach`` towards +y, with a lever."""
    a.cyl(0.025, 0.02, (0, y, z + 0.01), rgba, collide=False)
    if goose:
        rad = reach / 2
        pts = [(0, y, z + 0.02)] + [(0, y + rad - rad * math.cos(t), z + rise + rad * math.sin(t))
                                    for t in (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, math.pi)]
        pts.append((0, y + reach, z + rise - 0.04))
        a.path(pts, 0.012, rgba)
    else:
        a.path([(0, y, z + 0.02), (0, y, z + rise), (0, y + reach, z + rise - 0.01)], 0.012, rgba)
    a.rod((0.02, y, z + 0.05), (0.07, y - 0.01, z + 0.07), 0.005, rgba)


@register("Sink", 6)
def sink(v: int) -> AssetSpec:
    """Build kitchen sinks (0-2) and bathroom basins (3-5), set by the generator on a counter at an anchor.

    The bottom (z = 0) stands on the counter top; the faucet is at the back (-y) edge.
    """
    kitchen = v < 3
    a = Asset()
    if v in (0, 1, 2, 3):
        w, d, h, colour, tap, goose, double = ((0.60, 0.48, 0.20, STEEL, STEEL, True, False),
                                               (0.75, 0.50, 0.20, STEEL, DARK_STEEL, False, True),
                                               (0.55, 0.46, 0.22, CHARCOAL, STEEL, True, False),
                                               (0.46, 0.40, 0.14, WHITE, STEEL, False, False))[v]
        t, deck = 0.02, (0.07 if kitchen else 0.08)
        a.box((w, d, t), (0, 0, t / 2), colour)
        a.box((w, t, h), (0, d / 2 - t / 2, h / 2), colour)
        a.box((w, deck, h), (0, -d / 2 + deck / 2, h / 2), colour)
        for s in (-1, 1):
            a.box((t, d - t - deck, h), (s * (w / 2 - t / 2), (deck - t) / 2, h / 2), colour)
        lip, rim = 0.012, tint(colour, 0.92)  # a flange around the top edge, open in the middle
        for dy, depth in ((d / 2 - t / 2 + lip / 2, t + lip), (-d / 2 + deck / 2 - lip / 2, deck + lip)):
            a.box((w + 2 * lip, depth, 0.006), (0, dy, h - 0.003), rim, collide=False)
        for sx in (-1, 1):
            a.box((t + lip, d - t - deck, 0.006), (sx * (w / 2 - t / 2 + lip / 2), (deck - t) / 2, h - 0.003),
                  rim, collide=False)
        inner_y = (deck - t) / 2
        drains = [(-w / 4 + t / 4, inner_y), (w / 4 - t / 4, inner_y)] if double else [(0, inner_y)]
        if double:
            a.box((t, d - t - deck, h - 0.03), (0, inner_y, (h - 0.03) / 2), colour)
        for x, y in drains:
            a.cyl(0.035, 0.002, (x, y, t + 0.001), GREY, collide=False)
            a.cyl(0.018, 0.003, (x, y, t + 0.001), BLACK, collide=False)
        y_tap = -d / 2 + deck / 2
        rise = 0.3 if goose else (0.2 if kitchen else 0.1)
        _faucet(a, y_tap, h, 0.2 if kitchen else 0.1, rise, tap, goose)
    else:  # vessel basins: lathe bowls with the faucet behind on a deck plate
        r, h, colour, scale = ((0.2, 0.15, WHITE, (1.0, 0.82, 1.0)),
                               (0.215, 0.13, CREAM, (1.0, 0.72, 1.0)))[v - 4]
        bowl = lathe(_vessel(r * 0.55, r, h, 0.012, 2.0), 40)
        a.mesh("basin", moved(bowl, scale=scale), colour)
        a.mesh("rim", moved(torus(r - 0.006, 0.006, h, 40, 8), scale=scale), colour, collide=False)
        a.cyl(0.03, 0.002, (0, 0, 0.0135), STEEL, collide=False)
        y_tap = -r * scale[1] - 0.03
        a.box((0.09, 0.06, 0.006), (0, y_tap, 0.003), STEEL)
        _faucet(a, y_tap, 0.006, 0.12, h + 0.1, STEEL, False)
    tags = ("kitchen",) if kitchen else ("bathroom",)
    return a.spec("Sink", v, Placement.SURFACE, mass=10.0, tags=tags)


@register("StoveBurner", 4)
def stove_burner(v: int) -> AssetSpec:
    """Build a gas burner with a grate, electric coil on a drip pan, induction zone, two-ring gas burner."""
    a = Asset()
    if v in (0, 3):
        r, rings, arms = ((0.1, (0.045,), 4), (0.12, (0.04, 0.075), 6))[v // 3]
        a.cyl(r, 0.008, (0, 0, 0.004), BLACK)
        for i, rr in enumerate(rings):
            a.cyl(rr + 0.006, 0.008, (0, 0, 0.012), DARK_STEEL, collide=False)
            a.ring(f"ring{i}", rr, 0.004, 0.016, CHARCOAL)
        a.cyl(rings[0] * 0.7, 0.005, (0, 0, 0.0185), BLACK, collide=False)
        for k in range(arms):
            ang = 2 * math.pi * k / arms + math.pi / 4
            c, s = math.cos(ang), math.sin(ang)
            r0 = rings[-1] + 0.012
            a.bar((r0 * c, r0 * s, 0.026), (r * c, r * s, 0.026), 0.008, 0.008, CHARCOAL, collide=True)
            a.box((0.008, 0.008, 0.018), (r * 0.97 * c, r * 0.97 * s, 0.017), CHARCOAL, collide=False)
        a.ring("grate", r * 0.97, 0.004, 0.026, CHARCOAL)
    elif v == 1:
        a.lathe("pan", [(0.0, 0.0), (0.06, 0.0), (0.1, 0.012), (0.104, 0.014), (0.0, 0.006)], STEEL)
        for i, rr in enumerate((0.022, 0.036, 0.05, 0.064, 0.078)):
            a.ring(f"coil{i}", rr, 0.0045, 0.016, (0.28, 0.07, 0.05, 1.0) if i % 2 else BLACK, collide=True)
        a.box((0.09, 0.01, 0.008), (0.045, 0, 0.016), BLACK, collide=False)
        a.box((0.03, 0.02, 0.012), (0.1, 0, 0.012), DARK_STEEL, collide=False)
    else:
        r = 0.11
        a.cyl(r, 0.015, (0, 0, 0.0075), BLACK)
        a.ring("outline", r - 0.01, 0.0022, 0.015, tint(GREY, 1.5), segments=48)
        a.ring("inner", r * 0.5, 0.0015, 0.015, tint(GREY, 1.2), segments=40)
        for dx, dy in ((0.01, 0), (0, 0.01)):
            a.box((0.002 + dx, 0.002 + dy, 0.0008), (0, -r + 0.02, 0.0152), GREY, collide=False)
    return a.spec("StoveBurner", v, Placement.SURFACE, mass=0.5)


@register("Television", 4)
def television(v: int) -> AssetSpec:
    """Build a flat TV standing on a pedestal or two feet, dark display facing +y."""
    w, d, h, lift, bezel, stand = ((1.00, 0.05, 0.60, 0.08, BLACK, "pedestal"),
                                   (1.25, 0.045, 0.73, 0.07, CHARCOAL, "feet"),
                                   (1.10, 0.06, 0.65, 0.09, STEEL, "bar"),
                                   (0.92, 0.07, 0.56, 0.06, BLACK, "feet"))[v]
    a = Asset()
    zc = lift + h / 2
    a.box((w, d, h), (0, 0, zc), bezel)
    border, chin = 0.012, (0.03 if v == 3 else 0.012)
    a.box((w - 2 * border, 0.002, h - border - chin), (0, d / 2 + 0.001, zc + (chin - border) / 2), SCREEN,
          collide=False)
    a.box((0.05, 0.001, 0.006), (0, d / 2 + 0.0005, lift + chin / 2), GREY, collide=False)  # logo
    if v == 3:  # older set: a bulge at the back
        a.box((w * 0.6, 0.05, h * 0.5), (0, -d / 2 - 0.025, zc - 0.05), bezel)
    if stand == "feet":
        for s in (-1, 1):
            x = s * (w / 2 - 0.12)
            a.box((0.05, 0.24, 0.012), (x, 0, 0.006), bezel)
            a.bar((x, 0.1, 0.012), (x, 0, lift + 0.04), 0.035, 0.012, bezel)
            a.bar((x, -0.1, 0.012), (x, 0, lift + 0.04), 0.035, 0.012, bezel)
    else:
        bw = 0.34 if stand == "pedestal" else 0.6
        a.box((bw, 0.23, 0.015), (0, -0.01, 0.0075), bezel if stand == "pedestal" else DARK_STEEL)
        neck = lift + 0.15
        a.box((0.08 if stand == "pedestal" else 0.05, 0.03, neck), (0, -d / 2 - 0.01, neck / 2), DARK_STEEL)
    return a.spec("Television", v, Placement.SURFACE, mass=12.0)


@register("Toaster", 3)
def toaster(v: int) -> AssetSpec:
    """Build a two-slot toaster: rounded body, two dark slots on top, a lever and a browning knob."""
    w, d, h, r, body, trim = ((0.27, 0.16, 0.19, 0.035, STEEL, BLACK), (0.26, 0.17, 0.20, 0.06, CREAM, STEEL),
                              (0.30, 0.15, 0.18, 0.025, RED, CHARCOAL))[v]
    a = Asset()
    a.box((w + 0.008, d + 0.008, 0.015), (0, 0, 0.0075), trim)
    a.rounded_box((w, d, h - 0.015), (0, 0, 0.015), r, body)
    for s in (-1, 1):
        a.box((w * 0.62, 0.022, 0.002), (0, s * d * 0.2, h + 0.0005), BLACK, collide=False)
        a.box((w * 0.66, 0.03, 0.001), (0, s * d * 0.2, h), tint(body, 0.8), collide=False)
    if v == 1:  # lever on the front
        a.box((0.01, 0.004, h * 0.55), (w * 0.3, d / 2 + 0.002, h * 0.55), BLACK, collide=False)
        a.box((0.035, 0.025, 0.014), (w * 0.3, d / 2 + 0.014, h * 0.6), trim, collide=False)
    else:  # lever on the side (+x)
        a.box((0.004, 0.012, h * 0.55), (w / 2 + 0.002, 0, h * 0.55), BLACK, collide=False)
        a.box((0.025, 0.03, 0.014), (w / 2 + 0.014, 0, h * 0.62), trim, collide=False)
    a.cyl(0.013, 0.01, (-w * 0.3, d / 2 + 0.005, h * 0.35), trim, collide=False, rpy=ALONG_Y)
    a.box((0.004, 0.003, 0.01), (-w * 0.3, d / 2 + 0.011, h * 0.35 + 0.006), WHITE, collide=False)
    return a.spec("Toaster", v, Placement.SURFACE, mass=1.5)
