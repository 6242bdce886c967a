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

from collections import OrderedDict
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
        device: where the encoder runs (``Z`` is kept on the CPU).
        max_entries: keep at most this many ``Z`` (0: all), dropping the least recently used: a bounded
            memory for A3C, whose episodes visit far more states than a DAgger aggregate. A dropped ``Z`` is
            computed again when asked for, to the same value (each is computed alone).
        dtype: how ``Z`` is kept (float32; float16 halves the memory, a rounding of about 1e-3 relative).

    Raises:
        TypeError: ``visual`` has no separate encoder (ORG tiles its action into the map; bc has no encoder).
    """

    def __init__(self, visual: torch.nn.Module, envs: LockstepEnvs, device: torch.device, max_entries: int = 0,
                 dtype: torch.dtype = torch.float32):
        if not isinstance(visual, ActionTokenVisual):
            raise TypeError(f"{type(visual).__name__} has no frozen-encoder split (only VTNet's and ACRG's "
                            "[Z, action token] outputs have one); leave --dagger-frozen-encoder and "
                            "--a3c-frozen-encoder at 0")
        if max_entries < 0:
            raise ValueError(f"max_entries {max_entries}; expected 0 (unbounded) or more")
        self.visual, self.envs, self.device = visual, envs, device
        self.max_entries, self.dtype = max_entries, dtype
        self._z: OrderedDict[tuple[str, int, int], Tensor] = OrderedDict()
        self.computed = 0  # states encoded so far (again after a drop)

    def __len__(self) -> int:
        return len(self._z)

    @torch.no_grad()
    def _encode(self, room: str, target: int, state: int) -> Tensor:
        was = self.visual.training
        self.visual.eval()
        try:
            obs = obs_to_tensors(self.envs.observe(room, target, np.array([state])), self.visual.observations,
                                 self.device)
            z = self.visual.encode(obs)[0].float().cpu().to(self.dtype)
        finally:
            self.visual.train(was)
        self.computed += 1
        return z

    def _one(self, key: tuple[str, int, int]) -> Tensor:
        z = self._z.get(key)
        if z is None:
            z = self._z[key] = self._encode(*key)
            if self.max_entries and len(self._z) > self.max_entries:
                self._z.popitem(last=False)
        elif self.max_entries:
            self._z.move_to_end(key)
        return z

    def get(self, room: str, target: int, states: Sequence[int] | np.ndarray) -> Tensor:
        """``Z`` of ``states`` of ``room`` for target index ``target``, in that order: [len(states), encoding_dim]
        (float32)."""
        return self.get_many([(room, target, s) for s in np.asarray(states, np.int64).tolist()])

    def get_many(self, keys: Sequence[tuple[str, int, int]]) -> Tensor:
        """``Z`` of (room, target, state) triples, in that order: [len(keys), encoding_dim] (float32)."""
        return torch.stack([self._one((room, int(target), int(state))) for room, target, state in keys]).float()
