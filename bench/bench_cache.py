"""Offline cache build figures: time and disk per room, peak worker memory, projection for the paper preset.

    python bench/bench_cache.py [--size 300] [--rooms Kitchen_01 LivingRoom_01 Bedroom_01 Bathroom_01] [--renderer tiny]

Builds the rooms' caches in a fresh worker process each (one core), then counts the states of
all 120 rooms (graphs only, cheap) to project the paper preset's build time and disk size.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from common import machine  # noqa: E402

from acrg_bullet.config import ROOM_TYPES, all_room_names  # noqa: E402
from acrg_bullet.data.cache import CacheSettings, build_room_cache  # noqa: E402
from acrg_bullet.roomspec.store import load_spec  # noqa: E402
from acrg_bullet.sim.graph import room_graph  # noqa: E402
from acrg_bullet.sim.world import connect, load_room  # noqa: E402


def _build(args):
    name, size, out, renderer = args
    r = build_room_cache(load_spec(name), Path(out), CacheSettings.for_size(size), renderer)
    r["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return r


def count_states(name: str) -> int:
    import pybullet as p

    client = connect()
    try:
        return room_graph(load_room(load_spec(name), client)).n_states
    finally:
        p.disconnect(client)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=300)
    ap.add_argument("--rooms", nargs="*", default=[f"{t}_01" for t in ROOM_TYPES])
    ap.add_argument("--renderer", default="tiny")
    args = ap.parse_args()
    print(machine())
    print(f"frame size {args.size}, renderer {args.renderer}, one worker process per room (maxtasksperchild=1)")
    rows = []
    with tempfile.TemporaryDirectory() as tmp, mp.get_context("spawn").Pool(1, maxtasksperchild=1) as pool:
        for name in args.rooms:
            rows.append(pool.apply(_build, ((name, args.size, tmp, args.renderer),)))
    print(f"\n{'room':<14} {'states':>7} {'build s':>8} {'states/s':>9} {'MB':>7} {'KB/state':>9} {'peak RSS MB':>12}")
    for r in rows:
        print(f"{r['room']:<14} {r['states']:>7} {r['seconds']:>8.1f} {r['states'] / r['seconds']:>9.1f} "
              f"{r['bytes'] / 1e6:>7.1f} {r['bytes'] / r['states'] / 1e3:>9.2f} {r['peak_rss_mb']:>12.0f}")
    t0 = time.perf_counter()
    total = sum(count_states(n) for n in all_room_names())
    per_state_s = sum(r["seconds"] for r in rows) / sum(r["states"] for r in rows)
    per_state_b = sum(r["bytes"] for r in rows) / sum(r["states"] for r in rows)
    print(f"\npaper preset: {total} states in 120 rooms (counted in {time.perf_counter() - t0:.1f} s)")
    print(f"projection at {args.size} px: {total * per_state_b / 1e9:.1f} GB on disk, "
          f"{total * per_state_s / 3600:.1f} core-hours to build ({per_state_s * 1e3:.1f} ms and "
          f"{per_state_b / 1e3:.1f} KB per state, from the rooms above)")


if __name__ == "__main__":
    main()
