"""Navigation checkpoints (``train`` runs): their kind, refusal of another method, variant or preset, the model back.

A checkpoint is a ``torch.save`` dict (:func:`save_checkpoint`) with ``kind`` (:data:`KIND`),
``format``, ``arch`` (``{"method", "variant"}``: what :func:`agents.methods.registry.build` needs),
``preset``, ``stage`` (an imitation part, ``attention`` or ``dagger``, then ``a3c``), the counters,
the model ``state``, the optimiser state, the random states, the names of the parameters that
imitation trained, the best validation so far, the run's arguments and the digest of the feature store it read.
:mod:`agents.runtime.checkpoints` writes and reads it (temp file then rename, one error class) with this
kind, so that a perception checkpoint is refused here and the other way round.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from torch import nn

from acrg_bullet.data.features import META, store_folder
from agents.runtime.checkpoints import ARCH_NOTES, ARCH_VERSIONS, CheckpointError, arch_supported, read_checkpoint
from agents.runtime.checkpoints import save_checkpoint as write_checkpoint

KIND = "acrg-bench navigation"

__all__ = ["KIND", "CheckpointError", "features_digest", "load_checkpoint", "load_model", "save_checkpoint"]


def save_checkpoint(path: Path, payload: dict[str, Any]) -> None:
    """Write ``payload`` to ``path`` atomically (a temp file in the same folder, then a rename)."""
    write_checkpoint(path, payload, KIND)


def load_checkpoint(path: str | os.PathLike, arch: dict[str, Any] | None = None,
                    preset: str | None = None, training: bool = True) -> dict[str, Any]:
    """Read a training checkpoint; refuse one of another kind, format, method/variant (``arch``) or ``preset``,
    or of an architecture version this code cannot train on (``training``; to act with, when False).

    Raises:
        CheckpointError: naming the file, what differs and what to do.
    """
    ck = read_checkpoint(path, KIND, "train one with `acrg-bench train --method NAME`")  # a path or a zoo: name
    method, have = ck["arch"]["method"], ck.get("arch_version", 1)  # checkpoints before the key: version 1
    if not arch_supported(method, have, training):
        raise CheckpointError(path, f"architecture version {have} of {method}, this code "
                                    f"{'trains' if training else 'builds'} version {ARCH_VERSIONS[method]} "
                                    f"({ARCH_NOTES.get(method, '')})",
                              "retrain it with this code (it still evaluates), or use the acrg-bench commit that "
                              "made it" if training else "use the acrg-bench commit that made it")
    if arch is not None and ck["arch"] != arch:
        raise CheckpointError(path, f"made for method {ck['arch']['method']!r} variant {ck['arch']['variant']!r}, "
                                    f"expected method {arch['method']!r} variant {arch['variant']!r}",
                              "pass the matching --method/--variant, or another --out folder")
    if preset is not None and ck.get("preset") != preset:
        raise CheckpointError(path, f"trained on preset {ck.get('preset')!r}, expected {preset!r}",
                              f"pass --preset {ck.get('preset')} or another --out folder")
    return ck


def load_model(path: str | os.PathLike) -> tuple[nn.Module, dict[str, Any]]:
    """The trained network of a checkpoint (eval mode, on CPU) and the checkpoint dict."""
    from agents.methods.registry import build

    ck = load_checkpoint(path, training=False)
    model = build(ck["arch"]["method"], ck["arch"]["variant"])
    model.load_state_dict(ck["state"])
    return model.eval(), ck


def features_digest(preset_root: Path, store: str, rooms: list[str]) -> str:
    """SHA-256 (16 hex digits) of the stamps of ``rooms`` in feature store ``store``: what a run trained on.

    A resume refuses a run whose feature store was rebuilt since (other stamps: other inputs).
    """
    h = hashlib.sha256()
    for room in sorted(rooms):
        meta = store_folder(preset_root, store, room) / META
        stamps = json.loads(meta.read_text()).get("stamps", {}) if meta.is_file() else None
        h.update(json.dumps([room, stamps], sort_keys=True).encode())
    return h.hexdigest()[:16]
