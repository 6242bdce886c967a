"""Settings of the small runs that several test files share (tiny preset, seconds each)."""

from __future__ import annotations

from agents.config import PretrainArgs

STEPS = 4  # the shared SARPN run's optimiser steps (conftest's ``perception_run``)


def pretrain_args(root, out, **kw) -> PretrainArgs:
    """A few SARPN steps on tiny: batch 2, two extra views per room, validation every 2 steps."""
    base = dict(preset="tiny", data_dir=str(root), out=str(out), steps=STEPS, batch_size=2, extra_views=2,
                views_renderer="tiny", val_every=2, val_states=4, test_states=6, probe_states=24, log_every=1,
                threads=1, seed=3)
    return PretrainArgs(**{**base, **kw})
