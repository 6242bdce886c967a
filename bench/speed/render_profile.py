"""Where a TinyRenderer frame's time goes, by stage, from a ``perf`` profile of the render loop alone.

    python -m bench.speed.render_profile [--ref v3=cf7a2f9] [--room Kitchen_01] [--size 128] [--frames 200]
                                         [--no-cull] [--env] [--smoke]

Runs the same loop as ``bench.speed.render_versions`` (load the room, render ``--frames`` states, then
the instance statistics of each) in the tree of ``--ref`` (default: this checkout) under
``perf record``, sampling only the loop (perf's control FIFO is enabled around it), then sorts the
samples of TinyRenderer's functions into stages (the symbol lists of :data:`STAGES`) and prints the
CPU milliseconds per frame of each. ``--env`` profiles live env steps instead (``--frames`` of
them, RGB, depth and detections, the room's cache built first). Needs Linux ``perf`` (PyBullet's
wheel keeps its symbols).
Pin it to one core: ``OMP_NUM_THREADS=1 taskset -c 1 python -m bench.speed.render_profile``.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HZ = 2000  # perf samples per CPU second
STAGES = (  # stage, symbols (regular expressions over perf's symbol names)
    ("vertex stage (per triangle of every visual)",
     r"Shader::vertex|Model::normal|Model::uv$|Model::vert|TinyRenderer::renderObject$|operator\*<4ul, 4ul"),
    ("rasterizer (per pixel of each triangle's box)",
     r"barycentric|TinyRender::triangle$|triangleClipped|vec<2ul, float>::vec<int>"),
    ("fragments (shading, texture lookups)", r"Shader::fragment|powf|TGAImage::get|Model::diffuse|Model::specular"),
    ("frame buffers (clear, flip, copy out)",
     r"copyCameraImageData|VisualShapeConverter::render$|memmove|memset|processCamera|TGAImage::set|PhysicsDirect"),
    ("colour changes (culling)", r"changeRGBAColor|processChangeVisualShape|processRequestActualState"),
)


def worker(argv: list[str]) -> None:
    """In the tree: the render loop, with perf sampling switched on around it when ``PERF_CTL`` is set."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--room")
    ap.add_argument("--size", type=int)
    ap.add_argument("--frames", type=int)
    ap.add_argument("--no-cull", action="store_true")
    ap.add_argument("--env", action="store_true")
    a = ap.parse_args(argv)
    if a.env:
        return env_worker(a.room, a.size, a.frames)
    from acrg_bullet.roomspec.store import load_spec
    from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
    from acrg_bullet.sim.render import Renderer, view_matrix
    from acrg_bullet.sim.visibility import instance_ids, instance_stats
    from acrg_bullet.sim.world import connect, load_room

    client = connect()
    renderer = Renderer(client, "tiny", cull=False) if a.no_cull else Renderer(client, "tiny")
    room = load_room(load_spec(a.room), client)
    cells = walkable_cells(room, walk_on_ids(room))
    views = [view_matrix(*cell_xy(cells[(k * 7919) % len(cells)]), 45 * (k % 8), 30 * ((k // 8) % 2))
             for k in range(a.frames)]
    ids = instance_ids(room)
    renderer.render(views[0], a.size)
    _perf("enable")
    c0 = time.process_time()
    for v in views:
        instance_stats(renderer.render(v, a.size), room, ids)
    cpu = time.process_time() - c0
    _perf("disable")
    print(f'{{"cpu_ms": {1e3 * cpu / len(views)}}}')


def env_worker(room: str, size: int, steps: int) -> None:
    """The live env's steps (RGB, depth, detections; its cache built first, outside the sampling)."""
    import tempfile

    import numpy as np

    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import PRESETS, Preset
    from acrg_bullet.task.env import ObjectNavEnv

    with tempfile.TemporaryDirectory(prefix="acrg-bench-profile-") as data:
        PRESETS["profile"] = Preset("profile", (room,), size, 1)
        build_dataset(PRESETS["profile"], override=data, renderer="tiny", progress=False)
        env = ObjectNavEnv("profile", "train", backend="live", renderer="tiny", data_dir=data)
        env.reset(seed=0)
        env.step(1)  # loads the room
        _perf("enable")
        c0 = time.process_time()
        for a in np.random.default_rng(0).integers(0, 5, steps):
            _, _, term, trunc, _ = env.step(int(a))
            if term or trunc:
                env.reset()
        cpu = time.process_time() - c0
        _perf("disable")
        env.close()
    print(f'{{"cpu_ms": {1e3 * cpu / steps}}}')


def _perf(command: str) -> None:
    if os.environ.get("PERF_CTL"):
        with open(os.environ["PERF_CTL"], "w") as f:
            f.write(command + "\n")
        with open(os.environ["PERF_ACK"]) as f:
            f.read(5)


def stages(data: Path, frames: int) -> list[tuple[str, float]]:
    """CPU ms per frame of each stage (and of the rest: Python, NumPy, the kernel) in a perf.data file."""
    report = subprocess.run(["perf", "report", "-i", str(data), "-n", "--sort", "symbol", "--stdio"],
                            capture_output=True, text=True, check=True).stdout
    ms = {name: 0.0 for name, _ in STAGES} | {"Python, NumPy and the rest": 0.0}
    for line in report.splitlines():
        m = re.match(r"\s+[\d.]+%\s+(\d+)\s+\[.\]\s+(.*?)\s{2,}", line)
        if not m:
            continue
        name = next((n for n, rx in STAGES if re.search(rx, m.group(2))), "Python, NumPy and the rest")
        ms[name] += 1e3 * int(m.group(1)) / HZ / frames
    return list(ms.items())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ref", help="NAME=COMMIT whose tree to profile (default: this checkout)")
    ap.add_argument("--room", default="Kitchen_01")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--no-cull", action="store_true")
    ap.add_argument("--env", action="store_true", help="profile live env steps (RGB, depth, detections) instead")
    from bench.common import SKIP, machine, parse_with_smoke

    args = parse_with_smoke(ap, {"room": "Bathroom_01", "size": 48, "frames": 10})
    from bench.speed.trees import ROOT, cpu_line, extract

    print(machine())
    print(cpu_line())
    name, tree = ("this checkout", ROOT) if not args.ref else (args.ref.split("=")[0], extract(args.ref.split("=")[-1]))
    worker_args = ["--room", args.room, "--size", str(args.size), "--frames", str(args.frames)]
    worker_args += ["--no-cull"] if args.no_cull else []
    worker_args += ["--env"] if args.env else []
    if shutil.which("perf") is None:
        print("skipped: perf is not installed (apt-get install linux-perf)", flush=True)
        raise SystemExit(SKIP)
    with tempfile.TemporaryDirectory(prefix="acrg-bench-perf-") as tmp:
        ctl, ack, data = Path(tmp) / "ctl", Path(tmp) / "ack", Path(tmp) / "perf.data"
        os.mkfifo(ctl)
        os.mkfifo(ack)
        env = {k: v for k, v in os.environ.items() if not k.startswith("ACRG_")}
        env.update(PYTHONPATH=str(tree), PERF_CTL=str(ctl), PERF_ACK=str(ack))
        out = subprocess.run(["perf", "record", "-F", str(HZ), "-D", "-1", "--control", f"fifo:{ctl},{ack}",
                              "-o", str(data), sys.executable, __file__, "--worker", *worker_args],
                             cwd=tree, env=env, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"perf record failed:\n{out.stderr[-2000:]}")
        cpu_ms = float(re.findall(r'"cpu_ms": ([\d.e+-]+)', out.stdout)[-1])
        what = "live env steps (RGB, depth, detections)" if args.env else "frames (render and instance statistics)"
        print(f"{name}: {args.room} at {args.size} px, {args.frames} {what}{' (no culling)' * args.no_cull}: "
              f"{cpu_ms:.2f} CPU ms each")
        for stage, ms in stages(data, args.frames):
            print(f"  {stage:48s} {ms:6.2f} ms")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--worker"]:
        worker(sys.argv[2:])
    else:
        main()
