"""Named surface materials of floors, walls and ceilings, and the draw of a room's look (materials and light).

A material is a texture kind (a file of :mod:`acrg_bullet.library.textures`, by name; None for a
flat colour) and the tint it is multiplied by. Textures are grey with white as their dominant
level, so a material's average colour is close to its tint. Room specs name materials
(``spec.materials``); :mod:`acrg_bullet.sim.world` builds the surfaces from them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

from acrg_bullet.roomspec.spec import Lighting

if TYPE_CHECKING:
    import numpy as np

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Material:
    texture: str | None  # texture kind (acrg_bullet.library.textures.TEXTURES), None for a flat colour
    rgba: RGBA  # the tint


MATERIALS: dict[str, Material] = {
    # floors
    "oak": Material("wood_floor", (0.66, 0.50, 0.33, 1.0)),
    "walnut": Material("wood_floor", (0.40, 0.28, 0.19, 1.0)),
    "ash": Material("wood_floor", (0.78, 0.68, 0.54, 1.0)),
    "tile_white": Material("tiles", (0.86, 0.86, 0.84, 1.0)),
    "tile_grey": Material("tiles", (0.55, 0.56, 0.57, 1.0)),
    "tile_terracotta": Material("tiles", (0.67, 0.40, 0.29, 1.0)),
    "slate": Material("slate", (0.30, 0.32, 0.34, 1.0)),
    "marble_white": Material("marble", (0.88, 0.87, 0.84, 1.0)),
    "carpet_beige": Material("carpet", (0.74, 0.68, 0.58, 1.0)),
    "carpet_blue": Material("carpet", (0.38, 0.44, 0.55, 1.0)),
    "carpet_grey": Material("carpet", (0.52, 0.52, 0.50, 1.0)),
    # walls
    "paint_white": Material("plaster", (0.93, 0.93, 0.91, 1.0)),
    "paint_cream": Material("plaster", (0.93, 0.89, 0.79, 1.0)),
    "paint_sage": Material("plaster", (0.72, 0.78, 0.68, 1.0)),
    "paint_blue": Material("plaster", (0.70, 0.78, 0.86, 1.0)),
    "paint_grey": Material("plaster", (0.74, 0.74, 0.75, 1.0)),
    "paint_peach": Material("plaster", (0.94, 0.80, 0.70, 1.0)),
    "wall_tile_white": Material("wall_tiles", (0.90, 0.92, 0.93, 1.0)),
    "wall_tile_aqua": Material("wall_tiles", (0.66, 0.82, 0.83, 1.0)),
    # ceilings
    "ceiling_white": Material("plaster", (0.96, 0.96, 0.95, 1.0)),
}

FLOORS_BY_ROOM_TYPE: dict[str, tuple[str, ...]] = {
    "Kitchen": ("oak", "ash", "tile_white", "tile_grey", "tile_terracotta", "slate"),
    "LivingRoom": ("oak", "walnut", "ash", "carpet_beige", "carpet_grey", "carpet_blue"),
    "Bedroom": ("oak", "walnut", "ash", "carpet_beige", "carpet_blue", "carpet_grey"),
    "Bathroom": ("tile_white", "tile_grey", "tile_terracotta", "slate", "marble_white"),
}

WALLS_BY_ROOM_TYPE: dict[str, tuple[str, ...]] = {
    "Kitchen": ("paint_white", "paint_cream", "paint_sage", "paint_grey", "wall_tile_white"),
    "LivingRoom": ("paint_white", "paint_cream", "paint_sage", "paint_blue", "paint_peach", "paint_grey"),
    "Bedroom": ("paint_white", "paint_cream", "paint_blue", "paint_peach", "paint_sage"),
    "Bathroom": ("wall_tile_white", "wall_tile_aqua", "paint_white", "paint_blue"),
}

CEILING = "ceiling_white"

# The light a room is drawn with: a brightness (scales all three channels) and a colour
# temperature from cool (-1: blue up, red down) to warm (+1), per room type: living rooms and
# bedrooms lean warm, kitchens and bathrooms cool. Gains above 1 brighten (colours clip at 1).
BRIGHTNESS = (0.86, 1.08)
WARMTH_BY_ROOM_TYPE: dict[str, tuple[float, float]] = {
    "Kitchen": (-1.0, 0.6),
    "LivingRoom": (-0.4, 1.0),
    "Bedroom": (-0.4, 1.0),
    "Bathroom": (-1.0, 0.5),
}
WARM_RED, WARM_BLUE = 0.07, 0.10  # red and blue change by this fraction at warmth +-1


class RoomLook(NamedTuple):
    """What :func:`draw_room_look` draws: the spec's ``materials`` and ``lighting``."""

    materials: dict[str, str]
    lighting: Lighting


def draw_lighting(room_type: str, rng: np.random.Generator) -> Lighting:
    """A room's light: brightness and warmth drawn uniformly in their ranges."""
    bright = float(rng.uniform(*BRIGHTNESS))
    warm = float(rng.uniform(*WARMTH_BY_ROOM_TYPE[room_type]))
    gain = (bright * (1 + WARM_RED * warm), bright, bright * (1 - WARM_BLUE * warm))
    return Lighting(tuple(round(g, 4) for g in gain))  # type: ignore[arg-type]


def draw_room_look(room_type: str, rng: np.random.Generator) -> RoomLook:
    """Draw a room's floor and wall materials from its room type's palette, and its light."""
    materials = {
        "floor": str(rng.choice(FLOORS_BY_ROOM_TYPE[room_type])),
        "wall": str(rng.choice(WALLS_BY_ROOM_TYPE[room_type])),
        "ceiling": CEILING,
    }
    return RoomLook(materials, draw_lighting(room_type, rng))
