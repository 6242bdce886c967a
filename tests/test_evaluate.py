"""Evaluation: the reference agents bracket the task, records hold trajectories, vector runs equal single runs."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

from acrg_bullet.config import ACTIONS
from acrg_bullet.task.agent import PerEnvAgent
from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.evaluate import assign_episodes, evaluate
from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.references import RandomAgent, ShortestPathAgent, shortest_path_oracle

DONE = ACTIONS.index("Done")


class ScriptedAgent(PerEnvAgent):
    """Deterministic and recurrent: its action depends on the steps since reset and the target.

    Episodes end by Done after a target-dependent number of steps, or never (truncation), so a
    vector run that resets the wrong row's state, or none, changes the records.
    """

    PATTERN = (0, 1, 0, 0, 2, 4, 0, 3, 1, 0)

    def __init__(self):
        self.t = -1

    def reset(self) -> None:
        self.t = 0

    def act(self, observations) -> int:
        if self.t < 0:
            raise AssertionError("act() before reset()")
        target = int(observations["target"])
        done_at = None if target % 4 == 0 else 3 + 5 * (target % 3)
        a = DONE if self.t == done_at else self.PATTERN[(self.t + target) % len(self.PATTERN)]
        self.t += 1
        return a


def _env(tiny_data, split="test", **kw) -> ObjectNavEnv:
    return ObjectNavEnv("tiny", split, observations=("detections",), data_dir=tiny_data, **kw)


def _vector(tiny_data, num_envs, mode=AutoresetMode.NEXT_STEP) -> SyncVectorEnv:
    return SyncVectorEnv([lambda: _env(tiny_data)] * num_envs, autoreset_mode=mode)


@pytest.mark.parametrize("split", ["val", "test"])
def test_shortest_path_agent_succeeds_with_spl_one_on_every_episode(tiny_data, split):
    env = _env(tiny_data, split)
    summary = evaluate(env, ShortestPathAgent(shortest_path_oracle(env)))
    assert len(summary.results) == len(env.episodes) == 6
    for r in summary.results:
        assert r.success == 1.0 and r.spl == 1.0, r
        assert r.actions[-1] == DONE
    assert summary.table()["all"] == {"n": 6, "SR": 1.0, "SPL": 1.0}


def test_random_agent_is_below_the_oracle_and_repeats(tiny_data):
    env = _env(tiny_data)
    rand = evaluate(env, RandomAgent(0)).table()["all"]
    assert rand["SR"] < 0.5 and rand["SPL"] <= rand["SR"]
    assert evaluate(env, RandomAgent(0)) == evaluate(env, RandomAgent(0))


def test_records_hold_the_trajectory_from_the_start_state(tiny_data):
    env = _env(tiny_data)
    summary = evaluate(env, ScriptedAgent())
    assert {len(r.actions) for r in summary.results} != {1}  # lengths differ between episodes
    assert any(r.length == 100 and r.actions[-1] != DONE for r in summary.results)  # a truncated one
    for k, r in enumerate(summary.results):
        ep = env.episodes[k]
        assert (r.episode_id, r.room, r.target, r.l_opt) == (ep.episode_id, ep.room, ep.target, ep.l_opt)
        assert r.start == ep.start == r.trajectory[0]
        assert len(r.trajectory) == r.length + 1 == len(r.actions) + 1
        _, info = env.reset(options={"episode": k})  # replaying the actions visits the same states
        states = [info["state"]] + [env.step(a)[4]["state"] for a in r.actions]
        assert tuple(states) == r.trajectory


@pytest.mark.parametrize("num_envs", [2, 3, 4])
def test_vector_run_equals_single_run(tiny_data, num_envs):
    env, envs = _env(tiny_data), _vector(tiny_data, num_envs)
    assert evaluate(envs, ScriptedAgent()) == evaluate(env, ScriptedAgent())  # same records and order
    oracle = evaluate(envs, ShortestPathAgent(shortest_path_oracle(envs)))
    assert oracle == evaluate(env, ShortestPathAgent(shortest_path_oracle(env)))
    envs.close()


def test_vector_run_with_more_envs_than_episodes_and_disabled_autoreset(tiny_data):
    single = evaluate(_env(tiny_data), ScriptedAgent(), episodes=4)
    envs = _vector(tiny_data, 5, AutoresetMode.DISABLED)  # one sub-env idles from the start
    assert evaluate(envs, ScriptedAgent(), episodes=4) == single
    envs.close()


def test_vector_run_refuses_same_step_autoreset(tiny_data):
    envs = _vector(tiny_data, 2, AutoresetMode.SAME_STEP)
    with pytest.raises(ValueError, match="autoreset mode .*SAME_STEP.*expected NEXT_STEP or DISABLED"):
        evaluate(envs, ScriptedAgent())
    envs.close()


def test_wrapped_env_and_first_episodes(tiny_data):
    env = gym.make("acrg_bullet/ObjectNav-v0", preset="tiny", split="test", observations=("detections",),
                   data_dir=tiny_data)
    summary = evaluate(env, ShortestPathAgent(shortest_path_oracle(env)), episodes=2)
    assert [r.episode_id for r in summary.results] == [e.episode_id for e in env.unwrapped.episodes[:2]]
    assert Summary.from_json(summary.to_json()) == summary
    env.close()


def test_no_episodes_in_training(tiny_data):
    with pytest.raises(ValueError, match="no fixed episodes"):
        evaluate(_env(tiny_data, "train"), RandomAgent(0))


def test_assign_episodes_is_strided_and_complete():
    assert assign_episodes(7, 3) == [[0, 3, 6], [1, 4], [2, 5]]
    assert assign_episodes(2, 4) == [[0], [1], [], []]
    with pytest.raises(ValueError, match="num_envs 0"):
        assign_episodes(3, 0)


def test_per_env_agent_batched_form_equals_one_by_one():
    obs = {"target": np.array([1, 2, 5], np.int64), "detections": np.zeros((3, 32, 8), np.float32)}
    batched = ScriptedAgent()
    singles = [ScriptedAgent() for _ in range(3)]
    start = np.ones(3, bool)
    for t in range(12):
        if t == 5:
            start = np.array([False, True, False])  # row 1 starts a new episode
        want = []
        for i, a in enumerate(singles):
            if start[i]:
                a.reset()
            want.append(a.act({k: v[i] for k, v in obs.items()}))
        got = batched.act_batch(obs, start)
        assert got.dtype == np.int64 and got.tolist() == want
        start = np.zeros(3, bool)
    assert batched.t == -1  # the copies act; the template keeps its own state


def test_batched_contract_errors():
    obs = {"target": np.array([1, 2], np.int64)}
    with pytest.raises(ValueError, match=r"first batched call for 2 environments; expected all true"):
        ScriptedAgent().act_batch(obs, np.array([True, False]))
    with pytest.raises(ValueError, match=r"episode_start of shape \(2,\) and dtype int64; expected bool"):
        RandomAgent(0).act_batch(obs, np.array([1, 0]))
    oracle_of_three = ShortestPathAgent(lambda: np.zeros(3, np.int64))
    with pytest.raises(ValueError, match=r"shape \(3,\) for 2 environments"):
        oracle_of_three.act_batch(obs, np.ones(2, bool))
    with pytest.raises(ValueError, match="use act_batch for a vector env"):
        oracle_of_three.act({"target": 1})


def test_agent_returning_a_bad_action_is_named(tiny_data):
    class FloatAgent(ScriptedAgent):
        def act(self, observations):
            return 1.5

    with pytest.raises(TypeError, match="action 1.5 of type float; expected an integer"):
        evaluate(_env(tiny_data), FloatAgent(), episodes=1)
