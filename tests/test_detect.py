"""RoIAlign against a slow reference loop, and the oracle detector's DETR / ORG rows on synthetic inputs."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.sim.visibility import min_pixels
from agents.perception.detect import (
    DETR_BOX,
    DETR_FEATURE,
    DETR_LABEL,
    DETR_PAD_ROW,
    DETR_SCORE,
    DETR_UNUSED,
    MAX_DETR_ROWS,
    NO_OBJECT,
    ORG_BOX,
    ORG_FEATURE,
    ORG_SCORE,
    DetectorInputs,
    NoiseModel,
    OracleDetector,
    box_depths,
    pad_detr,
    target_labels,
)
from agents.perception.roi_align import roi_align, roi_align_mean

torch.set_num_threads(1)


# --- RoIAlign --------------------------------------------------------------------------------------


def _bilinear(fm: np.ndarray, y: float, x: float) -> np.ndarray:
    """One point of a [C, H, W] map, as torchvision's ``bilinear_interpolate`` (roi_align_kernel.cpp)."""
    _, h, w = fm.shape
    if y < -1.0 or y > h or x < -1.0 or x > w:
        return np.zeros(fm.shape[0])
    y, x = max(y, 0.0), max(x, 0.0)
    y_low, x_low = int(y), int(x)
    if y_low >= h - 1:
        y_low = y_high = h - 1
        y = float(y_low)
    else:
        y_high = y_low + 1
    if x_low >= w - 1:
        x_low = x_high = w - 1
        x = float(x_low)
    else:
        x_high = x_low + 1
    ly, lx = y - y_low, x - x_low
    hy, hx = 1.0 - ly, 1.0 - lx
    return (hy * hx * fm[:, y_low, x_low] + hy * lx * fm[:, y_low, x_high]
            + ly * hx * fm[:, y_high, x_low] + ly * lx * fm[:, y_high, x_high])


def _roi_align_reference(feat: np.ndarray, boxes: np.ndarray, oh: int, ow: int, scale: float, sr: int,
                         aligned: bool) -> np.ndarray:
    """The definition, one sample at a time, in float64."""
    out = np.zeros((len(boxes), feat.shape[1], oh, ow))
    offset = 0.5 if aligned else 0.0
    for k, (b, x1, y1, x2, y2) in enumerate(boxes):
        sx, sy = x1 * scale - offset, y1 * scale - offset
        rw, rh = x2 * scale - offset - sx, y2 * scale - offset - sy
        if not aligned:
            rw, rh = max(rw, 1.0), max(rh, 1.0)
        bh, bw = rh / oh, rw / ow
        for ph in range(oh):
            for pw in range(ow):
                acc = np.zeros(feat.shape[1])
                for iy in range(sr):
                    for ix in range(sr):
                        acc += _bilinear(feat[int(b)].astype(np.float64), sy + ph * bh + (iy + 0.5) * bh / sr,
                                         sx + pw * bw + (ix + 0.5) * bw / sr)
                out[k, :, ph, pw] = acc / (sr * sr)
    return out


def _random_boxes(rng: np.random.Generator, n: int, n_batch: int, frame: float) -> np.ndarray:
    """Boxes of 0.3 px to 1.5 frames, centred anywhere from -0.2 to 1.2 frames: many partly or wholly outside."""
    centre = rng.uniform(-0.2 * frame, 1.2 * frame, (n, 2))
    size = np.exp(rng.uniform(np.log(0.3), np.log(1.5 * frame), (n, 2)))
    return np.concatenate([rng.integers(0, n_batch, (n, 1)), centre - size / 2, centre + size / 2], axis=1)


@pytest.mark.parametrize("shape", [(7, 9), (14, 14), (1, 5)])
@pytest.mark.parametrize("aligned", [True, False])
def test_roi_align_matches_reference(shape, aligned):
    rng = np.random.default_rng(hash(shape) % 1000 + aligned)
    h, w = shape
    feat = rng.normal(size=(3, 4, h, w)).astype(np.float32)
    boxes = _random_boxes(rng, 20, 3, 100.0)
    ft, bt = torch.from_numpy(feat), torch.from_numpy(boxes)
    for sr, size in ((1, (3, 2)), (2, (7, 7)), (3, (2, 5))):
        ref = _roi_align_reference(feat, boxes, *size, w / 100, sr, aligned)
        got = roi_align(ft, bt.float(), size, w / 100, sr, aligned)
        assert got.shape == (20, 4, *size) and got.dtype == torch.float32
        np.testing.assert_allclose(got.numpy(), ref, atol=1e-5, rtol=0)
        np.testing.assert_allclose(roi_align(ft.double(), bt, size, w / 100, sr, aligned).numpy(), ref, atol=1e-10)
        mean = roi_align_mean(ft, bt, size, w / 100, sr, aligned)
        np.testing.assert_allclose(mean.numpy(), ref.mean(axis=(2, 3)), atol=1e-5, rtol=0)
        np.testing.assert_allclose(mean.numpy(), got.mean(dim=(2, 3)).numpy(), atol=1e-5, rtol=0)


def test_roi_align_edges():
    feat = torch.randn(2, 3, 5, 5, requires_grad=True)
    assert roi_align(feat, torch.zeros(0, 5), 4, 1.0).shape == (0, 3, 4, 4)
    assert roi_align_mean(feat, torch.zeros(0, 5), 4, 1.0).shape == (0, 3)
    # boxes all from image 1 only, and unevenly spread: the grouping must not mix images
    boxes = torch.tensor([[1, 0, 0, 5, 5], [1, 1, 1, 3, 2], [0, 2, 2, 4, 4]], dtype=torch.float32)
    full = roi_align(feat, boxes, 2, 1.0)
    for k in range(3):
        alone = roi_align(feat, boxes[k:k + 1], 2, 1.0)[0]
        np.testing.assert_allclose(full[k].detach().numpy(), alone.detach().numpy(), atol=1e-6)
    (full.sum() + roi_align_mean(feat, boxes, 2, 1.0).sum()).backward()  # the learned detector trains through it
    assert feat.grad is not None and feat.grad.abs().sum() > 0
    with pytest.raises(ValueError, match="adaptive"):
        roi_align(feat, boxes, 2, 1.0, sampling_ratio=0)
    with pytest.raises(ValueError, match="batch indices"):
        roi_align(feat, torch.tensor([[2.0, 0, 0, 1, 1]]), 2, 1.0)


# --- synthetic detector inputs ---------------------------------------------------------------------


def _gen(seed: int) -> torch.Generator:
    return torch.Generator().manual_seed(seed)


def _inputs(pixels, boxes, labels, size=100, states=None, room="Kitchen_01", seed=0, depth_res=None,
            layer3=None, layer4=None, gt_holes=False) -> DetectorInputs:
    pixels = np.asarray(pixels, np.int32)
    n = pixels.shape[0]
    rng = np.random.default_rng(seed)
    gt = rng.uniform(0.5, 5.0, (n, size, size)).astype(np.float32)
    if gt_holes:
        gt[rng.random(gt.shape) < 0.3] = 0.0
    h = depth_res or size // 2
    return DetectorInputs(
        pixels=pixels, boxes=np.asarray(boxes, np.int16).reshape(n, -1, 4), labels=np.asarray(labels, np.int64),
        frame_size=size,
        layer3=torch.randn(n, 256, 14, 14, generator=_gen(seed)) if layer3 is None else layer3,
        layer4=torch.randn(n, 512, 7, 7, generator=_gen(seed + 1)) if layer4 is None else layer4,
        depth_pred=torch.rand(n, h, h + 3, generator=_gen(seed + 2)) * 5, depth_gt=gt,
        states=np.arange(n) if states is None else np.asarray(states, np.int64), room=room)


def _random_scene(n: int, m: int, size: int = 100, seed: int = 0, visible: float = 0.6) -> DetectorInputs:
    rng = np.random.default_rng(seed)
    wh = rng.integers(2, size // 2, (n, m, 2))
    xy = rng.integers(0, size - wh)
    boxes = np.concatenate([xy, xy + wh], axis=2)
    pixels = (wh.prod(axis=2) * rng.uniform(0.2, 1.0, (n, m))).astype(np.int32)
    pixels[rng.random((n, m)) > visible] = 0
    return _inputs(pixels, boxes, rng.integers(0, 23, m), size=size, seed=seed)


def test_detr_rows_format():
    batch = _random_scene(6, 40, size=128)
    dets = OracleDetector().detect(batch)
    assert len(dets) == 6
    for b, d in enumerate(dets):
        k = len(d.detr)
        assert d.detr.shape == (k, 264) and d.detr.dtype == np.float32 and d.detr_depth.shape == (k, 2)
        inst = d.detr_instance
        labels = batch.labels[inst]
        np.testing.assert_array_equal(d.detr[:, DETR_LABEL], labels)
        assert np.all((labels >= 1) & (labels <= 22))
        assert np.all(d.detr[:, DETR_UNUSED] == 0) and np.all(d.detr[:, DETR_SCORE] == 1.0)
        np.testing.assert_allclose(d.detr[:, DETR_BOX], batch.boxes[b, inst].astype(np.float64) * 300 / 128, rtol=1e-6)
        px = batch.pixels[b, inst]
        assert np.all(np.diff(px) <= 0), "rows sorted by visible pixels when confidences tie"
        want = np.flatnonzero((batch.labels > 0) & (batch.pixels[b] >= min_pixels(128)))
        assert sorted(inst) == sorted(want)
        padded = pad_detr(d.detr)
        assert padded.shape == (MAX_DETR_ROWS, 264)
        np.testing.assert_array_equal(padded[:k], d.detr)
        assert np.all(padded[k:] == DETR_PAD_ROW)
    assert DETR_PAD_ROW[DETR_LABEL] == NO_OBJECT == 23 and DETR_PAD_ROW.sum() == 23
    assert not DETR_PAD_ROW.flags.writeable
    assert (DETR_FEATURE, DETR_SCORE, DETR_BOX) == (slice(0, 256), 256, slice(260, 264))
    assert (ORG_FEATURE, ORG_BOX, ORG_SCORE) == (slice(0, 512), slice(512, 516), 516)


def test_at_most_100_rows_the_largest():
    m = 150
    pixels = np.arange(1, m + 1)[None] * 10  # all above threshold, all distinct
    boxes = np.tile([10, 10, 30, 40], (1, m, 1))
    d = OracleDetector().detect(_inputs(pixels, boxes, np.full(m, 5)))[0]
    assert len(d.detr) == MAX_DETR_ROWS
    np.testing.assert_array_equal(d.detr_instance, np.arange(m - 1, m - 1 - MAX_DETR_ROWS, -1))


def test_non_targets_and_small_instances_not_detected():
    size = 100
    thr = min_pixels(size)
    assert OracleDetector().threshold(size) == thr and OracleDetector(min_pixels=7).threshold(size) == 7
    pixels = [[500, 900, thr, thr - 1, 0]]
    boxes = [[[0, 0, 30, 30], [10, 10, 60, 60], [5, 5, 15, 15], [20, 20, 30, 30], [0, 0, 0, 0]]]
    labels = [3, 0, 4, 5, 6]  # instance 1 (the largest) is not a target
    d = OracleDetector().detect(_inputs(pixels, boxes, labels, size=size))[0]
    np.testing.assert_array_equal(d.detr_instance, [0, 2])
    assert np.flatnonzero(d.org_present).tolist() == [2, 3]  # labels 3 and 4 -> rows 2 and 3
    assert len(OracleDetector(min_pixels=501).detect(_inputs(pixels, boxes, labels, size=size))[0].detr) == 0


def test_org_rows_largest_instance_per_category():
    pixels = [[100, 300, 200, 50, 400], [0, 0, 0, 0, 80]]
    boxes = np.array([[[0, 0, 20, 20], [10, 10, 50, 40], [30, 30, 60, 60], [0, 50, 10, 60], [60, 0, 100, 30]]] * 2)
    labels = [7, 7, 7, 1, 22]
    batch = _inputs(pixels, boxes, labels)
    dets = OracleDetector().detect(batch)
    d = dets[0]
    assert d.org.shape == (22, 517) and d.org_present.dtype == bool and d.org_depth.shape == (22, 2)
    assert np.flatnonzero(d.org_present).tolist() == [0, 6, 21]
    assert d.org_instance[6] == 1 and d.org_instance[0] == 3 and d.org_instance[21] == 4
    np.testing.assert_allclose(d.org[6, ORG_BOX], np.array([10, 10, 50, 40]) * 3.0)
    assert np.all(d.org[d.org_present, ORG_SCORE] == 1.0)
    absent = ~d.org_present
    assert np.all(d.org[absent] == 0) and np.all(d.org_depth[absent] == 0) and np.all(d.org_instance[absent] == -1)
    # the ORG appearance is layer4 pooled over the box, the DETR one layer3
    rois = torch.tensor([[0, 10, 10, 50, 40]], dtype=torch.float64)
    np.testing.assert_allclose(d.org[6, ORG_FEATURE], roi_align(batch.layer4, rois.float(), 7, 7 / 100)
                               .mean(dim=(2, 3))[0].numpy(), atol=1e-5)
    row = int(np.flatnonzero(d.detr_instance == 1)[0])
    np.testing.assert_allclose(d.detr[row, DETR_FEATURE], roi_align(batch.layer3, rois.float(), 7, 14 / 100)
                               .mean(dim=(2, 3))[0].numpy(), atol=1e-5)
    assert np.flatnonzero(dets[1].org_present).tolist() == [21]


def _depth_reference(pred: np.ndarray, gt: np.ndarray, batch, boxes, size: int) -> np.ndarray:
    out = []
    for b, (x1, y1, x2, y2) in zip(batch, boxes, strict=True):
        h, w = pred.shape[1:]
        c = [int(np.floor(x1 * w / size)), int(np.floor(y1 * h / size))]
        c = [min(max(c[0], 0), w - 1), min(max(c[1], 0), h - 1)]
        e = [min(max(int(np.ceil(x2 * w / size)), c[0] + 1), w), min(max(int(np.ceil(y2 * h / size)), c[1] + 1), h)]
        p = pred[b, c[1]:e[1], c[0]:e[0]].astype(np.float64).mean()
        g = gt[b, int(np.floor(y1)):max(int(np.ceil(y2)), int(np.floor(y1)) + 1),
               int(np.floor(x1)):max(int(np.ceil(x2)), int(np.floor(x1)) + 1)].astype(np.float64)
        out.append([p, g[g > 0].mean() if (g > 0).any() else 0.0])
    return np.array(out)


@pytest.mark.parametrize("holes", [False, True])
def test_box_depths_match_reference(holes):
    rng = np.random.default_rng(3)
    batch = _inputs(np.zeros((4, 1)), np.zeros((4, 1, 4)), [0], size=90, depth_res=37, gt_holes=holes)
    idx = rng.integers(0, 4, 60)
    lo = rng.uniform(0, 85, (60, 2))
    boxes = np.concatenate([lo, np.minimum(lo + rng.uniform(1, 60, (60, 2)), 90)], axis=1)
    boxes[:10] = np.round(boxes[:10])  # integer boxes too
    boxes[10] = [89, 89, 90, 90]  # one pixel at the far corner
    boxes[11] = [0, 0, 90, 90]  # the whole frame
    got = box_depths(batch.depth_pred, batch.depth_gt, idx, boxes, 90)
    want = _depth_reference(batch.depth_pred.numpy(), batch.depth_gt, idx, boxes, 90)
    np.testing.assert_allclose(got, want, rtol=2e-6, atol=1e-6)
    empty = np.zeros((1, 90, 90), np.float32)  # no valid ground truth inside: 0
    assert box_depths(torch.ones(1, 10, 10), empty, [0], np.array([[5, 5, 20, 20]]), 90)[0, 1] == 0.0


def test_row_depths_are_box_depths():
    batch = _random_scene(5, 30)
    for d, b in zip(OracleDetector(noise=NoiseModel()).detect(batch), range(5), strict=True):
        if len(d.detr):
            boxes = d.detr[:, DETR_BOX] / 3.0
            want = _depth_reference(batch.depth_pred.numpy(), batch.depth_gt, [b] * len(boxes), boxes, 100)
            np.testing.assert_allclose(d.detr_depth, want, rtol=1e-5, atol=1e-5)


def test_empty_state():
    batch = _inputs(np.zeros((2, 3)), np.zeros((2, 3, 4)), [1, 2, 3])
    for det in (OracleDetector(), OracleDetector(noise=NoiseModel())):
        for d in det.detect(batch):
            assert d.detr.shape == (0, 264) and d.detr_depth.shape == (0, 2) and d.detr_instance.shape == (0,)
            assert not d.org_present.any() and np.all(d.org == 0) and np.all(d.org_depth == 0)
            assert pad_detr(d.detr).shape == (100, 264)
    none = _inputs(np.zeros((1, 0)), np.zeros((1, 0, 4)), np.zeros(0))  # a room without instances
    assert len(OracleDetector().detect(none)[0].detr) == 0


def test_constant_map_pools_the_constant():
    size = 100
    boxes = [[[0, 0, 100, 100], [0, 0, 3, 2], [97, 98, 100, 100], [40, 10, 41, 90], [13, 57, 29, 61]]]
    batch = _inputs([[9000, 10, 10, 80, 60]], boxes, [1, 2, 3, 4, 5], size=size,
                    layer3=torch.full((1, 256, 14, 14), 2.5), layer4=torch.full((1, 512, 7, 7), -1.25))
    d = OracleDetector(min_pixels=1).detect(batch)[0]
    assert len(d.detr) == 5
    np.testing.assert_allclose(d.detr[:, DETR_FEATURE], 2.5, rtol=1e-6)
    np.testing.assert_allclose(d.org[:5, ORG_FEATURE], -1.25, rtol=1e-6)


def test_batched_equals_one_by_one():
    batch = _random_scene(5, 30, seed=4)
    for det in (OracleDetector(), OracleDetector(noise=NoiseModel(seed=3))):
        together = det.detect(batch)
        for b in range(5):
            one = _inputs(batch.pixels[b:b + 1], batch.boxes[b:b + 1], batch.labels, states=batch.states[b:b + 1],
                          layer3=batch.layer3[b:b + 1], layer4=batch.layer4[b:b + 1])
            one.depth_pred, one.depth_gt = batch.depth_pred[b:b + 1], batch.depth_gt[b:b + 1]
            alone = det.detect(one)[0]
            for name in ("detr", "detr_depth", "org", "org_depth"):
                np.testing.assert_allclose(getattr(alone, name), getattr(together[b], name), atol=1e-5, rtol=1e-6)
            np.testing.assert_array_equal(alone.org_present, together[b].org_present)


# --- noise -----------------------------------------------------------------------------------------


def test_noise_deterministic_per_seed_room_state():
    batch = _random_scene(4, 60, seed=5, visible=1.0)
    det = OracleDetector(noise=NoiseModel(seed=1, confusion=0.3))
    a, b = det.detect(batch), det.detect(batch)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x.detr, y.detr)
    # the same view as state 0 and state 1 gets other noise; so does another state index, room or seed
    twice = _inputs(np.repeat(batch.pixels[:1], 2, 0), np.repeat(batch.boxes[:1], 2, 0), batch.labels, seed=5,
                    layer3=batch.layer3[:1].repeat(2, 1, 1, 1), layer4=batch.layer4[:1].repeat(2, 1, 1, 1))
    x, y = det.detect(twice)
    assert not np.array_equal(x.detr[:, DETR_SCORE], y.detr[:, DETR_SCORE][:len(x.detr)])
    for variant in (dict(states=[7, 1, 2, 3]), dict(room="Kitchen_02")):
        other = _inputs(batch.pixels, batch.boxes, batch.labels, seed=5, **variant)
        assert not np.array_equal(OracleDetector(noise=NoiseModel(seed=1, confusion=0.3)).detect(other)[0].detr,
                                  a[0].detr)
    assert not np.array_equal(OracleDetector(noise=NoiseModel(seed=2, confusion=0.3)).detect(batch)[0].detr, a[0].detr)
    assert det.name == "oracle-noisy" and OracleDetector().name == "oracle"
    s = det.settings()
    json.dumps(s)
    assert s["noise"]["seed"] == 1 and s["noise"]["confusion"] == 0.3 and OracleDetector().settings()["noise"] is None


def test_noise_rates():
    noise = NoiseModel(seed=0, confusion=0.1)
    size, m, n = 100, 400, 50
    rng = np.random.default_rng(0)
    small, large = 10, 2500  # area fractions 0.001 and 0.25
    pixels = np.where(np.arange(m) % 2 == 0, small, large)
    boxes = np.array([[30, 30, 70, 70]] * m, np.float64)
    labels = rng.integers(1, 23, m)
    kept, jittered, new, conf = (np.stack(v) for v in zip(*(noise.perturb("R", s, pixels, boxes, labels, size)
                                                             for s in range(n)), strict=True))
    p_small, p_large = noise.miss_probability(np.array([small, large]) / size**2)
    assert abs(p_small - (0.5 * np.exp(-0.5) + 0.02)) < 1e-12 and abs(p_large - 0.02) < 1e-9
    # 10,000 draws per size: 3 sigma of a rate is below 0.015
    assert abs((~kept[:, ::2]).mean() - p_small) < 0.015 and abs((~kept[:, 1::2]).mean() - p_large) < 0.005
    confused = new != labels
    assert abs(confused.mean() - 0.1) < 0.01 and np.all((new >= 1) & (new <= 22))
    assert np.std(jittered - boxes) == pytest.approx(0.1 * 40, rel=0.05)
    mean_b = noise.conf_b + noise.conf_small_b * np.exp(-0.25 / noise.miss_area)  # large, unconfused
    clean_large = ~confused[:, 1::2]
    assert conf[:, 1::2][clean_large].mean() == pytest.approx(noise.conf_a / (noise.conf_a + mean_b), abs=0.01)
    assert conf[:, ::2].mean() < conf[:, 1::2][clean_large].mean() - 0.1  # small ones score lower
    assert conf[:, 1::2][~clean_large].mean() < conf[:, 1::2][clean_large].mean() - 0.1  # and confused ones
    assert np.all((conf > 0) & (conf < 1))
    # jittered boxes stay in the frame with at least one pixel
    corners = np.array([[0, 0, 3, 100], [97, 99, 100, 100]] * 25)
    edge = noise.perturb("R", 0, np.full(50, 500), corners, np.ones(50), 100)
    assert np.all(edge[1] >= 0) and np.all(edge[1] <= 100) and np.all(edge[1][:, 2:] - edge[1][:, :2] >= 1)


def test_noisy_rows_sorted_by_confidence():
    d = OracleDetector(noise=NoiseModel()).detect(_random_scene(1, 80, seed=6, visible=1.0))[0]
    assert len(d.detr) > 10 and np.all(np.diff(d.detr[:, DETR_SCORE]) <= 0) and np.all(d.detr[:, DETR_SCORE] < 1)
    present = np.flatnonzero(d.org_present)  # the ORG row is the most confident detection of its label
    for c in present:
        same = d.detr[d.detr[:, DETR_LABEL] == c + 1, DETR_SCORE]
        assert d.org[c, ORG_SCORE] == pytest.approx(same.max())


def test_inputs_checked_and_labels():
    with pytest.raises(ValueError, match="depth_gt"):
        batch = _inputs([[1, 2]], np.zeros((1, 2, 4)), [1, 2])
        DetectorInputs(batch.pixels, batch.boxes, batch.labels, 64, batch.layer3, batch.layer4, batch.depth_pred,
                       batch.depth_gt, batch.states, batch.room)
    with pytest.raises(ValueError, match="labels span"):
        _inputs([[1]], np.zeros((1, 1, 4)), [23])
    np.testing.assert_array_equal(target_labels(["Book", b"Toaster", "Sofa", "AlarmClock"]), [2, 22, 0, 1])
    assert len(TARGET_CATEGORIES) == 22


def test_the_org_rows_are_each_states_best_box_of_each_real_label_above_the_threshold():
    from agents.perception.detect import NO_OBJECT, RankedBoxes, best_per_label

    state = np.array([0, 0, 0, 0, 2, 2])
    label = np.array([5, 3, 5, NO_OBJECT, 3, 3])
    score = np.array([0.9, 0.2, 0.8, 0.95, 0.5, 0.4])
    boxes = RankedBoxes(state, np.zeros((6, 4)), score, label)
    assert best_per_label(boxes).tolist() == [1, 0, 4]  # per state by label; NO_OBJECT never a row
    assert best_per_label(boxes, 0.3).tolist() == [0, 4]  # label 3 of state 0 is under the threshold
    assert best_per_label(boxes.take(np.zeros(0, np.int64))).tolist() == []
