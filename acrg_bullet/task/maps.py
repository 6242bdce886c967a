"""The top-down map of a room: walls, door, furniture footprints, targets and walkable cells (matplotlib axes).

``show-scene`` and ``show-episode`` draw it beside camera views; the agents' evaluation figures draw
the trajectories of several methods on it (``agents.evaluate.figures``).
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.patches import Polygon as MplPolygon
from matplotlib.patches import Rectangle

from acrg_bullet.config import GRID_SIZE, TARGET_CATEGORIES
from acrg_bullet.roomspec.catalog import Catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.sim.grid import Cell, cell_xy
from acrg_bullet.sim.render import heading
from acrg_bullet.sim.states import parse_key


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


def key_xy(keys) -> np.ndarray:
    """Map positions (metres, ``[n, 2]``) of state keys ``"x|z|rot|hor"`` (a trajectory of an evaluation record)."""
    out = []
    for k in keys:
        st = parse_key(k)
        out.append(cell_xy((st[0], st[1])))
    return np.array(out, dtype=float).reshape(-1, 2)
