"""A network as an :class:`~acrg_bullet.task.agent.Agent`: recurrent state and previous action kept per environment.

:class:`ModelAgent` wraps any model with ``observations``, ``initial_state`` and ``forward(obs,
prev_action, hidden)`` (``NavigationModel``, ``ReactiveModel``). One forward pass serves all rows of
a vector env; rows whose ``episode_start`` is true get a zero state and no previous action first.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch
from torch import nn

from acrg_bullet.task.agent import check_episode_start, check_first_batch
from agents.methods.base import one_hot_actions


def obs_to_tensors(obs: Mapping[str, Any], names: Sequence[str], device: torch.device | str | None = None
                   ) -> dict[str, torch.Tensor]:
    """Batched numpy observations -> tensors: ``target`` long [N], every array in ``names`` float32 [N, ...].

    Args:
        obs: the vector env's observation dict (leading axis = environment); extra keys are ignored.
        names: the arrays the model reads (``model.observations``).
        device: where the tensors go.

    Raises:
        KeyError: an array the model reads is missing (the env was made without it).
    """
    missing = [k for k in ("target", *names) if k not in obs]
    if missing:
        raise KeyError(f"observations lack {missing} (have {sorted(obs)}); make the env with "
                       f"observations={tuple(names)} from a feature store that holds them")
    out = {"target": torch.as_tensor(np.asarray(obs["target"]), dtype=torch.long, device=device)}
    for k in names:
        out[k] = torch.as_tensor(np.asarray(obs[k]), device=device).float()  # stores keep float16
    return out


class ModelAgent:
    """Acts with a navigation model: argmax actions (``greedy``) or sampled from a seeded generator.

    Runs under ``torch.no_grad`` with the model in eval mode for the step (its previous mode is
    restored, so a training model can be evaluated in place).

    Args:
        model: the network (``observations``, ``initial_state``, ``forward``).
        greedy: argmax of the logits (evaluation, as in the public code) rather than sampling.
        seed: seed of the sampling generator (unused when ``greedy``).
        device: where the model runs (None: where its first parameter is, else CPU).
    """

    def __init__(self, model: nn.Module, *, greedy: bool = True, seed: int = 0,
                 device: torch.device | str | None = None):
        if device is None:
            first = next(model.parameters(), None)
            device = first.device if first is not None else torch.device("cpu")
        self.device = torch.device(device)
        self.model = model.to(self.device)
        self.greedy = greedy
        self.generator = torch.Generator().manual_seed(seed)  # on CPU: the same draws on any device
        self.hidden: tuple[torch.Tensor, ...] | None = None
        self.prev_action: torch.Tensor | None = None  # long [N], -1 before an episode's first action

    def reset(self) -> None:
        """Start a new episode in single-environment mode."""
        self.hidden = self.model.initial_state(1, self.device)
        self.prev_action = torch.full((1,), -1, dtype=torch.long, device=self.device)

    def act(self, observations: Mapping[str, Any]) -> int:
        """One action for one environment's observations (after :meth:`reset`)."""
        if self.prev_action is None or len(self.prev_action) != 1:
            raise RuntimeError("ModelAgent.act before reset() (or after act_batch); call reset() at each episode start")
        batched = {k: np.asarray(v)[None] for k, v in observations.items()}
        return int(self._step(batched)[0])

    def act_batch(self, observations: Mapping[str, np.ndarray], episode_start: np.ndarray) -> np.ndarray:
        """Actions ``int64 [num_envs]``; rows with ``episode_start`` true start from a zero state.

        Raises:
            ValueError: ``episode_start`` is not ``bool [num_envs]``, or the first call for a batch
                size does not start every row.
        """
        start = check_episode_start(episode_start)
        n = len(start)
        if self.prev_action is None or len(self.prev_action) != n:
            check_first_batch(start)
            self.hidden = self.model.initial_state(n, self.device)
            self.prev_action = torch.full((n,), -1, dtype=torch.long, device=self.device)
        elif start.any():
            rows = torch.as_tensor(start, device=self.device)
            keep = (~rows).to(self.hidden[0].dtype)[None, :, None]
            self.hidden = tuple(h * keep for h in self.hidden)
            self.prev_action = self.prev_action.masked_fill(rows, -1)
        return self._step(observations)

    def _step(self, observations: Mapping[str, Any]) -> np.ndarray:
        obs = obs_to_tensors(observations, self.model.observations, self.device)
        was_training = self.model.training
        self.model.eval()
        try:
            with torch.no_grad():
                logits, _, self.hidden = self.model(obs, one_hot_actions(self.prev_action), self.hidden)
        finally:
            self.model.train(was_training)
        if self.greedy:
            action = logits.argmax(-1)
        else:
            probs = torch.softmax(logits.float().cpu(), -1)
            action = torch.multinomial(probs, 1, generator=self.generator)[:, 0].to(self.device)
        self.prev_action = action
        return action.cpu().numpy().astype(np.int64)
