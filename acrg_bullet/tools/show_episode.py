"""``acrg-bench show-episode``: an episode's shortest path on the top-down map beside first-person frames."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from acrg_bullet.config import ACTIONS
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import cell_xy
from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.maps import draw_map
from acrg_bullet.tools.show_scene import new_figure, save_figure

N_FRAMES = 6


def oracle_rollout(env: ObjectNavEnv, episode: int) -> tuple[list[int], list[int], dict]:
    """States visited and actions taken by the shortest-path follower."""
    _, info = env.reset(options={"episode": episode})
    states, actions, done = [env.state_index], [], False
    while not done:
        a = env.optimal_action()
        _, _, term, trunc, info = env.step(a)
        actions.append(a)
        states.append(env.state_index)
        done = term or trunc
    return states, actions, info


def show_episode(preset: str, split: str, episode: int, out: str | Path, data_dir: str | Path | None = None,
                 scenes_dir: str | Path | None = None, assets_dir: str | Path | None = None) -> Path:
    """Draw episode ``episode`` of ``split`` to the PNG ``out``, the map from the spec in ``scenes_dir``."""
    env = ObjectNavEnv(preset, split, observations=("rgb",), data_dir=data_dir)
    try:
        states, actions, info = oracle_rollout(env, episode)
        cache = env.room_cache
        catalog = load_catalog(assets_dir)
        spec = load_spec(cache.room, scenes_dir, catalog)
        cache.check_spec(spec)  # the map must be the room the path was planned in
        cells = [tuple(int(v) for v in c) for c in cache.graph.cells]
        picks = sorted(set(np.linspace(0, len(states) - 1, min(N_FRAMES, len(states))).round().astype(int)))
        frames = [(k, cache.rgb(states[k])) for k in picks]
        xy = np.array([cell_xy((int(cache.graph.states[s][0]), int(cache.graph.states[s][1]))) for s in states])
        fig = new_figure((10, 4.4))
        gs = fig.add_gridspec(2, 2 + (len(frames) + 1) // 2)
        ax = fig.add_subplot(gs[:, :2])
        draw_map(ax, spec, catalog, cells)
        ax.plot(xy[:, 0], xy[:, 1], "-", color="#1f5fbf", lw=2, zorder=11)
        ax.plot(*xy[0], "o", color="#1f5fbf", ms=7, zorder=12)
        ax.plot(*xy[-1], "s", color="#2ca02c", ms=7, zorder=12)
        ax.set_title(f"{info['episode_id']}: find {info['target']} in {cache.room}, L_opt {info['l_opt']}, "
                     f"{'success' if info['success'] else 'failure'}", fontsize=7)
        for n, (k, img) in enumerate(frames):
            a = fig.add_subplot(gs[n % 2, 2 + n // 2])
            a.imshow(img)
            step = "start" if k == 0 else f"after {ACTIONS[actions[k - 1]]}"
            a.set_title(f"step {k}: {cache.graph.key(states[k])}\n{step}", fontsize=5.5)
            a.axis("off")
        return save_figure(fig, out)
    finally:
        env.close()
