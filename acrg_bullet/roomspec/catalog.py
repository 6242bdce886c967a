"""The asset catalog: metadata of every asset, read from ``assets/catalog.json`` (one place)."""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from acrg_bullet.roomspec.folders import data_folder

ASSETS_ENV = "ACRG_ASSETS_DIR"
WALK_ON_KINDS = frozenset({"Rug", "BathMat"})  # kinds the agent walks over: not obstacles for the grid or the checks


def assets_dir(override: str | os.PathLike | None = None) -> Path:
    """The asset library folder: ``override``, ``$ACRG_ASSETS_DIR``, the checkout's or the packaged ``assets/``."""
    return data_folder("assets", ASSETS_ENV, override)


@dataclass(frozen=True)
class SurfaceInfo:
    """A horizontal area objects can stand on, in the asset frame (written by the library, read here).

    ``z`` is the height of the surface above the asset origin; the extent is the rectangle
    ``[xmin, xmax] x [ymin, ymax]``; ``clearance`` is the free height above it (a shelf under
    another shelf), None when open above.
    """

    name: str
    z: float
    xmin: float
    xmax: float
    ymin: float
    ymax: float
    clearance: float | None = None


@dataclass(frozen=True)
class AssetInfo:
    """One asset's metadata (see :func:`acrg_bullet.library.write.catalog_entry`)."""

    asset: str
    kind: str
    variant: int
    is_target: bool
    placement: str
    bounds: tuple[tuple[float, float, float], tuple[float, float, float]]
    footprint: tuple[float, float]
    height: float
    surfaces: tuple[SurfaceInfo, ...]
    anchors: dict[str, tuple[tuple[float, float, float], ...]]
    mount_height: float
    mass: float
    tags: tuple[str, ...]
    urdf: str

    def urdf_path(self, root: Path | None = None) -> Path:
        return (root or assets_dir()) / self.urdf


class Catalog:
    """Asset id -> :class:`AssetInfo`, with look-ups by kind."""

    def __init__(self, entries: list[AssetInfo], root: Path):
        self.root = root
        self.assets = {e.asset: e for e in entries}
        self.by_kind: dict[str, list[AssetInfo]] = {}
        for e in entries:
            self.by_kind.setdefault(e.kind, []).append(e)

    def __getitem__(self, asset: str) -> AssetInfo:
        try:
            return self.assets[asset]
        except KeyError:
            raise KeyError(f"unknown asset {asset!r}; not in {self.root / 'catalog.json'}") from None

    def __contains__(self, asset: str) -> bool:
        return asset in self.assets

    def variants(self, kind: str, tag: str | None = None) -> list[AssetInfo]:
        """Variants of ``kind``; with ``tag``, those tagged so (or all when none is tagged)."""
        if kind not in self.by_kind:
            raise KeyError(f"unknown asset kind {kind!r}; not in {self.root / 'catalog.json'}")
        vs = self.by_kind[kind]
        if tag is not None and any(v.tags for v in vs):
            vs = [v for v in vs if tag in v.tags]
        return vs


def _entry(d: dict) -> AssetInfo:
    return AssetInfo(
        asset=d["asset"], kind=d["kind"], variant=d["variant"], is_target=d["is_target"],
        placement=d["placement"],
        bounds=(tuple(d["bounds"][0]), tuple(d["bounds"][1])),  # type: ignore[arg-type]
        footprint=tuple(d["footprint"]), height=d["height"],  # type: ignore[arg-type]
        surfaces=tuple(SurfaceInfo(**s) for s in d["surfaces"]),
        anchors={k: tuple(tuple(p) for p in v) for k, v in d["anchors"].items()},  # type: ignore[misc]
        mount_height=d["mount_height"], mass=d["mass"], tags=tuple(d["tags"]), urdf=d["urdf"],
    )


@lru_cache(maxsize=4)
def _load(root: str) -> Catalog:
    path = Path(root) / "catalog.json"
    if not path.exists():
        raise FileNotFoundError(
            f"{path} not found: write the asset library with `acrg-bench build-assets`"
        )
    data = json.loads(path.read_text())
    return Catalog([_entry(d) for d in data["assets"]], Path(root))


def load_catalog(root: str | os.PathLike | None = None) -> Catalog:
    """The catalog of the library in ``root`` (default :func:`assets_dir`)."""
    return _load(str(assets_dir(root)))


@lru_cache(maxsize=4)
def _library_hash(root: str) -> str:
    h = hashlib.sha256()
    for path in sorted(Path(root).rglob("*")):
        if path.is_file() and not path.name.startswith("."):
            h.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


def library_hash(root: str | os.PathLike | None = None) -> str:
    """Content hash of the asset library (every file's path and bytes): what a cache's frames were rendered from."""
    return _library_hash(str(assets_dir(root)))
