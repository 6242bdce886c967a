"""A3C as the public code (SAVN / ORG / VTNet) trains it, with lockstep environments and one batched learning pass.

* Hogwild (Recht et al. 2011): ``workers`` processes (torch.multiprocessing, spawn) share the
  parameters (``share_memory``) and one :class:`SharedAdam` (amsgrad, betas 0.9 / 0.999, eps 1e-3,
  its moments in shared memory); each copies the shared weights, acts, computes its gradients and
  writes them into the shared optimiser without a lock. One worker runs in this process and is
  deterministic on CPU for a seed.
* One update per episode, as the public code takes them (``--a3c-update episode``, the default): the ``K``
  episodes of a rollout start together and run to their end (Done or the 50-step limit), then each
  episode's loss (:func:`a3c_loss`, summed over its steps) gets its own learning pass, gradient and
  optimiser step, in env order. All ``K`` gradients are computed on the rollout's weights, as
  asynchronous workers' would be, up to ``K - 1`` updates stale, so the step counter equals the
  episode counter. ``--a3c-update rollout`` keeps the earlier update: one step per rollout, the loss
  averaged over the ``K`` episodes (2M episodes: 250k steps with 8 envs).
* Returns and advantages (:func:`gae`): ``R_t = r_t + gamma R_{t+1}`` from ``R = 0`` after Done or
  ``V(s_T)`` where the step limit cut the episode; GAE with ``tau`` (1.0: the n-step advantage);
  loss ``= sum_t [-log pi(a_t) A_t - beta H_t] + 0.5 sum_t 0.5 (R_t - V_t)^2`` (the public code's
  value term has both halves); gradient norm clipped at 100.
* Sampling in training, argmax in evaluation. Where the public code acts and learns in one
  forward pass (train mode: dropout 0.1 in the transformers), here the acting pass runs without
  gradients in eval mode (no dropout: the mean network acts, 30% cheaper) and the learning pass
  recomputes the rollout in train mode with dropout. The learner's masks are then independent of
  the action taken, as they would be between two passes of the public code's model; a small
  off-policy effect for dropout 0.1, the price of batching.
* Memory: beyond ``learn_chunk`` frames the learning pass recomputes the visual part chunk by
  chunk in its backward (activation checkpointing, same dropout masks), so a worker holds one
  chunk's activations (ACRG: about 8 MB per frame) rather than its 8 x 50 frames'.

:class:`A3CWorker` implements the :class:`~agents.train.rollout.Worker` interface; :func:`run_a3c`
is the local backend (in-process or Hogwild), a generator of every rollout's stats.
"""

from __future__ import annotations

import ctypes
import logging
import queue
import time
import traceback
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager

import numpy as np
import torch
import torch.multiprocessing as mp
import torch.nn.functional as F
from torch import nn

from acrg_bullet.config import TARGET_CATEGORIES
from agents.config import TrainArgs
from agents.methods.registry import build
from agents.runtime.device import pick_device
from agents.runtime.precision import autocast
from agents.runtime.threads import set_threads
from agents.train.encodings import EncodingCache
from agents.train.rollout import (
    LockstepEnvs,
    RolloutResult,
    RolloutStats,
    collect,
    frozen,
    previous_actions,
    rollout_seed,
    sequence_forward,
    valid_observations,
)

log = logging.getLogger(__name__)
Tensor = torch.Tensor
SAMPLING, DROPOUT, EPISODES = 0, 1, 2  # rollout_seed streams


# --- returns and loss ------------------------------------------------------------------------------
def gae(rewards: Tensor, values: Tensor, bootstrap: Tensor, valid: Tensor, gamma: float, tau: float
        ) -> tuple[Tensor, Tensor]:
    """Discounted returns and GAE advantages of ``K`` episodes padded to ``T`` steps (no gradient).

    Args:
        rewards: ``[T, K]``.
        values: ``[T, K]`` the critic's values (detached).
        bootstrap: ``[K]`` the value after the last step (0 after Done).
        valid: bool ``[T, K]``, a prefix of each column.
        gamma: discount.
        tau: GAE's lambda.

    Returns:
        ``(returns, advantages)``, ``[T, K]`` each, zero where not valid.
    """
    returns, advantages = torch.zeros_like(rewards), torch.zeros_like(rewards)
    R, next_v, adv = bootstrap.clone(), bootstrap.clone(), torch.zeros_like(bootstrap)
    for t in reversed(range(rewards.shape[0])):  # padded steps keep the carry at its bootstrap value
        m = valid[t]
        R = torch.where(m, rewards[t] + gamma * R, R)
        delta = rewards[t] + gamma * next_v - values[t]
        adv = torch.where(m, adv * gamma * tau + delta, adv)
        next_v = torch.where(m, values[t], next_v)
        returns[t], advantages[t] = R * m, adv * m
    return returns, advantages


def a3c_loss(logits: Tensor, values: Tensor, actions: Tensor, rewards: Tensor, bootstrap: Tensor, valid: Tensor,
             gamma: float, tau: float, entropy: float, value_weight: float, critic_only: bool = False
             ) -> tuple[Tensor, dict[str, Tensor]]:
    """The public code's actor-critic loss, summed over each episode's steps, averaged over episodes.

    Args:
        logits: ``[T, K, 6]`` (with gradient).
        values: ``[T, K]`` (with gradient).
        actions: long ``[T, K]`` the actions taken (-1 where not valid).
        rewards, bootstrap, valid, gamma, tau: as :func:`gae`.
        entropy: the entropy bonus weight.
        value_weight: the value loss weight.

    Returns:
        ``(loss, terms)`` with terms ``policy``, ``value``, ``entropy`` (per-step mean), detached.
        With ``critic_only`` the loss is the value term alone (the critic warm-up).
    """
    logp = F.log_softmax(logits.float(), -1)
    h = -(logp.exp() * logp).sum(-1)
    logp_a = logp.gather(-1, actions.clamp(min=0)[..., None])[..., 0]
    v = values.float()
    R, A = gae(rewards, v.detach(), bootstrap, valid, gamma, tau)
    m = valid.float()
    value_loss = (0.5 * (R - v).pow(2) * m).sum(0)
    policy_loss = ((-logp_a * A - entropy * h) * m).sum(0)
    loss = (value_weight * value_loss if critic_only else policy_loss + value_weight * value_loss).mean()
    terms = {"policy": policy_loss.mean().detach(), "value": value_loss.mean().detach(),
             "entropy": ((h * m).sum() / m.sum()).detach()}
    return loss, terms


def critic_names(model: nn.Module) -> set[str]:
    """The critic head's parameter names (``...critic...``): what the critic warm-up trains."""
    names = {n for n, _ in model.named_parameters() if ".critic." in f".{n}"}
    if not names:
        raise ValueError(f"{type(model).__name__} has no parameter named *critic*; the critic warm-up needs one")
    return names


# --- the shared optimiser ----------------------------------------------------------------------------
class SharedAdam(torch.optim.Adam):
    """Adam whose moments live in shared memory, created eagerly (SAVN's ``SharedAdam``; amsgrad by default).

    torch's fused kernel takes the step: with one step per episode the optimiser is a large part of A3C's
    work, and on one CPU thread the fused step over ACRG's 11.4 M parameters took 9 ms against the
    single-tensor loop's 60 ms (``bench/speed/train.py`` prints both); the two agree to about 4e-9.

    Param groups may carry a ``names`` list (the parameters' names), used to apply gradients by name.
    Call :meth:`share_memory` after loading a state dict and before starting the workers.
    """

    def __init__(self, params: Iterable, lr: float = 1e-4, betas: tuple[float, float] = (0.9, 0.999),
                 eps: float = 1e-3, weight_decay: float = 0.0, amsgrad: bool = True, fused: bool = True):
        super().__init__(params, lr=lr, betas=betas, eps=eps, weight_decay=weight_decay, amsgrad=amsgrad,
                         **({"fused": True} if fused else {"foreach": False}))
        for group in self.param_groups:
            for p in group["params"]:
                state = self.state[p]
                state["step"] = torch.zeros((), dtype=torch.float32)
                state["exp_avg"] = torch.zeros_like(p, memory_format=torch.preserve_format)
                state["exp_avg_sq"] = torch.zeros_like(p, memory_format=torch.preserve_format)
                if amsgrad:
                    state["max_exp_avg_sq"] = torch.zeros_like(p, memory_format=torch.preserve_format)

    def share_memory(self) -> SharedAdam:
        for state in self.state.values():
            for v in state.values():
                if torch.is_tensor(v):
                    v.share_memory_()
        return self


def make_optimizer(model: nn.Module, pretrained: set[str], args: TrainArgs, fused: bool = True) -> SharedAdam:
    """SharedAdam over ``model``: the ``pretrained`` parameters at ``lr_pretrained``, the others at ``lr``
    (``fused``: torch's fused step; False: the single-tensor loop, for the speed benchmark)."""
    groups = []
    for want, lr in ((False, args.lr), (True, args.lr_pretrained)):
        named = [(n, p) for n, p in model.named_parameters() if (n in pretrained) == want]
        if named:
            groups.append({"params": [p for _, p in named], "names": [n for n, _ in named], "lr": lr,
                           "pretrained": want})
    return SharedAdam(groups, lr=args.lr, eps=args.adam_eps, fused=fused)


def apply_updates(optimizer: torch.optim.Optimizer, updates: Iterable[Mapping[str, Tensor]]) -> int:
    """:func:`apply_gradients` for each update of a rollout, in order; returns how many steps were taken."""
    n = 0
    for gradients in updates:
        apply_gradients(optimizer, gradients)
        n += 1
    return n


def apply_gradients(optimizer: torch.optim.Optimizer, gradients: Mapping[str, Tensor]) -> None:
    """Set each parameter's gradient by name (none: skipped this step) and take one optimiser step."""
    for group in optimizer.param_groups:
        for name, p in zip(group["names"], group["params"]):
            g = gradients.get(name)
            p.grad = None if g is None else g.to(p.device, p.dtype)
    optimizer.step()
    for group in optimizer.param_groups:
        for p in group["params"]:
            p.grad = None


# --- the worker ------------------------------------------------------------------------------------
class A3CWorker:
    """A :class:`~agents.train.rollout.Worker`: ``args.envs`` lockstep envs, a local model, the A3C gradients.

    Args:
        args: the run's resolved arguments (method, variant, preset, envs, step limit, loss settings).
    """

    def __init__(self, args: TrainArgs):
        self.args = args
        self.device = pick_device(args.device)
        self.model = build(args.method, args.variant).to(self.device).train()
        self.envs = LockstepEnvs(args.envs, self.model.observations, preset=args.preset, data_dir=args.data_dir,
                                 features=args.features, rooms=args.rooms, max_steps=args.max_steps)
        # the frozen encoder's Z per (state, target): acting and learning run the action token and the LSTM only
        self.encodings = (EncodingCache(self.model.visual, self.envs, self.device, args.a3c_encodings, torch.float16)
                          if args.a3c_frozen_encoder else None)

    def run_rollout(self, weights: Mapping[str, Tensor] | None, index: int) -> RolloutResult:
        """Act ``K`` episodes seeded by ``index`` (eval mode, sampling), then learn: one pass and update per episode
        (``a3c_update`` episode) or one for the rollout; the clipped gradients of each update."""
        a = self.args
        if weights is not None:
            self.model.load_state_dict(weights)
        torch.manual_seed(rollout_seed(a.seed, index, DROPOUT))
        gen = torch.Generator().manual_seed(rollout_seed(a.seed, index, SAMPLING))
        t0 = time.perf_counter()
        self.model.eval()  # acting: no dropout (see the module doc)
        ro = collect(self.model, self.envs, self.envs.sample_episodes(rollout_seed(a.seed, index, EPISODES)), gen,
                     device=self.device, encodings=self.encodings)
        self.model.train()
        t1 = time.perf_counter()
        stats = ro.stats(index)
        stats.act_seconds = t1 - t0
        warmup = index * a.envs < (a.critic_warmup or 0)
        # per episode: each env's episode its own pass and step (the public code's workers); else one for all
        groups = [[k] for k in range(ro.valid.shape[1])] if a.a3c_update == "episode" else [None]
        updates, losses = [], []
        for columns in groups:
            grads, loss = self._learn(ro, columns, warmup)
            losses.append(loss)
            if grads is None:
                stats.nonfinite = True
                break
            updates.append(grads)
        stats.loss = {k: float(np.mean([x[k] for x in losses])) for k in losses[0]}
        _release_heap()
        stats.learn_seconds = time.perf_counter() - t1
        return RolloutResult(None if stats.nonfinite else updates, stats)

    def _learn(self, ro, columns: list[int] | None, warmup: bool) -> tuple[dict[str, Tensor] | None, dict[str, float]]:
        """The clipped gradients of the episodes ``columns`` of rollout ``ro`` (None: all), by one batched pass,
        and the loss terms; no gradients where the loss is not finite."""
        a = self.args
        if columns is None:
            pick, bootstrap = (lambda x: x), ro.bootstrap
        else:  # the episodes' own steps: they all start at t = 0
            t = int(ro.valid[:, columns].any(1).sum())
            pick, bootstrap = (lambda x: x[:t, columns]), ro.bootstrap[columns]
        valid_np = pick(ro.valid)
        valid = torch.as_tensor(valid_np, device=self.device)
        encoder = self.model.visual.encoder_parameters() if self.encodings is not None else []
        with autocast(self.device, a.bf16), _only_critic_learns(self.model, warmup), frozen(encoder):
            if self.encodings is None:
                inputs = {"obs": valid_observations({k: pick(v) for k, v in ro.obs.items()}, valid_np,
                                                    self.model.observations, self.device)}
            else:  # the stored Z of the valid frames, in (t, k) order as valid_observations flattens them
                cols = np.arange(ro.valid.shape[1]) if columns is None else np.asarray(columns)
                targets = [TARGET_CATEGORIES.index(e.target) for e in ro.episodes]
                states = pick(ro.states)
                keys = [(ro.episodes[cols[k]].room, targets[cols[k]], int(states[t, k]))
                        for t, k in zip(*np.nonzero(valid_np))]
                inputs = {"obs": None, "Z": self.encodings.get_many(keys).to(self.device)}
            logits, values = sequence_forward(self.model, prev=previous_actions(pick(ro.actions)).to(self.device),
                                              valid=valid, chunk=a.learn_chunk, **inputs)
        loss, terms = a3c_loss(logits, values, torch.as_tensor(pick(ro.actions), device=self.device),
                               torch.as_tensor(pick(ro.rewards), device=self.device),
                               torch.as_tensor(bootstrap, device=self.device), valid,
                               a.gamma, a.tau, a.entropy, a.value_weight, critic_only=warmup)
        row = {"loss": loss.item(), **{k: v.item() for k, v in terms.items()}}
        if not torch.isfinite(loss):
            return None, row
        self.model.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(self.model.parameters(), a.grad_clip)
        return {n: p.grad.detach().cpu() for n, p in self.model.named_parameters() if p.grad is not None}, row

    def close(self) -> None:
        self.envs.close()


@contextmanager
def _only_critic_learns(model: nn.Module, on: bool):
    """With ``on``, every parameter but the critic's stops requiring gradients for the learning pass.

    The critic warm-up's value loss then reaches only the critic head: its backward never enters the
    LSTM or the visual part (no wasted pass), and only the critic's gradients are returned.
    """
    with frozen([p for n, p in model.named_parameters() if n not in critic_names(model)] if on else []):
        yield


def _release_heap() -> None:
    """Give the learning pass's freed activations back to the OS (glibc keeps them in its arenas otherwise).

    Without it a worker's resident memory stays at its largest rollout's (measured: 856 MiB USS
    against 428 MiB for ACRG with 8 envs); elsewhere than glibc it does nothing.
    """
    global _MALLOC_TRIM
    if _MALLOC_TRIM is None:
        try:
            _MALLOC_TRIM = ctypes.CDLL("libc.so.6").malloc_trim
        except (OSError, AttributeError):
            _MALLOC_TRIM = False
    if _MALLOC_TRIM:
        _MALLOC_TRIM(0)


_MALLOC_TRIM = None  # glibc's malloc_trim, looked up once (False where there is none)


# --- the local backend --------------------------------------------------------------------------------
WorkerFactory = Callable[[TrainArgs], A3CWorker]


def run_a3c(args: TrainArgs, shared: nn.Module, optimizer: SharedAdam, first_rollout: int, rollouts: int,
            make_worker: WorkerFactory = A3CWorker) -> Iterator[RolloutStats]:
    """Run rollouts ``first_rollout .. rollouts - 1`` on ``args.workers`` workers; yield each one's stats.

    One worker runs here, in order (deterministic): its gradients are applied before its stats are
    yielded. Several are Hogwild processes that claim rollout numbers from a shared counter; their
    stats are yielded here as they arrive. Closing the generator (the trainer stops: time limit, a
    non-finite loss) stops the workers. ``make_worker`` builds each worker (a picklable class or
    function; the bench passes its naive layout).
    """
    if args.workers > 1:
        yield from _run_hogwild(args, shared, optimizer, first_rollout, rollouts, make_worker)
        return
    worker = make_worker(args)
    try:
        for index in range(first_rollout, rollouts):
            result = worker.run_rollout(shared.state_dict(), index)
            if result.gradients is not None:
                result.stats.updates = apply_updates(optimizer, result.gradients)
            yield result.stats
    finally:
        worker.close()


def _run_hogwild(args: TrainArgs, shared: nn.Module, optimizer: SharedAdam, first_rollout: int, rollouts: int,
                 make_worker: WorkerFactory) -> Iterator[RolloutStats]:
    ctx = mp.get_context("spawn")  # fork after OpenMP has run can hang the children
    shared.share_memory()
    optimizer.share_memory()
    counter = ctx.Value("q", first_rollout)
    stop = ctx.Event()
    results = ctx.Queue()
    procs = [ctx.Process(target=_hogwild_loop, name=f"a3c-worker-{w}", daemon=True,
                         args=(args, make_worker, w, shared, optimizer, counter, rollouts, stop, results))
             for w in range(args.workers)]
    for p in procs:
        p.start()
    running = len(procs)
    try:
        while running:
            try:
                item = results.get(timeout=5.0)
            except queue.Empty:
                dead = [p for p in procs if p.exitcode not in (None, 0)]
                if dead:
                    raise RuntimeError(f"A3C worker {dead[0].name} died (exit code {dead[0].exitcode})") from None
                continue
            if item is None:
                running -= 1
            elif isinstance(item, str):
                raise RuntimeError(f"an A3C worker failed:\n{item}")
            else:
                yield item
    finally:
        _stop(procs, stop, results)


def _stop(procs: list, stop, results) -> None:
    """Ask the workers to stop after their rollout; drain their reports (a full pipe blocks their exit)."""
    stop.set()
    deadline = time.monotonic() + 60
    while any(p.is_alive() for p in procs) and time.monotonic() < deadline:
        try:
            results.get(timeout=0.2)
        except queue.Empty:
            pass
    for p in procs:
        if p.is_alive():
            p.terminate()
        p.join()


def _hogwild_loop(args: TrainArgs, make_worker: WorkerFactory, worker_id: int, shared: nn.Module,
                  optimizer: SharedAdam, counter, rollouts: int, stop, results) -> None:
    """One Hogwild process: claim a rollout number, run it on the shared weights, apply, report; repeat."""
    try:
        set_threads(args.threads)
        worker = make_worker(args)
        while not stop.is_set():
            with counter.get_lock():
                index = counter.value
                if index >= rollouts:
                    break
                counter.value = index + 1
            result = worker.run_rollout(shared.state_dict(), index)
            if result.gradients is not None:  # Hogwild: no lock around the shared updates
                result.stats.updates = apply_updates(optimizer, result.gradients)
            results.put(result.stats)
            if result.stats.nonfinite:
                break
        worker.close()
        results.put(None)
    except Exception:  # noqa: BLE001 (reported to the driver, which raises it)
        results.put(f"worker {worker_id}: {traceback.format_exc()}")


def running_mean(values: list[float], window: int = 100) -> float:
    """Mean of the last ``window`` values (NaN if none)."""
    return float(np.mean(values[-window:])) if values else float("nan")
