"""TinyRenderer frame rate of room set v3 against v4, side by side in one run (issue 41's render goal).

    python -m bench.speed.render_versions [--rooms Kitchen_01 ...] [--sizes 128 300] [--frames 60] [--rounds 5]
                                          [--ref before=COMMIT] [--smoke]

Variants, each in a fresh process per round, interleaved round by round so that load on the core
hits them alike: ``v3`` (the code and rooms of commit cf7a2f9, the last flat-colour room set),
``v4 no culling`` (this checkout with ``Renderer(cull=False)``: today's rendering path without
frustum culling) and ``v4`` (this checkout); ``--ref NAME=COMMIT`` adds any other commit (e.g. main
before the change). Each renders the same ``--frames`` states of its room (cells spread with a
stride prime to their count, all headings, both horizons) after one warm-up frame, then computes
the instance statistics of each frame (the visibility pass of the cache build).

Frame rates are per CPU second of the process (``time.process_time``): on a core shared with other
jobs they stay what the code costs, where wall-clock rates also count the other jobs' turns (also
printed). Pin it to one core: ``OMP_NUM_THREADS=1 taskset -c 1 python -m bench.speed...``.
Ratios are taken within each round (median and range over rounds printed), and between each
variant's best round (other jobs on the core only add time).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path


def worker(argv: list[str]) -> None:
    """In the variant's tree: render and label the frames; print ms per frame (CPU and wall) as JSON."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--room")
    ap.add_argument("--sizes", type=int, nargs="+")
    ap.add_argument("--frames", type=int)
    ap.add_argument("--no-cull", action="store_true")
    a = ap.parse_args(argv)
    import pybullet as p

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
    out = {}
    for size in a.sizes:
        renderer.render(views[0], size)
        c0, t0 = time.process_time(), time.perf_counter()
        frames = [renderer.render(v, size) for v in views]
        c1, t1 = time.process_time(), time.perf_counter()
        for f in frames:
            instance_stats(f, room, ids)
        c2 = time.process_time()
        n = len(views)
        out[size] = {"cpu_ms": 1e3 * (c1 - c0) / n, "wall_ms": 1e3 * (t1 - t0) / n, "vis_ms": 1e3 * (c2 - c1) / n}
    p.disconnect(client)
    print(json.dumps({"frames": out, "bodies": len(room.uids)}))


def variants(refs: list[str], plain: bool = True) -> list[tuple[str, Path, list[str]]]:
    """(name, tree, extra worker arguments) of every variant; v3 is left out with a message where git cannot give it."""
    from bench.speed.trees import ROOT, V3_COMMIT, extract

    out = []
    for name, ref in [("v3", V3_COMMIT)] + [tuple(r.split("=", 1)) for r in refs]:
        try:
            out.append((name, extract(ref), []))
        except RuntimeError as err:
            print(f"{name}: skipped ({err})")
    return out + [("v4 no culling", ROOT, ["--no-cull"])] * plain + [("v4", ROOT, [])]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", nargs="+", default=["Kitchen_01"], help="each measured on its own")
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 300])
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--ref", action="append", default=[], help="NAME=COMMIT: one more variant (repeatable)")
    ap.add_argument("--no-plain", action="store_true", help="leave out the 'v4 no culling' variant")
    from bench.common import machine, parse_with_smoke

    args = parse_with_smoke(ap, {"rooms": ["Bathroom_01"], "sizes": [48], "frames": 4, "rounds": 1})
    from bench.speed.trees import cpu_line, run_worker

    print(machine())
    print(cpu_line())
    print(f"TinyRenderer, {args.frames} states per size, {args.rounds} interleaved rounds, "
          f"fresh process per variant and round; fps per CPU second (wall in brackets)")
    runs = variants(args.ref, plain=not args.no_plain)
    for room in args.rooms:
        got: dict[str, list[dict]] = {name: [] for name, _, _ in runs}
        for _ in range(args.rounds):
            for name, tree, extra in runs:
                res = run_worker(Path(__file__), tree, ["--room", room, "--frames", str(args.frames), "--sizes",
                                                        *map(str, args.sizes), *extra])
                got[name].append(res["frames"])
        print(f"\n{room}")
        report(got, args.sizes)


def report(got: dict[str, list[dict]], sizes: list[int]) -> None:
    """Per variant and size: median fps (CPU and wall), visibility ms; per v4 variant the ratio to v3 per round."""
    for size in sizes:
        s = str(size)
        print(f"{size} px")
        for name, rounds in got.items():
            fps = [1e3 / r[s]["cpu_ms"] for r in rounds]
            wall = [1e3 / r[s]["wall_ms"] for r in rounds]
            vis = statistics.median(r[s]["vis_ms"] for r in rounds)
            line = (f"  {name:15s} {statistics.median(fps):7.1f} fps ({statistics.median(wall):6.1f} wall)"
                    f"  {1e3 / statistics.median(fps):6.2f} ms/frame  visibility {vis:5.2f} ms")
            if "v3" in got and name != "v3":
                ratios = [f / (1e3 / v[s]["cpu_ms"]) for f, v in zip(fps, got["v3"])]
                # other jobs on the core only ever add time: the best rounds are the least disturbed
                best = min(r[s]["cpu_ms"] for r in got["v3"]) / min(r[s]["cpu_ms"] for r in rounds)
                line += (f"   x v3: {statistics.median(ratios):.2f} (rounds {min(ratios):.2f}-{max(ratios):.2f}; "
                         f"best rounds {best:.2f})")
            print(line)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--worker"]:
        worker(sys.argv[2:])
    else:
        main()
