"""DETR's set loss (``SetCriterion``): class cross-entropy with a no-object weight, L1 and GIoU on matched boxes.

The loss is computed for the last decoder layer and, as auxiliary losses, for every earlier one
(each matched on its own); box losses are normalised by the number of objects in the batch.
DN-DETR's denoising queries, where given, add the same three terms per layer without matching:
each reconstructs its own object (cross-entropy to its class, L1, GIoU), normalised
by the number of denoising queries that hold an object.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor

from .box_ops import box_cxcywh_to_xyxy, generalized_box_iou
from .denoising import DenoisingQueries
from .matcher import HungarianMatcher


def box_terms(src: Tensor, tgt: Tensor, n: int) -> dict[str, Tensor]:
    """L1 and GIoU losses (``bbox``, ``giou``) of paired cxcywh boxes ``[M, 4]``, summed and divided by ``n``."""
    src, tgt = src.float(), tgt.float()
    giou = torch.diag(generalized_box_iou(box_cxcywh_to_xyxy(src), box_cxcywh_to_xyxy(tgt)))
    return {"bbox": F.l1_loss(src, tgt, reduction="sum") / n, "giou": (1 - giou).sum() / n}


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
        tgt = torch.cat([t["boxes"][c] for t, (_, c) in zip(targets, match)])
        return {"ce": ce, **box_terms(boxes[batch, pred], tgt, n)}

    def denoising_loss(self, logits: Tensor, boxes: Tensor, dn: DenoisingQueries) -> dict[str, Tensor]:
        """The three terms of one layer's denoising queries: ``logits [B, N, C+1]``, ``boxes [B, N, 4]``."""
        v = dn.valid
        ce = F.cross_entropy(logits[v].float(), dn.target_labels[v])
        return {"ce": ce, **box_terms(boxes[v], dn.target_boxes[v], max(int(v.sum()), 1))}

    def __call__(self, outputs: dict[str, Tensor], targets: list[dict[str, Tensor]],
                 dn: DenoisingQueries | None = None) -> tuple[Tensor, dict]:
        """Weighted sum over the terms of every decoder layer (and of the denoising queries ``dn``, where
        given); the last layer's terms for logging (``dn_``-prefixed for the denoising ones)."""
        logits, boxes = outputs["all_logits"], outputs["all_boxes"]  # [L, B, Q, .]
        total = logits.new_zeros(())
        last = {}
        for layer in range(logits.shape[0]):
            terms = self.layer_loss(logits[layer], boxes[layer], targets)
            if dn is not None:
                dn_terms = self.denoising_loss(outputs["dn_logits"][layer], outputs["dn_boxes"][layer], dn)
                total = total + sum(self.weights[k] * v for k, v in dn_terms.items())
                terms = {**terms, **{f"dn_{k}": v for k, v in dn_terms.items()}}
            total = total + sum(self.weights[k] * v for k, v in terms.items() if k in self.weights)
            last = terms
        return total, {k: float(v.detach()) for k, v in last.items()}
