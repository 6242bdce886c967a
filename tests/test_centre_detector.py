"""The centre head as a store's detector: torch NMS, rows in the oracle's format, a store built with it."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from agents.perception.centre_detector import CentreDetector, nms
from agents.perception.detect import DETR_BOX, DETR_LABEL, DETR_SCORE, ORG_BOX, ORG_SCORE, DetectorInputs


def test_nms_keeps_the_best_of_overlapping_boxes_of_one_label_only():
    boxes = torch.tensor([[0, 0, 10, 10], [1, 1, 10, 10], [0, 0, 10, 10], [20, 20, 30, 30]], dtype=torch.float32)
    scores = torch.tensor([0.5, 0.9, 0.8, 0.1])
    labels = torch.tensor([1, 1, 2, 1])
    assert nms(boxes, scores, labels, 0.5).tolist() == [1, 2, 3]  # 0 overlaps 1 (IoU 0.81); 2 is another label
    assert nms(boxes, scores, labels, 0.9).tolist() == [1, 2, 0, 3]


def _inputs(centres, n: int = 2, s: int = 64) -> DetectorInputs:
    torch.manual_seed(0)
    return DetectorInputs(pixels=np.zeros((n, 0), np.int32), boxes=np.zeros((n, 0, 4), np.int16),
                          labels=np.zeros(0, np.int64), frame_size=s, layer3=torch.rand(n, 256, 14, 14),
                          layer4=torch.rand(n, 512, 7, 7), depth_pred=torch.full((n, 16, 16), 2.0),
                          depth_gt=np.full((n, s, s), 2.0, np.float32), states=np.arange(n), room="r",
                          centres=centres)


def test_rows_hold_the_kept_peaks_by_confidence_with_real_scores():
    scores = torch.tensor([[0.9, 0.85, 0.2, 0.01], [0.4, 0.0, 0.0, 0.0]])
    labels = torch.tensor([[3, 3, 5, 7], [9, 1, 1, 1]])
    boxes = torch.tensor([[[0.1, 0.1, 0.5, 0.5], [0.12, 0.1, 0.5, 0.5], [0.6, 0.6, 0.9, 0.9], [0, 0, 1, 1]],
                          [[0.0, 0.5, 0.25, 1.0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]])
    d0, d1 = CentreDetector(min_score=0.05, org_threshold=0.3).detect(_inputs((scores, labels, boxes)))
    # state 0: the 0.85 duplicate is suppressed, 0.01 is under min_score
    assert d0.detr[:, DETR_SCORE].tolist() == pytest.approx([0.9, 0.2])
    assert d0.detr[:, DETR_LABEL].tolist() == [3, 5]
    assert np.allclose(d0.detr[0, DETR_BOX], [30, 30, 150, 150], atol=1e-4)  # pixels of the 300 px frame
    assert np.allclose(d0.detr_depth[:, 0], 2.0)
    # ORG rows: one per category above org_threshold (label 5 at 0.2 is not one)
    assert d0.org_present.nonzero()[0].tolist() == [2] and d0.org[2, ORG_SCORE] == pytest.approx(0.9)
    assert np.allclose(d0.org[2, ORG_BOX], [30, 30, 150, 150], atol=1e-4)
    assert d1.detr[:, DETR_LABEL].tolist() == [9] and d1.org_present.nonzero()[0].tolist() == [8]


def test_a_backbone_without_the_head_is_refused_by_name():
    with pytest.raises(ValueError, match="--centre-weight"):
        CentreDetector().detect(_inputs(None))
    with pytest.raises(ValueError, match="min_score"):
        CentreDetector(min_score=2.0)


@pytest.mark.slow  # a tiny room's store: about a minute
def test_features_with_the_centres_detector(tiny_store, tmp_path):
    import json
    import shutil

    from acrg_bullet.data.cache import RoomCache, cache_path
    from acrg_bullet.data.features import FeatureStore, features_root
    from acrg_bullet.data.presets import get_preset
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract
    from agents.perception.perception_checkpoint import save_checkpoint
    from agents.perception.perception_net import PerceptionNet

    data = tmp_path / "data"
    shutil.copytree(tiny_store / "tiny", data / "tiny", ignore=shutil.ignore_patterns("features"))
    torch.manual_seed(0)
    net = PerceptionNet("sarpn", "resnet18", centres=True, centre_stride=8)
    with torch.no_grad():
        net.centres.heat.bias.fill_(2.0)  # an untrained head made confident: every peak is a row
    save_checkpoint(tmp_path / "sarpn.pt", {"arch": net.arch, "preset": "tiny", "state": net.state_dict()})
    sizes = {r: RoomCache(cache_path(data / "tiny", r)).graph.n_states for r in get_preset("tiny").rooms}
    room = min(sizes, key=sizes.get)
    summary = extract(FeaturesArgs(preset="tiny", data_dir=str(data), checkpoint=str(tmp_path / "sarpn.pt"),
                                   detector="centres", rooms=[room], batch_size=32, threads=1, depth_scales=1),
                      progress=False)
    store = FeatureStore(features_root(data / "tiny", "centres") / room)
    assert summary["computed"] == store.n_states > 0
    rows = store.get_batch("detr", np.arange(2)).astype(np.float32)
    real = rows[..., DETR_LABEL] <= 22
    assert real.any() and (rows[..., DETR_SCORE][real] < 1).all()  # confidences are the head's, not 1
    assert json.loads(store.stamps["detector_settings"])["detector"] == "centres"


def test_a_detector_network_of_its_own_runs_on_the_frames(tmp_path):
    from agents.perception.extract import load_centre_net, make_detector
    from agents.perception.perception_checkpoint import save_checkpoint
    from agents.perception.perception_net import PerceptionNet

    torch.manual_seed(0)
    net = PerceptionNet("backbone", centres=True, centre_stride=8, input_size=64)
    with torch.no_grad():
        net.centres.heat.bias.fill_(2.0)  # confident everywhere: rows come out
    save_checkpoint(tmp_path / "det.pt", {"arch": net.arch, "preset": "tiny", "state": net.state_dict()})
    detector = make_detector("centres", checkpoint=tmp_path / "det.pt")
    assert detector.settings()["input_size"] == 64 and detector.settings()["weights"] != "backbone"
    batch = _inputs(None)
    with pytest.raises(ValueError, match="frames"):
        detector.detect(batch)
    batch.rgb = np.random.default_rng(0).integers(0, 255, (2, 64, 64, 3), dtype=np.uint8)
    dets = detector.detect(batch)
    assert len(dets) == 2 and 0 < len(dets[0].detr) <= 100 and (dets[0].detr[:, DETR_SCORE] < 1).all()
    plain = PerceptionNet("backbone")
    save_checkpoint(tmp_path / "plain.pt", {"arch": plain.arch, "preset": "tiny", "state": plain.state_dict()})
    with pytest.raises(ValueError, match="no centre head"):
        load_centre_net(tmp_path / "plain.pt")
