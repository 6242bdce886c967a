"""The DETR-style detector: box ops, matching, the set loss, the head, its rows, training, mAP, features."""

from __future__ import annotations

import dataclasses
import json
import os

import numpy as np
import pytest
import torch

from agents.config import DetectorArgs
from agents.perception.detect import DETR_BOX, DETR_LABEL, DETR_SCORE, NO_OBJECT, ORG_SCORE, DetectorInputs
from agents.perception.detr.box_ops import box_cxcywh_to_xyxy, box_xyxy_to_cxcywh, generalized_box_iou
from agents.perception.detr.criterion import SetCriterion
from agents.perception.detr.detector import DETRDetector
from agents.perception.detr.matcher import HungarianMatcher
from agents.perception.detr.model import DETRHead


def small_head(**kw) -> DETRHead:
    torch.manual_seed(0)
    return DETRHead(**{"queries": 10, "d": 64, "heads": 4, "enc_layers": 1, "dec_layers": 2, "ffn": 128,
                       "dropout": 0.0, **kw})


def test_box_formats_and_giou():
    b = torch.tensor([[0.1, 0.2, 0.5, 0.6], [0.6, 0.6, 0.9, 0.9]])
    assert torch.allclose(box_cxcywh_to_xyxy(box_xyxy_to_cxcywh(b)), b)
    g = generalized_box_iou(b, b)
    assert torch.allclose(g.diag(), torch.ones(2))
    assert g[0, 1] < 0  # disjoint: GIoU below zero, by the empty part of the hull


def test_the_matcher_recovers_a_permutation():
    targets = [{"labels": torch.tensor([3, 7, 1]), "boxes": torch.tensor([[.2, .2, .1, .1], [.7, .5, .2, .3],
                                                                           [.4, .8, .3, .1]])}]
    perm = [4, 0, 2]  # target j is predicted by query perm[j]
    logits = torch.full((1, 6, 23), -10.0)
    boxes = torch.full((1, 6, 4), 0.5)
    for j, q in enumerate(perm):
        logits[0, q, targets[0]["labels"][j]] = 10.0
        boxes[0, q] = targets[0]["boxes"][j]
    rows, cols = HungarianMatcher()(logits, boxes, targets)[0]
    assert dict(zip(cols.tolist(), rows.tolist())) == dict(enumerate(perm))


def test_the_set_loss_rewards_the_right_answer_at_every_layer():
    targets = [{"labels": torch.tensor([5]), "boxes": torch.tensor([[.3, .4, .2, .2]])}, {"labels": torch.tensor([],
               dtype=torch.long), "boxes": torch.zeros(0, 4)}]
    logits = torch.zeros(2, 2, 4, 23)
    logits[..., 22] = 5.0  # no object everywhere
    boxes = torch.full((2, 2, 4, 4), 0.5)
    wrong, _ = SetCriterion(22)({"all_logits": logits, "all_boxes": boxes}, targets)
    logits[:, 0, 1, 5], boxes[:, 0, 1] = 10.0, targets[0]["boxes"][0]
    right, terms = SetCriterion(22)({"all_logits": logits, "all_boxes": boxes}, targets)
    assert right < wrong and terms["bbox"] == pytest.approx(0.0, abs=1e-6) and terms["giou"] == pytest.approx(0.0)
    logits[0, 0, 1, 5] = -10.0  # the first (auxiliary) layer wrong again: the total rises
    aux_wrong, _ = SetCriterion(22)({"all_logits": logits, "all_boxes": boxes}, targets)
    assert aux_wrong > right


def test_the_head_overfits_a_few_states():
    net = small_head()
    maps = torch.randn(4, 512, 7, 7, generator=torch.Generator().manual_seed(1))
    targets = [{"labels": torch.tensor([i, i + 3]),
                "boxes": torch.tensor([[.2 + .1 * i, .3, .1, .2], [.6, .5, .3, .3]])} for i in range(4)]
    crit = SetCriterion(22)
    opt = torch.optim.AdamW(net.parameters(), lr=1e-3)
    first = None
    for _ in range(150):
        loss, _ = crit(net(maps), targets)
        first = first if first is not None else loss.item()
        opt.zero_grad()
        loss.backward()
        opt.step()
    out = net(maps)
    assert out["features"].shape == (4, 10, 64) and out["all_logits"].shape == (2, 4, 10, 23)
    assert loss.item() < 0.25 * first


def _inputs(n: int = 3) -> DetectorInputs:
    g = torch.Generator().manual_seed(0)
    return DetectorInputs(pixels=np.zeros((n, 2), np.int32), boxes=np.zeros((n, 2, 4), np.int16),
                          labels=np.array([1, 2]), frame_size=64, layer3=torch.randn(n, 256, 14, 14, generator=g),
                          layer4=torch.randn(n, 512, 7, 7, generator=g), depth_pred=torch.rand(n, 56, 56) + 1,
                          depth_gt=np.ones((n, 64, 64), np.float32), states=np.arange(n), room="Kitchen_01")


def test_detr_rows_are_in_the_oracles_format():
    with pytest.raises(ValueError, match="256-d features"):
        DETRDetector(small_head(), "w")
    net = small_head(queries=100, d=256)
    with torch.no_grad():
        net.class_embed.bias[-1] = -5.0  # untrained: make real classes win, so that ORG rows exist
    dets = DETRDetector(net, "w", org_threshold=0.0).detect(_inputs())
    for d in dets:
        assert d.detr.shape == (100, 264) and d.detr_depth.shape == (100, 2)
        assert (np.diff(d.detr[:, DETR_SCORE]) <= 0).all()  # by confidence
        assert set(np.unique(d.detr[:, DETR_LABEL])) <= set(range(1, NO_OBJECT + 1))
        assert (d.detr[:, DETR_BOX] >= 0).all() and (d.detr[:, DETR_BOX] <= 300 + 1e-3).all()
        assert d.org_present.any() and (d.org[~d.org_present] == 0).all()
        assert (d.org[d.org_present, ORG_SCORE] > 0).all()
    none = DETRDetector(net, "w", org_threshold=1.0).detect(_inputs())
    assert not any(d.org_present.any() for d in none)  # nothing is that confident


def test_coco_map_of_the_ground_truth_is_one(tiny_store):
    from acrg_bullet.data.presets import get_preset
    from agents.perception.detr.training import DetectionSamples, coco_map

    samples = DetectionSamples(get_preset("tiny"), tiny_store / "tiny", "val", "oracle")
    ks = np.arange(min(len(samples), 40))
    targets = samples.targets(ks)
    q = max(len(t["labels"]) for t in targets) + 2
    scores, labels, boxes = np.zeros((len(ks), q)), np.ones((len(ks), q), np.int64), np.zeros((len(ks), q, 4))
    for i, t in enumerate(targets):
        n = len(t["labels"])
        scores[i, :n], labels[i, :n] = 1.0, t["labels"].numpy() + 1
        boxes[i, :n] = box_cxcywh_to_xyxy(t["boxes"]).numpy()
    m = coco_map(samples, ks, scores, labels, boxes)
    assert m["objects"] > 0 and m["mAP"] == pytest.approx(1.0) and m["AP50"] == pytest.approx(1.0)
    assert sum(a["objects"] for a in m["by_area"].values()) == m["objects"]
    assert all(a["mAP"] == pytest.approx(1.0) for a in m["by_area"].values() if a["objects"])
    assert all(a["mAP"] is None for a in m["by_area"].values() if not a["objects"])
    boxes[:, :, 2:] += 0.5  # every box too large: the size ranges still count the ground truth's areas
    worse = coco_map(samples, ks, scores, labels, boxes.clip(0, 1))
    assert worse["mAP"] < 0.5 and worse["by_area"] == {k: {**v, "mAP": worse["by_area"][k]["mAP"]}
                                                        for k, v in m["by_area"].items()}
    stored = samples.stored_detections(ks)  # the oracle store's rows are the ground truth, padded with no-object
    assert stored[0].shape == (len(ks), 100) and (stored[1] == 23).any()
    assert coco_map(samples, ks, *stored)["mAP"] == pytest.approx(1.0, abs=1e-3)
    samples.close()


def _detector_args(data, out, **kw) -> DetectorArgs:
    base = dict(preset="tiny", data_dir=str(data), out=str(out), steps=4, batch_size=4, queries=10, d_model=64,
                heads=4, enc_layers=1, dec_layers=2, ffn=128, val_every=2, val_states=8, test_states=8, log_every=1,
                threads=1, bf16="off", device="cpu")
    return DetectorArgs(**{**base, **kw})


@pytest.mark.parametrize("dn_groups", [0, 3])  # 3: DN-DETR's denoising queries, drawn from torch's RNG
def test_pretrain_detector_writes_metrics_and_resumes_exactly(tiny_store, tmp_path, dn_groups):
    from agents.perception.detr.training import train_detector
    from agents.perception.perception_checkpoint import load_checkpoint

    result = train_detector(_detector_args(tiny_store, tmp_path / "a", dn_groups=dn_groups), progress=False)
    metrics = json.loads((tmp_path / "a" / "metrics.json").read_text())
    assert metrics["test"]["states"] == 8 and 0.0 <= metrics["test"]["mAP"] <= 1.0 and result["best_step"] in (2, 4)
    assert metrics["train_images_per_s"] > 0 and metrics["inference_images_per_s"] > 0
    assert (tmp_path / "a" / "log.csv").exists() and (tmp_path / "a" / "best.pt").exists()
    assert load_checkpoint(tmp_path / "a" / "best.pt")["optimizer"] is None  # weights only: last.pt resumes

    args = _detector_args(tiny_store, tmp_path / "b", dn_groups=dn_groups)
    assert train_detector(args, progress=False, stop_after=3) is None  # killed after step 3; last.pt at step 2
    train_detector(dataclasses.replace(args, resume=True), progress=False)
    a = load_checkpoint(tmp_path / "a" / "last.pt")["state"]
    b = load_checkpoint(tmp_path / "b" / "last.pt")["state"]
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_a_checkpoint_older_than_the_denoising_key_resumes_and_loads(tiny_store, tmp_path):
    from agents.perception.detr.training import load_detector, train_detector
    from agents.perception.perception_checkpoint import CheckpointError, load_checkpoint, save_checkpoint

    args = _detector_args(tiny_store, tmp_path / "old")
    assert train_detector(args, progress=False, stop_after=3) is None
    last = tmp_path / "old" / "last.pt"
    ck = load_checkpoint(last)
    ck["arch"].pop("denoising")  # as written before DN-DETR's queries (8827bd1)
    save_checkpoint(last, {k: v for k, v in ck.items() if k not in ("kind", "format")})
    with pytest.raises(CheckpointError, match="denoising"):
        load_checkpoint(last, {"model": "detr", **ck["arch"], "denoising": False})  # no defaults: refused
    train_detector(dataclasses.replace(args, resume=True), progress=False)  # resumed, not refused
    assert load_checkpoint(last)["step"] == 4
    ck = load_checkpoint(last)
    ck["arch"].pop("denoising")
    save_checkpoint(last, {k: v for k, v in ck.items() if k not in ("kind", "format")})
    net, _ = load_detector(last)
    assert net.arch["denoising"] is False
    with pytest.raises(CheckpointError, match=r"denoising: False vs True"):  # a DN run does not resume it
        train_detector(dataclasses.replace(args, resume=True, steps=6, dn_groups=3), progress=False)


def test_a_non_finite_detector_loss_stops_the_run_and_names_the_step(tiny_store, tmp_path, monkeypatch):
    from agents.perception.detr.training import train_detector
    from agents.runtime.nan_guard import NonFiniteLoss

    real = SetCriterion.__call__
    calls = []

    def after_two_steps(self, outputs, targets, dn=None):
        loss, terms = real(self, outputs, targets, dn)
        calls.append(1)
        return (loss * float("nan") if len(calls) > 2 else loss), terms

    monkeypatch.setattr(SetCriterion, "__call__", after_two_steps)
    with pytest.raises(NonFiniteLoss, match=r"step 2: detector loss is nan .*last good checkpoint is .*last\.pt"):
        train_detector(_detector_args(tiny_store, tmp_path / "nan"), progress=False)
    assert (tmp_path / "nan" / "last.pt").exists()  # written at step 2's validation, before the bad step


def test_a_detector_on_layer3_maps(tiny_store, tmp_path):
    import shutil

    from agents.perception.detr.training import load_detector, train_detector
    from agents.perception.synthetic import write_synthetic_store

    data = tmp_path / "data"
    shutil.copytree(tiny_store / "tiny", data / "tiny", ignore=shutil.ignore_patterns("features"))
    write_synthetic_store(data, store="l3", layer3_map=True)
    # a store without layer3 maps: the shared synthetic one, hard-linked (236 MB, only read)
    shutil.copytree(tiny_store / "tiny" / "features" / "oracle", data / "tiny" / "features" / "plain",
                    copy_function=os.link)
    with pytest.raises(ValueError, match="no `layer3` maps .*features --layer3-map"):
        train_detector(_detector_args(data, tmp_path / "x", features="plain", map="layer3"), progress=False)
    with pytest.raises(ValueError, match="map 'layer5'; expected one of layer4, layer3"):
        train_detector(_detector_args(data, tmp_path / "y", features="l3", map="layer5"), progress=False)
    result = train_detector(_detector_args(data, tmp_path / "d", features="l3", map="layer3", steps=2, queries=100,
                                           d_model=256), progress=False)
    assert 0.0 <= result["test"]["mAP"] <= 1.0
    net, _ = load_detector(tmp_path / "d" / "best.pt")
    detector = DETRDetector(net, "w")
    assert net.arch["in_channels"] == 256 and detector.input == "layer3"
    assert detector.settings()["input"] == "layer3" and len(detector.detect(_inputs())) == 3


def test_features_without_a_detr_checkpoint_say_how_to_make_one(tiny_data, tmp_path):
    """A missing checkpoint names the command (the DETR store itself: tests/test_pretrain.py's shared pass)."""
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract

    with pytest.raises(ValueError, match="pretrain detector"):
        extract(FeaturesArgs(preset="tiny", data_dir=str(tiny_data), detector="detr",
                             detector_checkpoint=str(tmp_path / "missing.pt")), progress=False)


def test_detector_args_take_the_presets_size_unless_given():
    from agents.config import DETECTOR_SCALE

    mini = DetectorArgs(preset="mini").resolved()
    assert {k: getattr(mini, k) for k in DETECTOR_SCALE["mini"]} == DETECTOR_SCALE["mini"]
    assert DetectorArgs(preset="paper", queries=100, ffn=256).resolved().ffn == 256
    with pytest.raises(ValueError, match="queries 101"):
        DetectorArgs(preset="mini", queries=101).resolved()
    with pytest.raises(ValueError, match="unknown preset 'huge'"):
        DetectorArgs(preset="huge").resolved()
