"""Offline cache build figures: time and disk per room, peak worker memory, projection for the paper preset.

    python -m bench.speed.cache [--size 300] [--rooms Kitchen_01 LivingRoom_01 Bedroom_01 Bathroom_01] [--renderer tiny]

Builds the rooms' caches in a fresh worker process each (one core), prints the frame codec and
the bytes per state (RGB and depth frames apart), then counts the states of all 120 rooms (graphs
only, cheap; ``--no-count`` takes the v3 room set's 360,944) to project the paper preset's build
time and disk size. Run it pinned to one core for timings: ``taskset -c 1 python -m bench.speed.cache``.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import resource
import tempfile
import time
from pathlib import Path

import h5py

from acrg_bullet.config import ROOM_TYPES, all_room_names
from acrg_bullet.data.cache import CacheSettings, build_room_cache, cache_path
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.graph import room_graph
from acrg_bullet.sim.world import connect, load_room
from bench.common import machine, parse_with_smoke

PAPER_STATES = 360_944  # states of the paper preset's 120 rooms (v3 room set), for --no-count
FILTER_NAMES = {1: "gzip", 2: "shuffle", 3: "fletcher32", 32001: "blosc", 32004: "lz4", 32015: "zstd"}


def codec(ds: h5py.Dataset) -> str:
    """The filter pipeline of a dataset as written in the file, e.g. ``zstd(9)+fletcher32``."""
    plist = ds.id.get_create_plist()
    out = []
    for i in range(plist.get_nfilters()):
        fid, _, values, _ = plist.get_filter(i)
        name = FILTER_NAMES.get(fid, str(fid))
        out.append(f"{name}({values[0]})" if name in ("gzip", "zstd") and values else name)
    return "+".join(out) or "none"


def _build(args):
    name, size, out, renderer = args
    r = build_room_cache(load_spec(name), Path(out), CacheSettings.for_size(size), renderer)
    use = resource.getrusage(resource.RUSAGE_SELF)  # a fresh worker per room: this room's build (and imports)
    r["peak_rss_mb"] = use.ru_maxrss / 1024
    r["cpu_s"] = use.ru_utime + use.ru_stime  # less sensitive than wall time to other load on the core
    with h5py.File(cache_path(Path(out), name), "r") as f:  # the cache module has registered the filters
        r["codec"] = {k: codec(f[f"frames/{k}"]) for k in ("rgb", "depth")}
        r["frame_bytes"] = {k: f[f"frames/{k}"].id.get_storage_size() for k in ("rgb", "depth")}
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
    ap.add_argument("--no-count", action="store_true", help=f"take {PAPER_STATES} states instead of counting")
    ap.add_argument("--out", help="build the caches into this folder and keep them (default: a temporary one)")
    ap.add_argument("--json", help="also write the rows and the projection to this file")
    args = parse_with_smoke(ap, {"size": 48, "rooms": ["Bathroom_01"], "no_count": True})
    print(machine())
    print(f"frame size {args.size}, renderer {args.renderer}, one worker process per room (maxtasksperchild=1)")
    rows = []
    with tempfile.TemporaryDirectory() as tmp, mp.get_context("spawn").Pool(1, maxtasksperchild=1) as pool:
        for name in args.rooms:
            if args.out:
                for old in (cache_path(Path(args.out), name), cache_path(Path(args.out), name).with_suffix(".h5.part")):
                    old.unlink(missing_ok=True)  # build from scratch, never reuse or resume
            rows.append(pool.apply(_build, ((name, args.size, args.out or tmp, args.renderer),)))
    codecs = sorted({f"rgb {r['codec']['rgb']}, depth {r['codec']['depth']}" for r in rows})
    print(f"frame codec: {'; '.join(codecs)}")
    print(f"\n{'room':<14} {'states':>7} {'build s':>8} {'CPU s':>7} {'states/s':>9} {'MB':>7} {'KB/state':>9} "
          f"{'RGB KB':>7} {'depth KB':>8} {'peak RSS MB':>12}")
    for r in rows:
        n, fb = r["states"], r["frame_bytes"]
        print(f"{r['room']:<14} {n:>7} {r['seconds']:>8.1f} {r['cpu_s']:>7.1f} {n / r['seconds']:>9.1f} "
              f"{r['bytes'] / 1e6:>7.1f} "
              f"{r['bytes'] / n / 1e3:>9.2f} {fb['rgb'] / n / 1e3:>7.2f} {fb['depth'] / n / 1e3:>8.2f} "
              f"{r['peak_rss_mb']:>12.0f}")
    if args.no_count:
        total = PAPER_STATES
        print(f"\npaper preset: {total} states in 120 rooms (not counted)")
    else:
        t0 = time.perf_counter()
        total = sum(count_states(n) for n in all_room_names())
        print(f"\npaper preset: {total} states in 120 rooms (counted in {time.perf_counter() - t0:.1f} s)")
    states = sum(r["states"] for r in rows)
    per_state_s = sum(r["seconds"] for r in rows) / states
    per_state_b = sum(r["bytes"] for r in rows) / states
    print(f"projection at {args.size} px with {codecs[0] if len(codecs) == 1 else 'the codecs above'}: "
          f"{total * per_state_b / 1e9:.2f} GB on disk, {total * per_state_s / 3600:.1f} core-hours to build "
          f"({per_state_s * 1e3:.1f} ms and {per_state_b / 1e3:.2f} KB per state, from the rooms above)")
    if args.json:
        Path(args.json).write_text(json.dumps({"size": args.size, "renderer": args.renderer, "rows": rows,
                                               "paper_states": total, "gb": total * per_state_b / 1e9,
                                               "core_hours": total * per_state_s / 3600}, indent=1) + "\n")


if __name__ == "__main__":
    main()
