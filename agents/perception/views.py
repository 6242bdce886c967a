"""Off-grid training views: RGB, ground-truth depth and category presence rendered live by headless EGL.

The grid's 16 views per cell (8 headings x 2 horizons) are too few and too correlated for a depth
network, so ``pretrain`` adds ``--extra-views`` views per train room at random positions in the
walkable area (up to a quarter cell off the lattice), random headings (0-360) and random pitches
(-15 to 45 degrees down). EGL's shading differs from TinyRenderer's, which is augmentation as
well; where EGL fails, TinyRenderer renders them. One HDF5 file per room,
``<data>/<preset>/perception/views/<renderer>/<Room>.h5``, written atomically and stamped with the room
spec's hash, the asset library's hash, the renderer, the seed and the count: a file made from
anything else is rebuilt.
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np
import pybullet as p

from acrg_bullet.config import FOV_DEG, GRID_SIZE, TARGET_CATEGORIES
from acrg_bullet.data.cache import DEPTH_SCALE, quantise_depth, spec_hash
from acrg_bullet.roomspec.catalog import library_hash, load_catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import RendererError, connect_rendering, view_matrix
from acrg_bullet.sim.visibility import instance_ids, instance_stats, min_pixels
from acrg_bullet.sim.world import load_room

log = logging.getLogger(__name__)
VIEWS_FORMAT = 2  # 2: "auto" asks for EGL first (1 took resolve_backend's auto, TinyRenderer here)
PITCH_RANGE = (-15.0, 45.0)  # degrees down; the grid has 0 and 30
OFFSET = GRID_SIZE / 4  # how far off the lattice point a view may stand, metres


@dataclass(frozen=True)
class ViewSet:
    """The extra views of one room, in memory: ``rgb`` uint8 [n,S,S,3], ``depth_mm`` uint16 [n,S,S],
    ``presence`` bool [n,22] (a category has at least ``min_pixels`` visible pixels)."""

    rgb: np.ndarray
    depth_mm: np.ndarray
    presence: np.ndarray
    renderer: str


def views_path(preset_root: Path, room: str, renderer: str = "auto") -> Path:
    """One file per room and requested renderer, so that runs asking for different ones do not take turns."""
    return preset_root / "perception" / "views" / renderer / f"{room}.h5"


def _stamps(spec: RoomSpec, n: int, size: int, seed: int, renderer: str) -> dict[str, str]:
    return {"format": str(VIEWS_FORMAT), "spec_hash": spec_hash(spec), "library_hash": library_hash(),
            "n": str(n), "size": str(size), "seed": str(seed), "renderer_request": renderer}


def render_views(spec: RoomSpec, n: int, size: int, seed: int, renderer: str = "auto") -> ViewSet:
    """Render ``n`` random off-grid views of ``spec`` (seeded by ``seed`` and the room name)."""
    rng = np.random.default_rng([seed, *spec.name.encode()])
    client, rend = _connect(renderer, size)
    try:
        room = load_room(spec, client, load_catalog())
        cells = walkable_cells(room, walk_on_ids(room))
        ids = instance_ids(room)
        kinds = {b.id: b.kind for b in spec.bodies}
        cat = np.array([TARGET_CATEGORIES.index(kinds[i]) if kinds[i] in TARGET_CATEGORIES else -1 for i in ids])
        need = min_pixels(size)
        rgb = np.zeros((n, size, size, 3), np.uint8)
        depth = np.zeros((n, size, size), np.uint16)
        presence = np.zeros((n, len(TARGET_CATEGORIES)), bool)
        for k in range(n):
            x, y = cell_xy(cells[int(rng.integers(len(cells)))])
            x, y = x + rng.uniform(-OFFSET, OFFSET), y + rng.uniform(-OFFSET, OFFSET)
            frame = rend.render(view_matrix(x, y, rng.uniform(0, 360), rng.uniform(*PITCH_RANGE)), size, FOV_DEG)
            rgb[k], depth[k] = frame.rgb, quantise_depth(frame.depth)
            st = instance_stats(frame, room, ids)
            seen = cat[(st.pixels >= need) & (cat >= 0)]
            presence[k, seen] = True
        return ViewSet(rgb, depth, presence, rend.backend)
    finally:
        rend.close()
        p.disconnect(client)


def _connect(renderer: str, size: int):
    """A rendering client: ``auto`` asks for EGL (its shading differs from the caches' TinyRenderer, which
    is augmentation too) and falls back to TinyRenderer where EGL does not work."""
    if renderer != "auto":
        return connect_rendering(renderer, size)
    try:
        return connect_rendering("egl", size)
    except RendererError as e:
        log.info("extra views: EGL unavailable (%s); using TinyRenderer", e)
        return connect_rendering("tiny", size)


def load_or_render_views(preset_root: Path, spec: RoomSpec, n: int, size: int, seed: int,
                         renderer: str = "auto") -> ViewSet:
    """The room's extra views from its file when its stamps match, else rendered and written (atomically)."""
    path = views_path(preset_root, spec.name, renderer)
    want = _stamps(spec, n, size, seed, renderer)
    if path.exists():
        try:
            with h5py.File(path, "r") as f:
                if json.loads(f.attrs["stamps"]) == want:
                    return ViewSet(f["rgb"][:], f["depth_mm"][:], f["presence"][:].astype(bool),
                                   str(f.attrs["renderer"]))
        except (OSError, KeyError, ValueError):
            pass  # unreadable or from another version: render again
    views = render_views(spec, n, size, seed, renderer)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".h5.part")
    with h5py.File(tmp, "w") as f:
        f.create_dataset("rgb", data=views.rgb, compression="gzip", compression_opts=1)
        f.create_dataset("depth_mm", data=views.depth_mm, compression="gzip", compression_opts=1)
        f.create_dataset("presence", data=views.presence.astype(np.uint8))
        f.attrs["stamps"] = json.dumps(want)
        f.attrs["renderer"] = views.renderer
        f.attrs["depth_scale"] = DEPTH_SCALE
    os.replace(tmp, path)
    return views
