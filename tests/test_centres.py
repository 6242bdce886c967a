"""The object-centre pretraining target (CenterNet's head on layer4): targets, loss, and pretraining with it."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from agents.perception.centres import CentreHead, centre_loss, centre_targets


def _one_object(label: int = 3, box=(0.30, 0.10, 0.50, 0.40)):
    return np.array([label]), np.array([box], np.float32)


def test_targets_mark_the_centre_cell_its_size_and_offset_and_mirror_with_the_flip():
    t = centre_targets([_one_object(), None], torch.tensor([False, False]), (7, 7))
    assert t.heat.shape == (2, 22, 7, 7) and t.valid.tolist() == [True, False]
    # centre (0.40, 0.25) of the frame: x 2.8 cells, y 1.75 cells -> cell (row 1, column 2), category 3 -> channel 2
    assert t.index.tolist() == [[0, 1, 2]] and t.heat[0, 2, 1, 2] == 1 and t.heat[0].sum() < 3
    assert torch.allclose(t.size, torch.tensor([[0.2 * 7, 0.3 * 7]]))
    assert torch.allclose(t.offset, torch.tensor([[0.8, 0.75]]), atol=1e-5)
    assert t.heat[1].sum() == 0 and (t.heat[0, [0, 1, 3]] == 0).all()
    flipped = centre_targets([_one_object(), None], torch.tensor([True, False]), (7, 7))
    assert flipped.index.tolist() == [[0, 1, 4]]  # x 0.60 of the frame: 4.2 cells
    assert torch.allclose(flipped.offset, torch.tensor([[0.2, 0.75]]), atol=1e-5)
    assert torch.allclose(flipped.heat[0, 2], t.heat[0, 2].flip(-1))


def test_a_small_object_marks_its_own_cell_and_a_large_one_spreads():
    small = centre_targets([_one_object(box=(0.40, 0.40, 0.45, 0.45))], torch.tensor([False]), (7, 7)).heat[0, 2]
    large = centre_targets([_one_object(box=(0.0, 0.0, 1.0, 1.0))], torch.tensor([False]), (7, 7)).heat[0, 2]
    assert (small > 1e-3).sum() == 1 and (large > 0.05).sum() == 9  # sigma 0.63 cells: the 3 x 3 around it
    two = centre_targets([(np.array([3, 3]), np.array([[0.0, 0.0, 0.2, 0.2], [0.8, 0.8, 1.0, 1.0]], np.float32))],
                         torch.tensor([False]), (7, 7))
    assert (two.heat[0, 2] == 1).sum() == 2 and len(two.index) == 2  # two peaks of one category: the maximum


def test_the_loss_is_lowest_for_the_right_answer_and_ignores_samples_without_boxes():
    t = centre_targets([_one_object(), None], torch.tensor([False, False]), (7, 7))
    right = torch.full((2, 22, 7, 7), -8.0)
    right[0, 2, 1, 2] = 8.0
    size, offset = torch.zeros(2, 2, 7, 7), torch.zeros(2, 2, 7, 7)
    size[0, :, 1, 2], offset[0, :, 1, 2] = torch.tensor([1.4, 2.1]), torch.tensor([0.8, 0.75])
    good = centre_loss(right, size, offset, t)
    assert good["centre_heat"] < 0.01 and good["centre_size"] < 1e-6 and good["centre_offset"] < 1e-6
    wrong = right.clone()
    wrong[0, 2, 1, 2], wrong[0, 5, 4, 4] = -8.0, 8.0
    assert centre_loss(wrong, size, offset, t)["centre_heat"] > 5
    noisy = right.clone()
    noisy[1] = 8.0  # the second sample has no boxes: whatever it predicts costs nothing
    assert centre_loss(noisy, size, offset, t)["centre_heat"] == pytest.approx(good["centre_heat"].item())
    none = centre_targets([None], torch.tensor([False]), (7, 7))
    terms = centre_loss(right[:1], size[:1], offset[:1], none)
    assert all(torch.isfinite(v) and v == 0 for v in terms.values())


def test_the_head_learns_a_fixed_batch():
    torch.manual_seed(0)
    head = CentreHead((4, 4, 4, 4, 16))
    layer4 = torch.randn(4, 16, 7, 7)
    objects = [_one_object(3), _one_object(7, (0.6, 0.6, 0.9, 0.8)), None, _one_object(1, (0.0, 0.5, 0.1, 0.6))]
    t = centre_targets(objects, torch.zeros(4, dtype=torch.bool), (7, 7))
    opt = torch.optim.Adam(head.parameters(), lr=1e-2)
    first = None
    for _ in range(150):
        loss = sum(centre_loss(*head([layer4] * 5), t).values())
        first = first if first is not None else loss.item()
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert loss.item() < 0.1 * first
    heat = head([layer4] * 5)[0].sigmoid()
    for b, r, c in t.index.tolist():
        k = int(t.heat[b, :, r, c].argmax())
        assert heat[b, k].argmax() == r * 7 + c  # each object's category peaks at its centre cell


def test_decoding_the_targets_gives_their_boxes_back_and_coco_counts_them_at_one():
    from agents.perception.centres import decode_centres
    from agents.perception.coco import detection_map

    objects = [(np.array([3, 9]), np.array([[0.30, 0.10, 0.50, 0.40], [0.6, 0.55, 0.95, 0.9]], np.float32)),
               (np.array([1]), np.array([[0.05, 0.6, 0.2, 0.7]], np.float32))]
    t = centre_targets(objects, torch.zeros(2, dtype=torch.bool), (7, 7))
    heat = torch.logit(t.heat.clamp(1e-4, 1 - 1e-4))  # a head that outputs its targets
    size, offset = torch.zeros(2, 2, 7, 7), torch.zeros(2, 2, 7, 7)
    b, r, c = t.index.unbind(1)
    size[b, :, r, c], offset[b, :, r, c] = t.size, t.offset
    scores, labels, boxes = decode_centres(heat, size, offset, k=10)
    assert scores.shape == labels.shape == (2, 10) and boxes.shape == (2, 10, 4)
    assert labels[0, :2].tolist() in ([3, 9], [9, 3]) and labels[1, 0] == 1
    top = {int(lab): box for lab, box in zip(labels[0, :2], boxes[0, :2])}
    assert torch.allclose(top[3], torch.tensor([0.30, 0.10, 0.50, 0.40]), atol=1e-5)
    m = detection_map(objects, scores.numpy(), labels.numpy(), boxes.numpy())
    assert m["mAP"] == pytest.approx(1.0, abs=1e-3) and m["objects"] == 3 and m["states"] == 2


def test_pretraining_with_the_centre_head_logs_its_terms_resumes_and_feeds_features(tiny_data, tmp_path):
    import dataclasses
    import json

    from acrg_bullet.data.cache import RoomCache, cache_path
    from agents.config import PretrainArgs
    from agents.perception.centre_detector import CentreDetector
    from agents.perception.extract import encode, load_perception
    from agents.perception.perception_checkpoint import CheckpointError, load_checkpoint, save_checkpoint
    from agents.perception.pretrain import pretrain
    from agents.runtime.checkpoints import weights_hash

    torch.set_num_threads(1)
    base = dict(preset="tiny", data_dir=str(tiny_data), steps=4, batch_size=2, extra_views=2, views_renderer="tiny",
                val_every=2, val_states=4, test_states=6, probe_states=24, log_every=1, threads=1, seed=3,
                centre_weight=1.0)
    pretrain(PretrainArgs(**base, out=str(tmp_path / "a")), progress=False)
    rows = (tmp_path / "a" / "log.csv").read_text()
    assert all(f"train,4,centre_{k}," in rows for k in ("heat", "size", "offset")) and "val,4,centre_mAP," in rows
    m = json.loads((tmp_path / "a" / "metrics.json").read_text())["centres"]
    assert (tmp_path / "a" / "box_examples.png").stat().st_size > 0  # the boxes figure
    assert 0 <= m["mAP"] <= 1 and m["states"] == 6 and m["objects"] > 0  # the head's own detections, by COCO
    args = PretrainArgs(**base, out=str(tmp_path / "b"))
    assert pretrain(args, progress=False, stop_after=3) is None
    pretrain(dataclasses.replace(args, resume=True), progress=False)
    a, b = load_checkpoint(tmp_path / "a" / "last.pt"), load_checkpoint(tmp_path / "b" / "last.pt")
    assert a["arch"]["centres"] and weights_hash(a["state"]) == weights_hash(b["state"])
    net, _ = load_perception(tmp_path / "a" / "best.pt")
    assert net.centres is not None  # features load the head too (its weights are part of the stamp)
    cache = RoomCache(cache_path(tiny_data / "tiny", "Bathroom_01"))
    states = np.arange(3)
    inputs = [encode(net, cache, states, torch.device("cpu"), "off", centres=c) for c in (False, True)]
    assert inputs[0].centres is None and inputs[1].centres is not None  # decoded only for a centres store
    assert torch.equal(inputs[0].layer4, inputs[1].layer4)
    assert CentreDetector().reads_backbone_centres and not CentreDetector(net, "w").reads_backbone_centres
    cache.close()

    # a checkpoint from before the key: it loads as without the head, and starts a run with one
    old = load_checkpoint(tmp_path / "a" / "last.pt")
    old["arch"].pop("centres")
    old["state"] = {k: v for k, v in old["state"].items() if not k.startswith("centres.")}
    save_checkpoint(tmp_path / "old.pt", {k: v for k, v in old.items() if k not in ("kind", "format")})
    assert load_perception(tmp_path / "old.pt")[0].centres is None
    pretrain(PretrainArgs(**{**base, "steps": 2, "val_every": 2}, out=str(tmp_path / "c"),
                          depth_weights=str(tmp_path / "old.pt")), progress=False)
    with pytest.raises(CheckpointError, match="architecture"):
        pretrain(PretrainArgs(**{**base, "steps": 2}, out=str(tmp_path / "d"), encoder="resnet34",
                              depth_weights=str(tmp_path / "old.pt")), progress=False)


def test_start_weights_may_differ_only_in_the_optional_parts(tmp_path):
    from agents.perception.perception_checkpoint import CheckpointError, load_start_weights, save_checkpoint

    def net(head: bool, width: int = 3) -> torch.nn.Module:
        m = torch.nn.Module()
        m.body = torch.nn.Linear(width, 2)
        if head:
            m.centres = torch.nn.Linear(2, 1)
        return m

    def arch(head: bool, width: int = 3) -> dict:
        return {"width": width, "centres": head}

    torch.manual_seed(0)
    src = net(True)
    save_checkpoint(tmp_path / "a.pt", {"arch": arch(True), "preset": "tiny", "state": src.state_dict()})
    for head in (False, True):  # a head the start lacks is dropped; one both have is loaded
        dst = net(head)
        load_start_weights(tmp_path / "a.pt", dst, arch(head), optional={"centres"})
        assert torch.equal(dst.body.weight, src.body.weight)
        if head:
            assert torch.equal(dst.centres.weight, src.centres.weight)
    save_checkpoint(tmp_path / "b.pt", {"arch": {"width": 3}, "preset": "tiny", "state": net(False).state_dict()})
    dst = net(True)
    fresh = dst.centres.weight.clone()
    load_start_weights(tmp_path / "b.pt", dst, arch(True), {"centres": False}, optional={"centres"})
    assert torch.equal(dst.centres.weight, fresh)  # a head the checkpoint lacks starts fresh
    with pytest.raises(CheckpointError, match="differs in width"):
        load_start_weights(tmp_path / "a.pt", net(True, 4), arch(True, 4), optional={"centres"})
    with pytest.raises(CheckpointError, match="do not fit"):
        load_start_weights(tmp_path / "a.pt", net(True, 4), arch(True), optional={"centres"})


def test_the_stride_8_pyramid_reads_layer2_to_layer4_and_learns_a_fixed_batch():
    torch.manual_seed(0)
    head = CentreHead((4, 4, 8, 12, 16), hidden=16, stride=8)
    levels = [torch.randn(2, c, s, s) for c, s in ((4, 112), (4, 56), (8, 28), (12, 14), (16, 7))]
    heat, size, offset = head(levels)
    assert heat.shape == (2, 22, 28, 28) and size.shape == offset.shape == (2, 2, 28, 28)
    assert len(head.lateral) == 3  # layer2, layer3, layer4
    small = _one_object(5, (0.40, 0.40, 0.45, 0.44))  # 1.4 x 1.1 cells of the 28 x 28 map: under a 7 x 7 cell
    t = centre_targets([small, None], torch.zeros(2, dtype=torch.bool), (28, 28))
    opt = torch.optim.Adam(head.parameters(), lr=1e-2)
    for _ in range(100):
        loss = sum(centre_loss(*head(levels), t).values())
        opt.zero_grad()
        loss.backward()
        opt.step()
    b, r, c = t.index[0].tolist()
    assert head(levels)[0][b, 4].argmax() == r * 28 + c
    with pytest.raises(ValueError, match="stride 4"):
        CentreHead(stride=4)


def test_best_pt_is_chosen_by_depth_else_by_the_centre_head_else_by_presence():
    from agents.perception.pretrain import selection_score

    assert selection_score({"AbsRel": 0.12, "centre_mAP": 0.3, "presence_map": 0.5}) == 0.12
    assert selection_score({"centre_mAP": 0.3, "presence_map": 0.5}) == -0.3
    assert selection_score({"presence_map": 0.5}) == -0.5


def test_a_net_reading_frames_at_128_gives_the_head_a_16_x_16_map():
    from agents.perception.perception_net import PerceptionNet

    net = PerceptionNet("backbone", centres=True, centre_stride=8, input_size=128).eval()
    x = net.prepare(torch.rand(1, 3, 128, 128))
    assert x.shape[-1] == 128 and net.arch["input_size"] == 128
    with torch.no_grad():
        _, _, levels = net(x)
        heat, _, _ = net.centres(levels)
    assert heat.shape[-2:] == (16, 16)
    with pytest.raises(ValueError, match="multiple of 32"):
        PerceptionNet(input_size=100)
