"""What attention pretraining and DAgger share: the update, the parameters it reached, the record of an epoch.

Both note which parameters got a non-zero gradient at some step (``touched``): A3C then gives those
the smaller ``lr_pretrained``. Both are generators that yield an :class:`ImitationRecord` after each
epoch (attention) or round (DAgger); the trainer logs and checkpoints it, and stops by no longer asking.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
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


@dataclass
class FitTally:
    """The losses and argmax accuracy of one epoch or round of imitation updates, and the progress bar's figures."""

    losses: list[float] = field(default_factory=list)
    correct: int = 0
    total: int = 0

    def add(self, loss: Tensor, logits: Tensor, labels: Tensor, bar) -> None:
        """Count one batch in, and show the last 20 batches' mean loss and the accuracy so far on ``bar``."""
        self.losses.append(loss.item())
        self.correct += int((logits.argmax(-1) == labels).sum())
        self.total += len(labels)
        bar.update(len(labels))
        bar.set_postfix(loss=f"{np.mean(self.losses[-20:]):.3f}", accuracy=f"{self.correct / self.total:.3f}")

    def loss(self) -> float:
        return float(np.mean(self.losses)) if self.losses else float("nan")

    def accuracy(self) -> float:
        return self.correct / max(self.total, 1)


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
