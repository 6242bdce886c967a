"""Attention blocks that associate graph nodes with image regions (ACRG section III-B, Table IV).

Every block maps keys/values ``F`` [B, N, d] (the ACRG representation, one token per graph node) and
queries ``G_p`` [B, hw, d] (the position-encoded global feature) to [B, hw, d]:

* :class:`Transformer`: DETR's encoder-decoder, post-norm (the paper's choice and the VTNet code the
  author's release borrows): the encoder runs self-attention over ``F``, the decoder starts from
  zeros with ``G_p`` as its query position and attends to the encoded ``F``. VTNet
  (:mod:`agents.methods.vtnet`) uses the same class with its own layer counts and heads.
* :class:`MultiHeadAttention`: one multi-head attention, ``G_p`` queries, ``F`` keys and values
  (Table IV "MHA").
* :class:`SiameseAttention`: a single-head attention whose query and key projections are one shared
  (siamese) layer (Table IV "siamese attention"; the paper gives no detail, this is our reading).

:func:`sine_position_embedding` is the fixed embedding that makes ``G_p`` (and VTNet's global
descriptor) position-encoded.
"""

from __future__ import annotations

import copy
import math

import torch
from torch import nn
from torch.nn.functional import relu


def sine_position_embedding(size: int = 7, channels: int = 256, temperature: float = 10000.0) -> torch.Tensor:
    """DETR's unnormalised sine embedding of a ``size`` x ``size`` grid, as VTNet's and ACRG's code build it.

    Args:
        size: the feature map's height and width (7 for ResNet18 at 224 px).
        channels: embedding channels; the first half encodes the row, the second the column.
        temperature: the wavelength base.

    Returns:
        [1, channels, size, size]; channel ``2k`` is a sine, ``2k + 1`` a cosine of each half.
    """
    half = channels // 2
    ones = torch.ones(1, size, size)
    y_embed, x_embed = ones.cumsum(1), ones.cumsum(2)  # 1..size, as the public code (no normalisation)
    dim_t = temperature ** (2 * torch.div(torch.arange(half), 2, rounding_mode="floor") / half)
    pos_x = x_embed[..., None] / dim_t
    pos_y = y_embed[..., None] / dim_t
    pos_x = torch.stack((pos_x[..., 0::2].sin(), pos_x[..., 1::2].cos()), dim=4).flatten(3)
    pos_y = torch.stack((pos_y[..., 0::2].sin(), pos_y[..., 1::2].cos()), dim=4).flatten(3)
    return torch.cat((pos_y, pos_x), dim=3).permute(0, 3, 1, 2)


class EncoderLayer(nn.Module):
    """Post-norm self-attention + feed-forward layer (DETR's ``TransformerEncoderLayer``).

    Args:
        d_model: token width.
        heads: attention heads.
        feedforward: hidden width of the feed-forward network.
        dropout: dropout after attention, inside and after the feed-forward network.
    """

    def __init__(self, d_model: int, heads: int, feedforward: int, dropout: float):
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d_model, heads, dropout=dropout, batch_first=True)
        self.linear1 = nn.Linear(d_model, feedforward)
        self.linear2 = nn.Linear(feedforward, d_model)
        self.norm1 = nn.LayerNorm(d_model)
        self.norm2 = nn.LayerNorm(d_model)
        self.dropout = nn.Dropout(dropout)
        self.dropout1 = nn.Dropout(dropout)
        self.dropout2 = nn.Dropout(dropout)

    def forward(self, src: torch.Tensor, key_bias: torch.Tensor | None = None) -> torch.Tensor:
        """[B, S, d] -> [B, S, d]; ``key_bias`` [B, S] is added to every attention logit of its key (see
        :meth:`Transformer.forward`)."""
        attn = self.self_attn(src, src, src, key_padding_mask=key_bias, need_weights=False)[0]
        src = self.norm1(src + self.dropout1(attn))
        ffn = self.linear2(self.dropout(relu(self.linear1(src))))
        return self.norm2(src + self.dropout2(ffn))


class DecoderLayer(nn.Module):
    """Post-norm self-attention, cross-attention and feed-forward layer (DETR's ``TransformerDecoderLayer``).

    Args:
        d_model: token width.
        heads: attention heads.
        feedforward: hidden width of the feed-forward network.
        dropout: dropout after each attention, inside and after the feed-forward network.
    """

    def __init__(self, d_model: int, heads: int, feedforward: int, dropout: float):
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d_model, heads, dropout=dropout, batch_first=True)
        self.multihead_attn = nn.MultiheadAttention(d_model, heads, dropout=dropout, batch_first=True)
        self.linear1 = nn.Linear(d_model, feedforward)
        self.linear2 = nn.Linear(feedforward, d_model)
        self.norm1 = nn.LayerNorm(d_model)
        self.norm2 = nn.LayerNorm(d_model)
        self.norm3 = nn.LayerNorm(d_model)
        self.dropout = nn.Dropout(dropout)
        self.dropout1 = nn.Dropout(dropout)
        self.dropout2 = nn.Dropout(dropout)
        self.dropout3 = nn.Dropout(dropout)

    def forward(self, tgt: torch.Tensor, memory: torch.Tensor, query_pos: torch.Tensor,
                memory_bias: torch.Tensor | None = None) -> torch.Tensor:
        """``tgt`` [B, Q, d], ``memory`` [B, S, d], ``query_pos`` [B, Q, d] -> [B, Q, d].

        ``query_pos`` is added to the queries (and self-attention keys) of every layer, as in DETR;
        ``memory_bias`` [B, S] to the cross-attention logits of each memory token.
        """
        q = tgt + query_pos
        tgt = self.norm1(tgt + self.dropout1(self.self_attn(q, q, tgt, need_weights=False)[0]))
        cross = self.multihead_attn(tgt + query_pos, memory, memory, key_padding_mask=memory_bias,
                                    need_weights=False)[0]
        tgt = self.norm2(tgt + self.dropout2(cross))
        ffn = self.linear2(self.dropout(relu(self.linear1(tgt))))
        return self.norm3(tgt + self.dropout3(ffn))


class Transformer(nn.Module):
    """Encoder over the graph tokens ``F``, decoder with ``G_p`` as queries (ACRG section III-B; VTNet's too).

    ``layers`` encoder and ``layers`` decoder layers (``decoder_layers`` sets the decoder's apart)
    and a final decoder LayerNorm: ACRG's "1 layer" is one of each, and the complexity table
    (528,896 parameters for ACRG, 1,057,280 for VTNet's "2 layers") counts exactly that structure
    with feed-forward 512, attention weights aside. VTNet: 4 heads, 2 + 2 layers (its release: 8
    heads, 6 + 6).

    Args:
        d_model: token width (256).
        heads: attention heads (8; Table V also 4; VTNet 4).
        layers: encoder layers, and decoder layers unless ``decoder_layers`` is given (1; Table V also
            2, 4, 6).
        feedforward: feed-forward hidden width (512).
        dropout: dropout rate (0.1, DETR's and VTNet's).
        decoder_layers: decoder layers when they differ from ``layers`` (None: ``layers``).
    """

    def __init__(self, d_model: int = 256, heads: int = 8, layers: int = 1, feedforward: int = 512,
                 dropout: float = 0.1, decoder_layers: int | None = None):
        super().__init__()
        enc = EncoderLayer(d_model, heads, feedforward, dropout)
        dec = DecoderLayer(d_model, heads, feedforward, dropout)
        self.encoder = nn.ModuleList(copy.deepcopy(enc) for _ in range(layers))
        decoder_layers = layers if decoder_layers is None else decoder_layers
        self.decoder = nn.ModuleList(copy.deepcopy(dec) for _ in range(decoder_layers))
        self.decoder_norm = nn.LayerNorm(d_model)
        self.reset_parameters()

    def reset_parameters(self) -> None:
        """DETR's ``_reset_parameters``: xavier-uniform for every matrix (biases and norms untouched)."""
        for p in self.parameters():
            if p.dim() > 1:
                nn.init.xavier_uniform_(p)

    def forward(self, F: torch.Tensor, G_p: torch.Tensor, tgt: torch.Tensor | None = None,
                key_bias: torch.Tensor | None = None) -> torch.Tensor:
        """Keys/values ``F`` [B, N, d] and queries ``G_p`` [B, hw, d] -> the visual representation [B, hw, d].

        ``tgt`` [B, hw, d] is the decoder's input (None: zeros, DETR's; the queries then enter only as
        positions, so the output is made of ``F``'s values alone). ``key_bias`` [B, N] (float) is added to
        the logits of every attention over ``F``'s tokens: ``log m`` makes a token count as ``m`` identical
        copies of itself, ``-inf`` leaves it out (:func:`agents.methods.vtnet.merge_padding`).
        """
        memory = F
        for layer in self.encoder:
            memory = layer(memory, key_bias)
        out = torch.zeros_like(G_p) if tgt is None else tgt
        for layer in self.decoder:
            out = layer(out, memory, G_p, key_bias)
        return self.decoder_norm(out)


class MultiHeadAttention(nn.Module):
    """One multi-head attention, ``G_p`` queries and ``F`` keys and values (Table IV "MHA").

    Args:
        d_model: token width.
        heads: attention heads.
        dropout: attention dropout.
    """

    def __init__(self, d_model: int = 256, heads: int = 8, dropout: float = 0.1):
        super().__init__()
        self.attn = nn.MultiheadAttention(d_model, heads, dropout=dropout, batch_first=True)

    def forward(self, F: torch.Tensor, G_p: torch.Tensor) -> torch.Tensor:
        """``F`` [B, N, d], ``G_p`` [B, hw, d] -> [B, hw, d]."""
        return self.attn(G_p, F, F, need_weights=False)[0]


class SiameseAttention(nn.Module):
    """``softmax(phi(G_p) phi(F)^T / sqrt(d)) F`` with one projection ``phi`` shared by both sides.

    The paper names "siamese attention" (Table IV) without a definition; a siamese network applies
    the same weights to both inputs, so here queries and keys go through one shared layer and
    ``F`` itself is the value.

    Args:
        d_model: token width.
    """

    def __init__(self, d_model: int = 256):
        super().__init__()
        self.phi = nn.Linear(d_model, d_model)
        self.scale = 1.0 / math.sqrt(d_model)

    def forward(self, F: torch.Tensor, G_p: torch.Tensor) -> torch.Tensor:
        """``F`` [B, N, d], ``G_p`` [B, hw, d] -> [B, hw, d]."""
        weights = torch.softmax(self.phi(G_p) @ self.phi(F).transpose(1, 2) * self.scale, dim=-1)  # [B, hw, N]
        return weights @ F
