"""Evaluation of an :class:`~acrg_bullet.task.agent.Agent` over a split's fixed episodes.

In a single env the episodes run one after another (:meth:`Agent.reset`, then :meth:`Agent.act`);
in a vector env they are split across the sub-environments by :func:`assign_episodes` and run
together through :meth:`Agent.act_batch`. Either way each record comes from the same episode
started by ``reset(options={"episode": k})``, and the records come back in episode order, so a
deterministic agent gives the same :class:`Summary` with any number of sub-environments.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from tqdm import tqdm

from acrg_bullet.task.agent import Agent, as_action, check_actions
from acrg_bullet.task.metrics import EpisodeResult, PathLength, Success, Summary


def evaluate(env: gym.Env | VectorEnv, agent: Agent, episodes: int | None = None, *,
             progress: str | None = None) -> Summary:
    """Run ``agent`` on the env's fixed val/test episodes (all, or the first ``episodes``).

    Args:
        env: an :class:`~acrg_bullet.task.env.ObjectNavEnv` (wrappers allowed), or a
            ``gymnasium.vector.VectorEnv`` of them built alike (autoreset mode ``NEXT_STEP``, the
            default, or ``DISABLED``; evaluation resets each sub-environment itself).
        agent: the agent; :meth:`~Agent.act` serves a single env, :meth:`~Agent.act_batch` a vector env.
        episodes: evaluate only the first this many episodes.
        progress: a progress bar over the episodes with this label (none by default).

    Returns:
        One :class:`EpisodeResult` per episode, in episode order.
    """
    vector = isinstance(env, VectorEnv)
    n = _count(_vector_episodes(env) if vector else env.get_wrapper_attr("episodes"), episodes)
    with tqdm(total=n, desc=progress, unit="ep", leave=False, disable=progress is None) as bar:
        if vector:
            return Summary(_run_vector(env, agent, n, bar.update))
        results = []
        for k in range(n):
            results.append(_run_single(env, agent, k))
            bar.update()
        return Summary(results)


def assign_episodes(n_episodes: int, num_envs: int) -> list[list[int]]:
    """Which episodes each sub-environment runs: strided, ``k`` goes to ``k % num_envs``.

    Strided rather than contiguous because episode files are grouped by room, and rooms differ in
    step limit (living rooms 200) and path lengths: striding evens the shares out.
    """
    if num_envs < 1:
        raise ValueError(f"num_envs {num_envs}; expected >= 1")
    return [list(range(i, n_episodes, num_envs)) for i in range(num_envs)]


class _Recorder:
    """Follows one episode from its reset info: the measures, the states visited, the actions."""

    def __init__(self, info: dict):
        self.first = info
        self.success, self.length = Success(), PathLength()
        self.success.reset()
        self.length.reset()
        self.states, self.actions = [str(info["state"])], []

    def step(self, action: int, info: dict, terminated: bool) -> None:
        self.success.update(info, terminated)
        self.length.update(info, terminated)
        self.states.append(str(info["state"]))
        self.actions.append(int(action))

    def result(self) -> EpisodeResult:
        i = self.first
        return EpisodeResult(str(i["episode_id"]), str(i["room"]), str(i["target"]), int(i["l_opt"]),
                             self.length.get(), self.success.get(), tuple(self.states), tuple(self.actions))


def _run_single(env: gym.Env, agent: Agent, k: int) -> EpisodeResult:
    obs, info = env.reset(options={"episode": k})
    agent.reset()
    rec, done = _Recorder(info), False
    while not done:
        action = as_action(agent.act(obs))
        obs, _, terminated, truncated, info = env.step(action)
        rec.step(action, info, bool(terminated))
        done = terminated or truncated
    return rec.result()


def _run_vector(envs: VectorEnv, agent: Agent, n: int, done=lambda: None) -> list[EpisodeResult]:
    """All sub-environments step together; each one, when its episode ends, is reset at once (a masked
    reset) with its next assigned episode. One that has finished its share idles: it is reset with a
    filler episode whose steps are not recorded, because a vector env steps every sub-environment.
    ``done()`` is called as each recorded episode ends.
    """
    mode = AutoresetMode(envs.metadata.get("autoreset_mode", AutoresetMode.NEXT_STEP))
    if mode not in (AutoresetMode.NEXT_STEP, AutoresetMode.DISABLED):
        # SAME_STEP would hand back the next episode's reset info in place of the final step's
        raise ValueError(f"vector env autoreset mode {mode}; expected NEXT_STEP or DISABLED")
    if n == 0:
        return []
    num = envs.num_envs
    queues = assign_episodes(n, num)
    recorders: list[tuple[int, _Recorder] | None] = [None] * num  # (episode, recorder); None while idling
    results: dict[int, EpisodeResult] = {}
    envs.reset(options={"episode": 0})  # a masked reset needs every sub-environment to hold an observation
    for i in range(num):
        obs = _start_next(envs, i, queues[i], recorders)
    episode_start = np.ones(num, np.bool_)
    while any(r is not None for r in recorders):
        actions = check_actions(agent.act_batch(obs, episode_start), num)
        obs, _, terminated, truncated, infos = envs.step(actions)
        episode_start = np.zeros(num, np.bool_)
        for i in range(num):
            if recorders[i] is not None:
                k, rec = recorders[i]
                rec.step(int(actions[i]), _info_of(infos, i), bool(terminated[i]))
                if terminated[i] or truncated[i]:
                    results[k] = rec.result()
                    done()
            if terminated[i] or truncated[i]:  # also a filler's end: DISABLED mode cannot step it further
                obs = _start_next(envs, i, queues[i], recorders)
                episode_start[i] = True
    return [results[k] for k in range(n)]


def _start_next(envs: VectorEnv, i: int, queue: list[int], recorders: list) -> dict:
    """Reset sub-environment ``i`` alone with its next episode (or episode 0 as a filler); the batched obs."""
    k = queue.pop(0) if queue else None
    mask = np.arange(envs.num_envs) == i
    obs, infos = envs.reset(options={"episode": 0 if k is None else k, "reset_mask": mask})
    recorders[i] = None if k is None else (k, _Recorder(_info_of(infos, i)))
    return obs


def _info_of(infos: dict, i: int) -> dict:
    """Sub-environment ``i``'s entries of a vector env's batched info (the ``_key`` arrays mark them)."""
    return {key: value[i] for key, value in infos.items() if not key.startswith("_") and infos[f"_{key}"][i]}


def _vector_episodes(envs: VectorEnv) -> list:
    per_env = envs.get_attr("episodes")
    ids = [[e.episode_id for e in eps] for eps in per_env]
    if any(x != ids[0] for x in ids):
        raise ValueError(f"sub-environments hold different episode lists ({[len(x) for x in ids]} episodes); "
                         "expected envs of the same preset, split and rooms")
    return per_env[0]


def _count(all_episodes: list, episodes: int | None) -> int:
    if not all_episodes:
        raise ValueError("the env has no fixed episodes; expected a val or test env")
    if episodes is None:
        return len(all_episodes)
    if episodes < 0:
        raise ValueError(f"episodes {episodes}; expected >= 0 or None (all)")
    return min(episodes, len(all_episodes))
