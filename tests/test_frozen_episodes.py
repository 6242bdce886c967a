"""Frozen val/test episodes: freezing, the check against a user's caches, the report, the env's refusal."""

from __future__ import annotations

import inspect
import json
import shutil
from collections import Counter

import pytest

from acrg_bullet.cli import main
from acrg_bullet.data.dataset import EPISODE_SEED, build_dataset
from acrg_bullet.data.episodes import (
    ALLOW_FLAG,
    CHECK_REPORT,
    EPISODES_ENV,
    EpisodeMismatchError,
    episodes_dir,
    freeze_folder,
    frozen_paths,
    load_episode_file,
)
from acrg_bullet.data.presets import get_preset
from acrg_bullet.roomspec.folders import PACKAGED
from acrg_bullet.roomspec.store import read_manifest, scenes_dir
from acrg_bullet.task.env import ObjectNavEnv

TINY = get_preset("tiny")


@pytest.fixture()
def data(tiny_data, tmp_path):
    """A private copy of the tiny dataset (``<tmp>/data/tiny/...``), without the feature stores that other tests
    add to the shared one (236 MB, unused here)."""
    shutil.copytree(tiny_data / "tiny", tmp_path / "data" / "tiny", ignore=shutil.ignore_patterns("features"))
    return tmp_path / "data"


@pytest.fixture()
def frozen(data, tmp_path, capsys):
    """Tiny's episodes frozen into ``<tmp>/episodes/tiny/`` with ``build-scenes --freeze-episodes``; the data dir."""
    eps = tmp_path / "episodes"
    argv = ["build-scenes", "--preset", "tiny", "--data-dir", str(data), "--renderer", "tiny", "--episodes-dir",
            str(eps), "--freeze-episodes"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert f"froze {{'val': 6, 'test': 6}} into {eps / 'tiny'}" in out and "(the frozen set, checked)" in out
    return data, eps


def _rebuild(data, eps, capsys) -> str:
    assert main(["build-scenes", "--preset", "tiny", "--data-dir", str(data), "--episodes-dir", str(eps)]) == 0
    return capsys.readouterr().out


def _edit(path, change) -> None:
    d = json.loads(path.read_text())
    change(d)
    path.write_text(json.dumps(d, indent=1) + "\n")


def test_freezing_records_what_the_files_were_made_from(frozen):
    data, eps = frozen
    manifest = read_manifest(scenes_dir())
    for split in ("val", "test"):
        f = load_episode_file(eps / "tiny" / f"episodes_{split}.json", split)
        m = f.made_from
        rooms = TINY.split_rooms(split)
        assert len(f.episodes) == 6 * len(rooms) and f.seed == EPISODE_SEED == m["seed"]
        assert set(m["rooms"]) == set(rooms)
        for r in rooms:
            assert m["rooms"][r]["spec_hash"] == manifest["rooms"][r]["hash"]  # the manifest's content hash
            assert m["rooms"][r]["renderer"] == "tiny" and len(m["rooms"][r]["cache_stamp"]) == 64
        assert m["renderer"] == "tiny" and m["episodes_per_room"] == 6 and m["preset"] == "tiny"
        assert m["cache_settings"]["size"] == 48 and {"min_pixels", "visibility_distance"} <= set(m["cache_settings"])
        assert m["generator_version"] == manifest["generator_version"]
        assert m["library_version"] == manifest["library_version"] and len(m["library_hash"]) == 64
        assert {"sampler_version", "acrg_bench_version", "commit"} <= set(m)
        # the data dir holds the frozen file byte for byte, and an ok report beside it
        assert (data / "tiny" / f"episodes_{split}.json").read_bytes() == f.path.read_bytes()
    report = json.loads((data / "tiny" / CHECK_REPORT).read_text())
    assert report["ok"] and report["mismatching"] == 0
    env = ObjectNavEnv("tiny", "val", data_dir=data)
    assert env.episode_check["status"] == "ok" and not env.episode_check[ALLOW_FLAG]
    env.close()
    assert inspect.signature(ObjectNavEnv).parameters[ALLOW_FLAG].default is False
    env = ObjectNavEnv("tiny", "train", data_dir=data)
    assert env.episode_check is None  # training is not evaluation
    env.close()


def test_a_build_copies_the_frozen_files_instead_of_generating(frozen, capsys):
    data, eps = frozen
    path = eps / "tiny" / "episodes_val.json"
    _edit(path, lambda d: d["episodes"][0].update(episode_id="frozen_0"))  # generation would not give this id
    (data / "tiny" / "episodes_val.json").unlink()
    out = _rebuild(data, eps, capsys)
    assert "episodes val: ok: 6 frozen episodes" in out and "(the frozen set, checked)" in out
    assert (data / "tiny" / "episodes_val.json").read_bytes() == path.read_bytes()
    env = ObjectNavEnv("tiny", "val", data_dir=data)
    assert env.episodes[0].episode_id == "frozen_0" and env.episode_check["status"] == "ok"
    env.close()


def test_a_mismatch_is_reported_per_episode_and_refused_without_the_flag(frozen, capsys):
    data, eps = frozen
    path = eps / "tiny" / "episodes_val.json"
    original = load_episode_file(path, "val").episodes

    def tamper(d):
        d["episodes"][0]["l_opt"] += 1
        d["episodes"][1]["start"] = "99.00|99.00|0|0"  # on the grid, but no state of the room

    _edit(path, tamper)
    out = _rebuild(data, eps, capsys)
    e0, e1 = original[0], original[1]
    assert "episodes val: MISMATCH: 6 frozen episodes" in out and "2 mismatching your caches" in out
    assert (f"MISMATCH {e0.room} {e0.episode_id}: stored L_opt {e0.l_opt + 1}, the cache's path tables give "
            f"{e0.l_opt}") in out
    assert f"MISMATCH {e1.room} {e1.episode_id}: start 99.00|99.00|0|0 is not a state of {e1.room}'s graph" in out
    assert "episodes test: ok" in out and f"{ALLOW_FLAG}=True" in out
    report = json.loads((data / "tiny" / CHECK_REPORT).read_text())
    assert not report["ok"] and report["mismatching"] == 2 and report["splits"]["test"]["mismatching"] == 0
    m0, m1 = report["splits"]["val"]["mismatches"]
    assert (m0["room"], m0["episode_id"], m0["stored_l_opt"], m0["recomputed_l_opt"], m0["problem"]) == \
        (e0.room, e0.episode_id, e0.l_opt + 1, e0.l_opt, "l_opt")
    assert (m1["episode_id"], m1["start"], m1["recomputed_l_opt"], m1["problem"]) == \
        (e1.episode_id, "99.00|99.00|0|0", None, "start")
    # the data dir still gets the frozen (benchmark) episodes; evaluating on them needs the flag
    assert (data / "tiny" / "episodes_val.json").read_bytes() == path.read_bytes()
    with pytest.raises(EpisodeMismatchError) as err:
        ObjectNavEnv("tiny", "val", data_dir=data)
    msg = str(err.value)
    assert str(data / "tiny" / CHECK_REPORT) in msg and "2 of the 6 frozen val episodes mismatch" in msg
    assert f"{ALLOW_FLAG}=True" in msg and isinstance(err.value, ValueError)
    env = ObjectNavEnv("tiny", "val", data_dir=data, allow_episode_mismatch=True)
    check = env.episode_check
    assert check["status"] == "mismatch" and check["mismatching"] == 2 and check[ALLOW_FLAG] and check["overridden"]
    env.reset(options={"episode": 0})
    env.close()
    env = ObjectNavEnv("tiny", "test", data_dir=data)  # the test split matches
    assert env.episode_check["status"] == "ok"
    env.close()
    # verify names the episodes and says that a rebuild does not fix them
    assert main(["verify", "--preset", "tiny", "--data-dir", str(data), "--episodes-dir", str(eps)]) == 1
    line = next(ln for ln in capsys.readouterr().out.splitlines() if "episodes_val.json" in ln)
    assert line.startswith("BAD") and "stored L_opt" in line and "is not a state" in line and ALLOW_FLAG in line


def test_a_frozen_set_made_from_other_room_specs_is_named(frozen, capsys):
    data, eps = frozen
    room = TINY.split_rooms("val")[0]
    _edit(eps / "tiny" / "episodes_val.json", lambda d: d["made_from"]["rooms"][room].update(spec_hash="0" * 64))
    out = _rebuild(data, eps, capsys)
    assert (f"PROBLEM frozen set: made from other room specs than your scenes': {room} (frozen from spec "
            f"000000000000, your scenes' spec is") in out
    report = json.loads((data / "tiny" / CHECK_REPORT).read_text())
    other = report["splits"]["val"]["other_specs"]
    assert not report["ok"] and [o["room"] for o in other] == [room] and other[0]["frozen_spec_hash"] == "0" * 64
    with pytest.raises(EpisodeMismatchError, match="made from other room specs"):
        ObjectNavEnv("tiny", "val", data_dir=data)
    assert main(["verify", "--preset", "tiny", "--data-dir", str(data), "--episodes-dir", str(eps)]) == 1
    assert "was made from other room specs" in capsys.readouterr().out


def test_an_out_of_date_report_is_refused(frozen):
    data, _ = frozen
    path = data / "tiny" / "episodes_val.json"
    path.write_text(path.read_text() + "\n")  # not the file the report checked
    with pytest.raises(EpisodeMismatchError, match="out of date"):
        ObjectNavEnv("tiny", "val", data_dir=data)
    env = ObjectNavEnv("tiny", "val", data_dir=data, allow_episode_mismatch=True)
    assert env.episode_check["status"] == "stale" and env.episode_check["overridden"]
    env.close()


def test_without_a_frozen_set_episodes_are_generated(data, tmp_path, monkeypatch):
    assert frozen_paths("tiny") is None  # the repository freezes no tiny set
    (data / "tiny" / CHECK_REPORT).write_text("{}")  # a report of an earlier frozen set
    build_dataset(TINY, override=data, renderer="tiny", progress=False)
    assert not (data / "tiny" / CHECK_REPORT).exists()
    assert load_episode_file(data / "tiny" / "episodes_val.json", "val").made_from is None
    env = ObjectNavEnv("tiny", "val", data_dir=data)
    assert env.episode_check["status"] == "generated" and env.episode_check["report"] is None
    env.close()
    # a preset with a frozen set but a data dir that was never checked against it: allowed, recorded
    (tmp_path / "eps" / "tiny").mkdir(parents=True)
    shutil.copy(data / "tiny" / "episodes_val.json", tmp_path / "eps" / "tiny")
    monkeypatch.setenv(EPISODES_ENV, str(tmp_path / "eps"))
    assert episodes_dir() == tmp_path / "eps" and frozen_paths("tiny")
    env = ObjectNavEnv("tiny", "val", data_dir=data)
    assert env.episode_check["status"] == "unchecked"
    env.close()
    with pytest.raises(ValueError, match="installed package"):
        freeze_folder("tiny", PACKAGED / "episodes")


@pytest.mark.parametrize("name,per_room", [("mini", 100), ("paper", 50)])
def test_the_committed_sets_match_the_room_set(name, per_room):
    """The frozen episodes: mini 100 per room, paper 50 (250 per room type and split), made from the committed
    specs (re-freeze after a spec change)."""
    preset = get_preset(name)
    manifest = read_manifest(scenes_dir())
    paths = frozen_paths(name)
    assert paths is not None
    for split, path in paths.items():
        f = load_episode_file(path, split)
        rooms = preset.split_rooms(split)
        assert Counter(e.room for e in f.episodes) == {r: preset.episodes_per_room for r in rooms}
        assert preset.episodes_per_room == f.made_from["episodes_per_room"] == per_room
        assert {r: f.made_from["rooms"][r]["spec_hash"] for r in rooms} == \
            {r: manifest["rooms"][r]["hash"] for r in rooms}
        assert f.made_from["cache_settings"]["size"] == preset.size and f.made_from["seed"] == EPISODE_SEED


def test_the_demo_preset_takes_minis_frozen_episodes():
    """The demo preset's val/test rooms are mini's, so its episodes are mini's frozen files, checked like them."""
    assert frozen_paths("demo") == frozen_paths("mini") is not None
    demo = get_preset("demo")
    for split, path in frozen_paths("demo").items():
        rooms = load_episode_file(path, split).made_from["rooms"]
        assert set(demo.split_rooms(split)) <= set(rooms)
    with pytest.raises(ValueError, match="frozen episodes of preset 'mini'"):
        freeze_folder("demo")
