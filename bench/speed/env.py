"""Environment steps per second: offline (detections only, with RGB, with RGB + depth) and live.

    python -m bench.speed.env [--sizes 128 300] [--steps 20000] [--observations rgb+depth+detections]
                              [--live-steps 0] [--repeat 3]

Builds one room's cache (Bathroom_01, train split) per size into a temporary data folder, then
steps random actions in one process. Episodes reset when they end (resets are counted as steps'
cost, not as steps). Offline steps with frames read them from the cache (decoding included), so
the frame codec shows here. ``--repeat`` runs each offline case that many times and prints the
best; ``--live-steps 0`` skips the live backend. Pin it to one core: ``taskset -c 1 python ...``.
"""

from __future__ import annotations

import argparse
import tempfile

import gymnasium as gym

import acrg_bullet  # noqa: F401
from acrg_bullet.data.dataset import build_dataset
from acrg_bullet.data.presets import PRESETS, Preset
from acrg_bullet.task.env import ObjectNavEnv
from bench.common import env_steps_per_second, machine, parse_with_smoke

ROOM = "Bathroom_01"
OBSERVATIONS = ("detections", "rgb+detections", "rgb+depth+detections")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="*", default=[128, 300])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--live-steps", type=int, default=300, help="0: skip the live backend")
    ap.add_argument("--observations", nargs="*", default=list(OBSERVATIONS), choices=OBSERVATIONS)
    ap.add_argument("--repeat", type=int, default=1, help="runs per offline case; the best is printed")
    ap.add_argument("--no-gym", action="store_true", help="skip the gym.make wrapper case")
    args = parse_with_smoke(ap, {"sizes": [48], "steps": 2000, "live_steps": 20})
    print(machine())
    print(f"room {ROOM}; random actions; one process\n")
    print(f"{'size':>5} {'backend':<8} {'observations':<24} {'wrapper':<9} {'steps/s':>10}")
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            name = f"bench{size}"
            PRESETS[name] = Preset(name, (ROOM,), size, 1)
            build_dataset(PRESETS[name], override=tmp, renderer="tiny", progress=False)
            for obs in args.observations:
                env = ObjectNavEnv(name, "train", observations=tuple(obs.split("+")), data_dir=tmp)
                n = args.steps if obs == "detections" else args.steps // 10
                best = max(env_steps_per_second(env, n) for _ in range(args.repeat))
                print(f"{size:>5} {'offline':<8} {obs:<24} {'none':<9} {best:>10.0f}")
                env.close()
            if not args.no_gym:
                env = gym.make("acrg_bullet/ObjectNav-v0", preset=name, split="train", observations=("detections",),
                               data_dir=tmp)
                sps = env_steps_per_second(env, args.steps)
                print(f"{size:>5} {'offline':<8} {'detections':<24} {'gym.make':<9} {sps:>10.0f}")
                env.close()
            if args.live_steps:
                env = ObjectNavEnv(name, "train", backend="live", renderer="tiny", data_dir=tmp)
                print(f"{size:>5} {'live':<8} {'rgb+depth+detections':<24} {'none':<9} "
                      f"{env_steps_per_second(env, args.live_steps):>10.1f}")
                env.close()


if __name__ == "__main__":
    main()
