"""The interface every agent implements (habitat-lab's ``Agent``, plus a batched form for vector envs).

``agents/`` (ORG, VTNet, ACRG: recurrent LSTM policies) implements :class:`Agent`; a simple agent that
acts one environment at a time subclasses :class:`PerEnvAgent` and gets the batched form by looping.
:func:`acrg_bullet.task.evaluate.evaluate` drives either.
"""

from __future__ import annotations

import copy
import operator
from abc import ABC, abstractmethod
from collections.abc import Mapping
from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Agent(Protocol):
    """An object-navigation agent: the contract between the benchmark and the methods of ``agents/``.

    Single environment (one :class:`~acrg_bullet.task.env.ObjectNavEnv`, possibly wrapped):

    * :meth:`reset` is called once at the start of every episode, before its first :meth:`act`; it
      clears the recurrent state (LSTM hidden state, previous action, episode memory).
    * :meth:`act` gets the observations the env returned (its ``Dict`` space: ``target`` an int index
      into ``TARGET_CATEGORIES``, and the chosen of ``rgb`` ``uint8 [S, S, 3]``, ``depth``
      ``float32 [S, S]``, ``detections`` ``float32 [32, 8]``, or what an observation wrapper made of
      them) and returns one action, an int in ``0 .. len(ACTIONS) - 1`` (``ACTIONS`` of
      :mod:`acrg_bullet.config`; ``Done`` ends the episode).

    Vector env (``gymnasium.vector.VectorEnv`` of ``num_envs`` sub-environments), one forward pass
    for all of them:

    * :meth:`act_batch` gets ``observations``, the vector env's batched observation: a dict of the
      same keys whose values stack the sub-environments' along a new first axis (``target``
      ``int64 [num_envs]``, ``rgb`` ``uint8 [num_envs, S, S, 3]``, ...), and ``episode_start``,
      ``bool [num_envs]``, true where that sub-environment's observation is the first of a new episode
      (Gymnasium's autoreset, or an explicit reset). The agent resets the recurrent state of exactly
      those sub-environments, then acts for all. It returns ``int64 [num_envs]``, one action each.
    * The first call after the vector env's reset has ``episode_start`` all true; row ``i`` always
      belongs to sub-environment ``i``, so per-environment state may be kept by row.
    * :meth:`reset` is not called in this mode; ``episode_start`` replaces it.

    An agent never gets the env: privileged information (the shortest-path oracle) is handed to the
    agents that need it when they are built (see :class:`~acrg_bullet.task.references.ShortestPathAgent`).
    Agents whose action depends only on the current episode's observations (a deterministic policy,
    argmax in evaluation) give the same per-episode results in a single env and in a vector env.
    """

    def reset(self) -> None:
        """Start a new episode (single-environment mode)."""
        ...

    def act(self, observations: Mapping[str, Any]) -> int:
        """One action for one environment's observations."""
        ...

    def act_batch(self, observations: Mapping[str, np.ndarray], episode_start: np.ndarray) -> np.ndarray:
        """Actions ``int64 [num_envs]`` for a vector env's batched observations and ``bool [num_envs]`` mask."""
        ...


class PerEnvAgent(ABC):
    """Base class of agents that act one environment at a time; the batched form loops over them.

    Subclasses implement :meth:`reset` and :meth:`act`. :meth:`act_batch` keeps one copy of the agent
    per sub-environment (``copy.deepcopy`` of this one, made when a batch size is first seen), resets
    the copies whose episode starts and asks each for its row's action. Override :meth:`act_batch`
    where one pass can serve all rows, or where copies would be wrong (a shared random stream, an
    open resource).
    """

    _copies: list[PerEnvAgent] | None = None

    @abstractmethod
    def reset(self) -> None:
        """Start a new episode."""

    @abstractmethod
    def act(self, observations: Mapping[str, Any]) -> int:
        """One action for one environment's observations."""

    def act_batch(self, observations: Mapping[str, np.ndarray], episode_start: np.ndarray) -> np.ndarray:
        """Loop :meth:`act` over the rows, one agent copy per row (see :class:`Agent` for the shapes).

        Raises:
            ValueError: ``episode_start`` is not ``bool [num_envs]``, or the first call for a batch
                size does not start every row (a copy would act without having been reset).
        """
        start = check_episode_start(episode_start)
        n = len(start)
        if self._copies is None or len(self._copies) != n:
            check_first_batch(start)
            template = copy.copy(self)
            template._copies = None  # the copies must not copy each other
            self._copies = [copy.deepcopy(template) for _ in range(n)]
        actions = np.empty(n, np.int64)
        for i, agent in enumerate(self._copies):
            if start[i]:
                agent.reset()
            actions[i] = as_action(agent.act(row(observations, i)))
        return actions


def row(observations: Mapping[str, np.ndarray], i: int) -> dict[str, Any]:
    """Sub-environment ``i``'s observations out of a vector env's batched dict."""
    return {k: v[i] for k, v in observations.items()}


def check_episode_start(episode_start: np.ndarray) -> np.ndarray:
    """``episode_start`` as a ``bool [num_envs]`` array, or a ``ValueError`` naming what came."""
    start = np.asarray(episode_start)
    if start.ndim != 1 or start.dtype != np.bool_:
        raise ValueError(f"episode_start of shape {start.shape} and dtype {start.dtype}; expected bool [num_envs]")
    return start


def check_first_batch(start: np.ndarray) -> None:
    """Refuse a first batched call (or one for a new number of environments) that does not start every row:
    an agent would act for a row it was never reset for."""
    if not start.all():
        raise ValueError(f"episode_start {start.tolist()} on the first batched call for {len(start)} environments; "
                         "expected all true (every sub-environment starts an episode after the reset)")


def as_action(action: Any) -> int:
    """An agent's action as an int (accepts numpy and 0-d tensor integers, refuses floats)."""
    try:
        return operator.index(action)
    except TypeError:
        raise TypeError(f"action {action!r} of type {type(action).__name__}; expected an integer") from None


def check_actions(actions: Any, num_envs: int) -> np.ndarray:
    """A batched action as ``int64 [num_envs]``, or a ``ValueError`` naming its shape and dtype."""
    out = np.asarray(actions)
    if out.shape != (num_envs,) or not np.issubdtype(out.dtype, np.integer):
        raise ValueError(f"act_batch returned shape {out.shape}, dtype {out.dtype}; expected int64 [{num_envs}]")
    return out.astype(np.int64, copy=False)
