"""Imitation before (or instead of) A3C: attention pretraining on expert first actions, and DAgger.

* :func:`pretrain_attention`, the paper's section III-E "Pretraining Networks" and VTNet's recipe
  (SPEC 5): every (state, target) of the train rooms is labelled with the first action of a
  shortest path (the cache's path table: Dijkstra / BFS on the state graph). The method's visual
  part runs as in RL (its own ``forward`` on the same stored features, the same detection
  preprocessing: the public code's pretraining differs there) with no previous action, and a linear
  head (the release's ``pretrain_fc``, here over the whole visual output) predicts the action.
  ACRG "skips the graph module" (the paper): its transformer gets the detection features ``f`` as
  ``F``, through the node projection that adds box, label and target indicator (``skip_graph``).
  With ``imitation_graph_epochs`` the last epochs run the graph as well, so that Eqs. (1)-(4) have
  learned something before a frozen-encoder DAgger stores ``Z`` (they would otherwise stay at their
  random initialisation: nothing else trains them there).
  Cross-entropy on the logits (the public code applies a second softmax
  first), AdamW (lr 1e-4, weight decay 1e-4), StepLR x0.1 every 10 epochs, batch 128, gradient norm
  clip 0.1. The head is dropped afterwards; the parameters it trained (:func:`trained_names`) take
  the smaller RL learning rate.
* :func:`dagger`: behaviour cloning of the whole agent with DAgger relabelling (Ross et al. 2011):
  round ``r`` rolls out the learner, following the expert with probability ``beta^r`` (round 0: the
  expert alone), labels every visited state with the expert's action, aggregates, and trains
  cross-entropy over the aggregate's episodes with the same batched sequence pass as A3C. It trains
  the ``bc`` baseline, and optionally warm-starts any method (``--imitation dagger``).

Both resume from a per-epoch / per-round ``state`` dict (optimiser, scheduler, head, data).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from tqdm import tqdm

from acrg_bullet.config import ACTIONS, TARGET_CATEGORIES
from agents.config import TrainArgs
from agents.methods.agent import obs_to_tensors
from agents.methods.policy import N_ACTIONS
from agents.runtime.nan_guard import check_finite
from agents.train.encodings import EncodingCache
from agents.train.rollout import (
    LockstepEnvs,
    collect,
    frozen,
    previous_actions,
    rollout_seed,
    sequence_forward,
    valid_observations,
)

Tensor = torch.Tensor
OnEpoch = Callable[[int, dict[str, float], dict[str, Any]], None]
IMITATION_STREAM, DAGGER_STREAM = 10, 11  # rollout_seed streams


class ImitationSamples:
    """Every (room, state, target) of the envs' rooms whose target is reachable, with its expert first action.

    Args:
        envs: lockstep envs of the split (their rooms, caches and feature stores are read).
    """

    def __init__(self, envs: LockstepEnvs):
        self.envs = envs
        rooms, states, targets, labels = [], [], [], []
        self.room_names = list(envs.base.rooms)
        for r, (name, room) in enumerate(envs.base.rooms.items()):
            acts = np.asarray(room.cache.actions)
            for j, cat in enumerate(room.cache.categories):
                ok = np.flatnonzero(acts[:, j] >= 0)
                rooms.append(np.full(len(ok), r))
                states.append(ok)
                targets.append(np.full(len(ok), TARGET_CATEGORIES.index(cat)))
                labels.append(acts[ok, j].astype(np.int64))
        self.room = np.concatenate(rooms)
        self.state = np.concatenate(states)
        self.target = np.concatenate(targets)
        self.label = np.concatenate(labels)

    def __len__(self) -> int:
        return len(self.label)

    def batch(self, idx: np.ndarray) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """Observations (the store arrays and ``target``) and labels of samples ``idx``, in that order."""
        parts: list[tuple[np.ndarray, dict[str, np.ndarray]]] = []
        for r in np.unique(self.room[idx]):
            pos = np.flatnonzero(self.room[idx] == r)
            for t in np.unique(self.target[idx[pos]]):
                sel = pos[self.target[idx[pos]] == t]
                parts.append((sel, self.envs.observe(self.room_names[r], int(t), self.state[idx[sel]])))
        names = parts[0][1].keys()
        out = {}
        for k in names:
            first = parts[0][1][k]
            arr = np.empty((len(idx), *first.shape[1:]), first.dtype)
            for sel, obs in parts:
                arr[sel] = obs[k]
            out[k] = arr
        return out, self.label[idx]


def imitation_logits(model: nn.Module, head: nn.Module, obs: dict[str, Tensor], skip_graph: bool) -> Tensor:
    """The pretraining prediction: the visual part (no previous action; ACRG without its graphs) then ``head``."""
    prev = torch.zeros(len(obs["target"]), N_ACTIONS, device=obs["target"].device)
    x = model.visual(obs, prev, skip_graph=True) if skip_graph else model.visual(obs, prev)
    return head(x)


def trained_names(model: nn.Module, touched: dict[str, bool]) -> set[str]:
    """Full parameter names of ``model.visual`` that imitation changed (a non-zero gradient at some step)."""
    return {f"visual.{n}" for n, hit in touched.items() if hit}


def _mark(module: nn.Module, touched: dict[str, bool]) -> None:
    for n, p in module.named_parameters():
        if p.grad is not None and not touched.get(n, False):
            touched[n] = bool(p.grad.abs().sum() > 0)


def _learn(opt: torch.optim.Optimizer, loss: Tensor, where: str, params: list[nn.Parameter], clip: float,
           marked: nn.Module, touched: dict[str, bool]) -> None:
    """One imitation update: NaN guard, backward, note which of ``marked``'s parameters it reached, clip, step."""
    check_finite(loss, f"{where}: imitation loss", "lower --imitation-lr")
    opt.zero_grad(set_to_none=True)
    loss.backward()
    _mark(marked, touched)
    nn.utils.clip_grad_norm_(params, clip)
    opt.step()


def pretrain_attention(model: nn.Module, samples: ImitationSamples, args: TrainArgs, device: torch.device, *,
                       skip_graph_epochs: int = 0, val: ImitationSamples | None = None, state: dict | None = None,
                       on_epoch: OnEpoch | None = None, progress: bool = False) -> set[str]:
    """Supervised pretraining of ``model.visual`` on the expert first actions; returns the trained names.

    Args:
        model: a NavigationModel (its ``visual`` is trained, its policy is not).
        samples: the train rooms' labelled samples.
        args: ``imitation_*`` settings, ``seed``.
        device: where it runs.
        skip_graph_epochs: ACRG: the first epochs feed the detection features to the transformer, skipping
            the graph (the paper's pretraining); the later ones run the graph too (0: every epoch runs the
            whole visual part, as VTNet's has no graph).
        val: val rooms' samples: accuracy on a fixed subset (up to 512) after each epoch.
        state: a previous call's per-epoch state (resume).
        on_epoch: ``(epoch, metrics, state)`` after each epoch, to log and checkpoint.
        progress: a progress bar per epoch (samples, running loss and accuracy).
    """
    head = nn.Linear(model.visual.output_dim, N_ACTIONS).to(device)
    params = list(model.visual.parameters()) + list(head.parameters())
    opt = torch.optim.AdamW(params, lr=args.imitation_lr, weight_decay=args.imitation_weight_decay)
    sched = torch.optim.lr_scheduler.StepLR(opt, step_size=args.imitation_lr_step, gamma=0.1)
    start, touched = 0, {}
    if state:
        head.load_state_dict(state["head"])
        opt.load_state_dict(state["optimizer"])
        sched.load_state_dict(state["scheduler"])
        start, touched = state["epoch"], dict(state["touched"])
    per_epoch = args.imitation_samples or len(samples)
    # a fixed val subset, at most an epoch's size (512 at most: a cheap check, not a selection)
    val_idx = np.random.default_rng(args.seed).permutation(len(val))[:min(512, per_epoch)] \
        if val is not None else None
    model.train()
    for epoch in range(start, args.imitation_epochs):
        rng = np.random.default_rng(rollout_seed(args.seed, epoch, IMITATION_STREAM))
        order = rng.choice(len(samples), size=per_epoch, replace=per_epoch > len(samples))
        torch.manual_seed(rollout_seed(args.seed, epoch, IMITATION_STREAM + 1))
        skip_graph = epoch < skip_graph_epochs
        t0, total, correct, losses = time.perf_counter(), 0, 0, []
        bar = tqdm(total=per_epoch, desc=f"attention {epoch + 1}/{args.imitation_epochs}", unit="sample",
                   disable=not progress)
        for a in range(0, len(order), args.imitation_batch):
            obs, y = samples.batch(order[a:a + args.imitation_batch])
            labels = torch.as_tensor(y, device=device)
            logits = imitation_logits(model, head, obs_to_tensors(obs, model.observations, device), skip_graph)
            loss = F.cross_entropy(logits.float(), labels)  # on logits: no second softmax
            _learn(opt, loss, f"imitation epoch {epoch}", params, args.imitation_clip, model.visual, touched)
            losses.append(loss.item())
            correct += int((logits.argmax(-1) == labels).sum())
            total += len(y)
            bar.update(len(y))
            bar.set_postfix(loss=f"{np.mean(losses[-20:]):.3f}", accuracy=f"{correct / total:.3f}")
        bar.close()
        sched.step()
        metrics = {"loss": float(np.mean(losses)), "accuracy": correct / max(total, 1),
                   "samples_per_s": total / (time.perf_counter() - t0), "lr": opt.param_groups[0]["lr"],
                   "graph": float(not skip_graph)}
        if val_idx is not None:
            metrics["val_accuracy"] = _accuracy(model, head, val, val_idx, args.imitation_batch, device, skip_graph)
        if on_epoch is not None:
            on_epoch(epoch + 1, metrics, {"epoch": epoch + 1, "head": head.state_dict(), "optimizer": opt.state_dict(),
                                          "scheduler": sched.state_dict(), "touched": touched})
    return trained_names(model, touched)


@torch.no_grad()
def _accuracy(model: nn.Module, head: nn.Module, samples: ImitationSamples, idx: np.ndarray, batch: int,
              device: torch.device, skip_graph: bool) -> float:
    was = model.training
    model.eval()
    correct = 0
    for a in range(0, len(idx), batch):
        obs, y = samples.batch(idx[a:a + batch])
        logits = imitation_logits(model, head, obs_to_tensors(obs, model.observations, device), skip_graph)
        correct += int((logits.argmax(-1).cpu().numpy() == y).sum())
    model.train(was)
    return correct / max(len(idx), 1)


# --- DAgger ----------------------------------------------------------------------------------------
def episode_batches(lengths: np.ndarray, order: np.ndarray, steps: int) -> list[np.ndarray]:
    """Consecutive episodes of ``order`` grouped until each group holds at least ``steps`` steps."""
    out, cur, n = [], [], 0
    for e in order:
        cur.append(e)
        n += int(lengths[e])
        if n >= steps:
            out.append(np.array(cur))
            cur, n = [], 0
    if cur:
        out.append(np.array(cur))
    return out


def dagger_epochs(lengths: np.ndarray, args: TrainArgs) -> int:
    """Epochs of one round: ``dagger_epochs``, or more whole epochs until ``dagger_min_updates`` updates.

    The batches of an epoch group whole episodes into at least ``imitation_batch`` steps, so their number
    varies little with the order of the episodes; the count uses the stored order.
    """
    if args.dagger_min_updates < 0:
        raise ValueError(f"dagger_min_updates must be >= 0, got {args.dagger_min_updates}")
    per_epoch = len(episode_batches(lengths, np.arange(len(lengths)), args.imitation_batch))
    return max(args.dagger_epochs, -(-args.dagger_min_updates // max(per_epoch, 1)))


def _steps(data: list[dict], batch: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Taken actions, labels and validity (``[T, B]``) of episodes ``batch``."""
    eps = [data[e] for e in batch]
    t_max, b = max(len(e["states"]) for e in eps), len(eps)
    actions, labels = np.full((t_max, b), -1, np.int64), np.full((t_max, b), -1, np.int64)
    valid = np.zeros((t_max, b), np.bool_)
    for j, e in enumerate(eps):
        n = len(e["states"])
        actions[:n, j], labels[:n, j], valid[:n, j] = e["actions"], e["labels"], True
    return actions, labels, valid


def _padded(envs: LockstepEnvs, data: list[dict], batch: np.ndarray) -> tuple[dict, np.ndarray, np.ndarray, np.ndarray]:
    """Observations ``[T, B, ...]``, taken actions, labels and validity (``[T, B]``) of episodes ``batch``."""
    actions, labels, valid = _steps(data, batch)
    obs: dict[str, np.ndarray] = {}
    for j, e in enumerate(data[i] for i in batch):
        o = envs.observe(e["room"], e["target"], e["states"])
        for k, v in o.items():
            if k not in obs:
                obs[k] = np.zeros((*valid.shape, *v.shape[1:]), v.dtype)
            obs[k][:len(v), j] = v
    return obs, actions, labels, valid


def _encoded(encodings: EncodingCache, data: list[dict], batch: np.ndarray, valid: np.ndarray) -> Tensor:
    """The stored ``Z`` of episodes ``batch``'s valid steps, in (t, b) order (as :func:`valid_observations`)."""
    parts = [encodings.get(data[e]["room"], data[e]["target"], data[e]["states"]) for e in batch]
    Z = parts[0].new_zeros(*valid.shape, parts[0].shape[1])
    for j, z in enumerate(parts):
        Z[:len(z), j] = z
    return Z[torch.as_tensor(valid)]


def dagger_loss(model: nn.Module, envs: LockstepEnvs, data: list[dict], batch: np.ndarray, args: TrainArgs,
                device: torch.device, weight: Tensor | None = None, encodings: EncodingCache | None = None
                ) -> tuple[Tensor, Tensor, Tensor]:
    """Cross-entropy of the expert's labels over episodes ``batch`` of ``data``, in one sequence pass.

    Returns:
        ``(loss, logits [N, 6], labels [N])`` over the ``N`` valid steps.
    """
    if encodings is None:
        obs, actions, labels, valid = _padded(envs, data, batch)
        inputs = {"obs": valid_observations(obs, valid, model.observations, device)}
    else:  # the frozen encoder's stored Z: no observation is read, no transformer runs
        actions, labels, valid = _steps(data, batch)
        inputs = {"obs": None, "Z": _encoded(encodings, data, batch, valid).to(device)}
    v = torch.as_tensor(valid, device=device)
    prev = previous_actions(actions)
    if args.dagger_action_dropout > 0:  # against copying the previous action (the copycat shortcut)
        keep = torch.rand(prev.shape[:2]) >= args.dagger_action_dropout
        prev = prev * keep[..., None]
    logits, _ = sequence_forward(model, prev=prev.to(device), valid=v, **inputs)
    y = torch.as_tensor(labels, device=device)[v]
    return F.cross_entropy(logits[v].float(), y, weight=weight, ignore_index=-1), logits[v], y


def done_weighted(done_weight: float, device: torch.device) -> Tensor | None:
    """Class weights of the cross-entropy: 1 for every action, ``done_weight`` for Done (None when 1)."""
    if done_weight <= 0:
        raise ValueError(f"dagger_done_weight must be > 0, got {done_weight}")
    if done_weight == 1.0:
        return None
    w = torch.ones(N_ACTIONS, device=device)
    w[ACTIONS.index("Done")] = done_weight
    return w


def dagger_optimizer(model: nn.Module, args: TrainArgs, pretrained: set[str] = frozenset()) -> torch.optim.AdamW:
    """AdamW over the whole model: ``pretrained`` parameters at ``dagger_lr_pretrained`` (when set), the rest at
    ``dagger_lr``; one group when there is no split, so that older optimiser states still load."""
    lr_pre = args.dagger_lr_pretrained or args.dagger_lr
    if lr_pre < 0 or args.dagger_lr <= 0:
        raise ValueError(f"dagger_lr {args.dagger_lr} and dagger_lr_pretrained {args.dagger_lr_pretrained}: "
                         "expected dagger_lr > 0 and dagger_lr_pretrained >= 0 (0: dagger_lr)")
    named = list(model.named_parameters())
    old = [p for n, p in named if n in pretrained]
    if lr_pre == args.dagger_lr or not old:
        groups = [{"params": [p for _, p in named]}]
    else:
        groups = [{"params": [p for n, p in named if n not in pretrained]}, {"params": old, "lr": lr_pre}]
    return torch.optim.AdamW(groups, lr=args.dagger_lr, weight_decay=args.imitation_weight_decay)


def dagger(model: nn.Module, envs: LockstepEnvs, args: TrainArgs, device: torch.device, *,
           pretrained: set[str] = frozenset(), state: dict | None = None, on_round: OnEpoch | None = None,
           progress: bool = False) -> set[str]:
    """Behaviour cloning with DAgger relabelling from the path tables (see the module doc).

    Returns the names of the parameters it trained (all but the critic's): as after attention
    pretraining, A3C then gives them the smaller ``lr_pretrained`` (measured on mini: at 1e-4
    throughout, A3C took ORG's greedy val success from 0.11 to 0.04-0.08 within 2,400 episodes).

    Args:
        model: any network with ``forward`` and ``forward_sequence`` (trained whole).
        envs: lockstep train envs.
        args: ``dagger_*`` and ``imitation_*`` settings, ``seed``.
        device: where it runs.
        pretrained: full names of the parameters attention pretraining trained (``dagger_lr_pretrained``).
        state: a previous call's per-round state (resume): optimiser, scheduler, aggregated data.
        on_round: ``(round, metrics, state)`` after each round.
        progress: progress bars per round (episodes collected, then the aggregate's steps trained on).
    """
    if state and "pretrained" in state:  # a resumed run: the names as DAgger started (the run's grow per round)
        pretrained = set(state["pretrained"])
    opt = dagger_optimizer(model, args, pretrained)
    sched = torch.optim.lr_scheduler.StepLR(opt, step_size=args.imitation_lr_step, gamma=0.1)
    data: list[dict] = []
    start, touched = 0, {}
    if state:
        opt.load_state_dict(state["optimizer"])
        sched.load_state_dict(state["scheduler"])
        data, start, touched = list(state["data"]), state["round"], dict(state.get("touched", {}))
    weight = done_weighted(args.dagger_done_weight, device)
    k = len(envs)
    encodings = EncodingCache(model.visual, envs, device) if args.dagger_frozen_encoder else None
    with frozen(model.visual.encoder_parameters() if encodings else []):
        for r in range(start, args.dagger_rounds):
            beta = args.dagger_beta ** r
            t0 = time.perf_counter()
            new = dagger_collect(model, envs, args, r, beta, device, progress, encodings)
            data.extend(new)
            success = float(np.mean([e["success"] for e in new])) if new else float("nan")
            collect_s = time.perf_counter() - t0
            losses, correct, total = [], 0, 0
            model.train()
            lengths = np.array([len(e["states"]) for e in data])
            epochs = dagger_epochs(lengths, args)
            bar = tqdm(total=int(lengths.sum()) * epochs, desc=f"dagger {r + 1}/{args.dagger_rounds} train",
                       unit="step", disable=not progress)
            for epoch in range(epochs):
                rng = np.random.default_rng(rollout_seed(args.seed, r * 1000 + epoch, DAGGER_STREAM))
                torch.manual_seed(rollout_seed(args.seed, r * 1000 + epoch, DAGGER_STREAM + 1))
                for batch in episode_batches(lengths, rng.permutation(len(data)), args.imitation_batch):
                    loss, logits, y = dagger_loss(model, envs, data, batch, args, device, weight, encodings)
                    _learn(opt, loss, f"DAgger round {r}", list(model.parameters()), args.imitation_clip, model,
                           touched)
                    losses.append(loss.item())
                    correct += int((logits.argmax(-1) == y).sum())
                    total += len(y)
                    bar.update(len(y))
                    bar.set_postfix(loss=f"{np.mean(losses[-20:]):.3f}", accuracy=f"{correct / total:.3f}")
            bar.close()
            # the step decay counts DAgger rounds, not epochs: per epoch, 6 rounds of 4 epochs took the rate
            # to 1e-6 by round 5 and the mini bc run never learned to stop (val success 0)
            sched.step()
            metrics = {"loss": float(np.mean(losses)) if losses else float("nan"), "accuracy": correct / max(total, 1),
                       "rollout_success": success, "beta": beta, "episodes": len(data), "steps": int(lengths.sum()),
                       "collect_seconds": collect_s, "train_seconds": time.perf_counter() - t0 - collect_s,
                       "lr": opt.param_groups[0]["lr"], "envs": k, "epochs": epochs}
            if encodings is not None:
                metrics["encoded_states"] = encodings.computed
            if on_round is not None:
                on_round(r + 1, metrics, {"round": r + 1, "optimizer": opt.state_dict(),
                                          "scheduler": sched.state_dict(), "data": data, "touched": touched,
                                          "pretrained": sorted(pretrained)})
    return {n for n, hit in touched.items() if hit}


def dagger_collect(model: nn.Module, envs: LockstepEnvs, args: TrainArgs, r: int, beta: float,
                    device: torch.device, progress: bool = False, encodings: EncodingCache | None = None
                    ) -> list[dict]:
    """One round's episodes: the learner acts (sampling, eval mode), the expert takes over with probability ``beta``."""
    out: list[dict] = []
    was = model.training
    model.eval()
    k, j = len(envs), 0
    bar = tqdm(total=args.dagger_episodes, desc=f"dagger {r + 1}/{args.dagger_rounds} collect", unit="ep",
               disable=not progress)
    while len(out) < args.dagger_episodes:
        seed = rollout_seed(args.seed, r * 1_000_000 + j, DAGGER_STREAM + 2)
        gen = torch.Generator().manual_seed(seed)
        ro = collect(model, envs, envs.sample_episodes(seed, min(k, args.dagger_episodes - len(out))), gen,
                     expert_p=beta, device=device, encodings=encodings)
        for c, ep in enumerate(ro.episodes):
            n = int(ro.lengths[c])
            out.append({"room": ep.room, "target": TARGET_CATEGORIES.index(ep.target),
                        "states": ro.states[:n, c].copy(), "actions": ro.actions[:n, c].copy(),
                        "labels": ro.expert[:n, c].copy(), "success": bool(ro.success[c])})
        bar.update(len(ro.episodes))
        j += 1
    bar.close()
    model.train(was)
    return out
