"""What attention pretraining and DAgger share: the update, the parameters it reached, the record of an epoch.

Both note which parameters got a non-zero gradient at some step (``touched``): A3C then gives those
the smaller ``lr_pretrained``. Both are generators that yield an :class:`ImitationRecord` after each
epoch (attention) or round (DAgger); the trainer logs and checkpoints it, and stops by no longer asking.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import torch
from torch import nn

from agents.runtime.nan_guard import check_finite

Tensor = torch.Tensor


@dataclass
class ImitationRecord:
    """One finished epoch (attention pretraining) or round (DAgger).

    Attributes:
        index: the epoch's or round's number, from 1.
        metrics: what the log's ``imitation-<stage>`` row holds.
        state: the stage's resume state after it (optimiser, scheduler, ``touched``, ...), for ``last.pt``.
        trained: full names of the parameters the stage has trained so far.
    """

    index: int
    metrics: dict[str, float]
    state: dict[str, Any]
    trained: set[str]


def mark_touched(module: nn.Module, touched: dict[str, bool]) -> None:
    """Note in ``touched`` which of ``module``'s parameters got a non-zero gradient (once true, it stays)."""
    for n, p in module.named_parameters():
        if p.grad is not None and not touched.get(n, False):
            touched[n] = bool(p.grad.abs().sum() > 0)


def imitation_update(opt: torch.optim.Optimizer, loss: Tensor, where: str, params: list[nn.Parameter], clip: float,
           marked: nn.Module, touched: dict[str, bool]) -> None:
    """One imitation update: NaN guard, backward, note which of ``marked``'s parameters it reached, clip, step."""
    check_finite(loss, f"{where}: imitation loss", "lower --imitation-lr")
    opt.zero_grad(set_to_none=True)
    loss.backward()
    mark_touched(marked, touched)
    nn.utils.clip_grad_norm_(params, clip)
    opt.step()
