"""Loading rooms: textured floors, walls and ceilings, and the room's light baked into every colour."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.roomspec import materials as M
from acrg_bullet.roomspec.spec import GAIN_RANGE, Lighting
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim import world
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import Renderer, RendererError, view_matrix
from acrg_bullet.sim.world import connect, lit, lit_urdf, load_room

ROOM = "Kitchen_01"


def _frames(spec, backend: str, size: int = 128):
    """Frames of four states of ``spec`` (the same states whatever its materials and light)."""
    client = connect()
    try:
        try:
            r = Renderer(client, backend)
        except RendererError as e:
            pytest.skip(f"EGL renderer unavailable here: {e}")
        room = load_room(spec, client)
        cells = walkable_cells(room, walk_on_ids(room))
        states = [(*cell_xy(cells[(k * 37) % len(cells)]), 90 * k, 30 * (k % 2)) for k in range(4)]
        frames = [r.render(view_matrix(*s), size, expected_uids=list(room.uids.values())) for s in states]
        r.close()
        return room, frames
    finally:
        p.disconnect(client)


def test_lit_clips_and_keeps_alpha():
    assert lit((0.5, 0.8, 0.9, 0.7), (1.1, 1.0, 1.2)) == pytest.approx((0.55, 0.8, 1.0, 0.7))


def test_lit_urdf_multiplies_every_colour_and_keeps_meshes_loadable(catalog):
    path = catalog["Sofa_2"].urdf_path(catalog.root)  # textured boxes and cylinders, flat feet
    assert lit_urdf(path, (1.0, 1.0, 1.0)) == path
    gain = (0.5, 1.0, 1.5)
    out = lit_urdf(path, gain)
    assert out != path and out.parent == world.scratch_dir() and lit_urdf(path, gain) == out
    colours = re.compile(r'<color rgba="([^"]*)"')
    before = [[float(x) for x in c.split()] for c in colours.findall(path.read_text())]
    after = [[float(x) for x in c.split()] for c in colours.findall(out.read_text())]
    assert len(after) == len(before) > 3
    for b, a in zip(before, after):
        assert a == pytest.approx(lit(b, gain), abs=1e-4)
    meshes = re.findall(r'filename="([^"]*)"', out.read_text())
    assert meshes and all(Path(m).is_absolute() and Path(m).is_file() for m in meshes)
    client = connect()
    try:
        uid = p.loadURDF(str(out), physicsClientId=client)
        assert p.getNumJoints(uid, physicsClientId=client) == 0
    finally:
        p.disconnect(client)


@pytest.mark.parametrize("backend", ["tiny", "egl"])
def test_lighting_changes_the_rendered_colours(backend):
    spec = load_spec(ROOM)
    neutral = replace(spec, lighting=Lighting((1.0, 1.0, 1.0)))
    gain = (0.8, 0.9, 1.0)
    room, plain = _frames(neutral, backend)
    _, dim = _frames(replace(spec, lighting=Lighting(gain)), backend)
    for a, b in zip(plain, dim):
        assert (a.seg == b.seg).all()  # the light changes colours only
    ratio = sum(b.rgb.reshape(-1, 3).sum(0) for b in dim) / sum(a.rgb.reshape(-1, 3).sum(0) for a in plain)
    assert ratio == pytest.approx(gain, abs=0.03)
    _, warm = _frames(replace(spec, lighting=Lighting((1.1, 1.0, 0.9))), backend)
    red = sum(w.rgb[..., 0].astype(float).sum() for w in warm)
    # a gain above 1 saturates at 255: predict the red channel from the neutral frames, clipped the same way
    predicted = sum(np.minimum(255.0, a.rgb[..., 0].astype(float) * 1.1).sum() for a in plain)
    assert red == pytest.approx(predicted, rel=0.02)
    assert red > 1.05 * sum(a.rgb[..., 0].astype(float).sum() for a in plain)  # visibly warmer, not clipped away


@pytest.mark.parametrize("backend", ["tiny", "egl"])
def test_floor_and_walls_show_their_texture(backend, monkeypatch):
    spec = load_spec(ROOM)
    room, textured = _frames(spec, backend)
    flat_materials = {k: M.Material(None, m.rgba) for k, m in M.MATERIALS.items()}
    monkeypatch.setattr(world, "MATERIALS", flat_materials)
    _, flat = _frames(spec, backend)
    for name in ("Floor", "Wall_0_0"):
        uid = room.uids[name]
        shown = [(t.rgb, f.rgb, (t.seg == uid) & (f.seg == uid)) for t, f in zip(textured, flat)]
        px = np.concatenate([np.abs(t.astype(int) - f).max(axis=2)[m] for t, f, m in shown])
        if name == "Floor" or px.size:
            assert px.size > 1000 and (px >= 2).mean() > 0.05, name


def test_structure_meshes_are_content_addressed_in_the_scratch_folder():
    spec = load_spec(ROOM)
    client = connect()
    try:
        load_room(spec, client)
        objs = sorted(world.scratch_dir().glob("Floor-*.obj"))
        load_room(spec, client)
        assert objs and sorted(world.scratch_dir().glob("Floor-*.obj")) == objs
    finally:
        p.disconnect(client)


@pytest.mark.parametrize("room_type", sorted(M.FLOORS_BY_ROOM_TYPE))
def test_draw_room_look(room_type):
    looks = [M.draw_room_look(room_type, np.random.default_rng(s)) for s in range(60)]
    assert M.draw_room_look(room_type, np.random.default_rng(7)) == looks[7]  # the rng decides
    lo, hi = GAIN_RANGE
    for look in looks:
        assert set(look.materials) == {"floor", "wall", "ceiling"}
        assert look.materials["floor"] in M.FLOORS_BY_ROOM_TYPE[room_type]
        assert look.materials["wall"] in M.WALLS_BY_ROOM_TYPE[room_type]
        assert all(lo <= g <= hi for g in look.lighting.gain)
    gains = np.array([look.lighting.gain for look in looks])
    warmth = gains[:, 0] - gains[:, 2]
    assert warmth.min() < 0 < warmth.max()  # cooler and warmer rooms
    assert np.ptp(gains[:, 1]) > 0.12  # dimmer and brighter rooms
    assert len({look.materials["floor"] for look in looks}) >= 3


def test_scratch_folders_go_with_their_process(tmp_path):
    import subprocess
    import sys
    import tempfile

    code = "from acrg_bullet.sim import world; print(world.scratch_dir())"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr[-2000:]
    assert not Path(run.stdout.strip().splitlines()[-1]).exists()  # removed at exit
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    orphan = Path(tempfile.gettempdir()) / f"{world.SCRATCH_PREFIX}{int(dead.stdout)}-test"
    orphan.mkdir()
    (orphan / "x.urdf").write_text("<robot/>")
    world._remove_orphans()  # what a process does when it makes its folder
    assert not orphan.exists() and world.scratch_dir().is_dir()


def test_every_room_of_the_set_records_its_own_light(room_set):
    lo, hi = GAIN_RANGE
    gains = np.array([s.lighting.gain for s in room_set if s.lighting is not None])
    assert len(gains) == len(room_set)
    assert ((lo <= gains) & (gains <= hi)).all()
    warmth = gains[:, 0] - gains[:, 2]
    assert (warmth > 0.05).sum() >= 10 and (warmth < -0.05).sum() >= 10  # warm rooms and cool ones
    assert np.ptp(gains[:, 1]) > 0.15  # dim rooms and bright ones
    assert all(M.MATERIALS[s.materials["floor"]].texture for s in room_set)
