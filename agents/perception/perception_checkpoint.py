"""Perception checkpoints (``pretrain`` and ``pretrain detector`` runs): their kind, refusal of another
architecture or preset, start weights and the backbone's encoder weights.

A perception checkpoint (:mod:`agents.runtime.checkpoints` writes and reads it) holds ``arch`` (the
constructor numbers: model, encoder), ``preset``, ``step``, the model ``state``, the optimiser state,
the random states and the run's arguments.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from acrg_bullet.data.zoo import is_ref
from agents.perception.backbone import load_backbone_state, load_backbone_weights
from agents.runtime.checkpoints import CheckpointError, read_checkpoint, zoo_checkpoint
from agents.runtime.checkpoints import save_checkpoint as write_checkpoint

KIND = "acrg-bench perception"

__all__ = ["KIND", "CheckpointError", "load_checkpoint", "load_encoder_weights", "load_start_weights",
           "save_checkpoint"]


def save_checkpoint(path: Path, payload: dict[str, Any]) -> None:
    """Write ``payload`` as a perception checkpoint to ``path``, atomically."""
    write_checkpoint(path, payload, KIND)


def load_checkpoint(path: str | os.PathLike, arch: dict[str, Any] | None = None,
                    preset: str | None = None, arch_defaults: dict[str, Any] | None = None) -> dict[str, Any]:
    """Read a checkpoint; refuse one of another kind, format, architecture (``arch``) or ``preset``.

    ``arch_defaults``: architecture keys added after some checkpoints were written, with the value such
    a checkpoint implies; they fill its ``arch`` before the comparison (and in the returned dict)."""
    ck = read_checkpoint(path, KIND, "train one with `acrg-bench pretrain depth`")
    ck["arch"] = {**(arch_defaults or {}), **ck["arch"]}
    if arch is not None and ck["arch"] != arch:
        diff = ", ".join(f"{k}: {ck['arch'].get(k)!r} vs {v!r}" for k, v in arch.items() if ck["arch"].get(k) != v)
        raise CheckpointError(path, f"made for architecture {ck['arch']}, expected {arch} (differs in {diff})")
    if preset is not None and ck.get("preset") != preset:
        raise CheckpointError(path, f"trained on preset {ck.get('preset')!r}, expected {preset!r}",
                              f"pass --preset {ck.get('preset')} or retrain")
    return ck


def load_start_weights(path: str | os.PathLike, net: torch.nn.Module, arch: dict[str, Any],
                       arch_defaults: dict[str, Any] | None = None, optional: set[str] = frozenset()) -> dict[str, Any]:
    """Start ``net`` (of architecture ``arch``) from the weights of checkpoint ``path``, of any preset.

    ``optional``: arch keys that switch a part on or off, each named as its state-dict prefix. They may
    differ from the checkpoint's: a part it lacks keeps ``net``'s fresh weights, one ``net`` lacks is
    dropped, one both have is loaded. Every other key and weight must match. Returns the checkpoint."""
    ck = load_checkpoint(path, arch_defaults=arch_defaults)
    if {**ck["arch"], **{k: arch[k] for k in optional}} != arch:
        diff = ", ".join(f"{k}: {ck['arch'].get(k)!r} vs {v!r}" for k, v in arch.items()
                         if k not in optional and ck["arch"].get(k) != v)
        raise CheckpointError(path, f"made for architecture {ck['arch']}, expected {arch} (differs in {diff})")
    parts, own = tuple(f"{k}." for k in optional), net.state_dict().keys()
    state = {k: v for k, v in ck["state"].items() if k in own or not k.startswith(parts)}
    try:
        missing, unexpected = net.load_state_dict(state, strict=False)
    except RuntimeError as e:  # a shape mismatch raises even when not strict
        raise CheckpointError(path, f"its weights do not fit ({str(e).splitlines()[-1].strip()})") from None
    missing = [k for k in missing if not k.startswith(parts)]
    if missing or unexpected:
        raise CheckpointError(path, f"its weights do not fit (missing {missing[:4]}, unexpected {unexpected[:4]})")
    return ck


def load_encoder_weights(encoder: torch.nn.Module, source: str | os.PathLike) -> None:
    """``--backbone-weights``: a torchvision ResNet state dict file, or the encoder of a zoo SARPN entry."""
    if not is_ref(source):
        return load_backbone_weights(encoder, source)
    state = zoo_checkpoint(str(source), KIND)["state"]
    load_backbone_state(encoder, {k.removeprefix("encoder."): v for k, v in state.items() if k.startswith("encoder.")},
                        source)
