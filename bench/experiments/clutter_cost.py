"""What share of a room's TinyRenderer time its surface clutter takes: the room with and without it.

Usage: ``python -m bench.experiments.clutter_cost [--room Kitchen_01] [--frames 60] [--size 300]``; one core.
"""

from __future__ import annotations

import argparse
import dataclasses
import os

from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.store import load_spec
from bench.common import machine
from bench.speed.render import render_fps


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--room", default="Kitchen_01")
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--size", type=int, default=300)
    args = ap.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    clutter = {a.kind for a in load_catalog().assets.values() if not a.is_target and a.placement == "surface"}
    spec = load_spec(args.room)
    bare = dataclasses.replace(spec, bodies=type(spec.bodies)(b for b in spec.bodies if b.kind not in clutter))
    print(machine())
    print(f"one core; TinyRenderer, {args.size} px, {args.frames} states of {args.room}")
    for label, s in (("with clutter", spec), ("without clutter", bare)):
        fps = render_fps(s, "tiny", [args.size], args.frames)[args.size]
        print(f"{label:16s} {len(s.bodies):3d} bodies {fps:7.1f} fps")


if __name__ == "__main__":
    main()
