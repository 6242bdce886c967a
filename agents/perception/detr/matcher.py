"""Hungarian matching of predictions to ground truth (DETR's ``HungarianMatcher``), by scipy."""

from __future__ import annotations

import numpy as np
import torch
from scipy.optimize import linear_sum_assignment
from torch import Tensor

from .box_ops import box_cxcywh_to_xyxy, generalized_box_iou


class HungarianMatcher:
    """Per image, the assignment of ``Q`` predictions to its ``n`` objects of least total cost.

    cost = ``cost_class`` x (-p(class)) + ``cost_bbox`` x L1(cxcywh) + ``cost_giou`` x (-GIoU),
    DETR's weights 1, 5, 2. Returns one ``(prediction indices, target indices)`` pair per image.
    """

    def __init__(self, cost_class: float = 1.0, cost_bbox: float = 5.0, cost_giou: float = 2.0):
        self.cost_class, self.cost_bbox, self.cost_giou = cost_class, cost_bbox, cost_giou

    @torch.no_grad()
    def __call__(self, logits: Tensor, boxes: Tensor, targets: list[dict[str, Tensor]]
                 ) -> list[tuple[np.ndarray, np.ndarray]]:
        """``logits [B, Q, C+1]``, ``boxes [B, Q, 4]`` cxcywh in [0, 1]; targets ``labels`` (0-based), ``boxes``."""
        b, q = logits.shape[:2]
        sizes = [len(t["labels"]) for t in targets]
        if sum(sizes) == 0:
            return [(np.zeros(0, np.int64), np.zeros(0, np.int64)) for _ in targets]
        prob = logits.flatten(0, 1).float().softmax(-1)
        out_box = boxes.flatten(0, 1).float()
        tgt_ids = torch.cat([t["labels"] for t in targets])
        tgt_box = torch.cat([t["boxes"] for t in targets]).float()
        cost = (self.cost_bbox * torch.cdist(out_box, tgt_box, p=1) - self.cost_class * prob[:, tgt_ids]
                - self.cost_giou * generalized_box_iou(box_cxcywh_to_xyxy(out_box), box_cxcywh_to_xyxy(tgt_box)))
        cost = cost.view(b, q, -1).cpu().numpy()
        out, start = [], 0
        for i, n in enumerate(sizes):
            rows, cols = linear_sum_assignment(cost[i, :, start:start + n])
            out.append((rows.astype(np.int64), cols.astype(np.int64)))
            start += n
        return out
