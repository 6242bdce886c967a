"""What the scripts share: the machine they print first, the ``--smoke`` flag, optional packages, tiny data."""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
from pathlib import Path

# A speed benchmark exits with this code when an optional package it needs is absent (automake's "skipped").
SKIP = 77


def machine() -> str:
    from acrg_bullet.roomspec.folders import machine as cpu_info  # one reader of /proc/cpuinfo

    cpu = cpu_info()["cpu"]
    import numpy as np
    import pybullet  # noqa: F401  (version printed below)

    return (f"machine: {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
            f"Python {platform.python_version()}, numpy {np.__version__}")


def env_steps_per_second(env, steps: int, seed: int = 0) -> float:
    """Steps per second of ``env`` under ``steps`` random actions without Done (long episodes), resets included."""
    import time

    import numpy as np

    actions = np.random.default_rng(seed).integers(0, 5, size=steps)
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(int(a))
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - t0)


def build_tiny_store(root: Path) -> Path:
    """Build the tiny preset's caches and the test suite's synthetic ``oracle`` store under ``root`` (about 30 s)."""
    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import get_preset
    from agents.perception.synthetic import write_synthetic_store

    build_dataset(get_preset("tiny"), override=root, renderer="tiny", progress=False)
    write_synthetic_store(root)
    return root


def tiny_store(prefix: str = "acrg-bench-") -> Path:
    """The tiny caches and the synthetic feature store, built in a temporary folder removed at exit."""
    import atexit
    import shutil
    import tempfile

    root = Path(tempfile.mkdtemp(prefix=prefix))
    atexit.register(shutil.rmtree, root, True)  # 250 MB a bench run: do not leave it in /tmp
    return build_tiny_store(root)


def parse_with_smoke(ap: argparse.ArgumentParser, smoke: dict[str, object],
                     argv: list[str] | None = None) -> argparse.Namespace:
    """Parse ``argv`` with a ``--smoke`` flag that changes the defaults to ``smoke``: a few seconds on tiny.

    Options given on the command line win over the smoke defaults (``make bench-smoke`` passes
    ``--data-dir`` to the benchmarks that read the tiny store, so that it is built once).
    """
    shown = " ".join(_option(k, v) for k, v in smoke.items())
    ap.add_argument("--smoke", action="store_true", help=f"a few seconds, for make bench-smoke: {shown}")
    args = ap.parse_args(argv)
    if args.smoke:
        ap.set_defaults(**smoke)
        args = ap.parse_args(argv)
    return args


def require(module: str, install: str) -> None:
    """Exit with :data:`SKIP` and a message when the optional package ``module`` is not installed."""
    if importlib.util.find_spec(module) is None:
        print(f"skipped: {module} is not installed ({install})", flush=True)
        raise SystemExit(SKIP)


def _option(name: str, value: object) -> str:
    """``("no_count", True)`` -> ``--no-count``; ``("sizes", [48])`` -> ``--sizes 48``."""
    flag = "--" + name.replace("_", "-")
    if value is True:
        return flag
    return f"{flag} {' '.join(map(str, value)) if isinstance(value, list) else value}"
