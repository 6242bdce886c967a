"""The four room types' furniture recipes (stages 2-4); :data:`RECIPES` is the registry.

Each recipe places, in order: furniture against the walls (stage 2); free-standing furniture and
floor clutter (stage 3), each optional piece only where it leaves the floor walkable in one
piece (:meth:`Plan.optional`); the target objects on surfaces (stage 4); the wall furniture
that hangs over floor furniture (wall cabinets, wall shelves, towel rails), high enough to
clear the targets below; and last the clutter on every surface, under the wall furniture.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from acrg_bullet.roomspec.catalog import AssetInfo
from acrg_bullet.scenes import dressing
from acrg_bullet.scenes.plan import Placed, PlacementError, Plan, footprint, rect_in_polygon
from acrg_bullet.scenes.recipes import (
    chair_at,
    chairs_around,
    extra_instances,
    hang,
    put_on,
    surface_objects,
)

Recipe = Callable[[Plan, set[str]], None]


# --- shared pieces ---------------------------------------------------------------------------


def snapshot(plan: Plan) -> tuple:
    return plan.snapshot()


def restore(plan: Plan, snap: tuple) -> None:
    plan.restore(snap)


wall_s = dressing.wall_s


def place_run(plan: Plan, infos: list[AssetInfo], front: float, tries: int = 40,
              avoid_wall: int | None = None) -> list[Placed] | None:
    """Stand ``infos`` side by side along one wall (a counter run), all or nothing."""
    widths = [i.bounds[1][0] - i.bounds[0][0] for i in infos]
    total = sum(widths) + 0.004 * len(infos)
    walls = [w for w in plan.walls if w.length >= total + 0.02 and w.index != avoid_wall]
    walls = walls or [w for w in plan.walls if w.length >= total + 0.02]
    for _ in range(tries):
        if not walls:
            return None
        wall = walls[int(plan.rng.integers(len(walls)))]
        r = plan.rng.random()
        s0 = 0.01 if r < 0.35 else wall.length - total - 0.01 if r < 0.7 else \
            float(plan.rng.uniform(0.01, wall.length - total - 0.01))
        snap = snapshot(plan)
        out, s = [], s0
        for info, width in zip(infos, widths):
            centre = s + width / 2 - (info.bounds[0][0] + info.bounds[1][0]) / 2
            b = plan.against_wall(info, front=front, walls=[wall], s=centre, tries=1)
            if b is None:
                break
            out.append(b)
            s += width + 0.004
        if len(out) == len(infos):
            return out
        restore(plan, snap)
    return None


def pick_width(plan: Plan, kind: str, width: float, style: int | None = None) -> AssetInfo:
    vs = [v for v in plan.catalog.variants(kind)
          if abs(v.footprint[0] - width) < 0.03 and (style is None or v.variant // 3 == style)]
    vs = vs or plan.catalog.variants(kind)
    return vs[int(plan.rng.integers(len(vs)))]


def floor_cover(plan: Plan, kind: str, x: float, y: float, yaw: float) -> Placed | None:
    """A rug: walkable, so it takes no floor space from other furniture."""
    info = plan.pick(kind)
    if not rect_in_polygon(plan.polygon, footprint(info, x, y, yaw), margin=0.05):
        return None
    b = Placed(plan.new_id(kind), info, x, y, 0.0, yaw)
    plan.bodies.append(b)
    return b


def along_wall(plan: Plan, kind: str, front: float, corner_bias: float = 0.3, gap: float = 0.03,
               required: bool = False, side: float = 0.0) -> Placed | None:
    b = plan.against_wall(dressing.pick_for(plan, kind), front=front, gap=gap, corner_bias=corner_bias, side=side)
    if b is None and required:
        raise PlacementError(f"no wall space for {kind}")
    return b


def mount_all(plan: Plan, parent: Placed, kind: str, tag: str | None = None, n: int | None = None) -> list[Placed]:
    anchors = list(parent.info.anchors.get(kind, ()))
    if n is not None:
        anchors = anchors[:n]
    info = plan.pick(kind, tag)
    return [plan.on_anchor(info, parent, a) for a in anchors]


def facing(yaw_of_wall: float) -> float:
    return yaw_of_wall + math.pi


def desk_with_chair(plan: Plan, tries: int = 4) -> Placed | None:
    """A desk against a wall with its desk chair in front; the desk keeps the chair's floor free
    (its front zone), and a desk whose chair does not fit after all is taken away."""
    chair = plan.pick("Chair", "desk")
    front = CHAIR_GAP + (chair.bounds[1][1] - chair.bounds[0][1]) + 0.25
    for _ in range(tries):
        snap = snapshot(plan)
        desk = along_wall(plan, "Desk", front=front)
        if desk is None:
            return None
        if chair_at(plan, desk, chair) is not None:
            return desk
        restore(plan, snap)
    return None


def plants(plan: Plan, n: int) -> None:
    """Up to ``n`` floor plants, in corners first."""
    for _ in range(n):
        extra(plan, "HousePlant", front=0.2, corner_bias=0.8)


def extra(plan: Plan, kind: str, **kwargs) -> Placed | None:
    """An optional piece against a wall (see :meth:`Plan.optional`)."""
    if not dressing.fits_room(plan, kind):
        return None
    return plan.optional(along_wall, kind, **kwargs)


def maybe(plan: Plan, prob: float) -> bool:
    return plan.rng.random() < prob


CHAIR_GAP = 0.08  # metres between a desk's front and its chair (recipes.chair_at)
DINING_AREA = 24.0  # square metres from which a living room has room for a dining table


def area(plan: Plan) -> float:
    poly = plan.polygon
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))


def dining_set(plan: Plan, n_chairs: int) -> Placed | None:
    """A dining table standing free with dining chairs round it (none placed unless a chair fits)."""
    snap = plan.snapshot()
    table = plan.free_standing(plan.pick("DiningTable"), margin=0.7, tries=30)
    if table is None:
        return None
    if chairs_around(plan, table, n_chairs) == 0:
        plan.restore(snap)
        return None
    return table


# --- kitchen ---------------------------------------------------------------------------------


def kitchen(plan: Plan, cats: set[str]) -> None:
    rng = plan.rng
    # stage 2: a counter run with a stove and a sink cabinet; the fridge at one end
    style = int(rng.integers(2))
    modules = [plan.pick("Stove"), pick_width(plan, "CounterCabinet", float(rng.choice([0.8, 1.0])), style)]
    modules += [pick_width(plan, "CounterCabinet", float(rng.choice([0.6, 0.8, 1.0])), style)
                for _ in range(int(rng.integers(2, 5)))]
    modules = plan.shuffled(modules)
    fridge = plan.pick("Fridge") if "Fridge" in cats else None
    with_fridge = ([fridge] + modules if rng.random() < 0.5 else modules + [fridge]) if fridge else modules
    run = place_run(plan, with_fridge, front=0.75)
    while run is None and len(modules) > 2:  # a small kitchen: drop a plain cabinet and retry
        plain = [i for i, m in enumerate(modules) if m.kind == "CounterCabinet" and not m.anchors.get("Sink")]
        if not plain:
            break
        modules.pop(plain[-1])
        with_fridge = ([fridge] + modules if with_fridge[0] is fridge else modules + [fridge]) if fridge else modules
        run = place_run(plan, with_fridge, front=0.75)
    if run is None and fridge is not None:  # the fridge on a wall of its own
        run = place_run(plan, modules, front=0.75)
        if run is not None:
            along_wall(plan, "Fridge", front=0.8, corner_bias=0.7, required=True)
    if run is None:
        raise PlacementError("no wall for the counter run")
    counters = [b for b in run if b.info.kind != "Fridge"]
    if rng.random() < 0.75:  # a second, shorter run elsewhere
        second = [pick_width(plan, "CounterCabinet", float(rng.choice([0.6, 0.8, 1.0])), style)
                 for _ in range(int(rng.integers(1, 3)))]
        counters += place_run(plan, second, front=0.75, avoid_wall=run[0].wall, tries=15) or []
    # fixtures: the sink in its cabinet, burners on the stove (the wall cabinets clear them)
    sink_cabs = [b for b in run if b.info.anchors.get("Sink")]
    mount_all(plan, sink_cabs[int(rng.integers(len(sink_cabs)))], "Sink", tag="kitchen")
    stove = next(b for b in run if b.info.kind == "Stove")
    mount_all(plan, stove, "StoveBurner")
    # stage 3: dining table or island with chairs, the garbage can, open shelving, plants, baskets
    table = None
    kinds = ["DiningTable", "KitchenIsland"] if rng.random() < 0.65 else ["KitchenIsland", "DiningTable"]
    for kind in kinds:
        table = plan.free_standing(plan.pick(kind), margin=0.75 if kind == "KitchenIsland" else 0.7)
        if table is not None:
            break
    if "Chair" in cats:
        if table is None or chairs_around(plan, table, int(rng.integers(2, 5))) == 0:
            raise PlacementError("no table with room for chairs")
    if "GarbageCan" in cats:
        along_wall(plan, "GarbageCan", front=0.3, corner_bias=0.5, required=True)
    if maybe(plan, 0.5):
        extra(plan, "OpenShelf", front=0.6)
    plants(plan, int(rng.integers(0, 2)))
    dressing.floor_clutter(plan, {"Basket": 0.4})
    # stage 4: the objects on surfaces; upper cabinets over the counters, a shelf; the clutter
    surface_objects(plan, cats, extra_instances(plan, {"Bowl": (1, 2), "Plate": (1, 3)}, cats))
    dressing.wall_cabinets(plan, counters)
    dressing.wall_shelves(plan, int(rng.integers(2, 4)))
    dressing.dress_surfaces(plan)


# --- living room -----------------------------------------------------------------------------


def living_room(plan: Plan, cats: set[str]) -> None:
    rng = plan.rng
    # stage 2: the TV stand against a wall, the sofa facing it across the room
    tv_stand = along_wall(plan, "TVStand", front=1.8, corner_bias=0.0, required=True)
    tv_wall = plan.walls[tv_stand.wall]
    sofa_info = plan.pick("Sofa")
    sofa = None
    opposite = [w for w in plan.walls if abs(w.n[0] + tv_wall.n[0]) + abs(w.n[1] + tv_wall.n[1]) < 1e-6]
    for wall in plan.shuffled(opposite):
        dist = (tv_stand.x - wall.a[0]) * wall.n[0] + (tv_stand.y - wall.a[1]) * wall.n[1]
        if dist <= 4.8:
            sofa = plan.against_wall(sofa_info, front=0.4, walls=[wall], s=wall_s(wall, tv_stand) +
                                     float(rng.uniform(-0.3, 0.3)), tries=1)
        if sofa is not None:
            break
    if sofa is None:  # free-standing, 2.6-3.0 m from the TV, facing it
        d = float(rng.uniform(2.6, 3.0))
        x, y = tv_stand.x + tv_wall.n[0] * d, tv_stand.y + tv_wall.n[1] * d
        sofa = plan.add_floor(sofa_info, x, y, facing(tv_wall.yaw), (0.4, 0.5, 0.3, 0.3))
    if sofa is None:
        sofa = along_wall(plan, "Sofa", front=0.9, required=True)
    # stage 3: coffee table in front of the sofa, armchairs and an ottoman around it, lamps,
    # shelves, desk, rug, plants
    (_, _, _), (_, sy1, _) = sofa.info.bounds
    ct_info = plan.pick("CoffeeTable")
    ct_depth = ct_info.bounds[1][1] - ct_info.bounds[0][1]
    coffee = None
    for dx in (0.0, -0.3, 0.3):  # centred on the sofa, else a little to one side
        cx, cy = sofa.to_world(dx, sy1 + 0.45 + ct_depth / 2)
        coffee = plan.add_floor(ct_info, cx, cy, sofa.yaw, (0.35, 0.0, 0.35, 0.35), ignore=(sofa.id, tv_stand.id))
        if coffee is not None:
            break
    if coffee is not None and rng.random() < 0.6:
        floor_cover(plan, "Rug", coffee.x, coffee.y, coffee.yaw)
    if coffee is not None:
        ct_w = ct_info.bounds[1][0] - ct_info.bounds[0][0]
        for side in plan.shuffled([1, -1])[:int(rng.integers(1, 3))]:
            arm = plan.pick("Armchair")
            ax, ay = coffee.to_world(side * (ct_w / 2 + 0.35 + arm.footprint[1] / 2), 0.0)
            plan.optional(Plan.add_floor, arm, ax, ay, sofa.yaw - side * math.pi / 2, (0.3, 0.3, 0.2, 0.2),
                          ignore=(coffee.id,))
    if not plan.has("Armchair"):  # a reading corner
        extra(plan, "Armchair", front=0.5, corner_bias=1.0)
    if dressing.fits_room(plan, "Ottoman") and rng.random() < 0.6:
        centre = coffee or sofa
        plan.optional(Plan.free_standing, dressing.pick_for(plan, "Ottoman"), margin=0.3, tries=30,
                      near=(centre.x, centre.y, 1.5))
    sw = (sofa.info.bounds[1][0] - sofa.info.bounds[0][0]) / 2
    sy0 = sofa.info.bounds[0][1]
    ends = plan.shuffled([1, -1])
    if "FloorLamp" in cats:
        lamp = plan.pick("FloorLamp")
        lx, ly = sofa.to_world(ends[0] * (sw + 0.05 + lamp.footprint[0] / 2), sy0 + lamp.footprint[1] / 2)
        if plan.add_floor(lamp, lx, ly, sofa.yaw, (0.1, 0.0, 0.05, 0.05), ignore=(sofa.id,)) is None:
            along_wall(plan, "FloorLamp", front=0.2, corner_bias=1.0, gap=0.08, required=True)
    if "DeskLamp" in cats or rng.random() < 0.6:
        st = plan.pick("SideTable")
        tx, ty = sofa.to_world(ends[1] * (sw + 0.05 + st.footprint[0] / 2), sy0 + st.footprint[1] / 2)
        plan.optional(Plan.add_floor, st, tx, ty, sofa.yaw, (0.1, 0.0, 0.05, 0.05), ignore=(sofa.id,))
    if "DeskLamp" in cats and not plan.has("SideTable"):  # no room at the sofa: beside a wall then
        along_wall(plan, "SideTable", front=0.4, corner_bias=0.5)
    if "Book" in cats or rng.random() < 0.6:
        extra(plan, "Bookshelf", front=0.6)
    if rng.random() < 0.6:
        extra(plan, "OpenShelf", front=0.6)
    if "Laptop" in cats or ("Chair" in cats and rng.random() < 0.6) or rng.random() < 0.25:
        plan.optional(desk_with_chair)
    if "Chair" in cats and not plan.has("Chair"):
        along_wall(plan, "Chair", front=0.5, gap=0.1, required=True)
    if "GarbageCan" in cats:
        along_wall(plan, "GarbageCan", front=0.3, corner_bias=0.6, required=True)
    if area(plan) >= DINING_AREA and rng.random() < 0.6:  # a dining corner in a large living room
        plan.optional(dining_set, int(rng.integers(2, 5)))
    plants(plan, int(rng.integers(1, 4)))
    dressing.floor_clutter(plan, {"Basket": 0.5, "Box": 0.2})
    # stage 4: cushions against the seat backs, objects on surfaces; wall shelves over them; clutter
    dressing.on_seats(plan, "Sofa", (2, 3))
    dressing.on_seats(plan, "Armchair", (0, 1))
    surface_objects(plan, cats, extra_instances(plan, {"Book": (1, 3)}, cats))
    dressing.wall_shelves(plan, int(rng.integers(2, 5)))
    dressing.dress_surfaces(plan)


# --- bedroom ---------------------------------------------------------------------------------


def bedroom(plan: Plan, cats: set[str]) -> None:
    rng = plan.rng
    # stage 2: the bed with its head to a wall, nightstands beside it, wardrobe, dresser, desk
    bed = along_wall(plan, "Bed", front=0.6, side=0.55, corner_bias=0.15, required=True)
    wall = plan.walls[bed.wall]
    bw = (bed.info.bounds[1][0] - bed.info.bounds[0][0]) / 2
    n_ns = 2 if rng.random() < 0.7 else 1
    for side in plan.shuffled([1, -1])[:n_ns]:
        ns = plan.pick("Nightstand")
        s = wall_s(wall, bed) + side * (bw + 0.04 + ns.footprint[0] / 2)
        (x0, y0, _), _ = ns.bounds
        px, py = wall.point(s, 0.03 - y0)
        plan.add_floor(ns, px, py, wall.yaw, (0.3, 0.0, 0.0, 0.0), wall=wall.index, ignore=(bed.id,))
    if rng.random() < 0.6:
        extra(plan, "Wardrobe", front=0.8)
    if rng.random() < 0.7 or not plan.has("Nightstand"):
        extra(plan, "Dresser", front=0.7)
    if "Laptop" in cats or "Chair" in cats or rng.random() < 0.5:
        plan.optional(desk_with_chair)
    if "Chair" in cats and not plan.has("Chair"):
        along_wall(plan, "Chair", front=0.5, gap=0.1, required=True)
    # stage 3: shelves, an armchair, rug at the foot of the bed, garbage can, plant, clothes baskets
    if rng.random() < 0.45:
        extra(plan, "Bookshelf", front=0.6)
    if rng.random() < 0.5:
        extra(plan, "OpenShelf", front=0.6)
    if rng.random() < 0.5:
        extra(plan, "Armchair", front=0.5, corner_bias=1.0)
    if dressing.fits_room(plan, "Ottoman") and rng.random() < 0.4:
        (_, _, _), (_, by1, _) = bed.info.bounds
        info = dressing.pick_for(plan, "Ottoman")
        ox, oy = bed.to_world(0.0, by1 + 0.05 + info.footprint[1] / 2)
        plan.optional(Plan.add_floor, info, ox, oy, bed.yaw, (0.3, 0.0, 0.1, 0.1), ignore=(bed.id,))
    if rng.random() < 0.5:
        (_, _, _), (_, by1, _) = bed.info.bounds
        rx, ry = bed.to_world(0.0, by1 - 0.3)
        floor_cover(plan, "Rug", rx, ry, bed.yaw)
    if "GarbageCan" in cats:
        along_wall(plan, "GarbageCan", front=0.3, corner_bias=0.6, required=True)
    plants(plan, int(rng.integers(0, 3)))
    dressing.floor_clutter(plan, {"LaundryBasket": 0.6, "Shoes": 0.8, "Basket": 0.3})
    dressing.floor_clutter(plan, {"Shoes": 0.5})  # a second pair
    # stage 4: pillows at the head of the bed, objects on surfaces; wall shelves over them; clutter
    dressing.on_bed(plan, bed)
    surface_objects(plan, cats, extra_instances(plan, {"Book": (1, 3)}, cats))
    dressing.wall_shelves(plan, int(rng.integers(2, 5)))
    dressing.on_seats(plan, "Armchair", (0, 1))
    dressing.dress_surfaces(plan)


# --- bathroom --------------------------------------------------------------------------------


def bathroom(plan: Plan, cats: set[str]) -> None:
    rng = plan.rng
    # stage 2: bathtub in a corner, vanity with its sink and mirror, toilet
    tub = along_wall(plan, "Bathtub", front=0.45, corner_bias=1.0) if rng.random() < 0.85 else None
    vanity = along_wall(plan, "Vanity", front=0.6, required=True)
    sink = mount_all(plan, vanity, "Sink", tag="bathroom")
    along_wall(plan, "Toilet", front=0.5, side=0.15, required=True)
    # the mirror above the vanity (a wall object, hung now so the rails and shelves keep off it)
    mirror = plan.pick("Mirror")
    wall = plan.walls[vanity.wall]
    top = max([b.top for b in sink] + [vanity.top])
    z = max(mirror.mount_height, top + 0.1)
    half = mirror.footprint[0] / 2
    s = wall_s(wall, vanity)
    if plan.wall_free(wall, s - half, s + half, z, z + mirror.height):
        hang(plan, mirror, wall, s, z)
        plan.wall_spans.append((wall.index, s - half, s + half, z, z + mirror.height))
    # stage 3: garbage can, sometimes a side table, a laundry basket, a plant; the bath mat
    if "GarbageCan" in cats:
        along_wall(plan, "GarbageCan", front=0.25, corner_bias=0.5, required=True)
    if rng.random() < 0.7:
        extra(plan, "SideTable", front=0.3, corner_bias=0.5)
    if rng.random() < 0.5:
        extra(plan, "OpenShelf", front=0.4, corner_bias=0.7)
    dressing.floor_clutter(plan, {"LaundryBasket": 0.4, "Basket": 0.3})
    if rng.random() < 0.2:
        plants(plan, 1)
    if rng.random() < 0.8:
        dressing.bath_mat(plan, tub if tub is not None and rng.random() < 0.7 else vanity)
    # stage 4: objects on surfaces (a side table is fetched if the vanity top is full)
    if "CellPhone" in cats and put_on(plan, "CellPhone", ("Vanity", "SideTable")) is None:
        along_wall(plan, "SideTable", front=0.3, required=True)
        if put_on(plan, "CellPhone", ("SideTable",)) is None:
            raise PlacementError("no place for CellPhone")
    # wall furniture: towel rails (over the bathtub or the toilet when they fit), shelves; clutter
    dressing.towel_rails(plan, 2)
    dressing.wall_shelves(plan, int(rng.integers(2, 4)))
    dressing.dress_surfaces(plan)


RECIPES: dict[str, Recipe] = {
    "Kitchen": kitchen,
    "LivingRoom": living_room,
    "Bedroom": bedroom,
    "Bathroom": bathroom,
}
