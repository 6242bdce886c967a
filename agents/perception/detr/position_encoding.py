"""Sine position embeddings (DETR's ``PositionEmbeddingSine``) of map cells and of 2-d reference points."""

from __future__ import annotations

import math

import torch
from torch import Tensor, nn


def sine_embed(coords: Tensor, num_feats: int = 128, temperature: float = 10000.0) -> Tensor:
    """``[..., 2]`` (x, y) in [0, 1] -> ``[..., 2 num_feats]``: y's sines and cosines, then x's (DETR's order)."""
    dim_t = torch.arange(num_feats, dtype=torch.float32, device=coords.device)
    dim_t = temperature ** (2 * (dim_t // 2) / num_feats)
    scaled = coords.float() * 2 * math.pi
    pos = scaled[..., None] / dim_t  # [..., 2, F]
    pos = torch.stack([pos[..., 0::2].sin(), pos[..., 1::2].cos()], -1).flatten(-2)  # interleaved sin, cos
    return torch.cat([pos[..., 1, :], pos[..., 0, :]], -1)


class PositionEmbeddingSine(nn.Module):
    """The embedding of every cell of an ``H x W`` map: its normalised centre, through :func:`sine_embed`.

    Shapes: ``[B, C, H, W]`` map -> ``[B, 2 num_feats, H, W]`` (no mask: every map is a whole frame).
    """

    def __init__(self, num_feats: int = 128, temperature: float = 10000.0):
        super().__init__()
        self.num_feats, self.temperature = num_feats, temperature

    def forward(self, x: Tensor) -> Tensor:
        b, _, h, w = x.shape
        ys = (torch.arange(h, dtype=torch.float32, device=x.device) + 0.5) / h
        xs = (torch.arange(w, dtype=torch.float32, device=x.device) + 0.5) / w
        grid = torch.stack(torch.meshgrid(xs, ys, indexing="xy"), -1)  # [H, W, 2] as (x, y)
        pos = sine_embed(grid, self.num_feats, self.temperature).permute(2, 0, 1)
        return pos[None].expand(b, -1, -1, -1)
