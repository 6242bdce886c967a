"""A network as an :class:`~acrg_bullet.task.agent.Agent`: recurrent state and previous action kept per environment.

:class:`ModelAgent` wraps any model with ``observations``, ``initial_state`` and ``forward(obs,
prev_action, hidden)`` (``NavigationModel``, ``ReactiveModel``). One forward pass serves all rows of
a vector env; rows whose ``episode_start`` is true get a zero state and no previous action first.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch
from torch import nn

from acrg_bullet.task.agent import check_episode_start, check_first_batch
from agents.methods.base import ActionTokenVisual, NavigationModel, one_hot_actions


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


class EncodeMemo:
    """``Z`` (:meth:`ActionTokenVisual.encode`) of the observations an agent has already encoded, keyed by content.

    Argmax episodes revisit states: episodes of one room and target converge on the same cells, and a
    policy that turns in place or oscillates sees the same views again until the step limit. On 48 mini
    val episodes of ACRG, 93 % of the encoder's rows had been seen before in the same pass (and the
    pass took 2.9x less time, with the same results). An agent gets no state ids, so the key is a digest
    of the observation rows the encoder reads. Rows seen before are taken from the memo and the others
    encoded together. Any change of the encoder's parameters (an optimiser step or a ``load_state_dict``
    bumps their version counters) empties it first, so a model trained between two evaluations is never
    served a stale ``Z``. It is also emptied when it holds ``max_rows`` (ACRG's ``Z`` is 12.5 KB a row).
    """

    def __init__(self, visual: ActionTokenVisual, max_rows: int = 20_000):
        self.visual, self.max_rows = visual, max_rows
        self._z: dict[bytes, torch.Tensor] = {}
        self._weights: tuple = ()
        self.hits = self.misses = 0

    def _check_weights(self) -> None:
        now = tuple((id(p), p._version) for p in self.visual.encoder_parameters())
        if now != self._weights:
            self._z.clear()
            self._weights = now

    @staticmethod
    def _keys(obs: Mapping[str, torch.Tensor]) -> list[bytes]:
        names = sorted(obs)
        n = len(obs[names[0]])
        rows = [np.ascontiguousarray(obs[k].detach().cpu().numpy()).reshape(n, -1) for k in names]
        return [hashlib.blake2b(b"".join(r[i].tobytes() for r in rows), digest_size=16).digest() for i in range(n)]

    def __call__(self, obs: Mapping[str, torch.Tensor]) -> torch.Tensor:
        """[N, ...] observations -> ``Z`` [N, encoding_dim], encoding only the rows not seen before."""
        self._check_weights()
        if len(self._z) >= self.max_rows:
            self._z.clear()
        keys = self._keys(obs)
        first: dict[bytes, int] = {}
        for i, k in enumerate(keys):  # a state twice in one batch is encoded once
            if k not in self._z:
                first.setdefault(k, i)
        if first:
            idx = torch.as_tensor(list(first.values()), device=next(iter(obs.values())).device)
            Z = self.visual.encode({k: v[idx] for k, v in obs.items()})
            for j, k in enumerate(first):
                self._z[k] = Z[j]
        self.misses += len(first)
        self.hits += len(keys) - len(first)
        return torch.stack([self._z[k] for k in keys])


class ModelAgent:
    """Acts with a navigation model: argmax actions (``greedy``) or sampled from a seeded generator.

    Runs under ``torch.no_grad`` with the model in eval mode for the step (its previous mode is
    restored, so a training model can be evaluated in place).

    Args:
        model: the network (``observations``, ``initial_state``, ``forward``).
        greedy: argmax of the logits (evaluation, as in the public code) rather than sampling.
        seed: seed of the sampling generator (unused when ``greedy``).
        device: where the model runs (None: where its first parameter is, else CPU).
        memo: for VTNet's and ACRG's models, reuse the encoder's ``Z`` of states already seen
            (:class:`EncodeMemo`; the same actions, in a third of the time on mini's val episodes).
    """

    def __init__(self, model: nn.Module, *, greedy: bool = True, seed: int = 0,
                 device: torch.device | str | None = None, memo: bool = True):
        if device is None:
            first = next(model.parameters(), None)
            device = first.device if first is not None else torch.device("cpu")
        self.device = torch.device(device)
        self.model = model.to(self.device)
        self.greedy = greedy
        self.generator = torch.Generator().manual_seed(seed)  # on CPU: the same draws on any device
        self.hidden: tuple[torch.Tensor, ...] | None = None
        self.prev_action: torch.Tensor | None = None  # long [N], -1 before an episode's first action
        visual = getattr(model, "visual", None)
        self.memo = EncodeMemo(visual) if memo and isinstance(visual, ActionTokenVisual) and \
            isinstance(model, NavigationModel) else None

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
                prev = one_hot_actions(self.prev_action)
                if self.memo is not None:  # NavigationModel.forward with the memo's Z
                    x = self.model.visual.with_action(self.memo(obs), prev)
                    logits, _, self.hidden = self.model.policy(x, self.hidden)
                else:
                    logits, _, self.hidden = self.model(obs, prev, self.hidden)
        finally:
            self.model.train(was_training)
        if self.greedy:
            action = logits.argmax(-1)
        else:
            probs = torch.softmax(logits.float().cpu(), -1)
            action = torch.multinomial(probs, 1, generator=self.generator)[:, 0].to(self.device)
        self.prev_action = action
        return action.cpu().numpy().astype(np.int64)
