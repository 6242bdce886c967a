"""The centre head as the store's detector (``--detector centres``): learned boxes in the oracle's row format.

The SARPN backbone's own object-centre head (:mod:`.centres`, trained jointly with depth on the shared
encoder) is decoded per state by :func:`~.centres.decode_centres` inside the encoder pass
(``DetectorInputs.centres``), so that building a store costs one head more, not a second network.
With ``--detector-checkpoint``, a detector network of its own (``pretrain backbone --centre-weight``, e.g.
on the frames at their own 128 px) runs on the frames instead. Post-processing: peaks under ``min_score`` are
dropped, then a class-wise non-maximum suppression at ``nms_iou`` (written in torch: torchvision's ops fail
with the CPU torch here), at most 100 rows.

Rows, as the oracle writes them, so that a learned store differs from an oracle store in the boxes,
labels and confidences alone:

* DETR rows: by confidence, descending; the feature is the box pooled from layer3 of the same encoder
  (256-d, RoIAlign, as the oracle pools it); the confidence is the heatmap's peak probability;
* ORG rows: per category its most confident row with confidence at least ``org_threshold``, pooled from
  layer4 (512-d).
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor, nn

from agents.perception.centres import decode_centres
from agents.perception.detect import (
    BOX_FRAME,
    MAX_DETR_ROWS,
    Detections,
    Detector,
    DetectorInputs,
    RankedBoxes,
    assemble,
    best_per_label,
)
from agents.perception.detr.box_ops import box_iou

CENTRES_VERSION = 1  # in the settings: bump when the rows change for the same weights


def nms(boxes: Tensor, scores: Tensor, labels: Tensor, iou: float) -> Tensor:
    """Class-wise greedy non-maximum suppression: the indices kept, by score descending (ties: first).

    Args:
        boxes: ``[N, 4]`` xyxy; scores: ``[N]``; labels: ``[N]`` (boxes of two labels never suppress).
        iou: a box overlapping a kept box of its label by more than this is dropped.
    """
    order = torch.argsort(scores, descending=True, stable=True)
    b, lab = boxes[order].double(), labels[order]
    overlap = (box_iou(b, b)[0] > iou) & (lab[:, None] == lab[None])
    keep = torch.ones(len(order), dtype=torch.bool)
    for i in range(len(order)):  # N <= 100: a loop of microseconds
        if keep[i]:
            keep[i + 1:] &= ~overlap[i, i + 1:]
    return order[keep]


class CentreDetector(Detector):
    """Detections of the backbone's centre head (weights named by the backbone's hash in the store stamps).

    Args:
        net: a network of its own with a centre head (``pretrain backbone --centre-weight``), run on the frames;
            None: the store's backbone's own head (``DetectorInputs.centres``).
        weights: ``net``'s weights hash (in the settings, so that a store names its detector).
        min_score: peaks below this confidence are not rows.
        nms_iou: the suppression's overlap.
        org_threshold: the confidence an ORG row needs.
    """

    name = "centres"

    def __init__(self, net: nn.Module | None = None, weights: str | None = None, min_score: float = 0.05,
                 nms_iou: float = 0.5, org_threshold: float = 0.3, roi_size: int = 7, sampling_ratio: int = 2):
        self.net, self.weights = net, weights
        self.reads_backbone_centres = net is None  # else its own network runs on the frames
        for what, v in (("min_score", min_score), ("nms_iou", nms_iou), ("org_threshold", org_threshold)):
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{what} {v}; expected a value in [0, 1]")
        self.min_score, self.nms_iou, self.org_threshold = float(min_score), float(nms_iou), float(org_threshold)
        self.roi_size, self.sampling_ratio = int(roi_size), int(sampling_ratio)

    def settings(self) -> dict:
        return {"detector": self.name, "version": CENTRES_VERSION, "weights": self.weights or "backbone",
                "input_size": None if self.net is None else self.net.input_size, "min_score": self.min_score,
                "nms_iou": self.nms_iou, "org_threshold": self.org_threshold, "roi_size": self.roi_size,
                "sampling_ratio": self.sampling_ratio, "max_detr_rows": MAX_DETR_ROWS, "box_frame": BOX_FRAME,
                "detr_layer": "layer3", "org_layer": "layer4"}

    def _run(self, batch: DetectorInputs) -> tuple[Tensor, Tensor, Tensor]:
        """Its own network's decoded centres on the batch's frames (fp32, on the network's device)."""
        if batch.rgb is None:
            raise ValueError("detector centres with a network of its own needs the frames (DetectorInputs.rgb)")
        device = next(self.net.parameters()).device
        rgb01 = torch.as_tensor(batch.rgb, device=device).permute(0, 3, 1, 2).float() / 255
        _, _, levels = self.net(self.net.prepare(rgb01))
        return decode_centres(*self.net.centres(levels))

    def select(self, scores: Tensor, labels: Tensor, boxes: Tensor) -> Tensor:
        """The kept peaks of one state (``[k]`` each, boxes ``[k, 4]``), by confidence descending."""
        ok = torch.nonzero(scores >= self.min_score)[:, 0]
        return ok[nms(boxes[ok], scores[ok], labels[ok], self.nms_iou)][:MAX_DETR_ROWS]

    @torch.no_grad()
    def detect(self, batch: DetectorInputs) -> list[Detections]:
        centres = batch.centres if self.net is None else self._run(batch)
        if centres is None:
            raise ValueError("detector centres reads the backbone's centre head, and this backbone has none: "
                             "pretrain it with --centre-weight > 0 (or use --detector oracle)")
        n, s = batch.batch_size, batch.frame_size
        scores, labels, boxes = (t.cpu() for t in centres)
        picks = [self.select(scores[b], labels[b], boxes[b]) for b in range(n)]
        flat = torch.cat([p + b * scores.shape[1] for b, p in enumerate(picks)])  # (state, peak) -> one index
        detr = RankedBoxes(np.repeat(np.arange(n), [len(p) for p in picks]),
                           boxes.reshape(-1, 4)[flat].double().numpy() * s, scores.reshape(-1)[flat].numpy(),
                           labels.reshape(-1)[flat].numpy().astype(np.int64))
        org = detr.take(best_per_label(detr, self.org_threshold))
        return assemble(batch, detr, org, self.roi_size, self.sampling_ratio)
