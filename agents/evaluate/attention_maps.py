"""Where the agent looks: the transformer's attention over the 7 x 7 image regions, drawn on the frame.

The paper's figures 10 and 11 show, for ACRG and VTNet, which image regions the visual
representation draws on at steps of an episode. Both methods' transformers decode the 49
position-encoded region queries (``G_p``; VTNet's global descriptor) against the node tokens
(``F``; VTNet's local descriptors), so the last decoder layer's cross-attention,
``softmax(Q K^T / sqrt(d))`` averaged over heads, is a ``[49, N]`` matrix per step. Its column of
the target's node says how strongly each region attends to the target; that column, as a 7 x 7
map, is what :func:`attention_figure` overlays (the mean over the detected nodes' columns where
the target is not detected).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import torch
from torch import nn

from acrg_bullet.config import ROOM_TYPES, TARGET_CATEGORIES, parse_room_name
from acrg_bullet.task.metrics import EpisodeResult
from agents.evaluate.figures import save_figure
from agents.methods.acrg import top_per_label
from agents.methods.agent import obs_to_tensors
from agents.methods.base import one_hot_actions
from agents.methods.vtnet import VTNetVisual, all_rows
from agents.methods.vtnet import top_per_label as vtnet_top_per_label
from agents.perception.detect import BOX_FRAME, DETR_BOX, DETR_LABEL, DETR_SCORE, N_CATEGORIES

Tensor = torch.Tensor


def cross_attention_module(model: nn.Module) -> nn.MultiheadAttention:
    """The last decoder layer's cross-attention of an ACRG or VTNet model (its ``visual.transformer``).

    Raises:
        ValueError: the model has no encoder-decoder transformer (ORG, bc, an ACRG attention variant).
    """
    transformer = getattr(getattr(model, "visual", None), "transformer", None)
    decoder = getattr(transformer, "decoder", None)
    if not decoder:
        raise ValueError(f"{type(getattr(model, 'visual', model)).__name__} has no transformer decoder; "
                         "attention maps are drawn for acrg and vtnet (transformer variants) only")
    return decoder[-1].multihead_attn


@torch.no_grad()
def region_attention(model: nn.Module, obs: Mapping[str, Tensor], prev_action: Tensor) -> Tensor:
    """The last decoder layer's cross-attention weights, head mean: ``[B, 49 regions, N nodes]``.

    The visual part runs once as in acting (eval mode); a hook recomputes the cross-attention with
    its weights on the same inputs.
    """
    attn = cross_attention_module(model)
    captured: list[Tensor] = []
    inside = False

    def hook(module: nn.MultiheadAttention, args: tuple, kwargs: dict) -> None:
        nonlocal inside
        if inside:  # the recomputation below calls the module again
            return
        inside = True
        try:
            captured.append(module(*args[:3], need_weights=True, average_attn_weights=True)[1])
        finally:
            inside = False

    handle = attn.register_forward_pre_hook(hook, with_kwargs=True)
    was = model.training
    model.eval()
    try:
        with all_rows(model.visual):  # one column per row, as target_nodes indexes them
            model.visual(obs, prev_action)
    finally:
        handle.remove()
        model.train(was)
    return captured[0]


def target_nodes(model: nn.Module, detr: Tensor, target: Tensor) -> Tensor:
    """Index of the target's node in ``F`` per step (-1: the target is not detected), ``[B]``.

    VTNet (always) and ACRG's ``release`` variant keep the best row per label in label order
    (:func:`~agents.methods.acrg.top_per_label`); otherwise the node order is the store's row order.
    """
    visual, rows = model.visual, detr.float()
    if isinstance(visual, VTNetVisual):
        rows = vtnet_top_per_label(rows)
    elif getattr(visual, "top_per_label", False):
        rows = top_per_label(rows, torch.zeros(*rows.shape[:2], 2))[0]
    hit = rows[..., DETR_LABEL].round().long() == target.long()[:, None] + 1
    best = rows[..., DETR_SCORE].masked_fill(~hit, -1.0).argmax(1)  # the most confident such row
    return torch.where(hit.any(1), best, torch.full_like(best, -1))


def region_maps(weights: Tensor, nodes: Tensor, detr: Tensor) -> Tensor:
    """``[B, 7, 7]`` maps scaled to [0, 1] per step: the target node's column of ``weights``, else the detected
    nodes' mean."""
    b, hw, n = weights.shape
    label = detr[..., DETR_LABEL].round().long()
    real = ((label >= 1) & (label <= N_CATEGORIES)).float()
    mean = (weights * real[:, None, :n]).sum(-1) / real.sum(-1).clamp(min=1)[:, None]
    col = weights.gather(2, nodes.clamp(min=0)[:, None, None].expand(b, hw, 1))[..., 0]
    out = torch.where((nodes >= 0)[:, None], col, mean)
    side = int(round(hw ** 0.5))
    lo, hi = out.amin(1, keepdim=True), out.amax(1, keepdim=True)
    out = (out - lo) / (hi - lo).clamp(min=1e-12)  # per-step contrast: the weights of 49 regions are close
    return out.reshape(b, side, side)


def _steps(record: EpisodeResult, count: int) -> list[int]:
    """``count`` step numbers spread over the episode (its start and its last state included)."""
    n = len(record.trajectory)
    return sorted(set(np.linspace(0, n - 1, min(count, n)).round().astype(int).tolist()))


def pick_attention_episodes(records: Sequence[EpisodeResult], per_type: int = 1) -> list[EpisodeResult]:
    """Successful episodes of each room type first (in file order), then others: ``per_type`` each."""
    out = []
    for kind in ROOM_TYPES:
        of_type = [r for r in records if parse_room_name(r.room)[0] == kind and r.trajectory]
        out += ([r for r in of_type if r.success] + [r for r in of_type if not r.success])[:per_type]
    return out


def attention_figure(model: nn.Module, records: Sequence[EpisodeResult], envs, path: Path | str, *,
                     steps: int = 4, title: str = "") -> Path:
    """Overlay the region attention on the frames of ``steps`` states of each record (rows: episodes).

    Args:
        model: an ACRG or VTNet network (eval mode is set here).
        records: evaluation records with trajectories (their states and actions are replayed).
        envs: :class:`~agents.train.rollout.LockstepEnvs` of the records' split (store and caches).
        path: PNG to write.
        steps: frames per episode, spread from the start to the last state.
        title: the figure's title.
    """
    import cv2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not records:
        raise ValueError("no episodes with trajectories to draw")
    fig, axes = plt.subplots(len(records), steps, figsize=(2.6 * steps, 2.8 * len(records)), squeeze=False)
    for row, rec in zip(axes, records):
        room = envs.base.rooms[rec.room]
        picks = _steps(rec, steps)
        states = np.array([room.cache.graph.index(rec.trajectory[t]) for t in picks])
        target = TARGET_CATEGORIES.index(rec.target)
        obs = obs_to_tensors(envs.observe(rec.room, target, states), model.observations, torch.device("cpu"))
        prev = one_hot_actions(torch.tensor([rec.actions[t - 1] if t > 0 else -1 for t in picks]))
        weights = region_attention(model, obs, prev)
        nodes = target_nodes(model, obs["detr"], obs["target"])
        maps = region_maps(weights, nodes, obs["detr"].float()).numpy()
        for i, (ax, t) in enumerate(zip(row, picks)):
            frame = room.cache.rgb(int(states[i]))
            h, w = frame.shape[:2]
            heat = cv2.resize(maps[i].astype(np.float32), (w, h), interpolation=cv2.INTER_CUBIC).clip(0, 1)
            ax.imshow(frame)
            ax.imshow(heat, cmap="jet", alpha=0.4, vmin=0, vmax=1)
            _box(ax, obs["detr"][i].float(), target, w / BOX_FRAME)
            ax.set_title(f"step {t}" + ("" if nodes[i] >= 0 else " (target not detected)"), fontsize=7)
            ax.axis("off")
        for ax in row[len(picks):]:
            ax.axis("off")
        row[0].text(-0.05, 0.5, f"{rec.room}\nfind {rec.target}\n{'success' if rec.success else 'failure'}",
                    transform=row[0].transAxes, ha="right", va="center", fontsize=7)
    return save_figure(fig, path, title, fontsize=9)


def _box(ax, rows: Tensor, target: int, scale: float) -> None:
    """The target's most confident detection box (white) on ``ax``, if it is detected."""
    from matplotlib.patches import Rectangle

    hit = rows[:, DETR_LABEL].round().long() == target + 1
    if not hit.any():
        return
    best = int(rows[:, DETR_SCORE].masked_fill(~hit, -1.0).argmax())
    x1, y1, x2, y2 = (rows[best, DETR_BOX] * scale).tolist()
    ax.add_patch(Rectangle((x1, y1), x2 - x1, y2 - y1, fill=False, edgecolor="white", lw=1.2))
