"""``make demo`` on the built-in room set: verify it, regenerate a sample, draw one room per type."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from acrg_bullet.catalog import load_catalog
from acrg_bullet.config import ROOM_TYPES, TARGET_CATEGORIES
from acrg_bullet.scenes.generator import generate_room
from acrg_bullet.scenes.show import show_scene
from acrg_bullet.scenes.spec import dumps
from acrg_bullet.scenes.store import load_room_set, scenes_dir

DEMO_ROOMS = ("Kitchen_07", "LivingRoom_03", "Bedroom_12", "Bathroom_22")


def stack_images(paths: list[Path], out: Path) -> Path:
    """Stack PNGs vertically (padded to the widest) into one contact sheet."""
    imgs = [cv2.imread(str(p)) for p in paths]
    width = max(i.shape[1] for i in imgs)
    imgs = [np.pad(i, ((0, 0), (0, width - i.shape[1]), (0, 0)), constant_values=255) for i in imgs]
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), np.concatenate(imgs, axis=0))
    return out


def demo(out: Path, rooms: tuple[str, ...] = DEMO_ROOMS) -> int:
    catalog = load_catalog()
    # 1. the committed room set loads and verifies against its manifest
    t0 = time.perf_counter()
    specs = load_room_set()
    print(f"[1/3] {len(specs)} room specs in {scenes_dir()} verified in {time.perf_counter() - t0:.1f}s")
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
        print(f"[2/3] regenerated {name} in {time.perf_counter() - t0:.2f}s: "
              f"{'byte-identical to the committed spec' if same else 'DIFFERS from the committed spec'}")
        if not same:
            return 1
    # 3. pictures: top-down map and camera views per room, stacked into one sheet
    with tempfile.TemporaryDirectory() as tmp:
        pngs = [show_scene(n, Path(tmp) / f"{n}.png", catalog=catalog, views=4, size=224) for n in rooms]
        sheet = stack_images(pngs, out / "rooms.png")
    print(f"[3/3] wrote {sheet}")
    return 0
