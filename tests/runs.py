"""Settings of the small runs that several test files share (tiny preset, seconds each)."""

from __future__ import annotations

from agents.config import PretrainArgs, TrainArgs

STEPS = 4  # the shared SARPN run's optimiser steps (conftest's ``perception_run``)


def pretrain_args(root, out, **kw) -> PretrainArgs:
    """A few SARPN steps on tiny: batch 2, two extra views per room, validation every 2 steps."""
    base = dict(preset="tiny", data_dir=str(root), out=str(out), steps=STEPS, batch_size=2, extra_views=2,
                views_renderer="tiny", val_every=2, val_states=4, test_states=6, probe_states=24, log_every=1,
                threads=1, seed=3)
    return PretrainArgs(**{**base, **kw})


def tiny_args(data, out, **kw) -> TrainArgs:
    """A few seconds of navigation training on tiny: 2 envs, 6-step episodes, short validations."""
    base = dict(method="acrg", preset="tiny", data_dir=str(data), out=str(out), device="cpu", threads=1, workers=1,
                envs=2, episodes=4, max_steps=6, imitation_epochs=1, imitation_samples=16, imitation_batch=8,
                dagger_rounds=2, dagger_episodes=2, dagger_epochs=1, val_every=4, val_episodes=2, val_max_steps=6,
                val_envs=2, checkpoint_every=4, log_every=2)
    return TrainArgs(**{**base, **kw})
