import json
from collections import Counter
from dataclasses import replace

import numpy as np
import pytest

from acrg_bullet.data.episodes import (
    EPISODES_VERSION,
    EpisodeFileError,
    RoomTable,
    TrainingSampler,
    check_episodes,
    load_episode_file,
    load_episodes,
    make_episodes,
    save_episodes,
)
from acrg_bullet.sim.graph import build_state_graph
from acrg_bullet.sim.paths import distances, path_table
from acrg_bullet.sim.states import parse_key


def room_table(name, seed, categories=("Sink", "GarbageCan", "CellPhone", "LightSwitch"), instances=None):
    rng = np.random.default_rng(seed)
    cells = [(i, j) for i in range(6) for j in range(5)]
    g = build_state_graph(cells, lambda a, b: rng.random() > 0.1)
    goals = {c: rng.random(g.n_states) < 0.05 for c in categories}
    return RoomTable.from_paths(name, g, path_table(g, goals), instances)


@pytest.fixture(scope="module")
def rooms():
    return [room_table("Bathroom_21", 1), room_table("Bathroom_23", 2, ("Sink", "Toaster", "Bowl"))]


def check_episode(e, rooms):
    t = next(r for r in rooms if r.room == e.room)
    k = t.graph.index(e.start)
    assert e.l_opt == int(t.distances[e.target][k]) + 1 >= 2


def test_make_episodes(rooms):
    eps = make_episodes(rooms, 20, seed=7, split="test")
    assert len(eps) == 40 and len({e.episode_id for e in eps}) == 40
    assert eps == make_episodes(rooms, 20, seed=7, split="test")  # deterministic
    assert eps != make_episodes(rooms, 20, seed=8, split="test")
    for e in eps:
        check_episode(e, rooms)
    for t in rooms:
        mine = [e for e in eps if e.room == t.room]
        assert Counter(parse_key(e.start).horizon for e in mine) == {0: 10, 30: 10}
        counts = Counter(e.target for e in mine)
        assert set(counts) == set(t.categories()) and max(counts.values()) - min(counts.values()) <= 1
        assert len({(e.target, e.start) for e in mine}) == len(mine)  # no repeats while fresh ones remain
    # a room's episodes do not depend on the other rooms in the list
    assert make_episodes(rooms[1:], 20, seed=7, split="test") == eps[20:]
    val = make_episodes(rooms, 6, seed=7, split="val")
    assert {parse_key(e.start).horizon for e in val} == {0, 30}
    train = make_episodes(rooms, 6, seed=7, split="train")
    assert {parse_key(e.start).horizon for e in train} == {0}


def test_make_episodes_edge_cases(rooms):
    with pytest.raises(ValueError, match="split 'dev'"):
        make_episodes(rooms, 2, 0, "dev")
    with pytest.raises(ValueError, match="n_per_room 0"):
        make_episodes(rooms, 0, 0, "val")
    g = rooms[0].graph
    everywhere = RoomTable("Bathroom_25", g, {"Sink": distances(g, np.ones(g.n_states, bool))})
    eps = make_episodes([everywhere], 3, 0, "val")  # no start with L_opt >= 2: falls back to 1
    assert [e.l_opt for e in eps] == [1, 1, 1]
    nowhere = RoomTable("Bathroom_27", g, {"Sink": distances(g, np.zeros(g.n_states, bool))})
    with pytest.raises(ValueError, match="no reachable target"):
        make_episodes([nowhere], 3, 0, "val")
    with pytest.raises(ValueError, match="L_opt >= 2"):
        TrainingSampler([everywhere], seed=0)


def test_training_sampler(rooms):
    heavy = room_table("Kitchen_01", 3, ("Bowl", "Pan"), instances={"Bowl": 3, "Pan": 1})
    tables = rooms + [heavy]
    a, b = TrainingSampler(tables, seed=5), TrainingSampler(tables, seed=5)
    eps = [a.sample() for _ in range(3000)]
    assert eps[:50] == [b.sample() for _ in range(50)]
    for e in eps[::10]:
        check_episode(e, tables)
    assert {parse_key(e.start).horizon for e in eps} == {0}
    assert set(Counter(e.room for e in eps)) == {t.room for t in tables}
    rot = Counter(parse_key(e.start).rotation for e in eps)
    assert len(rot) == 8 and min(rot.values()) > 0.7 * len(eps) / 8
    k = Counter(e.target for e in eps if e.room == "Kitchen_01")
    assert 2.3 < k["Bowl"] / k["Pan"] < 3.9


def test_save_load_round_trip(tmp_path, rooms):
    eps = make_episodes(rooms, 5, seed=1, split="val")
    path = tmp_path / "val.json"
    save_episodes(path, eps, "val", seed=1)
    assert load_episodes(path, split="val") == eps
    assert [f.name for f in tmp_path.iterdir()] == ["val.json"]  # no temp file left behind
    assert json.loads(path.read_text())["version"] == EPISODES_VERSION


def test_the_provenance_header_is_optional(tmp_path, rooms):
    eps = make_episodes(rooms, 3, seed=1, split="test")
    plain, frozen = tmp_path / "plain.json", tmp_path / "frozen.json"
    save_episodes(plain, eps, "test", seed=1)
    assert "made_from" not in json.loads(plain.read_text())  # a generated file is as before
    f = load_episode_file(plain, "test")
    assert f.episodes == eps and f.made_from is None and f.seed == 1 and f.text == plain.read_text()
    header = {"preset": "tiny", "rooms": {"Bathroom_21": {"spec_hash": "ab" * 32}}}
    save_episodes(frozen, eps, "test", seed=1, made_from=header)
    data = json.loads(frozen.read_text())
    assert data["version"] == EPISODES_VERSION == 1 and data["made_from"] == header
    assert load_episode_file(frozen).made_from == header and load_episodes(frozen) == eps
    # a version-1 file written before the header existed (no made_from, seed null) still loads
    old = {"format": "acrg-episodes", "version": 1, "split": "test", "seed": None, "count": len(eps),
           "episodes": data["episodes"]}
    (tmp_path / "old.json").write_text(json.dumps(old))
    assert load_episodes(tmp_path / "old.json", "test") == eps
    _write(frozen, made_from=[1])
    with pytest.raises(EpisodeFileError, match="field 'made_from'"):
        load_episodes(frozen)


def test_check_episodes_names_each_mismatch(rooms):
    eps = make_episodes(rooms, 4, seed=3, split="val")
    tables = {t.room: t for t in rooms}
    assert check_episodes(eps, tables) == ([], set())
    bad = [replace(eps[0], l_opt=eps[0].l_opt + 2), replace(eps[1], start="9.00|9.00|0|0"),
           replace(eps[2], target="Toaster" if eps[2].room == "Bathroom_21" else "Pan"), eps[3],
           replace(eps[4], room="Bathroom_25")]
    found, unchecked = check_episodes(bad, tables)
    assert [(m.episode_id, m.problem) for m in found] == [(eps[0].episode_id, "l_opt"), (eps[1].episode_id, "start"),
                                                          (eps[2].episode_id, "target")]
    assert (found[0].stored_l_opt, found[0].recomputed_l_opt) == (eps[0].l_opt + 2, eps[0].l_opt)
    assert found[0].message() == f"{eps[0].episode_id}: stored L_opt {eps[0].l_opt + 2}, the cache's path tables " \
                                 f"give {eps[0].l_opt}"
    assert "is not a state of" in found[1].message() and unchecked == {"Bathroom_25"}


def _write(path, **change):
    data = json.loads(path.read_text())
    data.update(change)
    path.write_text(json.dumps(data))


def test_bad_files(tmp_path, rooms):
    eps = make_episodes(rooms, 2, seed=1, split="test")
    good = tmp_path / "good.json"
    save_episodes(good, eps, "test")
    with pytest.raises(EpisodeFileError, match="no such episode file"):
        load_episodes(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(EpisodeFileError, match="not valid JSON"):
        load_episodes(bad)
    with pytest.raises(EpisodeFileError, match="split"):
        load_episodes(good, split="val")
    cases = [
        ({"version": 99}, "field 'version' = 99"),
        ({"format": "other"}, "field 'format'"),
        ({"count": 7}, "field 'episodes'"),
    ]
    e0 = json.loads(good.read_text())["episodes"][0]
    for field, value, msg in [("l_opt", "3", "field 'l_opt'"), ("start", "1.1|0|0|0", "off the 0.25 m grid"),
                              ("target", "Sofa", "target 'Sofa'"), ("room", "Attic_01", "unknown room"),
                              ("l_opt", 0, "l_opt 0")]:
        cases.append(({"episodes": [{**e0, field: value}], "count": 1}, msg))
    cases.append(({"episodes": [e0, e0], "count": 2}, "appears twice"))
    cases.append(({"episodes": [{"room": "Bathroom_21"}], "count": 1}, r"episodes\[0\]: expected an object"))
    for change, msg in cases:
        path = tmp_path / "case.json"
        path.write_text(good.read_text())
        _write(path, **change)
        with pytest.raises(EpisodeFileError, match=msg):
            load_episodes(path)


def test_mini_wide_is_mini_with_more_train_rooms():
    """Same val/test rooms, frame size and episodes per room, so its val/test episodes are mini's (per-room seeds)."""
    from acrg_bullet.data.presets import get_preset

    mini, wide = get_preset("mini"), get_preset("mini-wide")
    for split in ("val", "test"):
        assert wide.split_rooms(split) == mini.split_rooms(split)
    assert set(mini.split_rooms("train")) < set(wide.split_rooms("train")) and len(wide.split_rooms("train")) == 40
    assert (wide.size, wide.episodes_per_room) == (mini.size, mini.episodes_per_room)


def test_demo_is_a_subset_of_mini_with_its_val_and_test_rooms():
    """The preset of `make demo`: mini's val/test rooms, one of its train rooms per type, mini's size and episodes."""
    from acrg_bullet.config import ROOM_TYPES
    from acrg_bullet.data.presets import get_preset

    mini, demo = get_preset("mini"), get_preset("demo")
    assert set(demo.rooms) < set(mini.rooms)
    for split in ("val", "test"):
        assert demo.split_rooms(split) == mini.split_rooms(split)
    assert demo.split_rooms("train") == [f"{t}_02" for t in ROOM_TYPES]
    assert (demo.size, demo.episodes_per_room) == (mini.size, mini.episodes_per_room)
