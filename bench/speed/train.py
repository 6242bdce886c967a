"""Training speed and memory of A3C: the lockstep, batched layout against the public code's naive one.

Usage: ``python -m bench.speed.train [--data-dir D --preset P] [--methods bc org vtnet acrg] [--seconds 8]``.

Prints, in one run:

* the machine, and its 1024 x 1024 matrix-product rate in float32 and bf16 at 1 thread (one
  worker's) and at the trainer's total thread count (workers x threads);
* per method, the multiply-accumulates and FLOPs of one training frame, forward plus backward
  (``torch.utils.flop_counter`` in train mode over a batched rollout; ``nn.LSTM`` counts nothing
  there, so its 4 H (I + H) MACs per layer and step are added, times 3 for the backward);
* training frames per second of the trainer's layout (``workers`` Hogwild processes, each ``envs``
  lockstep envs, no-grad acting and one batched learning pass, 1 thread each), and of the naive
  layout measured the same way (one env per worker, a forward with autograd at every step, one
  backward at the end, fp32, 1 thread, the same workers); ACRG also with bf16 autocast; every method but bc
  also with one optimiser step per rollout (``-per-rollout``, the update before 2026-12-24: the default now
  steps once per episode) and VTNet and ACRG with the frozen encoder (``-frozen``);
* per method, the time of one optimiser step (amsgrad Adam, fused as the trainer takes it, and the single-tensor
  loop it took before 2026-12-25): with one step per episode it is a large part of the work;
* the ratios: frames/s x FLOPs per frame / matrix-product rate, and the speed-up over naive;
* memory per worker as USS, PSS and anonymous memory (``/proc/<pid>/smaps_rollup``): PSS so that the
  memory-mapped feature store shared by the workers is not counted once per worker, anonymous memory for what
  one more worker adds (USS holds the store's pages no other process maps: all of them with one worker),
  sampled between rollouts, and the peak resident set (``VmHWM``, shared pages included);
* the time the paper's schedule (2 million episodes) would take at the measured rate.

Without ``--data-dir`` the tiny preset's caches and the test suite's synthetic feature store are
built in a temporary folder first (about 30 s). Each rate is the frames reported by the workers in
a window of ``--seconds`` after every worker's first rollout, over the window's wall time. Episodes
are the untrained policy's (it chooses Done early), so they are short: both layouts see the same.
About 3 minutes with the defaults on a quiet 2-core machine.
"""

from __future__ import annotations

import argparse
import dataclasses
import multiprocessing
import os
import shutil
import time
from pathlib import Path

import numpy as np
import torch
from torch.utils.flop_counter import FlopCounterMode

from acrg_bullet.task.metrics import spl
from agents.config import TrainArgs
from agents.evaluate.complexity_table import lstm_macs, synthetic_observations
from agents.methods.agent import obs_to_tensors
from agents.methods.base import one_hot_actions
from agents.methods.registry import build
from agents.recipe import resolve_recipe
from agents.train.a3c import A3CWorker, a3c_loss, make_optimizer, run_a3c
from agents.train.rollout import RolloutResult, RolloutStats, rollout_seed, sequence_forward, stack
from bench.common import machine, parse_with_smoke, tiny_store

PAPER_EPISODES = 2_000_000

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


# --- the machine ------------------------------------------------------------------------------------------
def matmul_gflops(dtype: torch.dtype, threads: int, n: int = 1024, seconds: float = 1.0) -> float:
    """GFLOP/s of an ``n x n`` matrix product at ``threads`` threads (best of a few timed batches)."""
    old = torch.get_num_threads()
    torch.set_num_threads(threads)
    a, b = torch.randn(n, n).to(dtype), torch.randn(n, n).to(dtype)
    a @ b
    best, end = 0.0, time.perf_counter() + seconds
    while time.perf_counter() < end:
        t = time.perf_counter()
        for _ in range(4):
            a @ b
        best = max(best, 4 * 2 * n**3 / (time.perf_counter() - t) / 1e9)
    torch.set_num_threads(old)
    return best


def optimiser_step_ms(method: str, fused: bool, steps: int = 20) -> float:
    """Milliseconds of one amsgrad Adam step over ``method``'s parameters at 1 thread: the fused kernel
    (:class:`SharedAdam`'s) or torch's single-tensor loop (before 2026-12-25)."""
    params = [p.detach().clone().requires_grad_() for p in build(method).parameters()]
    kind = {"fused": True} if fused else {"foreach": False}
    opt = torch.optim.Adam(params, lr=1e-4, eps=1e-3, amsgrad=True, **kind)
    for p in params:
        p.grad = torch.randn_like(p) * 1e-3
    for _ in range(3):
        opt.step()
    t = time.perf_counter()
    for _ in range(steps):
        opt.step()
    return (time.perf_counter() - t) / steps * 1e3


# --- FLOPs per frame -------------------------------------------------------------------------------------
def synthetic_rollout(t: int, k: int, seed: int = 0) -> dict[str, torch.Tensor]:
    """Random store-shaped observations of ``t x k`` frames, a few real DETR and ORG rows each."""
    return synthetic_observations(t * k, seed)


def frame_macs(method: str, t: int = 8, k: int = 4) -> int:
    """MACs of one training frame, forward + backward (train mode; the LSTM added analytically, x3)."""
    model = build(method).train()
    obs = synthetic_rollout(t, k)
    valid = torch.ones(t, k, dtype=torch.bool)
    prev = one_hot_actions(torch.randint(-1, 6, (t, k)))
    with FlopCounterMode(display=False) as fc:
        logits, values = sequence_forward(model, obs, prev, valid)
        (logits.sum() + values.sum()).backward()
    return fc.get_total_flops() // 2 // (t * k) + 3 * lstm_macs(model)


# --- the naive layout --------------------------------------------------------------------------------------
class NaiveWorker(A3CWorker):
    """The public code's layout: one env, a forward pass with autograd at every step, one backward at the end."""

    def __init__(self, args: TrainArgs):
        super().__init__(dataclasses.replace(args, envs=1, bf16="off"))

    def run_rollout(self, weights, index: int) -> RolloutResult:
        a, model, names = self.args, self.model, self.model.observations
        if weights is not None:
            model.load_state_dict(weights)
        torch.manual_seed(rollout_seed(a.seed, index, 1))
        gen = torch.Generator().manual_seed(rollout_seed(a.seed, index, 0))
        ep = self.envs.sample_episodes(rollout_seed(a.seed, index, 2), 1)[0]
        env = self.envs.envs[0]
        t0 = time.perf_counter()
        obs, hidden, prev = env.reset(options={"episode": ep})[0], model.initial_state(1), torch.tensor([-1])
        logits_t, values_t, actions, rewards, success, cut = [], [], [], [], False, False
        for _ in range(a.max_steps):
            logits, value, hidden = model(obs_to_tensors(stack([obs], names), names), one_hot_actions(prev), hidden)
            prev = torch.multinomial(torch.softmax(logits.detach(), -1), 1, generator=gen)[:, 0]
            obs, reward, terminated, truncated, info = env.step(int(prev))
            logits_t.append(logits)
            values_t.append(value[:, 0])
            actions.append(int(prev))
            rewards.append(reward)
            if terminated or truncated:
                success, cut = bool(info["success"]), bool(truncated and not terminated)
                break
        bootstrap = torch.zeros(1)
        if cut:
            with torch.no_grad():
                bootstrap = model(obs_to_tensors(stack([obs], names), names), one_hot_actions(prev), hidden)[1][:, 0]
        n = len(actions)
        loss, terms = a3c_loss(torch.stack(logits_t), torch.stack(values_t), torch.tensor(actions)[:, None],
                               torch.tensor(rewards, dtype=torch.float32)[:, None], bootstrap,
                               torch.ones(n, 1, dtype=torch.bool), a.gamma, a.tau, a.entropy, a.value_weight)
        model.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), a.grad_clip)
        grads = {k: p.grad for k, p in model.named_parameters() if p.grad is not None}
        stats = RolloutStats(index, n, [float(sum(rewards))], [float(success)], [spl(success, ep.l_opt, n)], [n],
                             {"loss": loss.item(), **{k: v.item() for k, v in terms.items()}},
                             act_seconds=time.perf_counter() - t0)
        return RolloutResult([grads], stats)


# --- frames per second and memory ----------------------------------------------------------------------------
def peak_rss_mib(pid: int) -> float:
    """The largest resident set of process ``pid`` so far (``VmHWM``; shared pages included), MiB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def memory_mib(pid: int) -> tuple[float, float, float]:
    """(USS, PSS, anonymous) of process ``pid`` in MiB. USS counts the clean pages of the memory-mapped store
    that no other process maps (all of them, with one worker); anonymous memory (heap, tensors) is what each
    further worker adds."""
    fields = {}
    for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines()[1:]:
        key, value = line.split(":", 1)
        fields[key] = int(value.split()[0])  # kB
    uss = fields.get("Private_Clean", 0) + fields.get("Private_Dirty", 0)
    return uss / 1024, fields.get("Pss", 0) / 1024, fields.get("Anonymous", 0) / 1024


class _Done(Exception):
    pass


def training_fps(args: TrainArgs, seconds: float, naive: bool = False, fused: bool = True) -> dict:
    """Frames/s of ``args.workers`` Hogwild workers over a window after each worker's first rollout
    (``fused``: the optimiser's fused step, else its single-tensor loop)."""
    model = build(args.method, args.variant)
    optimizer = make_optimizer(model, set(), args, fused)
    state = {"seen": 0, "t0": None, "frames": 0, "episodes": 0, "lengths": [], "mem": []}

    def on_result(s) -> None:
        state["seen"] += 1
        if state["t0"] is None:
            if state["seen"] >= args.workers:  # every worker is past its warm-up rollout
                state["t0"] = time.perf_counter()
            return
        state["frames"] += s.frames
        state["episodes"] += s.episodes
        state["lengths"] += s.length
        if time.perf_counter() - state["t0"] >= seconds:
            pids = [p.pid for p in multiprocessing.active_children()] or [os.getpid()]
            state["mem"] = [(*memory_mib(pid), peak_rss_mib(pid)) for pid in pids]
            raise _Done

    stats = run_a3c(args, model, optimizer, 0, 10**9, NaiveWorker if naive else A3CWorker)
    try:
        for s in stats:
            on_result(s)
    except _Done:
        stats.close()  # stops the workers
    wall = time.perf_counter() - state["t0"]
    return {"fps": state["frames"] / wall, "episode_length": float(np.mean(state["lengths"])),
            "episodes": state["episodes"], "uss": max(m[0] for m in state["mem"]),
            "pss": max(m[1] for m in state["mem"]), "anon": max(m[2] for m in state["mem"]),
            "peak_rss": max(m[3] for m in state["mem"])}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data-dir", default=None, help="cache folder with a feature store (default: build tiny)")
    ap.add_argument("--preset", default="tiny")
    ap.add_argument("--methods", nargs="+", default=["bc", "org", "vtnet", "acrg"])
    ap.add_argument("--workers", type=int, default=len(os.sched_getaffinity(0)))
    ap.add_argument("--envs", type=int, default=8, help="lockstep envs per worker")
    ap.add_argument("--seconds", type=float, default=10.0, help="measuring window per layout")
    ap.add_argument("--no-naive", action="store_true", help="skip the naive layout")
    ap.add_argument("--optimiser-ab", action="store_true", help="also each run with the single-tensor Adam step "
                                                                 "(before 2026-12-25), in the column 'single-tensor'")
    opts = parse_with_smoke(ap, {"methods": ["acrg"], "workers": 1, "envs": 2, "seconds": 1.0})
    torch.set_num_threads(1)
    print(machine())
    total = opts.workers
    rates = {(d, th): matmul_gflops(d, th) for d in (torch.float32, torch.bfloat16) for th in sorted({1, total})}
    for (d, th), r in rates.items():
        print(f"matmul 1024x1024 {str(d).removeprefix('torch.'):8s} {th} thread(s): {r:7.1f} GFLOP/s")
    peak = total * rates[(torch.float32, 1)]  # the trainer's threads, each at the one-thread rate
    for m in opts.methods:  # one step per episode: the optimiser's share of A3C's work
        print(f"Adam step over {m}'s parameters, 1 thread: fused {optimiser_step_ms(m, True):6.1f} ms, "
              f"single-tensor {optimiser_step_ms(m, False):6.1f} ms")
    t0 = time.perf_counter()
    data = Path(opts.data_dir) if opts.data_dir else tiny_store("acrg-bench-train-")
    print(f"data: {data} ({opts.preset}){'' if opts.data_dir else f', built in {time.perf_counter() - t0:.0f} s'}")
    base = TrainArgs(preset=opts.preset, data_dir=str(data), device="cpu", threads=1, workers=opts.workers,
                     envs=opts.envs, episodes=10**9, imitation="none")
    print(f"layout: {opts.workers} workers x 1 thread, {opts.envs} lockstep envs each, learning pass checkpointed "
          f"beyond {base.learn_chunk} frames; naive: 1 env per worker")
    head = (f"{'method':12s} {'MACs/frame':>11s} {'GFLOP/frame':>11s} {'fps':>7s} {'naive fps':>9s} {'speed-up':>8s} "
            f"{'of matmul':>9s} {'ep len':>6s} {'USS MiB':>8s} {'PSS MiB':>8s} {'anon MiB':>8s} {'peak RSS':>8s} "
            f"{'2M episodes':>12s}"
            + (f" {'single-tensor fps':>17s}" if opts.optimiser_ab else ""))
    print(head)
    # the default (one step per episode), then ACRG in bf16, one step per rollout, and the frozen encoder
    runs = [(m, {}) for m in opts.methods] + [("acrg", {"bf16": "on"})] * ("acrg" in opts.methods)
    runs += [(m, {"a3c_update": "rollout"}) for m in opts.methods if m != "bc"]
    runs += [(m, {"a3c_frozen_encoder": True}) for m in opts.methods if m in ("vtnet", "acrg")]
    suffix = {"bf16": "-bf16", "a3c_update": "-per-rollout", "a3c_frozen_encoder": "-frozen"}
    for method, change in runs:
        macs = frame_macs(method)
        args = resolve_recipe(dataclasses.replace(base, method=method, **change)).train_args()
        fast = training_fps(args, opts.seconds)
        slow = None if opts.no_naive or change else training_fps(args, opts.seconds, naive=True)
        flops = 2 * macs
        days = PAPER_EPISODES * fast["episode_length"] / fast["fps"] / 86400
        name = method + "".join(suffix[k] for k in change)
        naive = "-" if slow is None else f"{slow['fps']:.1f}"
        gain = "-" if slow is None else f"{fast['fps'] / slow['fps']:.1f}x"
        print(f"{name:12s} {macs / 1e6:9.1f} M {flops / 1e9:11.3f} {fast['fps']:7.1f} {naive:>9s} {gain:>8s} "
              f"{fast['fps'] * flops / (peak * 1e9):9.3f} {fast['episode_length']:6.1f} {fast['uss']:8.0f} "
              f"{fast['pss']:8.0f} {fast['anon']:8.0f} {fast['peak_rss']:8.0f} {days:9.1f} d"
              + (f" {training_fps(args, opts.seconds, fused=False)['fps']:17.1f}" if opts.optimiser_ab else ""),
              flush=True)
    print("-per-rollout: one optimiser step per rollout (--a3c-update rollout; the default steps per episode); "
          "-frozen: --a3c-frozen-encoder (Z kept per state: its FLOPs/frame column is still the full model's)")
    print("of matmul = fps x FLOPs/frame / fp32 matmul rate at the trainer's thread count; 2M episodes at the "
          "measured fps and episode length (an untrained policy's: trained episodes are longer); "
          f"the paper's: 43 h on a GPU. Total {time.perf_counter() - t0:.0f} s.")
    if not opts.data_dir:
        shutil.rmtree(data, ignore_errors=True)


if __name__ == "__main__":
    main()
