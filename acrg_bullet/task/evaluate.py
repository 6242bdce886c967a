"""Evaluation over a split's fixed episodes, and the two reference policies (random, shortest path).

A policy is ``act(obs, env) -> action``; the trained agents of ``agents/`` plug in the same way.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.metrics import EpisodeResult, PathLength, Success, Summary

Policy = Callable[[dict, ObjectNavEnv], int]


def random_policy(seed: int = 0) -> Policy:
    """Uniform over the six actions (the paper's Random row)."""
    rng = np.random.default_rng(seed)
    return lambda obs, env: int(rng.integers(6))


def oracle_policy(obs: dict, env: ObjectNavEnv) -> int:
    """Follows the optimal first action of the shortest-path table: Success 1, SPL 1."""
    return env.optimal_action()


def evaluate(env: ObjectNavEnv, policy: Policy, episodes: int | None = None) -> Summary:
    """Run ``policy`` on the env's fixed episodes (all, or the first ``episodes``)."""
    summary = Summary()
    success, length = Success(), PathLength()
    for k in range(len(env.episodes) if episodes is None else min(episodes, len(env.episodes))):
        obs, info = env.reset(options={"episode": k})
        success.reset()
        length.reset()
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(policy(obs, env))
            success.update(info, term)
            length.update(info, term)
            done = term or trunc
        summary.add(EpisodeResult(info["episode_id"], info["room"], info["target"], info["l_opt"], length.get(),
                                  success.get()))
    return summary
