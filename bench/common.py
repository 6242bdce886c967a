"""What every benchmark prints first: the machine it ran on."""

from __future__ import annotations

import os
import platform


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


def tiny_store(prefix: str = "acrg-bench-"):
    """The tiny caches and the test suite's synthetic feature store, built in a temporary folder (about 30 s)."""
    import atexit
    import shutil
    import tempfile
    from pathlib import Path

    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import get_preset
    from agents.perception.synthetic import write_synthetic_store

    root = Path(tempfile.mkdtemp(prefix=prefix))
    atexit.register(shutil.rmtree, root, True)  # 250 MB a bench run: do not leave it in /tmp
    build_dataset(get_preset("tiny"), override=root, renderer="tiny", progress=False)
    write_synthetic_store(root)
    return root

