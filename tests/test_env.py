"""The Gymnasium environment on the tiny preset: contract, determinism, backends, oracle, errors."""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import acrg_bullet  # noqa: F401  (registers the env)
from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.metrics import spl

ENV_ID = "acrg_bullet/ObjectNav-v0"


@pytest.mark.parametrize("split", ["train", "val", "test"])
@pytest.mark.parametrize("observations", [("rgb", "depth", "detections"), ("detections",)])
def test_env_checker_passes_without_warnings(tiny_data, split, observations):
    env = gym.make(ENV_ID, preset="tiny", split=split, data_dir=tiny_data, observations=observations)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    env.close()


def _rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [(obs, info)]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append((obs, r, term, trunc, info))
        if term or trunc:
            obs, info = env.reset()
            out.append((obs, info))
    return out


def _same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def test_same_seed_same_trajectory(tiny_data):
    actions = np.random.default_rng(0).integers(0, 5, size=120).tolist()
    a = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    b = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    assert _same(_rollout(a, 7, actions), _rollout(b, 7, actions))
    c = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    assert not _same(_rollout(c, 8, actions), _rollout(a, 7, actions))


def test_live_and_offline_observations_are_identical(tiny_data):
    actions = np.random.default_rng(1).integers(0, 5, size=40).tolist()
    off = ObjectNavEnv("tiny", "val", backend="offline", data_dir=tiny_data)
    live = ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny")
    ro, rl = _rollout(off, 0, actions), _rollout(live, 0, actions)
    assert _same(ro, rl)
    live.close()


@pytest.mark.parametrize("split", ["val", "test"])
def test_oracle_reaches_success_and_spl_one(tiny_data, split):
    env = ObjectNavEnv("tiny", split, observations=("detections",), data_dir=tiny_data)
    for k in range(len(env.episodes)):
        obs, info = env.reset(options={"episode": k})
        steps, done = 0, False
        while not done:
            obs, r, term, trunc, info = env.step(env.optimal_action())
            steps += 1
            done = term or trunc
        assert info["success"] and term, info
        assert spl(1.0, info["l_opt"], steps) == 1.0, (info, steps)


def test_rewards_and_limits(tiny_data):
    env = ObjectNavEnv("tiny", "train", data_dir=tiny_data, max_steps=3)
    env.reset(seed=0)
    _, r, term, trunc, info = env.step(1)
    assert r == -0.01 and not term and not trunc and info["steps"] == 1
    env.step(1)
    _, _, term, trunc, _ = env.step(1)
    assert trunc and not term
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step(0)
    env.reset(seed=0)
    _, r, term, _, info = env.step(5)  # Done at the start: the target is not in view (L_opt >= 2)
    assert term and r == -0.01 and not info["success"]


def test_failed_moves_leave_the_state(tiny_data):
    env = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    env.reset(seed=3)
    _, _, _, _, info = env.step(3)  # LookUp at horizon 0 fails
    assert info["failed"] and info["state"].endswith("|0")
    for _ in range(40):  # walk into a wall
        state = info["state"]
        _, _, term, trunc, info = env.step(0)
        if info["failed"]:
            assert info["state"] == state
            break
    else:
        pytest.fail("never hit an obstacle in 40 MoveAheads")


def test_vector_env_batches_rooms(tiny_data):
    envs = gym.make_vec(ENV_ID, num_envs=3, vectorization_mode="sync", preset="tiny", split="train",
                        data_dir=tiny_data, observations=("detections",))
    obs, info = envs.reset(seed=0)
    assert obs["detections"].shape == (3, 32, 8)
    assert len({(r, s) for r, s in zip(info["room"], info["state"])}) > 1  # seeds seed+i differ
    for _ in range(60):
        obs, r, term, trunc, info = envs.step(envs.action_space.sample())
    assert r.shape == (3,)
    envs.close()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"split": "holdout"}, "split 'holdout'"),
        ({"rooms": ["Kitchen_01"]}, "not train rooms of preset 'tiny'"),
        ({"backend": "unity"}, "backend 'unity'"),
        ({"observations": ("lidar",)}, "observations \\['lidar'\\]"),
        ({"preset": "huge"}, "unknown preset 'huge'"),
    ],
)
def test_bad_arguments_name_the_value(tiny_data, kwargs, match):
    with pytest.raises(ValueError, match=match):
        ObjectNavEnv(**{"preset": "tiny", "split": "train", "data_dir": tiny_data, **kwargs})


def test_bad_action_names_the_value(tiny_data):
    env = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action 6"):
        env.step(6)


def test_missing_cache_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="no cache"):
        ObjectNavEnv("tiny", "train", data_dir=tmp_path)


def test_reset_options_fix_room_and_target(tiny_data):
    env = ObjectNavEnv("tiny", "train", data_dir=tiny_data)
    obs, info = env.reset(seed=0, options={"room": "Bedroom_02", "target": "DeskLamp"})
    assert info["room"] == "Bedroom_02" and info["target"] == "DeskLamp" and obs["target"] == 6
    with pytest.raises(ValueError, match="unknown target category 'Spoon'"):
        env.reset(options={"target": "Spoon"})
    with pytest.raises(ValueError, match="target 'Toaster' has no start in room Bathroom_01"):
        env.reset(options={"room": "Bathroom_01", "target": "Toaster"})
    with pytest.raises(ValueError, match="room 'Kitchen_01' is not one of"):
        env.reset(options={"room": "Kitchen_01"})


def test_live_env_refuses_a_cache_built_from_another_spec(tiny_data, scenes_copy, alter_spec):
    alter_spec(scenes_copy, "Bathroom_21")  # the tiny val room, regenerated after its cache was built
    with pytest.raises(ValueError, match=r"Bathroom_21.*build-scenes --preset tiny --rooms Bathroom_21 --force"):
        env = ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny",
                           scenes_dir=scenes_copy)
        env.reset(seed=0)


def test_live_env_refuses_a_cache_rendered_from_another_asset_library(tiny_data, assets_copy, tmp_path):
    import shutil

    lib = Path(shutil.copytree(assets_copy, tmp_path / "assets"))
    tex = sorted((lib / "textures").iterdir())[0]
    tex.write_bytes(tex.read_bytes()[:-1] + b"\x00")  # one texel changed: frames would differ
    with pytest.raises(ValueError, match=r"Bathroom_2[12]\.h5: rendered from another asset library"):
        ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny", assets_dir=lib)
    ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny", assets_dir=assets_copy).close()


def test_live_env_reads_specs_and_catalog_from_the_given_folders(tiny_data, scenes_copy, assets_copy, catalog_roots):
    env = ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny", scenes_dir=scenes_copy,
                       assets_dir=assets_copy)
    env.reset(seed=0)
    env.step(1)
    env.close()
    assert catalog_roots and set(catalog_roots) == {str(assets_copy)}
    (scenes_copy / "Bathroom_21.json").unlink()
    with pytest.raises(ValueError, match="Bathroom_21.json: no such scene spec"):
        ObjectNavEnv("tiny", "val", backend="live", data_dir=tiny_data, renderer="tiny",
                     scenes_dir=scenes_copy).reset(seed=0)
