import math
from types import SimpleNamespace

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.config import FOV_DEG, VISIBILITY_DISTANCE
from acrg_bullet.sim.render import BadFrameError, Frame, render, view_matrix
from acrg_bullet.sim.visibility import (
    MIN_VISIBLE_PIXELS_300,
    instance_ids,
    instance_mask,
    instance_stats,
    instance_uids,
    label_stats,
    min_pixels,
    ray_factors,
    visible_instances,
)
from acrg_bullet.sim.world import connect


def slow_stats(labels, depth, n, fov):
    """Per-pixel loops: pixels, box (x2, y2 exclusive), mean depth, nearest ray distance."""
    h, w = labels.shape
    f = (h / 2) / math.tan(math.radians(fov) / 2)
    out = []
    for lab in range(n):
        px, xs, ys, ds, rs = 0, [], [], [], []
        for v in range(h):
            for u in range(w):
                if labels[v, u] == lab:
                    px += 1
                    xs.append(u)
                    ys.append(v)
                    if not math.isfinite(depth[v, u]):
                        continue
                    ds.append(float(depth[v, u]))
                    rs.append(float(depth[v, u]) * math.sqrt(1 + ((u + 0.5 - w / 2) / f) ** 2
                                                             + ((v + 0.5 - h / 2) / f) ** 2))
        box = (min(xs), min(ys), max(xs) + 1, max(ys) + 1) if px else (0, 0, 0, 0)
        out.append((px, box, sum(ds) / len(ds) if ds else math.nan, min(rs) if rs else math.inf))
    return out


def test_min_pixels():
    assert min_pixels(300) == MIN_VISIBLE_PIXELS_300
    assert min_pixels(600) == 4 * MIN_VISIBLE_PIXELS_300
    assert min_pixels(150) == math.ceil(MIN_VISIBLE_PIXELS_300 / 4)
    assert min_pixels(64) == 3 and min_pixels(8) == 2  # floor
    assert all(min_pixels(a) <= min_pixels(b) for a, b in zip(range(1, 400), range(2, 401)))
    with pytest.raises(ValueError, match="frame size 0"):
        min_pixels(0)


@pytest.mark.parametrize("seed", range(6))
def test_label_stats_matches_slow_reference(seed):
    rng = np.random.default_rng(seed)
    h, w = int(rng.integers(5, 40)), int(rng.integers(5, 40))
    n = int(rng.integers(1, 7))
    labels = rng.integers(-1, n + 1, size=(h, w))  # label n stays absent
    if seed % 2:  # blobs rather than noise
        labels = np.where(rng.random((h, w)) < 0.3, -1, np.repeat(np.repeat(labels[::5, ::5], 5, 0), 5, 1)[:h, :w])
    depth = rng.uniform(0.1, 5.0, size=(h, w)).astype(np.float32)
    depth[rng.random((h, w)) < 0.05 * (seed % 3)] = np.nan  # the renderer's NaN pixels
    fov = float(rng.uniform(40, 120))
    st = label_stats(labels, depth, n + 1, fov)
    for lab, (px, box, md, near) in enumerate(slow_stats(labels, depth, n + 1, fov)):
        assert st.pixels[lab] == px
        assert tuple(st.boxes[lab]) == box
        if math.isnan(md):
            assert math.isnan(st.mean_depth[lab]) and st.nearest[lab] == math.inf
        else:
            assert st.mean_depth[lab] == pytest.approx(md, rel=1e-9)
            assert st.nearest[lab] == pytest.approx(near, rel=1e-6)


def test_label_stats_errors():
    with pytest.raises(ValueError, match="depth shape"):
        label_stats(np.zeros((4, 4), int), np.zeros((4, 5)), 1)
    with pytest.raises(ValueError, match="n_labels"):
        label_stats(np.full((4, 4), 3), np.zeros((4, 4)), 2)


def test_ray_factors():
    r = ray_factors(4, 4, 90.0)  # f = 2 px
    assert r[0, 0] == pytest.approx(math.sqrt(1 + 2 * 0.75 ** 2))
    assert r[1, 2] == pytest.approx(math.sqrt(1 + 2 * 0.25 ** 2))
    assert r.min() >= 1.0 and not r.flags.writeable


def test_visible_instances_thresholds_and_mapping():
    seg = np.full((300, 300), -1, np.int32)
    depth = np.full((300, 300), 3.0, np.float32)
    seg[140:160, 140:160] = 7  # 400 px, 1.2 m: visible
    depth[140:160, 140:160] = 1.2
    seg[10:15, 10:15] = 8  # 25 px: too few
    depth[10:15, 10:15] = 0.5  # near: the ray to this corner is 1.86 x the axis depth
    seg[200:230, 0:30] = 9  # 900 px but 2 m away
    depth[200:230, 0:30] = 2.0
    seg[0:10, 290:300] = 10  # two bodies of one instance, 50 px together... and the
    seg[290:300, 290:300] = 11  # ... second one counts too (100 px)
    depth[seg >= 10] = 0.5
    seg[0:5, 0:5] = 3  # a wall (unmapped)
    depth[0:5, 0:5] = 0.2
    frame = Frame(np.zeros((300, 300, 3), np.uint8), depth, seg)
    vis = visible_instances(frame, {7: "Bowl_1", 8: "CellPhone_1", 9: "Fridge_1", 10: "Sink_1", 11: "Sink_1"})
    assert list(vis) == ["Bowl_1", "Sink_1"]
    assert vis["Bowl_1"].pixels == 400 and vis["Bowl_1"].box == (140, 140, 160, 160)
    assert vis["Bowl_1"].mean_depth == pytest.approx(1.2) and vis["Bowl_1"].nearest > 1.2
    assert vis["Sink_1"].pixels == 200 and vis["Sink_1"].box == (290, 0, 300, 300)
    assert "CellPhone_1" in visible_instances(frame, {8: "CellPhone_1"}, min_px=25)
    assert "Fridge_1" in visible_instances(frame, {9: "Fridge_1"}, max_distance=3.0)  # nearest ray 2.88 m
    assert visible_instances(frame, {}) == {}


def test_camera_model_matches_the_renderer():
    """A 1 m wide board 2 m ahead: axis depth 2 everywhere on it, width f * 1 / 2 pixels."""
    client = connect()
    try:
        half = [0.5, 0.01, 0.5]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        uid = p.createMultiBody(0, col, vis, [0.0, 2.0 + half[1], 1.5], physicsClientId=client)
        size = 96
        frame = render(client, view_matrix(0.0, 0.0, 0, 0), size)
        mask = frame.seg == uid
        assert np.allclose(frame.depth[mask], 2.0, atol=0.01)
        f = (size / 2) / math.tan(math.radians(FOV_DEG) / 2)
        v = visible_instances(frame, {uid: "Board_1"}, max_distance=10.0)["Board_1"]
        assert abs((v.box[2] - v.box[0]) - f * 1.0 / 2.0) <= 1.5
        assert abs((v.box[3] - v.box[1]) - f * 1.0 / 2.0) <= 1.5
        assert v.nearest == pytest.approx(2.0, abs=0.02)
        assert v.nearest > VISIBILITY_DISTANCE and visible_instances(frame, {uid: "Board_1"}) == {}
        # off-axis pixels: ray distance to the board plane = 2 / cos(angle off the axis)
        rays = frame.depth * ray_factors(size, size)
        vs, us = np.nonzero(mask)
        k = int(np.argmax(us))
        x = (us[k] + 0.5 - size / 2) / f * 2.0
        y = (vs[k] + 0.5 - size / 2) / f * 2.0
        assert rays[vs[k], us[k]] == pytest.approx(math.sqrt(4 + x * x + y * y), abs=0.02)
    finally:
        p.disconnect(client)


# --- instance masks -----------------------------------------------------------------------------

def fake_room(rng: np.random.Generator, n_bodies: int) -> SimpleNamespace:
    uids = rng.permutation(n_bodies)
    names = [f"Wall_{k}" if k < 3 else f"Obj_{k:02d}" for k in range(n_bodies)]
    return SimpleNamespace(uids=dict(zip(names, map(int, uids))), structure=set(names[:3]))


def test_instance_mask_matches_a_slow_reference_on_random_data():
    rng = np.random.default_rng(1)
    for _ in range(5):
        room = fake_room(rng, int(rng.integers(4, 40)))
        seg = rng.integers(-1, len(room.uids), size=(17, 23)).astype(np.int32)
        ids = instance_ids(room)
        by_uid = {room.uids[name]: k for k, name in enumerate(ids)}
        ref = np.array([[by_uid.get(int(u), -1) for u in row] for row in seg], np.int16)
        got = instance_mask(seg, room)
        assert got.dtype == np.int16
        np.testing.assert_array_equal(got, ref)
        shuffled = list(rng.permutation(ids))  # any index order, as a cache's instance list gives
        ref = np.array([[shuffled.index(ids[k]) if k >= 0 else -1 for k in row] for row in ref], np.int16)
        np.testing.assert_array_equal(instance_mask(seg, room, shuffled), ref)
    assert ids == sorted(ids) and not any(n.startswith("Wall") for n in ids)


def test_instance_mask_refuses_ids_outside_the_room():
    room = fake_room(np.random.default_rng(2), 6)
    with pytest.raises(BadFrameError, match="outside"):
        instance_mask(np.array([[6]]), room)
    with pytest.raises(ValueError, match="Obj_99"):
        instance_mask(np.array([[0]]), room, ["Obj_99"])


def test_instance_stats_and_visible_instances_read_one_mapping():
    """The cache's per-state statistics and the ad-hoc query agree on every instance of a frame."""
    rng = np.random.default_rng(4)
    room = fake_room(rng, 12)
    seg = np.repeat(np.repeat(rng.integers(-1, 12, size=(6, 6)), 8, 0), 8, 1).astype(np.int32)
    depth = rng.uniform(0.3, 1.2, size=seg.shape).astype(np.float32)
    frame = Frame(np.zeros(seg.shape + (3,), np.uint8), depth, seg)
    ids = instance_ids(room)
    stats = instance_stats(frame, room, ids)
    seen = visible_instances(frame, instance_uids(room), min_px=1, max_distance=10.0)
    assert list(seen) == [ids[k] for k in np.flatnonzero(stats.pixels)]
    for k, name in enumerate(ids):
        if name in seen:
            assert seen[name].pixels == stats.pixels[k] and seen[name].box == tuple(stats.boxes[k])
