"""Room generation: determinism, seeds, stages, rejection."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from acrg_bullet.config import ROOM_TYPES, TARGET_CATEGORIES, TARGETS_BY_ROOM_TYPE
from acrg_bullet.roomspec.spec import dumps
from acrg_bullet.roomspec.store import load_spec, scenes_dir
from acrg_bullet.scenes import recipes
from acrg_bullet.scenes.build import build_specs, resolve_rooms
from acrg_bullet.scenes.checks import CheckReport
from acrg_bullet.scenes.generator import (
    HIDING_DISTANCE,
    RoomRejected,
    attempt_room,
    blamed_clutter,
    generate_room,
    room_seed,
    split_slot,
)

# a deterministic sample: one train, one val and one test room of each type
SAMPLE = [f"{t}_{i:02d}" for t in ROOM_TYPES for i in (3, 21, 30)]


@pytest.mark.parametrize("name", SAMPLE)
def test_regeneration_is_byte_identical(name, catalog):
    fresh = generate_room(name, catalog).spec
    assert dumps(fresh) == (scenes_dir() / f"{name}.json").read_text()


@pytest.mark.slow
def test_full_room_set_regenerates_byte_identical(tmp_path):
    build_specs(tmp_path, resolve_rooms(None), workers=2, progress=False)
    for f in sorted(scenes_dir().glob("*.json")):
        assert (tmp_path / f.name).read_text() == f.read_text(), f.name


def test_build_writes_spec_and_manifest_and_resumes(tmp_path, catalog):
    stats = build_specs(tmp_path, ["Bathroom_05", "Bedroom_22"], progress=False)
    assert [s.name for s in stats] == ["Bathroom_05", "Bedroom_22"]
    assert load_spec("Bathroom_05", tmp_path).name == "Bathroom_05"
    assert (tmp_path / "Bathroom_05.json").read_text() == (scenes_dir() / "Bathroom_05.json").read_text()
    assert build_specs(tmp_path, ["Bathroom_05", "Bedroom_22"], progress=False) == []  # nothing left to do
    (tmp_path / "Bedroom_22.json").write_text("{")  # a corrupted spec is rebuilt
    assert [s.name for s in build_specs(tmp_path, ["Bathroom_05", "Bedroom_22"], progress=False)] == ["Bedroom_22"]


def test_seed_comes_from_the_name_only():
    assert room_seed("Kitchen_01") == room_seed("Kitchen_01") != room_seed("Kitchen_02")


def test_a_rejected_attempt_moves_on_to_the_next_seed(room_set, catalog):
    spec = next(s for s in room_set if s.rejections > 0)
    with pytest.raises(RoomRejected):  # the first seed of its stream was rejected
        attempt_room(spec.name, 0, catalog)
    assert dumps(attempt_room(spec.name, spec.rejections, catalog)[0]) == dumps(spec)


def test_round_robin_covers_every_category():
    for t in ROOM_TYPES:
        for window in range(20):
            slots = range(window, window + 5)
            picks = [recipes.choose_categories(t, slot, np.random.default_rng(slot)) for slot in slots]
            for cat in TARGETS_BY_ROOM_TYPE[t]:
                assert sum(cat in p for p in picks) >= 2, (t, cat)


def test_split_slots():
    assert [split_slot(i) for i in (1, 20, 21, 29, 22, 30)] == [0, 19, 0, 4, 0, 4]


def test_layout_is_on_the_lattice_and_counter_clockwise():
    rng = np.random.default_rng(0)
    for t in ROOM_TYPES:
        for _ in range(20):
            poly, h = recipes.layout(t, rng)
            assert all((x * 4).is_integer() and (y * 4).is_integer() for x, y in poly)
            area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))
            assert area > 0 and 2.4 <= h <= 2.9


def test_an_up_to_date_build_leaves_the_manifest_untouched(scenes_copy):
    manifest = scenes_copy / "manifest.json"
    before, text = os.stat(manifest).st_mtime_ns, manifest.read_bytes()
    assert build_specs(scenes_copy, ["Bathroom_05", "Bedroom_22"], progress=False) == []
    assert os.stat(manifest).st_mtime_ns == before and manifest.read_bytes() == text


def test_rooms_keep_most_of_their_categories():
    """At least 80 % of the room type's target categories in every room, the fixed ones always."""
    for t in ROOM_TYPES:
        need = math.ceil(recipes.MIN_CATEGORY_SHARE * len(TARGETS_BY_ROOM_TYPE[t]) - 1e-9)
        for slot in range(20):
            for seed in range(5):
                cats = recipes.choose_categories(t, slot, np.random.default_rng([seed, slot]))
                assert len(cats) >= need and recipes.ALWAYS[t] <= cats <= set(TARGETS_BY_ROOM_TYPE[t]), (t, slot)
    assert "Fridge" in recipes.ALWAYS["Kitchen"]


def test_only_clutter_is_left_out_to_pass_the_checks(room_set):
    spec = next(s for s in room_set if s.room_type == "LivingRoom")
    clutter = {b.id for b in spec.bodies if b.parent is not None and b.kind not in TARGET_CATEGORIES}
    furniture = [b.id for b in spec.bodies if b.parent is None and b.kind not in TARGET_CATEGORIES]
    some = sorted(clutter)[0]
    report = CheckReport(penetrations=[(some, furniture[0], 0.02)], n_components=1, walkable=[(0, 0)] * 50)
    assert blamed_clutter(spec, report, clutter) == {some}
    report = CheckReport(penetrations=[(furniture[0], furniture[1], 0.02)], n_components=1, walkable=[(0, 0)] * 50)
    assert blamed_clutter(spec, report, clutter) is None  # furniture is never taken away
    target = next(b for b in spec.bodies if b.kind in TARGET_CATEGORIES and b.parent is not None)
    near = {b.id for b in spec.bodies if b.id in clutter and np.hypot(
        b.pose.xyz[0] - target.pose.xyz[0], b.pose.xyz[1] - target.pose.xyz[1]) < HIDING_DISTANCE}
    report = CheckReport(unseen_targets=[target.id], n_components=1, walkable=[(0, 0)] * 50)
    assert blamed_clutter(spec, report, clutter) == (near or None)
