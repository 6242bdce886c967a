"""Frames per second of each rendering backend in a committed room, on one CPU core.

Usage: ``python -m bench.speed.render [--room Kitchen_01] [--frames 100] [--sizes 128 224 300]``.
Each backend renders the same ``--frames`` states (spread over the walkable cells, all headings,
both horizons) after one warm-up frame; the process is pinned to one core first, so the figures
are what one worker of a parallel cache build gets (llvmpipe's threads included).
"""

from __future__ import annotations

import argparse
import os
import time
from importlib.metadata import version

import pybullet as p

from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import Renderer, RendererError, check_frame, view_matrix
from acrg_bullet.sim.world import connect, load_room
from bench.common import machine, parse_with_smoke


def states(room, n: int) -> list[tuple[float, float, int, int]]:
    cells = walkable_cells(room, walk_on_ids(room))
    return [(*cell_xy(cells[(k * 7919) % len(cells)]), 45 * (k % 8), 30 * ((k // 8) % 2)) for k in range(n)]


def bench(room_name: str, backend: str, sizes: list[int], frames: int) -> dict[int, float] | str:
    return render_fps(load_spec(room_name), backend, sizes, frames)


def render_fps(spec, backend: str, sizes: list[int], frames: int) -> dict[int, float] | str:
    """Frames per second of ``backend`` per size over ``frames`` states of ``spec``, or why it is unavailable."""
    client = connect()
    try:
        try:
            renderer = Renderer(client, backend)
        except RendererError as e:
            return str(e)
        room = load_room(spec, client)
        views = [view_matrix(*s) for s in states(room, frames)]
        uids = list(room.uids.values())
        out = {}
        for size in sizes:
            renderer.render(views[0], size)
            start = time.perf_counter()
            got = [renderer.render(v, size) for v in views]
            out[size] = len(views) / (time.perf_counter() - start)
            for f in got:  # checked outside the timing
                check_frame(f, uids)
        renderer.close()
        return out
    finally:
        p.disconnect(client)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--room", default="Kitchen_01")
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 224, 300])
    ap.add_argument("--all-cores", action="store_true", help="do not pin the process to one core")
    args = parse_with_smoke(ap, {"frames": 4, "sizes": [48]})
    if not args.all_cores:
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    print(machine())
    print(f"{len(os.sched_getaffinity(0))} core(s) used, pybullet {version('pybullet')}, room {args.room}, "
          f"{args.frames} states per size")
    print(f"{'backend':8s}" + "".join(f"{s:>10d} px" for s in args.sizes) + "   (frames per second)")
    for backend in ("tiny", "egl"):
        res = bench(args.room, backend, args.sizes, args.frames)
        if isinstance(res, str):
            print(f"{backend:8s} unavailable: {res}")
        else:
            print(f"{backend:8s}" + "".join(f"{res[s]:13.1f}" for s in args.sizes))


if __name__ == "__main__":
    main()
