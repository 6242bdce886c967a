"""Generate one room, ProcTHOR-style, from a seed derived from its name.

Stages: (1) layout: polygon, door, windows, materials; (2) furniture against walls; (3) free-
standing floor furniture; (4) objects on surfaces, dropped and settled by PyBullet physics, then
frozen; (5) objects on walls. The room is then loaded and checked (:mod:`.checks`); a room that
fails starts again from the next seed of its stream, and the number of rejections is kept.
"""

from __future__ import annotations

import hashlib
import logging
import math
import time
from dataclasses import dataclass

import numpy as np
import pybullet as p

from acrg_bullet.config import parse_room_name, split_of
from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.materials import FLOORS_BY_ROOM_TYPE, WALLS_BY_ROOM_TYPE
from acrg_bullet.roomspec.spec import Body, Pose, RoomSpec
from acrg_bullet.scenes import recipes
from acrg_bullet.scenes.checks import CheckReport, check_room
from acrg_bullet.scenes.plan import Placed, PlacementError, Plan
from acrg_bullet.scenes.room_types import RECIPES
from acrg_bullet.sim.world import connect, load_room

GENERATOR_VERSION = 3  # 2: the visibility check renders frames (was: rays); 3: cookware by the stove
MAX_ATTEMPTS = 60
SETTLE_STEPS = 480  # 2 s at 240 Hz
WINDOWS = {"Kitchen": (1, 2), "LivingRoom": (1, 3), "Bedroom": (1, 2), "Bathroom": (0, 1)}
PAINTINGS = {"Kitchen": (0, 1), "LivingRoom": (1, 2), "Bedroom": (1, 2), "Bathroom": (0, 1)}

log = logging.getLogger(__name__)


class RoomRejected(RuntimeError):
    """One attempt at a room failed a stage or a check."""


@dataclass
class GenerationResult:
    spec: RoomSpec
    report: CheckReport
    seconds: float
    reasons: list[str]  # why each rejected attempt failed


def room_seed(name: str) -> int:
    """The stream seed of a room, derived from its name alone."""
    return int(hashlib.sha256(f"acrg-bench/{name}".encode()).hexdigest()[:8], 16)


def split_slot(index: int) -> int:
    """Position of a room within its split (0-based)."""
    split = split_of(index)
    return index - 1 if split == "train" else (index - 21) // 2 if split == "val" else (index - 22) // 2


def _quat(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def _spec(name: str, seed: int, attempt: int, plan: Plan, polygon, height: float, materials, door,
          poses: dict[str, Pose] | None = None) -> RoomSpec:
    room_type, index = parse_room_name(name)
    bodies = tuple(
        Body(b.id, b.info.asset, b.info.kind,
             (poses or {}).get(b.id) or Pose((b.x, b.y, b.z), _quat(b.yaw)), b.parent, b.surface)
        for b in plan.bodies
    )
    return RoomSpec(name=name, room_type=room_type, index=index, split=split_of(index), seed=seed,
                    polygon=polygon, wall_height=height, materials=materials, door=door, bodies=bodies,
                    generator_version=GENERATOR_VERSION, rejections=attempt)


def link_pose(uid: int, client: int):
    """World pose of a body's URDF frame (PyBullet reports the centre-of-mass frame)."""
    com_pos, com_orn = p.getBasePositionAndOrientation(uid, physicsClientId=client)
    loc_pos, loc_orn = p.getDynamicsInfo(uid, -1, physicsClientId=client)[3:5]
    inv_pos, inv_orn = p.invertTransform(loc_pos, loc_orn)
    return p.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn)


def settle(spec: RoomSpec, dynamic: list[Placed], catalog: Catalog) -> dict[str, Pose]:
    """Drop the ``dynamic`` bodies onto their receptacles and return their resting poses."""
    client = connect()
    try:
        room = load_room(spec, client, catalog, dynamic=[b.id for b in dynamic])
        p.setPhysicsEngineParameter(fixedTimeStep=1 / 240, numSolverIterations=50, physicsClientId=client)
        for _ in range(SETTLE_STEPS):
            p.stepSimulation(physicsClientId=client)
        poses = {}
        for b in dynamic:
            uid = room.uids[b.id]
            pos, quat = link_pose(uid, client)
            lin, ang = p.getBaseVelocity(uid, physicsClientId=client)
            up = p.getMatrixFromQuaternion(quat, physicsClientId=client)[8]  # z of the body's z axis
            moved = math.hypot(pos[0] - b.x, pos[1] - b.y)
            if up < math.cos(math.radians(20)) or moved > 0.05 or math.hypot(*lin) > 0.05:
                raise RoomRejected(f"{b.id} did not settle on {b.parent} (moved {moved:.3f} m, tilt "
                                   f"{math.degrees(math.acos(max(-1.0, min(1.0, up)))):.0f} deg)")
            if not p.getClosestPoints(uid, room.uids[b.parent], 0.01, physicsClientId=client):
                raise RoomRejected(f"{b.id} fell off {b.parent}")
            poses[b.id] = Pose(tuple(pos), tuple(quat))  # type: ignore[arg-type]
        return poses
    finally:
        p.disconnect(client)


def attempt_room(name: str, attempt: int, catalog: Catalog) -> tuple[RoomSpec, CheckReport]:
    """One try at room ``name`` with the ``attempt``-th seed of its stream."""
    room_type, index = parse_room_name(name)
    seed = room_seed(name)
    rng = np.random.default_rng([seed, attempt])
    cats = recipes.choose_categories(room_type, split_slot(index), rng)
    # stage 1: layout, door, windows, materials
    polygon, height = recipes.layout(room_type, rng)
    materials = {
        "floor": str(rng.choice(FLOORS_BY_ROOM_TYPE[room_type])),
        "wall": str(rng.choice(WALLS_BY_ROOM_TYPE[room_type])),
        "ceiling": "ceiling_white",
    }
    plan = Plan(room_type, polygon, rng, catalog)
    try:
        door, _ = recipes.place_door(plan)
        recipes.place_windows(plan, door, int(rng.integers(WINDOWS[room_type][0], WINDOWS[room_type][1] + 1)))
        # stages 2-4: furniture and objects on surfaces, by room type
        RECIPES[room_type](plan, cats)
        # stage 5: objects on walls
        if "LightSwitch" in cats:
            recipes.light_switch(plan, door)
        lo, hi = PAINTINGS[room_type]
        recipes.paintings(plan, int(rng.integers(lo, hi + 1)))
    except PlacementError as e:
        raise RoomRejected(str(e)) from None
    # stage 4, physics: settle the dropped objects, then freeze them where they came to rest
    draft = _spec(name, seed, attempt, plan, polygon, height, materials, door)
    poses = settle(draft, [b for b in plan.bodies if b.dynamic], catalog)
    spec = _spec(name, seed, attempt, plan, polygon, height, materials, door, poses)
    present = {b.kind for b in spec.bodies} & cats
    if present != cats:
        raise RoomRejected(f"categories missing: {sorted(cats - present)}")
    # checks on the frozen room
    client = connect()
    try:
        report = check_room(load_room(spec, client, catalog))
    finally:
        p.disconnect(client)
    if not report.ok:
        raise RoomRejected("; ".join(report.failures[:3]))
    return spec, report


def generate_room(name: str, catalog: Catalog | None = None, max_attempts: int = MAX_ATTEMPTS) -> GenerationResult:
    """Generate ``name``, retrying with the next seed of its stream until the checks pass."""
    catalog = catalog or load_catalog()
    t0 = time.perf_counter()
    reasons = []
    for attempt in range(max_attempts):
        try:
            spec, report = attempt_room(name, attempt, catalog)
        except RoomRejected as e:
            reasons.append(str(e))
            log.info("%s attempt %d rejected: %s", name, attempt, e)
            continue
        return GenerationResult(spec, report, time.perf_counter() - t0, reasons)
    raise RuntimeError(f"{name}: no valid room in {max_attempts} attempts; last reasons: {reasons[-5:]}")
