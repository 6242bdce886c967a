"""Depth metrics: the standard table (Eigen et al., NeurIPS 2014) and the F1 of depth edges.

All are per-pixel means over the valid pixels (gt > 0 and finite) of every image seen, not means of
per-image values: ``DepthMetrics`` keeps sums, so the metrics over many batches equal those over
their concatenation. RMSE is the square root of the pooled mean squared error.

- AbsRel = mean |d - d*| / d*; RMSE = sqrt(mean (d - d*)^2); log10 = mean |log10 d - log10 d*|;
- delta_k = share of pixels with max(d / d*, d* / d) < 1.25^k, k = 1, 2, 3;
- edge_f1: depth edges as in Hu et al. (WACV 2019), the evaluation SARPN reports: the magnitude of
  the unnormalised Sobel gradient of depth (a step of h metres gives 4h), thresholded (0.5 by
  default; Hu et al. use 0.25, 0.5 and 1), on pixels whose 3 x 3 window is valid. Unlike Hu et al.'s
  exact pixel match, a predicted edge pixel counts as correct within 1 pixel of a ground-truth edge
  (and vice versa for recall), by a 3 x 3 dilation. Edge counts are pooled over all images too.
  The threshold is in metres per pixel of the evaluated grid: compare models on one grid.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor

DEPTH_EPS = 1e-3  # metres; predictions are clamped to it for the ratio and log terms

_SOBEL_X = torch.tensor([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]], dtype=torch.float64)


def _as_bhw(x: Tensor, name: str) -> Tensor:
    if x.ndim == 4 and x.shape[1] == 1:
        x = x[:, 0]
    if x.ndim != 3:
        raise ValueError(f"depth metrics: {name} must be [B, H, W] or [B, 1, H, W], got {tuple(x.shape)}")
    return x


def depth_edges(depth: Tensor, valid: Tensor, threshold: float) -> Tensor:
    """Edge pixels of [B, H, W] depth: Sobel magnitude > threshold where the 3 x 3 window is valid.

    Returns [B, H, W] bool (the one-pixel border is never an edge).
    """
    d = torch.where(valid, depth, torch.zeros_like(depth)).double().unsqueeze(1)
    k = _SOBEL_X.to(d.device)
    g = F.conv2d(d, torch.stack([k, k.t()]).unsqueeze(1), padding=1)
    mag = g.pow(2).sum(1).sqrt()
    inner = -F.max_pool2d(-valid.unsqueeze(1).double(), 3, stride=1, padding=1)[:, 0] > 0
    inner[:, 0, :] = inner[:, -1, :] = False
    inner[:, :, 0] = inner[:, :, -1] = False
    return (mag > threshold) & inner


def _dilate(edges: Tensor, tolerance: int) -> Tensor:
    if tolerance == 0:
        return edges
    k = 2 * tolerance + 1
    return F.max_pool2d(edges.unsqueeze(1).float(), k, stride=1, padding=tolerance)[:, 0] > 0


class DepthMetrics:
    """Accumulates the depth metrics over batches (per-pixel sums; see the module docstring).

    Args:
        edge_threshold: Sobel magnitude above which a pixel is a depth edge.
        edge_tolerance: pixels of slack when matching edges (a (2t+1)^2 dilation).
    """

    KEYS = ("AbsRel", "RMSE", "log10", "delta1", "delta2", "delta3", "edge_f1")

    def __init__(self, edge_threshold: float = 0.5, edge_tolerance: int = 1) -> None:
        self.edge_threshold = edge_threshold
        self.edge_tolerance = edge_tolerance
        self.reset()

    def reset(self) -> None:
        self.sums = dict.fromkeys(("abs_rel", "sq", "log10", "d1", "d2", "d3"), 0.0)
        self.n = 0
        self.edges = dict.fromkeys(("pred", "gt", "pred_hit", "gt_hit"), 0)

    @torch.no_grad()
    def update(self, pred: Tensor, gt: Tensor, valid: Tensor | None = None) -> None:
        """Add a batch: pred and gt [B, H, W] or [B, 1, H, W] in metres, on one grid.

        Args:
            pred: predicted depth.
            gt: ground truth; pixels <= 0 or non-finite are invalid.
            valid: optional bool mask of the same shape, combined with gt's own validity.
        """
        pred, gt = _as_bhw(pred, "pred").double(), _as_bhw(gt, "gt").double()
        if pred.shape != gt.shape:
            raise ValueError(f"depth metrics: pred {tuple(pred.shape)} and gt {tuple(gt.shape)} differ; "
                             "resize the prediction to the ground truth's grid first")
        ok = torch.isfinite(gt) & (gt > 0)
        if valid is not None:
            ok &= _as_bhw(valid, "valid").bool()
        p, g = pred[ok].clamp_min(DEPTH_EPS), gt[ok]
        ratio = torch.maximum(p / g, g / p)
        self.sums["abs_rel"] += ((p - g).abs() / g).sum().item()
        self.sums["sq"] += (p - g).pow(2).sum().item()
        self.sums["log10"] += (torch.log10(p) - torch.log10(g)).abs().sum().item()
        for k in (1, 2, 3):
            self.sums[f"d{k}"] += (ratio < 1.25 ** k).sum().item()
        self.n += int(ok.sum())
        pe = depth_edges(pred, ok, self.edge_threshold)
        ge = depth_edges(gt, ok, self.edge_threshold)
        self.edges["pred"] += int(pe.sum())
        self.edges["gt"] += int(ge.sum())
        self.edges["pred_hit"] += int((pe & _dilate(ge, self.edge_tolerance)).sum())
        self.edges["gt_hit"] += int((ge & _dilate(pe, self.edge_tolerance)).sum())

    def compute(self) -> dict[str, float]:
        """The metrics so far, keys ``KEYS`` plus ``n_pixels``; NaN where nothing was valid.

        edge_f1 is 2PR / (P + R) with P = matched predicted / predicted edge pixels and R = matched
        ground-truth / ground-truth edge pixels; 1 when neither has an edge, 0 when only one has.
        """
        n = self.n
        out = {k: float("nan") for k in self.KEYS}
        if n:
            out.update(AbsRel=self.sums["abs_rel"] / n, RMSE=(self.sums["sq"] / n) ** 0.5,
                       log10=self.sums["log10"] / n, delta1=self.sums["d1"] / n,
                       delta2=self.sums["d2"] / n, delta3=self.sums["d3"] / n)
            e = self.edges
            if e["pred"] == 0 and e["gt"] == 0:
                out["edge_f1"] = 1.0
            else:
                p = e["pred_hit"] / e["pred"] if e["pred"] else 0.0
                r = e["gt_hit"] / e["gt"] if e["gt"] else 0.0
                out["edge_f1"] = 2 * p * r / (p + r) if p + r > 0 else 0.0
        out["n_pixels"] = n
        return out


def depth_metrics(pred: Tensor, gt: Tensor, valid: Tensor | None = None, edge_threshold: float = 0.5
                  ) -> dict[str, float]:
    """The metrics of one batch (``DepthMetrics`` over a single update)."""
    m = DepthMetrics(edge_threshold=edge_threshold)
    m.update(pred, gt, valid)
    return m.compute()


def edge_f1(pred: Tensor, gt: Tensor, valid: Tensor | None = None, threshold: float = 0.5,
            tolerance: int = 1) -> float:
    """F1 of depth edges of one batch, pooled over its pixels (see the module docstring)."""
    m = DepthMetrics(edge_threshold=threshold, edge_tolerance=tolerance)
    m.update(pred, gt, valid)
    return m.compute()["edge_f1"]
