"""Tests of the camera model, frame checks, the EGL / TinyRenderer backends and their process-wide state.

Cross-backend tolerances, measured at 128 px on 6 committed rooms (24 states each, cells spread
over the room, rotations 0/135/270, horizons 0/30) with PyBullet 3.2.7 and EGL on Mesa llvmpipe:
worst frame's uid masks agree on 95.9 % of pixels, instance masks on 97.1 %; the median depth gap
on pixels where both masks agree is at most 0.018 m, its 95th percentile at most 0.12 m (edges
and grazing floor pixels land half a pixel apart); RGB mean absolute difference per frame at
most 62 (mean 31) of 255, since the two shade differently. The bounds below leave a margin.

Re-measured with textures (textured furniture, textured OBJ floors, walls and ceilings; 10 rooms
x 24 states). On the v3 rooms, before -> after: masks, instances and depth unchanged (worst 0.957,
0.963, 0.019 m, 0.097 m); RGB per frame at most 72 -> 36, per room 29-44 -> 12-19, because EGL
shades meshes closer to TinyRenderer than its box primitives. On room set v4 (clutter, per-room
light): RGB at most 32 per frame, 12-21 per room. So no bound was relaxed.
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import math
import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim import render as R
from acrg_bullet.sim.client import egl_clients, holds_egl, register_egl
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import (
    FAR,
    NEAR,
    BadFrameError,
    Frame,
    GlInfo,
    Probe,
    Renderer,
    RendererError,
    check_frame,
    decide,
    heading,
    linear_depth,
    parse_gl_banner,
    requested_backend,
    resolve_backend,
    view_matrix,
)
from acrg_bullet.sim.visibility import instance_mask
from acrg_bullet.sim.world import connect, load_room

ROOMS = ("Kitchen_01", "Bedroom_03", "LivingRoom_05")
SIZE = 128
MIN_MASK_AGREEMENT = 0.94  # measured worst 0.959
MIN_INSTANCE_AGREEMENT = 0.95  # measured worst 0.971
MAX_MEDIAN_DEPTH_GAP = 0.03  # metres; measured worst 0.018
MAX_P95_DEPTH_GAP = 0.15  # metres; measured worst 0.12
MAX_RGB_MAD = 85.0  # per frame, of 255; measured worst 72 (Kitchen_01, room set v3), 61 over 10 other rooms;
# textured: worst 36 (v3 Kitchen_07), 32 on room set v4
MAX_MEAN_RGB_MAD = 45.0  # over all frames; measured at most 38 per room (10 rooms x 24 states); textured: 21
# The calm-texture rule (acrg_bullet.library.textures), as the caches store frames: mean Zstd-9 bytes
# of a 300 px RGB + depth frame. 24 KB per state keeps the paper preset (360,944 states, plus 0.6 KB of
# tables each) at 8.9 GB, 3/4 of its 12 GB budget. Measured on room set v4 with textures: 16.6 KB
# (Kitchen_01: 7.9 RGB + 8.7 depth) and 20.3 KB (LivingRoom_05: 10.6 + 9.6); bench/speed/frames.py
# gives 16.0 KB over four rooms x 96 states (12.6 KB with every texture off).
MAX_FRAME_KB = 24.0
FRAME_ROOMS = ("Kitchen_01", "LivingRoom_05")


def egl_or_skip() -> None:
    """Skip with the reason when this machine's PyBullet cannot load the EGL plugin."""
    client = connect()
    try:
        Renderer(client, "egl").close()
    except RendererError as e:
        pytest.skip(f"EGL renderer unavailable here: {e}")
    finally:
        p.disconnect(client)


def fresh(backend: str) -> tuple[int, Renderer]:
    client = connect()
    return client, Renderer(client, backend)


def box(client: int, centre, half, rgba=(0.7, 0.7, 0.7, 1)) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    return p.createMultiBody(0, col, vis, centre, physicsClientId=client)


def states(room) -> list[tuple[float, float, int, int]]:
    cells = walkable_cells(room, walk_on_ids(room))
    picks = cells[:: max(1, len(cells) // 4)][:4]
    return [(*cell_xy(c), rot, hor) for c in picks for rot in (0, 135, 270) for hor in (0, 30)]


@pytest.fixture(scope="module")
def both_rendered():
    """Per room: the loaded tiny room and the (tiny, egl) frame pairs of its states."""
    egl_or_skip()
    out = {}
    for name in ROOMS:
        spec = load_spec(name)
        (ct, rt), (ce, re_) = fresh("tiny"), fresh("egl")
        try:
            room_t, room_e = load_room(spec, ct), load_room(spec, ce)
            assert room_t.uids == room_e.uids
            uids = list(room_t.uids.values())
            pairs = [(rt.render(view_matrix(*s), SIZE, expected_uids=uids),
                      re_.render(view_matrix(*s), SIZE, expected_uids=uids)) for s in states(room_t)]
            out[name] = (room_t, pairs)
        finally:
            re_.close()
            p.disconnect(ce)
            p.disconnect(ct)
    return out


# --- camera model -------------------------------------------------------------------------------

def test_linear_depth_matches_the_opengl_formula_on_random_buffers():
    rng = np.random.default_rng(0)
    buf = rng.uniform(0, 1, size=1000).astype(np.float32)
    ndc = 2 * buf.astype(np.float64) - 1
    ref = 2 * NEAR * FAR / (FAR + NEAR - ndc * (FAR - NEAR))
    np.testing.assert_allclose(linear_depth(buf), ref, rtol=1e-6)
    assert linear_depth(np.float32([0.0]))[0] == pytest.approx(NEAR)
    assert linear_depth(np.float32([1.0]))[0] == pytest.approx(FAR, rel=1e-5)


def test_heading_follows_thor():
    assert heading(0) == pytest.approx((0, 1))
    assert heading(90) == pytest.approx((1, 0))
    assert heading(180) == pytest.approx((0, -1), abs=1e-12)
    assert heading(45) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))


@pytest.mark.parametrize("backend", ["tiny", "egl"])
def test_wall_two_metres_ahead_reads_two_metres(backend):
    if backend == "egl":
        egl_or_skip()
    client, r = fresh(backend)
    try:
        wall = box(client, [0, 2.05, 1.5], [3, 0.05, 3])  # its face at y = 2
        frame = r.render(view_matrix(0, 0, 0, 0), SIZE, expected_uids=[wall])
        assert frame.depth[SIZE // 2, SIZE // 2] == pytest.approx(2.0, abs=2e-3)
        # depth is along the optical axis, so a wall facing the camera reads 2 m everywhere
        assert np.abs(frame.depth - 2.0).max() < 2e-3
        assert (frame.seg == wall).all()
    finally:
        r.close()
        p.disconnect(client)


@pytest.mark.parametrize("backend", ["tiny", "egl"])
def test_rotation_90_looks_along_plus_x_and_horizon_30_looks_down(backend):
    if backend == "egl":
        egl_or_skip()
    client, r = fresh(backend)
    try:
        east = box(client, [3, 0, 1.5], [0.2, 0.2, 0.2], (1, 0, 0, 1))
        north_low = box(client, [0, 3, 1.5 - 3 * math.tan(math.radians(30))], [0.2, 0.2, 0.2], (0, 1, 0, 1))
        c = SIZE // 2
        assert r.render(view_matrix(0, 0, 90, 0), SIZE).seg[c, c] == east
        assert r.render(view_matrix(0, 0, 0, 30), SIZE).seg[c, c] == north_low
        assert r.render(view_matrix(0, 0, 0, 0), SIZE).seg[c, c] == -1  # the low box is below centre
        assert r.render(view_matrix(0, 0, 270, 0), SIZE).seg[c, c] == -1
        # +x (east) shows on the right half of an image looking north
        cols = np.nonzero((r.render(view_matrix(0, -3, 0, 0), SIZE).seg == east).any(0))[0]
        assert cols.size and cols.min() > c
    finally:
        r.close()
        p.disconnect(client)


def test_lattice_camera_gives_finite_depth_where_tiny_used_to_write_nan():
    """A Bedroom_03 state where a vertex sat on the camera plane (NaN depth before the eye nudge)."""
    spec = load_spec("Bedroom_03")
    client, r = fresh("tiny")
    try:
        room = load_room(spec, client)
        frame = r.render(view_matrix(*cell_xy((4, 8)), 135, 0), SIZE, expected_uids=list(room.uids.values()))
        assert np.isfinite(frame.depth).all()
    finally:
        p.disconnect(client)


# --- frame checks -------------------------------------------------------------------------------

def synthetic(seg: np.ndarray, depth: float | np.ndarray = 2.0) -> Frame:
    depth = np.broadcast_to(np.float32(depth), seg.shape).copy()
    depth[seg == -1] = FAR
    return Frame(np.zeros(seg.shape + (3,), np.uint8), depth, seg.astype(np.int32))


def test_check_frame_accepts_a_sane_frame():
    seg = np.zeros((8, 8), np.int32)
    seg[:, 4:] = 3
    check_frame(synthetic(seg), [0, 3, 5])


def test_check_frame_raises_on_empty_mask_far_depth_unknown_ids_and_nan():
    with pytest.raises(BadFrameError, match="all background"):
        check_frame(synthetic(np.full((8, 8), -1)), [0, 1])
    check_frame(synthetic(np.full((8, 8), -1)), [0, 1], expect_content=False)
    seg = np.zeros((8, 8), np.int32)
    with pytest.raises(BadFrameError, match="far plane"):
        check_frame(Frame(np.zeros((8, 8, 3), np.uint8), np.full((8, 8), FAR, np.float32), seg), [0])
    with pytest.raises(BadFrameError, match=r"ids \[7\]"):
        check_frame(synthetic(np.full((8, 8), 7)), [0, 1])
    bad = synthetic(seg)
    bad.depth[2, 2] = np.nan
    with pytest.raises(BadFrameError, match="NaN"):
        check_frame(bad, [0])


def test_egl_loaded_after_the_bodies_is_refused_and_its_empty_frames_are_caught():
    egl_or_skip()
    client = connect()
    try:
        wall = box(client, [0, 2.05, 1.5], [3, 0.05, 3])
        with pytest.raises(RendererError, match="before loading the room"):
            Renderer(client, "egl")
        # what happens without the guard: the plugin never sees the wall
        plugin, _ = R.capture_output(
            lambda: p.loadPlugin(R.egl_plugin_path(), "_eglRendererPlugin", physicsClientId=client))
        register_egl(client, owner=object())  # as load_egl would have
        frame = R.render(client, view_matrix(0, 0, 0, 0), 32, renderer=p.ER_BULLET_HARDWARE_OPENGL)
        with pytest.raises(BadFrameError, match="all background"):
            check_frame(frame, [wall])
        R.capture_output(lambda: p.unloadPlugin(plugin, physicsClientId=client))
    finally:
        p.disconnect(client)  # which unregisters it


# --- backend choice -----------------------------------------------------------------------------

def probe(**kw) -> Probe:
    base = dict(size=128, egl_loads=True, gl=GlInfo("Mesa", "llvmpipe (LLVM 15)", "4.5"), egl_ok=True, problem="",
                mask_agreement=0.98, depth_gap=0.01, tiny_ms=5.0, egl_ms=20.0)
    return Probe(**(base | kw))


def test_decide_prefers_tiny_unless_egl_is_right_and_on_a_gpu_or_faster():
    assert decide(probe()).backend == "tiny"  # software and slower
    assert decide(probe(egl_ms=2.0)).backend == "egl"  # software but more than twice as fast
    assert decide(probe(egl_ms=3.0)).backend == "tiny"  # faster, but not by the 2x margin
    assert decide(probe(egl_ms=4.8)).backend == "tiny"  # about as fast
    assert decide(probe(gl=GlInfo("NVIDIA Corporation", "NVIDIA H100/PCIe/SSE2", "4.6"))).backend == "egl"
    assert decide(probe(egl_ok=False, problem="masks differ", egl_ms=1.0)).backend == "tiny"
    no = decide(probe(egl_loads=False, egl_ok=False, problem="no plugin", gl=GlInfo()))
    assert no.backend == "tiny" and "no plugin" in no.reason


def test_requested_backend_reads_argument_then_environment(monkeypatch):
    monkeypatch.delenv(R.RENDERER_ENV, raising=False)
    assert requested_backend() == "auto"
    monkeypatch.setenv(R.RENDERER_ENV, "TINY")
    assert requested_backend() == "tiny"
    assert requested_backend("egl") == "egl"
    monkeypatch.setenv(R.RENDERER_ENV, "vulkan")
    with pytest.raises(ValueError, match="'vulkan'.*ACRG_RENDERER"):
        requested_backend()


def test_forced_egl_that_fails_the_probe_raises(monkeypatch):
    monkeypatch.setattr(R, "cached_probe", lambda size=128: probe(egl_ok=False, problem="depth all far"))
    with pytest.raises(RendererError, match="forced.*depth all far"):
        resolve_backend("egl")
    assert resolve_backend("tiny").backend == "tiny"


def test_auto_logs_its_choice_once_per_process(monkeypatch, caplog):
    calls = []
    monkeypatch.setattr(R, "cached_probe", lambda size=128: calls.append(size) or probe(egl_ms=2.0))
    R._auto_choice.cache_clear()
    try:
        with caplog.at_level(logging.INFO, logger="acrg_bullet.sim.render"):
            first = resolve_backend("auto", 96)
            again = resolve_backend("auto", 96)
        assert first == again and first.backend == "egl" and calls == [96]
        assert any("chose egl" in r.getMessage() for r in caplog.records)
    finally:
        R._auto_choice.cache_clear()


def test_parse_gl_banner():
    text = "EGL device choice: -1 of 2.\nGL_VENDOR=Mesa/X.org\nGL_RENDERER=llvmpipe (LLVM 15.0.6, 256 bits)\n" \
           "GL_VERSION=4.5 (Core Profile) Mesa 22.3.6\n"
    gl = parse_gl_banner(text)
    assert (gl.vendor, gl.devices, gl.software) == ("Mesa/X.org", 2, True)
    assert not parse_gl_banner("GL_RENDERER=NVIDIA H100 80GB HBM3/PCIe/SSE2\n").software
    assert parse_gl_banner("").software  # nothing reported counts as software


def test_probe_passes_where_egl_loads():
    egl_or_skip()
    pr = R.probe_egl(64, frames=4)
    assert pr.egl_loads and pr.egl_ok, pr.problem
    assert pr.mask_agreement >= R.PROBE_MIN_MASK_AGREEMENT and pr.tiny_ms > 0 and pr.egl_ms > 0


# --- the two backends on committed rooms ---------------------------------------------------------

@pytest.mark.parametrize("name", ROOMS)
def test_backends_agree_on_masks_and_depth(both_rendered, name):
    room, pairs = both_rendered[name]
    uids = set(room.uids.values())
    for t, e in pairs:
        assert set(np.unique(t.seg)) <= uids and set(np.unique(e.seg)) <= uids  # body uids, no link bits
        same = t.seg == e.seg
        assert same.mean() >= MIN_MASK_AGREEMENT
        assert (instance_mask(t.seg, room) == instance_mask(e.seg, room)).mean() >= MIN_INSTANCE_AGREEMENT
        gap = np.abs(t.depth - e.depth)[same]
        assert np.median(gap) <= MAX_MEDIAN_DEPTH_GAP
        assert np.percentile(gap, 95) <= MAX_P95_DEPTH_GAP


@pytest.mark.parametrize("name", ROOMS)
def test_backends_agree_on_rgb(both_rendered, name):
    _, pairs = both_rendered[name]
    mads = [np.abs(t.rgb.astype(np.int16) - e.rgb).mean() for t, e in pairs]
    assert max(mads) <= MAX_RGB_MAD
    assert np.mean(mads) <= MAX_MEAN_RGB_MAD


def test_rooms_show_instances(both_rendered):
    for room, pairs in both_rendered.values():
        assert any((instance_mask(t.seg, room) >= 0).any() for t, _ in pairs)


def test_textured_frames_stay_within_the_cache_budget(tmp_path):
    """Textures must stay calm: TinyRenderer has no texture filtering, so detail costs cache bytes."""
    import h5py

    from acrg_bullet.data.cache import DEPTH_SCALE, FRAME_FILTERS

    sizes = []
    for name in FRAME_ROOMS:
        client, r = fresh("tiny")
        try:
            room = load_room(load_spec(name), client)
            cells = walkable_cells(room, walk_on_ids(room))
            views = [view_matrix(*cell_xy(cells[(k * 7919) % len(cells)]), 45 * (k % 8), 30 * ((k // 8) % 2))
                     for k in range(16)]
            frames = [r.render(v, 300) for v in views]
        finally:
            p.disconnect(client)
        rgb = np.stack([f.rgb for f in frames])
        depth = np.stack([np.round(f.depth * DEPTH_SCALE).clip(0, 65535).astype(np.uint16) for f in frames])
        with h5py.File(tmp_path / f"{name}.h5", "w") as f:
            for key, data in (("rgb", rgb), ("depth", depth)):
                ds = f.create_dataset(key, data=data, chunks=(1, *data.shape[1:]), **FRAME_FILTERS)
                sizes.append(sum(ds.id.get_chunk_info(i).size for i in range(len(frames))) / len(frames))
    kb = sum(sizes) / len(FRAME_ROOMS) / 1e3
    assert kb <= MAX_FRAME_KB, f"{kb:.1f} KB per 300 px frame (RGB + depth, Zstd-9): textures too busy"


def test_connect_rendering_honours_the_environment(monkeypatch):
    monkeypatch.setenv(R.RENDERER_ENV, "tiny")
    client, r = R.connect_rendering()
    try:
        assert r.backend == "tiny" and r.flag == p.ER_TINY_RENDERER and p.getNumBodies(physicsClientId=client) == 0
    finally:
        p.disconnect(client)


def test_a_second_live_egl_client_is_refused_and_a_later_one_works():
    """Two live EGL clients can segfault once one is unloaded, so the second is refused."""
    egl_or_skip()
    c1, r1 = fresh("egl")
    c2 = connect()
    try:
        with pytest.raises(R.EglBusyError, match="already holds the EGL plugin"):
            Renderer(c2, "egl")
        with pytest.raises(R.EglBusyError):
            R.probe_egl(32, frames=1)
        p.disconnect(c1)  # a disconnected client frees the plugin, even without close()
        r2 = Renderer(c2, "egl")
        wall = box(c2, [0, 2.05, 1.5], [3, 0.05, 3])
        depth = r2.render(view_matrix(0, 0, 0, 0), 32, expected_uids=[wall]).depth
        assert np.allclose(depth, 2.0, atol=2e-3)
        r2.close()
    finally:
        for c in (c1, c2):
            if p.isConnected(c):
                p.disconnect(c)


# --- process-wide state: file descriptors and the EGL registry -----------------------------------

def _open_fds() -> dict[int, str]:
    """The descriptors of this process and what they name (Linux: /proc/self/fd)."""
    out = {}
    for name in os.listdir("/proc/self/fd"):
        with contextlib.suppress(OSError):  # the listing's own descriptor is gone by now
            out[int(name)] = os.readlink(f"/proc/self/fd/{name}")
    return out


needs_proc = pytest.mark.skipif(not os.path.isdir("/proc/self/fd"), reason="needs /proc/self/fd (Linux)")


def _c_write(fd: int, text: str) -> Callable[[], int]:
    """A call that writes to a descriptor below Python's streams, as the EGL plugin's printf does."""
    return lambda: os.write(fd, text.encode())


@needs_proc
def test_redirections_leave_no_descriptor_open_and_restore_stdout():
    before = _open_fds()
    assert R.capture_output(_c_write(1, "banner\n"))[1] == "banner\n"
    assert R.silence_stdout(lambda: 7) == 7
    assert _open_fds() == before


@needs_proc
def test_concurrent_redirections_do_not_restore_each_others_descriptors(monkeypatch):
    """Two threads redirecting fd 1 at once, unserialised, can leave it on the other's closed temp file."""
    before, keep, dup2 = os.fstat(1), os.dup(1), os.dup2

    def slow_dup2(fd: int, fd2: int, inheritable: bool = True) -> int:
        out = dup2(fd, fd2, inheritable)
        time.sleep(0.001)  # let the other thread run here, as the scheduler sometimes does
        return out

    def work() -> None:
        for _ in range(10):
            R.silence_stdout(lambda: None)
            R.capture_output(lambda: None, (1,))

    monkeypatch.setattr(os, "dup2", slow_dup2)
    try:
        threads = [threading.Thread(target=work) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        after = os.fstat(1)
        assert (after.st_dev, after.st_ino) == (before.st_dev, before.st_ino), "fd 1 no longer names stdout"
    finally:
        dup2(keep, 1)  # repair the test process should it have failed
        os.close(keep)


def test_capture_restores_descriptors_when_the_call_raises():
    before = os.fstat(1)

    def fails() -> None:
        os.write(1, b"half a banner")
        raise RuntimeError("plugin failed")

    with pytest.raises(RuntimeError, match="plugin failed"):
        R.capture_output(fails)
    after = os.fstat(1)
    assert (after.st_dev, after.st_ino) == (before.st_dev, before.st_ino)


def test_capture_works_when_python_streams_are_replaced_or_missing(monkeypatch):
    monkeypatch.setattr(sys, "stdout", None)  # pythonw, some daemons
    monkeypatch.setattr(sys, "stderr", None)
    assert R.capture_output(_c_write(1, "banner"))[1] == "banner"
    notebook = io.StringIO()  # Jupyter's and pytest's streams write no descriptor
    monkeypatch.setattr(sys, "stdout", notebook)
    result, text = R.capture_output(lambda: print("the user's line") or _c_write(2, "plugin")())
    assert (result, text) == (6, "plugin") and notebook.getvalue() == "the user's line\n"


def test_python_output_around_a_capture_reaches_the_real_stream(tmp_path):
    """Text Python buffered before the capture, and printed after it, is the user's: never swallowed."""
    code = ("import os, sys\nfrom acrg_bullet.sim import render as R\n"
            "print('before', end='')\n"
            "_, text = R.capture_output(lambda: os.write(1, b'banner'))\n"
            "print('|after')\nsys.stderr.write(repr(text))\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert run.stdout == "before|after\n" and run.stderr.endswith("'banner'")


@needs_proc
def test_an_egl_client_leaves_the_process_descriptors_as_they_were():
    """Loading, rendering with and closing an EGL client keeps no descriptor open (in a fresh process)."""
    egl_or_skip()
    code = ("import os, json\nfrom acrg_bullet.sim import render as R\nfrom acrg_bullet.sim.world import connect\n"
            "import pybullet as p\n"
            "def fds():\n"
            "    return {f: os.readlink('/proc/self/fd/' + f) for f in os.listdir('/proc/self/fd')"
            " if os.path.exists('/proc/self/fd/' + f)}\n"
            "before = fds()\n"
            "c = connect()\nr = R.Renderer(c, 'egl')\nr.render(R.view_matrix(0, 0, 0, 0), 8)\n"
            "r.close()\np.disconnect(c)\n"
            "after = fds()\n"
            "print(json.dumps({f: t for f, t in after.items() if before.get(f) != t}))\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    new = json.loads(run.stdout.strip().splitlines()[-1])
    ours = {f: t for f, t in new.items() if t == os.devnull or t.endswith("(deleted)")}
    assert not ours, f"descriptors left open: {ours}"


def test_close_after_the_user_disconnected_the_client_is_harmless():
    egl_or_skip()
    c1, r1 = fresh("egl")
    p.disconnect(c1)  # by the user, not through r1.close()
    r1.close()
    assert r1.plugin is None and egl_clients() == [] and not holds_egl(c1)
    r1.close()  # twice: still nothing to do
    c2, r2 = fresh("egl")  # the plugin is free again
    try:
        assert egl_clients() == [c2] and r2.plugin is not None
        wall = box(c2, [0, 2.05, 1.5], [3, 0.05, 3])
        frame = r2.render(view_matrix(0, 0, 0, 0), 32, expected_uids=[wall])  # EGL draws the new client's body
        assert wall in np.unique(frame.seg)
        r2.close()
        assert r2.plugin is None and egl_clients() == []
    finally:
        p.disconnect(c2)


def test_a_stale_renderer_leaves_the_client_that_reused_its_id_alone():
    """PyBullet gives a disconnected client's id to the next connection: closing the old renderer
    must not unload the new client's plugin (its bodies would go invisible) nor free its registry entry."""
    egl_or_skip()
    c1, r1 = fresh("egl")
    p.disconnect(c1)
    c2, r2 = fresh("egl")
    c3 = connect()
    try:
        assert c2 == c1, "PyBullet no longer reuses client ids: this hazard is gone"
        wall = box(c2, [0, 2.05, 1.5], [3, 0.05, 3])
        first = r2.render(view_matrix(0, 0, 0, 0), 32, expected_uids=[wall])
        r1.close()
        again = r2.render(view_matrix(0, 0, 0, 0), 32, expected_uids=[wall])
        assert np.array_equal(first.seg, again.seg) and np.array_equal(first.rgb, again.rgb)
        with pytest.raises(R.EglBusyError):
            Renderer(c3, "egl")  # c2 still holds the plugin
        r2.close()
    finally:
        for c in (c2, c3):
            if p.isConnected(c):
                p.disconnect(c)


def test_an_id_reused_by_connect_is_not_taken_for_an_egl_client():
    egl_or_skip()
    c1, _ = fresh("egl")
    p.disconnect(c1)
    tiny, c2 = connect(), connect()
    try:
        assert tiny == c1, "PyBullet no longer reuses client ids: this hazard is gone"
        assert not holds_egl(tiny) and egl_clients() == []  # connect() cleared the id it handed out
        r = Renderer(c2, "egl")  # not refused as if c1's plugin were still live
        assert r.plugin is not None and egl_clients() == [c2]
        r.close()
        assert egl_clients() == []
    finally:
        p.disconnect(tiny)
        p.disconnect(c2)


def test_egl_clients_are_registered_one_at_a_time_across_threads(monkeypatch):
    """The busy check and the registration are one step: two threads cannot both load the plugin."""
    def slow_load(*args, **kwargs) -> int:
        time.sleep(0.05)  # the other thread runs its busy check meanwhile
        return 3

    monkeypatch.setattr(R, "egl_plugin_path", lambda: "eglRenderer.so")
    monkeypatch.setattr(p, "loadPlugin", slow_load)
    clients = [connect(), connect()]
    outcomes: list[str] = []

    def load(client: int) -> None:
        try:
            R.load_egl(client)
            outcomes.append("loaded")
        except R.EglBusyError:
            outcomes.append("busy")

    try:
        threads = [threading.Thread(target=load, args=(c,)) for c in clients]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert sorted(outcomes) == ["busy", "loaded"]
    finally:
        for c in clients:
            p.disconnect(c)  # frees the (fake) registration
