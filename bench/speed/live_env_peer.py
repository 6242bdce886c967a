"""Live env steps per second at 128 px beside Farama MiniWorld's, side by side on one core (issue 41's env goal).

    python -m bench.speed.live_env_peer [--steps 300] [--rounds 5] [--size 128] [--ref before=COMMIT] [--smoke]

Ours: ``ObjectNavEnv(backend="live")`` in Bathroom_01 (train split, as ``bench/speed/env.py``), with
RGB, depth and detections, so every step renders a frame with TinyRenderer and labels it; its cache
is built first in a temporary folder. The peer: ``MiniWorld-OneRoom-v0`` with ``obs_width`` and
``obs_height`` at the same size, headless (pyglet's EGL), RGB only. Both take random actions and
reset when an episode ends. Each variant runs in a fresh process per round, interleaved round by
round; ``--ref NAME=COMMIT`` adds our env as of another commit. Rates are steps per CPU second of the
process (llvmpipe's threads included), wall-clock rates in brackets.

MiniWorld is no dependency: without it (``pip install miniworld``) the benchmark is skipped with a
message (exit 77, :data:`bench.common.SKIP`), so CI's smoke run, which has no MiniWorld, skips it;
``--smoke`` runs a few steps of each. Pin it to one core: ``OMP_NUM_THREADS=1 taskset -c 1 python -m bench.speed...``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOM = "Bathroom_01"


def _rates(step, reset, actions) -> dict:
    reset()
    c0, t0 = time.process_time(), time.perf_counter()
    for a in actions:
        if step(int(a)):
            reset()
    return {"cpu": len(actions) / (time.process_time() - c0), "wall": len(actions) / (time.perf_counter() - t0)}


def ours(size: int, steps: int, data: str) -> dict:
    """Steps per second of the live env (cache built into ``data`` on first use)."""
    import numpy as np

    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import PRESETS, Preset
    from acrg_bullet.task.env import ObjectNavEnv

    name = f"peer{size}"
    PRESETS[name] = Preset(name, (ROOM,), size, 1)
    build_dataset(PRESETS[name], override=data, renderer="tiny", progress=False)
    env = ObjectNavEnv(name, "train", backend="live", renderer="tiny", data_dir=data,
                       observations=("rgb", "depth", "detections"))

    def step(a: int) -> bool:
        _, _, term, trunc, _ = env.step(a)
        return term or trunc

    env.reset(seed=0)
    for a in np.random.default_rng(1).integers(0, 5, 10):  # loads the room, warms up
        if step(int(a)):
            env.reset()
    out = _rates(step, lambda: env.reset(seed=0), np.random.default_rng(0).integers(0, 5, steps))
    env.close()
    return out


def peer(size: int, steps: int) -> dict:
    """Steps per second of MiniWorld-OneRoom-v0, headless; ``{"skipped": why}`` without MiniWorld."""
    try:
        import pyglet

        pyglet.options["headless"] = True
        import gymnasium as gym
        import miniworld  # noqa: F401  (registers the envs)
    except ImportError as err:
        return {"skipped": f"MiniWorld is not installed ({err}); `pip install miniworld` to run the peer"}
    import numpy as np

    env = gym.make("MiniWorld-OneRoom-v0", obs_width=size, obs_height=size)

    def step(a: int) -> bool:
        _, _, term, trunc, _ = env.step(a)
        return term or trunc

    env.reset(seed=0)
    for a in np.random.default_rng(1).integers(0, env.action_space.n, 10):
        if step(int(a)):
            env.reset()
    out = _rates(step, lambda: env.reset(seed=0), np.random.default_rng(0).integers(0, env.action_space.n, steps))
    from pyglet import gl

    out["gl"] = gl.gl_info.get_renderer()
    env.close()
    return out


def worker(argv: list[str]) -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--which", choices=["ours", "peer"])
    ap.add_argument("--size", type=int)
    ap.add_argument("--steps", type=int)
    ap.add_argument("--data")
    a = ap.parse_args(argv)
    print(json.dumps(ours(a.size, a.steps, a.data) if a.which == "ours" else peer(a.size, a.steps)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--ref", action="append", default=[], help="NAME=COMMIT: our env as of another commit")
    import tempfile

    from bench.common import machine, parse_with_smoke, require

    args = parse_with_smoke(ap, {"steps": 20, "rounds": 1})
    require("miniworld", "pip install miniworld")  # the peer is the point: without it, skipped (exit 77)
    from bench.speed.trees import ROOT, cpu_line, extract, run_worker

    print(machine())
    print(cpu_line())
    print(f"{args.size} px, random actions, {args.steps} steps per round, {args.rounds} interleaved rounds; "
          f"ours: live {ROOM}, rgb+depth+detections (TinyRenderer); peer: MiniWorld-OneRoom-v0, rgb")
    runs = [(f"ours {n}", extract(ref), "ours") for n, ref in (r.split("=", 1) for r in args.ref)]
    runs += [("ours", ROOT, "ours"), ("MiniWorld", ROOT, "peer")]
    got: dict[str, list[dict]] = {name: [] for name, _, _ in runs}
    with tempfile.TemporaryDirectory(prefix="acrg-bench-peer-") as tmp:
        for _ in range(args.rounds):
            for name, tree, which in runs:
                data = Path(tmp) / name.replace(" ", "_")
                got[name].append(run_worker(Path(__file__), tree, ["--which", which, "--size", str(args.size),
                                                                   "--steps", str(args.steps), "--data", str(data)]))
    report(got)


def report(got: dict[str, list[dict]]) -> None:
    peer_runs = got["MiniWorld"]
    if "skipped" in peer_runs[0]:
        print(f"  MiniWorld: skipped: {peer_runs[0]['skipped']}")
    else:
        print(f"  MiniWorld renders with {peer_runs[0]['gl']}")
    for name, runs in got.items():
        if "skipped" in runs[0]:
            continue
        cpu = [r["cpu"] for r in runs]
        line = (f"  {name:12s} {statistics.median(cpu):7.1f} steps/s per core "
                f"({statistics.median(r['wall'] for r in runs):6.1f} wall)")
        if name != "MiniWorld" and "skipped" not in peer_runs[0]:
            ratios = [c / m["cpu"] for c, m in zip(cpu, peer_runs)]
            line += f"   x MiniWorld: {statistics.median(ratios):.2f} (rounds {min(ratios):.2f}-{max(ratios):.2f})"
        print(line)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--worker"]:
        worker(sys.argv[2:])
    else:
        main()
