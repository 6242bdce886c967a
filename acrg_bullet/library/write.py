"""Write the asset library (URDF, OBJ, textures, catalog.json) into ``assets/``.

Everything is formatted with fixed precision so that writing twice gives identical bytes.
A textured part (:attr:`Part.texture`) gets its visual as ``<Kind>/meshes/<asset>_t<i>.obj``, with
UVs in metres and ``usemtl <texture>`` from the kind's ``meshes/textures.mtl``, whose ``map_Kd``
points at ``textures/<texture>.tga`` (:mod:`acrg_bullet.library.textures`); its collision stays
the primitive and its rgba, in the URDF material, tints the texture.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from pathlib import Path

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.library.kinds import build_all
from acrg_bullet.library.parts import AssetSpec, Mesh, Part, Placement, visual_segments
from acrg_bullet.library.textures import (
    TEXTURES,
    mtl_text,
    texture_files,
    uv_box_obj,
    uv_cylinder_obj,
    uv_sphere_obj,
)

CATALOG_FILE = "catalog.json"
# 3: coarser visual meshes for round shapes (collision unchanged)
LIBRARY_VERSION = 3
PRIMITIVE_SEGMENTS = 32  # what PyBullet draws a cylinder primitive with, the most we draw one with


def _f(x: float) -> str:
    s = f"{x:.4f}"
    return "0.0000" if s == "-0.0000" else s


def _v(xs) -> str:
    return " ".join(_f(x) for x in xs)


def _geometry(part: Part, mesh_file: str | None) -> str:
    if part.shape == "box":
        return f'<box size="{_v(part.size)}"/>'
    if part.shape == "cylinder":
        return f'<cylinder radius="{_f(part.size[0])}" length="{_f(part.size[1])}"/>'
    if part.shape == "sphere":
        return f'<sphere radius="{_f(part.size[0])}"/>'
    return f'<mesh filename="{mesh_file}" scale="1 1 1"/>'


def _volume(part: Part, spec: AssetSpec) -> float:
    if part.shape == "box":
        return part.size[0] * part.size[1] * part.size[2]
    if part.shape == "cylinder":
        return math.pi * part.size[0] ** 2 * part.size[1]
    if part.shape == "sphere":
        return 4 / 3 * math.pi * part.size[0] ** 3
    lo, hi = spec.meshes[part.mesh].bounds()  # type: ignore[index]
    return 0.5 * (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])


def _centre(part: Part, spec: AssetSpec) -> tuple[float, float, float]:
    if part.shape != "mesh":
        return part.xyz
    lo, hi = spec.meshes[part.mesh].bounds()  # type: ignore[index]
    return tuple((a + b) / 2 for a, b in zip(lo, hi))  # type: ignore[return-value]


def urdf_text(spec: AssetSpec) -> str:
    """The URDF of one asset: a single link holding every part."""
    solid = [p for p in spec.parts if p.collide] or spec.parts
    vols = [max(_volume(p, spec), 1e-9) for p in solid]
    total = sum(vols)
    com = [sum(v * _centre(p, spec)[k] for p, v in zip(solid, vols)) / total for k in range(3)]
    (x0, y0, z0), (x1, y1, z1) = spec.bounds()
    m = spec.mass
    ixx = m * ((y1 - y0) ** 2 + (z1 - z0) ** 2) / 12
    iyy = m * ((x1 - x0) ** 2 + (z1 - z0) ** 2) / 12
    izz = m * ((x1 - x0) ** 2 + (y1 - y0) ** 2) / 12
    lines = [
        '<?xml version="1.0"?>',
        f'<!-- acrg-bench asset {spec.asset_id}; written by acrg-bench build-assets -->',
        f'<robot name="{spec.asset_id}">',
        '  <link name="base">',
        "    <inertial>",
        f'      <origin xyz="{_v(com)}" rpy="0 0 0"/>',
        f'      <mass value="{_f(m)}"/>',
        f'      <inertia ixx="{_f(ixx)}" ixy="0" ixz="0" iyy="{_f(iyy)}" iyz="0" izz="{_f(izz)}"/>',
        "    </inertial>",
    ]
    for i, part in enumerate(spec.parts):
        mesh_file = f"meshes/{spec.asset_id}_{part.mesh}.obj" if part.shape == "mesh" else None
        origin = f'<origin xyz="{_v(part.xyz)}" rpy="{_v(part.rpy)}"/>'
        geom = _geometry(part, mesh_file)
        vis_file = _visual_file(spec, i)
        visual = f'<mesh filename="{vis_file}" scale="1 1 1"/>' if vis_file else geom
        lines += [
            "    <visual>",
            f"      {origin}",
            f"      <geometry>{visual}</geometry>",
            f'      <material name="{spec.asset_id}_m{i}"><color rgba="{_v(part.rgba)}"/></material>',
            "    </visual>",
        ]
        if part.collide:
            lines += ["    <collision>", f"      {origin}", f"      <geometry>{geom}</geometry>",
                      "    </collision>"]
    lines += ["  </link>", "</robot>", ""]
    return "\n".join(lines)


def _textured_file(spec: AssetSpec, i: int) -> str:
    """The visual mesh of textured part ``i``, relative to the asset's URDF."""
    return f"meshes/{spec.asset_id}_t{i}.obj"


def _visual_file(spec: AssetSpec, i: int) -> str | None:
    """The OBJ that part ``i`` is drawn with, relative to the asset's URDF, or None to draw its primitive.

    Textured parts are UV-mapped meshes; meshes with a coarser visual and untextured cylinders
    and spheres are drawn with :func:`~acrg_bullet.library.parts.visual_segments` segments
    (PyBullet's own primitives have 32 and more), their collision staying as it is.
    """
    part = spec.parts[i]
    if part.texture:
        return _textured_file(spec, i)
    if part.shape == "mesh":
        return f"meshes/{spec.asset_id}_{part.mesh}_v.obj" if spec.meshes[part.mesh].visual else None
    if part.shape in ("cylinder", "sphere"):
        return f"meshes/{spec.asset_id}_v{i}.obj"
    return None


def primitive_visual_text(part: Part, name: str) -> str:
    """The visual OBJ of an untextured cylinder or sphere part, in the part's frame, with smooth normals."""
    n = visual_segments(part.size[0], PRIMITIVE_SEGMENTS)
    if part.shape == "cylinder":
        return uv_cylinder_obj(name, part.size[0], part.size[1], 1.0, None, segments=n)
    return uv_sphere_obj(name, part.size[0], n)


def textured_obj_text(part: Part, name: str, i: int) -> str:
    """The UV-mapped visual of a textured box or cylinder part, in the part's frame.

    Each part starts its texture at its own phase (golden-ratio steps by part index), so that
    neighbouring boards of one asset do not repeat the same grain.
    """
    per_m = TEXTURES[part.texture].uv_per_metre  # type: ignore[index]
    phase = (((i + 1) * 0.6180339887) % 1.0, ((i + 1) * 0.3819660113) % 1.0)
    if part.shape == "box":
        half = (part.size[0] / 2, part.size[1] / 2, part.size[2] / 2)
        return uv_box_obj(name, half, per_m, part.texture, phase=phase)
    return uv_cylinder_obj(name, part.size[0], part.size[1], per_m, part.texture, phase=phase,
                           segments=visual_segments(part.size[0], PRIMITIVE_SEGMENTS))


def obj_text(mesh: Mesh, name: str) -> str:
    out = [f"# acrg-bench mesh {name}"]
    out += [f"v {_v(v)}" for v in mesh.vertices]
    out += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces]
    return "\n".join(out) + "\n"


def catalog_entry(spec: AssetSpec) -> dict:
    """The metadata of one asset as stored in ``catalog.json``."""
    lo, hi = spec.bounds()
    r = lambda xs: [round(x, 4) + 0.0 for x in xs]  # noqa: E731  (+0.0 drops -0.0)
    return {
        "asset": spec.asset_id,
        "kind": spec.kind,
        "variant": spec.variant,
        "is_target": spec.kind in TARGET_CATEGORIES,
        "placement": spec.placement.value,
        "bounds": [r(lo), r(hi)],
        "footprint": r([hi[0] - lo[0], hi[1] - lo[1]]),
        "height": round(hi[2] - lo[2], 4),
        "surfaces": [
            {"name": s.name, "z": round(s.z, 4), "xmin": round(s.xmin, 4), "xmax": round(s.xmax, 4),
             "ymin": round(s.ymin, 4), "ymax": round(s.ymax, 4),
             "clearance": None if s.clearance is None else round(s.clearance, 4)}
            for s in spec.surfaces
        ],
        "anchors": {k: [r(p) for p in pts] for k, pts in sorted(spec.anchors.items())},
        "mount_height": round(spec.mount_height, 4),
        "mass": round(spec.mass, 4),
        "tags": list(spec.tags),
        "urdf": f"{spec.kind}/{spec.asset_id}.urdf",
    }


def check_spec(spec: AssetSpec) -> None:
    """Refuse assets that break the frame convention of :mod:`acrg_bullet.library.parts`."""
    lo, hi = spec.bounds()
    if spec.placement != Placement.WALL and abs(lo[2]) > 1e-3:
        raise ValueError(f"asset {spec.asset_id}: lowest point at z={lo[2]:.4f}, expected 0")
    for axis in (0, 1):
        if abs(lo[axis] + hi[axis]) / 2 > 0.25 * (hi[axis] - lo[axis]) + 0.02:
            raise ValueError(f"asset {spec.asset_id}: footprint far off-centre on axis {axis}")
    if spec.mass <= 0:
        raise ValueError(f"asset {spec.asset_id}: mass must be positive")
    for i, part in enumerate(spec.parts):
        if part.texture is not None and part.texture not in TEXTURES:
            raise ValueError(f"asset {spec.asset_id}: part {i} has unknown texture {part.texture!r}; "
                             f"expected one of {sorted(TEXTURES)}")


def library_files(specs: list[AssetSpec]) -> dict[str, str | bytes]:
    """Relative path -> text (bytes for the textures) of every file of the library."""
    files: dict[str, str | bytes] = {}
    used: dict[str, list[str]] = {}  # kind -> textures its assets use
    for spec in specs:
        check_spec(spec)
        files[f"{spec.kind}/{spec.asset_id}.urdf"] = urdf_text(spec)
        for name, mesh in sorted(spec.meshes.items()):
            files[f"{spec.kind}/meshes/{spec.asset_id}_{name}.obj"] = obj_text(mesh, f"{spec.asset_id}_{name}")
            if mesh.visual is not None:
                files[f"{spec.kind}/meshes/{spec.asset_id}_{name}_v.obj"] = obj_text(
                    mesh.visual, f"{spec.asset_id}_{name}_v")
        for i, part in enumerate(spec.parts):
            if part.texture:
                rel = _textured_file(spec, i)
                files[f"{spec.kind}/{rel}"] = textured_obj_text(part, rel.split("/")[-1][:-4], i)
                used.setdefault(spec.kind, []).append(part.texture)
            elif part.shape in ("cylinder", "sphere"):
                rel = _visual_file(spec, i)
                files[f"{spec.kind}/{rel}"] = primitive_visual_text(part, rel.split("/")[-1][:-4])  # type: ignore[union-attr]
    for kind, names in sorted(used.items()):
        files[f"{kind}/meshes/textures.mtl"] = mtl_text(names)
    files.update(texture_files())
    catalog = {"library_version": LIBRARY_VERSION, "assets": [catalog_entry(s) for s in specs]}
    files[CATALOG_FILE] = json.dumps(catalog, indent=1) + "\n"
    return files


def write_library(out_dir: str | os.PathLike) -> dict[str, str | bytes]:
    """Write the whole library into ``out_dir`` (replacing it atomically); return the files."""
    out = Path(out_dir)
    files = library_files(build_all())
    tmp = Path(tempfile.mkdtemp(prefix=".assets-", dir=out.parent if out.parent.exists() else None))
    for rel, content in files.items():
        path = tmp / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
    if out.exists():
        old = out.with_name(out.name + ".old")
        shutil.rmtree(old, ignore_errors=True)
        out.rename(old)
        tmp.rename(out)
        shutil.rmtree(old)
    else:
        tmp.rename(out)
    return files
