"""The model zoo: trained weights committed in ``weights/``, versioned like ``assets/``, ``scenes/`` and ``episodes/``.

``weights/manifest.json`` lists every entry, ``<name>.<version>`` (``sarpn-mini.1``, ``acrg-mini.2``), and the
current version of each name; each entry is one ``<name>.<version>.safetensors`` file (weights only, half
precision, no pickle). ``zoo:sarpn-mini`` means the current version, ``zoo:sarpn-mini.1`` pins one. Versions
are immutable: a new training adds a version, and a version leaves only together with every entry that
depends on it (:meth:`Zoo.problems` fails while a dependency is missing).

An entry's record holds what rebuilds its module (``kind``, ``method``, ``variant``, ``preset``, ``arch``,
``arch_version``), the file's ``sha256``, ``bytes`` and ``params``, where it came from (``training``: command,
commit, dirty flag, machine, wall time; ``cumulative`` steps or episodes over all continuations;
``continued_from``), its ``metrics`` on val and test measured with the stored weights, and ``depends``: the
entries it reads (``entries``), the store it was scored on (``store``) and the digests of the benchmark data
it was measured on (``data``, :func:`data_digests`).

This module knows files, digests and names, not models: :mod:`agents.zoo` turns the arrays into networks
and adds entries. The folder is found like the other data folders (:mod:`acrg_bullet.roomspec.folders`):
an explicit folder, ``$ACRG_WEIGHTS_DIR``, the checkout's ``weights/``, or, installed, the ``acrg-bench-weights``
distribution's copy (``packaging/weights``: the zoo passes the 100 MB a wheel should hold).
"""

from __future__ import annotations

import json
import os
import re
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from acrg_bullet.data.episodes import frozen_paths
from acrg_bullet.data.features import verified_digest
from acrg_bullet.roomspec.catalog import library_hash
from acrg_bullet.roomspec.folders import data_folder
from acrg_bullet.roomspec.io import DataFileError, atomic_write
from acrg_bullet.roomspec.store import scenes_dir

WEIGHTS_ENV = "ACRG_WEIGHTS_DIR"
MANIFEST = "manifest.json"
FORMAT = 1
PREFIX = "zoo:"
ALIASES = "aliases"  # safetensors metadata: {name: stored name} of tensors shared under several names
BUDGET_BYTES = 160 * 10**6  # weights/ in the tree: one agent per method and two backbones during a change
_NAME = re.compile(r"[a-z0-9][a-z0-9-]*\Z")
_REF = re.compile(r"(?P<name>[a-z0-9][a-z0-9-]*?)(?:\.(?P<version>[0-9]+))?\Z")


class ZooError(DataFileError):
    """A zoo reference, manifest or weights file that is unknown, damaged or inconsistent."""


def weights_dir(override: str | os.PathLike | None = None) -> Path:
    """The zoo folder: ``override``, ``$ACRG_WEIGHTS_DIR``, the checkout's ``weights/``, or installed, the
    ``acrg-bench-weights`` distribution's folder (where that is not installed: the packaged path, which has none,
    so that :class:`Zoo` names it)."""
    folder = data_folder("weights", WEIGHTS_ENV, override)
    if folder.parent.name != "_data" or folder.is_dir():  # not the wheel's own _data (or an old wheel with it)
        return folder
    try:
        from acrg_bench_weights import ZOO
    except ImportError:
        return folder
    return ZOO


def is_ref(value: object) -> bool:
    """Whether ``value`` is a ``zoo:NAME[.VERSION]`` reference (not a file path)."""
    return isinstance(value, str) and value.startswith(PREFIX)


def parse_ref(ref: str) -> tuple[str, int | None]:
    """``zoo:sarpn-mini.2`` -> ``("sarpn-mini", 2)``; ``zoo:sarpn-mini`` -> ``("sarpn-mini", None)`` (current)."""
    m = _REF.match(ref.removeprefix(PREFIX)) if is_ref(ref) else None
    if m is None:
        raise ValueError(f"zoo reference {ref!r}; expected zoo:NAME or zoo:NAME.VERSION (e.g. zoo:sarpn-mini.1)")
    return m["name"], int(m["version"]) if m["version"] else None


def file_sha256(path: Path, memo: bool = True) -> str:
    """SHA-256 of a file, hashed once per change of the file in this process (``memo=False``: hash it again)."""
    return verified_digest(Path(path), force=not memo)


def data_digests(preset: str, scenes: str | os.PathLike | None = None, assets: str | os.PathLike | None = None,
                 episodes: str | os.PathLike | None = None) -> dict[str, Any]:
    """What an entry was measured on: ``scenes/manifest.json``'s SHA-256, the asset library's hash, and the
    SHA-256 of each frozen episode file of ``preset`` (none for a preset without frozen episodes)."""
    frozen = frozen_paths(preset, episodes) or {}
    return {"scenes_manifest": file_sha256(scenes_dir(scenes) / "manifest.json"), "assets": library_hash(assets),
            "episodes": {split: file_sha256(p) for split, p in sorted(frozen.items()) if p.is_file()}}


@dataclass(frozen=True)
class Entry:
    """One version of one name: its key (``sarpn-mini.1``), record and file."""

    key: str
    record: dict[str, Any]
    path: Path

    @property
    def name(self) -> str:
        return self.record["name"]

    @property
    def version(self) -> int:
        return int(self.record["version"])

    @property
    def ref(self) -> str:
        return PREFIX + self.key

    def check_file(self, memo: bool = True) -> None:
        """Refuse a missing file or one whose SHA-256 is not the manifest's, naming the entry and the fix."""
        if not self.path.is_file():
            raise ZooError(self.path, f"zoo entry {self.key}: weights file missing",
                           "restore it from git (`git checkout -- weights/`) or reinstall the weights")
        have = file_sha256(self.path, memo)
        if have != self.record["sha256"]:
            raise ZooError(self.path, f"zoo entry {self.key}: sha256 {have[:16]}..., the manifest says "
                                      f"{self.record['sha256'][:16]}...",
                           "restore the file from git (`git checkout -- weights/`); a retrained network is a new "
                           "version (`acrg-bench zoo add`), never a changed file")

    def arrays(self) -> dict[str, np.ndarray]:
        """The weights as numpy arrays by name (file checked first; half precision as stored), each alias
        of a shared tensor (the file's ``aliases`` metadata) given the array it names."""
        from safetensors import safe_open

        self.check_file()
        with safe_open(str(self.path), framework="np") as f:
            out = {k: f.get_tensor(k) for k in f.keys()}
            aliases = json.loads((f.metadata() or {}).get(ALIASES, "{}"))
        return {**out, **{k: out[v] for k, v in aliases.items()}}


class Zoo:
    """The manifest of a zoo folder (an empty zoo when it has no manifest yet)."""

    def __init__(self, root: str | os.PathLike | None = None):
        self.root = weights_dir(root)
        self.path = self.root / MANIFEST
        self.manifest = self._read()

    def _read(self) -> dict[str, Any]:
        if not self.path.is_file():
            return {"format": FORMAT, "current": {}, "entries": {}}
        try:
            m = json.loads(self.path.read_text())
        except (OSError, ValueError) as e:
            raise ZooError(self.path, f"not a readable JSON manifest ({e})", "restore it from git") from None
        if not isinstance(m, dict) or m.get("format") != FORMAT:
            raise ZooError(self.path, f"zoo manifest format {m.get('format') if isinstance(m, dict) else None!r}, "
                                      f"this code reads format {FORMAT}", "update acrg-bench or restore it from git")
        for k in ("current", "entries"):
            if not isinstance(m.get(k), dict):
                raise ZooError(self.path, f"manifest field {k!r} missing or not an object", "restore it from git")
        return m

    # --- lookup ---------------------------------------------------------------------------------
    def entries(self) -> Iterator[Entry]:
        for key in sorted(self.manifest["entries"]):
            yield self.entry(key)

    def entry(self, key: str) -> Entry:
        record = self.manifest["entries"].get(key)
        if record is None:
            raise ZooError(self.path, f"no zoo entry {key!r} (entries: {', '.join(sorted(self.manifest['entries']))})",
                           "`acrg-bench zoo list` shows them")
        return Entry(key, record, self.root / record["file"])

    def resolve(self, ref: str) -> Entry:
        """The entry of ``zoo:NAME`` (the current version) or ``zoo:NAME.VERSION``."""
        name, version = parse_ref(ref)
        if version is None:
            if name not in self.manifest["current"]:
                known = ", ".join(sorted(self.manifest["current"])) or "none yet"
                remedy = ("installed acrg-bench finds the zoo in its own distribution: `pip install "
                          "acrg-bench-weights` (built from the repository's packaging/weights)"
                          if not self.path.parent.is_dir() and self.path.parent.parent.name == "_data" else
                          "`acrg-bench zoo list` shows them; `acrg-bench zoo add RUN --name NAME` adds one")
                raise ZooError(self.path, f"{ref}: no zoo name {name!r} (names: {known})", remedy)
            version = int(self.manifest["current"][name])
        return self.entry(f"{name}.{version}")

    def next_version(self, name: str) -> int:
        found = [int(r["version"]) for part in ("entries", "removed") for r in self.manifest.get(part, {}).values()
                 if r["name"] == name]
        return max(found, default=0) + 1

    def size(self) -> int:
        """Bytes of the entries' files (what the budget counts)."""
        return sum(int(r["bytes"]) for r in self.manifest["entries"].values())

    # --- checks ---------------------------------------------------------------------------------
    def problems(self, memo: bool = False, data: bool = True) -> list[tuple[str, str | None]]:
        """One ``(entry, problem or None)`` per entry: file and sha256, the current versions, the entries it
        depends on, and (``data``) the benchmark data it was measured on against today's."""
        out: list[tuple[str, str | None]] = []
        for name, version in sorted(self.manifest["current"].items()):
            if f"{name}.{version}" not in self.manifest["entries"]:
                out.append((name, f"current version {name}.{version} is not in the manifest's entries"))
        digests: dict[str, dict] = {}
        for e in self.entries():
            issues = []
            try:
                e.check_file(memo)
            except ZooError as err:
                issues.append(f"{err.problem}; {err.remedy}")
            for role, key in (e.record.get("depends", {}).get("entries") or {}).items():
                if key and key not in self.manifest["entries"]:
                    issues.append(f"depends on {role} {key}, which is not in the zoo: restore {key} or replace "
                                  f"{e.key} in the same commit")
            want = e.record.get("depends", {}).get("data")
            if data and want:
                preset = e.record["preset"]
                if preset not in digests:
                    digests[preset] = data_digests(preset)
                for part, have in digests[preset].items():
                    if want.get(part) != have:
                        issues.append(f"measured on another {part} ({_short(want.get(part))} vs today's "
                                      f"{_short(have)}): re-measure it (`acrg-bench zoo add`) on today's data")
            out.append((e.key, "; ".join(issues) or None))
        if self.size() > BUDGET_BYTES:
            out.append(("budget", f"the zoo's files are {self.size() / 1e6:.1f} MB, over its "
                                  f"{BUDGET_BYTES / 1e6:.0f} MB"))
        return out

    # --- writing --------------------------------------------------------------------------------
    def add(self, record: dict[str, Any], weights: Path) -> Entry:
        """Copy ``weights`` in as version ``record['version']`` of ``record['name']``, make it current and
        write the manifest atomically. Refuses an existing version, a wrong sha256 and a size past the budget."""
        name, version = record["name"], int(record["version"])
        if not _NAME.match(name):
            raise ValueError(f"zoo name {name!r}; expected lower-case letters, digits and '-' (e.g. acrg-mini)")
        key = f"{name}.{version}"
        if key in self.manifest["entries"] or key in self.manifest.get("removed", {}):
            raise ZooError(self.path, f"zoo entry {key} exists or existed; versions are immutable",
                           "add a new version")
        have = file_sha256(weights, memo=False)
        if have != record["sha256"]:
            raise ZooError(weights, f"sha256 {have[:16]}... is not the record's {record['sha256'][:16]}...")
        size = weights.stat().st_size
        if self.size() + size > BUDGET_BYTES:
            raise ZooError(self.path, f"adding {key} ({size / 1e6:.1f} MB) takes the zoo to "
                                      f"{(self.size() + size) / 1e6:.1f} MB, past its {BUDGET_BYTES / 1e6:.0f} MB "
                                      "budget", "remove an old version (with the entries that depend on it) first")
        self.root.mkdir(parents=True, exist_ok=True)
        dest = self.root / f"{key}.safetensors"
        tmp = dest.with_name(dest.name + ".tmp")
        shutil.copyfile(weights, tmp)
        os.replace(tmp, dest)
        record = {**record, "file": dest.name, "bytes": size}
        self.manifest["entries"][key] = record
        self.manifest["current"][name] = version
        self.write()
        return Entry(key, record, dest)

    def dependents(self, key: str) -> list[str]:
        """The entries that name ``key`` among the entries they depend on (an agent's backbone, say)."""
        return sorted(e.key for e in self.entries()
                      if key in (e.record.get("depends", {}).get("entries") or {}).values())

    def remove(self, key: str) -> dict[str, Any]:
        """Delete entry ``key`` and its file; refused while another entry depends on it. Its record (less the
        file) stays under the manifest's ``removed``, so that a later version's ``continued_from`` still names
        what it grew from. A removed current version hands ``current`` to the name's highest remaining one."""
        entry = self.entry(key)
        users = self.dependents(key)
        if users:
            raise ZooError(self.path, f"zoo entry {key} is a dependency of {', '.join(users)}",
                           "replace or remove those entries in the same commit first")
        record = dict(self.manifest["entries"].pop(key))
        name = record["name"]
        if self.manifest["current"].get(name) == int(record["version"]):
            left = [int(r["version"]) for r in self.manifest["entries"].values() if r["name"] == name]
            if left:
                self.manifest["current"][name] = max(left)
            else:
                del self.manifest["current"][name]
        record.pop("file", None)
        self.manifest.setdefault("removed", {})[key] = record
        self.write()
        entry.path.unlink(missing_ok=True)
        return record

    def write(self) -> None:
        atomic_write(self.path, json.dumps(self.manifest, indent=1, sort_keys=True) + "\n")


def _short(v: object) -> str:
    s = json.dumps(v, sort_keys=True) if not isinstance(v, str) else v
    return s if len(s) <= 20 else s[:16] + "..."
