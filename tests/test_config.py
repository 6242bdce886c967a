import pytest

from acrg_bullet import config


def test_splits_follow_spec():
    assert [config.split_of(i) for i in (1, 20, 21, 22, 29, 30)] == ["train", "train", "val", "test", "val", "test"]
    counts = {s: sum(config.split_of(i) == s for i in range(1, 31)) for s in config.SPLITS}
    assert counts == {"train": 20, "val": 5, "test": 5}


def test_room_names_round_trip():
    names = config.all_room_names()
    assert len(names) == 120 and names[0] == "Kitchen_01" and names[-1] == "Bathroom_30"
    assert all(config.room_name(*config.parse_room_name(n)) == n for n in names)


@pytest.mark.parametrize("bad", ["Kitchen_31", "Kitchen_00", "Garage_01", "Kitchen07", ""])
def test_bad_room_name_names_the_value(bad):
    with pytest.raises(ValueError, match="unknown room"):
        config.parse_room_name(bad)


def test_targets_per_room_type_are_known_categories():
    assert len(config.TARGET_CATEGORIES) == 22
    for room_type, cats in config.TARGETS_BY_ROOM_TYPE.items():
        assert set(cats) <= set(config.TARGET_CATEGORIES), room_type
        assert len(cats) >= config.MIN_TARGET_CATEGORIES_PER_ROOM
