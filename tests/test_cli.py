import subprocess
import sys

import pytest

from acrg_bullet.cli import build_parser, main

COMMANDS = ["build-assets", "show-assets", "build-scenes", "show-scene", "show-episode", "doctor", "demo-sim", "verify"]


def test_help_lists_every_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for c in COMMANDS:
        assert c in out


@pytest.mark.parametrize("command", COMMANDS)
def test_each_command_has_help(command, capsys):
    with pytest.raises(SystemExit) as e:
        main([command, "--help"])
    assert e.value.code == 0
    assert "usage: acrg-bench " + command in capsys.readouterr().out


def test_show_scene_draws_a_png(tmp_path):
    out = tmp_path / "k.png"
    assert main(["show-scene", "Kitchen_07", "--out", str(out), "--views", "2", "--size", "96"]) == 0
    assert out.stat().st_size > 10_000


def test_bad_room_is_a_clear_error(tmp_path, capsys):
    assert main(["show-scene", "Kitchen_77", "--out", str(tmp_path / "x.png")]) == 2
    assert "unknown room 'Kitchen_77'" in capsys.readouterr().err
    assert main(["build-scenes", "--specs-only", "--rooms", "Attic_01", "--scenes-dir", str(tmp_path)]) == 2


def test_console_script_runs():
    r = subprocess.run([sys.executable, "-m", "acrg_bullet.cli", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "build-scenes" in r.stdout
    assert build_parser().prog == "acrg-bench"


def test_build_scenes_builds_a_cache(tmp_path, capsys):
    rc = main(["build-scenes", "--preset", "tiny", "--rooms", "Bathroom_01", "--data-dir", str(tmp_path),
               "--renderer", "tiny"])
    out = capsys.readouterr().out
    assert rc == 0 and "cache Bathroom_01: 992 states" in out
    assert (tmp_path / "tiny" / "Bathroom_01.h5").exists()
    assert "episodes: not written" in out  # the other tiny rooms are missing
    assert main(["build-scenes", "--preset", "tiny", "--rooms", "Bathroom_01", "--data-dir", str(tmp_path)]) == 0
    assert "caches: 0 built" in capsys.readouterr().out  # up to date: nothing rebuilt


def test_show_episode_draws_a_png(tiny_data, tmp_path):
    out = tmp_path / "ep.png"
    assert main(["show-episode", "--preset", "tiny", "--split", "val", "--episode", "1", "--out", str(out),
                 "--data-dir", str(tiny_data)]) == 0
    assert out.stat().st_size > 10_000


def test_scenes_dir_reaches_every_command_that_reads_specs(tiny_data, scenes_copy, tmp_path, capsys):
    (scenes_copy / "Bathroom_21.json").unlink()  # the tiny preset's val room
    out = str(tmp_path / "x.png")
    runs = {
        "show-episode": ["show-episode", "--preset", "tiny", "--split", "val", "--out", out,
                         "--data-dir", str(tiny_data)],
        "doctor": ["doctor", "--room", "Bathroom_21", "--sizes", "32", "--frames", "1"],
        "show-scene": ["show-scene", "Bathroom_21", "--out", out],
    }
    for command, argv in runs.items():
        assert main(argv + ["--scenes-dir", str(scenes_copy)]) == 2, command
        err = capsys.readouterr().err
        assert f"acrg-bench {command}: error: " in err and "Bathroom_21.json: no such scene spec" in err, err


def test_preset_default_and_choices_are_the_registry(capsys):
    import inspect

    from acrg_bullet.data.presets import DEFAULT_PRESET, PRESETS
    from acrg_bullet.task.env import ObjectNavEnv

    assert inspect.signature(ObjectNavEnv).parameters["preset"].default == DEFAULT_PRESET == "mini"
    for command in ("build-scenes", "show-episode", "demo-sim"):
        assert build_parser().parse_args([command, "--out", "x"] if command != "build-scenes" else [command]).preset \
            == DEFAULT_PRESET
        with pytest.raises(SystemExit):
            main([command, "--help"])
        assert "{" + ",".join(PRESETS) + "}" in capsys.readouterr().out
