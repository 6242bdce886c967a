"""The offline dataset of a preset: the room caches plus the fixed val/test episode files.

A preset with frozen episode files (``episodes/<preset>/``, :func:`~acrg_bullet.data.episodes.frozen_paths`)
gets those, checked against its caches (the check report ``<data>/<preset>/episodes_check.json``); a
preset without them gets episodes generated from its caches, as before frozen files existed.
"""

from __future__ import annotations

import logging
import os
from dataclasses import asdict
from pathlib import Path

from acrg_bullet.data.cache import CacheSettings, RoomCache, build_caches, cache_path
from acrg_bullet.data.episodes import (
    EVAL_SPLITS,
    MIN_L_OPT,
    SAMPLER_VERSION,
    RoomTable,
    check_frozen_split,
    check_report_path,
    freeze_folder,
    frozen_paths,
    load_episode_file,
    make_episodes,
    save_episodes,
    write_check_report,
)
from acrg_bullet.data.parallel import Backend
from acrg_bullet.data.presets import Preset, data_dir
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.folders import checkout_commit
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.roomspec.store import load_spec

EPISODE_SEED = 2023  # the fixed episodes are part of the benchmark: never change it silently

log = logging.getLogger(__name__)


def preset_root(preset: Preset, override: str | Path | None = None) -> Path:
    return data_dir(override) / preset.name


def provenance(preset: Preset, caches: list[RoomCache], specs: dict[str, RoomSpec] | None = None,
               commit: bool = False) -> dict:
    """What episodes made from ``caches`` depend on: a frozen file's ``made_from`` header.

    Per room the room spec's content hash (the manifest's ``hash``), the renderer and the cache's
    ``content_stamp``; the cache settings that matter (frame size, field of view, grid, horizons,
    visibility: ``min_pixels`` and ``visibility_distance``), the asset library's hash and version, the
    room generator's version, ``episodes_per_room``, the seed, the sampler version and the code version
    (``commit``: also the git commit of the checkout).
    """
    from acrg_bullet import __version__
    from acrg_bullet.library.write import LIBRARY_VERSION

    settings = {k: v for k, v in asdict(CacheSettings.for_size(preset.size)).items() if k != "format"}
    settings["horizons"] = list(settings["horizons"])
    renderers = sorted({c.renderer for c in caches})
    generators = sorted({s.generator_version for s in (specs or {}).values()})
    libraries = sorted({str(c.file.attrs["library_hash"]) for c in caches})
    out = {"preset": preset.name, "episodes_per_room": preset.episodes_per_room, "seed": EPISODE_SEED,
           "sampler_version": SAMPLER_VERSION, "min_l_opt": MIN_L_OPT, "cache_settings": settings,
           "renderer": renderers[0] if len(renderers) == 1 else renderers,
           "generator_version": generators[0] if len(generators) == 1 else (generators or None),
           "library_version": LIBRARY_VERSION,
           "library_hash": libraries[0] if len(libraries) == 1 else libraries,
           "acrg_bench_version": __version__}
    if commit:
        out["commit"] = checkout_commit()
    out["rooms"] = {c.room: {"spec_hash": str(c.file.attrs["spec_hash"]), "renderer": c.renderer,
                             "cache_stamp": c.content_stamp} for c in caches}
    return out


def build_episode_files(preset: Preset, root: Path, specs: dict[str, RoomSpec] | None = None,
                        episodes_dir: str | os.PathLike | None = None, freeze: bool = False) -> dict[str, int]:
    """Write ``episodes_val.json`` and ``episodes_test.json`` into ``root`` from the built caches.

    With frozen files for the preset (in ``episodes_dir``, default :func:`~acrg_bullet.data.episodes.episodes_dir`)
    they are checked against the caches, copied byte for byte, and the check report
    ``episodes_check.json`` is written beside them (:func:`~acrg_bullet.data.episodes.check_frozen_split`);
    mismatches are logged. Without, the episodes are generated from the caches (seed :data:`EPISODE_SEED`).
    ``freeze`` generates them and writes them as the preset's frozen files first (a maintainer's step).
    With ``specs`` (room name -> spec), a cache built from another version of its spec is refused.
    """
    settings = CacheSettings.for_size(preset.size)
    specs = specs or {}
    if freeze:
        folder = freeze_folder(preset.name, episodes_dir)
        frozen = {s: folder / f"episodes_{s}.json" for s in EVAL_SPLITS}
    else:
        frozen = frozen_paths(preset.name, episodes_dir)
    counts, checked = {}, {}
    for split in EVAL_SPLITS:
        rooms = preset.split_rooms(split)
        caches = [RoomCache(cache_path(root, r), settings, specs.get(r)) for r in rooms]
        try:
            tables = [RoomTable.from_cache(c) for c in caches]
            if frozen is None:  # no frozen set: generate from these caches
                episodes = make_episodes(tables, preset.episodes_per_room, EPISODE_SEED, split)
                save_episodes(root / f"episodes_{split}.json", episodes, split, EPISODE_SEED)
                counts[split] = len(episodes)
                continue
            current = provenance(preset, caches, specs, commit=freeze)
            if freeze:
                episodes = make_episodes(tables, preset.episodes_per_room, EPISODE_SEED, split)
                save_episodes(frozen[split], episodes, split, EPISODE_SEED, made_from=current)
                log.info("froze %d %s episodes into %s", len(episodes), split, frozen[split])
            file = load_episode_file(frozen[split], split)
            checked[split] = check_frozen_split(file, rooms, {t.room: t for t in tables}, current,
                                                preset.episodes_per_room)
        finally:
            for c in caches:
                c.close()
        atomic_write(root / f"episodes_{split}.json", file.text)  # the frozen file, byte for byte
        counts[split] = len(file.episodes)
    if frozen is None:
        check_report_path(root).unlink(missing_ok=True)  # a report of an earlier frozen set no longer applies
        return counts
    report = write_check_report(root, preset.name, checked)
    if not report["ok"]:
        problems = sum(len(s["problems"]) for s in checked.values())
        log.warning("%s: %d frozen episodes mismatch the caches in %s%s; evaluation refuses them unless "
                    "allow_episode_mismatch=True", check_report_path(root), report["mismatching"], root,
                    f" and the frozen set has {problems} problems" if problems else "")
    return counts


def build_dataset(preset: Preset, rooms: list[str] | None = None, workers: int = 1, override: str | Path | None = None,
                  renderer: str | None = None, progress: bool = True, scenes_dir: str | Path | None = None,
                  assets_dir: str | Path | None = None, force: bool = False, episodes_dir: str | Path | None = None,
                  freeze_episodes: bool = False, backend: Backend | None = None
                  ) -> tuple[list[dict], dict[str, int]]:
    """Build the caches of ``rooms`` (default: the preset's) and, when all are there, the episode files.

    The episode files are the preset's frozen ones when it has them (in ``episodes_dir``), checked and
    copied, else generated (:func:`build_episode_files`); ``freeze_episodes`` first writes newly generated
    ones as the frozen files, and needs every cache of the preset.

    Specs are read from ``scenes_dir`` and rooms loaded from the library ``assets_dir`` (defaults:
    :func:`~acrg_bullet.roomspec.store.scenes_dir`, :func:`~acrg_bullet.roomspec.catalog.assets_dir`).
    ``force`` rebuilds the caches of ``rooms`` even when up to date (each old one is kept until its new one is done).
    ``backend`` runs the rooms as Ray tasks or local processes (default: ``workers`` local processes).
    """
    root = preset_root(preset, override)
    wanted = rooms or list(preset.rooms)
    outside = [r for r in wanted if r not in preset.rooms]
    if outside:
        log.warning("rooms %s are not in preset %r; building their caches anyway", outside, preset.name)
    catalog = load_catalog(assets_dir)
    specs = [load_spec(r, scenes_dir, catalog) for r in wanted]
    results = build_caches(specs, root, CacheSettings.for_size(preset.size), workers, renderer, progress,
                           assets_dir=catalog.root, force=force, backend=backend)
    episodes: dict[str, int] = {}
    if all(cache_path(root, r).exists() for r in preset.rooms):
        # every room's spec, so that a cache left from an older spec is refused, not sampled from
        known = {s.name: s for s in specs}
        all_specs = {r: known.get(r) or load_spec(r, scenes_dir, catalog) for r in preset.rooms}
        episodes = build_episode_files(preset, root, all_specs, episodes_dir, freeze_episodes)
    elif freeze_episodes:
        missing = [r for r in preset.rooms if not cache_path(root, r).exists()]
        raise ValueError(f"--freeze-episodes needs every cache of preset {preset.name}; missing {missing} in {root} "
                         f"(build them with `acrg-bench build-scenes --preset {preset.name}`)")
    return results, episodes
