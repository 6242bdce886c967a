"""The shared one-row-per-category preprocessing (agents/methods/detections.py)."""

import torch

from agents.methods.detections import top_per_label
from agents.perception.detect import DETR_LABEL, DETR_SCORE, NO_OBJECT


def rows(labels: list[int], scores: list[float], n: int = 6) -> torch.Tensor:
    x = torch.zeros(1, n, 264)
    x[0, :, DETR_LABEL] = NO_OBJECT
    for i, (lab, s) in enumerate(zip(labels, scores)):
        x[0, i, DETR_LABEL], x[0, i, DETR_SCORE], x[0, i, 0] = lab, s, i + 1  # column 0 names the row
    return x


def test_best_row_per_label_in_label_order_then_padding():
    detr = rows([5, 2, 5, 9], [0.4, 0.7, 0.9, 0.5])
    depth = torch.arange(6.0).reshape(1, 6, 1).expand(1, 6, 2).contiguous()
    pad = torch.full((264,), -1.0)
    out, d = top_per_label(detr, depth, pad_row=pad)
    assert out[0, :3, 0].tolist() == [2, 3, 4]  # label 2 (row 2), label 5's best (row 3), label 9 (row 4)
    assert d[0, :3, 0].tolist() == [1, 2, 3]  # the depths move with their rows
    assert (out[0, 3:] == -1).all() and (d[0, 3:] == 0).all()


def test_ties_go_to_the_first_row_and_no_object_is_dropped():
    out = top_per_label(rows([3, 3, NO_OBJECT], [0.6, 0.6, 1.0]))[0]
    assert out[0, 0, 0] == 1 and not out[0, 1:].any()
