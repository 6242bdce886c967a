"""The perception models: torchvision-compatible ResNet, SARPN, the depth baselines and the metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from agents.perception.backbone import (
    BACKBONE_INPUT,
    PresenceHead,
    count_macs,
    load_backbone_weights,
    normalise,
    resnet18,
)
from agents.perception.depth_baselines import MeanDepth, SmallDepthNet
from agents.perception.depth_metrics import DepthMetrics, depth_metrics, edge_f1
from agents.perception.sarpn import SARPN, sarpn_loss

torch.set_num_threads(1)

RESNET18_PARAMS = 11_689_512  # torchvision.models.resnet18()
SARPN_SHAPES = [(1, 7, 7), (1, 14, 14), (1, 28, 28), (1, 56, 56), (1, 112, 112)]


@pytest.fixture(scope="module")
def sarpn() -> SARPN:
    torch.manual_seed(0)
    return SARPN(resnet18())


def test_resnet18_matches_torchvision_names_and_count():
    model = resnet18()
    assert sum(p.numel() for p in model.parameters()) == RESNET18_PARAMS
    keys = list(model.state_dict())
    assert len(keys) == 122
    assert keys[:3] == ["conv1.weight", "bn1.weight", "bn1.bias"]
    for k in ("layer1.0.conv1.weight", "layer2.0.downsample.0.weight", "layer2.0.downsample.1.running_var",
              "layer4.1.bn2.num_batches_tracked", "fc.weight", "fc.bias"):
        assert k in keys
    assert keys[-2:] == ["fc.weight", "fc.bias"]


def test_weights_round_trip_and_clear_errors(tmp_path):
    src, dst = resnet18(), resnet18()
    path = tmp_path / "r18.pth"
    torch.save(src.state_dict(), path)
    load_backbone_weights(dst, path)
    assert all(torch.equal(a, b) for a, b in zip(src.state_dict().values(), dst.state_dict().values()))
    torch.save({"state_dict": src.state_dict()}, tmp_path / "wrapped.pth")
    load_backbone_weights(dst, tmp_path / "wrapped.pth")

    (tmp_path / "junk.pth").write_text("not a checkpoint")
    with pytest.raises(ValueError, match="junk.pth.*not a readable torch file"):
        load_backbone_weights(dst, tmp_path / "junk.pth")
    with pytest.raises(FileNotFoundError, match="nothere.pth"):
        load_backbone_weights(dst, tmp_path / "nothere.pth")
    state = src.state_dict()
    state["extra.weight"] = state.pop("fc.weight")
    torch.save(state, tmp_path / "wrong.pth")
    with pytest.raises(ValueError, match=r"wrong.pth.*missing fc\.weight.*unexpected extra\.weight"):
        load_backbone_weights(dst, tmp_path / "wrong.pth")


def test_levels_shapes_and_presence_head():
    model = resnet18().eval()
    frames = np.random.default_rng(0).integers(0, 256, (2, 300, 300, 3), dtype=np.uint8)
    x = normalise(frames)
    assert x.shape == (2, 3, BACKBONE_INPUT, BACKBONE_INPUT) and x.dtype == torch.float32
    with torch.no_grad():
        levels = model.levels(x)
        logits = PresenceHead()(levels[-1])
    assert [tuple(t.shape) for t in levels] == [(2, 64, 112, 112), (2, 64, 56, 56), (2, 128, 28, 28),
                                                (2, 256, 14, 14), (2, 512, 7, 7)]
    assert logits.shape == (2, 22)


def test_sarpn_shapes_positive_and_batched_equals_single(sarpn):
    sarpn.eval()
    x = torch.randn(2, 3, 224, 224)
    with torch.no_grad():
        depths, levels = sarpn.forward_with_levels(x)
        singles = [sarpn(x[i:i + 1]) for i in range(2)]
    assert [tuple(d.shape[1:]) for d in depths] == SARPN_SHAPES
    assert levels[4].shape == (2, 512, 7, 7) and levels[3].shape == (2, 256, 14, 14)
    assert all((d > 0).all() and d.dtype == torch.float32 for d in depths)
    for s, d in enumerate(depths):
        torch.testing.assert_close(torch.cat([one[s] for one in singles]), d, atol=1e-4, rtol=1e-4)


def test_sarpn_loss_minimum_and_finite():
    torch.manual_seed(0)
    gt = 0.5 + 4 * torch.rand(2, 1, 224, 224)
    gt[0, 0, :10] = 0  # invalid pixels
    sizes = [7, 14, 28, 56, 112]
    pooled = [torch.nn.functional.adaptive_avg_pool2d(gt, s) for s in sizes]  # not the valid-only mean
    from agents.perception.sarpn import resize_depth

    exact = [resize_depth(gt, gt > 0, (s, s))[0] for s in sizes]
    total, terms = sarpn_loss(exact, gt)
    assert terms["depth"].item() == pytest.approx(math.log(0.5), abs=1e-5)
    assert terms["grad"].item() == pytest.approx(2 * math.log(0.5), abs=1e-5)
    assert terms["normal"].item() == pytest.approx(0.0, abs=1e-5)
    worse, _ = sarpn_loss(pooled, gt)
    noisy, _ = sarpn_loss([p + 0.3 * torch.randn_like(p) for p in exact], gt)
    assert total < worse and total < noisy and torch.isfinite(noisy)
    tiny, tiny_terms = sarpn_loss([torch.ones(2, 1, 2, 2)], gt)  # too small for Sobel: no gradient terms
    assert torch.isfinite(tiny) and tiny_terms["grad"] == 0


def test_one_step_reduces_the_loss(sarpn):
    # Plain small-step descent: at initialisation the loss is sharp in conv1 (|grad| ~ 100), so
    # a step of 1e-4, or a first Adam step moving every weight by lr, can overshoot.
    torch.manual_seed(1)
    sarpn.train()
    x = torch.randn(2, 3, 128, 128)  # levels 64 ... 4 px: the same code path, cheaper
    gt = 1 + 3 * torch.rand(2, 1, 128, 128)
    opt = torch.optim.SGD(sarpn.parameters(), lr=1e-5)
    before, _ = sarpn_loss(sarpn(x), gt)
    before.backward()
    assert all(torch.isfinite(p.grad).all() for p in sarpn.parameters() if p.grad is not None)
    opt.step()
    with torch.no_grad():
        after, _ = sarpn_loss(sarpn(x), gt)
    assert after < before


def test_small_depth_net_macs_and_shape():
    model = SmallDepthNet().eval()
    x = torch.randn(1, 3, 224, 224)
    assert 0.5e9 <= count_macs(model, x) <= 1.5e9
    with torch.no_grad():
        out = model(x)
    assert len(out) == 1 and out[0].shape == (1, 1, 112, 112) and (out[0] > 0).all()


def test_mean_depth_fit_predict_and_state():
    maps = [torch.full((4, 5), 2.0), torch.full((4, 5), 4.0), np.zeros((4, 5))]  # zeros: all invalid
    maps[1][0, 0] = 0
    md = MeanDepth().fit(maps)
    pred = md.predict(torch.zeros(3, 3, 224, 224))
    assert pred.shape == (3, 1, 4, 5)
    assert pred[0, 0, 0, 0] == 2.0 and pred[0, 0, 1, 1] == 3.0
    other = MeanDepth()
    other.load_state_dict(md.state_dict())
    assert torch.equal(other.predict(2), md.predict(torch.zeros(2)))
    assert md.predict(1, size=(2, 2)).shape == (1, 1, 2, 2)


def _reference_metrics(pred: np.ndarray, gt: np.ndarray, threshold: float) -> dict[str, float]:
    """Pixel loops over [B, H, W] arrays: the table and the edge F1 with a 1-pixel tolerance."""
    b, h, w = gt.shape
    rows, n = {"abs_rel": 0.0, "sq": 0.0, "log10": 0.0, "d1": 0, "d2": 0, "d3": 0}, 0
    sobel = np.array([[-1, 0, 1], [-2, 0, 2], [-1, 0, 1]], dtype=float)
    edges = {}
    for name, d in (("pred", pred), ("gt", gt)):
        e = np.zeros(gt.shape, bool)
        for i in range(b):
            for y in range(1, h - 1):
                for x in range(1, w - 1):
                    if (gt[i, y - 1:y + 2, x - 1:x + 2] > 0).all():
                        win = d[i, y - 1:y + 2, x - 1:x + 2]
                        gx, gy = (win * sobel).sum(), (win * sobel.T).sum()
                        e[i, y, x] = math.hypot(gx, gy) > threshold
        edges[name] = e
    for i in range(b):
        for y in range(h):
            for x in range(w):
                g, p = gt[i, y, x], max(pred[i, y, x], 1e-3)
                if g <= 0:
                    continue
                n += 1
                rows["abs_rel"] += abs(p - g) / g
                rows["sq"] += (p - g) ** 2
                rows["log10"] += abs(math.log10(p) - math.log10(g))
                for k in (1, 2, 3):
                    rows[f"d{k}"] += max(p / g, g / p) < 1.25 ** k

    def hits(a: np.ndarray, ref: np.ndarray) -> int:
        count = 0
        for i, y, x in zip(*np.nonzero(a)):
            count += ref[i, max(y - 1, 0):y + 2, max(x - 1, 0):x + 2].any()
        return count

    prec = hits(edges["pred"], edges["gt"]) / edges["pred"].sum()
    rec = hits(edges["gt"], edges["pred"]) / edges["gt"].sum()
    return {"AbsRel": rows["abs_rel"] / n, "RMSE": math.sqrt(rows["sq"] / n), "log10": rows["log10"] / n,
            "delta1": rows["d1"] / n, "delta2": rows["d2"] / n, "delta3": rows["d3"] / n,
            "edge_f1": 2 * prec * rec / (prec + rec)}


def test_depth_metrics_match_reference_and_accumulate():
    rng = np.random.default_rng(3)
    gt = rng.uniform(0.5, 5, (4, 9, 11))
    gt[rng.random(gt.shape) < 0.1] = 0
    pred = gt * rng.uniform(0.7, 1.4, gt.shape) + rng.normal(0, 0.1, gt.shape)
    ref = _reference_metrics(pred, gt, threshold=0.5)
    got = depth_metrics(torch.from_numpy(pred), torch.from_numpy(gt)[:, None])
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-9), k
    assert edge_f1(torch.from_numpy(pred), torch.from_numpy(gt)) == pytest.approx(ref["edge_f1"], rel=1e-9)
    acc = DepthMetrics()
    for i in range(4):
        acc.update(torch.from_numpy(pred[i:i + 1]), torch.from_numpy(gt[i:i + 1]))
    assert acc.compute() == pytest.approx(got, rel=1e-9)
