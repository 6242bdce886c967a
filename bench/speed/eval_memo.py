"""Evaluation with and without the agent's encoder memo (``ModelAgent(memo=...)``, :class:`EncodeMemo`).

Usage: ``python -m bench.speed.eval_memo [--run <run folder> | --method vtnet] [--episodes 48] [--split val]
[--features STORE] [--data-dir D] [--preset mini]``.

The run's ``best.pt`` (VTNet or ACRG) acts greedily on ``--episodes`` episodes of the split, spread
over its rooms, as the trainer's validation does, once with the memo and once without, alternately,
twice each, at one thread. Without ``--run``, an untrained ``--method`` network (seed 0) acts on the
tiny preset's synthetic store (built in a temporary folder unless ``--data-dir``). Printed: the machine,
each pass's seconds, its success / SPL / mean length (the two must agree), the memo's hits and misses,
and the ratio of the mean times.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch

from acrg_bullet.task.evaluate import evaluate
from agents.methods.agent import ModelAgent
from agents.methods.registry import build
from agents.train.navigation_checkpoint import load_checkpoint
from agents.train.rollout import LockstepEnvs
from bench.common import machine, parse_with_smoke, tiny_store

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


def from_run(run: Path) -> tuple[torch.nn.Module, dict[str, str]]:
    """The run's ``best.pt`` network and where it was trained (``preset``, ``data_dir``, ``features``)."""
    config = json.loads((run / "config.json").read_text())
    model = build(config["method"], config["variant"])
    model.load_state_dict(load_checkpoint(run / "best.pt")["state"])
    return model, {k: config[k] for k in ("preset", "data_dir", "features")}


def untrained(method: str, data_dir: str | None) -> tuple[torch.nn.Module, dict[str, str]]:
    """An untrained ``method`` network (seed 0) on the tiny preset's synthetic store."""
    torch.manual_seed(0)
    return build(method), {"preset": "tiny", "data_dir": str(data_dir or tiny_store("acrg-bench-memo-")),
                           "features": "oracle"}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=None, help="a training run folder with best.pt and config.json")
    p.add_argument("--method", default="vtnet", help="without --run: an untrained network of this method")
    p.add_argument("--episodes", type=int, default=48)
    p.add_argument("--split", default="val")
    p.add_argument("--preset", default=None, help="default: the run's (tiny without --run)")
    p.add_argument("--features", default=None, help="default: the run's store")
    p.add_argument("--data-dir", default=None, help="default: the run's")
    p.add_argument("--envs", type=int, default=8, help="lockstep envs (the trainer's val_envs)")
    p.add_argument("--max-steps", type=int, default=None, help="cut episodes here (default: the preset's)")
    a = parse_with_smoke(p, {"episodes": 4, "envs": 2, "max_steps": 10})
    torch.set_num_threads(1)
    model, where = from_run(Path(a.run)) if a.run else untrained(a.method, a.data_dir)
    name = f"{Path(a.run).name} best.pt" if a.run else f"untrained {a.method}"
    envs = LockstepEnvs(a.envs, model.observations, preset=a.preset or where["preset"], split=a.split,
                        data_dir=a.data_dir or where["data_dir"], features=a.features or where["features"],
                        max_steps=a.max_steps)
    episodes = envs.spread(a.episodes)
    vec = envs.vector_env()
    print(machine())
    print(f"torch {torch.__version__}, 1 thread; {name}, {episodes} {a.split} episodes, "
          f"{a.envs} lockstep envs")
    times: dict[bool, list[float]] = {True: [], False: []}
    for memo in (True, False, True, False):
        agent = ModelAgent(model, greedy=True, device="cpu", memo=memo)
        t = time.perf_counter()
        summary = evaluate(vec, agent, episodes)
        times[memo].append(time.perf_counter() - t)
        table = summary.table()["all"]
        length = sum(r.length for r in summary.results) / len(summary.results)
        counts = f", hits {agent.memo.hits}, misses {agent.memo.misses}" if agent.memo is not None else ""
        print(f"memo {'on ' if memo else 'off'}: {times[memo][-1]:6.1f} s, SR {table['SR']:.4f}, "
              f"SPL {table['SPL']:.4f}, mean length {length:.2f}{counts}")
    vec.close()
    on, off = (sum(times[m]) / len(times[m]) for m in (True, False))
    print(f"mean: memo on {on:.1f} s, off {off:.1f} s; off / on = {off / on:.2f}x")


if __name__ == "__main__":
    main()
