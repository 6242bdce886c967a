"""The committed 120-room set: splits, semantics, coverage, and every room's validity checks."""

from __future__ import annotations

import collections
import math

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.config import (
    MIN_TARGET_CATEGORIES_PER_ROOM,
    ROOM_TYPES,
    TARGET_CATEGORIES,
    TARGETS_BY_ROOM_TYPE,
    all_room_names,
)
from acrg_bullet.scenes.checks import check_room
from acrg_bullet.scenes.recipes import MIN_CATEGORY_SHARE
from acrg_bullet.sim.world import connect, load_room

# the goals of generator v4 ("richer rooms"), over the committed room set
MIN_MEAN_BODIES = 40  # over all 120 rooms
MIN_MEAN_BODIES_PER_TYPE = 25
MIN_LIVING_ROOM_CATEGORIES = 8  # of the living room's 10


def _area(poly):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))


def test_all_rooms_present_with_their_split(room_set):
    assert [s.name for s in room_set] == all_room_names()
    for s in room_set:
        want = "train" if s.index <= 20 else "val" if s.index % 2 else "test"
        assert s.split == want


def test_room_footprints(room_set):
    area = {t: np.mean([_area(s.polygon) for s in room_set if s.room_type == t]) for t in ROOM_TYPES}
    assert min(area["Kitchen"], area["LivingRoom"]) > area["Bedroom"] > area["Bathroom"]
    assert 4 <= area["Bathroom"] and area["LivingRoom"] < 50
    l_shaped = [s.room_type for s in room_set if len(s.polygon) == 6]
    assert len(l_shaped) >= 10 and len(set(l_shaped)) >= 3, "some rooms of several types should be L-shaped"
    assert len({s.materials["floor"] for s in room_set}) >= 8 and len({s.materials["wall"] for s in room_set}) >= 6


def test_targets_per_room_and_coverage(room_set):
    for s in room_set:
        cats = {b.kind for b in s.bodies} & set(TARGET_CATEGORIES)
        assert cats <= set(TARGETS_BY_ROOM_TYPE[s.room_type]), s.name
        assert len(cats) >= MIN_TARGET_CATEGORIES_PER_ROOM, s.name
    for t in ROOM_TYPES:
        for split in ("train", "test"):
            rooms = [s for s in room_set if s.room_type == t and s.split == split]
            for cat in TARGETS_BY_ROOM_TYPE[t]:
                n = sum(any(b.kind == cat for b in s.bodies) for s in rooms)
                assert n * 3 >= len(rooms), f"{cat} in only {n} of {len(rooms)} {t} {split} rooms"
    doubles = sum(any(c >= 2 for k, c in collections.Counter(b.kind for b in s.bodies).items()
                      if k in TARGET_CATEGORIES) for s in room_set)
    assert doubles >= 30, "some rooms should hold two instances of a category"


def _categories(spec) -> set[str]:
    return {b.kind for b in spec.bodies} & set(TARGETS_BY_ROOM_TYPE[spec.room_type])


def test_rooms_are_furnished_and_dressed(room_set):
    """Bodies per room: at least 40 on average, 25 in every room type; clutter in every room."""
    assert np.mean([len(s.bodies) for s in room_set]) >= MIN_MEAN_BODIES
    for t in ROOM_TYPES:
        rooms = [s for s in room_set if s.room_type == t]
        assert np.mean([len(s.bodies) for s in rooms]) >= MIN_MEAN_BODIES_PER_TYPE, t
    clutter = {s.name: sum(b.parent is not None and b.kind not in TARGET_CATEGORIES for b in s.bodies)
               for s in room_set}  # non-target objects on surfaces, shelves, rails
    assert np.mean(list(clutter.values())) >= 10
    assert min(clutter.values()) >= 3, min(clutter.items(), key=lambda kv: kv[1])


def test_every_room_holds_most_of_its_target_categories(room_set):
    for s in room_set:
        need = math.ceil(MIN_CATEGORY_SHARE * len(TARGETS_BY_ROOM_TYPE[s.room_type]) - 1e-9)
        if s.room_type == "LivingRoom":
            need = max(need, MIN_LIVING_ROOM_CATEGORIES)
        assert len(_categories(s)) >= need, f"{s.name}: {sorted(_categories(s))}"
    for t in ROOM_TYPES:
        share = np.mean([len(_categories(s)) for s in room_set if s.room_type == t]) / len(TARGETS_BY_ROOM_TYPE[t])
        assert share >= MIN_CATEGORY_SHARE, t


def test_furniture_real_rooms_have(room_set, catalog):
    by_type = collections.defaultdict(list)
    for s in room_set:
        by_type[s.room_type].append(s)
    for s in by_type["Kitchen"]:
        assert s.bodies_of("Fridge"), f"{s.name} has no fridge"

    def share(t, kind):
        return np.mean([bool(s.bodies_of(kind)) for s in by_type[t]])

    assert share("Kitchen", "WallCabinet") >= 0.5
    assert share("LivingRoom", "Armchair") >= 0.8 and share("LivingRoom", "HousePlant") >= 0.8
    assert share("Bathroom", "TowelRail") >= 0.8
    assert np.mean([bool(s.bodies_of("Ottoman")) for s in by_type["LivingRoom"] + by_type["Bedroom"]]) >= 0.3
    assert np.mean([bool(s.bodies_of("OpenShelf") or s.bodies_of("WallShelf")) for s in room_set]) >= 0.7
    for s in room_set:
        for b in s.bodies_of("WallCabinet"):
            assert b.parent is None and abs(b.pose.xyz[2] - catalog[b.asset].mount_height) < 0.01, (s.name, b.id)


def test_shelves_hold_things(room_set):
    """Open shelving, wall shelves and bookcases hold objects, not bare boards."""
    for s in room_set:
        held = collections.Counter(b.parent for b in s.bodies if b.parent)
        for b in s.bodies:
            if b.kind in ("OpenShelf", "WallShelf", "Bookshelf"):
                assert held[b.id] >= 1, (s.name, b.id)


def test_a_desk_chair_at_every_desk_and_dining_chairs_at_tables(room_set, catalog):
    for s in room_set:
        chairs = s.bodies_of("Chair")
        for desk in s.bodies_of("Desk"):
            dx, dy = desk.pose.xyz[:2]
            near = [c for c in chairs if np.hypot(c.pose.xyz[0] - dx, c.pose.xyz[1] - dy) < 1.0]
            assert near, f"{s.name}: no chair at {desk.id}"
            assert any("desk" in catalog[c.asset].tags for c in near), f"{s.name}: no desk chair at {desk.id}"
        for table in s.bodies_of("DiningTable"):
            tx, ty = table.pose.xyz[:2]
            for c in chairs:
                if np.hypot(c.pose.xyz[0] - tx, c.pose.xyz[1] - ty) < 0.9:
                    assert "dining" in catalog[c.asset].tags, f"{s.name}: {c.id} at {table.id}"


def _parent(spec, body):
    return spec.body(body.parent).kind if body.parent else None


def test_kitchen_semantics(room_set):
    for s in (s for s in room_set if s.room_type == "Kitchen"):
        kinds = {b.kind for b in s.bodies}
        assert {"Stove", "CounterCabinet", "Sink", "StoveBurner"} <= kinds, s.name
        for b in s.bodies:
            if b.kind == "Sink":
                assert _parent(s, b) == "CounterCabinet"
            if b.kind == "StoveBurner":
                assert _parent(s, b) == "Stove"
            if b.kind in ("Microwave", "Toaster", "CoffeeMachine"):
                assert _parent(s, b) in ("CounterCabinet", "KitchenIsland"), (s.name, b.id)
            if b.kind in ("Pot", "Pan"):
                assert _parent(s, b) in ("StoveBurner", "CounterCabinet"), (s.name, b.id)
                stove = s.bodies_of("Stove")[0].pose.xyz
                assert np.hypot(b.pose.xyz[0] - stove[0], b.pose.xyz[1] - stove[1]) < 2.0, (s.name, b.id)


def test_other_room_semantics(room_set):
    for s in room_set:
        for b in s.bodies:
            if b.kind == "Television":
                assert _parent(s, b) == "TVStand"
            if b.kind == "Sink" and s.room_type == "Bathroom":
                assert _parent(s, b) == "Vanity"
            if b.kind == "AlarmClock":
                assert _parent(s, b) in ("Nightstand", "Desk", "Dresser")
            if b.kind == "GarbageCan" or b.kind == "Chair":
                assert b.parent is None and abs(b.pose.xyz[2]) < 0.01


@pytest.mark.parametrize("room_type", ROOM_TYPES)
def test_every_room_passes_its_checks(room_set, catalog, room_type):
    """Interpenetration, support, one walkable region of >= 40 cells, every target seen: all 120 rooms."""
    for spec in (s for s in room_set if s.room_type == room_type):
        client = connect()
        try:
            report = check_room(load_room(spec, client, catalog))
        finally:
            p.disconnect(client)
        assert report.ok, f"{spec.name}: {report.failures}"
