"""Every target category of every room reachable? Builds low-resolution caches of the rooms and reports.

    python -m bench.probes.reachability [--size 64] [--workers 2] [--rooms ...]

A category with no reachable state where it is visible (or unreachable from most states) is a
generator bug. The visibility rule scales its pixel threshold with the frame size, so a low
resolution is a fast approximation of the paper preset's 300 px, not a substitute.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from acrg_bullet.data.cache import CacheSettings, build_caches
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.scenes.build import resolve_rooms
from bench.common import machine


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=64)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--rooms", nargs="*")
    args = ap.parse_args()
    print(machine())
    specs = [load_spec(r) for r in resolve_rooms(args.rooms)]
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        results = build_caches(specs, Path(tmp), CacheSettings.for_size(args.size), args.workers, "tiny", False)
    states = sum(r["states"] for r in results)
    print(f"{len(results)} rooms, {states} states at {args.size} px in {time.perf_counter() - t0:.0f} s "
          f"with {args.workers} workers")
    warnings = [w for r in results for w in r["warnings"]]
    print(f"rooms with a category unreachable or never visible: {len({w.split(':')[0] for w in warnings})}")
    for w in warnings:
        print(f"  {w}")


if __name__ == "__main__":
    main()
