"""``acrg-bench verify``: read a preset's stored data end to end and say what is wrong with it.

Every room cache of the preset is opened with the preset's settings and the room's current spec
(:func:`~acrg_bullet.roomspec.store.load_spec`), so the stamps are checked (format version,
settings, spec hash), the tables against their digests, and every frame chunk is read, so HDF5
checks each Fletcher-32 checksum. The val/test episode files are loaded and checked against the
caches: each episode's room is one of the preset's rooms of that split, its start state is in the
room's graph and its stored ``L_opt`` equals the one the cache's path tables give
(:func:`~acrg_bullet.data.episodes.check_episodes`, the check ``build-scenes`` runs on frozen files).
For a preset with frozen episode files (``episodes/<preset>/``) each file must also be the frozen
one, and the frozen one made from the room specs of the scenes in use. Every feature
store under ``<root>/features/`` (:mod:`~acrg_bullet.data.features`) is checked per room: complete,
of this format, every file's SHA-256, and made from the room's cache as it is now (its ``cache``
stamp and state count).

:func:`repair` deletes the bad caches, rebuilds them (:func:`~acrg_bullet.data.dataset.build_dataset`,
which also rewrites the episode files once every cache is there). Feature stores are made by the
agents' ``acrg-bench features``, so repair only names that command for them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from acrg_bullet.data.cache import CacheError, CacheSettings, RoomCache, cache_path, rebuild_hint, spec_hash
from acrg_bullet.data.dataset import build_dataset, preset_root
from acrg_bullet.data.episodes import (
    ALLOW_FLAG,
    EpisodeFile,
    EpisodeFileError,
    RoomTable,
    check_episodes,
    check_report_path,
    frozen_paths,
    load_episode_file,
    other_specs_problem,
    rewrite_hint,
)
from acrg_bullet.data.features import FeatureStore, FeatureStoreError, list_stores, store_folder
from acrg_bullet.data.presets import Preset
from acrg_bullet.data.zoo import Zoo, ZooError
from acrg_bullet.roomspec.catalog import library_hash, load_catalog
from acrg_bullet.roomspec.spec import SpecError
from acrg_bullet.roomspec.store import load_spec

SPLIT_FILES = ("val", "test")
MAX_LISTED = 3  # problems listed per file (then "and N more")


@dataclass(frozen=True)
class Finding:
    """The verdict on one file: ``ok``, or what is wrong and how to fix it."""

    path: Path
    ok: bool
    problem: str = ""
    remedy: str = ""
    room: str | None = None  # the room of a cache (None for an episode file)
    note: str = ""  # said of a file that is ok
    store: str | None = None  # the feature store of a store's room folder (its room in ``room``)

    def line(self) -> str:
        if self.ok:
            return f"ok   {self.path}" + (f" ({self.note})" if self.note else "")
        return f"BAD  {self.path}: {self.problem}" + (f"; {self.remedy}" if self.remedy else "")


def verify_zoo(weights_dir: str | Path | None = None) -> list[Finding]:
    """One :class:`Finding` per zoo entry (file, sha256, the entries it depends on, the data it was measured
    on), plus one for the manifest's current versions and budget when they are wrong."""
    try:
        zoo = Zoo(weights_dir)
    except ZooError as err:
        return [Finding(err.path, False, err.problem, err.remedy)]
    out = []
    for key, problem in zoo.problems():
        path = zoo.root / f"{key}.safetensors" if key in zoo.manifest["entries"] else zoo.path
        out.append(Finding(path, problem is None, problem or "", note="" if problem else f"zoo:{key}"))
    return out


def _listed(problems: list[str]) -> str:
    more = len(problems) - MAX_LISTED
    return "; ".join(problems[:MAX_LISTED]) + (f"; and {more} more" if more > 0 else "")


def verify_preset(preset: Preset, override: str | Path | None = None, scenes_dir: str | Path | None = None,
                  assets_dir: str | Path | None = None, progress: bool = True,
                  on_finding: Callable[[Finding], None] | None = None,
                  episodes_dir: str | Path | None = None) -> list[Finding]:
    """Check every cache, episode file and feature store room of ``preset``; one :class:`Finding` each, in order.

    ``episodes_dir``: the frozen episode files' folder (default :func:`~acrg_bullet.data.episodes.episodes_dir`).
    """
    root = preset_root(preset, override)
    stores = list_stores(root)
    settings = CacheSettings.for_size(preset.size)
    catalog = load_catalog(assets_dir)
    library = library_hash(assets_dir)
    findings: list[Finding] = []
    tables: dict[str, RoomTable] = {}  # of the caches that are ok
    hashes: dict[str, str] = {}  # room -> the content hash of its spec in the scenes in use
    stamps: dict[str, tuple[str, int]] = {}  # room -> (content stamp, states) of the caches that are ok

    def found(f: Finding) -> None:
        findings.append(f)
        if on_finding:
            on_finding(f)
        bar.update()

    bar = tqdm(total=len(preset.rooms) * (1 + len(stores)) + len(SPLIT_FILES), unit="file", desc="verify",
               disable=not progress)
    try:
        for room in preset.rooms:
            path = cache_path(root, room)
            try:
                spec = load_spec(room, scenes_dir, catalog)
            except (SpecError, ValueError) as err:
                found(Finding(path, False, f"its room spec cannot be loaded, so its spec hash is unchecked ({err})",
                              f"regenerate the spec with `acrg-bench build-scenes --specs-only --rooms {room}`"))
                continue
            hashes[room] = spec_hash(spec)
            try:
                with RoomCache(path, settings, spec, library) as cache:
                    bad = cache.check_frames()
                    if bad:
                        found(Finding(path, False, f"{len(bad)} damaged frame chunks: {_listed(bad)}",
                                      rebuild_hint(path, room), room))
                        continue
                    tables[room] = RoomTable.from_cache(cache)
                    stamps[room] = (cache.content_stamp, cache.graph.n_states)
                    found(Finding(path, True, room=room))
            except CacheError as err:
                found(Finding(path, False, err.problem, err.remedy, room))
        frozen = frozen_paths(preset.name, episodes_dir)
        for split in SPLIT_FILES:
            found(_verify_episodes(root / f"episodes_{split}.json", preset, split, tables,
                                   frozen and frozen[split], hashes))
        for store in stores:
            for room in preset.rooms:
                found(_verify_store(store_folder(root, store, room), store, room, stamps.get(room)))
    finally:
        bar.close()
    return findings


def _verify_episodes(path: Path, preset: Preset, split: str, tables: dict[str, RoomTable],
                     frozen: Path | None = None, hashes: dict[str, str] | None = None) -> Finding:
    """An episode file: readable, the preset's count and rooms, each episode against its cache, and (``frozen``)
    the same as the preset's frozen file, which was made from the room specs whose hashes are ``hashes``."""
    try:
        file = load_episode_file(path, split)
    except EpisodeFileError as err:
        return Finding(path, False, err.problem, err.remedy)
    episodes = file.episodes
    rooms = preset.split_rooms(split)
    problems = []
    remedy = rewrite_hint(path)
    want = preset.episodes_per_room * len(rooms)
    if len(episodes) != want:
        problems.append(f"{len(episodes)} episodes; preset {preset.name} has {want} ({preset.episodes_per_room} "
                        f"per {split} room)")
    outside = [e for e in episodes if e.room not in rooms]
    problems += [f"{e.episode_id}: room {e.room} is not a {split} room of preset {preset.name}" for e in outside]
    mismatches, unchecked = check_episodes([e for e in episodes if e.room in rooms], tables)
    if frozen is not None:
        frozen_problems = _against_frozen(file, frozen, rooms, hashes or {})
        problems += frozen_problems
        if mismatches and not frozen_problems:  # the frozen set, as committed: a rebuild cannot fix the caches
            remedy = (f"these caches give other shortest paths than the frozen episodes of {frozen} were made "
                      f"from (see {check_report_path(path.parent)}); evaluation refuses them unless "
                      f"{ALLOW_FLAG}=True")
    problems += [m.message() for m in mismatches]
    if problems:
        return Finding(path, False, f"{len(problems)} problems: {_listed(problems)}", remedy)
    note = f"not checked against the damaged caches of {', '.join(sorted(unchecked))}" if unchecked else ""
    what = f"{len(episodes)} episodes" + (f", the frozen set {frozen}" if frozen is not None else "")
    return Finding(path, True, note=what + (f"; {note}" if note else ""))


def _against_frozen(file: EpisodeFile, frozen: Path, rooms: list[str], hashes: dict[str, str]) -> list[str]:
    """How an episode file differs from the frozen one, and whether the frozen one was made from other specs."""
    try:
        ref = load_episode_file(frozen, file.split)
    except EpisodeFileError as err:
        return [f"the frozen file: {err}"]
    problems = []
    if ref.episodes != file.episodes:
        mine = set(file.episodes)
        differ = sum(e not in mine for e in ref.episodes)
        problems.append(f"not the frozen set {frozen} ({differ} of its {len(ref.episodes)} episodes missing or "
                        f"different here)")
    made = (ref.made_from or {}).get("rooms", {})
    other = [{"room": r, "frozen_spec_hash": (made.get(r) or {}).get("spec_hash"), "spec_hash": hashes[r]}
             for r in rooms if ref.made_from and r in hashes and (made.get(r) or {}).get("spec_hash") != hashes[r]]
    if other:
        problems.append(f"the frozen set {frozen} was {other_specs_problem(other)}")
    return problems


def _verify_store(folder: Path, store: str, room: str, cache: tuple[str, int] | None) -> Finding:
    """One room of a feature store: complete, digests, and made from the room's cache (``(stamp, states)``)."""
    try:
        with FeatureStore(folder, verify=True) as fs:
            if cache is None:
                return Finding(folder, True, room=room, store=store, note="not checked against the damaged cache")
            stamp, n = cache
            if fs.stamps.get("cache") != stamp:
                raise FeatureStoreError(fs.meta_path, "made from another version of the room cache (stamp 'cache' "
                                                      f"is {str(fs.stamps.get('cache'))[:12]}, the cache's is "
                                                      f"{stamp[:12]})")
            if fs.n_states != n:
                raise FeatureStoreError(fs.meta_path, f"{fs.n_states} states, the room cache has {n}")
            return Finding(folder, True, room=room, store=store)
    except FeatureStoreError as err:
        return Finding(folder, False, err.problem, err.remedy, room, store=store)


def repair(preset: Preset, findings: list[Finding], override: str | Path | None = None,
           scenes_dir: str | Path | None = None, assets_dir: str | Path | None = None, renderer: str | None = None,
           progress: bool = True, workers: int = 1, episodes_dir: str | Path | None = None) -> list[str]:
    """Delete the caches ``findings`` call bad (and their partial builds), rebuild them, rewrite the
    episode files; returns the rooms rebuilt. A bad spec is not repaired here (``build-scenes --specs-only``)."""
    findings = [f for f in findings if f.store is None]  # feature stores: `acrg-bench features` rebuilds them
    rooms = sorted({f.room for f in findings if not f.ok and f.room is not None})
    root = preset_root(preset, override)
    for r in rooms:
        cache_path(root, r).unlink(missing_ok=True)
        cache_path(root, r).with_suffix(".h5.part").unlink(missing_ok=True)
    if rooms or any(not f.ok for f in findings):
        build_dataset(preset, rooms or None, workers, override, renderer, progress, scenes_dir, assets_dir,
                      episodes_dir=episodes_dir)
    return rooms

