"""``make bench-smoke``: every speed benchmark for a few seconds on tiny, so that a benchmark that rots fails CI.

    python -m bench.smoke [--only env render ...] [--timeout 300] [--verbose]

Builds the tiny caches and the synthetic feature store once in a temporary folder, then runs
``python -m bench.speed.<name> --smoke`` for every module of ``bench/speed/``, each in its own
process, with ``--data-dir`` for those that read the store (``SMOKE_READS_STORE``). A benchmark
that fails or runs past ``--timeout`` fails the run, and its output is printed; one whose optional
package is absent is skipped (it exits with :data:`bench.common.SKIP`). Prints the machine, a line per
benchmark (status, wall and CPU seconds) and the totals.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import resource
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import bench.speed
from bench.common import SKIP, build_tiny_store, machine

ROOT = Path(__file__).resolve().parents[1]
TAIL = 40  # lines of a failed benchmark's output shown


@dataclass
class Outcome:
    name: str
    status: str  # ok, skipped, FAILED (rc N), TIMEOUT
    wall: float
    cpu: float
    output: str


def speed_modules() -> list[str]:
    """The benchmarks of ``bench/speed/``, by module name."""
    return sorted(m.name for m in pkgutil.iter_modules(bench.speed.__path__))


def reads_store(name: str) -> bool:
    return bool(getattr(importlib.import_module(f"bench.speed.{name}"), "SMOKE_READS_STORE", False))


def own_cpu() -> float:
    use = resource.getrusage(resource.RUSAGE_SELF)
    return use.ru_utime + use.ru_stime


def children_cpu() -> float:
    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime


def run_one(name: str, data: Path | None, timeout: float) -> Outcome:
    """``python -m bench.speed.<name> --smoke`` in a child process, from the repository root.

    The child leads a process group of its own, so that a timeout also ends the worker processes it started.
    """
    cmd = [sys.executable, "-m", f"bench.speed.{name}", "--smoke"] + (["--data-dir", str(data)] if data else [])
    t0, c0 = time.perf_counter(), children_cpu()
    child = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             start_new_session=True)
    try:
        out, _ = child.communicate(timeout=timeout)
        status = {0: "ok", SKIP: "skipped"}.get(child.returncode, f"FAILED (rc {child.returncode})")
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        out, _ = child.communicate()
        status = f"TIMEOUT ({timeout:.0f} s)"
    return Outcome(name, status, time.perf_counter() - t0, children_cpu() - c0, out)


def report(o: Outcome, verbose: bool) -> None:
    note = ""
    if o.status == "skipped":
        note = next((line for line in o.output.splitlines() if line.startswith("skipped:")), "")
    print(f"{o.name:16s} {o.status:18s} {o.wall:7.1f} s {o.cpu:7.1f} s  {note}", flush=True)
    if verbose or o.status not in ("ok", "skipped"):
        lines = o.output.rstrip().splitlines()
        shown = lines if verbose else lines[-TAIL:]
        print("\n".join(f"    | {line}" for line in shown), flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", default=None, help="these benchmarks of bench/speed/ only")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds a benchmark may run")
    ap.add_argument("--verbose", "-v", action="store_true", help="print every benchmark's output")
    args = ap.parse_args()
    names = speed_modules()
    unknown = sorted(set(args.only or ()) - set(names))
    if unknown:
        ap.error(f"--only: no benchmark {', '.join(unknown)} in bench/speed/; expected some of {', '.join(names)}")
    names = args.only or names
    print(machine(), flush=True)
    t0, c0 = time.perf_counter(), own_cpu()
    outcomes = []
    with tempfile.TemporaryDirectory(prefix="acrg-bench-smoke-") as tmp:
        data = None
        if any(reads_store(n) for n in names):
            build_tiny_store(Path(tmp))
            data = Path(tmp)
            print(f"tiny caches and synthetic store built in {time.perf_counter() - t0:.1f} s "
                  f"({own_cpu() - c0:.1f} s CPU)", flush=True)
        print(f"{'benchmark':16s} {'status':18s} {'wall':>9s} {'CPU':>9s}")
        for name in names:
            outcomes.append(run_one(name, data if reads_store(name) else None, args.timeout))
            report(outcomes[-1], args.verbose)
    bad = [o.name for o in outcomes if o.status not in ("ok", "skipped")]
    skipped = sum(o.status == "skipped" for o in outcomes)
    print(f"bench-smoke: {len(outcomes) - len(bad) - skipped} ok, {skipped} skipped, {len(bad)} failed"
          f"{' (' + ', '.join(bad) + ')' if bad else ''} in {time.perf_counter() - t0:.0f} s "
          f"({own_cpu() - c0 + sum(o.cpu for o in outcomes):.0f} s CPU)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
