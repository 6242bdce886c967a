"""Detection preprocessing shared by the DETR-reading methods (VTNet, ACRG's ``release`` variant), and the
score threshold of the ``score-0.3`` variants (:func:`drop_below`).

The released VTNet and ACRG agents keep one DETR row per category (``process_detr_input``): the
most confident, in label order, ahead of the rest. VTNet pads the rest with zeros (the release's
``--detr-padding``); ACRG pads as the feature store does (:data:`DETR_PAD_ROW`, label 23).
"""

from __future__ import annotations

import torch

from agents.perception.detect import DETR_LABEL, DETR_PAD_ROW, DETR_SCORE, N_CATEGORIES


def drop_below(detr: torch.Tensor, *aligned: torch.Tensor, min_score: float) -> tuple[torch.Tensor, ...]:
    """The rows scoring under ``min_score`` replaced by the store's padding (label 23; ``aligned`` rows zeros), in
    place of order: a learned detector's operating point read from its store (the oracle's rows all score 1).

    A store keeps rows down to its detector's ``min_score`` (0.05 for the centre head), about 38 a state, most of
    them false. ``bench.probes.target_presence`` measures what each threshold keeps.
    """
    low = (detr[..., DETR_SCORE] < min_score)[..., None]
    return (torch.where(low, torch.tensor(DETR_PAD_ROW).to(detr), detr),
            *(torch.where(low, torch.zeros((), dtype=a.dtype), a) for a in aligned))


def top_per_label(detr: torch.Tensor, *aligned: torch.Tensor,
                  pad_row: torch.Tensor | None = None) -> tuple[torch.Tensor, ...]:
    """The most confident row of each category 1..22 moved to the front, in label order; padding after.

    Args:
        detr: [B, N, 264] DETR rows (label 1..22; 23, "no object", is never kept).
        aligned: tensors [B, N, C] with one row per DETR row (ACRG's depths), moved with them.
        pad_row: [264] row that fills the rest of ``detr`` (default zeros); ``aligned`` fill with zeros.

    Returns:
        ``(detr, *aligned)``, each of its input's shape. Ties go to the first row.
    """
    b, n, _ = detr.shape
    label = detr[..., DETR_LABEL].round().long()
    member = label[..., None] == torch.arange(1, N_CATEGORIES + 1, device=detr.device)  # [B, N, 22]
    score = detr[..., DETR_SCORE, None].expand_as(member).masked_fill(~member, float("-inf"))
    best = score.argmax(1)  # [B, 22]: the first maximum
    present = member.any(1)
    slot = torch.where(present, present.long().cumsum(1) - 1, n)  # absent categories go to a dropped row n

    def move(rows: torch.Tensor, pad: torch.Tensor) -> torch.Tensor:
        w = rows.shape[-1]
        out = pad.to(rows).expand(b, n + 1, w).clone()
        picked = rows.gather(1, best[..., None].expand(-1, -1, w))
        return out.scatter(1, slot[..., None].expand(-1, -1, w), picked)[:, :n]

    pad = torch.zeros(detr.shape[-1]) if pad_row is None else torch.as_tensor(pad_row)
    return (move(detr, pad), *(move(x, torch.zeros(x.shape[-1])) for x in aligned))
