"""Env steps per second served from a feature store, and the microseconds of one per-state read.

    python -m bench.speed.features_env [--data-dir DIR --preset tiny] [--room Bathroom_01] [--steps 20000]
                                       [--store NAME] [--repeat 3] [--all-cores]

Without ``--store`` a synthetic store of the paper's shapes is written for one room (``resnet``
float16 [512, 7, 7]; ``detr`` float32 rows of 264 columns, 0-20 per state, padded to 100 with the
"no object" row; ``org`` float32 rows of 518 columns in 22 per-category slots) into a temporary
folder, next to the room's cache: the cache is linked from ``--data-dir`` if it has one, otherwise
built there (TinyRenderer, a few seconds). ``--store NAME`` benchmarks an existing store of
``--data-dir`` instead. ``get`` is timed over random states (``getter(name)``: a view for dense
arrays; ``copy=True``: what the env serves), ``get_batch`` over batches of 64. The env steps random
actions at batch 1 in one process (resets counted as cost, not as steps). Every figure is the best
of ``--repeat`` runs. Pinned to one core unless ``--all-cores``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.dataset import build_dataset
from acrg_bullet.data.features import FeatureSpec, FeatureStore, FeatureWriter, store_folder
from acrg_bullet.data.presets import PRESETS, Preset, get_preset
from acrg_bullet.task.env import ObjectNavEnv
from bench.common import env_steps_per_second, machine, parse_with_smoke

DETR_PAD = np.zeros(264, np.float32)
DETR_PAD[257] = 23  # label 23: no object
SPECS = [FeatureSpec("resnet", "dense", "float16", (512, 7, 7)),
         FeatureSpec("detr", "rows", "float32", (264,), max_rows=100, pad=DETR_PAD),
         FeatureSpec("org", "rows", "float32", (518,), max_rows=22)]
BLOCK = 64

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


def synthetic_store(folder: Path, cache: RoomCache) -> None:
    """Random arrays of the paper's shapes for every state of ``cache``'s room."""
    n, rng = cache.graph.n_states, np.random.default_rng(0)
    with FeatureWriter(folder, n, SPECS, {"cache": cache.content_stamp, "detector": "synthetic"}) as w:
        for start in range(0, n, BLOCK):
            states = list(range(start, min(start + BLOCK, n)))
            detr, org = [], []
            for _ in states:
                d = rng.standard_normal((int(rng.integers(0, 21)), 264)).astype(np.float32)
                d[:, 257] = rng.integers(1, 23, len(d))
                detr.append(d)
                slots = np.sort(rng.choice(22, int(rng.integers(0, 8)), replace=False))
                org.append((rng.standard_normal((len(slots), 518)).astype(np.float32), slots))
            w.write(states, {"resnet": rng.standard_normal((len(states), 512, 7, 7)).astype(np.float16)},
                    {"detr": detr, "org": org})
        w.finish()


def get_us(fn, states: list[int], repeat: int) -> float:
    """Microseconds per call of ``fn(state)`` over ``states``, the best of ``repeat`` passes.

    A warm-up pass first touches every page, so the figure leaves out the one page fault per
    page and process that a memory map costs on first use.
    """
    for s in states:
        fn(s)
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for s in states:
            fn(s)
        best = min(best, time.perf_counter() - t0)
    return best / len(states) * 1e6


def prepare(args, tmp: Path) -> tuple[Path, str, str]:
    """The data folder, preset and store to benchmark (a synthetic store unless ``--store``)."""
    if args.store:
        return Path(args.data_dir), args.preset, args.store
    preset = get_preset(args.preset)
    root = tmp / preset.name
    root.mkdir()
    source = cache_path(Path(args.data_dir) / preset.name, args.room) if args.data_dir else None
    if source is not None and source.exists():
        cache_path(root, args.room).symlink_to(source)
    else:
        name = "benchfeatures"
        PRESETS[name] = Preset(name, (args.room,), preset.size, 1)
        print(f"building the cache of {args.room} (TinyRenderer, {preset.size} px) ...", flush=True)
        build_dataset(PRESETS[name], override=tmp, renderer="tiny", progress=False)
        preset, root = PRESETS[name], tmp / name
    with RoomCache(cache_path(root, args.room)) as cache:
        t0 = time.perf_counter()
        synthetic_store(store_folder(root, "synthetic", args.room), cache)
        print(f"wrote a synthetic store for {cache.graph.n_states} states in {time.perf_counter() - t0:.1f} s")
    return tmp, preset.name, "synthetic"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data-dir", default=None, help="a data folder whose cache of --room is reused")
    ap.add_argument("--preset", default="tiny")
    ap.add_argument("--room", default="Bathroom_01", help="a train room of the preset")
    ap.add_argument("--store", default=None, help="an existing store of --data-dir (default: a synthetic one)")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=3, help="runs per figure; the best is printed")
    ap.add_argument("--all-cores", action="store_true", help="do not pin the process to one core")
    args = parse_with_smoke(ap, {"steps": 1000, "repeat": 1})
    if not args.all_cores:
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print(machine())
    print(f"{len(os.sched_getaffinity(0))} core(s) used")
    with tempfile.TemporaryDirectory() as tmp:
        data, preset, store_name = prepare(args, Path(tmp))
        store = FeatureStore(store_folder(data / preset, store_name, args.room))
        sizes = ", ".join(f"{n} {store.dtype(n)} {list(store.space_shape(n))}" for n in store.names)
        disk = sum(f.stat().st_size for f in store.folder.iterdir())
        print(f"store {store_name}, room {args.room}, {store.n_states} states: {sizes}; "
              f"{disk / store.n_states / 1024:.1f} KiB per state on disk\n")
        states = np.random.default_rng(1).integers(0, store.n_states, 5000).tolist()
        print(f"{'array':<10} {'get us':>8} {'get copy us':>12} {'batch-64 us/state':>18}")
        batches = np.random.default_rng(2).integers(0, store.n_states, (100, 64))
        for name in store.names:
            per_state = get_us(lambda b, name=name: store.get_batch(name, b), list(batches), args.repeat) / 64
            print(f"{name:<10} {get_us(store.getter(name), states, args.repeat):>8.2f} "
                  f"{get_us(store.getter(name, copy=True), states, args.repeat):>12.2f} {per_state:>18.2f}")
        print(f"\n{'observations':<32} {'steps/s':>10}   ({args.steps} random steps, batch 1, best of {args.repeat})")
        for obs in [("target",), ("target", "resnet"), ("target", "resnet", "detr"),
                    ("target", "resnet", "detr", "org")]:
            obs = tuple(o for o in obs if o == "target" or o in store.names)
            env = ObjectNavEnv(preset, "train", data_dir=data, rooms=[args.room], features=store_name,
                               observations=obs)
            best = max(env_steps_per_second(env, args.steps) for _ in range(args.repeat))
            print(f"{'+'.join(obs):<32} {best:>10.0f}")
            env.close()


if __name__ == "__main__":
    main()
