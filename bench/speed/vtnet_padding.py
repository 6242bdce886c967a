"""VTNet's visual part with the zero detection rows merged into one token, against all 100 rows.

Usage: ``python -m bench.speed.vtnet_padding [--preset demo --features demo --data-dir D] [--states 512]``.

VTNet runs the zero rows that follow the kept ones as a single token with a ``log m`` logit bias
(``agents.methods.vtnet.merge_padding``): in eval mode (acting, DAgger collection, validation) the
same output on the kept rows plus one token instead of 100. For states of a feature store's val rooms (or the test
suite's random rows without ``--data-dir``), this prints the machine, how many rows are kept per
state, the largest difference between the two outputs, and the forward time of VTNet's visual part
per batch at 1 thread, merged and not (eval forward at the lockstep batch 8 and at ``--batch``, 128;
train forward + backward at the imitation batch, ``--batch``), measured alternately in one run, and the ratios.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from acrg_bullet.config import ACTIONS
from agents.methods.agent import obs_to_tensors
from agents.methods.registry import build
from agents.methods.vtnet import all_rows, top_per_label
from agents.perception.detect import DETR_LABEL
from bench.common import machine, parse_with_smoke


def store_states(preset: str, features: str, data_dir: str | None, n: int, seed: int) -> dict[str, np.ndarray]:
    """``n`` (state, target) observations from the val rooms of a feature store, spread over the rooms."""
    from acrg_bullet.config import TARGET_CATEGORIES
    from agents.train.rollout import LockstepEnvs

    envs = LockstepEnvs(1, ("resnet", "detr"), preset=preset, split="val", data_dir=data_dir, features=features)
    rng, parts = np.random.default_rng(seed), []
    rooms = list(envs.base.rooms.items())
    for name, room in rooms:
        states = np.sort(rng.choice(len(room.cache.actions), size=n // len(rooms), replace=False))
        target = TARGET_CATEGORIES.index(room.cache.categories[0])
        parts.append(envs.observe(name, target, states))
    envs.close()
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def random_states(n: int, seed: int) -> dict[str, np.ndarray]:
    """The test suite's random rows (1-29 detections per state, labels 1..22)."""
    from tests.test_methods import make_obs  # the repository root, where `python -m bench...` runs, is on the path

    return make_obs(n, seed=seed)


def timed(visual: torch.nn.Module, obs: dict[str, torch.Tensor], prev: torch.Tensor, merge: bool) -> float:
    """Seconds of one pass: eval mode a forward (acting), train mode a forward and a backward (imitation)."""
    visual.merge_padding = merge
    t0 = time.perf_counter()
    if visual.training:
        visual.zero_grad(set_to_none=True)
        visual(obs, prev).pow(2).mean().backward()
    else:
        with torch.no_grad():
            visual(obs, prev)
    return time.perf_counter() - t0


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--preset", default="demo")
    p.add_argument("--features", default="demo")
    p.add_argument("--data-dir", default=None, help="without it: the test suite's random rows")
    p.add_argument("--states", type=int, default=512)
    p.add_argument("--batch", type=int, default=128, help="the larger batch: of the eval forward, and the imitation's")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    a = parse_with_smoke(p, {"states": 16, "batch": 16, "repeats": 1})
    torch.set_num_threads(1)
    print(machine(), f"torch {torch.__version__}, 1 thread")
    raw = store_states(a.preset, a.features, a.data_dir, a.states, a.seed) if a.data_dir else \
        random_states(a.states, a.seed)
    obs = obs_to_tensors(raw, ("resnet", "detr"), "cpu")
    kept = (top_per_label(obs["detr"])[..., DETR_LABEL] > 0).sum(1).float()
    source = f"{a.preset}/{a.features} val rooms" if a.data_dir else "random rows (tests/test_methods.py)"
    print(f"{len(kept)} states from {source}: kept rows per state mean {kept.mean():.1f}, "
          f"max {int(kept.max())}, none {float((kept == 0).float().mean()):.1%}")
    torch.manual_seed(0)
    visual = build("vtnet").visual.eval()
    prev = torch.zeros(len(kept), len(ACTIONS))
    with torch.no_grad():
        merged = visual(obs, prev)
        with all_rows(visual):
            full = visual(obs, prev)
    print(f"largest |merged - all rows| over the outputs: {(merged - full).abs().max():.2e} "
          f"(outputs up to {full.abs().max():.2f})")
    print("| pass | batch | all 100 rows (ms) | merged (ms) | ratio |\n|---|---|---|---|---|")
    for mode, batches in (("eval forward", (8, a.batch)), ("train forward + backward", (a.batch,))):
        visual.train(mode.startswith("train"))
        for b in batches:
            times: dict[bool, list[float]] = {True: [], False: []}
            for r in range(a.repeats):
                for s in range(0, len(kept) - b + 1, b):
                    part = {k: v[s:s + b] for k, v in obs.items()}
                    for merge in ((True, False) if r % 2 else (False, True)):  # alternate the order
                        times[merge].append(timed(visual, part, prev[s:s + b], merge))
            full_ms, merged_ms = np.median(times[False]) * 1e3, np.median(times[True]) * 1e3
            print(f"| {mode} | {b} | {full_ms:.1f} | {merged_ms:.1f} | {full_ms / merged_ms:.2f}x |")


if __name__ == "__main__":
    main()
