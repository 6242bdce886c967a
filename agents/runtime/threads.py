"""``--threads N``: torch's CPU threads."""

from __future__ import annotations

import os

import torch


def set_threads(n: int) -> None:
    """Use ``n`` CPU threads; 0 or less: every core this process may run on (its affinity, not the machine's)."""
    torch.set_num_threads(n if n > 0 else len(os.sched_getaffinity(0)))
