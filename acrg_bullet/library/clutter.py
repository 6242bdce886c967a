"""Asset builders of non-target clutter (library v2): small objects on surfaces and on the floor.

Small objects (:attr:`Placement.SURFACE`) are dropped onto receptacles and settled by physics,
so each has a realistic mass and collision parts with a flat base that make it rest upright;
thin decoration (handles, labels, stems) does not collide. Floor clutter (baskets, shoes) is
:attr:`Placement.FLOOR_FREE`; the bath mat is :attr:`Placement.FLOOR_COVER`, walkable like a rug.

Every builder follows the frame convention of :mod:`acrg_bullet.library.parts` (front at +y,
lowest point at z = 0, footprint centred); colours come from the shared palettes, the same shades
as the target categories, so that colour alone never tells clutter from a target. Every variant
is tagged with the room types it belongs to.
"""

from __future__ import annotations

import math

from acrg_bullet.library.kit import ALONG_X, ALONG_Y, ZERO, Asset, moved, tint
from acrg_bullet.library.palettes import (
    AMBER,
    APPLE_RED,
    BOTTLE_GREEN,
    CARDBOARD,
    CORK,
    GLASS_LIGHT,
    GOLD,
    GRANITE,
    GREY,
    LAVENDER,
    LEMON,
    LINEN,
    MUSTARD,
    NAVY,
    OFF_WHITE,
    OLIVE,
    ORANGE,
    PAPER,
    PEAR_GREEN,
    ROSE,
    SAND,
    STONE,
    TEAL,
    WAX,
    WHITE,
    WICKER,
    WINDOW_GLASS,
    WOOD_DARK,
    WOOD_LIGHT,
    WOOD_MID,
)
from acrg_bullet.library.palettes import LEAF as LEAVES
from acrg_bullet.library.palettes import OBJECT_BLACK as BLACK
from acrg_bullet.library.palettes import OBJECT_BLUE as BLUE
from acrg_bullet.library.palettes import OBJECT_CHARCOAL as CHARCOAL
from acrg_bullet.library.palettes import OBJECT_CREAM as CREAM
from acrg_bullet.library.palettes import OBJECT_DARK_STEEL as DARK_STEEL
from acrg_bullet.library.palettes import OBJECT_GLASS as GLASS
from acrg_bullet.library.palettes import OBJECT_GREEN as GREEN
from acrg_bullet.library.palettes import OBJECT_RED as RED
from acrg_bullet.library.palettes import OBJECT_STEEL as STEEL
from acrg_bullet.library.parts import RGBA, AssetSpec, Mesh, Placement, Vec3, lathe, rotate_rpy, torus
from acrg_bullet.library.registry import register
from acrg_bullet.library.shapes import band, loft, puffy, puffy_top, sweep

KITCHEN, LIVING, BEDROOM, BATHROOM = "kitchen", "livingroom", "bedroom", "bathroom"


# --- shared helpers -------------------------------------------------------------------------------


def _hollow(outer: list[tuple[float, float]], wall: float, floor: float | None = None) -> list[tuple[float, float]]:
    """Closed lathe profile of an open vessel: ``outer`` (from ``(0, 0)`` up to the rim), then the inside."""
    floor = wall if floor is None else floor
    inner = [(max(r - wall, 0.0), max(z, floor)) for r, z in reversed(outer[1:]) if z > floor - 1e-9]
    return outer + inner + [(0.0, floor)]


def _loop(major: float, minor: float, centre: Vec3, stretch: float = 1.0, yaw: float = 0.0) -> Mesh:
    """A vertical ring (a mug handle) in the plane through ``centre`` at angle ``yaw`` from the xz plane."""
    ring = moved(torus(major, minor, 0.0, 24, 8), scale=(1.0, stretch, 1.0), rpy=(math.pi / 2, 0.0, 0.0))
    return moved(ring, rpy=(0.0, 0.0, yaw), xyz=centre)


def _soft(a: Asset, name: str, size: Vec3, xyz: Vec3, rgba: RGBA, power: float = 4.0, puff: float = 0.5,
          base: float = 0.25, yaw: float = 0.0) -> None:
    """Add a soft solid (cushion, folded cloth) with bottom centre at ``xyz``; it is convex, so its
    collision shape is itself, resting on the broad, nearly flat bottom that ``base`` gives it."""
    sx, sy, sz = size
    a.mesh(name, puffy(sx, sy, sz, power, puff, base, xyz[2], xyz[:2], yaw), rgba)


def _fruit(kind: str, r: float) -> list[tuple[float, float]]:
    """Lathe profile of an apple, orange or pear of radius ``r`` with a small flat base."""
    if kind == "apple":
        return [(0.0, 0.0), (0.35 * r, 0.0), (0.72 * r, 0.14 * r), (0.96 * r, 0.45 * r), (r, 0.8 * r),
                (0.93 * r, 1.2 * r), (0.68 * r, 1.52 * r), (0.3 * r, 1.6 * r), (0.1 * r, 1.52 * r), (0.0, 1.5 * r)]
    if kind == "pear":
        return [(0.0, 0.0), (0.4 * r, 0.0), (0.85 * r, 0.22 * r), (r, 0.6 * r), (0.92 * r, 1.0 * r),
                (0.6 * r, 1.4 * r), (0.45 * r, 1.75 * r), (0.36 * r, 2.0 * r), (0.16 * r, 2.15 * r), (0.0, 2.16 * r)]
    pts = [(0.0, 0.0)]
    for i in range(9):  # an orange: a sphere cut flat at the bottom
        ang = -math.pi / 2 + 0.45 + (math.pi - 0.45) * i / 8
        pts.append((r * math.cos(ang), r * (1 + math.sin(ang)) - r * (1 - math.cos(0.45))))
    pts[-1] = (0.0, pts[-1][1])
    return pts


def _add_fruit(a: Asset, name: str, kind: str, r: float, xyz: Vec3, rgba: RGBA, collide: bool) -> None:
    a.lathe(name, _fruit(kind, r), rgba, collide, xy=xyz[:2], z0=xyz[2], segments=20)
    top = {"apple": 1.5, "pear": 2.14, "orange": 1.95}[kind] * r
    if kind != "orange":
        a.rod((xyz[0], xyz[1], xyz[2] + top - 0.004), (xyz[0] + 0.004, xyz[1], xyz[2] + top + 0.014), 0.0018,
              WOOD_DARK)
    else:
        a.cyl(0.004, 0.002, (xyz[0], xyz[1], xyz[2] + top), GREEN, collide=False)


# --- kitchen --------------------------------------------------------------------------------------


@register("Cup", 3)
def cup(v: int) -> AssetSpec:
    """Build a straight mug of coffee, a tea cup on its saucer, a tall tapered stoneware mug."""
    a = Asset()
    if v == 0:
        r, h, body = 0.041, 0.095, WHITE
        a.lathe("body", _hollow([(0.0, 0.0), (r * 0.92, 0.0), (r, 0.006), (r, h)], 0.004, 0.008), body)
        a.cyl(r - 0.005, 0.002, (0, 0, h - 0.015), WOOD_DARK, collide=False)  # coffee
        a.ring("band", r + 0.0005, 0.0015, h * 0.75, BLUE)
        a.mesh("handle", _loop(0.024, 0.0055, (r + 0.006, 0.0, h * 0.52), 1.25), body, collide=False)
        mass = 0.35
    elif v == 1:
        rb, rr, h, body = 0.024, 0.045, 0.062, OFF_WHITE
        a.lathe("saucer", [(0.0, 0.0), (0.05, 0.0), (0.074, 0.009), (0.076, 0.013), (0.06, 0.008),
                           (0.03, 0.007), (0.0, 0.007)], body)
        a.lathe("body", _hollow([(0.0, 0.007), (rb, 0.007), (rb, 0.012), (0.038, 0.03), (rr, h)], 0.003, 0.011), body)
        a.ring("rim", rr - 0.0012, 0.0014, h, GOLD)
        a.cyl(0.04, 0.002, (0, 0, h - 0.012), AMBER, collide=False)  # tea
        a.mesh("handle", _loop(0.014, 0.0045, (0.045, 0.0, 0.043), 1.2), body, collide=False)
        mass = 0.35
    else:
        rb, rr, h, body = 0.034, 0.045, 0.112, RED
        a.lathe("body", _hollow([(0.0, 0.0), (rb, 0.0), (rb, 0.006), (rr, h)], 0.004, 0.008), body)
        a.ring("rim", rr - 0.002, 0.0022, h, tint(body, 0.6))
        a.lathe("foot", [(0.0, -0.0001), (rb + 0.0008, -0.0001), (rb + 0.0008, 0.012), (0.0, 0.012)], CREAM,
                collide=False)  # unglazed foot
        a.mesh("handle", _loop(0.03, 0.0065, (rr + 0.004, 0.0, h * 0.5), 1.15), body, collide=False)
        mass = 0.4
    return a.spec("Cup", v, Placement.SURFACE, mass=mass, tags=(KITCHEN, LIVING, BEDROOM))


@register("WineBottle", 3)
def wine_bottle(v: int) -> AssetSpec:
    """Build a high-shouldered Bordeaux bottle, a sloping Burgundy bottle, a slender corked hock bottle."""
    a = Asset()
    if v == 0:
        r, glass, foil, label = 0.037, BOTTLE_GREEN, RED, CREAM
        prof = [(0.0, 0.0), (0.033, 0.0), (r, 0.004), (r, 0.205), (0.034, 0.222), (0.022, 0.24), (0.0145, 0.255),
                (0.0145, 0.292), (0.016, 0.294), (0.016, 0.302), (0.0, 0.302)]
        neck, top, span = (0.25, 0.303), 0.303, (0.06, 0.14)
    elif v == 1:
        r, glass, foil, label = 0.041, OLIVE, GOLD, OFF_WHITE
        prof = [(0.0, 0.0), (0.037, 0.0), (r, 0.005), (r, 0.15), (0.038, 0.18), (0.03, 0.21), (0.021, 0.235),
                (0.0155, 0.255), (0.0155, 0.29), (0.017, 0.292), (0.017, 0.3), (0.0, 0.3)]
        neck, top, span = (0.245, 0.301), 0.301, (0.05, 0.12)
    else:
        r, glass, foil, label = 0.032, AMBER, CORK, LEMON
        prof = [(0.0, 0.0), (0.029, 0.0), (r, 0.004), (r, 0.17), (0.028, 0.21), (0.02, 0.26), (0.0135, 0.3),
                (0.0125, 0.335), (0.0145, 0.337), (0.0145, 0.345), (0.0, 0.345)]
        neck, top, span = (0.338, 0.352), 0.352, (0.07, 0.15)
    a.lathe("glass", prof, glass)
    a.mesh("label", band(r + 0.0008, span[0], span[1]), label, collide=False)
    a.mesh("label_top", band(r + 0.0009, span[1] - 0.012, span[1] - 0.006), foil, collide=False)
    if v < 2:  # foil capsule over the neck
        rn = prof[7][0] + 0.0012
        a.lathe("foil", [(rn, neck[0]), (rn + 0.0015, neck[1] - 0.006), (rn + 0.0015, top), (0.0, top)], foil,
                collide=False)
    else:  # a cork standing a little out of the neck
        a.lathe("cork", [(0.0108, 0.33), (0.0108, top), (0.0, top)], CORK, collide=False)
    return a.spec("WineBottle", v, Placement.SURFACE, mass=1.3, tags=(KITCHEN, LIVING))


@register("Fruit", 3)
def fruit(v: int) -> AssetSpec:
    """Build a wooden bowl of oranges and apples, a white footed bowl of pears and a lemon, loose fruit."""
    a = Asset()
    if v == 0:
        r, h = 0.13, 0.075
        a.lathe("bowl", _hollow([(0.0, 0.0), (0.06, 0.0), (0.065, 0.01), (0.105, 0.035), (r, h)], 0.008, 0.014),
                WOOD_MID)
        a.ring("rim", r - 0.004, 0.004, h, tint(WOOD_MID, 0.8))
        items = [("orange", 0.037, (0.0, 0.0, 0.014), ORANGE), ("orange", 0.036, (0.062, 0.02, 0.028), ORANGE),
                 ("apple", 0.038, (-0.055, 0.035, 0.026), APPLE_RED), ("orange", 0.035, (-0.02, -0.065, 0.03), ORANGE),
                 ("apple", 0.036, (0.04, -0.05, 0.03), PEAR_GREEN)]
        mass = 1.6
    elif v == 1:
        r, h = 0.115, 0.075
        a.lathe("bowl", _hollow([(0.0, 0.0), (0.045, 0.0), (0.045, 0.012), (0.06, 0.014), (0.1, 0.04), (r, h)],
                                0.005, 0.018), WHITE)
        a.ring("rim", r - 0.0025, 0.0025, h, BLUE)
        items = [("pear", 0.034, (0.0, 0.0, 0.018), PEAR_GREEN), ("pear", 0.032, (0.05, 0.03, 0.03), PEAR_GREEN),
                 ("pear", 0.033, (-0.05, 0.03, 0.03), MUSTARD), ("orange", 0.032, (0.0, -0.055, 0.03), LEMON)]
        mass = 1.4
    else:
        items = [("apple", 0.039, (-0.043, 0.0, 0.0), APPLE_RED), ("orange", 0.038, (0.038, 0.012, 0.0), ORANGE),
                 ("pear", 0.033, (0.0, -0.052, 0.0), PEAR_GREEN)]
        mass = 0.55
    for i, (kind, fr, xyz, colour) in enumerate(items):
        _add_fruit(a, f"fruit{i}", kind, fr, xyz, colour, collide=v == 2)
    return a.spec("Fruit", v, Placement.SURFACE, mass=mass, tags=(KITCHEN, LIVING))


@register("KnifeBlock", 3)
def knife_block(v: int) -> AssetSpec:
    """Build a slanted oak knife block, an upright black block, a round bristle knife holder."""
    a = Asset()
    if v in (0, 1):
        sx, sy, sz, tilt = (0.11, 0.085, 0.23, 0.36) if v == 0 else (0.1, 0.1, 0.22, 0.0)
        wood, handle = (WOOD_LIGHT, BLACK) if v == 0 else (CHARCOAL, STEEL)
        zc = 0.008 + sz / 2 * math.cos(tilt) + sy / 2 * math.sin(tilt)
        centre = (0.0, 0.0, zc)
        rpy = (tilt, 0.0, 0.0)

        def at(x: float, y: float, z: float) -> Vec3:  # block frame -> asset frame
            q = rotate_rpy((x, y, z), rpy)
            return (q[0] + centre[0], q[1] + centre[1], q[2] + centre[2])

        plate = (sx + 0.02, sy / 2 * math.cos(tilt) + sz / 2 * math.sin(tilt) + 0.02)
        a.box((plate[0], 2 * plate[1], 0.016), (0, 0, 0.008), tint(wood, 0.8) if v == 0 else STEEL)
        a.box((sx, sy, sz), centre, wood, rpy=rpy)
        slots = [(-0.03, 0.018, 0.028), (0.0, 0.018, 0.03), (0.03, 0.018, 0.026), (-0.025, -0.02, 0.022),
                 (0.012, -0.02, 0.024), (0.038, -0.022, 0.018)]
        for x, y, w in slots[: 6 if v == 0 else 5]:
            a.box((w, 0.006, 0.002), at(x, y, sz / 2 + 0.0005), GRANITE, collide=False, rpy=rpy)
            length = 0.1 if w > 0.025 else 0.085
            a.box((w * 0.7, 0.017, length), at(x, y, sz / 2 + length / 2), handle, collide=False, rpy=rpy)
            a.box((w * 0.7 + 0.001, 0.018, 0.008), at(x, y, sz / 2 + 0.006), STEEL if v == 0 else BLACK,
                  collide=False, rpy=rpy)  # bolster
            for k in (0.3, 0.7):
                a.cyl(0.002, 0.018, at(x, y, sz / 2 + k * length), STEEL, collide=False,
                      rpy=(tilt + math.pi / 2, 0.0, 0.0))  # rivets
    else:
        r, h = 0.058, 0.2
        a.lathe("body", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.006), (r, h), (0.0, h)], WHITE)
        a.cyl(r - 0.006, 0.002, (0, 0, h + 0.001), GRANITE, collide=False)  # the bristles
        a.ring("rim", r - 0.003, 0.003, h, STEEL)
        handles = [(0.02, 0.015, 0.1, 0.11, BLACK), (-0.025, 0.01, -0.08, 0.1, WOOD_MID),
                   (0.0, -0.028, 0.05, 0.09, RED), (0.028, -0.018, 0.12, 0.08, BLACK),
                   (-0.02, -0.02, -0.12, 0.1, WOOD_MID)]
        for x, y, lean, length, colour in handles:
            a.box((0.02, 0.016, length), (x + math.sin(lean) * length / 2, y, h + length / 2 * math.cos(lean)),
                  colour, collide=False, rpy=(0.0, lean, 0.0))
    return a.spec("KnifeBlock", v, Placement.SURFACE, mass=1.8, tags=(KITCHEN,))


@register("Jar", 3)
def jar(v: int) -> AssetSpec:
    """Build a jam jar with a lid and label, a ceramic canister with a wooden lid, a corked glass jar."""
    a = Asset()
    if v == 0:
        r, h = 0.036, 0.09
        a.lathe("body", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.006), (r, h - 0.015), (0.031, h - 0.008),
                         (0.031, h), (0.0, h)], RED)
        a.lathe("lid", [(0.0, h - 0.004), (0.033, h - 0.004), (0.034, h + 0.01), (0.0, h + 0.01)], GOLD, collide=False)
        a.mesh("label", band(r + 0.0006, 0.022, 0.058), OFF_WHITE, collide=False)
        a.lathe("cloth", [(0.036, h + 0.002), (0.038, h + 0.0105), (0.0, h + 0.0105)], WHITE, collide=False,
                segments=12)  # a cloth cap on the lid
        mass = 0.45
    elif v == 1:
        r, h = 0.062, 0.15
        a.lathe("body", [(0.0, 0.0), (r - 0.005, 0.0), (r, 0.008), (r, h), (0.0, h)], WHITE)
        a.lathe("lid", [(0.0, h), (r + 0.002, h), (r + 0.002, h + 0.012), (0.055, h + 0.018), (0.0, h + 0.018)],
                WOOD_LIGHT)
        a.lathe("knob", [(0.0, h + 0.017), (0.012, h + 0.017), (0.014, h + 0.03), (0.0, h + 0.034)], WOOD_MID,
                collide=False)
        a.mesh("band", band(r + 0.0006, 0.04, 0.05), TEAL, collide=False)
        mass = 0.8
    else:
        r, h = 0.05, 0.19
        a.lathe("body", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.006), (r, h - 0.03), (0.036, h - 0.012),
                         (0.034, h), (0.0, h)], GLASS)
        a.mesh("contents", band(r + 0.0004, 0.006, 0.11), SAND, collide=False)  # pasta inside
        a.lathe("cork", [(0.0, h - 0.008), (0.033, h - 0.008), (0.036, h + 0.02), (0.0, h + 0.02)], CORK,
                collide=False)
        mass = 0.7
    tags = (KITCHEN,) if v == 0 else (KITCHEN, LIVING, BATHROOM) if v == 2 else (KITCHEN, LIVING)  # no jam on shelves
    return a.spec("Jar", v, Placement.SURFACE, mass=mass, tags=tags)


@register("DishRack", 3)
def dish_rack(v: int) -> AssetSpec:
    """Build a steel wire rack with plates, a white plastic rack on a drip tray, a bamboo rack with a bowl."""
    a = Asset()
    plates: list[tuple[float, float, RGBA]] = []
    if v == 0:
        w, d, h, wire = 0.44, 0.32, 0.11, STEEL
        a.box((w, d, 0.012), (0, 0, 0.006), DARK_STEEL)  # the tray
        for sy in (-1, 1):
            a.rod((-w / 2, sy * d / 2, 0.02), (w / 2, sy * d / 2, 0.02), 0.003, wire)
            a.rod((-w / 2, sy * d / 2, h), (w / 2, sy * d / 2, h), 0.003, wire)
        for x in (-w / 2, w / 2):
            for sy in (-1, 1):
                a.rod((x, sy * d / 2, 0.012), (x, sy * d / 2, h), 0.003, wire)
            a.rod((x, -d / 2, h), (x, d / 2, h), 0.003, wire)
        for i in range(9):  # plate tines
            x = -0.16 + i * 0.035
            for y in (-0.08, 0.08):
                a.rod((x, y, 0.014), (x, y, 0.075), 0.002, wire)
        plates = [(-0.125, 0.105, WHITE), (-0.055, 0.11, WHITE), (0.015, 0.1, BLUE), (0.085, 0.1, WHITE)]
        a.lathe("cutlery", _hollow([(0.0, 0.012), (0.03, 0.012), (0.032, 0.12)], 0.002, 0.014), wire,
                collide=False, xy=(w / 2 - 0.05, d / 2 - 0.05))
        for k, (dx, dy) in enumerate(((-0.01, 0.0), (0.008, 0.006), (0.0, -0.01))):
            a.box((0.006, 0.003, 0.16), (w / 2 - 0.05 + dx, d / 2 - 0.05 + dy, 0.095), STEEL if k else BLACK,
                  collide=False, rpy=(0.0, 0.08 * (k - 1), 0.0))
    elif v == 1:
        w, d, h, plastic = 0.4, 0.3, 0.12, WHITE
        a.box((w + 0.02, d + 0.02, 0.014), (0, 0, 0.007), GREY)  # drip tray
        a.box((w + 0.02, 0.03, 0.006), (0, d / 2 + 0.02, 0.005), GREY, collide=False)  # the spout
        a.box((w, d, 0.008), (0, 0, 0.018), plastic)
        for sx in (-1, 1):
            a.box((0.008, d, h), (sx * (w / 2 - 0.004), 0, 0.014 + h / 2), plastic)
        for sy in (-1, 1):
            a.box((w, 0.008, h * 0.6), (0, sy * (d / 2 - 0.004), 0.014 + h * 0.3), plastic)
            for i in range(6):
                a.box((0.03, 0.009, 0.025), (-0.15 + i * 0.06, sy * (d / 2 - 0.004), 0.05), GREY, collide=False)
        plates = [(-0.1, 0.1, WHITE), (-0.04, 0.1, CREAM)]
        a.lathe("cup", _hollow([(0.0, 0.0), (0.036, 0.0), (0.04, 0.09)], 0.003), TEAL, collide=False,
                xy=(0.1, 0.03), z0=0.022)
    else:
        w, d, h, wood = 0.42, 0.26, 0.12, WOOD_LIGHT
        for sx in (-1, 1):
            a.box((0.02, d, 0.02), (sx * (w / 2 - 0.01), 0, 0.01), wood)
            a.box((0.02, 0.02, h), (sx * (w / 2 - 0.01), -d / 2 + 0.01, h / 2), wood, collide=False)
            a.box((0.02, 0.02, h * 0.6), (sx * (w / 2 - 0.01), d / 2 - 0.01, h * 0.3), wood, collide=False)
        for y, z in ((-d / 2 + 0.01, h - 0.01), (d / 2 - 0.01, h * 0.6 - 0.01), (-0.04, 0.02), (0.04, 0.02)):
            a.rod((-w / 2, y, z), (w / 2, y, z), 0.006, tint(wood, 0.9))
        plates = [(-0.12, 0.1, WHITE), (-0.06, 0.095, GREEN), (0.0, 0.1, WHITE)]
        a.lathe("bowl", _hollow([(0.0, 0.0), (0.035, 0.0), (0.07, 0.045), (0.08, 0.065)], 0.004), OFF_WHITE,
                collide=False, xy=(0.1, 0.0), z0=0.026)
    for x, pr, colour in plates:
        z = 0.018 + pr
        a.cyl(pr, 0.01, (x, 0.0, z), colour, collide=False, rpy=(0.0, math.pi / 2 - 0.12, 0.0))
        a.mesh(f"plate{len(a.meshes)}", moved(torus(pr - 0.004, 0.004, 0.0, 32, 6), rpy=(0.0, math.pi / 2 - 0.12, 0.0),
                                               xyz=(x + 0.004, 0.0, z)), colour, collide=False)
    return a.spec("DishRack", v, Placement.SURFACE, mass=1.4, tags=(KITCHEN,))


@register("CuttingBoard", 3)
def cutting_board(v: int) -> AssetSpec:
    """Build an oak board with a handle and juice groove, a round walnut board, two stacked plastic boards."""
    a = Asset()
    if v == 0:
        w, d, t, wood = 0.38, 0.25, 0.022, WOOD_LIGHT
        a.box((w, d, t), (0, 0, t / 2), wood)
        hx = w / 2 + 0.045
        a.box((0.09, 0.03, t), (hx, -0.035, t / 2), wood)  # a handle with a hole: three bars
        a.box((0.09, 0.03, t), (hx, 0.035, t / 2), wood)
        a.box((0.025, 0.1, t), (hx + 0.0325, 0.0, t / 2), wood)
        groove = tint(wood, 0.8)
        for sy in (-1, 1):
            a.box((w - 0.05, 0.006, 0.001), (0, sy * (d / 2 - 0.025), t + 0.0005), groove, collide=False)
        for sx in (-1, 1):
            a.box((0.006, d - 0.05, 0.001), (sx * (w / 2 - 0.025), 0, t + 0.0005), groove, collide=False)
        for i in range(5):  # end-grain strips
            a.box((0.002, d, 0.0006), (-0.15 + i * 0.075, 0, t + 0.0003), tint(wood, 0.9), collide=False)
        mass = 1.1
    elif v == 1:
        r, t, wood = 0.16, 0.028, WOOD_MID
        a.lathe("board", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.004), (r, t - 0.004), (r - 0.004, t), (0.0, t)], wood)
        a.ring("groove", r - 0.022, 0.003, t, tint(wood, 0.75))
        a.cyl(0.008, 0.04, (r + 0.01, 0, t / 2), CHARCOAL, collide=False, rpy=ALONG_X)  # hanging loop knob
        mass = 1.3
    else:
        for k, (w, d, t, colour, dx, yaw) in enumerate(((0.36, 0.26, 0.012, WHITE, 0.0, 0.0),
                                                         (0.3, 0.2, 0.01, GREEN, 0.015, 0.12))):
            z0 = k * 0.016
            if k == 0:
                for sx in (-1, 1):
                    for sy in (-1, 1):
                        a.cyl(0.01, 0.004, (sx * (w / 2 - 0.03), sy * (d / 2 - 0.03), 0.002), GREY)
                z0 = 0.004
            a.box((w, d, t), (dx, 0, z0 + t / 2), colour, rpy=(0.0, 0.0, yaw))
        mass = 0.9
    return a.spec("CuttingBoard", v, Placement.SURFACE, mass=mass, tags=(KITCHEN,))


# --- living room ----------------------------------------------------------------------------------


@register("Vase", 3)
def vase(v: int) -> AssetSpec:
    """Build a glazed amphora vase, a glass cylinder of flowers, a squat teal vase of leafy twigs."""
    a = Asset()
    if v == 0:
        prof = [(0.0, 0.0), (0.045, 0.0), (0.05, 0.01), (0.075, 0.06), (0.088, 0.12), (0.08, 0.18), (0.05, 0.235),
                (0.038, 0.265), (0.042, 0.285), (0.046, 0.295)]
        a.lathe("body", _hollow(prof, 0.005, 0.2), BLUE)
        a.ring("lip", 0.043, 0.004, 0.294, tint(BLUE, 0.7))
        a.mesh("band", band(0.0871, 0.11, 0.14, 0.0014), CREAM, collide=False)
        mass = 1.3
    elif v == 1:
        r, h = 0.045, 0.26
        a.lathe("body", _hollow([(0.0, 0.0), (r, 0.0), (r, h)], 0.003, 0.015), GLASS)
        a.cyl(r - 0.004, 0.002, (0, 0, h * 0.55), WINDOW_GLASS, collide=False)  # water line
        blooms = [(0.0, 0.0, 0.47, ROSE), (0.05, 0.02, 0.43, LEMON), (-0.045, 0.025, 0.44, WHITE),
                  (0.02, -0.05, 0.45, ROSE), (-0.03, -0.035, 0.41, LAVENDER), (0.045, -0.02, 0.4, WHITE)]
        for i, (x, y, z, colour) in enumerate(blooms):
            a.rod((x * 0.15, y * 0.15, 0.05), (x, y, z - 0.02), 0.0025, LEAVES[i % 3])
            a.sphere(0.028 if colour != WHITE else 0.022, (x, y, z), colour, collide=False)
            a.sphere(0.008, (x, y + 0.02, z + 0.012), tint(colour, 0.7), collide=False)
        for k in range(4):
            ang = 2 * math.pi * k / 4 + 0.4
            a.box((0.035, 0.004, 0.1), (0.04 * math.cos(ang), 0.04 * math.sin(ang), h + 0.03), LEAVES[k % 3],
                  collide=False, rpy=(0.0, 0.5, ang))
        mass = 1.1
    else:
        prof = [(0.0, 0.0), (0.06, 0.0), (0.08, 0.03), (0.092, 0.08), (0.085, 0.13), (0.06, 0.16), (0.045, 0.175),
                (0.047, 0.19)]
        a.lathe("body", _hollow(prof, 0.005, 0.12), TEAL)
        for i in range(5):
            ang = 2 * math.pi * i / 5
            tip = (0.14 * math.cos(ang), 0.14 * math.sin(ang), 0.42 + 0.04 * (i % 2))
            a.rod((0.0, 0.0, 0.15), tip, 0.003, WOOD_DARK)
            for k in range(3):
                s = 0.45 + 0.22 * k
                q = (tip[0] * s, tip[1] * s, 0.15 + (tip[2] - 0.15) * s)
                a.box((0.05, 0.022, 0.004), q, LEAVES[(i + k) % 3], collide=False, rpy=(0.3, -0.5, ang + 0.4 * k))
        mass = 1.4
    return a.spec("Vase", v, Placement.SURFACE, mass=mass, tags=(LIVING, BEDROOM, KITCHEN))


def _magazine(a: Asset, w: float, d: float, t: float, z: float, yaw: float, dx: float, dy: float,
              cover: RGBA, picture: RGBA, title: RGBA) -> None:
    """Add one magazine lying flat, its cover seen from above."""
    rpy = (0.0, 0.0, yaw)
    c, s = math.cos(yaw), math.sin(yaw)

    def at(x: float, y: float, zz: float) -> Vec3:
        return (dx + x * c - y * s, dy + x * s + y * c, z + zz)

    a.box((w, d, t), at(0, 0, t / 2), PAPER, rpy=rpy)
    a.box((w + 0.001, d + 0.001, 0.0008), at(0, 0, t + 0.0004), cover, collide=False, rpy=rpy)
    a.box((w * 0.8, d * 0.55, 0.0006), at(0.0, -d * 0.08, t + 0.0011), picture, collide=False, rpy=rpy)
    a.box((w * 0.8, d * 0.12, 0.0006), at(0.0, d * 0.36, t + 0.0011), title, collide=False, rpy=rpy)
    a.box((0.004, d + 0.001, t + 0.001), at(-w / 2, 0, t / 2), cover, collide=False, rpy=rpy)  # the spine


@register("Magazine", 3)
def magazine(v: int) -> AssetSpec:
    """Build a loose stack of three magazines, a single large one, a neat stack of five smaller ones."""
    a = Asset()
    if v == 0:
        stack = [(0.21, 0.28, 0.005, 0.0, 0.0, 0.0, TEAL, LEMON, WHITE),
                 (0.21, 0.28, 0.004, 0.12, 0.01, -0.006, RED, CREAM, BLACK),
                 (0.21, 0.28, 0.006, -0.08, -0.008, 0.004, WHITE, ORANGE, RED)]
    elif v == 1:
        stack = [(0.23, 0.3, 0.007, 0.0, 0.0, 0.0, BLACK, ROSE, WHITE)]
    else:
        cols = [(NAVY, SAND, WHITE), (MUSTARD, BLUE, BLACK), (WHITE, GREEN, RED), (ROSE, CHARCOAL, WHITE),
                (GREY, ORANGE, BLACK)]
        stack = [(0.17, 0.23, 0.004, 0.03 * ((k * 7) % 3 - 1), 0.0, 0.0, *cols[k]) for k in range(5)]
    z = 0.0
    for w, d, t, yaw, dx, dy, cover, picture, title in stack:
        _magazine(a, w, d, t, z, yaw, dx, dy, cover, picture, title)
        z += t + 0.0012
    return a.spec("Magazine", v, Placement.SURFACE, mass=0.3 * len(stack), tags=(LIVING, BEDROOM, BATHROOM))


@register("Candle", 3)
def candle(v: int) -> AssetSpec:
    """Build a pillar candle on a stone dish, a pair of taper candles in brass holders, a jar candle."""
    a = Asset()
    if v == 0:
        a.lathe("dish", [(0.0, 0.0), (0.05, 0.0), (0.062, 0.008), (0.064, 0.012), (0.05, 0.006), (0.0, 0.006)], STONE)
        r, h = 0.038, 0.11
        a.lathe("wax", [(0.0, 0.006), (r, 0.006), (r, h), (r - 0.006, h + 0.002), (0.02, h - 0.006), (0.0, h - 0.008)],
                WAX)
        wick = (0.0, 0.0, h - 0.008)
        mass = 0.45
    elif v == 1:
        for i, sx in enumerate((-0.055, 0.055)):
            a.lathe(f"holder{i}", [(0.0, 0.0), (0.042, 0.0), (0.042, 0.008), (0.012, 0.02), (0.009, 0.06),
                                   (0.014, 0.075), (0.019, 0.09), (0.0, 0.09)], GOLD, xy=(sx, 0.0))
            top = 0.09 + (0.25 if i == 0 else 0.21)
            a.lathe(f"taper{i}", [(0.0, 0.088), (0.011, 0.088), (0.01, top - 0.01), (0.004, top), (0.0, top)], RED,
                    collide=False, xy=(sx, 0.0))
            a.cyl(0.0012, 0.012, (sx, 0.0, top + 0.005), BLACK, collide=False)
        wick = None
        mass = 0.9
    else:
        r, h = 0.045, 0.095
        a.lathe("glass", _hollow([(0.0, 0.0), (r, 0.0), (r, h)], 0.003, 0.01), AMBER)
        a.cyl(r - 0.003, 0.004, (0, 0, 0.06), WAX, collide=False)
        a.mesh("label", band(r + 0.0005, 0.02, 0.05), CREAM, collide=False)
        a.lathe("lid", [(0.0, 0.0), (r + 0.003, 0.0), (r + 0.003, 0.012), (0.0, 0.012)], WOOD_MID, xy=(0.1, 0.0))
        wick = (0.0, 0.0, 0.062)
        mass = 0.5
    if wick is not None:
        a.cyl(0.0012, 0.012, (wick[0], wick[1], wick[2] + 0.006), BLACK, collide=False)
    return a.spec("Candle", v, Placement.SURFACE, mass=mass, tags=(LIVING, BEDROOM, BATHROOM, KITCHEN))


@register("RemoteHolder", 3)
def remote_holder(v: int) -> AssetSpec:
    """Build a wooden three-slot caddy, a low leather tray, a stepped felt organiser."""
    a = Asset()

    def tub(w: float, d: float, h: float, t: float, colour: RGBA, x: float = 0.0, y: float = 0.0,
            dividers: int = 0, base: float | None = None) -> None:
        base = t if base is None else base
        a.box((w, d, base), (x, y, base / 2), colour)
        for sy in (-1, 1):
            a.box((w, t, h), (x, y + sy * (d - t) / 2, h / 2), colour)
        for sx in (-1, 1):
            a.box((t, d - 2 * t, h), (x + sx * (w - t) / 2, y, h / 2), colour)
        for k in range(dividers):
            dx = -w / 2 + w * (k + 1) / (dividers + 1)
            a.box((t * 0.7, d - 2 * t, h * 0.85), (x + dx, y, h * 0.425), colour)

    if v == 0:
        tub(0.24, 0.11, 0.085, 0.01, WOOD_MID, dividers=2)
        a.box((0.24, 0.001, 0.02), (0, 0.0555, 0.06), tint(WOOD_MID, 0.8), collide=False)
        mass = 0.45
    elif v == 1:
        tub(0.3, 0.17, 0.035, 0.012, WOOD_DARK, base=0.008)
        for sy in (-1, 1):
            a.box((0.28, 0.001, 0.001), (0, sy * 0.0795, 0.028), CREAM, collide=False)  # stitching
        a.box((0.27, 0.14, 0.001), (0, 0, 0.0085), BLACK, collide=False)  # suede lining
        mass = 0.4
    else:
        tub(0.17, 0.06, 0.12, 0.008, GREY, y=-0.03)
        tub(0.17, 0.06, 0.07, 0.008, GREY, y=0.03)
        a.box((0.03, 0.002, 0.018), (0, 0.061, 0.05), LEMON, collide=False)  # a leather tab
        mass = 0.3
    return a.spec("RemoteHolder", v, Placement.SURFACE, mass=mass, tags=(LIVING, BEDROOM))


@register("Cushion", 3)
def cushion(v: int) -> AssetSpec:
    """Build a square scatter cushion, a lumbar cushion with a piped seam, a round button-tufted cushion."""
    a = Asset()
    if v == 0:
        _soft(a, "cushion", (0.45, 0.45, 0.15), ZERO, BLUE, power=2.8, puff=1.1, base=0.45)
        mass = 0.5
    elif v == 1:
        _soft(a, "cushion", (0.52, 0.3, 0.12), ZERO, MUSTARD, power=4.0, puff=0.6, base=0.35)
        a.mesh("piping", band(1.0, 0.058, 0.062, 0.012, 0.248, 0.144, 4.0, 40), tint(MUSTARD, 0.7),
               collide=False)
        mass = 0.4
    else:
        prof = [(0.0, 0.0), (0.7, 0.0), (0.9, 0.01), (0.98, 0.035), (1.0, 0.06), (0.97, 0.085), (0.85, 0.11),
                (0.6, 0.125), (0.0, 0.128)]
        a.lathe("cushion", [(0.2 * r, z) for r, z in prof], TEAL, segments=36)
        for k in range(12):  # the gathered pleats towards the centre button
            ang = 2 * math.pi * k / 12
            a.box((0.12, 0.003, 0.002), (0.09 * math.cos(ang), 0.09 * math.sin(ang), 0.121), tint(TEAL, 0.75),
                  collide=False, rpy=(0.0, -0.05, ang))
        a.cyl(0.015, 0.012, (0, 0, 0.126), tint(TEAL, 0.8), collide=False)
        mass = 0.45
    return a.spec("Cushion", v, Placement.SURFACE, mass=mass, tags=(LIVING, BEDROOM))


# --- bedroom --------------------------------------------------------------------------------------


@register("Pillow", 3)
def pillow(v: int) -> AssetSpec:
    """Build a white bed pillow, a linen pillow in a hemmed case, a square tufted decorative pillow."""
    a = Asset()
    if v == 0:
        _soft(a, "pillow", (0.68, 0.45, 0.14), ZERO, WHITE, power=2.6, puff=1.2, base=0.5)
        mass = 0.8
    elif v == 1:
        _soft(a, "pillow", (0.72, 0.48, 0.16), ZERO, LINEN, power=3.0, puff=0.9, base=0.45)
        a.mesh("hem", band(1.0, 0.074, 0.086, 0.03, 0.355, 0.235, 3.0, 48), tint(LINEN, 0.85),
               collide=False)
        mass = 0.9
    else:
        _soft(a, "pillow", (0.5, 0.5, 0.16), ZERO, ROSE, power=2.6, puff=1.0, base=0.45)
        for x, y in ((0.0, 0.0), (-0.11, -0.11), (0.11, -0.11), (-0.11, 0.11), (0.11, 0.11)):
            z = puffy_top(0.5, 0.5, 0.16, x, y, 2.6, 1.0)
            a.cyl(0.012, 0.008, (x, y, z - 0.001), tint(ROSE, 0.7), collide=False)
        mass = 0.6
    return a.spec("Pillow", v, Placement.SURFACE, mass=mass, tags=(BEDROOM,))


@register("Clothes", 3)
def clothes(v: int) -> AssetSpec:
    """Build a pile of three folded T-shirts, jeans under a sweater, a tall pile of five garments."""
    a = Asset()
    if v == 0:
        pile = [((0.28, 0.22, 0.035), 0.0, 0.0, WHITE), ((0.28, 0.22, 0.035), 0.01, 0.05, GREY),
                ((0.27, 0.21, 0.033), -0.008, -0.04, NAVY)]
    elif v == 1:
        pile = [((0.33, 0.2, 0.05), 0.0, 0.0, BLUE), ((0.3, 0.25, 0.065), 0.015, 0.1, RED)]
    else:
        cols = [CHARCOAL, LEMON, WHITE, TEAL, ROSE]
        pile = [((0.25, 0.2, 0.03), 0.006 * ((k * 5) % 3 - 1), 0.04 * ((k * 3) % 3 - 1), cols[k]) for k in range(5)]
    z = 0.0
    for k, (size, dx, yaw, colour) in enumerate(pile):
        _soft(a, f"garment{k}", size, (dx, 0.0, z), colour, power=6.0, puff=0.35, base=0.2, yaw=yaw)
        z += size[2] * 0.93
    return a.spec("Clothes", v, Placement.SURFACE, mass=0.35 * len(pile), tags=(BEDROOM,))


@register("JewelleryBox", 3)
def jewellery_box(v: int) -> AssetSpec:
    """Build a wooden box with a brass clasp, a red two-drawer box, a round lidded trinket pot."""
    a = Asset()
    if v == 0:
        w, d, h, wood = 0.2, 0.13, 0.075, WOOD_DARK
        for sx in (-1, 1):
            for sy in (-1, 1):
                a.cyl(0.008, 0.008, (sx * (w / 2 - 0.015), sy * (d / 2 - 0.015), 0.004), GOLD)
        a.box((w, d, h - 0.025), (0, 0, 0.008 + (h - 0.025) / 2), wood)
        a.box((w + 0.004, d + 0.004, 0.025), (0, 0, 0.008 + h - 0.0125), tint(wood, 1.2))
        a.box((w - 0.04, d - 0.04, 0.001), (0, 0, 0.008 + h + 0.0005), tint(wood, 0.8), collide=False)  # inlay
        a.box((0.018, 0.004, 0.022), (0, d / 2 + 0.003, 0.008 + h - 0.025), GOLD, collide=False)
        mass = 0.6
    elif v == 1:
        w, d, h, body = 0.22, 0.15, 0.1, RED
        a.box((w, d, h), (0, 0, h / 2), body)
        a.box((w + 0.004, d + 0.004, 0.03), (0, 0, h + 0.015), tint(body, 1.15))
        for z in (0.025, 0.07):
            a.box((w - 0.02, 0.003, 0.038), (0, d / 2 + 0.0015, z), tint(body, 0.85), collide=False)
            a.sphere(0.006, (0, d / 2 + 0.006, z), GOLD, collide=False)
        a.box((w + 0.005, d + 0.005, 0.002), (0, 0, h + 0.001), GOLD, collide=False)  # the trim at the lid seam
        mass = 0.8
    else:
        r = 0.06
        a.lathe("pot", [(0.0, 0.0), (0.045, 0.0), (0.05, 0.006), (r, 0.03), (r, 0.045), (0.0, 0.045)], WHITE)
        a.lathe("lid", [(0.0, 0.045), (r + 0.002, 0.045), (r + 0.002, 0.05), (0.045, 0.065), (0.0, 0.068)], ROSE)
        a.lathe("knob", [(0.0, 0.066), (0.01, 0.066), (0.012, 0.074), (0.0, 0.08)], GOLD, collide=False)
        a.ring("trim", r + 0.0015, 0.0015, 0.046, GOLD)
        mass = 0.35
    return a.spec("JewelleryBox", v, Placement.SURFACE, mass=mass, tags=(BEDROOM,))


@register("WaterGlass", 3)
def water_glass(v: int) -> AssetSpec:
    """Build a straight tumbler of water, a tapered highball, a stemmed water goblet."""
    a = Asset()
    if v == 0:
        r, h, glass = 0.036, 0.1, GLASS
        a.lathe("glass", _hollow([(0.0, 0.0), (r, 0.0), (r, h)], 0.0025, 0.012), glass)
        water = (r - 0.003, 0.07)
        mass = 0.3
    elif v == 1:
        h, glass = 0.145, GLASS_LIGHT
        a.lathe("glass", _hollow([(0.0, 0.0), (0.028, 0.0), (0.029, 0.02), (0.037, h)], 0.002, 0.018), glass)
        water = (0.033, 0.09)
        mass = 0.3
    else:
        glass = WINDOW_GLASS
        a.lathe("glass", [(0.0, 0.0), (0.036, 0.0), (0.036, 0.004), (0.006, 0.01), (0.0045, 0.07), (0.02, 0.08),
                          (0.04, 0.11), (0.042, 0.165), (0.04, 0.165), (0.038, 0.115), (0.0, 0.082)], glass)
        water = (0.037, 0.13)
        mass = 0.25
    a.cyl(water[0], 0.002, (0, 0, water[1]), tint(glass, 0.85), collide=False)
    return a.spec("WaterGlass", v, Placement.SURFACE, mass=mass, tags=(BEDROOM, KITCHEN))


def _picture(a: Asset, at, w: float, h: float, rpy: Vec3, scene: int) -> None:
    """Add a photo ``w`` x ``h`` on the front of a frame; ``at(x, z)`` maps face coordinates to the asset frame."""
    sky, ground, thing = [(WINDOW_GLASS, GREEN, ROSE), (LEMON, SAND, NAVY), (GREY, TEAL, WHITE)][scene]
    a.box((w, 0.001, h), at(0.0, 0.0, 0.0), sky, collide=False, rpy=rpy)
    a.box((w, 0.0012, h * 0.4), at(0.0, -h * 0.3, 0.0002), ground, collide=False, rpy=rpy)
    a.box((w * 0.22, 0.0014, h * 0.38), at(w * 0.12, -h * 0.05, 0.0004), thing, collide=False, rpy=rpy)
    a.box((w * 0.16, 0.0014, w * 0.16), at(w * 0.12, h * 0.2, 0.0004), tint(thing, 0.8), collide=False, rpy=rpy)


@register("PhotoFrame", 3)
def photo_frame(v: int) -> AssetSpec:
    """Build a portrait frame on a kickstand, a landscape frame on a kickstand, a hinged double frame."""
    a = Asset()
    if v < 2:
        w, h, t, bar, colour = ((0.15, 0.2, 0.015, 0.018, WOOD_DARK), (0.25, 0.2, 0.018, 0.014, BLACK))[v]
        tilt = 0.26
        rpy = (tilt, 0.0, 0.0)
        zc = h / 2 * math.cos(tilt) + t / 2 * math.sin(tilt)

        def face(x: float, z: float, dy: float = 0.0) -> Vec3:  # frame face (x, z) -> asset frame
            q = rotate_rpy((x, t / 2 + dy, z), rpy)
            return (q[0], q[1], q[2] + zc)

        a.box((w, t, h), (0.0, 0.0, zc), colour, rpy=rpy)
        a.box((w - 2 * bar, 0.001, h - 2 * bar), face(0.0, 0.0, 0.0005), OFF_WHITE, collide=False, rpy=rpy)  # mat
        _picture(a, lambda x, z, dy=0.0: face(x, z, 0.001 + dy), w - 2 * bar - 0.02, h - 2 * bar - 0.02, rpy, v)
        # the kickstand: from the back, two thirds up, down to the surface behind the frame
        top = rotate_rpy((0.0, -t / 2, h * 0.15), rpy)
        top = (top[0], top[1] - 0.004, top[2] + zc)
        foot_y = top[1] - 0.09 * (1 if v == 0 else 0.85)
        a.bar(top, (0.0, foot_y, 0.004), 0.03, 0.006, colour, collide=True)
        a.box((0.03, 0.012, 0.004), (0.0, foot_y, 0.002), colour)
        mass = 0.4
    else:
        w, h, t, colour = 0.12, 0.16, 0.012, GOLD
        for i, sx in enumerate((-1, 1)):
            ang = sx * 0.45
            cx, cy = sx * w / 2 * math.cos(ang), -w / 2 * abs(math.sin(ang))
            rpy = (0.0, 0.0, ang)

            def face(x: float, z: float, dy: float = 0.0, cx: float = cx, cy: float = cy, rpy: Vec3 = rpy) -> Vec3:
                q = rotate_rpy((x, t / 2 + dy, z), rpy)
                return (q[0] + cx, q[1] + cy, q[2] + h / 2)

            a.box((w, t, h), (cx, cy, h / 2), colour, rpy=rpy)
            a.box((w - 0.024, 0.001, h - 0.024), face(0.0, 0.0, 0.0005), WHITE, collide=False, rpy=rpy)
            _picture(a, lambda x, z, dy=0.0, f=face: f(x, z, 0.001 + dy), w - 0.036, h - 0.036, rpy, 2 - i)
        mass = 0.5
    return a.spec("PhotoFrame", v, Placement.SURFACE, mass=mass, tags=(BEDROOM, LIVING))


# --- bathroom -------------------------------------------------------------------------------------


@register("Towel", 3)
def towel(v: int) -> AssetSpec:
    """Build a folded bath towel with a woven band, a bath towel under a hand towel, three rolled towels."""
    a = Asset()
    if v == 0:
        _soft(a, "towel", (0.32, 0.22, 0.065), ZERO, WHITE, power=8.0, puff=0.4, base=0.2)
        for x in (-0.11, 0.11):
            a.box((0.025, 0.2, 0.002), (x, 0, 0.0645), TEAL, collide=False)
        mass = 0.6
    elif v == 1:
        _soft(a, "bath", (0.34, 0.24, 0.06), ZERO, NAVY, power=8.0, puff=0.4, base=0.2)
        _soft(a, "hand", (0.26, 0.18, 0.045), (0.01, 0.0, 0.056), LINEN, power=8.0, puff=0.4, base=0.2)
        a.box((0.02, 0.17, 0.002), (0.1, 0, 0.1), NAVY, collide=False)
        mass = 0.8
    else:
        r, length = 0.038, 0.22
        for k, (x, z, colour) in enumerate(((-r, r, ROSE), (r, r, ROSE), (0.0, r + 2 * r * 0.86, LEMON))):
            a.cyl(r, length, (x, 0.0, z), colour, rpy=ALONG_Y)
            a.mesh(f"spiral{k}", moved(torus(r * 0.5, 0.002, 0.0, 24, 4), rpy=ALONG_Y, xyz=(x, length / 2 + 0.001, z)),
                   tint(colour, 0.75), collide=False)
        mass = 0.7
    return a.spec("Towel", v, Placement.SURFACE, mass=mass, tags=(BATHROOM,))


@register("Soap", 3)
def soap(v: int) -> AssetSpec:
    """Build a bar of soap on a ribbed dish, a round pump dispenser, a square foam dispenser."""
    a = Asset()
    if v == 0:
        dish = lathe([(0.0, 0.0), (0.05, 0.0), (0.064, 0.014), (0.066, 0.018), (0.058, 0.012), (0.0, 0.008)], 28)
        a.mesh("dish", moved(dish, scale=(1.0, 0.72, 1.0)), WHITE)
        for k in range(5):
            a.box((0.07, 0.004, 0.003), (0.0, -0.02 + k * 0.01, 0.009), tint(WHITE, 0.9), collide=False)
        a.mesh("bar", puffy(0.085, 0.055, 0.026, 2.6, 0.4, 0.3, 0.01), ROSE, collide=False)
        mass = 0.25
    elif v == 1:
        r = 0.036
        a.lathe("bottle", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.006), (r, 0.11), (0.025, 0.13), (0.015, 0.135),
                           (0.0, 0.135)], AMBER)
        a.lathe("collar", [(0.016, 0.132), (0.017, 0.145), (0.0, 0.145)], STEEL, collide=False)
        a.cyl(0.005, 0.03, (0, 0, 0.16), STEEL, collide=False)
        a.box((0.018, 0.05, 0.014), (0, 0.015, 0.178), STEEL, collide=False)
        a.cyl(0.003, 0.012, (0, 0.044, 0.176), STEEL, collide=False, rpy=(0.5, 0.0, 0.0))
        a.mesh("label", band(r + 0.0006, 0.03, 0.08), CREAM, collide=False)
        mass = 0.45
    else:
        a.mesh("bottle", loft([(0.0, 0.0), (0.92, 0.0), (1.0, 0.006), (1.0, 0.13), (0.9, 0.14), (0.0, 0.14)],
                              0.033, 0.033, 6.0, 40), WHITE)
        a.lathe("collar", [(0.0, 0.139), (0.018, 0.139), (0.018, 0.152), (0.0, 0.152)], BLACK, collide=False)
        a.box((0.03, 0.06, 0.02), (0, 0.01, 0.162), BLACK, collide=False)
        a.mesh("label", band(1.0, 0.04, 0.09, 0.0, 0.0336, 0.0336, 6.0, 40), GREEN, collide=False)
        mass = 0.4
    return a.spec("Soap", v, Placement.SURFACE, mass=mass, tags=(BATHROOM, KITCHEN))


def _toothbrush(a: Asset, base: Vec3, lean: float, turn: float, colour: RGBA) -> None:
    """Add a toothbrush standing head up from ``base``, leaning ``lean`` towards the direction ``turn``."""
    d = (math.sin(lean) * math.cos(turn), math.sin(lean) * math.sin(turn), math.cos(lean))
    tip = tuple(base[k] + 0.19 * d[k] for k in range(3))
    a.bar(base, tip, 0.012, 0.007, colour)
    head = tuple(base[k] + 0.17 * d[k] for k in range(3))
    a.box((0.01, 0.011, 0.025), (head[0] + 0.006 * math.cos(turn + 1.2), head[1] + 0.006 * math.sin(turn + 1.2),
                                 head[2]), WHITE, collide=False, rpy=(0.0, lean, turn))


@register("ToothbrushCup", 3)
def toothbrush_cup(v: int) -> AssetSpec:
    """Build a ceramic tumbler with two brushes, a glass with a brush and toothpaste, a stone holder with three."""
    a = Asset()
    if v == 0:
        r, h = 0.036, 0.1
        a.lathe("cup", _hollow([(0.0, 0.0), (0.032, 0.0), (r, 0.01), (r, h)], 0.004, 0.012), WHITE)
        _toothbrush(a, (0.0, 0.0, 0.012), 0.2, 0.4, BLUE)
        _toothbrush(a, (0.0, 0.0, 0.012), 0.22, 3.3, ROSE)
        mass = 0.3
    elif v == 1:
        r, h = 0.037, 0.105
        a.lathe("cup", _hollow([(0.0, 0.0), (r, 0.0), (r, h)], 0.003, 0.015), GLASS_LIGHT)
        _toothbrush(a, (0.0, 0.0, 0.015), 0.22, 0.0, GREEN)
        tube = loft([(0.0, 0.0), (1.0, 0.0), (1.0, 0.1), (0.0, 0.16)], 0.014, 0.014, 2.0, 20)
        a.mesh("tube", moved(tube, rpy=(0.0, -0.3, 0.0), xyz=(-0.01, 0.012, 0.02)), WHITE, collide=False)
        a.cyl(0.009, 0.016, (-0.01 - 0.16 * math.sin(0.3), 0.012, 0.02 + 0.16 * math.cos(0.3)), RED, collide=False,
              rpy=(0.0, -0.3, 0.0))
        mass = 0.3
    else:
        a.mesh("holder", loft([(0.0, 0.0), (1.0, 0.0), (1.0, 0.11), (0.0, 0.11)], 0.045, 0.03, 6.0, 40), GRANITE)
        for k, (x, colour) in enumerate(((-0.025, TEAL), (0.0, WHITE), (0.025, ORANGE))):
            a.cyl(0.006, 0.002, (x, 0.0, 0.111), BLACK, collide=False)
            _toothbrush(a, (x, 0.0, 0.09), 0.06, 1.57 * (k - 1), colour)
        mass = 0.5
    return a.spec("ToothbrushCup", v, Placement.SURFACE, mass=mass, tags=(BATHROOM,))


def _roll(a: Asset, name: str, xyz: Vec3, collide: bool = True, r: float = 0.055, h: float = 0.1) -> None:
    """Add a toilet-paper roll standing on end, bottom centre at ``xyz``, with its cardboard core."""
    core = 0.021
    a.lathe(name, [(core, 0.0), (r - 0.003, 0.0), (r, 0.003), (r, h - 0.003), (r - 0.003, h), (core, h),
                   (core, 0.0)], PAPER, collide, xy=xyz[:2], z0=xyz[2], segments=28)
    a.lathe(f"{name}_core", [(core - 0.0015, 0.001), (core - 0.0015, h - 0.0005), (core - 0.0002, h - 0.0005)],
            CARDBOARD, collide=False, xy=xyz[:2], z0=xyz[2], segments=20)


@register("ToiletPaper", 3)
def toilet_paper(v: int) -> AssetSpec:
    """Build a single roll, two rolls stacked, a wrapped pack of four."""
    a = Asset()
    if v == 0:
        _roll(a, "roll", ZERO)
        a.box((0.05, 0.002, 0.1), (0.0, 0.055, 0.05), PAPER, collide=False)  # the loose end
        mass = 0.12
    elif v == 1:
        _roll(a, "roll0", ZERO)
        _roll(a, "roll1", (0.0, 0.0, 0.1))
        mass = 0.24
    else:
        for k, (x, y) in enumerate(((-0.056, -0.056), (0.056, -0.056), (-0.056, 0.056), (0.056, 0.056))):
            _roll(a, f"roll{k}", (x, y, 0.0))
        a.box((0.224, 0.08, 0.002), (0, 0, 0.101), BLUE, collide=False)  # printed band of the wrap
        a.box((0.002, 0.08, 0.06), (0.113, 0, 0.07), BLUE, collide=False)
        a.box((0.002, 0.08, 0.06), (-0.113, 0, 0.07), BLUE, collide=False)
        mass = 0.5
    return a.spec("ToiletPaper", v, Placement.SURFACE, mass=mass, tags=(BATHROOM,))


@register("ShampooBottle", 3)
def shampoo_bottle(v: int) -> AssetSpec:
    """Build a round bottle with a flip cap, an oval bottle standing on its cap, a rounded-square pump bottle."""
    a = Asset()
    if v == 0:
        r = 0.032
        a.lathe("bottle", [(0.0, 0.0), (r - 0.004, 0.0), (r, 0.006), (r, 0.16), (0.02, 0.18), (0.0, 0.18)], TEAL)
        a.lathe("cap", [(0.0, 0.178), (0.018, 0.178), (0.017, 0.205), (0.0, 0.205)], WHITE, collide=False)
        a.mesh("label", band(r + 0.0006, 0.04, 0.12), WHITE, collide=False)
        mass = 0.4
    elif v == 1:
        cap = lathe([(0.0, 0.0), (0.03, 0.0), (0.03, 0.03), (0.0, 0.03)], 28)
        a.mesh("cap", moved(cap, scale=(1.35, 0.8, 1.0)), WHITE)
        a.mesh("bottle", loft([(0.75, 0.029), (0.95, 0.045), (1.0, 0.1), (0.95, 0.17), (0.75, 0.2), (0.0, 0.205)],
                              0.046, 0.026, 2.4, 36), ORANGE)
        mass = 0.45
    else:
        a.mesh("bottle", loft([(0.0, 0.0), (0.9, 0.0), (1.0, 0.008), (1.0, 0.17), (0.6, 0.19), (0.0, 0.19)],
                              0.036, 0.036, 4.0, 40), WHITE)
        a.lathe("collar", [(0.0, 0.188), (0.016, 0.188), (0.016, 0.2), (0.0, 0.2)], BLACK, collide=False)
        a.cyl(0.005, 0.03, (0, 0, 0.215), BLACK, collide=False)
        a.box((0.02, 0.055, 0.016), (0, 0.015, 0.232), BLACK, collide=False)
        a.mesh("label", band(1.0, 0.05, 0.12, 0.0, 0.0365, 0.0365, 4.0, 40), OLIVE, collide=False)
        mass = 0.5
    return a.spec("ShampooBottle", v, Placement.SURFACE, mass=mass, tags=(BATHROOM,))


# --- on the floor ---------------------------------------------------------------------------------


def _weave(a: Asset, name: str, prof: list[tuple[float, float]], colour: RGBA, n: int, hx: float = 1.0,
           hy: float = 1.0, power: float = 2.0) -> None:
    """Add ``n`` darker woven bands around the outside of a basket whose outer profile is ``prof``."""
    (r0, z0), (r1, z1) = prof[1], prof[-1]
    for k in range(n):
        z = z0 + (z1 - z0) * (k + 0.5) / n
        r = r0 + (r1 - r0) * (k + 0.5) / n + 0.002
        a.mesh(f"{name}{k}", band(r, z - 0.006, z + 0.006, 0.002, hx, hy, power, 32),
               tint(colour, 0.82 if k % 2 else 0.9), collide=False)


@register("Basket", 3)
def basket(v: int) -> AssetSpec:
    """Build a round seagrass basket with rope handles, a fabric storage bin, a tall basket holding a throw."""
    a = Asset()
    if v == 0:
        prof = [(0.0, 0.0), (0.17, 0.0), (0.2, 0.3)]
        a.lathe("body", _hollow(prof, 0.012, 0.015), WICKER, segments=36)
        _weave(a, "weave", prof, WICKER, 8)
        a.ring("rim", 0.195, 0.008, 0.3, tint(WICKER, 0.75))
        for sx in (-1, 1):
            a.mesh(f"handle{sx + 1}", _loop(0.035, 0.006, (sx * 0.198, 0.0, 0.255), 1.0, math.pi / 2), SAND,
                   collide=False)
        mass = 1.5
    elif v == 1:
        w, d, h = 0.38, 0.28, 0.26
        prof = [(0.0, 0.0), (1.0, 0.0), (1.0, h)]
        a.mesh("body", loft(_hollow(prof, 0.03, 0.01), w / 2, d / 2, 8.0, 40), GREY)
        a.mesh("cuff", band(1.012, h - 0.05, h, 0.0, w / 2, d / 2, 8.0, 40), LINEN, collide=False)
        for sx in (-1, 1):
            a.box((0.004, 0.09, 0.028), (sx * (w / 2 + 0.003), 0, h - 0.085), CHARCOAL, collide=False)
        mass = 1.2
    else:
        prof = [(0.0, 0.0), (0.15, 0.0), (0.17, 0.42)]
        a.lathe("body", _hollow(prof, 0.012, 0.015), SAND, segments=36)
        _weave(a, "weave", prof, SAND, 10)
        a.ring("rim", 0.166, 0.008, 0.42, tint(SAND, 0.7))
        a.mesh("throw", moved(puffy(0.24, 0.07, 0.22, 4.0, 0.5), rpy=(0.0, 0.0, 0.3), xyz=(0.0, 0.0, 0.33)), RED,
               collide=False)
        a.mesh("fold", moved(puffy(0.2, 0.08, 0.16, 4.0, 0.5), rpy=(0.25, 0.0, -0.4), xyz=(0.02, 0.04, 0.33)),
               tint(RED, 1.2), collide=False)
        mass = 2.5
    return a.spec("Basket", v, Placement.FLOOR_FREE, mass=mass, tags=(LIVING, BEDROOM))


@register("LaundryBasket", 3)
def laundry_basket(v: int) -> AssetSpec:
    """Build a slotted plastic basket full of clothes, a lidded wicker hamper, a fabric hamper on a frame."""
    a = Asset()
    if v == 0:
        w, d, h, colour = 0.56, 0.4, 0.28, BLUE
        prof = [(0.0, 0.0), (0.88, 0.0), (1.0, h)]
        a.mesh("body", loft(_hollow(prof, 0.02, 0.012), w / 2, d / 2, 6.0, 40), colour)
        a.mesh("rim", loft([(1.02, h - 0.03), (1.03, h - 0.01), (1.0, h)], w / 2, d / 2, 6.0, 40, caps=False),
               tint(colour, 0.8), collide=False)
        for i in range(5):
            for z in (0.08, 0.15):
                x = -0.18 + i * 0.09
                for sy in (-1, 1):
                    a.box((0.05, 0.004, 0.035), (x, sy * (d / 2 * (0.88 + 0.12 * z / h) + 0.001), z), GRANITE,
                          collide=False)
        for sx in (-1, 1):
            a.box((0.004, 0.12, 0.03), (sx * (w / 2 + 0.002), 0, h - 0.05), GRANITE, collide=False)
        for k, (x, y, z, c, yaw) in enumerate(((-0.1, 0.0, h - 0.06, WHITE, 0.3), (0.1, 0.03, h - 0.05, ROSE, -0.5),
                                               (0.0, -0.06, h - 0.03, NAVY, 1.2))):
            a.mesh(f"cloth{k}", puffy(0.26, 0.2, 0.09, 3.0, 0.6, z0=z, xy=(x, y), yaw=yaw), c, collide=False)
        mass = 2.5
    elif v == 1:
        r, h = 0.21, 0.56
        prof = [(0.0, 0.0), (0.18, 0.0), (r, h)]
        a.lathe("body", prof + [(0.0, h)], WICKER, segments=36)
        _weave(a, "weave", prof, WICKER, 12)
        a.lathe("lid", [(0.0, h), (r + 0.012, h), (r + 0.012, h + 0.025), (0.15, h + 0.04), (0.0, h + 0.045)],
                tint(WICKER, 0.85), segments=36)
        a.lathe("knob", [(0.0, h + 0.04), (0.018, h + 0.04), (0.02, h + 0.06), (0.0, h + 0.065)], WOOD_DARK,
                collide=False)
        mass = 3.0
    else:
        w, d, h = 0.42, 0.36, 0.62
        frame = CHARCOAL
        for sx in (-1, 1):
            for sy in (-1, 1):
                a.rod((sx * w / 2, sy * d / 2, 0.0), (sx * w / 2, sy * d / 2, h), 0.008, frame, True)
            a.rod((sx * w / 2, -d / 2, h), (sx * w / 2, d / 2, h), 0.007, frame)
        for sy in (-1, 1):
            a.rod((-w / 2, sy * d / 2, h), (w / 2, sy * d / 2, h), 0.007, frame)
        prof = [(0.0, 0.06), (0.95, 0.06), (0.97, 0.3), (1.0, h - 0.005)]
        a.mesh("bag", loft(_hollow(prof, 0.03, 0.07), w / 2 - 0.006, d / 2 - 0.006, 8.0, 40), LINEN)
        a.mesh("cuff", band(1.01, h - 0.09, h - 0.004, 0.01, w / 2 - 0.006, d / 2 - 0.006, 8.0, 40), GREY,
               collide=False)
        a.box((0.1, 0.003, 0.05), (0, d / 2 - 0.004, h - 0.2), GREY, collide=False)  # a label
        mass = 1.8
    return a.spec("LaundryBasket", v, Placement.FLOOR_FREE, mass=mass, tags=(BATHROOM, BEDROOM))


def _shoe(a: Asset, name: str, x: float, yaw: float, length: float, width: float, height: float, shaft: float,
          upper: RGBA, sole: RGBA, lace: RGBA | None) -> None:
    """Add one shoe (toe towards +y) centred at ``x``: a sole and an upper rising from the toe to the ankle."""
    c, s = math.cos(yaw), math.sin(yaw)

    def at(u: float, w: float, z: float) -> Vec3:  # shoe frame (u across, w along the foot) -> asset frame
        return (x + u * c - w * s, u * s + w * c, z)

    st, L, W = 0.022, length, width
    a.mesh(f"{name}_sole", loft([(0.0, 0.0), (0.95, 0.0), (1.0, 0.008), (1.0, st), (0.0, st)], W / 2, L / 2, 2.6, 36,
                                xy=(x, 0.0), yaw=yaw), sole)
    toe = 0.045  # height of the toe box
    steps = [(0.48, 0.48, st - 0.003), (0.47, 0.475, st + 0.012), (0.44, 0.42, toe), (0.4, 0.33, toe + 0.015),
             (0.36, 0.22, height - 0.01), (0.34, 0.2, height)]
    if shaft:
        steps += [(0.35, 0.21, height + 0.03), (0.35, 0.21, shaft)]
    top = steps[-1]
    rings = [(fx * W, fy * L, 0.0, -0.48 * L + fy * L, z) for fx, fy, z in steps]
    rings.append((0.0, 0.0, 0.0, rings[-1][3], top[2]))
    a.mesh(f"{name}_upper", sweep(rings, 2.6, 32, (x, 0.0), yaw), upper)
    a.mesh(f"{name}_opening", sweep([(top[0] * W * 0.75, top[1] * L * 0.7, 0.0, rings[-1][3], top[2] + 0.0008),
                                     (0.0, 0.0, 0.0, rings[-1][3], top[2] + 0.0008)], 2.4, 24, (x, 0.0), yaw),
           GRANITE, collide=False)
    if lace is not None:  # laces across the slope from the toe box up to the ankle
        w0, w1, z0, z1 = 0.34 * L, -0.02 * L, toe + 0.004, height - 0.006
        roll = -math.atan2(z1 - z0, w0 - w1)
        for k in range(4):
            f = (k + 0.5) / 4
            a.box((0.45 * W, 0.008, 0.004), at(0.0, w0 + (w1 - w0) * f, z0 + (z1 - z0) * f), lace, collide=False,
                  rpy=(roll, 0.0, yaw))


@register("Shoes", 3)
def shoes(v: int) -> AssetSpec:
    """Build a pair of white trainers, a pair of leather shoes, a pair of ankle boots."""
    a = Asset()
    length, width, height, shaft, upper, sole, lace = [
        (0.28, 0.1, 0.09, 0.0, WHITE, GREY, NAVY),
        (0.29, 0.095, 0.075, 0.0, WOOD_DARK, BLACK, None),
        (0.28, 0.1, 0.095, 0.17, MUSTARD, CHARCOAL, WOOD_DARK),
    ][v]
    for sx in (-1, 1):
        _shoe(a, f"shoe{sx + 1}", sx * 0.065, -sx * 0.07, length, width, height, shaft, upper, sole, lace)
    if v == 0:  # a stripe along each side
        for sx in (-1, 1):
            a.bar((sx * (0.065 + 0.052), -0.05, 0.035), (sx * (0.065 + 0.046), 0.06, 0.055), 0.002, 0.012, BLUE)
    return a.spec("Shoes", v, Placement.FLOOR_FREE, mass=0.9, tags=(BEDROOM,))


BATHMAT_T = 0.012  # thicker than a rug: a pile mat


@register("BathMat", 3)
def bath_mat(v: int) -> AssetSpec:
    """Build a white mat with a teal border, a rose mat with rounded ends, a striped navy mat."""
    a = Asset()
    t = BATHMAT_T
    if v == 0:
        w, d = 0.8, 0.5
        a.box((w, d, t), (0, 0, t / 2), WHITE)
        for sy in (-1, 1):
            a.box((w - 0.06, 0.04, 0.001), (0, sy * (d / 2 - 0.05), t + 0.0005), TEAL, collide=False)
        for sx in (-1, 1):
            a.box((0.04, d - 0.06, 0.001), (sx * (w / 2 - 0.05), 0, t + 0.0005), TEAL, collide=False)
    elif v == 1:
        w, d = 0.75, 0.45
        a.box((w - d, d, t), (0, 0, t / 2), ROSE)
        for sx in (-1, 1):
            a.cyl(d / 2, t, (sx * (w - d) / 2, 0, t / 2), ROSE)
        a.box((w - d, d - 0.08, 0.001), (0, 0, t + 0.0005), tint(ROSE, 1.15), collide=False)
        for sx in (-1, 1):
            a.cyl(d / 2 - 0.04, 0.001, (sx * (w - d) / 2, 0, t + 0.0005), tint(ROSE, 1.15), collide=False)
    else:
        w, d = 0.9, 0.55
        a.box((w, d, t), (0, 0, t / 2), NAVY)
        for i in range(9):
            a.box((0.035, d - 0.04, 0.002), (-0.36 + i * 0.09, 0, t + 0.001), LINEN if i % 2 else SAND, collide=False)
    return a.spec("BathMat", v, Placement.FLOOR_COVER, mass=1.2, tags=(BATHROOM,))

