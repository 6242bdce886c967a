"""Frustum culling (acrg_bullet.sim.culling): the same frames as without it, from fewer bodies."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.culling import FrustumCuller, outside
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import Frame, Renderer, projection_matrix, view_matrix
from acrg_bullet.sim.world import connect, load_room

ROOMS = ("Kitchen_22", "LivingRoom_21", "Bedroom_28", "Bathroom_22")  # one per type, not the digest test's
SIZE = 96


def same(a: Frame, b: Frame) -> bool:
    return all(np.array_equal(getattr(a, k), getattr(b, k)) for k in ("rgb", "depth", "seg"))


def box(client: int, centre, half, mass: float = 0.0) -> int:
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[0.6, 0.3, 0.2, 1], physicsClientId=client)
    return p.createMultiBody(mass, col, vis, centre, physicsClientId=client)


@pytest.mark.parametrize("name", ROOMS)
def test_culled_frames_equal_unculled_ones_in_every_room_type(name):
    client = connect()
    try:
        culled, plain = Renderer(client, "tiny"), Renderer(client, "tiny", cull=False)
        room = load_room(load_spec(name), client)
        cells = walkable_cells(room, walk_on_ids(room))
        states = [(*cell_xy(cells[(k * 104729) % len(cells)]), 45 * (k % 8), 30 * ((k // 3) % 2)) for k in range(24)]
        hidden = []
        for s in states:
            a = culled.render(view_matrix(*s), SIZE)
            hidden.append(culled.culler.last_culled)
            assert same(a, plain.render(view_matrix(*s), SIZE)), f"{name} state {s}: culling changed the frame"
        assert np.mean(hidden) > 0.3 * len(room.uids)  # it does skip bodies: about half of them
    finally:
        p.disconnect(client)


def test_bodies_get_their_own_colours_back_between_frames():
    client = connect()
    try:
        culled, plain = Renderer(client, "tiny"), Renderer(client, "tiny", cull=False)
        room = load_room(load_spec("Bathroom_01"), client)
        cells = walkable_cells(room, walk_on_ids(room))
        views = [view_matrix(*cell_xy(cells[0]), rot, 0) for rot in (0, 90, 180, 270)]
        before = [plain.render(v, 64) for v in views]
        for v in views:  # each hides other bodies
            culled.render(v, 64)
        assert all(same(a, plain.render(v, 64)) for a, v in zip(before, views))
    finally:
        p.disconnect(client)


def test_moved_and_added_bodies_are_culled_where_they_are_now():
    client = connect()
    try:
        culled, plain = Renderer(client, "tiny"), Renderer(client, "tiny", cull=False)
        box(client, [0, 3, 1], [3, 0.05, 2])  # a wall ahead, along +y
        mover = box(client, [0, -2, 1], [0.2, 0.2, 0.2])  # behind the camera
        view = view_matrix(0, 0, 0, 0)
        culled.render(view, 64)
        assert culled.culler.last_culled == 1
        p.resetBasePositionAndOrientation(mover, [0, 1.5, 1.5], [0, 0, 0, 1], physicsClientId=client)
        late = box(client, [0.4, 1.5, 1.5], [0.1, 0.1, 0.1])  # loaded after the first frame
        frame = culled.render(view, 64)
        assert culled.culler.last_culled == 0 and {mover, late} <= set(np.unique(frame.seg))
        assert same(frame, plain.render(view, 64))
        p.resetBasePositionAndOrientation(late, [0.4, -1.5, 1.5], [0, 0, 0, 1], physicsClientId=client)
        assert same(culled.render(view, 64), plain.render(view, 64)) and culled.culler.last_culled == 1
    finally:
        p.disconnect(client)


def test_bodies_with_joints_are_always_drawn():
    client = connect()
    try:
        culler = FrustumCuller(client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.1] * 3, physicsClientId=client)
        two_links = p.createMultiBody(0, -1, vis, [0, -3, 1], linkMasses=[0], linkCollisionShapeIndices=[-1],
                                      linkVisualShapeIndices=[vis], linkPositions=[[0, 0, 0.5]],
                                      linkOrientations=[[0, 0, 0, 1]], linkInertialFramePositions=[[0, 0, 0]],
                                      linkInertialFrameOrientations=[[0, 0, 0, 1]], linkParentIndices=[0],
                                      linkJointTypes=[p.JOINT_FIXED], linkJointAxis=[[0, 0, 1]],
                                      physicsClientId=client)
        single = box(client, [0, -3, 1], [0.1, 0.1, 0.1])
        assert [b.uid for b in culler.culled(view_matrix(0, 0, 0, 0), projection_matrix())] == [single]
        assert two_links not in [b.uid for b in culler.culled(view_matrix(0, 0, 0, 0), projection_matrix())]
    finally:
        p.disconnect(client)


def test_a_box_is_outside_only_when_all_corners_are_beyond_one_plane():
    m = np.asarray(projection_matrix(), dtype=np.float64).reshape(4, 4).T @ \
        np.asarray(view_matrix(0, 0, 0, 0), dtype=np.float64).reshape(4, 4).T  # camera at 1.5 m looking +y

    def corners(lo, hi):
        return np.array([[x, y, z, 1] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])

    boxes = np.stack([corners([-0.1, 2, 1], [0.1, 2.2, 1.2]),  # ahead
                      corners([-0.1, -2.2, 1], [0.1, -2, 1.2]),  # behind
                      corners([-0.1, -0.5, 1], [0.1, 0.5, 1.2]),  # around the eye plane
                      corners([5, 0.5, 1], [6, 1, 1.2]),  # far right of a 100 degree view
                      corners([-1.6, 1.0, 1], [-1.0, 1.5, 1.2])])  # left edge, partly inside
    assert outside(boxes, m).tolist() == [False, True, False, True, False]


def test_a_second_culling_renderer_on_a_recoloured_client_culls_nothing():
    """PyBullet misreports a link's colours once they were set one by one: a second culler must not read them."""
    client = connect()
    try:
        first, plain = Renderer(client, "tiny"), Renderer(client, "tiny", cull=False)
        room = load_room(load_spec("Bathroom_01"), client)
        cells = walkable_cells(room, walk_on_ids(room))
        views = [view_matrix(*cell_xy(cells[0]), rot, 0) for rot in (0, 90, 180, 270)]
        for v in views:
            first.render(v, 64)
        second = Renderer(client, "tiny")
        for v in views:
            assert same(second.render(v, 64), plain.render(v, 64)) and second.culler.last_culled == 0
        assert first.render(views[0], 64) and first.culler.last_culled > 0  # the first one goes on culling
    finally:
        p.disconnect(client)
    fresh = connect()  # the id comes back as a new connection: culling is allowed again
    try:
        assert fresh != client or Renderer(fresh, "tiny").culler.enabled
    finally:
        p.disconnect(fresh)
