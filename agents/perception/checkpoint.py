"""Perception checkpoints: atomic writes, refusal of other architectures or presets, a content hash.

Wherever a checkpoint path is read, a zoo reference (``zoo:sarpn-mini``, ``zoo:sarpn-mini.1``) may stand
instead: :func:`zoo_checkpoint` builds the same dict from the committed entry (weights checked by sha256,
half precision widened to float32, ``zoo`` holding the entry).

A checkpoint is a ``torch.save`` dict with ``kind`` (:data:`KIND`), ``format``, ``arch`` (the
constructor numbers: model, encoder), ``preset``, ``step``, the model ``state``, the optimiser
state, the random states and the run's arguments. :func:`weights_hash` names the weights alone
(not the optimiser or the step), so that a feature store stamped with it changes exactly when the
network does.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any

import torch

from acrg_bullet.data.zoo import Entry, Zoo, ZooError, is_ref
from acrg_bullet.roomspec.io import DataFileError
from agents.perception.backbone import load_backbone_state, load_backbone_weights

KIND = "acrg-bench perception"
FORMAT = 1
# The layout version of each zoo method's module: bump it when a change of code makes old weights unloadable,
# so that an old entry is refused by name instead of failing inside load_state_dict.
ARCH_VERSIONS = {"sarpn": 1, "detr": 1, "bc": 1, "org": 1, "vtnet": 1, "acrg": 1}


class CheckpointError(DataFileError):
    """A checkpoint that is missing, unreadable, or made for another architecture or preset."""


def save_checkpoint(path: Path, payload: dict[str, Any], kind: str = KIND) -> None:
    """Write ``payload`` as a checkpoint of ``kind`` to ``path`` atomically (a temp file, then a rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save({"kind": kind, "format": FORMAT, **payload}, tmp)
    os.replace(tmp, path)  # a kill during torch.save leaves the previous checkpoint whole


def read_checkpoint(path: str | os.PathLike, kind: str | tuple[str, ...], missing: str) -> dict[str, Any]:
    """Read a checkpoint of ``kind`` (or of any of several); refuse a missing (``missing`` says how to make one),
    unreadable, other-kind or other-format file. Perception and training checkpoints share this reader."""
    if is_ref(path):
        return zoo_checkpoint(str(path), kind)
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(path, "no such checkpoint", missing)
    try:
        ck = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as e:  # noqa: BLE001 (torch raises many kinds for a bad file)
        raise CheckpointError(path, f"not a readable torch checkpoint ({type(e).__name__}: {e})") from None
    found = ck.get("kind") if isinstance(ck, dict) else type(ck).__name__
    kinds = (kind,) if isinstance(kind, str) else kind
    if found not in kinds:
        raise CheckpointError(path, f"not an {' or '.join(kinds)} checkpoint (kind {found!r}, expected {kind!r})")
    if ck.get("format") != FORMAT:
        raise CheckpointError(path, f"checkpoint format {ck.get('format')}, expected {FORMAT}", "retrain it")
    return ck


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


def weights_hash(state: dict[str, torch.Tensor]) -> str:
    """SHA-256 (first 16 hex digits) of a state dict's names, shapes, dtypes and values."""
    h = hashlib.sha256()
    for name in sorted(state):
        t = state[name].detach().cpu().contiguous()
        h.update(f"{name}:{tuple(t.shape)}:{t.dtype}".encode())
        h.update(t.reshape(-1).view(torch.uint8).numpy().tobytes() if t.numel() else b"")
    return h.hexdigest()[:16]


def zoo_state(entry: Entry) -> dict[str, torch.Tensor]:
    """An entry's weights as tensors: floating point widened to float32, integer buffers as stored."""
    return {k: torch.from_numpy(v.copy()).float() if v.dtype.kind == "f" else torch.from_numpy(v.copy())
            for k, v in entry.arrays().items()}


def zoo_checkpoint(ref: str, kind: str) -> dict[str, Any]:
    """The checkpoint dict of zoo entry ``ref`` as :func:`read_checkpoint` returns one of ``kind``: ``arch``,
    ``preset``, ``step`` (its cumulative steps), ``state``, and ``zoo`` (the :class:`Entry`); a navigation entry
    adds ``args`` (its store and seed), ``counters`` and ``best`` as its record keeps them."""
    try:
        entry = Zoo().resolve(ref)
    except ZooError as e:
        raise CheckpointError(e.path, e.problem, e.remedy) from None
    rec = entry.record
    if rec["checkpoint_kind"] != kind:
        raise CheckpointError(entry.path, f"zoo entry {entry.key} holds an {rec['checkpoint_kind']} network, "
                                          f"expected an {kind} one", "pass a zoo name of the right kind")
    want = ARCH_VERSIONS.get(rec["method"])
    if rec["arch_version"] != want:
        raise CheckpointError(entry.path, f"zoo entry {entry.key}: architecture version {rec['arch_version']} of "
                                          f"{rec['method']}, this code builds version {want}",
                              "use the acrg-bench commit that made it, or retrain and `acrg-bench zoo add` a version")
    try:
        state = zoo_state(entry)
    except ZooError as e:
        raise CheckpointError(e.path, e.problem, e.remedy) from None
    return {"kind": kind, "format": FORMAT, "arch": dict(rec["arch"]), "preset": rec["preset"],
            "step": rec["cumulative"].get("steps"), "state": state, "zoo": entry, **rec.get("checkpoint", {})}


def load_encoder_weights(encoder: torch.nn.Module, source: str | os.PathLike) -> None:
    """``--backbone-weights``: a torchvision ResNet state dict file, or the encoder of a zoo SARPN entry."""
    if not is_ref(source):
        return load_backbone_weights(encoder, source)
    state = zoo_checkpoint(str(source), KIND)["state"]
    load_backbone_state(encoder, {k.removeprefix("encoder."): v for k, v in state.items() if k.startswith("encoder.")},
                        source)
