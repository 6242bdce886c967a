"""DN-DETR's denoising queries (Li et al., CVPR 2022), on the reference points of Conditional DETR.

Bipartite matching is unstable early on: a query's target changes from step to step, so its box
regression learns slowly. DN-DETR adds, in training only, ``groups`` noised copies of every
ground-truth object as extra decoder queries and asks each to reconstruct its own object, with no
matching. Here a denoising query's reference point is its noised centre (the head also adds its
noised width and height to the size logits), its content query is the embedding of its
possibly flipped label, and its positional query comes from its noised box. An attention mask
keeps the matching queries from seeing them and the groups from seeing each other, so inference
(no denoising queries) sees what training's matching part saw.

Noise, DN-DETR's: each label is replaced by a random category with probability ``label_noise``
(0.2); each centre moves by up to ``box_noise`` (0.4) times half the box's width and height, and
each width and height is scaled by a factor in ``1 +- box_noise``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor

LABEL_NOISE = 0.2
BOX_NOISE = 0.4


@dataclass
class DenoisingQueries:
    """``groups`` noised copies of each image's objects, padded to ``pad`` per group (the batch's most objects).

    ``labels [B, N]`` (noised, 0-based), ``boxes [B, N, 4]`` (noised cxcywh), ``valid [B, N]`` (a real
    object, not padding), ``target_labels [B, N]`` and ``target_boxes [B, N, 4]`` (what each reconstructs);
    ``N = groups x pad``.
    """

    labels: Tensor
    boxes: Tensor
    valid: Tensor
    target_labels: Tensor
    target_boxes: Tensor
    groups: int
    pad: int


def make_denoising_queries(targets: list[dict[str, Tensor]], groups: int, num_classes: int,
                           label_noise: float = LABEL_NOISE, box_noise: float = BOX_NOISE) -> DenoisingQueries | None:
    """The noised queries of a batch (torch's global RNG, so a seeded run repeats), or None without objects."""
    pad = max(len(t["labels"]) for t in targets)
    if groups <= 0 or pad == 0:
        return None
    b, device = len(targets), targets[0]["boxes"].device
    target_labels = torch.zeros(b, pad, dtype=torch.long, device=device)
    target_boxes = torch.full((b, pad, 4), 0.5, device=device)
    valid = torch.zeros(b, pad, dtype=torch.bool, device=device)
    for i, t in enumerate(targets):
        n = len(t["labels"])
        target_labels[i, :n], target_boxes[i, :n], valid[i, :n] = t["labels"], t["boxes"].float(), True
    target_labels, target_boxes, valid = (x.repeat(1, groups, *[1] * (x.dim() - 2))
                                          for x in (target_labels, target_boxes, valid))
    flip = torch.rand(target_labels.shape, device=device) < label_noise
    labels = torch.where(flip, torch.randint_like(target_labels, num_classes), target_labels)
    wh = target_boxes[..., 2:]
    spread = torch.cat([wh / 2, wh], -1) * box_noise  # centre by up to half the size, size by up to all of it
    boxes = (target_boxes + (torch.rand_like(target_boxes) * 2 - 1) * spread).clamp(1e-4, 1.0)
    return DenoisingQueries(labels, boxes, valid, target_labels, target_boxes, groups, pad)


def attention_mask(queries: int, groups: int, pad: int, device: torch.device | None = None) -> Tensor:
    """The decoder self-attention's mask ``[Q + N, Q + N]`` (True: may not attend): matching queries first.

    Matching queries see only each other; a denoising query sees the matching queries and its own group.
    """
    total = queries + groups * pad
    mask = torch.zeros(total, total, dtype=torch.bool, device=device)
    mask[:queries, queries:] = True
    for g in range(groups):
        a, z = queries + g * pad, queries + (g + 1) * pad
        mask[a:z, queries:a] = True
        mask[a:z, z:] = True
    return mask
