"""DAgger: behaviour cloning of the whole agent with DAgger relabelling (Ross et al. 2011).

Round ``r`` rolls out the learner, following the expert with probability ``beta^r`` (round 0: the
expert alone), labels every visited state with the expert's action (the cache's path table),
aggregates, and trains cross-entropy over the aggregate's episodes with the same batched sequence
pass as A3C. It trains the ``bc`` baseline, and optionally warm-starts any method
(``--imitation dagger``). It resumes from a per-round ``state`` dict (optimiser, scheduler,
aggregated data, touched parameters).
"""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from tqdm import tqdm

from acrg_bullet.config import ACTIONS, TARGET_CATEGORIES
from agents.config import TrainArgs
from agents.methods.policy import N_ACTIONS
from agents.train.encodings import EncodingCache
from agents.train.imitation import FitTally, ImitationRecord, imitation_update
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
DAGGER_STREAM = 11  # rollout_seed streams 11-13 (attention pretraining draws on 10 and 11)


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
           pretrained: set[str] = frozenset(), state: dict | None = None, progress: bool = False
           ) -> Iterator[ImitationRecord]:
    """Behaviour cloning with DAgger relabelling from the path tables (see the module doc), one record per round.

    A generator: each round ends in an :class:`~agents.train.imitation.ImitationRecord` whose ``trained``
    names the parameters trained so far (all but the critic's): as after attention pretraining, A3C then
    gives them the smaller ``lr_pretrained`` (measured on mini: at 1e-4 throughout, A3C took ORG's greedy
    val success from 0.11 to 0.04-0.08 within 2,400 episodes). The caller stops it by closing it.

    Args:
        model: any network with ``forward`` and ``forward_sequence`` (trained whole).
        envs: lockstep train envs.
        args: ``dagger_*`` and ``imitation_*`` settings, ``seed``.
        device: where it runs.
        pretrained: full names of the parameters attention pretraining trained (``dagger_lr_pretrained``).
        state: a previous call's per-round state (resume): optimiser, scheduler, aggregated data.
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
            tally = FitTally()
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
                    imitation_update(opt, loss, f"DAgger round {r}", list(model.parameters()), args.imitation_clip,
                                     model, touched)
                    tally.add(loss, logits, y, bar)
            bar.close()
            # the step decay counts DAgger rounds, not epochs: per epoch, 6 rounds of 4 epochs took the rate
            # to 1e-6 by round 5 and the mini bc run never learned to stop (val success 0)
            sched.step()
            metrics = {"loss": tally.loss(), "accuracy": tally.accuracy(),
                       "rollout_success": success, "beta": beta, "episodes": len(data), "steps": int(lengths.sum()),
                       "collect_seconds": collect_s, "train_seconds": time.perf_counter() - t0 - collect_s,
                       "lr": opt.param_groups[0]["lr"], "envs": k, "epochs": epochs}
            if encodings is not None:
                metrics["encoded_states"] = encodings.computed
            yield ImitationRecord(r + 1, metrics, {"round": r + 1, "optimizer": opt.state_dict(),
                                                   "scheduler": sched.state_dict(), "data": data, "touched": touched,
                                                   "pretrained": sorted(pretrained)},
                                  {n for n, hit in touched.items() if hit})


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
