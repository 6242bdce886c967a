"""The versioned room set on disk: ``scenes/<Room>.json`` plus ``scenes/manifest.json``.

The manifest records the generator version, the asset library version and, per room, the
spec's content hash and short hashes of each field, so a spec edited by hand or corrupted is
refused with the file and the field named.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from acrg_bullet.config import ROOM_TYPES, parse_room_name, split_of
from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.folders import data_folder
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.roomspec.materials import MATERIALS
from acrg_bullet.roomspec.spec import (
    RoomSpec,
    SpecError,
    content_hash,
    dumps,
    from_dict,
    part_hashes,
    read_json,
    validate,
)

MANIFEST = "manifest.json"
SCENES_ENV = "ACRG_SCENES_DIR"


def scenes_dir(override: str | os.PathLike | None = None) -> Path:
    """The room-set folder: ``override``, ``$ACRG_SCENES_DIR``, the checkout's or the packaged ``scenes/``."""
    return data_folder("scenes", SCENES_ENV, override)


def read_manifest(root: Path) -> dict:
    path = root / MANIFEST
    if not path.exists():
        return {"rooms": {}}
    data = read_json(path)
    if not isinstance(data, dict) or not isinstance(data.get("rooms"), dict):
        raise SpecError(f"{path}: field 'rooms': missing or not an object")
    return data


def write_manifest(root: Path, entries: dict[str, dict], generator_version: int, library_version: int) -> bool:
    """Write ``root/manifest.json`` unless it already says this; returns whether it wrote.

    An up-to-date build leaves the file alone, so a committed room set is not touched by reading it.
    """
    data = {"generator_version": generator_version, "library_version": library_version,
            "rooms": dict(sorted(entries.items()))}
    text = json.dumps(data, indent=1, sort_keys=True) + "\n"
    path = root / MANIFEST
    if path.is_file() and path.read_text() == text:
        return False
    atomic_write(path, text)
    return True


def manifest_entry(spec: RoomSpec, text: str) -> dict:
    return {"hash": content_hash(text), "split": spec.split, "fields": part_hashes(spec)}


def save_spec(spec: RoomSpec, root: Path) -> dict:
    """Write one spec atomically; returns its manifest entry."""
    text = dumps(spec)
    atomic_write(root / f"{spec.name}.json", text)
    return manifest_entry(spec, text)


def check_semantics(spec: RoomSpec, path: str, catalog: Catalog) -> None:
    validate(spec, path, room_types=ROOM_TYPES, split_of=split_of,
             asset_kind=lambda a: catalog.assets[a].kind if a in catalog.assets else None,
             materials=MATERIALS)


def load_spec(name_or_path: str | Path, root: Path | None = None, catalog: Catalog | None = None,
              verify_manifest: bool = True) -> RoomSpec:
    """Read, validate and (against the manifest) verify one room spec.

    Raises:
        SpecError: naming the file and the field that is wrong, unknown or edited by hand.
    """
    root = scenes_dir(root)
    path = Path(name_or_path)
    if path.suffix != ".json":
        try:
            parse_room_name(str(name_or_path))
        except ValueError as e:
            raise SpecError(str(e)) from None
        path = root / f"{name_or_path}.json"
    else:
        root = path.parent
    text = path.read_text() if path.exists() else None
    data = read_json(path)
    spec = from_dict(data, str(path))
    check_semantics(spec, str(path), catalog or load_catalog())
    if verify_manifest:
        entry = read_manifest(root)["rooms"].get(spec.name)
        if entry is None:
            raise SpecError(f"{path}: room {spec.name!r} is not in {root / MANIFEST}")
        if content_hash(dumps(spec)) != entry["hash"] or text != dumps(spec):
            changed = [k for k, h in part_hashes(spec).items() if entry["fields"].get(k) != h]
            changed += [k for k in entry["fields"] if k not in part_hashes(spec)]
            where = ", ".join(f"'{k}'" for k in changed) or "formatting"
            raise SpecError(f"{path}: field {where}: differs from the generated spec (content hash "
                            f"mismatch with {root / MANIFEST}); edited by hand or corrupted? "
                            f"Regenerate with `acrg-bench build-scenes --specs-only`")
    return spec


def load_room_set(root: Path | None = None, split: str | None = None, room_type: str | None = None,
                  catalog: Catalog | None = None) -> list[RoomSpec]:
    """All specs listed in the manifest, optionally filtered, in canonical order."""
    root = scenes_dir(root)
    names = sorted(read_manifest(root)["rooms"], key=lambda n: (ROOM_TYPES.index(parse_room_name(n)[0]), n))
    specs = [load_spec(n, root, catalog) for n in names]
    return [s for s in specs if (split is None or s.split == split) and (room_type is None or s.room_type == room_type)]
