"""Named surface materials of floors, walls and ceilings (colours; one palette for all rooms)."""

from __future__ import annotations

MATERIALS: dict[str, tuple[float, float, float, float]] = {
    # floors
    "oak": (0.66, 0.50, 0.33, 1.0),
    "walnut": (0.40, 0.28, 0.19, 1.0),
    "ash": (0.78, 0.68, 0.54, 1.0),
    "tile_white": (0.86, 0.86, 0.84, 1.0),
    "tile_grey": (0.55, 0.56, 0.57, 1.0),
    "tile_terracotta": (0.67, 0.40, 0.29, 1.0),
    "slate": (0.30, 0.32, 0.34, 1.0),
    "carpet_beige": (0.74, 0.68, 0.58, 1.0),
    "carpet_blue": (0.38, 0.44, 0.55, 1.0),
    "carpet_grey": (0.52, 0.52, 0.50, 1.0),
    # walls
    "paint_white": (0.93, 0.93, 0.91, 1.0),
    "paint_cream": (0.93, 0.89, 0.79, 1.0),
    "paint_sage": (0.72, 0.78, 0.68, 1.0),
    "paint_blue": (0.70, 0.78, 0.86, 1.0),
    "paint_grey": (0.74, 0.74, 0.75, 1.0),
    "paint_peach": (0.94, 0.80, 0.70, 1.0),
    "wall_tile_white": (0.90, 0.92, 0.93, 1.0),
    "wall_tile_aqua": (0.66, 0.82, 0.83, 1.0),
    # ceilings
    "ceiling_white": (0.96, 0.96, 0.95, 1.0),
}

FLOORS_BY_ROOM_TYPE: dict[str, tuple[str, ...]] = {
    "Kitchen": ("oak", "ash", "tile_white", "tile_grey", "tile_terracotta", "slate"),
    "LivingRoom": ("oak", "walnut", "ash", "carpet_beige", "carpet_grey", "carpet_blue"),
    "Bedroom": ("oak", "walnut", "ash", "carpet_beige", "carpet_blue", "carpet_grey"),
    "Bathroom": ("tile_white", "tile_grey", "tile_terracotta", "slate"),
}

WALLS_BY_ROOM_TYPE: dict[str, tuple[str, ...]] = {
    "Kitchen": ("paint_white", "paint_cream", "paint_sage", "paint_grey", "wall_tile_white"),
    "LivingRoom": ("paint_white", "paint_cream", "paint_sage", "paint_blue", "paint_peach", "paint_grey"),
    "Bedroom": ("paint_white", "paint_cream", "paint_blue", "paint_peach", "paint_sage"),
    "Bathroom": ("wall_tile_white", "wall_tile_aqua", "paint_white", "paint_blue"),
}
