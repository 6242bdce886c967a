"""Where the committed data folders (``assets/``, ``scenes/``, ``episodes/``) are found, in one order for all.

1. a folder passed explicitly (an argument, a command-line option);
2. the environment variable (``ACRG_ASSETS_DIR``, ``ACRG_SCENES_DIR``, ``ACRG_EPISODES_DIR``);
3. the repository's own folder, when this code runs from a source checkout or an editable install;
4. the copy shipped in the wheel, ``acrg_bullet/_data/<name>`` (see ``setup.py``).
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

CHECKOUT = Path(__file__).resolve().parents[2]  # the repository root when not installed from a wheel
PACKAGED = Path(__file__).resolve().parents[1] / "_data"  # inside the installed package


def data_folder(name: str, env: str, override: str | os.PathLike | None = None) -> Path:
    """The folder ``name`` (``assets``, ``scenes`` or ``episodes``), resolved in the order of the module docstring."""
    if override:
        return Path(override)
    if os.environ.get(env):
        return Path(os.environ[env])
    # pyproject.toml next to the package means a source tree; an installed wheel sits in site-packages
    if (CHECKOUT / "pyproject.toml").is_file():
        return CHECKOUT / name
    return PACKAGED / name


def checkout_commit() -> str | None:
    """The checkout's git commit (``+dirty`` with uncommitted changes), or None outside a git checkout."""
    if not (CHECKOUT / ".git").exists():
        return None
    try:
        run = dict(cwd=CHECKOUT, capture_output=True, text=True, timeout=10, check=True)
        head = subprocess.run(["git", "rev-parse", "HEAD"], **run).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], **run).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return head + ("+dirty" if dirty else "")


SPEED_FLAGS = ("avx2", "avx512f", "avx512_bf16", "amx_tile", "amx_bf16")  # what sets the matrix-product rate


def machine() -> dict[str, object]:
    """The CPU model, its flags among :data:`SPEED_FLAGS` and the core count: what a timing or a training ran on."""
    cpu, flags = "unknown CPU", set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name") and cpu == "unknown CPU":
                cpu = line.split(":", 1)[1].strip()
            elif line.startswith("flags") and not flags:
                flags = set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return {"cpu": cpu, "flags": [f for f in SPEED_FLAGS if f in flags], "cores": len(os.sched_getaffinity(0))}


def code_version() -> dict[str, object]:
    """``commit`` (sha or None), ``dirty`` (bool or None), ``command`` (this process's command line) and
    ``machine``: what a run's config records, so that ``acrg-bench zoo add`` can copy where its weights came from."""
    found = checkout_commit()
    commit = {"commit": None, "dirty": None} if found is None else \
        {"commit": found.removesuffix("+dirty"), "dirty": found.endswith("+dirty")}
    command = shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]]) if sys.argv and sys.argv[0] else None
    return {**commit, "command": command, "machine": machine()}
