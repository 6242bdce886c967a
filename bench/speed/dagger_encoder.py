"""A DAgger training pass with the whole agent learning, against one with a frozen encoder and stored ``Z``.

Usage: ``python -m bench.speed.dagger_encoder [--preset mini --features demosarpn-b --data-dir D]
[--methods acrg vtnet] [--episodes 64] [--threads 1]``.

For each method, on the same expert episodes of the store's train rooms (as DAgger's round 1 collects
them), this prints the machine and the training steps per second of one epoch of DAgger's learning pass
(episodes grouped into batches of at least 128 steps, cross-entropy, backward, AdamW step), measured in
one run in three ways:

* ``whole``: every parameter learns (``--dagger-frozen-encoder 0``): the observations are read from the
  store and the visual part runs forward and backward on every step;
* ``frozen, cold``: ``--dagger-frozen-encoder 1`` with an empty store of ``Z``, so its encoder forward
  passes (per block of states, eval mode, no gradient) are counted in;
* ``frozen, warm``: the same epoch again, every ``Z`` already stored: the LSTM's passes alone, as in the
  later epochs and rounds once the states have been seen;

and the ratios to ``whole``; then the encoder's states per second (eval mode, no gradient) at a batch of
one, as the store computes each ``Z``, against a batch of 16 (one grid cell's views), alternately on
the same states. Without ``--data-dir`` the tiny preset and the test suite's synthetic
store are built in a temporary folder (about 30 s).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from agents.config import TrainArgs
from agents.methods.registry import build
from agents.recipe import resolve_recipe
from agents.train.dagger import dagger_collect, dagger_loss, dagger_optimizer, episode_batches
from agents.train.encodings import EncodingCache
from agents.train.rollout import LockstepEnvs
from bench.common import machine, parse_with_smoke, tiny_store

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


def one_epoch(model, envs, data, args, encodings: EncodingCache | None) -> float:
    """Training steps per second of one epoch over ``data`` (the trainer's loss, backward and step, timed)."""
    opt = dagger_optimizer(model, args)
    lengths = np.array([len(e["states"]) for e in data])
    model.train()
    t0, steps = time.perf_counter(), 0
    for batch in episode_batches(lengths, np.random.default_rng(0).permutation(len(data)), args.imitation_batch):
        loss, _, y = dagger_loss(model, envs, data, batch, args, torch.device("cpu"), encodings=encodings)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        steps += len(y)
    return steps / (time.perf_counter() - t0)


@torch.no_grad()
def encode_rates(model, envs, states: int = 64, repeats: int = 2) -> tuple[float, float]:
    """The encoder's states/s at batch 1 and at batch 16 on the first ``states`` states of a train room."""
    from agents.methods.agent import obs_to_tensors

    model.eval()
    room = next(iter(envs.base.rooms))
    idx = np.arange(states)
    rate = {1: [], 16: []}
    for _ in range(repeats):
        for bs in (16, 1):
            t0 = time.perf_counter()
            for a in range(0, states, bs):
                model.visual.encode(obs_to_tensors(envs.observe(room, 0, idx[a:a + bs]), model.observations))
            rate[bs].append(states / (time.perf_counter() - t0))
    model.train()
    return float(np.median(rate[1])), float(np.median(rate[16]))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--preset", default=None)
    p.add_argument("--features", default="oracle")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--methods", nargs="+", default=["acrg", "vtnet"])
    p.add_argument("--episodes", type=int, default=64)
    p.add_argument("--threads", type=int, default=1)
    a = parse_with_smoke(p, {"preset": "tiny", "episodes": 4})
    torch.set_num_threads(a.threads)
    data_dir, preset = (a.data_dir, a.preset or "mini") if a.data_dir else (str(tiny_store()), a.preset or "tiny")
    print(machine())
    print(f"torch {torch.__version__}, {a.threads} thread(s); preset {preset}, store {a.features}, "
          f"{a.episodes} expert episodes of the train rooms")
    print(f"{'method':8s} {'steps':>6s} {'whole steps/s':>14s} {'frozen cold':>12s} {'frozen warm':>12s} "
          f"{'cold x':>7s} {'warm x':>7s} {'Z stored':>9s} {'enc/s b1':>9s} {'enc/s b16':>9s} {'b16/b1':>7s}")
    for method in a.methods:
        torch.manual_seed(0)
        model = build(method)
        envs = LockstepEnvs(8, model.observations, preset=preset, data_dir=data_dir, features=a.features)
        args = resolve_recipe(TrainArgs(method=method, preset=preset, dagger_episodes=a.episodes,
                                        dagger_rounds=1)).train_args()
        data = dagger_collect(model, envs, args, 0, 1.0, torch.device("cpu"))  # round 1: the expert's
        steps = sum(len(e["states"]) for e in data)
        whole = one_epoch(model, envs, data, args, None)
        encodings = EncodingCache(model.visual, envs, torch.device("cpu"))
        frozen = model.visual.encoder_parameters()
        for q in frozen:
            q.requires_grad_(False)
        cold = one_epoch(model, envs, data, args, encodings)
        warm = one_epoch(model, envs, data, args, encodings)
        b1, b16 = encode_rates(model, envs)
        print(f"{method:8s} {steps:6d} {whole:14.1f} {cold:12.1f} {warm:12.1f} {cold / whole:6.1f}x "
              f"{warm / whole:6.1f}x {encodings.computed:9d} {b1:9.1f} {b16:9.1f} {b16 / b1:6.2f}x")
        envs.close()


if __name__ == "__main__":
    main()
