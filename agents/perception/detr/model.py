"""The detector head (DETR's ``DETR`` module) over a frozen backbone map.

``[B, C_in, H, W]`` backbone map (layer4 of our SARPN encoder: 512 x 7 x 7 at 224 px) -> a 1 x 1
input projection to ``d`` = 256, the :class:`~.transformer.Transformer` over its ``HW`` cells and
``Q`` = 100 learned queries, then per query and decoder layer a class head (22 categories and
no-object) and a box head (a 3-layer MLP predicting offsets from the query's reference point, in
logit space, Conditional DETR's way). The last layer's embedding ``[B, Q, 256]`` is the feature
the navigation agents read, as the paper reads its DETR's.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn

from .box_ops import inverse_sigmoid
from .position_encoding import PositionEmbeddingSine
from .transformer import MLP, Transformer


class DETRHead(nn.Module):
    """Args: ``in_channels``, ``num_classes`` (22), ``queries`` (100), and the transformer's sizes."""

    def __init__(self, in_channels: int = 512, num_classes: int = 22, queries: int = 100, d: int = 256,
                 heads: int = 8, enc_layers: int = 2, dec_layers: int = 3, ffn: int = 1024, dropout: float = 0.1):
        super().__init__()
        self.arch = {"in_channels": in_channels, "num_classes": num_classes, "queries": queries, "d": d,
                     "heads": heads, "enc_layers": enc_layers, "dec_layers": dec_layers, "ffn": ffn,
                     "dropout": dropout}
        self.input_proj = nn.Conv2d(in_channels, d, 1)
        self.position = PositionEmbeddingSine(d // 2)
        self.query_embed = nn.Embedding(queries, d)
        self.transformer = Transformer(d, heads, enc_layers, dec_layers, ffn, dropout)
        self.class_embed = nn.Linear(d, num_classes + 1)
        self.bbox_embed = MLP(d, d, 4, 3)
        nn.init.zeros_(self.bbox_embed.layers[-1].weight)  # start at the reference point, half the frame wide
        nn.init.zeros_(self.bbox_embed.layers[-1].bias)

    def forward(self, maps: Tensor) -> dict[str, Tensor]:
        """``maps [B, C_in, H, W]`` -> ``logits [B, Q, C+1]``, ``boxes [B, Q, 4]`` (cxcywh in [0, 1]),
        ``features [B, Q, d]``, and every layer's ``all_logits`` / ``all_boxes`` ``[L, B, Q, .]``."""
        src = self.input_proj(maps)
        pos = self.position(src).flatten(2).transpose(1, 2)
        hs, reference = self.transformer(src.flatten(2).transpose(1, 2), pos, self.query_embed.weight)
        offsets = self.bbox_embed(hs)  # [L, B, Q, 4]
        centre = offsets[..., :2] + inverse_sigmoid(reference)[None]
        boxes = torch.cat([centre, offsets[..., 2:]], -1).sigmoid()
        logits = self.class_embed(hs)
        return {"logits": logits[-1], "boxes": boxes[-1], "features": hs[-1], "all_logits": logits,
                "all_boxes": boxes}
