"""The ``bc`` baseline's network (not in the paper): a memoryless MLP over a summary of the stored features.

Per step: the ResNet map average-pooled (512), the target's best DETR row summarised as
``[present, score, box / 300]`` (6) and the target one-hot (22) -> MLP -> action logits and a
value. No LSTM and no previous action: the policy is purely reactive, which is what a
behaviour-cloned shortest-path expert (whose action depends on the state only) can be learned by.
The paper's methods must beat it (issue 10).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from acrg_bullet.config import TARGET_CATEGORIES
from agents.methods.base import Observations, Visual
from agents.methods.policy import N_ACTIONS, Hidden, norm_col_init, weights_init
from agents.perception.detect import BOX_FRAME, DETR_BOX, DETR_LABEL, DETR_SCORE


def target_summary(rows: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """The target's top-scoring DETR row as ``[present, score, x1, y1, x2, y2]`` (box / 300), zeros if absent.

    Args:
        rows: [N, 100, 264] DETR rows.
        target: long [N], index into ``TARGET_CATEGORIES`` (label = index + 1).

    Returns:
        [N, 6].
    """
    match = rows[..., DETR_LABEL].round() == (target.long() + 1)[:, None]  # [N, R]
    scores = rows[..., DETR_SCORE].masked_fill(~match, float("-inf"))
    best = scores.argmax(1)
    row = rows[torch.arange(len(rows), device=rows.device), best]  # [N, 264]
    present = match.any(1, keepdim=True).to(rows.dtype)
    return present * torch.cat([torch.ones_like(present), row[:, DETR_SCORE:DETR_SCORE + 1],
                                row[:, DETR_BOX] / BOX_FRAME], dim=1)


class ReactiveVisual(Visual):
    """``[mean-pooled resnet 512, target summary 6, target one-hot 22]`` = 540 per step (no parameters)."""

    observations = ("resnet", "detr")
    output_dim = 512 + 6 + len(TARGET_CATEGORIES)

    def forward(self, obs: Observations, prev_action: torch.Tensor) -> torch.Tensor:
        """``resnet`` [N,512,7,7], ``detr`` [N,100,264], ``target`` [N]; ``prev_action`` unused -> [N, 540]."""
        target = obs["target"].long()
        return torch.cat([obs["resnet"].mean((2, 3)), target_summary(obs["detr"], target),
                          F.one_hot(target, len(TARGET_CATEGORIES)).to(obs["resnet"].dtype)], dim=1)


class ReactivePolicy(nn.Module):
    """MLP ``input -> hidden -> hidden`` (ReLU), an actor ``-> 6`` and a critic ``-> 1``.

    Args:
        input_dim: length of the step's feature vector (540).
        hidden: width of the two hidden layers.
    """

    def __init__(self, input_dim: int, hidden: int = 256):
        super().__init__()
        self.trunk = nn.Sequential(nn.Linear(input_dim, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU())
        self.actor = nn.Linear(hidden, N_ACTIONS)
        self.critic = nn.Linear(hidden, 1)
        self.apply(weights_init)
        with torch.no_grad():  # as ActorCritic: near-uniform first actions, unit-scale values
            self.actor.weight.copy_(norm_col_init(self.actor.weight, 0.01))
            self.critic.weight.copy_(norm_col_init(self.critic.weight, 1.0))

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """[..., input_dim] -> (logits [..., 6], value [..., 1])."""
        h = self.trunk(x)
        return self.actor(h), self.critic(h)


class ReactiveModel(nn.Module):
    """The ``bc`` network with the interface of :class:`~agents.methods.base.NavigationModel` (hidden passed through).

    ``initial_state`` returns a dummy ``(h, c)`` of shape [1, B, 1] each, so that a trainer that
    stores, masks and indexes recurrent states by batch row handles this model unchanged.

    Args:
        hidden: width of the MLP's hidden layers.
    """

    def __init__(self, hidden: int = 256):
        super().__init__()
        self.visual = ReactiveVisual()
        self.policy = ReactivePolicy(self.visual.output_dim, hidden)

    @property
    def observations(self) -> tuple[str, ...]:
        return self.visual.observations

    def initial_state(self, batch: int, device: torch.device | None = None) -> Hidden:
        z = torch.zeros(1, batch, 1, device=device)
        return z, z.clone()

    def forward(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden
                ) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """One step: ``obs`` [B,...], ``prev_action`` [B,6] (unused) -> (logits [B,6], value [B,1], hidden)."""
        logits, value = self.policy(self.visual(obs, prev_action))
        return logits, value, hidden

    def forward_sequence(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden,
                         starts: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """``obs`` [T,B,...], ``prev_action`` [T,B,6] -> logits [T,B,6], value [T,B,1], ``hidden``.

        ``hidden`` is zeroed in the columns where an episode starts (``starts`` bool [T,B]), as the
        LSTM's would be, and is otherwise returned unchanged.
        """
        t, b = prev_action.shape[:2]
        if starts is not None:
            keep = (~starts.any(0)).to(hidden[0].dtype)[None, :, None]
            hidden = (hidden[0] * keep, hidden[1] * keep)
        flat = {k: v.reshape(t * b, *v.shape[2:]) for k, v in obs.items()}
        logits, value = self.policy(self.visual(flat, prev_action.reshape(t * b, -1)))
        return logits.reshape(t, b, -1), value.reshape(t, b, 1), hidden
