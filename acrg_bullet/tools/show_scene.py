"""``acrg-bench show-scene``: a room's top-down map beside a few first-person camera views."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as p
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import Cell, cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import render, view_matrix
from acrg_bullet.sim.world import connect, load_room
from acrg_bullet.task.maps import draw_map


def spread_cells(cells: list[Cell], n: int) -> list[Cell]:
    """``n`` cells far apart (farthest-point sampling from the most central cell)."""
    pts = np.array([cell_xy(c) for c in cells])
    first = int(np.argmin(((pts - pts.mean(0)) ** 2).sum(1)))
    chosen = [first]
    d = ((pts - pts[first]) ** 2).sum(1)
    while len(chosen) < min(n, len(cells)):
        nxt = int(np.argmax(d))
        chosen.append(nxt)
        d = np.minimum(d, ((pts - pts[nxt]) ** 2).sum(1))
    return [cells[i] for i in chosen[1:] + chosen[:1]][:n]


def heading_to(cell: Cell, target: tuple[float, float]) -> int:
    """THOR rotation (multiple of 45) that looks from ``cell`` most nearly at ``target``."""
    x, y = cell_xy(cell)
    ang = math.degrees(math.atan2(target[0] - x, target[1] - y)) % 360
    return int(round(ang / 45) * 45) % 360


def room_views(spec: RoomSpec, catalog: Catalog, n: int, size: int):
    """Walkable cells, the chosen (cell, rotation, horizon) views and their RGB frames."""
    client = connect()
    try:
        room = load_room(spec, client, catalog)
        cells = walkable_cells(room, walk_on_ids(room))
        centre = tuple(np.mean(spec.polygon, axis=0))
        views = [(c, heading_to(c, centre), 30 if k % 3 == 2 else 0) for k, c in enumerate(spread_cells(cells, n))]
        frames = [render(client, view_matrix(*cell_xy(c), rot, hor), size).rgb for c, rot, hor in views]
        return cells, views, frames
    finally:
        p.disconnect(client)


def show_scene(room: str, out: str | Path, scenes: Path | None = None, views: int = 3, size: int = 300,
               catalog: Catalog | None = None) -> Path:
    """Draw ``room`` to the PNG ``out``."""
    catalog = catalog or load_catalog()
    spec = load_spec(room, scenes, catalog)
    cells, vs, frames = room_views(spec, catalog, views, size)
    fig = new_figure((4 + 2.2 * max(1, (len(frames) + 1) // 2), 4.4))
    ncols = 2 + max(1, (len(frames) + 1) // 2)
    gs = fig.add_gridspec(2, ncols)
    ax = fig.add_subplot(gs[:, :2])
    draw_map(ax, spec, catalog, cells, [(c, r) for c, r, _ in vs])
    for k, (img, (c, rot, hor)) in enumerate(zip(frames, vs)):
        a = fig.add_subplot(gs[k % 2, 2 + k // 2])
        a.imshow(img)
        a.set_title(f"view {k + 1}: rot {rot}, horizon {hor}", fontsize=6)
        a.axis("off")
    return save_figure(fig, out)


def new_figure(figsize: tuple[float, float], dpi: int = 150) -> Figure:
    """A figure drawn by Agg, outside pyplot: the user's backend and open figures stay as they are."""
    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)  # attaches itself as the figure's canvas
    return fig


def save_figure(fig: Figure, out: str | Path) -> Path:
    """Lay out and write a figure of :func:`new_figure` (it belongs to no pyplot state: nothing to close)."""
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    return out
