"""The two reference agents that bracket the task: uniform random (the paper's Random row) and shortest path.

The shortest-path agent is privileged: it is built with an oracle of the optimal action instead of
seeing the env, so that no other agent needs (or gets) the env.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import VectorEnv

from acrg_bullet.config import ACTIONS
from acrg_bullet.task.agent import check_episode_start

Oracle = Callable[[], np.ndarray]
"""The optimal action of each environment's current state, ``int64 [num_envs]`` (``[1]`` for one env)."""


def shortest_path_oracle(env: gym.Env | VectorEnv) -> Oracle:
    """The shortest-path oracle of an :class:`~acrg_bullet.task.env.ObjectNavEnv` or a vector env of them.

    Reads ``ObjectNavEnv.optimal_action`` (the first action of a shortest path to the target from the
    current state) through any wrappers; for a vector env, of every sub-environment in order.
    """
    if isinstance(env, VectorEnv):
        return lambda: np.asarray(env.call("optimal_action"), np.int64)
    optimal_action = env.get_wrapper_attr("optimal_action")
    return lambda: np.array([optimal_action()], np.int64)


class RandomAgent:
    """Uniform over the actions, Done included (the paper's Random row); seeded, so runs repeat.

    One stream serves all environments: a vector run repeats for the same seed and number of
    environments, but draws differently from a single-environment run.

    Args:
        seed: seed of the random stream.
    """

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)

    def reset(self) -> None:
        """Nothing to forget: the agent has no memory."""

    def act(self, observations: Mapping[str, Any]) -> int:
        return int(self.rng.integers(len(ACTIONS)))

    def act_batch(self, observations: Mapping[str, np.ndarray], episode_start: np.ndarray) -> np.ndarray:
        n = len(check_episode_start(episode_start))
        return self.rng.integers(len(ACTIONS), size=n, dtype=np.int64)


class ShortestPathAgent:
    """Follows a shortest path to a state where the target counts as visible, then Done: Success 1, SPL 1.

    Args:
        oracle: the optimal action of the current state(s) of the env this agent is evaluated in,
            e.g. ``shortest_path_oracle(env)``.
    """

    def __init__(self, oracle: Oracle):
        self.oracle = oracle

    def reset(self) -> None:
        """Nothing to forget: the oracle knows the state."""

    def act(self, observations: Mapping[str, Any]) -> int:
        actions = self.oracle()
        if actions.shape != (1,):
            raise ValueError(f"oracle gave {actions.shape[0]} actions to act(), which serves one environment; "
                             "use act_batch for a vector env")
        return int(actions[0])

    def act_batch(self, observations: Mapping[str, np.ndarray], episode_start: np.ndarray) -> np.ndarray:
        n = len(check_episode_start(episode_start))
        actions = self.oracle()
        if actions.shape != (n,):
            raise ValueError(f"oracle gave actions of shape {actions.shape} for {n} environments; expected ({n},): "
                             "build it from the same vector env")
        return actions
