"""The encoder-decoder: DETR's encoder, and the decoder of Conditional DETR (Meng et al., ICCV 2021).

DETR from scratch needs hundreds of epochs because its cross-attention must learn where each
query looks from content alone. Conditional DETR's fix, used here: every query has a reference
point ``s`` (from its learned position embedding), the box head predicts offsets from it, and
the cross-attention's query is the concatenation, per head, of a content part and a spatial part
``p_q = lambda(f) * PE(s)`` (``lambda`` from the decoder embedding ``f``); the keys likewise concatenate
content and the cell's position embedding, so that the spatial parts match query and cell positions
directly. Post-norm, as DETR; the decoder's final norm is applied to every layer's output (the
auxiliary losses read them).

Shapes: memory ``[B, HW, d]``, its position ``[B, HW, d]``, queries ``[B, Q, d]``.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from .position_encoding import sine_embed


class MLP(nn.Module):
    """``layers`` linear layers with ReLU between them (DETR's box head)."""

    def __init__(self, d_in: int, d_hidden: int, d_out: int, layers: int):
        super().__init__()
        dims = [d_in] + [d_hidden] * (layers - 1) + [d_out]
        self.layers = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:]))

    def forward(self, x: Tensor) -> Tensor:
        for i, layer in enumerate(self.layers):
            x = layer(x) if i == len(self.layers) - 1 else F.relu(layer(x))
        return x


class EncoderLayer(nn.Module):
    """Self-attention over the map's cells (position added to queries and keys), then the FFN."""

    def __init__(self, d: int, heads: int, ffn: int, dropout: float):
        super().__init__()
        self.attn = nn.MultiheadAttention(d, heads, dropout=dropout, batch_first=True)
        self.ffn = nn.Sequential(nn.Linear(d, ffn), nn.ReLU(), nn.Dropout(dropout), nn.Linear(ffn, d))
        self.norm1, self.norm2 = nn.LayerNorm(d), nn.LayerNorm(d)
        self.drop = nn.Dropout(dropout)

    def forward(self, x: Tensor, pos: Tensor) -> Tensor:
        q = x + pos
        x = self.norm1(x + self.drop(self.attn(q, q, x, need_weights=False)[0]))
        return self.norm2(x + self.drop(self.ffn(x)))


class ConditionalCrossAttention(nn.Module):
    """Cross-attention whose queries and keys concatenate, per head, a content and a spatial part.

    Each head compares ``[q_content, q_spatial]`` with ``[k_content, k_position]``, so its logits
    are the sum of a content and a spatial dot product (Conditional DETR, eq. 2).
    """

    def __init__(self, d: int, heads: int, dropout: float):
        super().__init__()
        self.heads, self.dropout = heads, dropout
        self.q_content, self.q_spatial = nn.Linear(d, d), nn.Linear(d, d)
        self.k_content, self.k_position = nn.Linear(d, d), nn.Linear(d, d)
        self.value, self.out = nn.Linear(d, d), nn.Linear(d, d)

    def _split(self, x: Tensor) -> Tensor:
        b, n, d = x.shape
        return x.view(b, n, self.heads, d // self.heads).transpose(1, 2)  # [B, H, N, d_h]

    def forward(self, tgt: Tensor, spatial: Tensor, memory: Tensor, pos: Tensor) -> Tensor:
        q = torch.cat([self._split(self.q_content(tgt)), self._split(self.q_spatial(spatial))], -1)
        k = torch.cat([self._split(self.k_content(memory)), self._split(self.k_position(pos))], -1)
        v = self._split(self.value(memory))
        # SDPA scales by 1/sqrt(2 d_h), the concatenated width
        o = F.scaled_dot_product_attention(q, k, v, dropout_p=self.dropout if self.training else 0.0)
        b, h, n, dh = o.shape
        return self.out(o.transpose(1, 2).reshape(b, n, h * dh))


class DecoderLayer(nn.Module):
    """Self-attention among the queries, conditional cross-attention to the memory, the FFN."""

    def __init__(self, d: int, heads: int, ffn: int, dropout: float):
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d, heads, dropout=dropout, batch_first=True)
        self.cross_attn = ConditionalCrossAttention(d, heads, dropout)
        self.ffn = nn.Sequential(nn.Linear(d, ffn), nn.ReLU(), nn.Dropout(dropout), nn.Linear(ffn, d))
        self.norm1, self.norm2, self.norm3 = nn.LayerNorm(d), nn.LayerNorm(d), nn.LayerNorm(d)
        self.drop = nn.Dropout(dropout)

    def forward(self, tgt: Tensor, query_pos: Tensor, spatial: Tensor, memory: Tensor, pos: Tensor,
                mask: Tensor | None = None) -> Tensor:
        q = tgt + query_pos
        tgt = self.norm1(tgt + self.drop(self.self_attn(q, q, tgt, attn_mask=mask, need_weights=False)[0]))
        tgt = self.norm2(tgt + self.drop(self.cross_attn(tgt, spatial, memory, pos)))
        return self.norm3(tgt + self.drop(self.ffn(tgt)))


class Transformer(nn.Module):
    """Encoder over the map, Conditional DETR decoder over ``Q`` learned queries.

    ``forward(src [B, HW, d], pos [B, HW, d], query_pos [Q, d])`` returns the decoder embeddings
    of every layer ``[L, B, Q, d]`` (final norm applied) and the reference points ``[B, Q, 2]``
    (unnormalised: the box head adds its offsets to their logits). ``extra`` appends queries given
    whole, DN-DETR's denoising ones (:mod:`.denoising`): their content ``[B, N, d]``, positional
    query ``[B, N, d]``, reference points ``[B, N, 2]`` and the self-attention mask ``[Q + N, Q + N]``;
    the outputs then hold ``Q + N`` queries.
    """

    def __init__(self, d: int = 256, heads: int = 8, enc_layers: int = 2, dec_layers: int = 3, ffn: int = 1024,
                 dropout: float = 0.1):
        super().__init__()
        self.d = d
        self.encoder = nn.ModuleList(EncoderLayer(d, heads, ffn, dropout) for _ in range(enc_layers))
        self.decoder = nn.ModuleList(DecoderLayer(d, heads, ffn, dropout) for _ in range(dec_layers))
        self.norm = nn.LayerNorm(d)
        self.ref_point = MLP(d, d, 2, 2)  # s = sigmoid(ref_point(p)): each query's reference point
        self.query_scale = MLP(d, d, d, 2)  # lambda(f): how the spatial query is modulated by content
        for p in self.parameters():
            if p.dim() > 1:
                nn.init.xavier_uniform_(p)

    def forward(self, src: Tensor, pos: Tensor, query_pos: Tensor,
                extra: tuple[Tensor, Tensor, Tensor, Tensor] | None = None) -> tuple[Tensor, Tensor]:
        memory = src
        for layer in self.encoder:
            memory = layer(memory, pos)
        b = src.shape[0]
        query_pos = query_pos[None].expand(b, -1, -1)
        reference = self.ref_point(query_pos).sigmoid()  # [B, Q, 2]
        tgt, mask = torch.zeros_like(query_pos), None
        if extra is not None:
            extra_tgt, extra_pos, extra_ref, mask = extra
            tgt, query_pos = torch.cat([tgt, extra_tgt], 1), torch.cat([query_pos, extra_pos], 1)
            reference = torch.cat([reference, extra_ref], 1)
        pe = sine_embed(reference, self.d // 2)  # [B, Q, d]
        outs = []
        for i, layer in enumerate(self.decoder):
            scale = 1.0 if i == 0 else self.query_scale(tgt)  # the first layer has no decoder embedding yet
            tgt = layer(tgt, query_pos, pe * scale, memory, pos, mask)
            outs.append(self.norm(tgt))
        return torch.stack(outs), reference
