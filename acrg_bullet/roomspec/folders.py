"""Where the committed data folders (``assets/``, ``scenes/``, ``episodes/``) are found, in one order for all.

1. a folder passed explicitly (an argument, a command-line option);
2. the environment variable (``ACRG_ASSETS_DIR``, ``ACRG_SCENES_DIR``, ``ACRG_EPISODES_DIR``);
3. the repository's own folder, when this code runs from a source checkout or an editable install;
4. the copy shipped in the wheel, ``acrg_bullet/_data/<name>`` (see ``setup.py``).

It also says which code is running (:func:`code_version`), and is the one place that refuses a result from
uncommitted code (:func:`result_stamp`, :func:`refuse_dirty`): ``eval``, ``compare`` and ``zoo add`` use it.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

from acrg_bullet.roomspec.io import DataFileError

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


def _tree() -> tuple[str, list[str]] | None:
    """The checkout's commit and its tracked files with uncommitted changes; None outside a git checkout (an
    installed wheel) or where git cannot say."""
    if not (CHECKOUT / ".git").exists():
        return None
    try:
        run = dict(cwd=CHECKOUT, capture_output=True, text=True, timeout=10, check=True)
        head = subprocess.run(["git", "rev-parse", "HEAD"], **run).stdout.strip()
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], **run).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return head, [line[3:] for line in status.splitlines() if line.strip()]  # "XY path" (renames: "a -> b")


def checkout_commit() -> str | None:
    """The checkout's git commit (``+dirty`` with uncommitted changes), or None outside a git checkout."""
    tree = _tree()
    return None if tree is None else tree[0] + ("+dirty" if tree[1] else "")


class DirtyTree(DataFileError):
    """A result asked of uncommitted code (or of a run trained from it) without ``allow_dirty``."""


def refuse_dirty(source: str | os.PathLike, dirty: Sequence[str] | bool | None, allow_dirty: bool, what: str,
                 tree: str = "a dirty tree", fix: str = "commit (or stash) the changes and run again") -> None:
    """Raise :class:`DirtyTree` when ``dirty`` (the changed files, or True where only the flag is known) and not
    ``allow_dirty``. ``source``: the tree, or the file that recorded it; ``tree``: what it is (e.g. ``trained from
    a dirty tree``); ``what``: the result refused; ``fix``: the way on besides ``--allow-dirty``."""
    if allow_dirty or not dirty:
        return
    changed = "" if dirty is True else f", {len(dirty)} file(s) changed ({', '.join(dirty[:5])}" + (
        f" and {len(dirty) - 5} more)" if len(dirty) > 5 else ")")
    raise DirtyTree(source, f"{tree}{changed}; {what} must come from a commit",
                    f"{fix}, or pass --allow-dirty to record it as dirty")


def result_stamp(what: str, allow_dirty: bool = False) -> dict[str, object]:
    """What a result records of the code that made it, once that code is known to be committed.

    Returns ``commit`` (``<sha>``, ``<sha>+dirty``, or ``unknown`` outside a git checkout: an installed wheel has
    no tree to be dirty), ``dirty`` (None when unknown), ``dirty_files`` and ``allow_dirty``.

    Raises:
        DirtyTree: the checkout has uncommitted changes and not ``allow_dirty``: names them and the way on.
    """
    tree = _tree()
    if tree is None:
        return {"commit": "unknown", "dirty": None, "dirty_files": [], "allow_dirty": allow_dirty}
    head, files = tree
    refuse_dirty(f"{CHECKOUT} (commit {head[:12]})", files, allow_dirty, what)
    return {"commit": head + ("+dirty" if files else ""), "dirty": bool(files), "dirty_files": files,
            "allow_dirty": allow_dirty}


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
    tree = _tree()
    commit = {"commit": None, "dirty": None} if tree is None else {"commit": tree[0], "dirty": bool(tree[1])}
    command = shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]]) if sys.argv and sys.argv[0] else None
    return {**commit, "command": command, "machine": machine()}
