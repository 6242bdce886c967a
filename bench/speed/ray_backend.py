"""A3C over Ray against the local backend on this machine, and where a Ray driver saturates.

Usage: ``python -m bench.speed.ray_backend [--data-dir D --preset mini --features oracle] [--method org]
[--rollouts 12]``.

Prints, in one run:

* the machine;
* training frames per second of four layouts on the same feature store, method and settings
  (``envs`` lockstep envs per worker, 1 thread each, fp32): the local backend in this process
  (1 worker) and as 2 Hogwild processes, and the Ray backend with 1 and 2 rollout actors on a
  local Ray instance. Each rate counts the frames of ``--rollouts`` rollouts after every worker's
  first one, over their wall time; Ray's time to start its instance and actors is printed apart;
* the Ray driver's serial work per update, measured on its own: reading one rollout's
  gradients from the object store (``ray.get``), one SharedAdam step (:func:`apply_gradients`) and putting the
  new weights into the object store (``ray.put``), and the staleness the 2-actor run saw;
* a projection: with ``r`` frames/s per actor (the 2-actor Ray rate / 2) and ``f`` frames per
  rollout, N machines of ``--cores`` actors give ``min(N cores r, f / d)`` frames/s, where ``d``
  is the driver's time per update: past that the driver, not the actors, limits the run.

Without ``--data-dir`` the tiny caches and the test suite's synthetic store are built first (30 s).
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import time
from pathlib import Path

import torch

from agents.config import TrainArgs
from agents.methods.registry import build
from agents.recipe import resolve_recipe
from agents.train.a3c import A3CWorker, apply_gradients, make_optimizer, run_a3c
from bench.common import machine, parse_with_smoke, require, tiny_store

# make bench-smoke builds the tiny caches and synthetic store once and passes them as --data-dir
SMOKE_READS_STORE = True


def fps(args: TrainArgs, rollouts: int, backend: str) -> dict:
    """Frames/s over ``rollouts`` rollouts after each worker's first (the warm-up), on ``backend``."""
    model = build(args.method, args.variant)
    optimizer = make_optimizer(model, set(), args)
    st = {"seen": 0, "t0": None, "frames": 0, "stale": []}
    t_start = time.perf_counter()

    def on_result(s) -> None:
        st["seen"] += 1
        if st["t0"] is None:
            if st["seen"] >= args.workers:
                st["t0"] = time.perf_counter()
                st["startup"] = st["t0"] - t_start
            return
        st["frames"] += s.frames
        if s.staleness is not None:
            st["stale"].append(s.staleness)

    total = args.workers + rollouts
    report = None
    if backend == "ray":
        from agents.train.ray_a3c import run_a3c_ray

        stats = run_a3c_ray(args, model, optimizer, 0, total)
        while True:  # the generator returns the driver's report as its StopIteration value
            try:
                on_result(next(stats))
            except StopIteration as stop:
                report = stop.value
                break
    else:
        for s in run_a3c(args, model, optimizer, 0, total):
            on_result(s)
    wall = time.perf_counter() - st["t0"]
    return {"fps": st["frames"] / wall, "frames_per_rollout": st["frames"] / rollouts, "startup": st["startup"],
            "staleness": (sum(st["stale"]) / len(st["stale"])) if st["stale"] else None,
            "max_staleness": max(st["stale"]) if st["stale"] else None, "report": report}


def driver_seconds(args: TrainArgs, repeats: int = 20) -> dict[str, float]:
    """The driver's serial work per update: ``ray.get`` one gradient set, an optimiser step, ``ray.put`` weights."""
    import ray

    from agents.train.ray_a3c import to_numpy, to_torch

    worker = A3CWorker(args)
    grads = worker.run_rollout(None, 0).gradients[0]
    worker.close()
    model = build(args.method, args.variant)
    optimizer = make_optimizer(model, set(), args)
    out = {"gradient_mb": sum(v.numel() * v.element_size() for v in grads.values()) / 1e6}
    t = time.perf_counter()
    for _ in range(repeats):
        apply_gradients(optimizer, grads)
    out["apply"] = (time.perf_counter() - t) / repeats
    buf = io.BytesIO()
    torch.save(model.state_dict(), buf)
    out["weights_mb"] = buf.tell() / 1e6
    ray.init(num_cpus=1, include_dashboard=False, configure_logging=False)
    try:
        t = time.perf_counter()
        refs = [ray.put(to_numpy(model.state_dict())) for _ in range(repeats)]
        out["put"] = (time.perf_counter() - t) / repeats
        grad_refs = [ray.put(to_numpy(grads)) for _ in range(repeats)]
        t = time.perf_counter()
        for r in grad_refs:
            to_torch(ray.get(r))
        out["get"] = (time.perf_counter() - t) / repeats  # the gradients, as the driver reads them
        del refs, grad_refs
    finally:
        ray.shutdown()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data-dir", default=None, help="cache folder with a feature store (default: build tiny)")
    ap.add_argument("--preset", default="tiny")
    ap.add_argument("--features", default="oracle")
    ap.add_argument("--method", default="org")
    ap.add_argument("--envs", type=int, default=8)
    ap.add_argument("--rollouts", type=int, default=12, help="timed rollouts per layout, after the warm-up ones")
    ap.add_argument("--cores", type=int, default=16, help="actors per machine in the projection")
    opts = parse_with_smoke(ap, {"envs": 2, "rollouts": 1})
    require("ray", "pip install 'acrg-bench[ray]'")
    torch.set_num_threads(1)
    print(machine())
    data = Path(opts.data_dir) if opts.data_dir else tiny_store("acrg-bench-ray-")
    base = resolve_recipe(TrainArgs(method=opts.method, preset=opts.preset, data_dir=str(data), features=opts.features,
                                    device="cpu", threads=1, workers=1, envs=opts.envs, max_steps=50,
                                    critic_warmup=0)).train_args()
    print(f"{opts.method} on {opts.preset}/{opts.features}, {opts.envs} lockstep envs per worker, 1 thread each, "
          f"{opts.rollouts} timed rollouts per layout")
    rows = {}
    for name, backend, workers in (("local, in-process", "local", 1), ("local, 2 Hogwild", "local", 2),
                                   ("ray, 1 actor", "ray", 1), ("ray, 2 actors", "ray", 2)):
        r = fps(dataclasses.replace(base, workers=workers, backend=backend), opts.rollouts, backend)
        rows[name] = r
        extra = ""
        if r["report"] is not None:
            rep = r["report"]
            extra = (f"  staleness mean {r['staleness']:.2f} max {r['max_staleness']}, dropped {rep.dropped}, "
                     f"driver apply {1e3 * rep.apply_seconds / rep.updates:.0f} ms + put "
                     f"{1e3 * rep.put_seconds / rep.updates:.0f} ms per update")
        print(f"  {name:20s} {r['fps']:7.1f} frames/s  ({r['frames_per_rollout']:.0f} frames/rollout, start "
              f"{r['startup']:.1f} s){extra}")
    loc1, ray1 = rows["local, in-process"]["fps"], rows["ray, 1 actor"]["fps"]
    hog2, ray2 = rows["local, 2 Hogwild"]["fps"], rows["ray, 2 actors"]["fps"]
    print(f"ratios: ray/local at 1 worker {ray1 / loc1:.2f}, at 2 workers {ray2 / hog2:.2f}")
    d = driver_seconds(dataclasses.replace(base, workers=1))
    per_update = d["get"] + d["apply"] + d["put"]
    f = rows["ray, 2 actors"]["frames_per_rollout"]
    ceiling = f / per_update
    print(f"driver per update: get gradients {1e3 * d['get']:.1f} ms ({d['gradient_mb']:.1f} MB), apply "
          f"{1e3 * d['apply']:.1f} ms, put weights {1e3 * d['put']:.1f} ms ({d['weights_mb']:.1f} MB): "
          f"{1e3 * per_update:.1f} ms, so at most {1 / per_update:.1f} updates/s = {ceiling:.0f} frames/s")
    r = ray2 / 2
    print(f"projection ({opts.cores} actors per machine at {r:.1f} frames/s each, {f:.0f} frames per update; "
          f"the driver's network sends {d['weights_mb']:.1f} MB of weights and receives {d['gradient_mb']:.1f} MB "
          "per update, not counted):")
    for n in (1, 2, 4, 8, 16, 32):
        actors = n * opts.cores
        print(f"  {n:3d} machines: {min(actors * r, ceiling):8.0f} frames/s"
              + ("  (driver-bound)" if actors * r > ceiling else ""))
    print(f"  the driver saturates at about {ceiling / r:.0f} actors; with full-length rollouts ({opts.envs} envs x 50 "
          f"steps = {50 * opts.envs} frames per update) at about {50 * opts.envs / per_update / r:.0f}")


if __name__ == "__main__":
    main()
