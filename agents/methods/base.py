"""A navigation model: a method's visual representation followed by the shared policy learner.

Every method (ORG, VTNet, ACRG and its variants) is a :class:`Visual` module that maps one step's
observations and previous action to a flat vector; :class:`NavigationModel` puts it in front of
:class:`~agents.methods.policy.ActorCritic`. Observations are the arrays of a feature store as the
env serves them, as float tensors with a leading batch dimension:

* ``target`` long [N] (index into ``TARGET_CATEGORIES``);
* ``resnet`` [N,512,7,7]; ``detr`` [N,100,264] (DETR rows, label 23 = no object); ``detr_depth``
  [N,100,2] (mean SARPN-predicted, ground-truth depth per row); ``org`` [N,22,517] (one ORG row per
  category); ``org_depth`` [N,22,2].

The previous action is one-hot [N,6], all zeros at an episode's first step.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torch import nn

from agents.methods.policy import N_ACTIONS, ActorCritic, Hidden

Observations = Mapping[str, torch.Tensor]


class Visual(nn.Module):
    """A method's visual representation (subclasses set the class attributes and ``forward``).

    Attributes:
        observations: the feature-store arrays it reads (besides ``target``).
        output_dim: the length of its flat output (3200 for VTNet and ACRG, 3136 for ORG).
    """

    observations: tuple[str, ...] = ()
    output_dim: int = 0

    def forward(self, obs: Observations, prev_action: torch.Tensor) -> torch.Tensor:
        """[N, ...] observations and one-hot previous actions [N,6] -> [N, output_dim]."""
        raise NotImplementedError


class ActionTokenVisual(Visual):
    """A visual representation whose output is ``[Z, ReLU(embed_action(prev_action))]`` (VTNet's and ACRG's).

    ``Z`` (:meth:`encode`, ``encoding_dim`` long) depends on the observations alone, so where the encoder is
    frozen, ``Z`` can be computed once per (room, target, state) and reused (DAgger's
    ``--dagger-frozen-encoder``); the action token, ``embed_action``, still learns.
    """

    encoding_dim: int = 0
    embed_action: nn.Linear

    def encode(self, obs: Observations) -> torch.Tensor:
        """[N, ...] observations -> ``Z`` [N, encoding_dim]."""
        raise NotImplementedError

    def with_action(self, Z: torch.Tensor, prev_action: torch.Tensor) -> torch.Tensor:
        """``Z`` [N, encoding_dim] and one-hot ``prev_action`` [N, 6] -> [N, output_dim] (the action token last)."""
        return torch.cat([Z, torch.relu(self.embed_action(prev_action))], dim=1)

    def encoder_parameters(self) -> list[nn.Parameter]:
        """The parameters :meth:`encode` uses: all but the action embedding's."""
        action = {id(p) for p in self.embed_action.parameters()}
        return [p for p in self.parameters() if id(p) not in action]

    def forward(self, obs: Observations, prev_action: torch.Tensor) -> torch.Tensor:
        return self.with_action(self.encode(obs), prev_action)


class NavigationModel(nn.Module):
    """``visual`` then ``ActorCritic(visual.output_dim)``.

    Args:
        visual: the method's :class:`Visual`.
    """

    def __init__(self, visual: Visual):
        super().__init__()
        self.visual = visual
        self.policy = ActorCritic(visual.output_dim)

    @property
    def observations(self) -> tuple[str, ...]:
        return self.visual.observations

    def initial_state(self, batch: int, device: torch.device | None = None) -> Hidden:
        return self.policy.initial_state(batch, device)

    def forward(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden
                ) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """One step of B episodes: ``obs`` [B,...], one-hot ``prev_action`` [B,6] -> (logits, value, hidden)."""
        return self.policy(self.visual(obs, prev_action), hidden)

    def forward_sequence(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden,
                         starts: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """A rollout: ``obs`` [T,B,...], ``prev_action`` [T,B,6], ``starts`` bool [T,B] -> logits, value [T,B,...].

        The visual part runs once over all T x B steps (one batched pass), the LSTM over time.
        """
        t, b = prev_action.shape[:2]
        flat = {k: v.reshape(t * b, *v.shape[2:]) for k, v in obs.items()}
        x = self.visual(flat, prev_action.reshape(t * b, N_ACTIONS)).reshape(t, b, -1)
        return self.policy.forward_sequence(x, hidden, starts)


def one_hot_actions(actions: torch.Tensor) -> torch.Tensor:
    """Long actions [...] (-1 = none yet) -> float one-hot [..., 6] (zeros for -1)."""
    out = torch.zeros(*actions.shape, N_ACTIONS, device=actions.device)
    valid = actions >= 0
    out[valid] = torch.nn.functional.one_hot(actions[valid], N_ACTIONS).float()
    return out
