"""Generate one room, ProcTHOR-style, from a seed derived from its name.

Stages: (1) layout: polygon, door, windows, materials; (2) furniture against walls; (3) free-
standing floor furniture, floor clutter and wall furniture; (4) objects on surfaces, the targets
then the clutter, dropped and settled by PyBullet physics, then frozen; (5) objects on walls.
The room is then loaded and checked (:mod:`.checks`); a room that fails starts again from the
next seed of its stream, and the number of rejections is kept.

Clutter (non-target objects, see :mod:`.dressing`) never costs a room: a clutter object that does
not settle is left out and the rest settled again; when the checks fail only because of clutter
(it interpenetrates, hangs loose, hides a target, or blocks the floor), that clutter is left out
and the checks run again.
"""

from __future__ import annotations

import hashlib
import logging
import math
import time
from dataclasses import dataclass

import numpy as np
import pybullet as p

from acrg_bullet.config import MIN_WALKABLE_CELLS, parse_room_name, split_of
from acrg_bullet.roomspec.catalog import Catalog, load_catalog
from acrg_bullet.roomspec.materials import RoomLook, draw_room_look
from acrg_bullet.roomspec.spec import Body, Pose, RoomSpec
from acrg_bullet.scenes import dressing, recipes
from acrg_bullet.scenes.checks import CheckReport, check_room
from acrg_bullet.scenes.plan import Placed, PlacementError, Plan
from acrg_bullet.scenes.room_types import RECIPES
from acrg_bullet.sim.world import connect, load_room

GENERATOR_VERSION = 4  # 2: the visibility check renders frames (was: rays); 3: cookware by the stove;
# 4: richer rooms (clutter, wall furniture, armchairs, desk chairs, a fridge in every kitchen)
MAX_ATTEMPTS = 60
SETTLE_STEPS = 480  # 2 s at 240 Hz
SETTLE_ROUNDS = 3  # settling again without the clutter that did not settle
REPAIR_ROUNDS = 2  # checking again without the clutter the checks blamed
HIDING_DISTANCE = 0.6  # metres: clutter this near an unseen target is taken to hide it
WINDOWS = {"Kitchen": (1, 2), "LivingRoom": (1, 3), "Bedroom": (1, 2), "Bathroom": (0, 1)}
PAINTINGS = {"Kitchen": (0, 2), "LivingRoom": (1, 3), "Bedroom": (1, 3), "Bathroom": (0, 1)}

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


def _spec(name: str, seed: int, attempt: int, plan: Plan, polygon, height: float, look: RoomLook, door,
          poses: dict[str, Pose] | None = None) -> RoomSpec:
    room_type, index = parse_room_name(name)
    bodies = tuple(
        Body(b.id, b.info.asset, b.info.kind,
             (poses or {}).get(b.id) or Pose((b.x, b.y, b.z), _quat(b.yaw)), b.parent, b.surface)
        for b in plan.bodies
    )
    return RoomSpec(name=name, room_type=room_type, index=index, split=split_of(index), seed=seed,
                    polygon=polygon, wall_height=height, materials=dict(look.materials), door=door, bodies=bodies,
                    generator_version=GENERATOR_VERSION, rejections=attempt, lighting=look.lighting)


def link_pose(uid: int, client: int):
    """World pose of a body's URDF frame (PyBullet reports the centre-of-mass frame)."""
    com_pos, com_orn = p.getBasePositionAndOrientation(uid, physicsClientId=client)
    loc_pos, loc_orn = p.getDynamicsInfo(uid, -1, physicsClientId=client)[3:5]
    inv_pos, inv_orn = p.invertTransform(loc_pos, loc_orn)
    return p.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn)


def settle(spec: RoomSpec, dynamic: list[Placed], catalog: Catalog) -> tuple[dict[str, Pose], list[Placed], str]:
    """Drop the ``dynamic`` bodies onto their receptacles; returns their resting poses, the ones
    that did not settle, and why the first of those did not."""
    client = connect()
    try:
        room = load_room(spec, client, catalog, dynamic=[b.id for b in dynamic], render_order=False)
        p.setPhysicsEngineParameter(fixedTimeStep=1 / 240, numSolverIterations=50, physicsClientId=client)
        for _ in range(SETTLE_STEPS):
            p.stepSimulation(physicsClientId=client)
        poses, failed, why = {}, [], ""
        for b in dynamic:
            uid = room.uids[b.id]
            pos, quat = link_pose(uid, client)
            lin, ang = p.getBaseVelocity(uid, physicsClientId=client)
            up = p.getMatrixFromQuaternion(quat, physicsClientId=client)[8]  # z of the body's z axis
            moved = math.hypot(pos[0] - b.x, pos[1] - b.y)
            reason = ""
            if up < math.cos(math.radians(20)) or moved > 0.05 or math.hypot(*lin) > 0.05:
                reason = (f"{b.id} did not settle on {b.parent} (moved {moved:.3f} m, tilt "
                          f"{math.degrees(math.acos(max(-1.0, min(1.0, up)))):.0f} deg)")
            elif not p.getClosestPoints(uid, room.uids[b.parent], 0.01, physicsClientId=client):
                reason = f"{b.id} fell off {b.parent}"
            if reason:
                failed.append(b)
                why = why or reason
            else:
                poses[b.id] = Pose(tuple(pos), tuple(quat))  # type: ignore[arg-type]
        return poses, failed, why
    finally:
        p.disconnect(client)


def settle_plan(plan: Plan, make_spec, catalog: Catalog) -> dict[str, Pose]:
    """Settle the plan's dynamic bodies; clutter that does not settle is taken out of the plan
    and the rest settled again. A target that does not settle rejects the room."""
    for _ in range(SETTLE_ROUNDS):
        dynamic = [b for b in plan.bodies if b.dynamic]
        poses, failed, why = settle(make_spec(), dynamic, catalog)
        if not failed:
            return poses
        if not all(b.clutter for b in failed):
            raise RoomRejected(why)
        drop(plan, {b.id for b in failed})
    raise RoomRejected(f"clutter still unsettled after {SETTLE_ROUNDS} rounds: {why}")


def drop(plan: Plan, ids: set[str]) -> None:
    """Take bodies (and whatever rests on them) out of the plan."""
    while True:
        more = {b.id for b in plan.bodies if b.parent in ids} - ids
        if not more:
            break
        ids |= more
    plan.bodies[:] = [b for b in plan.bodies if b.id not in ids]


def blamed_clutter(spec: RoomSpec, report: CheckReport, clutter: set[str]) -> set[str] | None:
    """The clutter to leave out so that the failed checks may pass, or None when some failure
    is not clutter's doing."""
    out: set[str] = set()
    for a, b, _ in report.penetrations:
        if a not in clutter and b not in clutter:
            return None
        out |= {a, b} & clutter
    for b in report.unsupported:
        if b not in clutter:
            return None
        out.add(b)
    if report.n_components != 1 or len(report.walkable) < MIN_WALKABLE_CELLS:
        floor = {b.id for b in spec.bodies if b.id in clutter and b.parent is None}
        if not floor:
            return None
        out |= floor
    for t in report.unseen_targets:
        tx, ty, tz = spec.body(t).pose.xyz
        hiding = {b.id for b in spec.bodies if b.id in clutter
                  and math.hypot(b.pose.xyz[0] - tx, b.pose.xyz[1] - ty) < HIDING_DISTANCE}
        if not hiding:
            return None
        out |= hiding
    return out or None


def attempt_room(name: str, attempt: int, catalog: Catalog) -> tuple[RoomSpec, CheckReport]:
    """One try at room ``name`` with the ``attempt``-th seed of its stream."""
    room_type, index = parse_room_name(name)
    seed = room_seed(name)
    rng = np.random.default_rng([seed, attempt])
    cats = recipes.choose_categories(room_type, split_slot(index), rng)
    # stage 1: layout, door, windows, materials
    polygon, height = recipes.layout(room_type, rng)
    look = draw_room_look(room_type, rng)  # floor, wall and ceiling materials, and the room's light
    plan = Plan(room_type, polygon, rng, catalog, wall_height=height)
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
    poses = settle_plan(plan, lambda: _spec(name, seed, attempt, plan, polygon, height, look, door), catalog)
    dressing.drop_empty(plan)
    spec = _spec(name, seed, attempt, plan, polygon, height, look, door, poses)
    present = {b.kind for b in spec.bodies} & cats
    if present != cats:
        raise RoomRejected(f"categories missing: {sorted(cats - present)}")
    # checks on the frozen room; clutter the checks blame is left out and the room checked again
    for round_ in range(REPAIR_ROUNDS + 1):
        report = _check(spec, catalog)
        if report.ok:
            return spec, report
        blamed = blamed_clutter(spec, report, {b.id for b in plan.bodies if b.clutter})
        if blamed is None or round_ == REPAIR_ROUNDS:
            break
        log.debug("%s attempt %d: leaving out %s", name, attempt, sorted(blamed))
        drop(plan, blamed)
        dressing.drop_empty(plan)
        spec = _spec(name, seed, attempt, plan, polygon, height, look, door, poses)
    raise RoomRejected("; ".join(report.failures[:3]))


def _check(spec: RoomSpec, catalog: Catalog) -> CheckReport:
    client = connect()
    try:
        return check_room(load_room(spec, client, catalog))
    finally:
        p.disconnect(client)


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
