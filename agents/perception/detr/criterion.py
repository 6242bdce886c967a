"""DETR's set loss (``SetCriterion``): class cross-entropy with a no-object weight, L1 and GIoU on matched boxes.

The loss is computed for the last decoder layer and, as auxiliary losses, for every earlier one
(each matched on its own); box losses are normalised by the number of objects in the batch.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor

from .box_ops import box_cxcywh_to_xyxy, generalized_box_iou
from .matcher import HungarianMatcher


class SetCriterion:
    """Args: ``num_classes`` (no-object is class ``num_classes``), ``eos_coef`` (its weight, DETR's 0.1),
    the matcher, and the weights of the ``ce``, ``bbox`` (L1) and ``giou`` terms (DETR's 1, 5, 2)."""

    def __init__(self, num_classes: int, matcher: HungarianMatcher | None = None, eos_coef: float = 0.1,
                 weights: dict[str, float] | None = None):
        self.num_classes = num_classes
        self.matcher = matcher or HungarianMatcher()
        self.weights = weights or {"ce": 1.0, "bbox": 5.0, "giou": 2.0}
        self.class_weight = torch.ones(num_classes + 1)
        self.class_weight[-1] = eos_coef

    def layer_loss(self, logits: Tensor, boxes: Tensor, targets: list[dict[str, Tensor]]) -> dict[str, Tensor]:
        """The three terms of one decoder layer: ``logits [B, Q, C+1]``, ``boxes [B, Q, 4]``."""
        match = self.matcher(logits, boxes, targets)
        batch = torch.cat([torch.full((len(r),), i, dtype=torch.long) for i, (r, _) in enumerate(match)])
        pred = torch.cat([torch.as_tensor(r, dtype=torch.long) for r, _ in match])
        target_classes = torch.full(logits.shape[:2], self.num_classes, dtype=torch.long, device=logits.device)
        target_classes[batch, pred] = torch.cat([t["labels"][c] for t, (_, c) in zip(targets, match)])
        ce = F.cross_entropy(logits.float().transpose(1, 2), target_classes,
                             weight=self.class_weight.to(logits.device))
        n = max(sum(len(t["labels"]) for t in targets), 1)
        src = boxes[batch, pred].float()
        tgt = torch.cat([t["boxes"][c] for t, (_, c) in zip(targets, match)]).float()
        l1 = F.l1_loss(src, tgt, reduction="sum") / n
        giou = (1 - torch.diag(generalized_box_iou(box_cxcywh_to_xyxy(src), box_cxcywh_to_xyxy(tgt)))).sum() / n
        return {"ce": ce, "bbox": l1, "giou": giou}

    def __call__(self, outputs: dict[str, Tensor], targets: list[dict[str, Tensor]]) -> tuple[Tensor, dict]:
        """Weighted sum over the terms of every decoder layer; the last layer's terms for logging."""
        logits, boxes = outputs["all_logits"], outputs["all_boxes"]  # [L, B, Q, .]
        total = logits.new_zeros(())
        last = {}
        for layer in range(logits.shape[0]):
            terms = self.layer_loss(logits[layer], boxes[layer], targets)
            total = total + sum(self.weights[k] * v for k, v in terms.items())
            last = terms
        return total, {k: float(v.detach()) for k, v in last.items()}
