"""The builder kit: the shape and colour helpers every asset builder shares.

Builders (:mod:`.targets`, :mod:`.clutter`, :mod:`.furniture`, :mod:`.furnishings`,
:mod:`.structure`) take their common pieces from here and never from one another, so each builder
module stands alone. Lengths are in metres, in the frame of :mod:`acrg_bullet.library.parts`
(front at ``+y``). Everything is deterministic: the written library is reproduced byte for byte,
so a change here shows in ``tests/test_library.py``.
"""

from __future__ import annotations

import math

from acrg_bullet.library.parts import (
    RGBA,
    AssetSpec,
    Mesh,
    Part,
    Placement,
    Vec3,
    add,
    extent_box,
    lathe,
    rotate_rpy,
    torus,
)
from acrg_bullet.roomspec.catalog import SurfaceInfo

ZERO: Vec3 = (0.0, 0.0, 0.0)
ALONG_X: Vec3 = (0.0, math.pi / 2, 0.0)  # rpy that turns a cylinder's axis onto x
ALONG_Y: Vec3 = (math.pi / 2, 0.0, 0.0)  # rpy that turns a cylinder's axis onto y
INSET = 0.03  # surfaces are inset this far from the edges


# --- colours ----------------------------------------------------------------------------------------


def shade(c: RGBA, f: float) -> RGBA:
    """``c`` with its channels scaled by ``f`` (darker below 1, brighter above), clipped to 1."""
    return (min(1.0, c[0] * f), min(1.0, c[1] * f), min(1.0, c[2] * f), c[3])


def tint(c: RGBA, f: float) -> RGBA:
    """``c`` darkened by ``f`` (f <= 1) or, above 1, moved ``f - 1`` of the way towards white."""
    if f <= 1:
        return (c[0] * f, c[1] * f, c[2] * f, c[3])
    t = min(f - 1, 1.0)
    return tuple(v + (1 - v) * t for v in c[:3]) + (c[3],)  # type: ignore[return-value]


# --- parts given by extents -------------------------------------------------------------------------


def box(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float, rgba: RGBA, collide: bool = True,
        rpy: Vec3 = ZERO, tex: str | None = None) -> Part:
    """A box given by its extents, rotated ``rpy`` about its centre (``tex``: its texture, see :mod:`.textures`)."""
    return extent_box(x0, x1, y0, y1, z0, z1, rgba, collide, rpy, texture=tex)


def cylinder(r: float, z0: float, z1: float, x: float, y: float, rgba: RGBA, collide: bool = True,
             tex: str | None = None) -> Part:
    """A vertical cylinder of radius ``r`` at ``(x, y)`` from ``z0`` to ``z1``."""
    return Part("cylinder", (r, z1 - z0), (x, y, (z0 + z1) / 2), rgba, collide=collide, texture=tex)


def knob(x: float, y: float, z: float, rgba: RGBA, r: float = 0.014, length: float = 0.02) -> Part:
    """A round knob sticking ``length`` out of a +y face at ``y`` (never a collision part)."""
    return Part("cylinder", (r, length), (x, y + length / 2, z), rgba, rpy=(math.pi / 2, 0, 0), collide=False)


def bar_handle(xc: float, zc: float, y: float, length: float, rgba: RGBA, vertical: bool = False,
               out: float = 0.022) -> list[Part]:
    """A bar handle centred on ``(xc, zc)`` on two stand-offs, sticking ``out`` of a +y face at ``y``."""
    t = 0.011
    if vertical:
        parts = [box(xc - t / 2, xc + t / 2, y + out - t, y + out, zc - length / 2, zc + length / 2, rgba, False)]
        ends = [(xc, zc - length / 2 + 0.015), (xc, zc + length / 2 - 0.015)]
    else:
        parts = [box(xc - length / 2, xc + length / 2, y + out - t, y + out, zc - t / 2, zc + t / 2, rgba, False)]
        ends = [(xc - length / 2 + 0.015, zc), (xc + length / 2 - 0.015, zc)]
    for ex, ez in ends:
        parts.append(box(ex - 0.004, ex + 0.004, y, y + out - t, ez - 0.004, ez + 0.004, rgba, False))
    return parts


def surface(name: str, z: float, x0: float, x1: float, y0: float, y1: float, clearance: float | None = None,
            inset: float = INSET) -> SurfaceInfo:
    """A surface at height ``z`` over ``[x0, x1] x [y0, y1]``, inset ``inset`` from its edges."""
    return SurfaceInfo(name, z, x0 + inset, x1 - inset, y0 + inset, y1 - inset, clearance)


# --- meshes -----------------------------------------------------------------------------------------


def moved(mesh: Mesh, rpy: Vec3 = ZERO, xyz: Vec3 = ZERO, scale: Vec3 = (1.0, 1.0, 1.0)) -> Mesh:
    """``mesh`` scaled, then rotated by ``rpy``, then translated by ``xyz``."""
    def move(v: Vec3) -> Vec3:
        q = rotate_rpy((v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]), rpy)
        return (q[0] + xyz[0], q[1] + xyz[1], q[2] + xyz[2])

    return mesh.transformed(move)


# --- the collector ----------------------------------------------------------------------------------


class Asset:
    """Collects the parts and meshes of one asset; :meth:`spec` centres it and makes the :class:`AssetSpec`."""

    def __init__(self) -> None:
        self.parts: list[Part] = []
        self.meshes: dict[str, Mesh] = {}

    def box(self, size: Vec3, xyz: Vec3, rgba: RGBA, collide: bool = True, rpy: Vec3 = ZERO,
            texture: str | None = None) -> None:
        """Add a box of full ``size`` centred on ``xyz``."""
        self.parts.append(Part("box", tuple(size), tuple(xyz), rgba, tuple(rpy), collide=collide, texture=texture))

    def cyl(self, r: float, length: float, xyz: Vec3, rgba: RGBA, collide: bool = True,
            rpy: Vec3 = ZERO) -> None:
        """Add a cylinder centred on ``xyz``, its axis along z turned by ``rpy``."""
        self.parts.append(Part("cylinder", (r, length), tuple(xyz), rgba, tuple(rpy), collide=collide))

    def sphere(self, r: float, xyz: Vec3, rgba: RGBA, collide: bool = True) -> None:
        """Add a sphere centred on ``xyz``."""
        self.parts.append(Part("sphere", (r,), tuple(xyz), rgba, collide=collide))

    def rod(self, a: Vec3, b: Vec3, r: float, rgba: RGBA, collide: bool = False) -> None:
        """Add a cylinder from point ``a`` to point ``b``."""
        d = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        length = math.sqrt(sum(c * c for c in d))
        rpy = (0.0, math.acos(max(-1.0, min(1.0, d[2] / length))), math.atan2(d[1], d[0]))
        mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
        self.cyl(r, length, mid, rgba, collide, rpy)

    def bar(self, a: Vec3, b: Vec3, w: float, h: float, rgba: RGBA, collide: bool = False) -> None:
        """Add a box from point ``a`` to point ``b``, ``w`` wide and ``h`` high across its length."""
        d = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        length = math.sqrt(sum(c * c for c in d))
        rpy = (0.0, math.atan2(-d[2], math.hypot(d[0], d[1])), math.atan2(d[1], d[0]))
        mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
        self.box((length, w, h), mid, rgba, collide, rpy)

    def path(self, pts: list[Vec3], r: float, rgba: RGBA, joints: bool = True) -> None:
        """Add a bent tube (faucet, lamp arc) through ``pts``; never a collision part."""
        for a, b in zip(pts, pts[1:]):
            self.rod(a, b, r, rgba)
        if joints:
            for q in pts[1:-1]:
                self.sphere(r, q, rgba, collide=False)

    def mesh(self, name: str, mesh: Mesh, rgba: RGBA, collide: bool = True) -> None:
        """Add ``mesh`` (in the asset frame) as part ``name``."""
        self.meshes[name] = mesh
        self.parts.append(Part("mesh", (), ZERO, rgba, mesh=name, collide=collide))

    def lathe(self, name: str, profile: list[tuple[float, float]], rgba: RGBA, collide: bool = True,
              xy: tuple[float, float] = (0.0, 0.0), z0: float = 0.0, segments: int = 32) -> None:
        """Add the solid of revolution of ``profile`` (radius, height) about a vertical axis at ``xy``."""
        self.mesh(name, lathe(profile, segments, z0, xy), rgba, collide)

    def ring(self, name: str, major: float, minor: float, z: float, rgba: RGBA, collide: bool = False,
             xy: tuple[float, float] = (0.0, 0.0), segments: int = 32) -> None:
        """Add a horizontal torus at height ``z`` around ``xy``."""
        self.mesh(name, torus(major, minor, z, segments, 8, xy), rgba, collide)

    def rounded_box(self, size: Vec3, xyz: Vec3, r: float, rgba: RGBA) -> None:
        """Add a box of full ``size``, bottom centre at ``xyz``, with its top long edges rounded."""
        sx, sy, sz = size
        x, y, z = xyz
        self.box((sx, sy, sz - r), (x, y, z + (sz - r) / 2), rgba)
        self.box((sx, sy - 2 * r, r), (x, y, z + sz - r / 2), rgba)
        for s in (-1, 1):
            self.cyl(r, sx, (x, y + s * (sy / 2 - r), z + sz - r), rgba, rpy=ALONG_X)

    def spec(self, kind: str, variant: int, placement: Placement, mass: float,
             **kw) -> AssetSpec:
        """Return the asset, moved so that its footprint is centred and its lowest point is at z = 0."""
        raw = AssetSpec(kind, variant, placement, self.parts, self.meshes)
        lo, hi = raw.bounds()
        off = (-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2])
        parts = [p if p.shape == "mesh" else Part(p.shape, p.size, add(p.xyz, off), p.rgba, p.rpy, p.mesh,
                                                  p.collide, p.texture) for p in self.parts]
        meshes = {k: moved(m, xyz=off) for k, m in self.meshes.items()}
        return AssetSpec(kind, variant, placement, parts, meshes, mass=mass, **kw)
