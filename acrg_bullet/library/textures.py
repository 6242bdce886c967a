"""Procedural surface textures: wood, tiles, marble, fabric, carpet, plaster and brushed metal.

``acrg-bench build-assets`` writes each texture of :data:`TEXTURES` to ``assets/textures/<name>.tga``
(:func:`texture_files`). A texture is a neutral grey pattern whose dominant level is white: the
colour comes from the tint it is multiplied by (a part's ``rgba`` in its URDF, a room material's
colour in :mod:`acrg_bullet.sim.world`), so one file serves every colour of its kind. Each texture
is square, tileable (every pattern is periodic) and has a physical size, :attr:`Texture.metres`:
meshes carry UVs in metres divided by it, so wood grain and tiles have the same size everywhere.

**Design rule: textures are calm.** TinyRenderer samples the nearest texel with no filtering, so
any texel-level detail becomes per-pixel noise that no lossless codec compresses, and the paper
preset's caches (360,944 states at 300 px) must stay under 12 GB. So every texture here is a few
flat grey levels (at most :data:`MAX_LEVELS`) in broad, low-contrast shapes: planks, large tiles
with thin grout, soft veins, gentle mottling, broad streaks, never texel-level speckle or a fine
weave. ``tests/test_textures.py`` checks the levels, the contrast and how often neighbouring texels
differ; ``bench/speed/frames.py`` measures what it costs per cached frame (and
``tests/test_render.py`` bounds that on committed rooms).

**Byte-reproducible.** Randomness comes only from PCG64's raw 64-bit words (bit generator streams
are stable by NumPy policy; ``Generator`` methods are not), and the arithmetic is elementwise
``+ - * / floor abs min max`` only (no transcendental functions, whose SIMD paths differ in the last
bit between CPUs and NumPy builds, and no reductions). The files are uncompressed TGA, whose bytes
are a pure function of the pixels (PNG bytes depend on the zlib build); both PyBullet renderers
read TGA.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

TEXTURE_PX = 128  # TinyRenderer keeps a copy per textured visual: 128 px is 48 KB each
MAX_LEVELS = 4  # grey levels per texture
MIN_LEVEL = 0.78  # darkest level (grout): the contrast stays low

# texture names, for the builders
WOOD = "wood"  # furniture boards: broad grain along u
WOOD_FLOOR = "wood_floor"  # floor boards with seams and staggered ends
TILES = "tiles"  # large floor tiles, thin grout
WALL_TILES = "wall_tiles"  # smaller wall tiles in offset rows
MARBLE = "marble"  # soft veins: counter tops, stone floors
SLATE = "slate"  # large stone flags with mottling
FABRIC = "fabric"  # upholstery: a faint broad twill and heather
CARPET = "carpet"  # mottled pile
PLASTER = "plaster"  # painted walls and ceilings: the calmest
METAL = "metal"  # brushed steel: broad streaks along u


@dataclass(frozen=True)
class Texture:
    """One texture kind.

    Attributes:
        name: file stem, ``assets/textures/<name>.tga``.
        metres: side of one repeat of the texture, in metres.
        make: ``seed -> (TEXTURE_PX, TEXTURE_PX)`` grey levels in ``[MIN_LEVEL, 1]``; row 0 is the
            top of the image, ``v = 1`` (OBJ texture coordinates grow upwards).
        seed: the seed it is made with.
    """

    name: str
    metres: float
    make: Callable[[int], np.ndarray]
    seed: int

    @property
    def uv_per_metre(self) -> float:
        return 1.0 / self.metres


# --- reproducible noise ----------------------------------------------------------------------------

def _uniform(seed: int, n: int) -> np.ndarray:
    """``n`` floats in [0, 1) from PCG64 raw words (their 53 high bits, exactly)."""
    raw = np.random.PCG64(seed).random_raw(n)
    return (raw >> np.uint64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def _smooth(t: np.ndarray) -> np.ndarray:
    return t * t * (3.0 - 2.0 * t)


def value_noise(seed: int, cells_x: int, cells_y: int, n: int = TEXTURE_PX) -> np.ndarray:
    """Periodic value noise in [0, 1] on an ``n x n`` image with a ``cells_x x cells_y`` lattice."""
    lat = _uniform(seed, cells_x * cells_y).reshape(cells_y, cells_x)
    y = (np.arange(n, dtype=np.float64) + 0.5) * (cells_y / n)
    x = (np.arange(n, dtype=np.float64) + 0.5) * (cells_x / n)
    y0, x0 = np.floor(y).astype(np.int64), np.floor(x).astype(np.int64)
    ty, tx = _smooth(y - y0)[:, None], _smooth(x - x0)[None, :]
    y0, x0 = y0 % cells_y, x0 % cells_x
    y1, x1 = (y0 + 1) % cells_y, (x0 + 1) % cells_x
    top = lat[y0][:, x0] + (lat[y0][:, x1] - lat[y0][:, x0]) * tx
    bot = lat[y1][:, x0] + (lat[y1][:, x1] - lat[y1][:, x0]) * tx
    return top + (bot - top) * ty


def fbm(seed: int, cells_x: int, cells_y: int, octaves: int = 2, n: int = TEXTURE_PX) -> np.ndarray:
    """Two or three octaves of :func:`value_noise`, weights 2/3, 1/3 (..), in [0, 1]."""
    out = np.zeros((n, n))
    w, total = 1.0, 0.0
    for o in range(octaves):
        out = out + w * value_noise(seed * 131 + o, min(cells_x << o, n), min(cells_y << o, n), n)
        total += w
        w *= 0.5
    return out / total


def _tri(x: np.ndarray) -> np.ndarray:
    """Triangle wave of period 1 in [0, 1] (a sine without transcendental functions)."""
    f = x - np.floor(x)
    return 1.0 - np.abs(2.0 * f - 1.0)


def _grid(n: int = TEXTURE_PX) -> tuple[np.ndarray, np.ndarray]:
    """Texel centres ``(u, v)`` in [0, 1), u along columns, v along rows (row 0 at the top, v ~ 1)."""
    u = (np.arange(n, dtype=np.float64) + 0.5) / n
    return np.broadcast_to(u[None, :], (n, n)), np.broadcast_to(1.0 - u[:, None], (n, n))


def _levels(t: np.ndarray, cuts: tuple[float, ...], values: tuple[float, ...]) -> np.ndarray:
    """Posterise ``t``: ``values[0]`` below ``cuts[0]``, ``values[1]`` up to ``cuts[1]``, and so on."""
    out = np.full(t.shape, values[0])
    for c, v in zip(cuts, values[1:]):
        out = np.where(t >= c, v, out)
    return out


# --- the textures ---------------------------------------------------------------------------------

def wood(seed: int) -> np.ndarray:
    """Boards seen along their length: a few broad, wavy growth rings along u."""
    u, v = _grid()
    warp = fbm(seed, 2, 4)
    rings = _tri(v * 5.0 + warp * 1.6)
    return _levels(rings, (0.62, 0.84), (1.0, 0.94, 0.88))


def wood_floor(seed: int) -> np.ndarray:
    """Eight planks across v, each with its own tone, broad grain, a seam and a staggered end joint."""
    n = TEXTURE_PX
    planks = 8
    u, v = _grid()
    row = np.floor(v * planks).astype(np.int64)
    tone = _levels(_uniform(seed, planks)[row], (0.5,), (1.0, 0.96))
    grain = _tri((v * planks - row) * 1.0 + fbm(seed + 1, 2, 8) * 1.5)
    k = np.where(grain > 0.8, 0.93, tone)
    ends = _uniform(seed + 2, planks)[row]
    seam = (np.arange(n)[:, None] % (n // planks)) == 0
    end = np.abs(u - ends - np.floor(u - ends + 0.5)) < 0.5 / n
    return np.where(seam | end, 0.8, k)


def tiles(seed: int) -> np.ndarray:
    """Two by two large square tiles, one texel of grout, two tile tones."""
    n = TEXTURE_PX
    i = np.arange(n)
    grout = ((i[:, None] % (n // 2)) == 0) | ((i[None, :] % (n // 2)) == 0)
    tile = (i[:, None] // (n // 2)) * 2 + (i[None, :] // (n // 2))
    tone = _levels(_uniform(seed, 4)[tile], (0.5,), (1.0, 0.965))
    return np.where(grout, 0.8, tone)


def wall_tiles(seed: int) -> np.ndarray:
    """Two columns by four rows of tiles, every other row offset by half a tile, thin grout."""
    n = TEXTURE_PX
    i = np.arange(n)
    h = n // 4
    row = i[:, None] // h
    shift = (row % 2) * (n // 4)
    col = ((i[None, :] + shift) % n) // (n // 2)
    grout = ((i[:, None] % h) == 0) | (((i[None, :] + shift) % (n // 2)) == 0)
    tone = _levels(_uniform(seed, 8)[row * 2 + col], (0.6,), (1.0, 0.97))
    return np.where(grout, 0.82, tone)


def marble(seed: int) -> np.ndarray:
    """A light stone with a few soft, wandering veins and broad clouds."""
    u, v = _grid()
    t = _tri(u * 2.0 + v * 1.0 + fbm(seed, 3, 3, 3) * 1.8)
    cloud = fbm(seed + 7, 2, 2)
    k = _levels(cloud, (0.62,), (1.0, 0.965))
    return np.where(t > 0.955, 0.86, np.where(t > 0.9, 0.93, k))


def slate(seed: int) -> np.ndarray:
    """Two by two stone flags, each mottled in two tones, thin joints."""
    n = TEXTURE_PX
    i = np.arange(n)
    joint = ((i[:, None] % (n // 2)) == 0) | ((i[None, :] % (n // 2)) == 0)
    mottle = fbm(seed, 4, 4)
    k = _levels(mottle, (0.45, 0.66), (1.0, 0.955, 0.92))
    return np.where(joint, 0.8, k)


def fabric(seed: int) -> np.ndarray:
    """Upholstery: a faint broad diagonal twill (10 cm period) over soft heather."""
    u, v = _grid()
    twill = _tri((u + v) * 4.0)
    heather = fbm(seed, 3, 3)
    k = _levels(heather, (0.6,), (1.0, 0.965))
    return np.where(twill > 0.8, k - 0.035, k)


def carpet(seed: int) -> np.ndarray:
    """Pile: soft mottling in three close levels."""
    m = fbm(seed, 5, 5)
    return _levels(m, (0.42, 0.64), (1.0, 0.965, 0.935))


def plaster(seed: int) -> np.ndarray:
    """Painted plaster: broad, very gentle mottling in two levels."""
    m = fbm(seed, 3, 3)
    return _levels(m, (0.6,), (1.0, 0.975))


def metal(seed: int) -> np.ndarray:
    """Brushed steel: streaks running the whole width along u, a few texels high, and one broad sheen band."""
    u, v = _grid()
    streak = value_noise(seed, 1, 12)
    sheen = _tri(v + fbm(seed + 3, 1, 2) * 0.3)
    k = _levels(streak, (0.6,), (1.0, 0.965))
    return np.where(sheen > 0.8, k - 0.04, k)


TEXTURES: dict[str, Texture] = {t.name: t for t in (
    Texture(WOOD, 0.8, wood, 11),
    Texture(WOOD_FLOOR, 1.6, wood_floor, 12),
    Texture(TILES, 1.2, tiles, 13),
    Texture(WALL_TILES, 0.6, wall_tiles, 14),
    Texture(MARBLE, 1.0, marble, 15),
    Texture(SLATE, 1.6, slate, 16),
    Texture(FABRIC, 0.4, fabric, 17),
    Texture(CARPET, 1.5, carpet, 18),
    Texture(PLASTER, 2.5, plaster, 19),
    Texture(METAL, 0.6, metal, 20),
)}


def texture_levels(name: str) -> np.ndarray:
    """The grey levels of texture ``name``, ``(TEXTURE_PX, TEXTURE_PX)`` floats in ``[MIN_LEVEL, 1]``."""
    t = TEXTURES[name]
    return np.clip(t.make(t.seed), 0.0, 1.0)


def texture_pixels(name: str) -> np.ndarray:
    """The RGB pixels of texture ``name`` (grey), ``uint8 (TEXTURE_PX, TEXTURE_PX, 3)``, row 0 at the top."""
    g = np.floor(texture_levels(name) * 255.0 + 0.5).astype(np.uint8)
    return np.repeat(g[..., None], 3, axis=2)


def tga_bytes(rgb: np.ndarray) -> bytes:
    """Uncompressed 24-bit TGA with a top-left origin: a pure function of the pixels."""
    h, w, _ = rgb.shape
    header = bytes([0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, w & 255, w >> 8, h & 255, h >> 8, 24, 0x20])
    return header + np.ascontiguousarray(rgb[..., ::-1]).tobytes()


def texture_file(name: str) -> str:
    """Path of texture ``name`` relative to the asset library root."""
    return f"textures/{name}.tga"


def texture_files() -> dict[str, bytes]:
    """Relative path -> bytes of every texture file."""
    return {texture_file(name): tga_bytes(texture_pixels(name)) for name in sorted(TEXTURES)}


# --- UV-mapped meshes: textured parts and room surfaces ---------------------------------------

def _f(x: float) -> str:
    s = f"{x:.4f}"
    return "0.0000" if s == "-0.0000" else s


# faces of a box: outward normal, then the two in-plane axes (a, b) with a x b = normal
_BOX_FACES = (
    ((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, -1, 0), (0, 0, 1)),
    ((0, 1, 0), (-1, 0, 0), (0, 0, 1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (1, 0, 0), (0, -1, 0)),
)


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _obj(name: str, material: str | None, verts: list, uvs: list, normals: list,
         faces: list[tuple[tuple[int, int, int], ...]]) -> str:
    """OBJ text; ``faces`` are triangles of ``(vertex, uv, normal)`` indices from 0."""
    out = [f"# acrg-bench textured mesh {name}"]
    if material is not None:
        out += ["mtllib textures.mtl", f"usemtl {material}"]
    out += [f"v {_f(x)} {_f(y)} {_f(z)}" for x, y, z in verts]
    out += [f"vt {_f(u)} {_f(v)}" for u, v in uvs]
    out += [f"vn {_f(x)} {_f(y)} {_f(z)}" for x, y, z in normals]
    out += ["f " + " ".join(f"{a + 1}/{b + 1}/{c + 1}" for a, b, c in tri) for tri in faces]
    return "\n".join(out) + "\n"


def uv_box_obj(name: str, half: tuple[float, float, float], uv_per_metre: float, material: str | None = None,
               origin: tuple[float, float, float] = (0.0, 0.0, 0.0), phase: tuple[float, float] = (0.0, 0.0),
               grain: str = "long") -> str:
    """A box centred on the origin as 12 triangles with texture coordinates in metres.

    Each face's UVs are its vertices' coordinates ``+ origin`` along two in-plane axes, times
    ``uv_per_metre``, plus ``phase`` (in repeats). ``grain="long"`` runs u along the longer side of
    each face (wood grain along a board); ``grain="world"`` runs u along x on faces facing z and y,
    and along y on faces facing x, with v up on vertical faces (walls, floors and ceilings that
    line up across pieces). ``material`` names the ``textures.mtl`` material (None: no mtl, the
    texture is set by the loader).
    """
    if grain not in ("long", "world"):
        raise ValueError(f"grain {grain!r}: expected 'long' or 'world'")
    verts, uvs, normals, faces = [], [], [], []
    for n, a, b in _BOX_FACES:
        c = tuple(n[k] * half[k] for k in range(3))
        ea, eb = abs(_dot(a, half)), abs(_dot(b, half))
        ua = ea >= eb if grain == "long" else True  # "world": a is horizontal, and x on faces facing z
        base = len(verts)
        normals.append(tuple(float(v) for v in n))
        for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            q = tuple(c[k] + sa * a[k] * ea + sb * b[k] * eb for k in range(3))
            verts.append(q)
            w = tuple(q[k] + origin[k] for k in range(3))
            ca, cb = _dot(w, tuple(abs(x) for x in a)), _dot(w, tuple(abs(x) for x in b))
            u, v = (ca, cb) if ua else (cb, ca)
            uvs.append((u * uv_per_metre + phase[0], v * uv_per_metre + phase[1]))
        k = len(normals) - 1
        faces += [((base, base, k), (base + 1, base + 1, k), (base + 2, base + 2, k)),
                  ((base, base, k), (base + 2, base + 2, k), (base + 3, base + 3, k))]
    return _obj(name, material, verts, uvs, normals, faces)


def uv_cylinder_obj(name: str, radius: float, length: float, uv_per_metre: float, material: str | None = None,
                    phase: tuple[float, float] = (0.0, 0.0), segments: int = 32) -> str:
    """A closed cylinder along z, centred on the origin, with UVs in metres: arc length and z on
    the side, x and y on the caps."""
    verts, uvs, normals, faces = [], [], [], []
    h = length / 2
    for k in range(segments + 1):  # the seam vertex is repeated for its own u
        ang = 2 * math.pi * k / segments
        c, s = math.cos(ang), math.sin(ang)
        normals.append((c, s, 0.0))
        for z in (-h, h):
            verts.append((radius * c, radius * s, z))
            uvs.append((radius * ang * uv_per_metre + phase[0], z * uv_per_metre + phase[1]))
    for k in range(segments):
        a, b, c_, d = 2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1
        faces += [((a, a, k), (b, b, k + 1), (c_, c_, k + 1)), ((a, a, k), (c_, c_, k + 1), (d, d, k))]
    for z, nz in ((-h, -1.0), (h, 1.0)):
        normals.append((0.0, 0.0, nz))
        nk = len(normals) - 1
        centre = len(verts)
        verts.append((0.0, 0.0, z))
        uvs.append((phase[0], phase[1]))
        ring = []
        for k in range(segments):
            ang = 2 * math.pi * k / segments
            x, y = radius * math.cos(ang), radius * math.sin(ang)
            ring.append(len(verts))
            verts.append((x, y, z))
            uvs.append((x * uv_per_metre + phase[0], y * uv_per_metre + phase[1]))
        for k in range(segments):
            a, b = ring[k], ring[(k + 1) % segments]
            tri = (centre, a, b) if nz > 0 else (centre, b, a)
            faces.append(tuple((i, i, nk) for i in tri))
    return _obj(name, material, verts, uvs, normals, faces)


def uv_sphere_obj(name: str, radius: float, segments: int = 16) -> str:
    """A sphere centred on the origin, ``segments`` around and ``segments // 2`` from pole to pole,
    with smooth normals (no texture: its UVs are longitude and latitude)."""
    rings = max(segments // 2, 2)
    verts, uvs, normals, faces = [], [], [], []
    for i in range(rings + 1):
        th = math.pi * i / rings
        for k in range(segments + 1):
            ph = 2 * math.pi * k / segments
            n = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
            verts.append(tuple(radius * c for c in n))
            normals.append(n)
            uvs.append((k / segments, 1 - i / rings))
    row = segments + 1
    for i in range(rings):
        for k in range(segments):
            a, b, c, d = i * row + k, i * row + k + 1, (i + 1) * row + k + 1, (i + 1) * row + k
            if i > 0:
                faces.append(((a, a, a), (d, d, d), (b, b, b)))
            if i < rings - 1:
                faces.append(((b, b, b), (d, d, d), (c, c, c)))
    return _obj(name, None, verts, uvs, normals, faces)


def mtl_text(names: list[str], texture_dir: str = "../../textures") -> str:
    """A ``textures.mtl`` with one material per texture name, its ``map_Kd`` relative to the OBJ's folder
    (PyBullet resolves it from there, not from the mtl's)."""
    out = ["# acrg-bench texture materials; written by acrg-bench build-assets"]
    for n in sorted(set(names)):
        out += [f"newmtl {n}", "Ka 1 1 1", "Kd 1 1 1", "Ks 0 0 0", f"map_Kd {texture_dir}/{n}.tga"]
    return "\n".join(out) + "\n"
