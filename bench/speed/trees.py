"""Other versions of the code, side by side: a commit's tree extracted once, and workers run in it.

    python -m bench.speed.trees [COMMIT ...]     # extract (default: v3's commit) and print the folders


A speed comparison "against v3" needs v3's code and rooms, not v3's rooms loaded by today's code:
:func:`extract` writes a commit's files (``git archive``) into a cache folder, and :func:`run_worker`
runs a benchmark's worker function in a fresh process whose ``acrg_bullet`` is that tree's. The
worker is started as a script file (not ``-m``), so neither the working directory nor this
checkout's packages come first on its path. Imports only the standard library: workers load it
under other trees too.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

V3_COMMIT = "cf7a2f9"  # the last commit with room set v3 (flat colours), docs/rooms_v4.md
ROOT = Path(__file__).resolve().parents[2]  # this checkout
CACHE = Path(tempfile.gettempdir()) / "acrg-bench-trees"


def resolve(ref: str) -> str:
    """The full commit of ``ref`` in this checkout (RuntimeError naming why when there is none)."""
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--verify", f"{ref}^{{commit}}"],
                             capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as err:
        raise RuntimeError(f"commit {ref!r} not found: this needs a git checkout with its history ({err})") from err
    return out.stdout.strip()


def extract(ref: str) -> Path:
    """The files of commit ``ref``, extracted once into ``<tmp>/acrg-bench-trees/<commit>``."""
    commit = resolve(ref)
    tree = CACHE / commit
    if not (tree / ".complete").exists():
        tree.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit], capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", str(tree)], input=archive.stdout, check=True)
        (tree / ".complete").write_text(commit + "\n")
    return tree


def run_worker(script: Path, tree: Path, args: list[str], timeout: float | None = None) -> dict:
    """Run ``script --worker ARGS`` with ``tree``'s packages first (then the caller's ``PYTHONPATH``); the
    JSON it prints last."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("ACRG_")}  # the tree's own assets and scenes
    env["PYTHONPATH"] = os.pathsep.join([str(tree)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    out = subprocess.run([sys.executable, str(script), "--worker", *args], cwd=tree, env=env, capture_output=True,
                         text=True, timeout=timeout)
    if out.returncode != 0:
        raise RuntimeError(f"worker {script.name} in {tree} failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def cpu_line() -> str:
    """The CPU's speed flags and the cores this process may use (printed under ``bench.common.machine``)."""
    from acrg_bullet.roomspec.folders import machine as cpu_info

    info = cpu_info()
    return f"CPU flags: {' '.join(info['flags']) or 'none of note'}; cores usable here: {info['cores']}"


def main() -> None:
    """Extract commits' trees (as the benchmarks do) and print where they are."""
    import argparse

    from bench.common import parse_with_smoke

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("refs", nargs="*", default=[V3_COMMIT], help="commits (default: v3's)")
    args = parse_with_smoke(ap, {})
    for ref in args.refs:
        try:
            print(f"{ref}: {resolve(ref) if args.smoke else extract(ref)}")
        except RuntimeError as err:  # a checkout without history (a wheel, a shallow clone)
            print(f"{ref}: {err}")


if __name__ == "__main__":
    main()
