"""Frustum culling for TinyRenderer: a frame skips the bodies that none of its pixels can show.

TinyRenderer has no culling of its own: every frame runs the vertex stage over every triangle of
every visual in the client, though a 100 degree camera in a room sees about 40 % of the bodies
(Kitchen_01: 31 of 52 bodies lie wholly outside a frame, on average). It does skip a visual whose
colour has alpha 0, before touching its triangles. So :class:`FrustumCuller` gives the bodies that
lie wholly outside the frame's view alpha 0 for that frame, and their colours back after it
(see docs/rendering.md for what that saves).

Why the frames stay byte-identical. TinyRenderer writes a pixel only from a triangle that covers
the pixel's sample point, and its sample points lie inside the view frustum's four side planes
(normalised x and y in [-1, 1)); a triangle with all three vertices behind the eye is dropped,
and clipping at the near plane only makes points between a triangle's vertices. So a body whose
visual vertices all lie strictly outside one side plane, or all behind the eye, writes no pixel,
depth or mask value, and a frame without it is the same frame. The culler tests a box around each
body's visuals, widened by :data:`MARGIN` (2 cm: PyBullet pads its box primitives by a millimetre,
and float32 rounding is far below that): a body is culled only when all eight corners of its box
are outside one plane. Bodies it cannot bound (several links, a plane, an unknown mesh format) are
always drawn.

PyBullet facts this relies on (pybullet 3.2.7, checked by ``tests/test_culling.py``):

* ``changeVisualShape(body, link, rgbaColor=...)`` without ``shapeIndex`` sets every visual of the
  link; with ``shapeIndex=k`` only visual ``k``, so each visual's own colour can be put back exactly
  (the colours are read as float32 values, which round-trip);
* ``getVisualShapeData`` reports, after a per-visual change, that one colour for every visual of
  the link (the renderer still draws each with its own). The culler reads a body's colours the
  first time it sees it, before it changes any, and keeps them; code that reads visual data of a
  culled client afterwards sees such colours. Bodies recoloured per visual before the culler sees
  them cannot be culled correctly, since PyBullet no longer reports their colours: recolour a whole
  link (no ``shapeIndex``), as :func:`acrg_bullet.sim.world.load_room` does.

Between frames every body has its own colours again: the culler only changes them inside
:meth:`FrustumCuller.hidden`. Since PyBullet misreports the colours afterwards, a second culler on
a client the first one recoloured culls nothing (:func:`acrg_bullet.sim.client.recoloured`).
Bodies may be added and moved between frames (each frame reads the base poses); removing bodies
and reusing their ids in one client is not supported.
"""

from __future__ import annotations

import contextlib
import os
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as p

from acrg_bullet.sim.client import mark_recoloured, recoloured

MARGIN = 0.02  # metres added on every side of a body's visual box
_HIDDEN = (0.0, 0.0, 0.0, 0.0)
_UNIT_BOX = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=np.float64)
_mesh_bounds: dict[tuple[str, int, int], tuple[np.ndarray, np.ndarray] | None] = {}


def obj_bounds(path: str) -> tuple[np.ndarray, np.ndarray] | None:
    """Lowest and highest vertex of an OBJ file (None for another format or no vertices), once per file version."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    key = (path, st.st_mtime_ns, st.st_size)
    if key not in _mesh_bounds:
        _mesh_bounds[key] = _read_obj_bounds(Path(path)) if path.lower().endswith(".obj") else None
    return _mesh_bounds[key]


def _read_obj_bounds(path: Path) -> tuple[np.ndarray, np.ndarray] | None:
    rows = [line.split()[1:4] for line in path.read_text(errors="replace").splitlines() if line.startswith("v ")]
    if not rows:
        return None
    v = np.array(rows, dtype=np.float64)
    return v.min(axis=0), v.max(axis=0)


def _rotation(quat: Sequence[float]) -> np.ndarray:
    return np.array(p.getMatrixFromQuaternion(quat), dtype=np.float64).reshape(3, 3)


def _shape_half_box(shape: tuple) -> tuple[np.ndarray, np.ndarray] | None:
    """Centre and half extents, in the visual's own frame, of one ``getVisualShapeData`` row (None: unbounded)."""
    geom, dims, mesh = shape[2], np.asarray(shape[3], dtype=np.float64), shape[4].decode(errors="replace")
    if geom == p.GEOM_BOX:
        return np.zeros(3), dims / 2
    if geom == p.GEOM_SPHERE:
        return np.zeros(3), np.full(3, dims[0])
    if geom in (p.GEOM_CYLINDER, p.GEOM_CAPSULE):  # dims: length, radius; along z
        return np.zeros(3), np.array([dims[1], dims[1], dims[0] / 2 + dims[1]])
    if geom == p.GEOM_MESH:
        bounds = obj_bounds(mesh)
        if bounds is None:
            return None
        lo, hi = np.minimum(bounds[0] * dims, bounds[1] * dims), np.maximum(bounds[0] * dims, bounds[1] * dims)
        return (lo + hi) / 2, (hi - lo) / 2
    return None  # a plane, or a type this code does not know


@dataclass
class _Body:
    """A cullable body: its visuals' box in its base (centre of mass) frame, colours to restore, last pose."""

    uid: int
    local: np.ndarray  # (8, 3) corners in the base frame, MARGIN included
    colours: tuple[tuple[int, int, tuple[float, ...]], ...]  # (link, shape index or -1, rgba) calls to restore
    pose: tuple = ()


def _bound_body(client: int, uid: int) -> _Body | None:
    """The body's box and colours, or None when it cannot be bounded (it is then always drawn)."""
    if p.getNumJoints(uid, physicsClientId=client) != 0:
        return None
    shapes = p.getVisualShapeData(uid, physicsClientId=client)
    if not shapes:
        return None
    dyn = p.getDynamicsInfo(uid, -1, physicsClientId=client)
    # visual frames are given in the link frame; the base pose PyBullet reports is the inertial frame's
    to_base = p.invertTransform(dyn[3], dyn[4])
    corners = []
    for s in shapes:
        box = _shape_half_box(s)
        if box is None:
            return None
        pos, orn = p.multiplyTransforms(to_base[0], to_base[1], s[5], s[6])
        corners.append((box[0] + _UNIT_BOX * box[1]) @ _rotation(orn).T + np.asarray(pos))
    pts = np.concatenate(corners)
    lo, hi = pts.min(axis=0) - MARGIN, pts.max(axis=0) + MARGIN
    local = (lo + hi) / 2 + _UNIT_BOX * (hi - lo) / 2
    return _Body(uid, local, _restore_calls(shapes))


def _restore_calls(shapes: Sequence[tuple]) -> tuple[tuple[int, int, tuple[float, ...]], ...]:
    """``(link, shape index, rgba)`` calls that give every visual its colour back: per link, its most
    common colour for all its visuals at once (shape index -1), then each visual of another colour."""
    calls: list[tuple[int, int, tuple[float, ...]]] = []
    for link in sorted({int(s[1]) for s in shapes}):
        own = [(k, tuple(float(c) for c in s[7])) for k, s in enumerate(shapes) if int(s[1]) == link]
        common = Counter(rgba for _, rgba in own).most_common(1)[0][0]
        calls.append((link, -1, common))
        calls += [(link, k, rgba) for k, rgba in own if rgba != common]
    return tuple(calls)


def outside(corners: np.ndarray, clip_from_world: np.ndarray) -> np.ndarray:
    """Per box of ``corners`` (B, 8, 4: homogeneous world points), whether all its corners lie outside one
    side plane of the frustum or behind the eye (``clip_from_world``: projection times view)."""
    c = corners @ clip_from_world.T
    x, y, w = c[..., 0], c[..., 1], c[..., 3]
    return ((x > w).all(1) | (x < -w).all(1) | (y > w).all(1) | (y < -w).all(1) | (w < 0).all(1))


class FrustumCuller:
    """The bodies of one client, boxed, and the per-frame hiding of those outside the view."""

    def __init__(self, client: int):
        self.client = client
        # where another culler already recoloured visuals, PyBullet reports wrong colours to restore:
        # this one then culls nothing (the frames stay right, only slower)
        self.enabled = not recoloured(client)
        self._known: dict[int, _Body | None] = {}  # uid -> box (None: always drawn)
        self._bodies: list[_Body] = []  # the cullable ones, in the row order of _corners
        self._corners = np.zeros((0, 8, 4))  # homogeneous world corners of each cullable body
        self.last_culled = 0  # bodies hidden in the last frame (for benchmarks and tests)

    def _refresh(self) -> None:
        """Box the bodies not seen yet, and move the boxes of the bodies that moved."""
        n = p.getNumBodies(physicsClientId=self.client)
        if n != len(self._known):
            uids = [p.getBodyUniqueId(i, physicsClientId=self.client) for i in range(n)]
            self._known = {u: self._known[u] if u in self._known else _bound_body(self.client, u) for u in uids}
            self._bodies = [b for b in self._known.values() if b is not None]
            self._corners = np.zeros((len(self._bodies), 8, 4))
            self._corners[..., 3] = 1.0
            for b in self._bodies:
                b.pose = ()  # rows moved: place every box again
        for row, b in enumerate(self._bodies):
            pose = p.getBasePositionAndOrientation(b.uid, physicsClientId=self.client)
            if pose != b.pose:
                b.pose = pose
                self._corners[row, :, :3] = b.local @ _rotation(pose[1]).T + np.asarray(pose[0])

    def culled(self, view: Sequence[float], projection: Sequence[float]) -> list[_Body]:
        """The bodies wholly outside the frame of ``view`` and ``projection`` (PyBullet's column-major lists)."""
        self._refresh()
        if not self._bodies:
            return []
        clip_from_world = np.asarray(projection, dtype=np.float64).reshape(4, 4).T @ \
            np.asarray(view, dtype=np.float64).reshape(4, 4).T
        return [self._bodies[k] for k in np.flatnonzero(outside(self._corners, clip_from_world))]

    @contextlib.contextmanager
    def hidden(self, view: Sequence[float], projection: Sequence[float]) -> Iterator[None]:
        """Within: the bodies outside the frame have alpha 0; after it (even on an error), their own colours."""
        hide = self.culled(view, projection) if self.enabled else []
        self.last_culled = len(hide)
        c = self.client
        if hide:
            mark_recoloured(c)
        try:
            for b in hide:
                p.changeVisualShape(b.uid, -1, rgbaColor=_HIDDEN, physicsClientId=c)
            yield
        finally:
            for b in hide:
                for link, k, rgba in b.colours:
                    p.changeVisualShape(b.uid, link, shapeIndex=k, rgbaColor=rgba, physicsClientId=c)
