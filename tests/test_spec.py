"""The scene spec data model: round trip, validation, and refusing hand edits."""

from __future__ import annotations

import json
import shutil

import pytest

from acrg_bullet.roomspec.spec import SpecError, dumps, from_dict
from acrg_bullet.roomspec.store import MANIFEST, load_spec, scenes_dir


@pytest.fixture()
def scene_copy(tmp_path):
    """A private copy of two committed specs and the manifest, to corrupt."""
    for name in ("Kitchen_07.json", "Bathroom_22.json", MANIFEST):
        shutil.copy(scenes_dir() / name, tmp_path / name)
    return tmp_path


def _edit(path, fn):
    d = json.loads(path.read_text())
    fn(d)
    path.write_text(json.dumps(d, indent=1, sort_keys=True) + "\n")


def test_round_trip_is_byte_stable(room_set):
    for spec in room_set[::7]:
        text = (scenes_dir() / f"{spec.name}.json").read_text()
        assert dumps(from_dict(json.loads(text))) == text


def test_hand_edit_is_refused_naming_file_and_field(scene_copy):
    path = scene_copy / "Kitchen_07.json"
    _edit(path, lambda d: d["bodies"][3]["pose"]["xyz"].__setitem__(0, d["bodies"][3]["pose"]["xyz"][0] + 0.1))
    body_id = json.loads(path.read_text())["bodies"][3]["id"]
    with pytest.raises(SpecError, match=rf"Kitchen_07.json: field 'bodies\[{body_id}\]'"):
        load_spec("Kitchen_07", scene_copy)


def test_edited_material_is_named(scene_copy):
    _edit(scene_copy / "Bathroom_22.json", lambda d: d["materials"].__setitem__("wall", "paint_grey"))
    with pytest.raises(SpecError, match="field 'materials'"):
        load_spec("Bathroom_22", scene_copy)


@pytest.mark.parametrize(
    ("edit", "field", "msg"),
    [
        (lambda d: d["bodies"][0].__setitem__("asset", "Toster_1"), "bodies[0].asset", "unknown asset"),
        (lambda d: d["bodies"][0].__setitem__("kind", "Spaceship"), "bodies[0].kind", "but asset"),
        (lambda d: d.__setitem__("split", "train"), "split", "expected 'test'"),
        (lambda d: d["bodies"][1]["pose"].__setitem__("quat", [0, 0, 0, 2]), "bodies[1].pose.quat", "unit quaternion"),
        (lambda d: d["bodies"][2]["pose"].__setitem__("xyz", [1, "a", 0]), "bodies[2].pose.xyz[1]", "finite number"),
        (lambda d: d.__setitem__("polygon", [[0, 0], [3, 1], [3, 3], [0, 3]]), "polygon[0]", "axis-aligned"),
        (lambda d: d["materials"].__setitem__("floor", "lava"), "materials.floor", "unknown material"),
        (lambda d: d["materials"].pop("ceiling"), "materials.ceiling", "missing"),
        (lambda d: d["materials"].__setitem__("roof", "oak"), "materials.roof", "unknown surface"),
        (lambda d: d.__setitem__("lighting", {"gain": [1.0, 0.9]}), "lighting.gain", "list of 3 numbers"),
        (lambda d: d.__setitem__("lighting", {"gain": [1.0, "warm", 0.9]}), "lighting.gain[1]", "finite number"),
        (lambda d: d.__setitem__("lighting", {"gain": [1.0, 0.95, 4.0]}), "lighting.gain[2]", "sane range"),
        (lambda d: d.__setitem__("lighting", {"gain": [1, 1, 1], "lux": 300}), "lighting.lux", "unknown field"),
        (lambda d: d.__setitem__("lighting", [1.0, 1.0, 1.0]), "lighting", "expected dict"),
        (lambda d: d.pop("door"), "door", "missing"),
    ],
)
def test_bad_fields_are_named(scene_copy, edit, field, msg):
    path = scene_copy / "Bathroom_22.json"
    _edit(path, edit)
    with pytest.raises(SpecError) as err:
        load_spec(path, verify_manifest=False)
    assert f"field '{field}'" in str(err.value) and msg in str(err.value) and "Bathroom_22.json" in str(err.value)


def test_lighting_is_recorded_and_round_trips():
    from dataclasses import replace

    from acrg_bullet.roomspec.spec import Lighting

    spec = replace(load_spec("Bathroom_22"), lighting=Lighting((1.05123, 1.0, 0.9)))
    d = json.loads(dumps(spec))
    assert d["lighting"] == {"gain": [1.0512, 1.0, 0.9]}
    back = from_dict(d)
    assert back.lighting == Lighting((1.0512, 1.0, 0.9)) and dumps(back) == dumps(spec)
    # a spec without light (written before rooms had their own) reads as neutral and writes no field
    old = replace(spec, lighting=None)
    assert "lighting" not in json.loads(dumps(old)) and old.light_gain == (1.0, 1.0, 1.0)


def test_corrupted_json_names_the_file(scene_copy):
    path = scene_copy / "Kitchen_07.json"
    path.write_text(path.read_text()[:500])
    with pytest.raises(SpecError, match="Kitchen_07.json: not valid JSON"):
        load_spec("Kitchen_07", scene_copy)


def test_unknown_room_name():
    with pytest.raises(SpecError, match="unknown room 'Kitchen_99'"):
        load_spec("Kitchen_99")
