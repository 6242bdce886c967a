"""Checkpoint files of every kind: atomic writes, one reader that refuses another kind or format, a content hash.

A checkpoint is a ``torch.save`` dict with ``kind`` (the trainer's: ``acrg-bench perception`` from
:mod:`agents.perception.perception_checkpoint`, ``acrg-bench navigation`` from
:mod:`agents.train.navigation_checkpoint`), ``format`` (:data:`FORMAT`) and the trainer's payload.
Wherever a checkpoint path is read, a zoo reference (``zoo:sarpn-mini``, ``zoo:sarpn-mini.1``) may stand
instead: :func:`zoo_checkpoint` builds the same dict from the committed entry (weights checked by sha256,
half precision widened to float32, ``zoo`` holding the entry). :func:`weights_hash` names the weights
alone (not the optimiser or the step), so that a feature store stamped with it changes exactly when the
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

FORMAT = 1
# The layout version of each zoo method's module: bump it when a change of code makes old weights unloadable,
# so that an old entry is refused by name instead of failing inside load_state_dict.
ARCH_VERSIONS = {"sarpn": 1, "detr": 1, "bc": 1, "bc-rnn": 1, "org": 2, "vtnet": 2, "acrg": 2}
CRITIC_FIX = "version 2: the critic as the public code's, Linear(512, 64) then Linear(64, 1) with no ReLU between"
ARCH_NOTES = {"org": CRITIC_FIX, "vtnet": CRITIC_FIX, "acrg": CRITIC_FIX}  # what the current version changed
# Older versions whose weights this code loads and acts with exactly (evaluation), but does not train on: version 1
# differs only in the critic, which acting never reads.
ACTS_AS_CURRENT = {"org": {1}, "vtnet": {1}, "acrg": {1}}


def arch_supported(method: str, version: int, training: bool) -> bool:
    """Whether this code can use weights of ``method``'s architecture ``version``: to act with, or to train on."""
    return version == ARCH_VERSIONS[method] or (not training and version in ACTS_AS_CURRENT.get(method, set()))


class CheckpointError(DataFileError):
    """A checkpoint that is missing, unreadable, or made for another architecture or preset."""


def save_checkpoint(path: Path, payload: dict[str, Any], kind: str) -> None:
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
    if not arch_supported(rec["method"], rec["arch_version"], training=False):
        raise CheckpointError(entry.path, f"zoo entry {entry.key}: architecture version {rec['arch_version']} of "
                                          f"{rec['method']}, this code builds version {want}",
                              "use the acrg-bench commit that made it, or retrain and `acrg-bench zoo add` a version")
    try:
        state = zoo_state(entry)
        if rec["kind"] == "detector":  # the centre head alone: on the encoder of the backbone it names
            state = {**zoo_state(Zoo().entry(rec["depends"]["entries"]["backbone"])), **state}
    except ZooError as e:
        raise CheckpointError(e.path, e.problem, e.remedy) from None
    return {"kind": kind, "format": FORMAT, "arch": dict(rec["arch"]), "arch_version": rec["arch_version"],
            "preset": rec["preset"],
            "step": rec["cumulative"].get("steps"), "state": state, "zoo": entry, **rec.get("checkpoint", {})}
