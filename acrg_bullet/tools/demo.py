"""``acrg-bench demo-sim``: the simulator's part of ``make demo`` (``agents.demo`` runs it as its first stage).

1. verify the committed room set against its manifest; 2. regenerate a sample of rooms and
compare bytes; 3. build the preset's offline caches and episode files (resumable);
4. evaluate the reference agents (random, shortest path) on the preset's test episodes;
5. draw one room per type and one episode.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from acrg_bullet.config import ROOM_TYPES, TARGET_CATEGORIES
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.spec import dumps
from acrg_bullet.roomspec.store import load_room_set
from acrg_bullet.roomspec.store import scenes_dir as resolve_scenes_dir
from acrg_bullet.scenes.generator import generate_room
from acrg_bullet.tools.show_scene import show_scene

DEMO_ROOMS = ("Kitchen_07", "LivingRoom_03", "Bedroom_12", "Bathroom_22")
STEPS = 5


def stack_images(paths: list[Path], out: Path) -> Path:
    """Stack PNGs vertically (padded to the widest) into one contact sheet."""
    imgs = [cv2.imread(str(p)) for p in paths]
    width = max(i.shape[1] for i in imgs)
    imgs = [np.pad(i, ((0, 0), (0, width - i.shape[1]), (0, 0)), constant_values=255) for i in imgs]
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), np.concatenate(imgs, axis=0))
    return out


def demo(out: Path, rooms: tuple[str, ...] = DEMO_ROOMS, preset: str = "mini", workers: int = 2,
         data_dir: str | None = None, scenes_dir: str | None = None, assets_dir: str | None = None) -> int:
    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.presets import get_preset
    from acrg_bullet.task.env import ObjectNavEnv
    from acrg_bullet.task.evaluate import evaluate
    from acrg_bullet.task.references import RandomAgent, ShortestPathAgent, shortest_path_oracle
    from acrg_bullet.tools.show_episode import show_episode

    catalog = load_catalog(assets_dir)
    # 1. the committed room set loads and verifies against its manifest
    t0 = time.perf_counter()
    specs = load_room_set(scenes_dir, catalog=catalog)
    print(f"[1/{STEPS}] {len(specs)} room specs in {resolve_scenes_dir(scenes_dir)} verified in "
          f"{time.perf_counter() - t0:.1f}s")
    for rt in ROOM_TYPES:
        mine = [s for s in specs if s.room_type == rt]
        cats = [len({b.kind for b in s.bodies} & set(TARGET_CATEGORIES)) for s in mine]
        print(f"      {rt:<10} {len(mine):>3} rooms, {np.mean([len(s.bodies) for s in mine]):5.1f} bodies, "
              f"{np.mean(cats):4.1f} target categories per room")
    # 2. generation is deterministic: regenerate a sample and compare bytes
    by_name = {s.name: s for s in specs}
    for name in rooms:
        t0 = time.perf_counter()
        fresh = generate_room(name, catalog).spec
        same = name in by_name and dumps(fresh) == dumps(by_name[name])
        print(f"[2/{STEPS}] regenerated {name} in {time.perf_counter() - t0:.2f}s: "
              f"{'byte-identical to the committed spec' if same else 'DIFFERS from the committed spec'}")
        if not same:
            return 1
    # 3. the preset's offline caches and episode files
    p = get_preset(preset)
    t0 = time.perf_counter()
    results, episodes = build_dataset(p, workers=workers, override=data_dir, scenes_dir=scenes_dir,
                                      assets_dir=assets_dir)
    built = sum(r["states"] for r in results)
    print(f"[3/{STEPS}] {preset} preset: {len(p.rooms)} rooms at {p.size} px; built {len(results)} caches "
          f"({built} states) in {time.perf_counter() - t0:.0f}s; episodes {episodes}")
    for r in results:
        for w in r["warnings"]:
            print(f"      WARNING {w}")
    # 4. reference agents on the test episodes (a reduced-scale run below paper)
    env = ObjectNavEnv(preset, "test", observations=("detections",), data_dir=data_dir)
    print(f"[4/{STEPS}] reference policies on {len(env.episodes)} {preset} test episodes (reduced scale):")
    print(f"      {'policy':<14} {'SR':>6} {'SPL':>6} {'SR L>=5':>8} {'SPL L>=5':>9}")
    for name, agent in (("Random", RandomAgent(0)), ("Shortest path", ShortestPathAgent(shortest_path_oracle(env)))):
        t = evaluate(env, agent).table((1, 5))
        print(f"      {name:<14} {t['all']['SR']:>6.3f} {t['all']['SPL']:>6.3f} {t['L>=5']['SR']:>8.3f} "
              f"{t['L>=5']['SPL']:>9.3f}")
    env.close()
    # 5. pictures: top-down map and camera views per room, and one episode
    with tempfile.TemporaryDirectory() as tmp:
        pngs = [show_scene(n, Path(tmp) / f"{n}.png", scenes_dir, catalog=catalog, views=4, size=224) for n in rooms]
        sheet = stack_images(pngs, out / "rooms.png")
    ep = show_episode(preset, "test", 0, out / "episode.png", data_dir, scenes_dir, assets_dir)
    print(f"[5/{STEPS}] wrote {sheet} and {ep}")
    return 0
