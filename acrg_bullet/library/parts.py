"""Building blocks of the furniture and object library: parts, meshes, surfaces, assets.

An asset is one rigid body made of several primitive *parts* (boxes, cylinders, spheres) and
optional OBJ *meshes* (lathed bowls, lamp shades, rings). Every asset shares one frame
convention, which the room generator relies on:

* origin at the centre of the footprint, on the floor: ``z = 0`` is the asset's lowest point;
* the front faces local ``+y``; the back (the side that goes against a wall) is at ``-y``;
* wall-mounted assets (paintings, switches, windows, doors) have their back face at
  ``y = -depth / 2`` and are lifted to ``mount_height`` by the generator.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from acrg_bullet.roomspec.catalog import SurfaceInfo

RGBA = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]


class Placement(str, enum.Enum):
    """Where an asset goes in a room."""

    FLOOR_WALL = "floor_wall"  # on the floor, back against a wall (fridge, counter, bed)
    FLOOR_FREE = "floor_free"  # on the floor, free-standing (chair, table, floor lamp)
    FLOOR_COVER = "floor_cover"  # flat on the floor, walkable (rug)
    SURFACE = "surface"  # stands on a receptacle surface (toaster, book)
    WALL = "wall"  # hangs on a wall (painting, light switch, window, door)


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh in the asset frame; faces index ``vertices`` from 0.

    ``visual``, when set, is a coarser version of the same surface that the renderers draw
    instead (see :func:`visual_segments`); physics keeps this mesh, so settling is unchanged.
    """

    vertices: tuple[Vec3, ...]
    faces: tuple[tuple[int, int, int], ...]
    visual: Mesh | None = field(default=None, compare=False)

    def transformed(self, fn: Callable[[Vec3], Vec3]) -> Mesh:
        """The mesh (and its visual) with ``fn`` applied to every vertex."""
        visual = self.visual.transformed(fn) if self.visual is not None else None
        return Mesh(tuple(fn(v) for v in self.vertices), self.faces, visual)

    def bounds(self) -> tuple[Vec3, Vec3]:
        xs, ys, zs = zip(*self.vertices)
        return (min(xs), min(ys), min(zs)), (max(xs), max(ys), max(zs))


@dataclass(frozen=True)
class Part:
    """One visual (and, unless ``collide`` is False, collision) element.

    Attributes:
        shape: ``box`` | ``cylinder`` | ``sphere`` | ``mesh``.
        size: box ``(sx, sy, sz)`` full extents; cylinder ``(radius, length)`` along local z;
            sphere ``(radius,)``; mesh ``()`` (the mesh is already in the asset frame).
        xyz: centre of the part in the asset frame (ignored for meshes: use ``(0, 0, 0)``).
        rgba: colour, components in 0..1.
        rpy: roll, pitch, yaw of the part in radians.
        mesh: key into :attr:`AssetSpec.meshes` when ``shape == "mesh"``.
        collide: also a collision element (False for thin decoration such as knobs).
        texture: a texture kind of :mod:`acrg_bullet.library.textures` (boxes and cylinders only),
            or None for a flat colour. A textured part's visual is written as an OBJ with UVs in
            metres (its collision stays the primitive) and ``rgba`` tints the texture.
    """

    shape: str
    size: tuple[float, ...]
    xyz: Vec3
    rgba: RGBA
    rpy: Vec3 = (0.0, 0.0, 0.0)
    mesh: str | None = None
    collide: bool = True
    texture: str | None = None

    def __post_init__(self) -> None:
        want = {"box": 3, "cylinder": 2, "sphere": 1, "mesh": 0}
        if self.shape not in want:
            raise ValueError(f"part shape {self.shape!r}; expected one of {sorted(want)}")
        if len(self.size) != want[self.shape]:
            raise ValueError(f"{self.shape} part needs {want[self.shape]} sizes, got {self.size}")
        if self.shape == "mesh" and not self.mesh:
            raise ValueError("mesh part needs a mesh name")
        if self.texture is not None and self.shape not in ("box", "cylinder"):
            raise ValueError(f"{self.shape} part with texture {self.texture!r}: only boxes and cylinders are textured")

    def corners(self, meshes: dict[str, Mesh]) -> list[Vec3]:
        """Points whose bounding box bounds the part (used for footprints)."""
        if self.shape == "mesh":
            return list(meshes[self.mesh].vertices)  # type: ignore[index]
        if self.shape == "box":
            hx, hy, hz = (s / 2 for s in self.size)
        elif self.shape == "cylinder":
            hx = hy = self.size[0]
            hz = self.size[1] / 2
        else:
            hx = hy = hz = self.size[0]
        pts = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        return [add(self.xyz, rotate_rpy(p, self.rpy)) for p in pts]


@dataclass
class AssetSpec:
    """What an asset builder returns: geometry plus the metadata the generator reads.

    Attributes:
        kind: the category for the 22 targets (``"Toaster"``), else a furniture kind
            (``"CounterCabinet"``).
        variant: 0-based variant number; the asset id is ``f"{kind}_{variant}"``.
        placement: where it goes (:class:`Placement`).
        parts: the primitive parts.
        meshes: named meshes referenced by mesh parts.
        surfaces: receptacle surfaces (empty for non-receptacles).
        anchors: fixed mount points for child objects, by child kind, in the asset frame,
            e.g. a stove's ``{"StoveBurner": [(x, y, z), ...]}`` or a vanity's ``{"Sink": ...}``.
        mount_height: for WALL assets, the height of the asset's bottom above the floor.
        mass: kg, used when a SURFACE object is dropped and settled by physics.
        tags: free labels the generator may filter on (``"kitchen"``, ``"bathroom"``).
    """

    kind: str
    variant: int
    placement: Placement
    parts: list[Part]
    meshes: dict[str, Mesh] = field(default_factory=dict)
    surfaces: list[SurfaceInfo] = field(default_factory=list)
    anchors: dict[str, list[Vec3]] = field(default_factory=dict)
    mount_height: float = 0.0
    mass: float = 1.0
    tags: tuple[str, ...] = ()

    @property
    def asset_id(self) -> str:
        return f"{self.kind}_{self.variant}"

    def bounds(self) -> tuple[Vec3, Vec3]:
        """Axis-aligned bounds of all parts in the asset frame."""
        pts = [c for part in self.parts for c in part.corners(self.meshes)]
        xs, ys, zs = zip(*pts)
        return (min(xs), min(ys), min(zs)), (max(xs), max(ys), max(zs))


# --- mesh helpers -------------------------------------------------------------------------

# TinyRenderer transforms every triangle of every body for every frame (it has no culling), so
# the renderers draw round shapes with as few segments as keep them round at our frame sizes: a
# chord of at most VISUAL_CHORD (3 cm: on a 4 cm cup the facets are 3 mm off the circle, under a
# pixel at 1 m in a 300 px frame). Collision shapes keep the builders' segment counts.
VISUAL_CHORD = 0.03
MIN_VISUAL_SEGMENTS = 8


def visual_segments(radius: float, segments: int) -> int:
    """Segments that the renderers draw a circle of ``radius`` with: a multiple of 4, 8 to ``segments``."""
    need = 4 * math.ceil(2 * math.pi * radius / (4 * VISUAL_CHORD))
    return min(segments, max(MIN_VISUAL_SEGMENTS, need))


def with_visual(mesh: Mesh, make, radius: float, segments: int) -> Mesh:
    """``mesh`` with the visual that ``make(n)`` builds with :func:`visual_segments` segments, when coarser."""
    n = visual_segments(radius, segments)
    return Mesh(mesh.vertices, mesh.faces, make(n)) if n < segments else mesh


def lathe(profile: list[tuple[float, float]], segments: int = 24, z0: float = 0.0,
          xy: tuple[float, float] = (0.0, 0.0)) -> Mesh:
    """Surface of revolution about the z axis, with a coarser visual (:func:`visual_segments`).

    Args:
        profile: ``(radius, z)`` points from bottom to top; a radius of 0 closes the mesh there.
        segments: number of steps around the axis.
        z0: added to every z.
        xy: centre of the axis in the asset frame.
    """
    mesh = _lathe(profile, segments, z0, xy)
    return with_visual(mesh, lambda n: _lathe(profile, n, z0, xy), max(r for r, _ in profile), segments)


def _lathe(profile: list[tuple[float, float]], segments: int, z0: float, xy: tuple[float, float]) -> Mesh:
    verts: list[Vec3] = []
    for r, z in profile:
        for k in range(segments):
            a = 2 * math.pi * k / segments
            verts.append((xy[0] + r * math.cos(a), xy[1] + r * math.sin(a), z0 + z))
    faces: list[tuple[int, int, int]] = []
    for i in range(len(profile) - 1):
        for k in range(segments):
            a, b = i * segments + k, i * segments + (k + 1) % segments
            c, d = a + segments, b + segments
            faces += [(a, b, d), (a, d, c)]
    # caps so that a closed profile renders solid from every side
    for ring, flip in ((0, True), (len(profile) - 1, False)):
        r, z = profile[ring]
        if r <= 0:
            continue
        centre = len(verts)
        verts.append((xy[0], xy[1], z0 + z))
        for k in range(segments):
            a, b = ring * segments + k, ring * segments + (k + 1) % segments
            faces.append((centre, b, a) if flip else (centre, a, b))
    return Mesh(tuple(verts), tuple(faces))


def torus(major: float, minor: float, z: float, segments: int = 24, sides: int = 8,
          xy: tuple[float, float] = (0.0, 0.0)) -> Mesh:
    """A ring (burner ring, handle loop) lying in the horizontal plane at height ``z``, with a coarser visual."""
    mesh = _torus(major, minor, z, segments, sides, xy)
    n = visual_segments(major + minor, segments)
    k = min(sides, visual_segments(minor, sides))
    return Mesh(mesh.vertices, mesh.faces, _torus(major, minor, z, n, k, xy)) if (n, k) != (segments, sides) else mesh


def _torus(major: float, minor: float, z: float, segments: int, sides: int, xy: tuple[float, float]) -> Mesh:
    verts: list[Vec3] = []
    for i in range(segments):
        a = 2 * math.pi * i / segments
        for j in range(sides):
            b = 2 * math.pi * j / sides
            r = major + minor * math.cos(b)
            verts.append((xy[0] + r * math.cos(a), xy[1] + r * math.sin(a), z + minor * math.sin(b)))
    faces: list[tuple[int, int, int]] = []
    for i in range(segments):
        for j in range(sides):
            a = i * sides + j
            b = ((i + 1) % segments) * sides + j
            c = ((i + 1) % segments) * sides + (j + 1) % sides
            d = i * sides + (j + 1) % sides
            faces += [(a, b, c), (a, c, d)]
    return Mesh(tuple(verts), tuple(faces))


def extent_box(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float, rgba: RGBA,
               collide: bool = True, rpy: Vec3 = (0.0, 0.0, 0.0), texture: str | None = None) -> Part:
    """A box part given by its extents (rotated by ``rpy`` about its centre)."""
    return Part("box", (x1 - x0, y1 - y0, z1 - z0), ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2), rgba,
                rpy=rpy, collide=collide, texture=texture)


def rotate_rpy(p: Vec3, rpy: Vec3) -> Vec3:
    """Rotate ``p`` by URDF roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    x, y, z = p
    r, pt, yw = rpy
    # roll about x
    y, z = y * math.cos(r) - z * math.sin(r), y * math.sin(r) + z * math.cos(r)
    # pitch about y
    x, z = x * math.cos(pt) + z * math.sin(pt), -x * math.sin(pt) + z * math.cos(pt)
    # yaw about z
    x, y = x * math.cos(yw) - y * math.sin(yw), x * math.sin(yw) + y * math.cos(yw)
    return (x, y, z)


def add(a: Vec3, b: Vec3) -> Vec3:
    """The sum of two vectors."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def variant_rng(kind: str, variant: int) -> np.random.Generator:
    """Deterministic random numbers for one variant of one kind (the library is rebuilt byte for byte)."""
    return np.random.default_rng(sum(ord(ch) * (i + 1) for i, ch in enumerate(kind)) * 100 + variant)
