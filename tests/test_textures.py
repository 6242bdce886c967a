"""Procedural textures and textured parts: reproducible bytes, the calm-texture rule, UVs in metres,
and textured parts that both renderers show textured."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.library.parts import AssetSpec, Part, Placement
from acrg_bullet.library.textures import (
    MAX_LEVELS,
    MIN_LEVEL,
    TEXTURE_PX,
    TEXTURES,
    WOOD,
    texture_files,
    texture_levels,
    texture_pixels,
    uv_box_obj,
    uv_cylinder_obj,
)
from acrg_bullet.library.write import library_files, write_library
from acrg_bullet.roomspec.materials import CEILING, FLOORS_BY_ROOM_TYPE, MATERIALS, WALLS_BY_ROOM_TYPE
from acrg_bullet.sim.render import Renderer, RendererError
from acrg_bullet.sim.world import connect

MAX_EDGE_FRACTION = 0.15  # of neighbouring texel pairs that differ; measured at most 0.13 (wood_floor)


def _digests() -> dict[str, str]:
    return {k: hashlib.sha256(v).hexdigest() for k, v in texture_files().items()}


def test_build_assets_twice_gives_identical_bytes(tmp_path):
    a = write_library(tmp_path / "a")
    write_library(tmp_path / "b")
    files = {str(f.relative_to(tmp_path / "a")) for f in (tmp_path / "a").rglob("*") if f.is_file()}
    assert files == set(a) and any(f.startswith("textures/") for f in files)
    for rel in files:
        assert (tmp_path / "a" / rel).read_bytes() == (tmp_path / "b" / rel).read_bytes(), rel


def test_texture_bytes_do_not_depend_on_the_process_or_simd_dispatch():
    code = ("import hashlib, json\nfrom acrg_bullet.library.textures import texture_files\n"
            "print(json.dumps({k: hashlib.sha256(v).hexdigest() for k, v in texture_files().items()}))")
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"}
    run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    assert json.loads(run.stdout.strip().splitlines()[-1]) == _digests()


def test_tga_files_decode_to_the_pixels():
    cv2 = pytest.importorskip("cv2")
    files = texture_files()
    for name in TEXTURES:
        data = files[f"textures/{name}.tga"]
        assert len(data) == 18 + TEXTURE_PX * TEXTURE_PX * 3
        img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
        if img is None:  # this OpenCV build reads no TGA: check the layout by hand
            img = np.frombuffer(data[18:], np.uint8).reshape(TEXTURE_PX, TEXTURE_PX, 3)
        np.testing.assert_array_equal(img[..., ::-1], texture_pixels(name))


@pytest.mark.parametrize("name", sorted(TEXTURES))
def test_textures_are_calm(name):
    """The design rule of :mod:`acrg_bullet.library.textures`: few grey levels, low contrast, broad shapes."""
    lv = texture_levels(name)
    levels = np.unique(lv)
    assert len(levels) <= MAX_LEVELS, levels
    assert levels.min() >= MIN_LEVEL - 1e-9 and levels.max() == 1.0
    assert lv.mean() >= 0.95  # white dominates: the tint is close to the average colour
    px = texture_pixels(name)
    assert (px[..., 0] == px[..., 1]).all() and (px[..., 0] == px[..., 2]).all()  # grey: the tint colours it
    g = px[..., 0].astype(int)
    edges = ((g != np.roll(g, 1, 0)).mean() + (g != np.roll(g, 1, 1)).mean()) / 2  # wraps: tiling seams count
    assert edges <= MAX_EDGE_FRACTION


def test_every_material_has_a_known_texture():
    for name, m in MATERIALS.items():
        assert m.texture is None or m.texture in TEXTURES, name
        assert all(0 <= c <= 1 for c in m.rgba), name
    used = {CEILING} | {m for t in (FLOORS_BY_ROOM_TYPE, WALLS_BY_ROOM_TYPE) for ms in t.values() for m in ms}
    assert used <= set(MATERIALS)


def _obj(text: str) -> tuple[np.ndarray, np.ndarray, list[list[tuple[int, int]]]]:
    v = np.array([[float(x) for x in ln.split()[1:]] for ln in text.splitlines() if ln.startswith("v ")])
    vt = np.array([[float(x) for x in ln.split()[1:]] for ln in text.splitlines() if ln.startswith("vt ")])
    f = [[tuple(int(i) - 1 for i in c.split("/")[:2]) for c in ln.split()[1:]]
         for ln in text.splitlines() if ln.startswith("f ")]
    return v, vt, f


def test_box_uvs_are_in_metres():
    per_m = 0.5
    v, vt, faces = _obj(uv_box_obj("b", (1.0, 0.25, 0.5), per_m, "wood"))
    assert len(faces) == 12 and all(len(f) == 3 for f in faces)
    # along every triangle edge, the UV distance is the vertex distance (in the face's plane) times per_m
    for f in faces:
        for (a, ta), (b, tb) in zip(f, f[1:] + f[:1]):
            assert np.linalg.norm(vt[ta] - vt[tb]) == pytest.approx(np.linalg.norm(v[a] - v[b]) * per_m, abs=1e-3)
    # "long" grain: on the 2 m x 1 m top face, u runs along x (the longer side)
    top = [f for f in faces if all(v[i][2] == 0.5 for i, _ in f)]
    us = [vt[t][0] for f in top for _, t in f]
    assert max(us) - min(us) == pytest.approx(2.0 * per_m, abs=1e-3)
    # "world" grain: the origin shifts the UVs, so pieces of one wall line up
    _, vt0, _ = _obj(uv_box_obj("w", (1.0, 0.05, 1.0), 1.0, grain="world"))
    _, vt1, _ = _obj(uv_box_obj("w", (1.0, 0.05, 1.0), 1.0, origin=(2.0, 0.0, 0.0), grain="world"))
    assert np.allclose(vt1[8:12, 0] - vt0[8:12, 0], 2.0) and np.allclose(vt1[8:12, 1], vt0[8:12, 1])
    _, vtc, fc = _obj(uv_cylinder_obj("c", 0.5, 0.1, 1.0, "wood", segments=16))
    assert len(fc) == 4 * 16 and np.ptp(vtc[:34, 0]) == pytest.approx(np.pi, abs=1e-3)  # the side: arc length


def test_parts_refuse_textures_on_meshes_and_spheres_and_the_writer_unknown_names():
    with pytest.raises(ValueError, match="only boxes and cylinders"):
        Part("sphere", (0.1,), (0, 0, 0.1), (1, 1, 1, 1), texture=WOOD)
    lava = Part("box", (1, 1, 1), (0, 0, 0.5), (1, 1, 1, 1), texture="lava")
    spec = AssetSpec("Probe", 0, Placement.FLOOR_FREE, [lava])
    with pytest.raises(ValueError, match="unknown texture 'lava'"):
        library_files([spec])


# --- a textured part renders textured in both backends ------------------------------------------

RGBA = (0.80, 0.68, 0.52, 1.0)


def _probe_library(tmp_path: Path) -> Path:
    """Two 1 m cubes, the same but for the texture: variant 0 wood, variant 1 flat."""
    specs = [AssetSpec("Probe", v, Placement.FLOOR_FREE, [Part("box", (1.0, 1.0, 1.0), (0, 0, 0.5), RGBA,
                                                                  texture=WOOD if v == 0 else None)])
             for v in (0, 1)]
    for rel, content in library_files(specs).items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content) if isinstance(content, bytes) else path.write_text(content)
    return tmp_path


def _render_probe(root: Path, backend: str, variant: int) -> tuple[np.ndarray, np.ndarray]:
    client = connect()
    try:
        try:
            r = Renderer(client, backend)
        except RendererError as e:
            pytest.skip(f"EGL renderer unavailable here: {e}")
        uid = p.loadURDF(str(root / f"Probe/Probe_{variant}.urdf"), [0, 2.0, 0], useFixedBase=True,
                         physicsClientId=client, flags=p.URDF_ENABLE_CACHED_GRAPHICS_SHAPES)
        f = r.render(p.computeViewMatrix([0, 0, 0.5], [0, 2.0, 0.5], [0, 0, 1]), 128, fov_deg=60,
                     expected_uids=[uid])
        r.close()
        return f.rgb, f.seg == uid
    finally:
        p.disconnect(client)


@pytest.mark.parametrize("backend", ["tiny", "egl"])
def test_textured_part_renders_textured(tmp_path, backend):
    root = _probe_library(tmp_path)
    assert "usemtl wood" in (root / "Probe/meshes/Probe_0_t0.obj").read_text()
    assert (root / "Probe/meshes/textures.mtl").read_text().count("map_Kd ../../textures/wood.tga") == 1
    tex, m_tex = _render_probe(root, backend, 0)
    flat, m_flat = _render_probe(root, backend, 1)
    both = m_tex & m_flat
    assert both.mean() > 0.3 and (m_tex == m_flat).mean() > 0.99  # same geometry on screen
    diff = np.abs(tex.astype(int) - flat).max(axis=2)[both]
    assert (diff >= 4).mean() > 0.1  # the grain shows ...
    assert len(np.unique(tex[both].reshape(-1, 3), axis=0)) >= 2  # ... as several tones on the face
    # ... tinted: the textured face stays close to the flat colour on average (white dominates)
    assert np.abs(tex[both].mean(0) - flat[both].mean(0)).max() < 0.08 * 255
