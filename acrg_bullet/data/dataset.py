"""The offline dataset of a preset: the room caches plus the fixed val/test episode files."""

from __future__ import annotations

import logging
from pathlib import Path

from acrg_bullet.data.cache import CacheSettings, RoomCache, build_caches, cache_path
from acrg_bullet.data.episodes import RoomTable, make_episodes, save_episodes
from acrg_bullet.data.presets import Preset, data_dir
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.roomspec.store import load_spec

EPISODE_SEED = 2023  # the fixed episodes are part of the benchmark: never change it silently

log = logging.getLogger(__name__)


def preset_root(preset: Preset, override: str | Path | None = None) -> Path:
    return data_dir(override) / preset.name


def build_episode_files(preset: Preset, root: Path, specs: dict[str, RoomSpec] | None = None) -> dict[str, int]:
    """Write ``episodes_val.json`` and ``episodes_test.json`` from the built caches.

    With ``specs`` (room name -> spec), a cache built from another version of its spec is refused.
    """
    settings = CacheSettings.for_size(preset.size)
    specs = specs or {}
    counts = {}
    for split in ("val", "test"):
        rooms = preset.split_rooms(split)
        caches = [RoomCache(cache_path(root, r), settings, specs.get(r)) for r in rooms]
        try:
            tables = [RoomTable.from_cache(c) for c in caches]
            episodes = make_episodes(tables, preset.episodes_per_room, EPISODE_SEED, split)
        finally:
            for c in caches:
                c.close()
        save_episodes(root / f"episodes_{split}.json", episodes, split, EPISODE_SEED)
        counts[split] = len(episodes)
    return counts


def build_dataset(preset: Preset, rooms: list[str] | None = None, workers: int = 1, override: str | Path | None = None,
                  renderer: str | None = None, progress: bool = True, scenes_dir: str | Path | None = None,
                  assets_dir: str | Path | None = None, force: bool = False) -> tuple[list[dict], dict[str, int]]:
    """Build the caches of ``rooms`` (default: the preset's) and, when all are there, the episode files.

    Specs are read from ``scenes_dir`` and rooms loaded from the library ``assets_dir`` (defaults:
    :func:`~acrg_bullet.roomspec.store.scenes_dir`, :func:`~acrg_bullet.roomspec.catalog.assets_dir`).
    ``force`` rebuilds the caches of ``rooms`` even when up to date (each old one is kept until its new one is done).
    """
    root = preset_root(preset, override)
    wanted = rooms or list(preset.rooms)
    outside = [r for r in wanted if r not in preset.rooms]
    if outside:
        log.warning("rooms %s are not in preset %r; building their caches anyway", outside, preset.name)
    catalog = load_catalog(assets_dir)
    specs = [load_spec(r, scenes_dir, catalog) for r in wanted]
    results = build_caches(specs, root, CacheSettings.for_size(preset.size), workers, renderer, progress,
                           assets_dir=catalog.root, force=force)
    episodes: dict[str, int] = {}
    if all(cache_path(root, r).exists() for r in preset.rooms):
        # every room's spec, so that a cache left from an older spec is refused, not sampled from
        known = {s.name: s for s in specs}
        all_specs = {r: known.get(r) or load_spec(r, scenes_dir, catalog) for r in preset.rooms}
        episodes = build_episode_files(preset, root, all_specs)
    return results, episodes
