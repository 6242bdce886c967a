"""Where a state's time goes in ``acrg-bench features``: the SARPN encoder pass, then each detector.

Usage: ``python -m bench.speed.features_split [--checkpoint SARPN.pt] [--detr DETR.pt] [--preset mini]
[--data-dir D] [--room Kitchen_01] [--states 64] [--iters 3] [--threads 1]``.

The steps of :func:`agents.perception.extract.extract_room` for one batch of ``--states`` states of
one room, timed apart: :func:`~agents.perception.extract.encode` (the frames read from the cache,
the encoder and the depth decoder) and ``detect`` of the oracle, the noisy oracle and, with
``--detr``, the learned detector. Printed:
the machine, then milliseconds per state (best of ``--iters``) and each step's share. The share of
the encoder is what several detectors in one pass (``--detector a,b,c``) save on every store after
the first.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.extract import encode, load_perception, make_detector
from bench.common import machine, parse_with_smoke

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


def best_of(iters: int, fn) -> tuple[float, object]:
    times, out = [], None
    for _ in range(iters):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", default="zoo:sarpn-mini", help="a `pretrain depth` SARPN checkpoint or zoo entry")
    p.add_argument("--detr", default=None, help="a `pretrain detector` checkpoint (adds the learned detector)")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--room", default="Kitchen_01")
    p.add_argument("--states", type=int, default=64)
    p.add_argument("--iters", type=int, default=3)
    p.add_argument("--threads", type=int, default=1)
    a = parse_with_smoke(p, {"preset": "tiny", "room": "Bathroom_01", "states": 8, "iters": 1})
    torch.set_num_threads(a.threads)
    root = data_dir(a.data_dir) / get_preset(a.preset).name
    net, _ = load_perception(a.checkpoint)
    net.to(memory_format=torch.channels_last)
    cache = RoomCache(cache_path(root, a.room))
    states = np.arange(min(a.states, cache.graph.n_states))
    print(machine())
    print(f"{len(states)} states of {a.room}, {a.threads} thread(s), best of {a.iters}")

    t_encode, inputs = best_of(a.iters, lambda: encode(net, cache, states, torch.device("cpu"), "off"))
    steps = {"frames, encoder and depth": t_encode}
    detectors = [("oracle", None), ("oracle-noisy", None)] + ([("detr", a.detr)] if a.detr else [])
    for name, ck in detectors:
        det = make_detector(name, 0, ck)
        with torch.no_grad():
            steps[f"detect: {name}"] = best_of(a.iters, lambda: det.detect(inputs))[0]
    total = sum(steps.values())
    for name, t in steps.items():
        print(f"{name:28s} {1000 * t / len(states):8.2f} ms/state  {100 * t / total:5.1f} %")
    cache.close()


if __name__ == "__main__":
    main()
