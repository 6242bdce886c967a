"""The ``bc-rnn`` floor (not in the paper): a small recurrent policy over detection boxes, cloned by DAgger.

Why: a memoryless policy (``bc``) cannot remember where it has looked, and the paper's methods read
appearance and maps it does not need. A GRU over the boxes alone measures what the task allows from
detections: issue 40 measured about 0.49 test SR on mini with the env's ground-truth rows.

Per step the rows become a category-indexed table (no row order to learn): for each of the 22
categories its best row as ``[score, x1, y1, x2, y2, area]`` (box in [0, 1] of the frame, zeros
where the category is absent), the target's own entry copied out in front, the target one-hot and
the previous action: ``6 + 22 * 6 + 22 + 6 = 166`` numbers -> MLP (2 x 256, ReLU) -> ``GRU(256)`` ->
actor ``Linear(256, 6)`` and critic ``Linear(256, 1)``.

Two variants read two kinds of rows:

* ``bc-rnn`` (the floor in every table): the stored DETR-format rows the paper methods read
  (``detr``: label, score, box in pixels of the 300 px frame); the best row of a category is its
  most confident, and ``area`` is the box's fraction of the frame;
* ``gt-rows`` (a calibration row): the env's built-in ``detections`` (every target-category instance
  with at least one pixel, largest first, area the visible-pixel fraction); score 1;
* ``gt-rows-visible`` (a diagnosis): ``gt-rows`` less the instances under the task's visibility threshold,
  which the stored rows leave out too, so that it differs from the floor's input in the area alone (the
  visible-pixel fraction against the box's).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.sim.visibility import MIN_VISIBLE_PIXELS_300, REFERENCE_SIZE
from agents.methods.base import Observations
from agents.methods.policy import N_ACTIONS, Hidden, norm_col_init, weights_init
from agents.perception.detect import BOX_FRAME, DETR_BOX, DETR_LABEL, DETR_SCORE

K = len(TARGET_CATEGORIES)
ENTRY = 6  # [score, x1, y1, x2, y2, area]
INPUT_DIM = ENTRY + K * ENTRY + K + N_ACTIONS  # 166
VARIANTS = {"bc-rnn": "detr", "gt-rows": "detections", "gt-rows-visible": "detections-visible"}  # -> its rows
# the task's threshold as a fraction of the frame (50 px of 300 x 300: at mini's 128 px, 10 px, its min_pixels)
VISIBLE_FRACTION = MIN_VISIBLE_PIXELS_300 / REFERENCE_SIZE**2


def category_table(labels: torch.Tensor, scores: torch.Tensor, boxes: torch.Tensor, areas: torch.Tensor
                   ) -> torch.Tensor:
    """Each category's best row (highest score, the first on ties) as ``[score, box 4, area]``.

    Args:
        labels: long [N, R], 1..22 (anything else is not a detection).
        scores, areas: [N, R]; boxes: [N, R, 4] xyxy in [0, 1].

    Returns:
        [N, 22, 6], zeros for absent categories.
    """
    member = labels[..., None] == torch.arange(1, K + 1, device=labels.device)  # [N, R, 22]
    ranked = scores[..., None].expand_as(member).masked_fill(~member, float("-inf"))
    best = ranked.argmax(1)  # [N, 22]
    rows = torch.cat([scores[..., None], boxes, areas[..., None]], -1)  # [N, R, 6]
    picked = rows.gather(1, best[..., None].expand(-1, -1, ENTRY))
    return picked * member.any(1)[..., None].to(rows.dtype)


def detr_table(detr: torch.Tensor) -> torch.Tensor:
    """Stored DETR rows [N, 100, 264] -> the category table [N, 22, 6] (area: the box's frame fraction)."""
    boxes = detr[..., DETR_BOX] / BOX_FRAME
    areas = (boxes[..., 2] - boxes[..., 0]).clamp(min=0) * (boxes[..., 3] - boxes[..., 1]).clamp(min=0)
    return category_table(detr[..., DETR_LABEL].round().long(), detr[..., DETR_SCORE], boxes, areas)


def ground_truth_table(detections: torch.Tensor, min_area: float = 0.0) -> torch.Tensor:
    """The env's ``detections`` [N, 32, 8] -> the category table [N, 22, 6] (score 1; ties: the largest,
    which the env lists first); rows whose visible-pixel fraction is under ``min_area`` are left out."""
    labels = detections[..., 0].round().long() * (detections[..., 5] >= min_area)
    return category_table(labels, (labels > 0).to(detections.dtype), detections[..., 1:5], detections[..., 5])


class RowsVisual(nn.Module):
    """``[target entry 6, table 22 x 6, target one-hot 22, previous action 6]`` = 166 per step (no parameters)."""

    output_dim = INPUT_DIM

    def __init__(self, rows: str = "detr"):
        super().__init__()
        if rows not in ("detr", "detections", "detections-visible"):
            raise ValueError(f"rows {rows!r}; expected detr (stored rows), detections (the env's) or "
                             "detections-visible (the env's over the visibility threshold)")
        self.rows = rows
        self.observations = ("detr",) if rows == "detr" else ("detections",)

    def forward(self, obs: Observations, prev_action: torch.Tensor) -> torch.Tensor:
        if self.rows == "detr":
            table = detr_table(obs["detr"])
        else:
            table = ground_truth_table(obs["detections"], VISIBLE_FRACTION if self.rows == "detections-visible" else 0)
        target = obs["target"].long()
        own = table[torch.arange(len(target), device=target.device), target]
        return torch.cat([own, table.flatten(1), F.one_hot(target, K).to(table.dtype), prev_action.to(table.dtype)], 1)


class RecurrentModel(nn.Module):
    """The ``bc-rnn`` network, with the interface of :class:`~agents.methods.base.NavigationModel`.

    Its recurrent state is ``(h [1, B, hidden], dummy [1, B, 1])``, so that trainers that store, mask and
    index an LSTM's ``(h, c)`` by batch row handle it unchanged.

    Args:
        rows: ``detr`` (stored rows), ``detections`` (the env's ground-truth rows) or ``detections-visible``
            (those over the task's visibility threshold).
        hidden: the MLP's and the GRU's width.
    """

    def __init__(self, rows: str = "detr", hidden: int = 256):
        super().__init__()
        self.visual = RowsVisual(rows)
        self.hidden = hidden
        self.mlp = nn.Sequential(nn.Linear(INPUT_DIM, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU())
        self.gru = nn.GRU(hidden, hidden)
        self.actor = nn.Linear(hidden, N_ACTIONS)
        self.critic = nn.Linear(hidden, 1)
        self.apply(weights_init)
        with torch.no_grad():  # as ActorCritic: near-uniform first actions, unit-scale values, zero GRU biases
            self.actor.weight.copy_(norm_col_init(self.actor.weight, 0.01))
            self.critic.weight.copy_(norm_col_init(self.critic.weight, 1.0))
            for name, p in self.gru.named_parameters():
                if name.startswith("bias"):
                    p.zero_()

    @property
    def observations(self) -> tuple[str, ...]:
        return self.visual.observations

    def initial_state(self, batch: int, device: torch.device | None = None) -> Hidden:
        return torch.zeros(1, batch, self.hidden, device=device), torch.zeros(1, batch, 1, device=device)

    def forward(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden
                ) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """One step of B episodes -> (logits [B,6], value [B,1], hidden)."""
        out, h = self.gru(self.mlp(self.visual(obs, prev_action))[None], hidden[0])
        return self.actor(out[0]), self.critic(out[0]), (h, hidden[1])

    def forward_sequence(self, obs: Observations, prev_action: torch.Tensor, hidden: Hidden,
                         starts: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, Hidden]:
        """``obs`` [T,B,...], ``prev_action`` [T,B,6], ``starts`` bool [T,B] -> logits, value [T,B,...], hidden.

        The MLP runs once over all T x B steps; the GRU in one call where no episode starts inside
        the rollout, else step by step with the state zeroed where one starts.
        """
        t, b = prev_action.shape[:2]
        flat = {k: v.reshape(t * b, *v.shape[2:]) for k, v in obs.items()}
        x = self.mlp(self.visual(flat, prev_action.reshape(t * b, N_ACTIONS))).reshape(t, b, -1)
        h = hidden[0]
        if starts is None or not bool(starts[1:].any()):
            if starts is not None:
                h = h * (~starts[0]).to(h.dtype)[None, :, None]
            out, h = self.gru(x, h)
        else:
            outs = []
            for i in range(t):
                o, h = self.gru(x[i:i + 1], h * (~starts[i]).to(h.dtype)[None, :, None])
                outs.append(o)
            out = torch.cat(outs)
        return self.actor(out), self.critic(out), (h, hidden[1])
