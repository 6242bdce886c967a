import pybullet as p

from acrg_bullet.roomspec.spec import Door, RoomSpec
from acrg_bullet.sim.grid import candidate_cells, cell_xy, components, walkable_cells
from acrg_bullet.sim.world import connect, load_room


def _empty_room(w=3.0, d=2.0):
    return RoomSpec(name="Bathroom_01", room_type="Bathroom", index=1, split="train", seed=0,
                    polygon=((0.0, 0.0), (w, 0.0), (w, d), (0.0, d)), wall_height=2.5,
                    materials={"floor": "oak", "wall": "paint_white", "ceiling": "ceiling_white"},
                    door=Door(0, 1.0, 0.9, 2.0), bodies=(), generator_version=1)


def test_candidate_cells_keep_an_agent_radius_from_walls():
    cells = candidate_cells(_empty_room().polygon)
    # 3 x 2 m room: x in 0.25..2.75 (11 values), y in 0.25..1.75 (7 values)
    assert len(cells) == 11 * 7
    assert min(cell_xy(c) for c in cells) == (0.25, 0.25)


def test_walkable_cells_in_an_empty_room_are_the_candidates():
    spec = _empty_room()
    client = connect()
    try:
        assert walkable_cells(load_room(spec, client)) == candidate_cells(spec.polygon)
    finally:
        p.disconnect(client)


def test_components_are_four_connected_and_sorted():
    cells = [(0, 0), (1, 0), (1, 1), (3, 3), (5, 5), (5, 6), (6, 6), (7, 7)]
    comps = components(cells)
    assert comps == [[(0, 0), (1, 0), (1, 1)], [(5, 5), (5, 6), (6, 6)], [(3, 3)], [(7, 7)]]
