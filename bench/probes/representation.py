"""What a trained agent's visual representation knows: linear probes on its per-step output.

Usage: ``python -m bench.probes.representation --preset mini [--features STORE] RUN_OR_CHECKPOINT_OR_ZOO...
[--states 3000]``.

For each checkpoint (a run folder means its ``best.pt``), the visual part runs on states of the
preset's train rooms (fit) and val rooms (measured), with the previous action MoveAhead and a
target the room has, and a logistic probe (full batch L-BFGS on standardised features, L2) is
fitted per question:

* ``blocked``: does MoveAhead fail from this state (a wall or furniture ahead)? The state graph's
  ``failed`` table; the base rate is printed beside it.
* ``expert``: the expert's first action towards the target (the path table), 6-way.
* ``target side``: where the target's most confident detection row lies: none, the left, middle or right
  third of the frame (by its box centre), 4-way: what the representation keeps of the target's box.

Two inputs without a trained network are probed the same way, as references: the ResNet map
(mean over the 7 x 7 positions, 512-d: what the frame gives a linear reader) and the detection
rows alone (the target's top row as bc reads it, ``target_summary``: present, score, box; 6-d).
Prints the machine and a table of val accuracy per checkpoint and question. About 1-2 minutes per
checkpoint at 3,000 states.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from acrg_bullet.config import ACTIONS, TARGET_CATEGORIES
from acrg_bullet.data.presets import data_dir as default_data_dir
from agents.methods.agent import obs_to_tensors
from agents.methods.reactive import target_summary
from agents.methods.registry import build
from agents.train.navigation_checkpoint import load_model
from agents.train.rollout import LockstepEnvs
from bench.common import machine

MOVE_AHEAD = ACTIONS.index("MoveAhead")
OBS = ("resnet", "detr", "detr_depth", "org")  # what ACRG, VTNet and ORG read


def sample(envs: LockstepEnvs, n: int, seed: int) -> list[tuple[str, int, np.ndarray, np.ndarray, np.ndarray]]:
    """Per room: (room, target index, states, blocked, expert action), ``n`` (state, target) pairs in all."""
    rng = np.random.default_rng(seed)
    rooms = list(envs.base.rooms.items())
    out = []
    for name, room in rooms:
        cache = room.cache
        for j, cat in enumerate(cache.categories):
            ok = np.flatnonzero(np.asarray(cache.actions)[:, j] >= 0)
            k = max(1, n // (len(rooms) * len(cache.categories)))
            states = np.sort(rng.choice(ok, size=min(k, len(ok)), replace=False))
            out.append((name, TARGET_CATEGORIES.index(cat), states,
                        cache.graph.failed[states, MOVE_AHEAD].astype(np.int64),
                        np.asarray(cache.actions)[states, j].astype(np.int64)))
    return out


def target_side(envs: LockstepEnvs, pairs: list) -> np.ndarray:
    """Per sampled pair: 0 where no detection row has the target's label, else 1-3 for the left, middle or right
    third of the frame holding the centre of the target's most confident row."""
    out = []
    for room, target, states, _, _ in pairs:
        detr = torch.as_tensor(envs.observe(room, target, states)["detr"]).float()
        s = target_summary(detr, torch.full((len(states),), target))  # [present, score, x1, y1, x2, y2]
        centre = ((s[:, 2] + s[:, 4]) / 2).numpy()
        out.append(np.where(s[:, 0].numpy() > 0, 1 + np.clip((centre * 3).astype(np.int64), 0, 2), 0))
    return np.concatenate(out)


@torch.no_grad()
def features(model: torch.nn.Module | None, envs: LockstepEnvs, pairs: list, kind: str) -> np.ndarray:
    """Per sampled pair, the probed vector: the model's visual output, or a reference input (``kind``)."""
    prev = torch.zeros(1, len(ACTIONS))
    prev[0, MOVE_AHEAD] = 1.0
    chunks = []
    for room, target, states, _, _ in pairs:
        obs = envs.observe(room, target, states)
        if kind == "resnet":
            chunks.append(obs["resnet"].astype(np.float32).mean((2, 3)))
        elif kind == "detections":  # bc's reading of the rows (agents.methods.reactive)
            chunks.append(target_summary(torch.as_tensor(obs["detr"]).float(), torch.as_tensor(obs["target"])).numpy())
        else:
            t = obs_to_tensors(obs, model.observations, "cpu")
            chunks.append(model.visual(t, prev.expand(len(states), -1)).float().numpy())
    return np.concatenate(chunks)


def probe(x_fit: np.ndarray, y_fit: np.ndarray, x_val: np.ndarray, y_val: np.ndarray, l2: float = 1e-3) -> float:
    """Val accuracy of a multinomial logistic regression fitted on (x_fit, y_fit)."""
    mu, sd = x_fit.mean(0), x_fit.std(0) + 1e-6
    a = torch.as_tensor((x_fit - mu) / sd, dtype=torch.float32)
    b = torch.as_tensor((x_val - mu) / sd, dtype=torch.float32)
    y = torch.as_tensor(y_fit)
    classes = int(max(y_fit.max(), y_val.max())) + 1
    lin = torch.nn.Linear(a.shape[1], classes)
    opt = torch.optim.LBFGS(lin.parameters(), max_iter=200, line_search_fn="strong_wolfe")

    def closure():
        opt.zero_grad()
        loss = torch.nn.functional.cross_entropy(lin(a), y) + l2 * lin.weight.pow(2).sum()
        loss.backward()
        return loss

    opt.step(closure)
    with torch.no_grad():
        return float((lin(b).argmax(1).numpy() == y_val).mean())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoints", nargs="*", help="run folders (their best.pt), checkpoint files, or "
                   "init:METHOD[:VARIANT] for an untrained network (seed 0)")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--features", default="oracle")
    p.add_argument("--states", type=int, default=3000, help="(state, target) pairs per split")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    torch.set_num_threads(1)
    print(machine())
    data = a.data_dir or str(default_data_dir())
    fit_envs = LockstepEnvs(1, OBS, preset=a.preset, split="train", data_dir=data, features=a.features)
    val_envs = LockstepEnvs(1, OBS, preset=a.preset, split="val", data_dir=data, features=a.features)
    fit, val = sample(fit_envs, a.states, a.seed), sample(val_envs, a.states, a.seed + 1)
    labels = {q: (np.concatenate([t[i] for t in fit]), np.concatenate([t[i] for t in val]))
              for q, i in (("blocked", 3), ("expert", 4))}
    labels["target side"] = (target_side(fit_envs, fit), target_side(val_envs, val))
    rows = [("base rate (majority class)", {q: float(np.mean(v == np.bincount(f).argmax()))
                                            for q, (f, v) in labels.items()})]
    probes: list[tuple[str, torch.nn.Module | None, str]] = [("ResNet map, mean over 7x7 (512)", None, "resnet"),
                                                            ("detection rows summary (6)", None, "detections")]
    for c in a.checkpoints:
        if c.startswith("init:"):
            method, _, variant = c[5:].partition(":")
            torch.manual_seed(0)
            probes.append((f"{variant or method}, untrained", build(method, variant or None).eval(), "model"))
            continue
        path = c if c.startswith("zoo:") else Path(c) / "best.pt" if Path(c).is_dir() else Path(c)
        model, _ = load_model(path)
        probes.append((str(path), model, "model"))
    for name, model, kind in probes:
        xf, xv = features(model, fit_envs, fit, kind), features(model, val_envs, val, kind)
        rows.append((name, {q: probe(xf, f, xv, v) for q, (f, v) in labels.items()}))
        print(f"  probed {name}: {xf.shape[1]} dims, " + ", ".join(f"{q} {acc:.3f}" for q, acc in rows[-1][1].items()),
              flush=True)
    n_fit, n_val = len(labels["blocked"][0]), len(labels["blocked"][1])
    print(f"\nval accuracy of linear probes ({a.preset}: fitted on {n_fit} train-room pairs, "
          f"measured on {n_val} val-room pairs; previous action MoveAhead)")
    print("| input | blocked (MoveAhead fails) | expert action | target side |\n|---|---|---|---|")
    for name, acc in rows:
        print(f"| {name} | {acc['blocked']:.3f} | {acc['expert']:.3f} | {acc['target side']:.3f} |")


if __name__ == "__main__":
    main()
