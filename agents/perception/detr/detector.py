"""The learned detector behind the :class:`~agents.perception.detect.Detector` interface (``--detector detr``).

Per state, the :class:`~.model.DETRHead` reads the backbone map it was trained on
(layer4, or layer3: :func:`map_of`) and
gives ``Q`` = 100 queries, each a 256-d decoder embedding, a box and class probabilities. DETR's
post-processing: a query's confidence is its best real class's probability, its label that class
(the DETR row's label is 23, no object, where the no-object probability is higher). Rows:

* DETR rows: all ``Q`` queries, by confidence, descending, in the oracle's format (feature 256,
  confidence, label, box in pixels of the 300 px frame) with the mean depths inside their boxes;
* ORG rows: per category, its most confident query labelled so with confidence at least
  ``org_threshold``; the appearance is that box pooled on layer4 (512-d), as the oracle pools it.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor

from agents.perception.detect import (
    BOX_FRAME,
    DETR_FEATURE,
    NO_OBJECT,
    Detections,
    Detector,
    DetectorInputs,
    RankedBoxes,
    assemble,
    best_per_label,
)

from .box_ops import box_cxcywh_to_xyxy
from .model import DETRHead

LEARNED_VERSION = 1  # in the settings: bump when the rows change for the same weights
MAPS = {"layer4": ("resnet", 512), "layer3": ("layer3", 256)}  # a detector's input: the store's array, channels


def map_spec(name: str) -> tuple[str, int]:
    """The feature store array and channel count of backbone map ``name`` (layer4 or layer3)."""
    if name not in MAPS:
        raise ValueError(f"map {name!r}; expected one of {', '.join(MAPS)}")
    return MAPS[name]


def map_of(in_channels: int) -> str:
    """The backbone map a detector of ``in_channels`` reads (:data:`MAPS`)."""
    for name, (_, c) in MAPS.items():
        if c == in_channels:
            return name
    raise ValueError(f"a detector of {in_channels} input channels; expected one of "
                     f"{', '.join(f'{c} ({n})' for n, (_, c) in MAPS.items())}")


@torch.no_grad()
def postprocess(outputs: dict[str, Tensor]) -> tuple[Tensor, Tensor, Tensor, Tensor, Tensor]:
    """DETR's post-processing of a batch: ``scores [B, Q]`` and ``labels [B, Q]`` (1..22) of each query's
    best real class, ``no_object [B, Q]`` (its no-object probability is higher), ``boxes [B, Q, 4]``
    xyxy in [0, 1], ``features [B, Q, d]``."""
    prob = outputs["logits"].float().softmax(-1)
    scores, best = prob[..., :-1].max(-1)
    boxes = box_cxcywh_to_xyxy(outputs["boxes"].float()).clamp(0, 1)
    return scores, best + 1, prob[..., -1] > scores, boxes, outputs["features"].float()


class DETRDetector(Detector):
    """Detections of a trained :class:`DETRHead` (weights named by ``weights``, a content hash)."""

    name = "detr"

    def __init__(self, net: DETRHead, weights: str, org_threshold: float = 0.3, roi_size: int = 7,
                 sampling_ratio: int = 2):
        width = DETR_FEATURE.stop - DETR_FEATURE.start
        if net.arch["d"] != width:
            raise ValueError(f"a detector of width {net.arch['d']}; DETR rows hold {width}-d features (--d-model)")
        if not 0.0 <= org_threshold <= 1.0:
            raise ValueError(f"org_threshold {org_threshold}; expected a confidence in [0, 1]")
        self.net, self.weights = net.eval(), weights
        self.input = map_of(net.arch["in_channels"])  # the map it was trained on: layer4 or layer3
        self.org_threshold = float(org_threshold)
        self.roi_size, self.sampling_ratio = int(roi_size), int(sampling_ratio)

    def settings(self) -> dict:
        return {"detector": self.name, "version": LEARNED_VERSION, "weights": self.weights, "arch": self.net.arch,
                "org_threshold": self.org_threshold, "roi_size": self.roi_size, "sampling_ratio": self.sampling_ratio,
                "box_frame": BOX_FRAME, "input": self.input, "org_layer": "layer4"}

    @torch.no_grad()
    def detect(self, batch: DetectorInputs) -> list[Detections]:
        n, s = batch.batch_size, batch.frame_size
        device = next(self.net.parameters()).device
        # float16 first: the detector was trained on the feature stores' float16 maps
        outputs = self.net(getattr(batch, self.input).half().float().to(device))
        scores, labels, no_object, boxes, feats = (t.cpu() for t in postprocess(outputs))
        labels = torch.where(no_object, NO_OBJECT, labels)
        order = torch.argsort(scores, dim=1, descending=True, stable=True)
        scores, labels = scores.gather(1, order), labels.gather(1, order)
        boxes = boxes.gather(1, order[..., None].expand(-1, -1, 4)) * s  # cache pixels
        feats = feats.gather(1, order[..., None].expand(-1, -1, feats.shape[-1]))
        q = scores.shape[1]
        detr = RankedBoxes(np.repeat(np.arange(n), q), boxes.reshape(-1, 4).double().numpy(),
                           scores.reshape(-1).numpy(), labels.reshape(-1).numpy().astype(np.int64))
        org = detr.take(best_per_label(detr, self.org_threshold))
        return assemble(batch, detr, org, self.roi_size, self.sampling_ratio,
                        detr_features=feats.reshape(n * q, -1).numpy())
