"""Attention pretraining on expert first actions: the paper's section III-E "Pretraining Networks".

As VTNet's recipe (SPEC 5): every (state, target) of the train rooms is labelled with the first
action of a shortest path (the cache's path table: Dijkstra / BFS on the state graph). The method's
visual part runs as in RL (its own ``forward`` on the same stored features, the same detection
preprocessing: the public code's pretraining differs there) with no previous action, and a linear
head (the release's ``pretrain_fc``, here over the whole visual output) predicts the action.
ACRG "skips the graph module" (the paper): its transformer gets the detection features ``f`` as
``F``, through the node projection that adds box, label and target indicator (``skip_graph``).
With ``imitation_graph_epochs`` the last epochs run the graph as well, so that Eqs. (1)-(4) have
learned something before a frozen-encoder DAgger stores ``Z`` (they would otherwise stay at their
random initialisation: nothing else trains them there).
Cross-entropy on the logits (the public code applies a second softmax first), AdamW (lr 1e-4,
weight decay 1e-4), StepLR x0.1 every 10 epochs, batch 128, gradient norm clip 0.1. The head is
dropped afterwards; the parameters it trained (:func:`trained_names`) take the smaller RL learning
rate. It resumes from a per-epoch ``state`` dict (optimiser, scheduler, head, touched parameters).
"""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from tqdm import tqdm

from acrg_bullet.config import TARGET_CATEGORIES
from agents.config import TrainArgs
from agents.methods.agent import obs_to_tensors
from agents.methods.policy import N_ACTIONS
from agents.train.imitation import FitTally, ImitationRecord, imitation_update
from agents.train.rollout import LockstepEnvs, rollout_seed

Tensor = torch.Tensor
IMITATION_STREAM = 10  # rollout_seed streams 10 and 11 (DAgger draws on 11-13)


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


def pretrain_attention(model: nn.Module, samples: ImitationSamples, args: TrainArgs, device: torch.device, *,
                       skip_graph_epochs: int = 0, val: ImitationSamples | None = None, state: dict | None = None,
                       progress: bool = False) -> Iterator[ImitationRecord]:
    """Supervised pretraining of ``model.visual`` on the expert first actions, one record per epoch.

    A generator: each epoch ends in an :class:`~agents.train.imitation.ImitationRecord` (its metrics, the
    resume state, the names trained so far); the caller logs and checkpoints it, and stops by closing it.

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
        t0, tally = time.perf_counter(), FitTally()
        bar = tqdm(total=per_epoch, desc=f"attention {epoch + 1}/{args.imitation_epochs}", unit="sample",
                   disable=not progress)
        for a in range(0, len(order), args.imitation_batch):
            obs, y = samples.batch(order[a:a + args.imitation_batch])
            labels = torch.as_tensor(y, device=device)
            logits = imitation_logits(model, head, obs_to_tensors(obs, model.observations, device), skip_graph)
            loss = F.cross_entropy(logits.float(), labels)  # on logits: no second softmax
            imitation_update(opt, loss, f"imitation epoch {epoch}", params, args.imitation_clip, model.visual, touched)
            tally.add(loss, logits, labels, bar)
        bar.close()
        sched.step()
        metrics = {"loss": tally.loss(), "accuracy": tally.accuracy(),
                   "samples_per_s": tally.total / (time.perf_counter() - t0), "lr": opt.param_groups[0]["lr"],
                   "graph": float(not skip_graph)}
        if val_idx is not None:
            metrics["val_accuracy"] = _accuracy(model, head, val, val_idx, args.imitation_batch, device, skip_graph)
        yield ImitationRecord(epoch + 1, metrics, {"epoch": epoch + 1, "head": head.state_dict(),
                                                   "optimizer": opt.state_dict(), "scheduler": sched.state_dict(),
                                                   "touched": touched}, trained_names(model, touched))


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
