"""Room generation figures: time per room, rejections, and per room type the room contents.

    python -m bench.speed.generation [--rooms Kitchen Bathroom_03 ...] [--workers 2]

Regenerates the chosen rooms (all 120 by default) into a temporary folder, checks they are
byte-identical to the committed specs, and prints the table.
"""

from __future__ import annotations

import argparse
import collections
import re
import tempfile
import time
from pathlib import Path

import numpy as np

from acrg_bullet.config import ROOM_TYPES, TARGETS_BY_ROOM_TYPE
from acrg_bullet.roomspec.store import scenes_dir
from acrg_bullet.scenes.build import build_specs, resolve_rooms
from bench.common import machine, parse_with_smoke


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", nargs="*", help="room names or types (default: all 120)")
    ap.add_argument("--workers", type=int, default=1, help="parallel processes (timings are per room)")
    args = parse_with_smoke(ap, {"rooms": ["Bathroom_01"]})
    print(machine())
    rooms = resolve_rooms(args.rooms)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        stats = build_specs(Path(tmp), rooms, workers=args.workers, progress=False)
        wall = time.perf_counter() - t0
        same = sum((Path(tmp) / f"{r}.json").read_text() == (scenes_dir() / f"{r}.json").read_text() for r in rooms)
    times = np.array([s.seconds for s in stats])
    print(f"rooms: {len(stats)} in {wall:.1f} s wall with {args.workers} worker(s); "
          f"byte-identical to committed specs: {same}/{len(rooms)}")
    print(f"generation time per room: median {np.median(times):.2f} s, mean {times.mean():.2f} s, "
          f"max {times.max():.2f} s ({stats[int(times.argmax())].name})")
    rej = [s.rejections for s in stats]
    print(f"rejections: total {sum(rej)}, rooms with any {sum(r > 0 for r in rej)}, max {max(rej)}")
    reasons = collections.Counter(_reason(r) for s in stats for r in s.reasons)
    for reason, n in reasons.most_common(10):
        print(f"  {n:4d}  {reason}")
    print(f"\n{'room type':<11} {'rooms':>5} {'bodies/room':>12} {'clutter':>8} {'target cats/room':>20} "
          f"{'walkable cells':>16} {'rejections':>11} {'s/room':>7}")
    for t in ROOM_TYPES:
        mine = [s for s in stats if s.name.startswith(t + "_")]
        if not mine:
            continue
        w = [s.walkable for s in mine]
        n_cats = len(TARGETS_BY_ROOM_TYPE[t])
        cats = np.mean([s.target_categories for s in mine])
        print(f"{t:<11} {len(mine):>5} {np.mean([s.objects for s in mine]):>12.1f} "
              f"{np.mean([s.clutter for s in mine]):>8.1f} "
              f"{f'{cats:.1f}/{n_cats} ({100 * cats / n_cats:.0f} %)':>20} "
              f"{f'{np.mean(w):.1f} ({min(w)}-{max(w)})':>16} {sum(s.rejections for s in mine):>11} "
              f"{np.mean([s.seconds for s in mine]):>7.2f}")
    w = [s.walkable for s in stats]
    print(f"{'all':<11} {len(stats):>5} {np.mean([s.objects for s in stats]):>12.1f} "
          f"{np.mean([s.clutter for s in stats]):>8.1f} {'':>20} {f'{np.mean(w):.1f} ({min(w)}-{max(w)})':>16} "
          f"{sum(rej):>11} {times.mean():>7.2f}")


def _reason(r: str) -> str:
    """A rejection reason without its ids and numbers, for counting."""
    first = re.sub(r"\d+\.\d+ cm", "x cm", r.split(";")[0].split(" (")[0])
    return re.sub(r"\b([A-Z][A-Za-z]*)_\d+\b", r"\1", first)


if __name__ == "__main__":
    main()
