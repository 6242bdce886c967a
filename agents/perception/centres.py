"""Object centres, a pretraining target and the learned detector: CenterNet's head (Zhou et al. 2019, "Objects as
Points") on layer4 (stride 32) or on a small feature pyramid over layer2 to layer4 (stride 8 or 16).

Why: SARPN's depth loss and the pooled presence head leave layer4 without object extents. The DN-DETR
check of docs/log/2026-12-23-dn-detr-check.md showed it: denoising queries handed their object's box within 40 % could
not correct it from the frozen 7 x 7 map. Asking layer4 where each target object's centre lies, how
large the object is and where in its cell the centre falls makes the map the detector reads hold
exactly that. On layer4 alone the head stayed blind (docs/log/2026-12-24-centre-target-runs.md): 60 % of the
test objects are smaller than one of its 7 x 7 cells. At ``stride`` 8 or 16 the head reads an FPN-style sum (Lin
et al. 2017): a 1 x 1 lateral conv per level from the finest one read up to layer4, each coarser sum upsampled
(nearest) and added, so that a 28 x 28 (stride 8) map keeps layer4's context.

Per category a heatmap ``Y [B, 22, h, w]``: at the cell of each object's centre 1, around it an
elliptical Gaussian of the box's extent (TTFNet's choice, Liu et al. 2020: sigma = alpha * size / 6,
alpha 0.54), the maximum where objects of a category overlap. Loss: CenterNet's penalty-reduced focal
loss on the heatmap, L1 on the size (w, h in cells) and on the centre's offset within its cell, both
at the centre cells only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn

from acrg_bullet.config import TARGET_CATEGORIES

ALPHA = 0.54  # TTFNet's Gaussian extent, as a fraction of the box
MIN_SIGMA = 0.25  # cells: a box smaller than a cell marks its own cell only (exp(-8) beside it)
PRIOR = 0.1  # the heatmap's initial probability (CenterNet's bias init)
TERM_WEIGHTS = {"centre_heat": 1.0, "centre_size": 0.1, "centre_offset": 1.0}  # CenterNet's: sizes are in cells


LEVEL_CHANNELS = (64, 64, 128, 256, 512)  # ResNet18/34's levels: stem, layer1..layer4
FINEST_LEVEL = {32: 4, 16: 3, 8: 2}  # the head's stride -> the finest encoder level it reads


class CentreHead(nn.Module):
    """The encoder's levels -> ``heat`` logits ``[B, 22, h, w]``, ``size [B, 2, h, w]`` (w, h in cells) and
    ``offset [B, 2, h, w]`` (the centre's x, y within its cell, in [0, 1)), on the map of ``stride``.

    Args:
        level_channels: channels of the five encoder levels (stem, layer1..layer4).
        stride: 32 (layer4 alone, the first head), 16 (layer3 + layer4) or 8 (layer2 to layer4).
    """

    def __init__(self, level_channels: tuple[int, ...] = LEVEL_CHANNELS, num_categories: int = len(TARGET_CATEGORIES),
                 hidden: int = 128, stride: int = 32):
        super().__init__()
        if stride not in FINEST_LEVEL:
            raise ValueError(f"centre head stride {stride}; expected one of {sorted(FINEST_LEVEL)}")
        self.stride, self.first = stride, FINEST_LEVEL[stride]
        read = tuple(level_channels[self.first:])
        self.lateral = nn.ModuleList(nn.Conv2d(c, hidden, 1) for c in read) if len(read) > 1 else None
        self.body = nn.Sequential(nn.Conv2d(hidden if self.lateral is not None else read[0], hidden, 3, padding=1),
                                  nn.ReLU(inplace=True))
        self.heat = nn.Conv2d(hidden, num_categories, 1)
        self.size = nn.Conv2d(hidden, 2, 1)
        self.offset = nn.Conv2d(hidden, 2, 1)
        nn.init.constant_(self.heat.bias, float(np.log(PRIOR / (1 - PRIOR))))

    def pyramid(self, levels: list[Tensor]) -> Tensor:
        """The map the head reads: layer4 itself, or the top-down sum of the laterals at the finest level read."""
        maps = levels[self.first:]
        if self.lateral is None:
            return maps[0]
        x = self.lateral[-1](maps[-1])
        for lateral, m in zip(reversed(self.lateral[:-1]), reversed(maps[:-1])):
            x = lateral(m) + F.interpolate(x, size=m.shape[-2:], mode="nearest")
        return x

    def forward(self, levels: list[Tensor]) -> tuple[Tensor, Tensor, Tensor]:
        """``levels``: the encoder's five levels (:meth:`~.backbone.ResNet.levels`)."""
        x = self.body(self.pyramid(levels))
        return self.heat(x), self.size(x), self.offset(x)


@dataclass
class CentreTargets:
    """``heat [B, K, h, w]``; ``valid [B]`` (False: a sample without boxes, left out of the loss); per
    object ``index [N, 3]`` (sample, row, column of its centre cell), ``size [N, 2]``, ``offset [N, 2]``."""

    heat: Tensor
    valid: Tensor
    index: Tensor
    size: Tensor
    offset: Tensor


def centre_targets(objects: list[tuple[np.ndarray, np.ndarray] | None], flip: Tensor, grid: tuple[int, int],
                   num_categories: int = len(TARGET_CATEGORIES)) -> CentreTargets:
    """The targets of a batch on an ``h x w`` grid.

    Args:
        objects: per sample ``(labels 1..K, boxes xyxy in [0, 1] of the frame)``, or None where the
            sample has no boxes (an extra view).
        flip: bool ``[B]``: the samples the augmentation mirrored (their boxes are mirrored too).
        grid: ``(h, w)`` of layer4.
    """
    h, w = grid
    heat = torch.zeros(len(objects), num_categories, h, w)
    index, size, offset = [], [], []
    ys, xs = torch.arange(h, dtype=torch.float32)[:, None] + 0.5, torch.arange(w, dtype=torch.float32)[None] + 0.5
    for b, obj in enumerate(objects):
        if obj is None:
            continue
        labels, boxes = obj
        boxes = torch.as_tensor(np.asarray(boxes, np.float32)).reshape(-1, 4)
        if bool(flip[b]):
            boxes = torch.stack([1 - boxes[:, 2], boxes[:, 1], 1 - boxes[:, 0], boxes[:, 3]], 1)
        for k, (x1, y1, x2, y2) in zip(np.asarray(labels) - 1, boxes.tolist()):
            cx, cy, bw, bh = (x1 + x2) / 2 * w, (y1 + y2) / 2 * h, (x2 - x1) * w, (y2 - y1) * h
            col, row = min(int(cx), w - 1), min(int(cy), h - 1)
            sx, sy = max(ALPHA * bw / 6, MIN_SIGMA), max(ALPHA * bh / 6, MIN_SIGMA)
            g = torch.exp(-((xs - (col + 0.5)) ** 2 / (2 * sx**2) + (ys - (row + 0.5)) ** 2 / (2 * sy**2)))
            heat[b, k] = torch.maximum(heat[b, k], g)  # g is exactly 1 at the centre cell
            index.append((b, row, col))
            size.append((bw, bh))
            offset.append((cx - col, cy - row))
    valid = torch.tensor([o is not None for o in objects])
    return CentreTargets(heat, valid, torch.tensor(index, dtype=torch.long).reshape(-1, 3),
                         torch.tensor(size, dtype=torch.float32).reshape(-1, 2),
                         torch.tensor(offset, dtype=torch.float32).reshape(-1, 2))


def centre_loss(heat: Tensor, size: Tensor, offset: Tensor, t: CentreTargets) -> dict[str, Tensor]:
    """CenterNet's terms: ``centre_heat`` (focal, per object), ``centre_size`` and ``centre_offset`` (L1), unweighted
    (:func:`weighted_centre_loss` sums them with :data:`TERM_WEIGHTS`)."""
    t = CentreTargets(*(x.to(heat.device) for x in (t.heat, t.valid, t.index, t.size, t.offset)))
    heat, size, offset = heat.float(), size.float(), offset.float()
    valid = t.valid[:, None, None, None]
    pos = (t.heat == 1) & valid
    neg = (t.heat < 1) & valid
    log_p, log_not_p = F.logsigmoid(heat), F.logsigmoid(-heat)
    p = heat.sigmoid()
    pos_loss = -((1 - p) ** 2 * log_p)[pos].sum()
    neg_loss = -((1 - t.heat) ** 4 * p**2 * log_not_p)[neg].sum()
    terms = {"centre_heat": (pos_loss + neg_loss) / pos.sum().clamp(min=1)}
    b, r, c = t.index.unbind(1)
    for name, pred, target in (("centre_size", size, t.size), ("centre_offset", offset, t.offset)):
        at = pred[b, :, r, c]  # [N, 2]
        terms[name] = F.l1_loss(at, target) if len(target) else pred.sum() * 0
    return terms


def weighted_centre_loss(terms: dict[str, Tensor]) -> Tensor:
    """The terms of :func:`centre_loss` summed with CenterNet's weights."""
    return sum(TERM_WEIGHTS[k] * v for k, v in terms.items())


def decode_centres(heat: Tensor, size: Tensor, offset: Tensor, k: int = 100) -> tuple[Tensor, Tensor, Tensor]:
    """CenterNet's detections: the ``k`` highest heatmap peaks (a 3 x 3 max-pool keeps local maxima) ->
    ``scores [B, k]``, ``labels [B, k]`` (1..22) and ``boxes [B, k, 4]`` (xyxy in [0, 1] of the frame)."""
    b, n, h, w = heat.shape
    p = heat.float().sigmoid()
    p = p * (F.max_pool2d(p, 3, 1, 1) == p)
    scores, flat = p.reshape(b, -1).topk(min(k, n * h * w))
    cat, cell = flat // (h * w), flat % (h * w)
    row, col = cell // w, cell % w

    def at(x: Tensor) -> Tensor:  # [B, 2, h, w] -> [B, k, 2] at the peaks' cells
        return x.float().reshape(b, 2, h * w).gather(2, cell[:, None].expand(-1, 2, -1)).transpose(1, 2)

    off, wh = at(offset), at(size).clamp(min=0)
    cx, cy = (col + off[..., 0]) / w, (row + off[..., 1]) / h
    bw, bh = wh[..., 0] / w, wh[..., 1] / h
    boxes = torch.stack([cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2], -1).clamp(0, 1)
    return scores, cat + 1, boxes
