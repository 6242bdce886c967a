"""The detector head (DETR's ``DETR`` module) over a frozen backbone map.

``[B, C_in, H, W]`` backbone map (layer4 of our SARPN encoder: 512 x 7 x 7 at 224 px) -> a 1 x 1
input projection to ``d`` = 256, the :class:`~.transformer.Transformer` over its ``HW`` cells and
``Q`` = 100 learned queries, then per query and decoder layer a class head (22 categories and
no-object) and a box head (a 3-layer MLP predicting offsets from the query's reference point, in
logit space, Conditional DETR's way). The last layer's embedding ``[B, Q, 256]`` is the feature
the navigation agents read, as the paper reads its DETR's. With ``denoising`` the head also takes
DN-DETR's denoising queries in training (:mod:`.denoising`): a label embedding gives their content,
an MLP of their noised box's sine embedding their positional query, and their noised width and
height are added to the size logits (a matching query's size reference is 0.5, logit 0).
"""

from __future__ import annotations

import torch
from torch import Tensor, nn

from .box_ops import inverse_sigmoid
from .denoising import DenoisingQueries, attention_mask
from .position_encoding import PositionEmbeddingSine, sine_embed
from .transformer import MLP, Transformer


class DETRHead(nn.Module):
    """Args: ``in_channels``, ``num_classes`` (22), ``queries`` (100), the transformer's sizes, and
    ``denoising`` (the modules that embed DN-DETR's denoising queries)."""

    ARCH_ADDED = {"denoising": False}  # arch keys newer than the first checkpoints, as those were built

    def __init__(self, in_channels: int = 512, num_classes: int = 22, queries: int = 100, d: int = 256,
                 heads: int = 8, enc_layers: int = 2, dec_layers: int = 3, ffn: int = 1024, dropout: float = 0.1,
                 denoising: bool = False):
        super().__init__()
        self.arch = {"in_channels": in_channels, "num_classes": num_classes, "queries": queries, "d": d,
                     "heads": heads, "enc_layers": enc_layers, "dec_layers": dec_layers, "ffn": ffn,
                     "dropout": dropout, "denoising": denoising}
        self.input_proj = nn.Conv2d(in_channels, d, 1)
        self.position = PositionEmbeddingSine(d // 2)
        self.query_embed = nn.Embedding(queries, d)
        self.transformer = Transformer(d, heads, enc_layers, dec_layers, ffn, dropout)
        self.class_embed = nn.Linear(d, num_classes + 1)
        self.bbox_embed = MLP(d, d, 4, 3)
        nn.init.zeros_(self.bbox_embed.layers[-1].weight)  # start at the reference point, half the frame wide
        nn.init.zeros_(self.bbox_embed.layers[-1].bias)
        if denoising:
            self.label_embed = nn.Embedding(num_classes, d)
            self.dn_position = MLP(d, d, d, 2)

    def forward(self, maps: Tensor, dn: DenoisingQueries | None = None) -> dict[str, Tensor]:
        """``maps [B, C_in, H, W]`` -> ``logits [B, Q, C+1]``, ``boxes [B, Q, 4]`` (cxcywh in [0, 1]),
        ``features [B, Q, d]``, and every layer's ``all_logits`` / ``all_boxes`` ``[L, B, Q, .]``; with
        denoising queries ``dn`` (``N`` of them) also their ``dn_logits`` / ``dn_boxes`` ``[L, B, N, .]``."""
        src = self.input_proj(maps)
        pos = self.position(src).flatten(2).transpose(1, 2)
        q = self.arch["queries"]
        extra, size_ref = None, None
        if dn is not None:
            if not self.arch["denoising"]:
                raise ValueError("denoising queries given to a head built without denoising=True")
            d = self.arch["d"]
            box_pe = torch.cat([sine_embed(dn.boxes[..., :2], d // 4), sine_embed(dn.boxes[..., 2:], d // 4)], -1)
            extra = (self.label_embed(dn.labels), self.dn_position(box_pe), dn.boxes[..., :2],
                     attention_mask(q, dn.groups, dn.pad, maps.device))
            b = maps.shape[0]
            size_ref = torch.cat([torch.zeros(b, q, 2, device=maps.device), inverse_sigmoid(dn.boxes[..., 2:])], 1)
        hs, reference = self.transformer(src.flatten(2).transpose(1, 2), pos, self.query_embed.weight, extra)
        offsets = self.bbox_embed(hs)  # [L, B, Q (+ N), 4]
        centre = offsets[..., :2] + inverse_sigmoid(reference)[None]
        size = offsets[..., 2:] if size_ref is None else offsets[..., 2:] + size_ref[None]
        boxes = torch.cat([centre, size], -1).sigmoid()
        logits = self.class_embed(hs)
        out = {"logits": logits[-1, :, :q], "boxes": boxes[-1, :, :q], "features": hs[-1, :, :q],
               "all_logits": logits[:, :, :q], "all_boxes": boxes[:, :, :q]}
        if dn is not None:
            out["dn_logits"], out["dn_boxes"] = logits[:, :, q:], boxes[:, :, q:]
        return out
