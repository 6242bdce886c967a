"""Build the room set: generate specs (in parallel, resumable) and keep the manifest current."""

from __future__ import annotations

import logging
import multiprocessing as mp
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from acrg_bullet.config import all_room_names, parse_room_name
from acrg_bullet.library.write import LIBRARY_VERSION
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.spec import SpecError
from acrg_bullet.roomspec.store import load_spec, read_manifest, save_spec, write_manifest
from acrg_bullet.scenes.generator import GENERATOR_VERSION, generate_room

log = logging.getLogger(__name__)


@dataclass
class RoomStats:
    """What building one room cost and gave (for bench/ and the build summary)."""

    name: str
    seconds: float
    rejections: int
    reasons: list[str]
    walkable: int
    objects: int
    target_categories: int
    clutter: int = 0  # non-target objects standing on something


def _stats(result) -> RoomStats:
    from acrg_bullet.config import TARGET_CATEGORIES

    spec = result.spec
    return RoomStats(spec.name, round(result.seconds, 3), spec.rejections, result.reasons,
                     len(result.report.walkable), len(spec.bodies),
                     len({b.kind for b in spec.bodies} & set(TARGET_CATEGORIES)),
                     sum(b.parent is not None and b.kind not in TARGET_CATEGORIES for b in spec.bodies))


def _work(args: tuple[str, str | None]):
    name, assets = args
    result = generate_room(name, load_catalog(assets))
    return result.spec, _stats(result)


def resolve_rooms(rooms: Iterable[str] | None) -> list[str]:
    """Room names from ``--rooms`` (names or room types); all 120 when empty."""
    if not rooms:
        return all_room_names()
    out = []
    for r in rooms:
        if r in {"Kitchen", "LivingRoom", "Bedroom", "Bathroom"}:
            out += [n for n in all_room_names() if n.startswith(r + "_")]
        else:
            parse_room_name(r)  # raises naming the bad value
            out.append(r)
    return list(dict.fromkeys(out))


def up_to_date(name: str, root: Path, assets: str | None = None) -> bool:
    try:
        spec = load_spec(name, root, load_catalog(assets))
    except (SpecError, FileNotFoundError, KeyError):
        return False
    return spec.generator_version == GENERATOR_VERSION


def build_specs(root: Path, rooms: list[str], workers: int = 1, force: bool = False,
                assets: str | None = None, progress: bool = True) -> list[RoomStats]:
    """Generate the specs of ``rooms`` into ``root``; skips up-to-date ones unless ``force``."""
    root.mkdir(parents=True, exist_ok=True)
    manifest = read_manifest(root)
    if manifest.get("generator_version") not in (None, GENERATOR_VERSION):
        log.warning("manifest from generator %s; rebuilding with %s", manifest["generator_version"], GENERATOR_VERSION)
        manifest = {"rooms": {}}
    entries = dict(manifest["rooms"])
    todo = [n for n in rooms if force or not up_to_date(n, root, assets)]
    stats: list[RoomStats] = []
    bar = tqdm(total=len(todo), unit="room", disable=not progress, desc="rooms")
    jobs = [(n, assets) for n in todo]
    pool = mp.get_context("spawn").Pool(workers) if workers > 1 and len(todo) > 1 else None
    try:
        results = pool.imap(_work, jobs) if pool else map(_work, jobs)
        for spec, st in results:
            entries[spec.name] = save_spec(spec, root)
            write_manifest(root, entries, GENERATOR_VERSION, LIBRARY_VERSION)  # after each room: resumable
            stats.append(st)
            bar.set_postfix_str(f"{spec.name} {st.seconds:.1f}s rej={st.rejections}")
            bar.update()
    finally:
        bar.close()
        if pool:
            pool.close()
            pool.join()
    write_manifest(root, entries, GENERATOR_VERSION, LIBRARY_VERSION)
    return stats
