"""Room recipes, ProcTHOR-style: layout, wall furniture, floor furniture, surface objects, wall objects.

Each function reads top to bottom, one commented step per stage; randomness comes only from
``plan.rng``. A recipe raises :class:`PlacementError` when the room cannot hold what it needs;
the generator then starts the room again from the next seed of its stream.
"""

from __future__ import annotations

import math

import numpy as np

from acrg_bullet.config import TARGETS_BY_ROOM_TYPE
from acrg_bullet.roomspec.catalog import AssetInfo
from acrg_bullet.roomspec.spec import Door
from acrg_bullet.scenes.plan import Placed, PlacementError, Plan, Wall

# width range, depth range (metres, multiples of 0.25), chance of an L-shaped room
ROOM_SIZES: dict[str, tuple[tuple[float, float], tuple[float, float], float]] = {
    "Kitchen": ((3.75, 5.5), (3.75, 6.0), 0.3),
    "LivingRoom": ((4.25, 6.5), (4.25, 7.0), 0.35),
    "Bedroom": ((3.25, 4.5), (3.5, 5.0), 0.25),
    "Bathroom": ((2.5, 3.25), (2.75, 3.5), 0.0),
}
WALL_HEIGHTS = (2.5, 2.6, 2.7, 2.8)

# where each surface category goes, by room type, most typical first
HOMES: dict[str, dict[str, tuple[str, ...]]] = {
    "Kitchen": {
        "Microwave": ("CounterCabinet", "KitchenIsland"),
        "CoffeeMachine": ("CounterCabinet", "KitchenIsland"),
        "Toaster": ("CounterCabinet", "KitchenIsland"),
        "Kettle": ("StoveBurner", "CounterCabinet", "KitchenIsland"),
        "Pot": ("StoveBurner", "CounterCabinet"),
        "Pan": ("StoveBurner", "CounterCabinet"),
        "Bowl": ("CounterCabinet", "KitchenIsland", "DiningTable"),
        "Plate": ("CounterCabinet", "KitchenIsland", "DiningTable"),
        "CellPhone": ("CounterCabinet", "KitchenIsland", "DiningTable"),
    },
    "LivingRoom": {
        "Television": ("TVStand",),
        "RemoteControl": ("CoffeeTable", "Sofa", "TVStand", "SideTable"),
        "Laptop": ("CoffeeTable", "Desk", "Sofa"),
        "Book": ("Bookshelf", "CoffeeTable", "SideTable", "Desk", "OpenShelf"),
        "CellPhone": ("CoffeeTable", "Sofa", "SideTable", "TVStand", "Desk"),
        "DeskLamp": ("SideTable", "Desk"),
    },
    "Bedroom": {
        "AlarmClock": ("Nightstand", "Desk", "Dresser"),
        "Book": ("Nightstand", "Bed", "Desk", "Bookshelf", "Dresser"),
        "CellPhone": ("Nightstand", "Bed", "Desk", "Dresser"),
        "DeskLamp": ("Nightstand", "Desk", "Dresser"),
        "Laptop": ("Desk", "Bed"),
    },
    "Bathroom": {"CellPhone": ("Vanity", "SideTable")},
}
NEAR_STOVE = {"Pot", "Pan", "Kettle"}  # on a counter, these go to the cabinets nearest the stove
NEAR_STOVE_DISTANCE = 1.8  # metres between the cabinet's and the stove's centres
FACE_FRONT = {"Microwave", "CoffeeMachine", "Toaster", "Television", "Laptop", "AlarmClock", "DeskLamp"}
ALWAYS = {"Kitchen": {"Sink", "StoveBurner", "Fridge"}, "LivingRoom": {"Television"}, "Bedroom": set(),
          "Bathroom": set(TARGETS_BY_ROOM_TYPE["Bathroom"])}
MIN_CATEGORY_SHARE = 0.8  # every room holds at least this share of its room type's target categories


def q(x: float) -> float:
    """Round to the 0.25 m lattice."""
    return round(x * 4) / 4


# --- which target categories a room holds ---------------------------------------------------


def choose_categories(room_type: str, slot: int, rng: np.random.Generator) -> set[str]:
    """Target categories of a room: all of its room type's but up to ``max_out`` optional ones
    (so at least :data:`MIN_CATEGORY_SHARE` of the list). How many leave is drawn; which ones
    is a round robin over the room's position in its split (``slot``), so a category is left
    out of at most one room in any few consecutive ones."""
    targets = TARGETS_BY_ROOM_TYPE[room_type]
    optional = [c for c in targets if c not in ALWAYS[room_type]]
    max_out = len(targets) - math.ceil(MIN_CATEGORY_SHARE * len(targets) - 1e-9)
    n_out = int(rng.integers(0, max_out + 1)) if optional else 0
    out = {optional[(slot * max_out + k) % len(optional)] for k in range(n_out)}
    return set(targets) - out


# --- stage 1: layout -------------------------------------------------------------------------


def layout(room_type: str, rng: np.random.Generator) -> tuple[tuple[tuple[float, float], ...], float]:
    """Floor polygon (counter-clockwise, on the lattice) and wall height."""
    (w0, w1), (d0, d1), p_l = ROOM_SIZES[room_type]
    w, d = q(rng.uniform(w0, w1)), q(rng.uniform(d0, d1))
    height = WALL_HEIGHTS[int(rng.integers(len(WALL_HEIGHTS)))]
    if rng.random() < p_l:
        # L shape: a notch out of one corner, then the whole room mirrored at random
        nw, nd = max(1.0, q(w * rng.uniform(0.3, 0.42))), max(1.0, q(d * rng.uniform(0.3, 0.42)))
        poly = [(0, 0), (w, 0), (w, d - nd), (w - nw, d - nd), (w - nw, d), (0, d)]
        if rng.random() < 0.5:
            poly = [(w - x, y) for x, y in reversed(poly)]
        return tuple((float(x), float(y)) for x, y in poly), height
    return ((0.0, 0.0), (w, 0.0), (w, d), (0.0, d)), height


def place_door(plan: Plan) -> tuple[Door, Placed]:
    """The door on a long enough wall, its keep-out area, and the door body."""
    info = plan.pick("Door")
    (x0, y0, _), (x1, _, z1) = info.bounds
    width = x1 - x0
    walls = [w for w in plan.walls if w.length >= width + 0.9]
    if not walls:
        raise PlacementError("no wall long enough for the door")
    wall = walls[int(plan.rng.integers(len(walls)))]
    offset = round(float(plan.rng.uniform(width / 2 + 0.35, wall.length - width / 2 - 0.35)) / 0.05) * 0.05
    body = hang(plan, info, wall, offset, 0.0)
    # keep the doorway and the switch beside it clear of furniture
    plan.keepout.append(_wall_rect(wall, offset - width / 2 - 0.15, offset + width / 2 + 0.45, 1.1))
    plan.wall_spans.append((wall.index, offset - width / 2, offset + width / 2, 0.0, z1 + 0.05))
    return Door(wall.index, offset, round(width, 4), round(z1, 4)), body


def place_windows(plan: Plan, door: Door, n: int) -> None:
    """Up to ``n`` windows on walls other than the door's; tall furniture keeps out of them."""
    for _ in range(n):
        info = plan.pick("Window")
        (x0, _, _), (x1, _, z1) = info.bounds
        width = x1 - x0
        walls = [w for w in plan.walls if w.index != door.wall and w.length >= width + 0.6]
        for _try in range(10):
            if not walls:
                return
            wall = walls[int(plan.rng.integers(len(walls)))]
            s = q(float(plan.rng.uniform(width / 2 + 0.3, wall.length - width / 2 - 0.3)))
            z0 = info.mount_height
            if not plan.wall_free(wall, s - width / 2 - 0.2, s + width / 2 + 0.2, 0.0, 3.0):
                continue
            hang(plan, info, wall, s, z0)
            plan.wall_spans.append((wall.index, s - width / 2, s + width / 2, z0, z0 + z1))
            plan.tall_keepout.append((_wall_rect(wall, s - width / 2, s + width / 2, 0.8), z0 - 0.02))
            break


def hang(plan: Plan, info: AssetInfo, wall: Wall, s: float, z: float) -> Placed:
    """Hang a WALL asset with its back on ``wall``, centred at ``s``, bottom at height ``z``."""
    (x0, y0, _), (x1, _, _) = info.bounds
    px, py = wall.point(s - (x0 + x1) / 2, -y0)
    b = Placed(plan.new_id(info.kind), info, px, py, z, wall.yaw, wall=wall.index)
    plan.bodies.append(b)
    return b


def _wall_rect(wall: Wall, s0: float, s1: float, depth: float):
    p0, p1 = wall.point(s0, 0.0), wall.point(s1, depth)
    return (min(p0[0], p1[0]), min(p0[1], p1[1]), max(p0[0], p1[0]), max(p0[1], p1[1]))


def light_switch(plan: Plan, door: Door) -> None:
    """The light switch on the door's wall, beside the latch side, at about 1.2 m."""
    info = plan.pick("LightSwitch")
    wall = plan.walls[door.wall]
    (x0, _, _), (x1, _, z1) = info.bounds
    for side in (1, -1):
        s = door.offset + side * (door.width / 2 + 0.12 + (x1 - x0) / 2)
        if 0.15 < s < wall.length - 0.15 and plan.wall_free(wall, s - 0.06, s + 0.06, info.mount_height,
                                                            info.mount_height + z1):
            hang(plan, info, wall, s, info.mount_height)
            plan.wall_spans.append((wall.index, s - 0.06, s + 0.06, info.mount_height, info.mount_height + z1))
            return
    raise PlacementError("no room for the light switch beside the door")


def paintings(plan: Plan, n: int, kind: str = "Painting") -> None:
    """Up to ``n`` paintings on free wall above the furniture."""
    for _ in range(n):
        info = plan.pick(kind)
        (x0, _, _), (x1, _, z1) = info.bounds
        width = x1 - x0
        for _try in range(12):
            wall = plan.walls[int(plan.rng.integers(len(plan.walls)))]
            if wall.length < width + 0.4:
                continue
            s = round(float(plan.rng.uniform(width / 2 + 0.2, wall.length - width / 2 - 0.2)) / 0.05) * 0.05
            z = info.mount_height
            if plan.wall_free(wall, s - width / 2 - 0.1, s + width / 2 + 0.1, z, z + z1):
                hang(plan, info, wall, s, z)
                plan.wall_spans.append((wall.index, s - width / 2, s + width / 2, z, z + z1))
                break


# --- stage 4: surface objects ---------------------------------------------------------------


def put_on(plan: Plan, kind: str, homes: tuple[str, ...], tag: str | None = None) -> Placed | None:
    """Put one ``kind`` object on a receptacle of the ``homes`` kinds (preferring the first ones)."""
    info = plan.pick(kind, tag)
    for home in homes:
        parents = _candidates(plan, kind, home)
        if not parents:
            continue
        if plan.rng.random() < 0.25 and home != homes[-1]:
            continue  # sometimes skip the most typical place, for variety
        for parent in parents:
            if home == "StoveBurner":
                b = _on_burner(plan, info, parent)
            else:
                b = plan.on_surface(info, parent, face_front=kind in FACE_FRONT)
            if b is not None:
                return b
    # last resort: any home at all
    for home in homes:
        for parent in _candidates(plan, kind, home):
            if home != "StoveBurner":
                b = plan.on_surface(info, parent, face_front=kind in FACE_FRONT, tries=40)
                if b is not None:
                    return b
    return None


def _candidates(plan: Plan, kind: str, home: str) -> list[Placed]:
    """Receptacles of kind ``home`` for a ``kind`` object, in the order to try them."""
    parents = plan.shuffled(plan.has(home))
    stoves = plan.has("Stove")
    if kind in NEAR_STOVE and home == "CounterCabinet" and stoves:  # cookware stays by the stove
        dist = {b.id: min(math.hypot(b.x - s.x, b.y - s.y) for s in stoves) for b in parents}
        parents = sorted((b for b in parents if dist[b.id] <= NEAR_STOVE_DISTANCE), key=lambda b: dist[b.id])
    return parents


def _on_burner(plan: Plan, info: AssetInfo, burner: Placed) -> Placed | None:
    if any(b.parent == burner.id for b in plan.bodies):
        return None
    (bx0, by0, _), (bx1, by1, _) = info.bounds
    yaw = float(plan.rng.uniform(-math.pi, math.pi))
    ox, oy = (bx0 + bx1) / 2, (by0 + by1) / 2
    c, s = math.cos(yaw), math.sin(yaw)
    x = burner.x - (c * ox - s * oy)
    y = burner.y - (s * ox + c * oy)
    stove = next(b for b in plan.bodies if b.id == burner.parent)
    # neighbours on the same stove must not touch: keep pots on diagonal burners only
    for other in plan.bodies:
        if other.parent and other.parent.startswith("StoveBurner") and other.parent != burner.id:
            ob = next(b for b in plan.bodies if b.id == other.parent)
            if ob.parent == stove.id and math.hypot(ob.x - burner.x, ob.y - burner.y) < 0.36:
                return None
    b = Placed(plan.new_id(info.kind), info, x, y, burner.top + 0.004, yaw, parent=burner.id,
               surface="top", dynamic=True)
    plan.bodies.append(b)
    return b


def surface_objects(plan: Plan, cats: set[str], counts: dict[str, int] | None = None) -> None:
    """Every chosen surface category of this room type (``counts`` = instances wanted), the
    largest first so that the small ones fill the space left."""
    homes = HOMES[plan.room_type]

    def size(kind: str) -> float:
        return -max(v.footprint[0] * v.footprint[1] for v in plan.catalog.variants(kind))

    for kind in sorted(homes, key=lambda k: (size(k), k)):
        if kind not in cats:
            continue
        n = (counts or {}).get(kind, 1)
        for k in range(n):
            if put_on(plan, kind, homes[kind]) is None and k == 0:
                raise PlacementError(f"no place for {kind}")


def extra_instances(plan: Plan, kinds: dict[str, tuple[int, int]], cats: set[str]) -> dict[str, int]:
    """How many of each multi-instance category, drawn from ``(lo, hi)``."""
    return {k: int(plan.rng.integers(lo, hi + 1)) for k, (lo, hi) in kinds.items() if k in cats}


def chairs_around(plan: Plan, table: Placed, n: int) -> int:
    """Up to ``n`` dining chairs facing ``table`` from its sides; returns how many fit."""
    info = plan.pick("Chair", "dining")
    _, (_, cy1, _) = info.bounds  # the chair's front reaches the table
    (tx0, ty0, _), (tx1, ty1, _) = table.info.bounds
    spots = []  # (local x, local y, yaw of chair relative to table)
    half_w = (tx1 - tx0) / 2
    for sx in ((-half_w / 2, half_w / 2) if half_w > 0.5 else (0.0,)):
        spots.append((sx, ty1 + 0.05 + cy1, math.pi))  # front side, chair faces -y of table
        spots.append((sx, ty0 - 0.05 - cy1, 0.0))
    spots.append((tx1 + 0.05 + cy1, 0.0, math.pi / 2))
    spots.append((tx0 - 0.05 - cy1, 0.0, -math.pi / 2))
    placed = 0
    for lx, ly, a in plan.shuffled(spots):
        if placed >= n:
            break
        x, y = table.to_world(lx, ly)
        yaw = table.yaw + a
        yaw = round(yaw / (math.pi / 2)) * (math.pi / 2)
        if plan.add_floor(info, x, y, yaw, (0.0, 0.25, 0.1, 0.1), ignore=(table.id,)) is not None:
            placed += 1
    return placed


def chair_at(plan: Plan, desk: Placed, info: AssetInfo | None = None) -> Placed | None:
    """A desk chair (``info``, else one drawn) pulled out in front of a desk, facing it."""
    info = info or plan.pick("Chair", "desk")
    _, (_, cy1, _) = info.bounds
    _, (_, dy1, _) = desk.info.bounds
    x, y = desk.to_world(0.0, dy1 + 0.08 + cy1)
    yaw = round((desk.yaw + math.pi) / (math.pi / 2)) * (math.pi / 2)
    return plan.add_floor(info, x, y, yaw, (0.0, 0.25, 0.1, 0.1), ignore=(desk.id,))
