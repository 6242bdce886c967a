"""VTNet: the visual transformer network of Du et al. 2021 ("VTNet: Visual Transformer Network for ObjectNav").

A spatial-aware local descriptor (one token per DETR row: its feature, label, box, score and
whether it is the target) is encoded by a transformer encoder; a position-aware global descriptor
(the ResNet map plus a fixed sine embedding of its 7 x 7 positions) gives the decoder's 49 queries;
the decoder's 49 x 256 output is reduced to 49 x 64 and the previous action becomes a 50th token
(3200 inputs to the shared policy). Layer sizes follow the public code's ``VTNetModel``; the paper's
table sets 4 heads and 2 layers (the release: 8 heads, 6 + 6 layers, variant ``vtnet-release``).
The transformer and the sine embedding are ACRG's (:mod:`agents.methods.attention`): the same
DETR blocks, so each is defined once. See ``docs/methods/vtnet.md``.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import torch
import torch.nn.functional as F
from torch import nn

from agents.methods.attention import Transformer, sine_position_embedding
from agents.methods.base import ActionTokenVisual, Observations
from agents.methods.detections import drop_below
from agents.methods.detections import top_per_label as _top_per_label
from agents.methods.policy import N_ACTIONS, weights_init
from agents.perception.detect import BOX_FRAME, DETR_BOX, DETR_FEATURE, DETR_LABEL, DETR_SCORE

RELU_GAIN = nn.init.calculate_gain("relu")
VARIANTS: dict[str, dict[str, int | bool]] = {
    "vtnet": {"nhead": 4, "num_encoder_layers": 2, "num_decoder_layers": 2},  # the paper's complexity table
    "vtnet-release": {"nhead": 8, "num_encoder_layers": 6, "num_decoder_layers": 6},  # the public code's defaults
    # ours, not the paper's: the global descriptor is also the decoder's input (the release feeds zeros), so
    # the frame's content reaches the output, not only the attention weights over the detection tokens
    "vtnet-image": {"nhead": 4, "num_encoder_layers": 2, "num_decoder_layers": 2, "image_input": True},
    # ours: a learned detector's rows under 0.3 read as padding, as ACRG's score-0.3 (no change on the oracle's)
    "score-0.3": {"nhead": 4, "num_encoder_layers": 2, "num_decoder_layers": 2, "min_score": 0.3},
}


def top_per_label(rows: torch.Tensor) -> torch.Tensor:
    """The public code's DETR preprocessing (:func:`agents.methods.detections.top_per_label`), zero padding.

    The "no object" rows are zeroed too (``--detr-padding``, on by default), so a state without
    detections gives all-zero rows.

    Args:
        rows: [N, R, 264] DETR rows (label 1..22, 23 = no object).

    Returns:
        [N, R, 264]: the kept rows first (ascending label; ties go to the first row), zeros after.
    """
    return _top_per_label(rows)[0]


def merge_padding(rows: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The zero rows after :func:`top_per_label`'s kept ones as a single token that counts for all of them.

    Exact without dropout (eval mode): the encoder has no positions, so identical input tokens stay
    identical through every layer, and a softmax over ``m`` copies of a key is the softmax over one
    with ``log m`` added to its logit. At most 22 of the 100 rows are kept (about 2 per state on
    the demo store), so the encoder and the cross-attention run on a few tokens instead of 100.
    In train mode the merged token takes one dropout mask where the public code's copies each take
    their own: only the dropout noise on the "nothing here" token differs.

    Args:
        rows: [N, R, 264] after :func:`top_per_label` (kept rows first, zeros after).

    Returns:
        ``rows`` [N, K, 264] (K: the most kept rows in the batch + 1, at most R) and ``key_bias`` [N, K]
        for :meth:`~agents.methods.attention.Transformer.forward`: 0 on a kept row, ``log(R - kept)`` on
        the first zero row, ``-inf`` on the rest.
    """
    n, r, _ = rows.shape
    kept = (rows[..., DETR_LABEL] > 0).sum(1)  # [N]
    k = min(int(kept.max()) + 1 if n else 1, r)
    slot = torch.arange(k, device=rows.device)[None]
    pad = torch.where(slot == kept[:, None], (r - kept[:, None]).to(rows.dtype).log(), float("-inf"))
    return rows[:, :k], torch.where(slot < kept[:, None], 0.0, pad)


@contextmanager
def all_rows(visual: nn.Module) -> Iterator[None]:
    """Within it, a VTNet visual part runs all 100 rows, unmerged (one attention column per row, the
    paper's MAC count); any other module is left as it is."""
    merge = getattr(visual, "merge_padding", None)
    if merge is not None:
        visual.merge_padding = False
    try:
        yield
    finally:
        if merge is not None:
            visual.merge_padding = merge


class LocalDescriptor(nn.Module):
    """Spatial-aware local descriptor: ``[ReLU(Linear(feature)), label, box / 300, score, indicator]`` per row.

    Args:
        feature_dim: DETR feature width, 256.
        d_model: token width, 256 (the feature goes to ``d_model - 7``: 249).
    """

    def __init__(self, feature_dim: int = 256, d_model: int = 256):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(feature_dim, d_model - 7), nn.ReLU())

    def forward(self, rows: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        """``rows`` [N, R, 264] (after :func:`top_per_label`), ``target`` long [N] -> tokens [N, R, 256]."""
        label = rows[..., DETR_LABEL:DETR_LABEL + 1]
        # the target's label is its index + 1; zeroed rows have label 0 and never match
        indicator = (label.round() == (target.long() + 1)[:, None, None]).to(rows.dtype)
        return torch.cat([self.embed(rows[..., DETR_FEATURE]), label,  # the raw label 1..22, as the public code
                          rows[..., DETR_BOX] / BOX_FRAME, rows[..., DETR_SCORE:DETR_SCORE + 1], indicator], dim=-1)


class GlobalDescriptor(nn.Module):
    """Position-aware global descriptor: ``ReLU(Conv1x1(resnet)) + P``, ``P`` the fixed sine embedding.

    ``P`` is :func:`~agents.methods.attention.sine_position_embedding` (DETR's, y half then x half;
    the public code's ``get_gloabal_pos_embedding``), [1, d_model, size, size].

    Args:
        in_channels: backbone channels, 512.
        d_model: token width, 256.
        size: side of the map, 7.
    """

    def __init__(self, in_channels: int = 512, d_model: int = 256, size: int = 7):
        super().__init__()
        self.conv = nn.Conv2d(in_channels, d_model, 1)
        self.register_buffer("position", sine_position_embedding(size, d_model), persistent=False)

    def forward(self, resnet: torch.Tensor) -> torch.Tensor:
        """[N, 512, 7, 7] -> queries [N, 49, 256]."""
        return (F.relu(self.conv(resnet)) + self.position).flatten(2).transpose(1, 2)


class VTNetVisual(ActionTokenVisual):
    """VTNet's visual representation: 49 transformer outputs reduced to 64-d, plus a 64-d action token (50 x 64).

    Args:
        nhead: attention heads (4 in the paper's table, 8 in the release).
        num_encoder_layers: encoder layers (2; release 6).
        num_decoder_layers: decoder layers (2; release 6).
        dim_feedforward: feed-forward width, 512.
        dropout: dropout inside the transformer, 0.1.
        d_model: token width, 256.
        token_dim: width of each of the 50 output tokens, 64.
        rep_dropout: dropout after the token reduction (the public code's ``dropout_rate``, 0).
        min_score: rows scoring under it read as "no object" (:func:`~agents.methods.detections.drop_below`,
            variant ``score-0.3``; 0: every stored row).
        image_input: the global descriptor is the decoder's input as well as its query positions (variant
            ``vtnet-image``; the public code's input is zeros: a state without detections then gives the
            same output whatever the frame shows).

    ``merge_padding`` (attribute, on by default; ours, not the release's): the zero rows run as one
    token (:func:`merge_padding`): in eval mode the same output up to rounding, 2.3x (batch 8) to 2.9x
    (batch 128) faster, and 2.75x faster imitation steps (``bench/speed/vtnet_padding.py``); in train
    mode the same up to how dropout falls on them.
    Off, all 100 rows run as in the public code.
    """

    observations = ("resnet", "detr")
    output_dim = 3200
    encoding_dim = 3136

    def __init__(self, nhead: int = 4, num_encoder_layers: int = 2, num_decoder_layers: int = 2,
                 dim_feedforward: int = 512, dropout: float = 0.1, d_model: int = 256, token_dim: int = 64,
                 rep_dropout: float = 0.0, image_input: bool = False, min_score: float = 0.0):
        super().__init__()
        self.image_input = image_input
        self.min_score = float(min_score)
        self.merge_padding = True
        self.local_descriptor = LocalDescriptor(256, d_model)
        self.global_descriptor = GlobalDescriptor(512, d_model)
        # DETR's post-norm encoder-decoder: no positions in the encoder; the decoder's input is zeros and
        # the global descriptor enters as its query positions, then a final LayerNorm
        self.transformer = Transformer(d_model, nhead, num_encoder_layers, dim_feedforward, dropout,
                                       decoder_layers=num_decoder_layers)
        self.visual_rep_embedding = nn.Sequential(
            nn.Linear(d_model, 128), nn.ReLU(), nn.Linear(128, token_dim), nn.ReLU(), nn.Dropout(rep_dropout))
        self.embed_action = nn.Linear(N_ACTIONS, token_dim)
        self.encoding_dim = 7 * 7 * token_dim
        self.output_dim = self.encoding_dim + token_dim
        self.reset_parameters()

    def reset_parameters(self) -> None:
        """The public code's init order: the transformer's xavier, then ``weights_init``, then the ReLU gain.

        ``weights_init`` reaches every ``Linear``/``Conv`` (the attention's ``out_proj`` included, not
        its ``in_proj``); the global descriptor's conv is then scaled by the ReLU gain.
        """
        self.transformer.reset_parameters()
        self.apply(weights_init)
        with torch.no_grad():
            self.global_descriptor.conv.weight.mul_(RELU_GAIN)

    def encode(self, obs: Observations) -> torch.Tensor:
        """``resnet`` [N,512,7,7], ``detr`` [N,100,264], ``target`` [N] -> the 49 tokens flattened [N, 3136]."""
        detr = drop_below(obs["detr"], min_score=self.min_score)[0] if self.min_score > 0 else obs["detr"]
        rows, key_bias = top_per_label(detr), None
        if self.merge_padding:
            rows, key_bias = merge_padding(rows)  # [N, K, 264]: the same output, on fewer tokens
        local = self.local_descriptor(rows, obs["target"])  # [N, 100 or K, 256]
        queries = self.global_descriptor(obs["resnet"])  # [N, 49, 256]
        out = self.transformer(local, queries, queries if self.image_input else None, key_bias)  # [N, 49, 256]
        return self.visual_rep_embedding(out).flatten(1)  # [N, 49 x 64]
