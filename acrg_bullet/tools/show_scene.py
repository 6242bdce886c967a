"""``acrg-bench show-scene``: a room's top-down map beside a few first-person camera views."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as p
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon as MplPolygon
from matplotlib.patches import Rectangle

from acrg_bullet.config import GRID_SIZE, TARGET_CATEGORIES
from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import Cell, cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import heading, render, view_matrix
from acrg_bullet.sim.world import connect, load_room


def yaw_of(quat) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def body_outline(catalog: Catalog, asset: str, xyz, quat) -> np.ndarray:
    """Footprint corners of a body in the world (4 x 2)."""
    (x0, y0, _), (x1, y1, _) = catalog[asset].bounds
    a = yaw_of(quat)
    c, s = math.cos(a), math.sin(a)
    pts = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return np.array([(xyz[0] + c * u - s * v, xyz[1] + s * u + c * v) for u, v in pts])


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


def draw_map(ax, spec: RoomSpec, catalog: Catalog, cells: list[Cell], views=()) -> None:
    for c in cells:
        x, y = cell_xy(c)
        ax.add_patch(Rectangle((x - GRID_SIZE / 2, y - GRID_SIZE / 2), GRID_SIZE, GRID_SIZE,
                                   color="#cfe8c4", lw=0, zorder=0))
    poly = np.array(spec.polygon + spec.polygon[:1])
    ax.plot(poly[:, 0], poly[:, 1], color="#333333", lw=3, zorder=5)
    door_wall = spec.door
    a, b = spec.polygon[door_wall.wall], spec.polygon[(door_wall.wall + 1) % len(spec.polygon)]
    u = np.subtract(b, a) / np.linalg.norm(np.subtract(b, a))
    d0 = np.add(a, u * (door_wall.offset - door_wall.width / 2))
    d1 = np.add(a, u * (door_wall.offset + door_wall.width / 2))
    ax.plot([d0[0], d1[0]], [d0[1], d1[1]], color="#c07020", lw=5, zorder=6, solid_capstyle="butt")
    floor_like = [bd for bd in spec.bodies
                  if catalog[bd.asset].placement in ("floor_wall", "floor_free", "floor_cover")]
    for bd in floor_like:
        info = catalog[bd.asset]
        outline = body_outline(catalog, bd.asset, bd.pose.xyz, bd.pose.quat)
        cover = info.placement == "floor_cover"
        ax.add_patch(MplPolygon(outline, closed=True, fc="#e8dcc8" if cover else "#b9a68f", ec="#6b5b45",
                                lw=0.8, alpha=0.5 if cover else 0.9, zorder=1 if cover else 2))
        if not cover:
            cx, cy = outline.mean(0)
            ax.text(cx, cy, bd.kind, fontsize=5.5, ha="center", va="center", zorder=7, color="#222222")
    for bd in spec.bodies:
        if bd.kind in TARGET_CATEGORIES and catalog[bd.asset].placement not in ("floor_wall", "floor_free"):
            x, y = bd.pose.xyz[:2]
            ax.plot(x, y, marker="*", color="#d62728", ms=7, zorder=8, mec="white", mew=0.4)
            ax.text(x, y + 0.09, bd.id, fontsize=5, color="#a01010", ha="center", zorder=9)
    for k, (cell, rot) in enumerate(views):
        x, y = cell_xy(cell)
        dx, dy = (0.35 * v for v in heading(rot))
        ax.annotate("", (x + dx, y + dy), (x, y), arrowprops=dict(arrowstyle="->", color="#1f5fbf", lw=1.5), zorder=10)
        ax.text(x - dx * 0.5, y - dy * 0.5, str(k + 1), color="#1f5fbf", fontsize=8, ha="center", va="center",
                zorder=10)
    ax.set_aspect("equal")
    ax.set_title(f"{spec.name} ({spec.split}): {len(spec.bodies)} bodies, {len(cells)} walkable cells", fontsize=8)
    ax.tick_params(labelsize=6)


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
