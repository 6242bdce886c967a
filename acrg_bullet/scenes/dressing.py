"""Set dressing: wall furniture (wall cabinets, wall shelves, towel rails) and clutter.

Clutter is everything a room holds that is not a target: cups and jars on counters, vases and
photo frames on shelves, cushions on the sofa, pillows on the bed, towels on rails, baskets and
shoes on the floor. Surface clutter is dropped and settled by physics like the targets; unlike
a target, a clutter object that does not settle, or that hides a target, is left out instead
of the room being rejected (see :mod:`.generator`).

Wall furniture hangs where it takes no floor space: over floor furniture lower than its bottom
(a wall cabinet over the counters, a wall shelf over a desk or a sofa), so the agent's cylinder,
which reaches 1.8 m, is blocked by nothing new. It leaves an overhead rectangle that what
stands below it keeps under.
"""

from __future__ import annotations

import math

from acrg_bullet.config import AGENT_RADIUS, GRID_SIZE
from acrg_bullet.roomspec.catalog import AssetInfo
from acrg_bullet.scenes.plan import (
    MAX_SURFACE_HEIGHT,
    Placed,
    Plan,
    Rect,
    Wall,
    footprint,
    grow_all,
    overlap,
    rect_in_polygon,
)

ROOM_TAGS = {"Kitchen": "kitchen", "LivingRoom": "livingroom", "Bedroom": "bedroom", "Bathroom": "bathroom"}

# per room type and receptacle kind: the clutter kinds it holds and how many per surface
Dressing = dict[str, tuple[tuple[str, ...], tuple[int, int]]]
DRESSING: dict[str, Dressing] = {
    "Kitchen": {
        "CounterCabinet": (("Cup", "Jar", "KnifeBlock", "DishRack", "CuttingBoard", "WineBottle", "Fruit", "Soap"),
                           (1, 3)),
        "KitchenIsland": (("Fruit", "Cup", "WineBottle", "Jar", "CuttingBoard", "WaterGlass"), (1, 3)),
        "DiningTable": (("Fruit", "Cup", "WineBottle", "Jar", "WaterGlass"), (1, 3)),
        "OpenShelf": (("Jar", "Cup", "WineBottle", "Fruit", "WaterGlass"), (2, 4)),
        "WallShelf": (("Jar", "Cup", "WineBottle", "WaterGlass"), (2, 4)),
        "SideTable": (("Fruit", "Jar"), (1, 1)),
    },
    "LivingRoom": {
        "CoffeeTable": (("Magazine", "Candle", "Vase", "RemoteHolder", "Fruit"), (2, 4)),
        "DiningTable": (("Fruit", "WineBottle", "Vase", "Candle"), (1, 3)),
        "TVStand": (("Vase", "PhotoFrame", "Candle", "Magazine"), (1, 3)),
        "SideTable": (("Candle", "PhotoFrame", "Vase", "Magazine"), (1, 2)),
        "Bookshelf": (("Vase", "PhotoFrame", "Candle", "Magazine", "Jar"), (2, 4)),
        "OpenShelf": (("Vase", "PhotoFrame", "Candle", "Magazine", "Jar"), (2, 4)),
        "WallShelf": (("Vase", "PhotoFrame", "Candle"), (2, 3)),
        "Desk": (("PhotoFrame", "Cup", "Magazine"), (1, 2)),
        "Ottoman": (("Magazine",), (0, 1)),
    },
    "Bedroom": {
        "Nightstand": (("WaterGlass", "PhotoFrame", "JewelleryBox", "Candle"), (1, 3)),
        "Dresser": (("JewelleryBox", "PhotoFrame", "Vase", "Clothes", "Candle", "Magazine"), (2, 4)),
        "Desk": (("PhotoFrame", "WaterGlass", "Cup"), (1, 2)),
        "Bookshelf": (("PhotoFrame", "JewelleryBox", "Vase", "Candle", "Clothes", "Magazine"), (2, 4)),
        "SideTable": (("Candle", "PhotoFrame", "WaterGlass"), (1, 2)),
        "OpenShelf": (("PhotoFrame", "JewelleryBox", "Vase", "Clothes", "Candle"), (2, 4)),
        "WallShelf": (("PhotoFrame", "Vase", "Candle", "JewelleryBox"), (2, 3)),
        "Armchair": (("Cushion", "Clothes"), (0, 1)),
        "Ottoman": (("Clothes",), (0, 1)),
    },
    "Bathroom": {
        "Vanity": (("Soap", "ToothbrushCup", "ShampooBottle", "Towel", "Candle"), (2, 4)),
        "SideTable": (("Towel", "ToiletPaper", "ShampooBottle", "Soap", "Magazine", "Candle"), (1, 3)),
        "WallShelf": (("ShampooBottle", "Soap", "ToiletPaper", "Towel", "ToothbrushCup", "Candle"), (2, 4)),
        "OpenShelf": (("Towel", "ToiletPaper", "ShampooBottle", "Soap", "Candle"), (2, 3)),
        "Bathtub": (("ShampooBottle", "Soap", "Candle"), (1, 3)),  # where a bathtub has a rim surface
        "Toilet": (("ToiletPaper",), (1, 1)),  # where a toilet has a tank surface
    },
}
FACE_FRONT_CLUTTER = {"PhotoFrame", "KnifeBlock", "DishRack", "Cushion", "Pillow", "RemoteHolder"}
RAIL_HOSTS = ("Bathtub", "Toilet", "Vanity", "SideTable")
WALL_REACH = GRID_SIZE - AGENT_RADIUS  # metres from a wall the agent's cylinder cannot reach
MIN_CLUTTER = 5  # surface clutter below which a room gets more wall shelves
TARGET_MARGIN = 0.08  # metres clutter keeps from a target on the same surface
WALL_SHELF_HOSTS = {
    "Kitchen": ("CounterCabinet", "DiningTable"),
    "LivingRoom": ("Sofa", "Desk", "TVStand", "SideTable", "Bookshelf"),
    "Bedroom": ("Desk", "Dresser", "Nightstand", "Bed"),
    "Bathroom": ("Toilet", "Bathtub"),
}


def fits_room(plan: Plan, kind: str) -> bool:
    """Whether the catalog has ``kind`` for this room type (a variant tagged for it, or no tags)."""
    return plan.available(kind, ROOM_TAGS[plan.room_type])


def pick_for(plan: Plan, kind: str) -> AssetInfo:
    """A variant of ``kind`` for this room type: one tagged for it if any, else any."""
    return plan.pick(kind, ROOM_TAGS[plan.room_type])


def target_keepout(plan: Plan, parent: Placed, surface: str) -> list[Rect]:
    """Rectangles of ``parent``'s frame that clutter leaves free around the targets on ``surface``:
    a margin all round and, on furniture against a wall, the strip in front of each target."""
    out = []
    for b in plan.surface_items(parent, surface):
        if not b.info.is_target or b.local is None:
            continue
        x0, y0, x1, y1 = b.local
        m = TARGET_MARGIN
        out.append((x0 - m, y0 - m, x1 + m, y1 + m))
        if parent.wall is not None:  # against a wall: its front, local +y, faces the room
            out.append((x0 - 0.03, y1, x1 + 0.03, 10.0))
    return out


def target_rects(plan: Plan) -> list[Rect]:
    """World footprints (with a margin) of the targets dropped on surfaces: clutter keeps off
    them wherever it stands, a pan's handle reaching over the next counter included."""
    m = TARGET_MARGIN / 2
    return [grow_all(footprint(b.info, b.x, b.y, b.yaw), m) for b in plan.bodies if b.dynamic and b.info.is_target]


def dress_surfaces(plan: Plan, table: Dressing | None = None, only: list[Placed] | None = None) -> int:
    """Clutter on every receptacle of the room (or ``only`` those), per :data:`DRESSING`;
    returns how many were placed. A room left with little clutter (crowded counters) gets
    another wall shelf or two, dressed in turn."""
    table = table if table is not None else DRESSING[plan.room_type]
    placed = 0
    receptacles = [b for b in (only if only is not None else list(plan.bodies))
                   if b.info.kind in table and b.info.surfaces]
    avoid = target_rects(plan)
    for parent in receptacles:
        kinds, (lo, hi) = table[parent.info.kind]
        kinds = tuple(k for k in kinds if fits_room(plan, k))
        if not kinds:
            continue
        for sf in sorted({s.name for s in parent.info.surfaces}):
            surfaces = [s for s in parent.info.surfaces if s.name == sf]
            want = int(plan.rng.integers(lo, hi + 1))
            got = 0
            for _ in range(2 * want):  # a kind that does not fit makes way for another
                if got >= want:
                    break
                kind = kinds[int(plan.rng.integers(len(kinds)))]
                b = plan.on_surface(pick_for(plan, kind), parent, face_front=kind in FACE_FRONT_CLUTTER,
                                    surfaces=surfaces, keepout=target_keepout(plan, parent, sf), clutter=True,
                                    min_height=0.0, avoid=avoid)
                got += b is not None
            placed += got
    if only is None and sum(b.clutter and b.parent is not None for b in plan.bodies) < MIN_CLUTTER:
        placed += dress_surfaces(plan, table, only=wall_shelves(plan, 2))
    return placed


def on_bed(plan: Plan, bed: Placed) -> None:
    """Pillows side by side at the head of the bed, sometimes clothes at its foot."""
    if not fits_room(plan, "Pillow") or not bed.info.surfaces:
        return
    sf = bed.info.surfaces[0]
    info = pick_for(plan, "Pillow")
    width = info.bounds[1][0] - info.bounds[0][0]
    depth = info.bounds[1][1] - info.bounds[0][1]
    n = max(1, min(2, int((sf.xmax - sf.xmin) // (width + 0.05))))
    keep = target_keepout(plan, bed, sf.name)
    for k in range(n):  # each pillow centred in its share of the width, against the headboard
        u = sf.xmin + (sf.xmax - sf.xmin) * (k + 0.5) / n
        region = (u - width / 2 - 0.005, sf.ymin, u + width / 2 + 0.005, sf.ymin + depth + 0.06)
        plan.on_surface(info, bed, face_front=True, surfaces=[sf], region=region, keepout=keep, clutter=True)
    if fits_room(plan, "Cushion") and plan.rng.random() < 0.6:  # a cushion in front of the pillows
        cushion = pick_for(plan, "Cushion")
        y0 = sf.ymin + depth
        plan.on_surface(cushion, bed, face_front=True, surfaces=[sf],
                        region=(sf.xmin, y0, sf.xmax, y0 + cushion.bounds[1][1] - cushion.bounds[0][1] + 0.1),
                        keepout=keep, clutter=True)
    if fits_room(plan, "Clothes") and plan.rng.random() < 0.5:
        mid = (sf.ymin + sf.ymax) / 2
        plan.on_surface(pick_for(plan, "Clothes"), bed, face_front=False, surfaces=[sf],
                        region=(sf.xmin, mid, sf.xmax, sf.ymax), keepout=keep, clutter=True)


def on_seats(plan: Plan, kind: str, n: tuple[int, int]) -> None:
    """Cushions against the back of each sofa or armchair seat."""
    if not fits_room(plan, "Cushion"):
        return
    for seat in plan.has(kind):
        for sf in seat.info.surfaces:
            info = pick_for(plan, "Cushion")
            depth = info.bounds[1][1] - info.bounds[0][1]
            region = (sf.xmin, sf.ymin, sf.xmax, sf.ymin + depth + 0.1)
            for _ in range(int(plan.rng.integers(n[0], n[1] + 1))):
                plan.on_surface(info, seat, face_front=True, surfaces=[sf], region=region,
                                keepout=target_keepout(plan, seat, sf.name), clutter=True)


# --- wall furniture --------------------------------------------------------------------------


def band(wall: Wall, s0: float, s1: float, d0: float, d1: float) -> Rect:
    """World rectangle along ``wall`` from ``s0`` to ``s1``, ``d0`` to ``d1`` into the room."""
    p0, p1 = wall.point(s0, d0), wall.point(s1, d1)
    return (min(p0[0], p1[0]), min(p0[1], p1[1]), max(p0[0], p1[0]), max(p0[1], p1[1]))


def wall_rect(plan: Plan, info: AssetInfo, wall: Wall, s: float) -> tuple[float, float, Rect]:
    """World position and floor projection of ``info`` hung on ``wall`` centred at ``s``."""
    (x0, y0, _), (x1, _, _) = info.bounds
    px, py = wall.point(s - (x0 + x1) / 2, -y0)
    return px, py, footprint(info, px, py, wall.yaw)


def hang_on(plan: Plan, info: AssetInfo, wall: Wall, s: float, z: float, above: float = 0.0,
            need_cover: bool = True, depth: float | None = None, below: float = 0.0) -> Placed | None:
    """Hang ``info`` on ``wall`` at ``s`` with its bottom at ``z`` if the wall is free there and,
    with ``need_cover``, floor furniture lower than ``z - below`` lies under all of it (``depth``
    into the room, default the asset's). ``above`` keeps that much wall free above it (for what
    stands on it), ``below`` that much under it (for a towel hanging from it)."""
    (x0, _, _), (x1, _, z1) = info.bounds
    half = (x1 - x0) / 2
    if s - half < 0.02 or s + half > wall.length - 0.02:
        return None
    px, py, rect = wall_rect(plan, info, wall, s)
    if not plan.wall_free(wall, s - half, s + half, z - below, z + z1 + above):
        return None
    # the agent's cylinder never comes nearer the wall than a cell's distance less its radius
    depth = depth if depth is not None else info.bounds[1][1] - info.bounds[0][1]
    reach = band(wall, s - half, s + half, WALL_REACH, depth)
    if need_cover and depth > WALL_REACH and not plan.covered(reach, z - below - 0.03):
        return None
    if not plan.below_overhead(rect, z + z1 + above) or z + z1 + above > plan.wall_height - 0.05:
        return None
    b = Placed(plan.new_id(info.kind), info, px, py, z, wall.yaw, wall=wall.index)
    plan.bodies.append(b)
    plan.wall_spans.append((wall.index, s - half, s + half, z - below, z + z1 + above))
    plan.overhead.append((band(wall, s - half, s + half, 0.0, depth), z - below, b.id))
    return b


def wall_s(wall: Wall, b: Placed) -> float:
    """Position of ``b``'s origin along ``wall``."""
    return (b.x - wall.a[0]) * wall.u[0] + (b.y - wall.a[1]) * wall.u[1]


def top_of_things(plan: Plan, host: Placed) -> float:
    """Height of the highest thing standing or mounted on ``host`` (or its own top)."""
    tops = [host.top] + [b.top for b in plan.bodies if b.parent == host.id]
    return max(tops)


def wall_shelves(plan: Plan, n: int, kind: str = "WallShelf", free_walls: bool = True) -> list[Placed]:
    """Up to ``n`` wall shelves: over low furniture against a wall first, high enough to clear
    what stands on it; then, with ``free_walls``, on bare wall where the shelf leaves the floor
    walkable in one piece (:meth:`Plan.optional`)."""
    if not fits_room(plan, kind):
        return []
    hosts = [b for b in plan.bodies if b.info.kind in WALL_SHELF_HOSTS[plan.room_type] and b.wall is not None]
    out: list[Placed] = []
    for host in plan.shuffled(hosts):
        if len(out) >= n:
            break
        info = pick_for(plan, kind)
        lo, hi = _shelf_heights(info, top_of_things(plan, host) + 0.1)
        if lo > hi:
            continue
        wall = plan.walls[host.wall]
        z = _draw_height(plan, lo, hi)
        s = wall_s(wall, host) + round(float(plan.rng.uniform(-0.15, 0.15)) / 0.05) * 0.05
        # what stands on the shelf needs room above it: a painting does not go there
        b = hang_on(plan, info, wall, s, z, above=0.3) or hang_on(plan, info, wall, wall_s(wall, host), z, above=0.3)
        if b is not None:
            out.append(b)
    for _try in range(12 if free_walls else 0):
        if len(out) >= n:
            break
        info = pick_for(plan, kind)
        lo, hi = _shelf_heights(info, 0.0)
        wall = plan.walls[int(plan.rng.integers(len(plan.walls)))]
        half = info.footprint[0] / 2
        if wall.length < 2 * half + 0.3:
            continue
        s = round(float(plan.rng.uniform(half + 0.15, wall.length - half - 0.15)) / 0.05) * 0.05
        depth = info.bounds[1][1] - info.bounds[0][1]
        if any(overlap(band(wall, s - half, s + half, 0.0, depth + 0.3), k) for k in plan.keepout):
            continue
        b = plan.optional(hang_on, info, wall, s, _draw_height(plan, lo, hi), above=0.3, need_cover=False)
        if b is not None:
            out.append(b)
    return out


def _shelf_heights(info: AssetInfo, clear: float) -> tuple[float, float]:
    """Range of mounting heights: about the asset's own, above ``clear``, and low enough that
    what stands on it is seen (its surface at most :data:`MAX_SURFACE_HEIGHT`)."""
    top = max((sf.z for sf in info.surfaces), default=0.0)
    lo = max(info.mount_height - 0.15, clear)
    hi = min(info.mount_height + 0.15, MAX_SURFACE_HEIGHT - top)
    return lo, hi


def _draw_height(plan: Plan, lo: float, hi: float) -> float:
    z = math.ceil(float(plan.rng.uniform(lo, hi)) / 0.05 - 1e-9) * 0.05
    return z if z <= hi + 1e-9 else lo


def drop_empty(plan: Plan, kinds: tuple[str, ...] = ("WallShelf", "OpenShelf")) -> None:
    """Shelves are for holding things: take away the ones that ended up bare."""
    held = {b.parent for b in plan.bodies}
    plan.bodies[:] = [b for b in plan.bodies if b.info.kind not in kinds or b.id in held]


def wall_cabinets(plan: Plan, run: list[Placed]) -> list[Placed]:
    """Upper cabinets over the counter cabinets of a run (not over the stove or the fridge),
    wherever the wall is free (no window) and what is mounted on the counter stays under them."""
    if not fits_room(plan, "WallCabinet"):
        return []
    out = []
    for module in run:
        if module.info.kind != "CounterCabinet" or module.wall is None:
            continue
        wall = plan.walls[module.wall]
        width = module.info.bounds[1][0] - module.info.bounds[0][0]
        vs = [v for v in plan.catalog.variants("WallCabinet") if v.footprint[0] <= width + 0.005]
        if not vs:
            continue
        best = max(v.footprint[0] for v in vs)
        vs = [v for v in vs if v.footprint[0] >= best - 0.005]
        info = vs[int(plan.rng.integers(len(vs)))]
        z = info.mount_height
        if top_of_things(plan, module) > z - 0.05:
            continue  # a tall faucet
        b = hang_on(plan, info, wall, wall_s(wall, module), z)
        if b is not None:
            out.append(b)
    return out


def towel_rails(plan: Plan, n: int) -> list[Placed]:
    """Towel rails with their towels: over the bathtub or the toilet first, else on a free wall."""
    if not fits_room(plan, "TowelRail"):
        return []
    out: list[Placed] = []
    hosts = [b for b in plan.bodies if b.info.kind in RAIL_HOSTS and b.wall is not None]
    for _ in range(n):
        info = pick_for(plan, "TowelRail")
        towel = pick_for(plan, "Towel") if "Towel" in info.anchors and fits_room(plan, "Towel") else None
        spots = _towel_spots(info, towel)
        depth = max([info.bounds[1][1] - info.bounds[0][1]] + [a[1] + hd - info.bounds[0][1] for a, hd in spots])
        z = info.mount_height
        rail = None
        for host in plan.shuffled(hosts):
            wall = plan.walls[host.wall]
            lo = max(z, top_of_things(plan, host) + 0.1)
            rail = hang_on(plan, info, wall, wall_s(wall, host), lo, above=0.1, depth=depth)
            if rail is not None:
                break
        if rail is None:  # a free wall, clear of the doorway
            for _try in range(15):
                wall = plan.walls[int(plan.rng.integers(len(plan.walls)))]
                half = info.footprint[0] / 2
                if wall.length < 2 * half + 0.4:
                    continue
                s = round(float(plan.rng.uniform(half + 0.2, wall.length - half - 0.2)) / 0.05) * 0.05
                if any(overlap(band(wall, s - half, s + half, 0.0, depth), k) for k in plan.keepout):
                    continue
                rail = plan.optional(hang_on, info, wall, s, z, above=0.1, need_cover=False, depth=depth)
                if rail is not None:
                    break
        if rail is None:
            break
        out.append(rail)
        for (ax, ay, az), _ in spots:
            b = plan.on_anchor(towel, rail, (ax, ay, az))
            b.clutter = True
    return out


def _towel_spots(rail: AssetInfo, towel: AssetInfo | None) -> list[tuple[tuple[float, float, float], float]]:
    """Where a folded towel lies on a rail: on its bar, moved out just enough to clear the wall
    behind it; with the towel's half depth. A double rail holds one towel across both bars."""
    anchors = rail.anchors.get("Towel", ())
    if towel is None or not anchors:
        return []
    half = (towel.bounds[1][1] - towel.bounds[0][1]) / 2
    back = rail.bounds[0][1]
    ax = sum(a[0] for a in anchors) / len(anchors)
    ay = max(sum(a[1] for a in anchors) / len(anchors), back + 0.005 + half)
    az = max(a[2] for a in anchors)
    return [((ax, ay, az), half)]


# --- floor clutter ---------------------------------------------------------------------------


def floor_clutter(plan: Plan, kinds: dict[str, float], front: float = 0.25) -> list[Placed]:
    """Baskets, laundry baskets, shoes: each kind with its probability, against a wall."""
    out = []
    for kind, prob in kinds.items():
        if not fits_room(plan, kind) or plan.rng.random() >= prob:
            continue
        b = plan.optional(Plan.against_wall, pick_for(plan, kind), front=front, gap=0.03, corner_bias=0.5, tries=20)
        if b is not None:
            b.clutter = True
            out.append(b)
    return out


def bath_mat(plan: Plan, host: Placed) -> Placed | None:
    """A bath mat on the floor in front of ``host`` (a bathtub or the vanity), clear of furniture."""
    if not fits_room(plan, "BathMat"):
        return None
    info = pick_for(plan, "BathMat")
    (_, _, _), (_, hy1, _) = host.info.bounds
    depth = info.bounds[1][1] - info.bounds[0][1]
    x, y = host.to_world(0.0, hy1 + 0.04 + depth / 2 - (info.bounds[0][1] + info.bounds[1][1]) / 2)
    rect = footprint(info, x, y, host.yaw)
    if not rect_in_polygon(plan.polygon, rect, margin=0.02):
        return None
    if any(b.rect is not None and overlap(rect, b.rect) for b in plan.bodies):
        return None
    b = Placed(plan.new_id(info.kind), info, x, y, 0.0, host.yaw)
    plan.bodies.append(b)
    return b

