"""``Z`` once per (room, target, state): a frozen visual encoder's outputs, computed on first use and reused.

DAgger with ``--dagger-frozen-encoder`` (VTNet, ACRG) trains only what follows the encoder: the action
embedding, the LSTM, the actor and the critic. The encoder (graphs, transformer, token reduction) then
maps a state to the same ``Z`` in every round, so each one is computed once, in eval mode and without
gradients, and a training pass over the aggregate costs the LSTM's work instead of the transformer's.

Each ``Z`` is computed alone (a batch of one): the encoder's float results depend on the batch they
run in (by up to about 2e-6), so a state encoded with the others that first visited it would differ
after a resume, whose store starts empty. Per state a batch of one costs about 1.7x (ACRG) to 2.3x
(VTNet) a batch of 16 on one core (``bench/speed/dagger_encoder.py``), less than encoding every view of
each visited cell as one batch: on the expert's first DAgger round that was 7.2x the steps taken.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from torch import Tensor

from agents.methods.agent import obs_to_tensors
from agents.methods.base import ActionTokenVisual
from agents.train.rollout import LockstepEnvs


class EncodingCache:
    """Frozen-encoder outputs ``Z`` [encoding_dim] per (room, target index, state), filled lazily.

    Args:
        visual: the method's visual part, with :meth:`~agents.methods.base.ActionTokenVisual.encode`.
        envs: the envs whose stores are read (:meth:`~agents.train.rollout.LockstepEnvs.observe`).
        device: where the encoder runs (``Z`` is kept on the CPU, float32).

    Raises:
        TypeError: ``visual`` has no separate encoder (ORG tiles its action into the map; bc has no encoder).
    """

    def __init__(self, visual: torch.nn.Module, envs: LockstepEnvs, device: torch.device):
        if not isinstance(visual, ActionTokenVisual):
            raise TypeError(f"{type(visual).__name__} has no frozen-encoder split (only VTNet's and ACRG's "
                            "[Z, action token] outputs have one); leave --dagger-frozen-encoder at 0")
        self.visual, self.envs, self.device = visual, envs, device
        self._z: dict[tuple[str, int], dict[int, Tensor]] = {}
        self.computed = 0  # states encoded so far

    @torch.no_grad()
    def _fill(self, room: str, target: int, states: list[int]) -> None:
        known = self._z.setdefault((room, target), {})
        was = self.visual.training
        self.visual.eval()
        try:
            for state in states:
                obs = obs_to_tensors(self.envs.observe(room, target, np.array([state])), self.visual.observations,
                                     self.device)
                known[state] = self.visual.encode(obs)[0].float().cpu()
                self.computed += 1
        finally:
            self.visual.train(was)

    def get(self, room: str, target: int, states: Sequence[int] | np.ndarray) -> Tensor:
        """``Z`` of ``states`` of ``room`` for target index ``target``, in that order: [len(states), encoding_dim]."""
        states = np.asarray(states, np.int64)
        known = self._z.get((room, target), {})
        missing = [s for s in np.unique(states).tolist() if s not in known]
        if missing:
            self._fill(room, target, missing)
            known = self._z[(room, target)]
        return torch.stack([known[s] for s in states.tolist()])

    def get_many(self, keys: Sequence[tuple[str, int, int]]) -> Tensor:
        """``Z`` of (room, target, state) triples, in that order: [len(keys), encoding_dim]."""
        for room, target, state in keys:
            if state not in self._z.get((room, target), {}):
                self._fill(room, target, [state])
        return torch.stack([self._z[(room, target)][state] for room, target, state in keys])
