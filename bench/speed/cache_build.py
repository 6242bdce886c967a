"""Offline cache build, states per second per core, this checkout against other commits (issue 41's build goal).

    python -m bench.speed.cache_build [--rooms Kitchen_01 LivingRoom_01 Bedroom_01 Bathroom_01 | --preset mini]
                                      [--size 128] [--ref before=COMMIT] [--rounds 1] [--smoke]

Builds each room's cache (TinyRenderer) in a fresh process per room and variant, into a temporary
folder: this checkout (``v4``) and every ``--ref NAME=COMMIT`` (e.g. main before the change),
interleaved room by room. The rate is states per CPU second of the worker (rendering, visibility,
Zstd frames and HDF5 writes; the state graph and the path tables too), the wall-clock rate in
brackets. The default rooms are the first of each type, mini's train rooms (``bench/speed/cache.py``'s
default); ``--preset mini`` takes all 20. ``--size`` defaults to mini's 128 px (the paper's is 300).
Where two variants built one room, their caches are compared: frames and tables byte for byte.
Pin it to one core: ``OMP_NUM_THREADS=1 taskset -c 1 python -m bench.speed.cache_build``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path


def worker(argv: list[str]) -> None:
    """In the variant's tree: build one room's cache into ``--out``; print states, CPU and wall seconds, digests."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--room")
    ap.add_argument("--size", type=int)
    ap.add_argument("--out")
    a = ap.parse_args(argv)
    import h5py

    from acrg_bullet.data.cache import CacheSettings, build_room_cache, cache_path
    from acrg_bullet.roomspec.store import load_spec

    spec = load_spec(a.room)
    c0, t0 = time.process_time(), time.perf_counter()
    r = build_room_cache(spec, Path(a.out), CacheSettings.for_size(a.size), "tiny")
    cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    tables = hashlib.sha256()
    with h5py.File(cache_path(Path(a.out), a.room), "r") as f:
        frames = {k: hashlib.sha256(f[f"frames/{k}"][()].tobytes()).hexdigest()[:16] for k in ("rgb", "depth")}
        names: list[str] = []
        f.visit(lambda n: names.append(n) if isinstance(f[n], h5py.Dataset) and not n.startswith("frames/") else None)
        for n in sorted(names):  # every table, in any cache format (older ones store no table digests)
            tables.update(n.encode() + f[n][()].tobytes())
    print(json.dumps({"states": r["states"], "cpu_s": cpu, "wall_s": wall, "frames": frames,
                      "tables": tables.hexdigest()[:16]}))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", nargs="+", default=["Kitchen_01", "LivingRoom_01", "Bedroom_01", "Bathroom_01"])
    ap.add_argument("--preset", help="all rooms of this preset instead of --rooms")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--ref", action="append", default=[], help="NAME=COMMIT: one more variant (repeatable)")
    ap.add_argument("--rounds", type=int, default=1)
    from acrg_bullet.data.presets import get_preset
    from bench.common import machine, parse_with_smoke

    args = parse_with_smoke(ap, {"rooms": ["Bathroom_01"], "size": 24})
    from bench.speed.trees import ROOT, cpu_line, extract, run_worker

    rooms = list(get_preset(args.preset).rooms) if args.preset else args.rooms
    print(machine())
    print(cpu_line())
    print(f"cache build at {args.size} px, TinyRenderer, one fresh process per room and variant; "
          f"{len(rooms)} rooms x {args.rounds} rounds")
    runs = [(name, extract(ref)) for name, ref in (r.split("=", 1) for r in args.ref)] + [("v4", ROOT)]
    got: dict[str, dict[str, list[dict]]] = {name: {} for name, _ in runs}
    with tempfile.TemporaryDirectory(prefix="acrg-bench-build-") as tmp:
        for k in range(args.rounds):
            for room in rooms:
                for name, tree in runs:
                    out = Path(tmp) / f"{name}-{k}".replace(" ", "_")
                    res = run_worker(Path(__file__), tree, ["--room", room, "--size", str(args.size),
                                                            "--out", str(out)])
                    got[name].setdefault(room, []).append(res)
                    (out / f"{room}.h5").unlink()  # the disk holds one cache at a time
                print(f"  {room}: " + ", ".join(f"{n} {r[room][-1]['states'] / r[room][-1]['cpu_s']:.1f}"
                                                  for n, r in got.items()) + " states/s", flush=True)
    report(got, rooms)


def report(got: dict[str, dict[str, list[dict]]], rooms: list[str]) -> None:
    """Per variant: states per CPU second over all rooms (median over rounds), wall in brackets; identity of caches."""
    print()
    for name, per_room in got.items():
        rounds = len(next(iter(per_room.values())))
        rates = [sum(per_room[r][k]["states"] for r in rooms) / sum(per_room[r][k]["cpu_s"] for r in rooms)
                 for k in range(rounds)]
        walls = [sum(per_room[r][k]["states"] for r in rooms) / sum(per_room[r][k]["wall_s"] for r in rooms)
                 for k in range(rounds)]
        states = sum(per_room[r][0]["states"] for r in rooms)
        print(f"  {name:10s} {statistics.median(rates):6.1f} states/s per core ({statistics.median(walls):5.1f} wall), "
              f"{states} states" + (f", rounds {min(rates):.1f}-{max(rates):.1f}" if rounds > 1 else ""))
    names = list(got)
    for other in names[:-1]:
        if any(got[other][r][0]["states"] != got[names[-1]][r][0]["states"] for r in rooms):
            print(f"  caches of {other} and {names[-1]}: not comparable (other room specs: other state graphs)")
            continue
        same = all(got[other][r][0][k] == got[names[-1]][r][0][k] for r in rooms for k in ("frames", "tables"))
        print(f"  caches of {other} and {names[-1]}: {'byte-identical' if same else 'DIFFERENT'} (frames and tables)")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--worker"]:
        worker(sys.argv[2:])
    else:
        main()
