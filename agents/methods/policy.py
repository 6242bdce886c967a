"""The policy learner that ORG, VTNet and ACRG share (SAVN's public code; ``../shared/SPEC.md`` section 4).

The visual representation of a method is flattened into one vector per step (VTNet and ACRG:
49 visual tokens plus a 64-d previous-action token, 50 x 64 = 3200; ORG: 3136) and goes through
``LSTM(input, 512, num_layers=2)``, an actor ``Linear(512, 6)`` and a critic
``Linear(512, 64) -> Linear(64, 1)``. Parameter counts: 9,743,495 for 3200 inputs, 9,612,423 for
3136 (the paper's complexity table; a test checks both).

Initialisation follows the public code: every ``Linear`` and ``Conv`` gets a uniform
``+- sqrt(6 / (fan_in + fan_out))`` weight and a zero bias (:func:`weights_init`), the actor's
weight is a column-normalised Gaussian of norm 0.01 and the critic's output layer of norm 1
(:func:`norm_col_init`), and the LSTM's biases are zero.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from acrg_bullet.config import ACTIONS

N_ACTIONS = len(ACTIONS)
HIDDEN = 512
LSTM_LAYERS = 2
Hidden = tuple[torch.Tensor, torch.Tensor]  # (h, c), each [LSTM_LAYERS, B, HIDDEN]


def norm_col_init(weight: torch.Tensor, std: float, generator: torch.Generator | None = None) -> torch.Tensor:
    """A Gaussian matrix whose rows (one per output) have norm ``std``: the public code's actor/critic init."""
    x = torch.randn(weight.shape, generator=generator)
    return x * (std / x.pow(2).sum(1, keepdim=True).sqrt())


def weights_init(m: nn.Module) -> None:
    """Uniform ``+- sqrt(6 / (fan_in + fan_out))`` weights, zero biases, for ``Linear`` and ``Conv*d`` (apply())."""
    if isinstance(m, (nn.Linear, nn.Conv1d, nn.Conv2d)):
        shape = m.weight.shape
        receptive = math.prod(shape[2:]) if len(shape) > 2 else 1
        fan_in, fan_out = shape[1] * receptive, shape[0] * receptive
        bound = math.sqrt(6.0 / (fan_in + fan_out))
        with torch.no_grad():
            m.weight.uniform_(-bound, bound)
            if m.bias is not None:
                m.bias.zero_()


class ActorCritic(nn.Module):
    """``LSTM(input_dim, 512, 2)`` -> actor logits [B,6] and critic value [B,1].

    Args:
        input_dim: length of the flattened visual representation per step (3200 or 3136).
    """

    def __init__(self, input_dim: int):
        super().__init__()
        self.input_dim = input_dim
        self.lstm = nn.LSTM(input_dim, HIDDEN, num_layers=LSTM_LAYERS)
        self.actor = nn.Linear(HIDDEN, N_ACTIONS)
        # The public code's critic: Linear(512, 64) then Linear(64, 1), no ReLU between (architecture version 2;
        # version 1 had one). The Identity keeps version 1's parameter names, so its weights load and act alike:
        # acting reads the actor alone.
        self.critic = nn.Sequential(nn.Linear(HIDDEN, 64), nn.Identity(), nn.Linear(64, 1))
        self.reset_parameters()

    def reset_parameters(self) -> None:
        self.apply(weights_init)
        with torch.no_grad():
            self.actor.weight.copy_(norm_col_init(self.actor.weight, 0.01))
            self.actor.bias.zero_()
            for layer in (self.critic[0], self.critic[2]):  # norm_col_init(1.0) on both, as the public code
                layer.weight.copy_(norm_col_init(layer.weight, 1.0))
                layer.bias.zero_()
            for name, p in self.lstm.named_parameters():
                if name.startswith("bias"):
                    p.zero_()

    def initial_state(self, batch: int, device: torch.device | None = None) -> Hidden:
        """Zero (h, c) for ``batch`` episodes."""
        z = torch.zeros(LSTM_LAYERS, batch, HIDDEN, device=device)
        return z, z.clone()

    def forward(self, x: torch.Tensor, hidden: Hidden) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """One step.

        Args:
            x: [B, input_dim] flattened visual representation.
            hidden: (h, c), each [2, B, 512].

        Returns:
            ``(logits [B,6], value [B,1], hidden)``.
        """
        out, hidden = self.lstm(x.unsqueeze(0), hidden)
        h = out[0]
        return self.actor(h), self.critic(h), hidden

    def forward_sequence(self, x: torch.Tensor, hidden: Hidden,
                         starts: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """A rollout of ``T`` steps at once (the learner's batched pass).

        Args:
            x: [T, B, input_dim].
            hidden: (h, c) before the first step.
            starts: bool [T, B], True where an episode starts at that step (its state is zeroed);
                None: no episode starts inside the rollout, and one cuDNN/oneDNN call runs all steps.

        Returns:
            ``(logits [T,B,6], value [T,B,1], hidden after the last step)``.
        """
        if starts is None or not bool(starts[1:].any()):
            if starts is not None:
                keep = (~starts[0]).float()[None, :, None]
                hidden = (hidden[0] * keep, hidden[1] * keep)
            out, hidden = self.lstm(x, hidden)
        else:
            outs = []
            for t in range(x.shape[0]):
                keep = (~starts[t]).float()[None, :, None]
                o, hidden = self.lstm(x[t:t + 1], (hidden[0] * keep, hidden[1] * keep))
                outs.append(o)
            out = torch.cat(outs)
        return self.actor(out), self.critic(out), hidden
