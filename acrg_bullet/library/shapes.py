"""Mesh shapes shared by the clutter and furnishing builders: lofts and soft, puffy solids.

:func:`loft` generalises :func:`acrg_bullet.library.parts.lathe` from circles to superellipses
(ovals, rounded rectangles), which gives oval bottles, rectangular tubs and baskets; :func:`puffy`
is a loft whose profile is itself a superellipse: a cushion, pillow, bar of soap or folded cloth
with rounded edges, lying on a (nearly) flat bottom.
"""

from __future__ import annotations

import math

from acrg_bullet.library.parts import Mesh, Vec3, with_visual


def _spow(v: float, e: float) -> float:
    """``|v| ** e`` with the sign of ``v``."""
    return math.copysign(abs(v) ** e, v)


def sweep(rings: list[tuple[float, float, float, float, float]], power: float = 2.0, segments: int = 32,
          xy: tuple[float, float] = (0.0, 0.0), yaw: float = 0.0, caps: bool = True) -> Mesh:
    """Stack of superellipse rings ``(hx, hy, cx, cy, z)``, bottom to top: half-axes, centre, height.

    A ring with ``hx == hy == 0`` closes the mesh there; with ``caps``, open end rings are closed
    by flat discs (leave them open for bands and rims around another solid). The whole stack is
    turned by ``yaw`` about ``xy`` and moved there.
    """
    mesh = _sweep(rings, power, segments, xy, yaw, caps)
    radius = max(max(abs(cx) + hx, abs(cy) + hy) for hx, hy, cx, cy, _ in rings)
    return with_visual(mesh, lambda n: _sweep(rings, power, n, xy, yaw, caps), radius, segments)


def _sweep(rings: list[tuple[float, float, float, float, float]], power: float, segments: int,
           xy: tuple[float, float], yaw: float, caps: bool) -> Mesh:
    e = 2.0 / power
    c, s = math.cos(yaw), math.sin(yaw)
    unit = [(_spow(math.cos(2 * math.pi * k / segments), e), _spow(math.sin(2 * math.pi * k / segments), e))
            for k in range(segments)]

    def place(x: float, y: float, z: float) -> Vec3:
        return (xy[0] + x * c - y * s, xy[1] + x * s + y * c, z)

    verts: list[Vec3] = []
    for hx, hy, cx, cy, z in rings:
        verts += [place(cx + hx * u, cy + hy * v, z) for u, v in unit]
    faces: list[tuple[int, int, int]] = []
    for i in range(len(rings) - 1):
        for k in range(segments):
            a, b = i * segments + k, i * segments + (k + 1) % segments
            faces += [(a, b, b + segments), (a, b + segments, a + segments)]
    for at, flip in ((0, True), (len(rings) - 1, False)):
        hx, hy, cx, cy, z = rings[at]
        if not caps or (hx <= 0 and hy <= 0):
            continue
        centre = len(verts)
        verts.append(place(cx, cy, z))
        for k in range(segments):
            a, b = at * segments + k, at * segments + (k + 1) % segments
            faces.append((centre, b, a) if flip else (centre, a, b))
    return Mesh(tuple(verts), tuple(faces))


def loft(profile: list[tuple[float, float]], hx: float = 1.0, hy: float = 1.0, power: float = 2.0,
         segments: int = 32, z0: float = 0.0, xy: tuple[float, float] = (0.0, 0.0),
         yaw: float = 0.0, caps: bool = True) -> Mesh:
    """Stack of superellipse rings ``|x / a| ** power + |y / b| ** power = 1``, one per profile point.

    Args:
        profile: ``(scale, z)`` points from bottom to top; the ring at a point has half-axes
            ``scale * hx`` and ``scale * hy``; a scale of 0 closes the mesh there.
        hx, hy: half-axes of a ring of scale 1 (``hx == hy == 1``: a lathe with radius ``scale``).
        power: 2 is an ellipse; 4-8 a rounded rectangle.
        segments: points per ring.
        z0: added to every z.
        xy: centre of the rings in the asset frame.
        yaw: rotation of the rings about their centre.
        caps: close open end rings with flat discs (see :func:`sweep`).
    """
    return sweep([(r * hx, r * hy, 0.0, 0.0, z0 + z) for r, z in profile], power, segments, xy, yaw, caps)


def band(r: float, z0: float, z1: float, bulge: float = 0.0, hx: float = 1.0, hy: float = 1.0,
         power: float = 2.0, segments: int = 32, xy: tuple[float, float] = (0.0, 0.0)) -> Mesh:
    """An open band (label, woven strip, rim) of scale ``r`` from ``z0`` to ``z1``, bulging out ``bulge`` midway."""
    prof = [(r, z0), (r + bulge, (z0 + z1) / 2), (r, z1)] if bulge else [(r, z0), (r, z1)]
    return loft(prof, hx, hy, power, segments, 0.0, xy, caps=False)


def puffy(sx: float, sy: float, sz: float, power: float = 4.0, puff: float = 0.5,
          base: float | None = None, z0: float = 0.0, xy: tuple[float, float] = (0.0, 0.0),
          yaw: float = 0.0, rings: int = 12, segments: int = 32) -> Mesh:
    """A soft solid ``sx`` x ``sy`` x ``sz`` (bottom at ``z0``): rounded edges, domed top.

    ``puff`` (0..1) shapes the upper half: small is boxy, 1 an ellipsoid; ``base`` (default
    ``puff``) shapes the lower half: a small value gives a broad, nearly flat bottom to rest on.
    """
    base = puff if base is None else base
    pts = []
    for i in range(rings + 1):
        th = -math.pi / 2 + math.pi * i / rings
        e = puff if th > 0 else base
        r = 0.0 if i in (0, rings) else max(math.cos(th), 0.0) ** e
        pts.append((r, sz * 0.5 * (1 + _spow(math.sin(th), e))))
    return loft(pts, sx / 2, sy / 2, power, segments, z0, xy, yaw)


def puffy_top(sx: float, sy: float, sz: float, x: float, y: float, power: float = 4.0, puff: float = 0.5) -> float:
    """Height of the top of ``puffy(sx, sy, sz, power, puff)`` above its bottom at ``(x, y)`` (from its centre)."""
    rho = (abs(2 * x / sx) ** power + abs(2 * y / sy) ** power) ** (1 / power)
    if rho >= 1:
        return sz / 2
    cos_th = rho ** (1 / puff)
    return sz / 2 * (1 + math.sqrt(max(0.0, 1 - cos_th * cos_th)) ** puff)
