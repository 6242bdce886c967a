"""Load a room spec into PyBullet: walls with the door opening, floor, ceiling and every body.

Structural bodies get the names ``Floor``, ``Ceiling`` and ``Wall_<edge>_<piece>``; everything
else is loaded from its URDF, fixed at its stored pose unless it is asked to be dynamic (the
generator settles small objects that way). :func:`connect` (from :mod:`acrg_bullet.sim.client`)
makes the client to load into.

Surfaces. Each structural piece is a box collision shape; its visual is the room material's
texture (:data:`acrg_bullet.roomspec.materials.MATERIALS`) on a 12-triangle OBJ box whose UVs are
world coordinates in metres (so the pattern runs on across wall pieces at its physical size),
tinted by the material's colour. PyBullet's box primitives cannot carry textures (the two
renderers give them different UVs) and the EGL plugin cannot build meshes from vertex lists, so
these OBJs are written to a scratch folder (:func:`scratch_dir`) and their textures loaded with
``loadTexture``. A material without a texture stays a flat box.

Light. The spec's ``lighting.gain`` multiplies every colour of the room: the structure's tints,
and every ``<color>`` of every body's URDF (a copy with the lit colours goes to the scratch folder;
PyBullet cannot recolour one visual of a multi-visual link in TinyRenderer). EGL ignores the light
parameters of ``getCameraImage``, so baking the light into the colours is what makes both
backends show it.

The scratch folder is per process (``<tmp>/acrg-bench-world-<pid>-*``), content-addressed within
it (a file's name holds the hash of its text) and removed when the process exits; a process that
makes one also removes those of processes that no longer run (pool workers are killed, not exited),
so the lit copies of rejected generator attempts do not pile up.
"""

from __future__ import annotations

import atexit
import hashlib
import os
import re
import shutil
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import escape

import pybullet as p

from acrg_bullet.library.textures import TEXTURES, texture_file, uv_box_obj
from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.materials import MATERIALS, Material
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.sim.client import connect as connect  # where load_room's users get their client

WALL_THICKNESS = 0.1
SLAB = 0.05  # floor and ceiling slab thickness


@dataclass
class LoadedRoom:
    """PyBullet handles of a loaded room."""

    client: int
    spec: RoomSpec
    uids: dict[str, int] = field(default_factory=dict)  # body / structure name -> unique id
    structure: set[str] = field(default_factory=set)

    @property
    def names(self) -> dict[int, str]:
        return {u: n for n, u in self.uids.items()}


def wall_pieces(spec: RoomSpec) -> list[tuple[str, tuple[float, float, float], tuple[float, float, float]]]:
    """Boxes ``(name, centre, half_extents)`` of the walls, axis-aligned, outside the polygon."""
    poly = spec.polygon
    pieces = []
    t = WALL_THICKNESS
    h = spec.wall_height
    n = len(poly)
    for i, (a, b) in enumerate(zip(poly, poly[1:] + poly[:1])):
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = abs(dx) + abs(dy)
        ux, uy = dx / length, dy / length
        nx, ny = -uy, ux  # inward normal of a counter-clockwise polygon
        # walls run on past convex corners to close them; at a reflex (L-notch) corner that would
        # poke into the room, so they stop there
        s0 = -t if _convex(poly[i - 1], a, b) else 0.0
        s1 = length + t if _convex(a, b, poly[(i + 2) % n]) else length
        spans = [(s0, s1, 0.0, h)]
        if i == spec.door.wall:
            d = spec.door
            lo, hi = d.offset - d.width / 2, d.offset + d.width / 2
            spans = [(s0, lo, 0.0, h), (hi, s1, 0.0, h), (lo, hi, d.height, h)]
        for k, (s0, s1, z0, z1) in enumerate(spans):
            sm = (s0 + s1) / 2
            cx = a[0] + ux * sm - nx * t / 2
            cy = a[1] + uy * sm - ny * t / 2
            half_len = (s1 - s0) / 2
            hx = abs(ux) * half_len + abs(nx) * t / 2
            hy = abs(uy) * half_len + abs(ny) * t / 2
            pieces.append((f"Wall_{i}_{k}", (cx, cy, (z0 + z1) / 2), (hx, hy, (z1 - z0) / 2)))
    return pieces


def _convex(a, b, c) -> bool:
    """True when the polygon turns left at ``b`` (a convex corner of a counter-clockwise polygon)."""
    return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0


# --- the scratch folder: surface meshes and lit URDF copies ----------------------------------------

SCRATCH_PREFIX = "acrg-bench-world-"
_scratch: tuple[int, Path] | None = None  # (the pid that made it, the folder)
_lit_urdfs: dict[tuple, Path] = {}  # (URDF path, its mtime and size, gain) -> lit copy, this process's


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def _remove_orphans() -> None:
    """Remove the scratch folders of processes that no longer run (POSIX only: ``os.kill`` probes)."""
    if os.name != "posix":
        return
    for folder in Path(tempfile.gettempdir()).glob(SCRATCH_PREFIX + "*"):
        pid = folder.name[len(SCRATCH_PREFIX):].split("-", 1)[0]
        if pid.isdigit() and not _alive(int(pid)):
            shutil.rmtree(folder, ignore_errors=True)


def _remove(pid: int, folder: Path) -> None:
    if os.getpid() == pid:  # not in a forked child that inherited the handler
        shutil.rmtree(folder, ignore_errors=True)


def scratch_dir() -> Path:
    """The folder of this process's generated surface meshes and lit URDFs (made on first use)."""
    global _scratch
    pid = os.getpid()
    if _scratch is None or _scratch[0] != pid or not _scratch[1].is_dir():
        if _scratch is None or _scratch[0] != pid:  # first use, or a forked child: its own folder
            _lit_urdfs.clear()
            _remove_orphans()
        folder = Path(tempfile.mkdtemp(prefix=f"{SCRATCH_PREFIX}{pid}-"))
        _scratch = (pid, folder)
        atexit.register(_remove, pid, folder)
    return _scratch[1]


def _scratch_file(stem: str, suffix: str, text: str) -> Path:
    """Write ``text`` to a content-addressed file of the scratch folder (once) and return its path."""
    digest = hashlib.sha256(text.encode()).hexdigest()[:20]
    path = scratch_dir() / f"{stem}-{digest}{suffix}"
    if not path.is_file():
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    return path


# --- light -------------------------------------------------------------------------------------

def lit(rgba, gain: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """``rgba`` under the room's light: red, green and blue times ``gain``, clipped to 1."""
    return (min(1.0, rgba[0] * gain[0]), min(1.0, rgba[1] * gain[1]), min(1.0, rgba[2] * gain[2]), rgba[3])


_COLOR = re.compile(r'<color rgba="([^"]*)"\s*/>')
_FILENAME = re.compile(r'filename="(?!/)')


def lit_urdf(path: Path, gain: tuple[float, float, float]) -> Path:
    """``path`` itself under a neutral light, else a copy of it with every ``<color>`` lit by ``gain``
    and its mesh paths made absolute (in the scratch folder, made once per URDF and gain)."""
    if tuple(gain) == (1.0, 1.0, 1.0):
        return path
    scratch_dir()  # a forked child starts its own folder and forgets its parent's copies
    st = path.stat()
    key = (str(path), st.st_mtime_ns, st.st_size, tuple(gain))
    done = _lit_urdfs.get(key)
    if done is not None and done.is_file():
        return done

    def colour(m: re.Match) -> str:
        rgba = [float(x) for x in m.group(1).split()]
        return '<color rgba="' + " ".join(f"{c:.4f}" for c in lit(rgba, gain)) + '"/>'

    text = _COLOR.sub(colour, path.read_text())
    text = _FILENAME.sub(f'filename="{escape(str(path.parent.resolve()))}/', text)
    _lit_urdfs[key] = out = _scratch_file(path.stem, ".urdf", text)
    return out


# --- structure ---------------------------------------------------------------------------------

def _surface(client: int, name: str, centre, half, material: Material, gain, textures: dict[str, int],
             catalog: Catalog) -> int:
    """One structural piece: a box collision shape, the material's texture on a UV-mapped OBJ box."""
    rgba = lit(material.rgba, gain)
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    if material.texture is None:
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
        return p.createMultiBody(0, col, vis, centre, physicsClientId=client)
    tex = TEXTURES[material.texture]
    obj = uv_box_obj(name, tuple(half), tex.uv_per_metre, origin=tuple(centre), grain="world")
    vis = p.createVisualShape(p.GEOM_MESH, fileName=str(_scratch_file(name, ".obj", obj)), rgbaColor=rgba,
                              physicsClientId=client)
    uid = p.createMultiBody(0, col, vis, centre, physicsClientId=client)
    if tex.name not in textures:  # loadTexture does not cache: load each file once per room
        textures[tex.name] = p.loadTexture(str(catalog.root / texture_file(tex.name)), physicsClientId=client)
    p.changeVisualShape(uid, -1, textureUniqueId=textures[tex.name], rgbaColor=rgba, physicsClientId=client)
    return uid


def load_room(spec: RoomSpec, client: int, catalog: Catalog | None = None,
              dynamic: Iterable[str] = (), skip: Iterable[str] = (), render_order: bool = True) -> LoadedRoom:
    """Load ``spec`` into ``client``; bodies named in ``dynamic`` get mass, those in ``skip`` are left out.

    ``render_order`` loads the bodies in the order that renders fastest (below); pass False to
    load them in the spec's order, as physics settling does: PyBullet's solver visits bodies in
    load order, so the order changes settled poses (the committed specs were settled in spec order).
    """
    catalog = catalog or load_catalog()
    dynamic, skip = set(dynamic), set(skip)
    room = LoadedRoom(client, spec)
    xs = [v[0] for v in spec.polygon]
    ys = [v[1] for v in spec.polygon]
    cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
    hx, hy = (max(xs) - min(xs)) / 2 + WALL_THICKNESS, (max(ys) - min(ys)) / 2 + WALL_THICKNESS
    mats = {k: MATERIALS[m] for k, m in spec.materials.items()}
    gain = spec.light_gain
    textures: dict[str, int] = {}
    pieces = [("Floor", (cx, cy, -SLAB / 2), (hx, hy, SLAB / 2), mats["floor"]),
              ("Ceiling", (cx, cy, spec.wall_height + SLAB / 2), (hx, hy, SLAB / 2), mats["ceiling"])]
    pieces += [(name, centre, half, mats["wall"]) for name, centre, half in wall_pieces(spec)]
    # TinyRenderer draws bodies in load order and shades a pixel only when it passes the depth
    # test, so for rendering bodies load smallest first and the structure (behind everything)
    # last: less overdraw, about 8 % more frames per second in a furnished kitchen
    # (bench/speed/render.py); the picture is the same. room.uids keeps structure-then-spec order.
    bodies = [b for b in spec.bodies if b.id not in skip]
    if render_order:
        bodies.sort(key=lambda b: catalog[b.asset].height)

    def load_structure() -> None:
        for name, centre, half, material in pieces:
            room.uids[name] = _surface(client, name, centre, half, material, gain, textures, catalog)

    if not render_order:
        load_structure()
    uids = {}
    for body in bodies:
        info = catalog[body.asset]
        uids[body.id] = p.loadURDF(
            str(lit_urdf(info.urdf_path(catalog.root), gain)), body.pose.xyz, body.pose.quat,
            useFixedBase=body.id not in dynamic, physicsClientId=client,
            flags=p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES,
        )
    if render_order:
        load_structure()
    room.structure = set(room.uids)
    room.uids.update((b.id, uids[b.id]) for b in spec.bodies if b.id in uids)
    return room

