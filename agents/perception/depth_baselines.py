"""Depth baselines measured the same way as SARPN: a FastDepth-class network and the mean depth.

- ``SmallDepthNet``: FastDepth (Wofk et al., ICRA 2019): a MobileNet encoder to 7 x 7, then a
  decoder of depthwise-separable 5x5 stages with nearest upsampling and additive skips (their
  NNConv5 with skips), no pyramid. About 0.74 GMAC at 224, as FastDepth's.
- ``MeanDepth``: the per-pixel mean depth of the train set, the floor every model must beat.

Both predict at 112 x 112 from a 224 input, SARPN's finest scale, so the metrics see the same grid.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn


def _separable(c_in: int, c_out: int, k: int = 3, stride: int = 1) -> nn.Sequential:
    """Depthwise k x k conv-BN-ReLU, then pointwise conv-BN-ReLU (MobileNet v1's block)."""
    return nn.Sequential(
        nn.Conv2d(c_in, c_in, k, stride=stride, padding=k // 2, groups=c_in, bias=False),
        nn.BatchNorm2d(c_in), nn.ReLU(inplace=True),
        nn.Conv2d(c_in, c_out, 1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True))


class SmallDepthNet(nn.Module):
    """FastDepth-class encoder-decoder: one depth map at half the input side.

    Encoder (MobileNet v1 widths): 112 px x 64, 56 x 128, 28 x 256, 14 x 512, 7 x 1024.
    Decoder: four stages of separable 5x5 conv, x2 nearest upsampling and an added skip
    (7 -> 14 -> 28 -> 56 -> 112), then a separable 5x5 to 32 channels and a 1x1 to the depth.
    FastDepth's fifth upsampling (to 224) is left out: the output matches SARPN's finest scale.

    Args:
        init_depth: the depth in metres every pixel starts near (the output conv's bias).
    """

    def __init__(self, init_depth: float = 2.5) -> None:
        super().__init__()
        self.stem = nn.Sequential(nn.Conv2d(3, 32, 3, stride=2, padding=1, bias=False), nn.BatchNorm2d(32),
                                  nn.ReLU(inplace=True), _separable(32, 64))
        self.enc2 = nn.Sequential(_separable(64, 128, stride=2), _separable(128, 128))
        self.enc3 = nn.Sequential(_separable(128, 256, stride=2), _separable(256, 256))
        self.enc4 = nn.Sequential(_separable(256, 512, stride=2), *[_separable(512, 512) for _ in range(5)])
        self.enc5 = nn.Sequential(_separable(512, 1024, stride=2), _separable(1024, 1024))
        self.dec = nn.ModuleList(_separable(c, c // 2, k=5) for c in (1024, 512, 256, 128))
        self.head = nn.Sequential(_separable(64, 32, k=5), nn.Conv2d(32, 1, 1))
        nn.init.constant_(self.head[-1].bias, math.log(math.expm1(init_depth)))  # softplus^-1
        for m in self.modules():
            if isinstance(m, nn.Conv2d) and m is not self.head[-1]:
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")

    def forward(self, x: Tensor) -> list[Tensor]:
        """[B, 3, 224, 224] -> [depth [B, 1, 112, 112]] in metres (softplus, float32), a one-item list."""
        x1 = self.stem(x)
        x2 = self.enc2(x1)
        x3 = self.enc3(x2)
        x4 = self.enc4(x3)
        y = self.enc5(x4)
        for dec, skip in zip(self.dec, (x4, x3, x2, x1)):
            y = F.interpolate(dec(y), scale_factor=2, mode="nearest") + skip
        return [F.softplus(self.head(y).float())]


class MeanDepth:
    """The per-pixel mean of the train set's valid depth (pixels <= 0 or non-finite are skipped).

    A pixel that no training map saw valid takes the mean over all valid pixels.
    """

    def __init__(self) -> None:
        self.mean: Tensor | None = None
        self.n_maps = 0

    def fit(self, depth_maps: Iterable[Tensor | np.ndarray]) -> MeanDepth:
        """Accumulate [H, W] depth maps in metres (all of one size); returns self."""
        total = count = None
        for d in depth_maps:
            d = torch.as_tensor(d, dtype=torch.float64)
            if d.ndim != 2:
                raise ValueError(f"MeanDepth.fit expects [H, W] depth maps, got shape {tuple(d.shape)}")
            if total is None:
                total, count = torch.zeros_like(d), torch.zeros_like(d)
            elif d.shape != total.shape:
                raise ValueError(f"MeanDepth.fit: maps of different sizes, {tuple(d.shape)} after {tuple(total.shape)}")
            ok = torch.isfinite(d) & (d > 0)
            total += torch.where(ok, d, 0.0)
            count += ok
            self.n_maps += 1
        if total is None or count.sum() == 0:
            raise ValueError("MeanDepth.fit: no valid depth pixel in the maps given")
        fallback = total.sum() / count.sum()
        self.mean = torch.where(count > 0, total / count.clamp_min(1), fallback).float()
        return self

    def predict(self, batch: Tensor | int, size: tuple[int, int] | None = None) -> Tensor:
        """The mean map for every item: a batch [B, ...] (e.g. images) or its size B -> [B, 1, H, W].

        ``size`` resamples the mean map (area average when shrinking, bilinear otherwise), e.g. to
        (112, 112) to sit on the grid of SARPN's finest output.
        """
        if self.mean is None:
            raise RuntimeError("MeanDepth.predict before fit or load_state_dict")
        m = self.mean.to(batch.device if isinstance(batch, Tensor) else "cpu")[None, None]
        n = batch if isinstance(batch, int) else len(batch)
        if size is not None and tuple(size) != tuple(m.shape[-2:]):
            shrink = size[0] <= m.shape[-2] and size[1] <= m.shape[-1]
            m = F.interpolate(m, size=size, mode="area") if shrink else \
                F.interpolate(m, size=size, mode="bilinear", align_corners=False)
        return m.expand(n, 1, *m.shape[-2:])

    def state_dict(self) -> dict[str, Any]:
        return {"mean": self.mean, "n_maps": self.n_maps}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        if not isinstance(state.get("mean"), Tensor) or state["mean"].ndim != 2:
            raise ValueError(f"MeanDepth.load_state_dict: expected a [H, W] 'mean' tensor, got keys {sorted(state)}")
        self.mean = state["mean"].float()
        self.n_maps = int(state.get("n_maps", 0))
