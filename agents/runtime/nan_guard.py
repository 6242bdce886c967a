"""The NaN guard: a non-finite loss stops a run before the update, and the last good checkpoint stays."""

from __future__ import annotations

import os

import torch


class NonFiniteLoss(RuntimeError):
    """A NaN or infinite loss: the run stops and the last good checkpoint stays."""


def check_finite(loss: torch.Tensor, what: str, remedy: str, checkpoint: str | os.PathLike | None = None) -> None:
    """Raise :class:`NonFiniteLoss` when ``loss`` is NaN or infinite, before it reaches an optimiser step.

    Args:
        loss: the scalar loss of this step.
        what: where it happened, as the message starts (``"step 2: detector loss"``).
        remedy: what to try (``"lower --lr or try --bf16 off"``).
        checkpoint: the last good checkpoint, named in the message (None: "kept").
    """
    if not torch.isfinite(loss):
        raise NonFiniteLoss(nonfinite_message(what, loss.item(), remedy, checkpoint))


def nonfinite_message(what: str, value: float, remedy: str, checkpoint: str | os.PathLike | None = None) -> str:
    """The message of a :class:`NonFiniteLoss`: where, the value, the remedy and the checkpoint kept."""
    return f"{what} is {value} ({remedy}); the last good checkpoint is {checkpoint if checkpoint else 'kept'}"
