"""Evaluation figures: every method's trajectory of the same test episodes on the room's top-down map."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from acrg_bullet.config import ROOM_TYPES, parse_room_name
from acrg_bullet.data.cache import CacheSettings, RoomCache, cache_path
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.task.maps import draw_map, key_xy
from acrg_bullet.task.metrics import EpisodeResult, Summary
from agents.evaluate.tables import OUTCOME_LABELS


def pick_episodes(records: list[EpisodeResult], per_type: int = 2, min_l_opt: int = 5) -> list[EpisodeResult]:
    """``per_type`` episodes of each room type, in file order (so unbiased by the results), those with
    ``L_opt >= min_l_opt`` first."""
    out = []
    for kind in ROOM_TYPES:
        of_type = [r for r in records if parse_room_name(r.room)[0] == kind]
        out += ([r for r in of_type if r.l_opt >= min_l_opt] + [r for r in of_type if r.l_opt < min_l_opt])[:per_type]
    return out


def trajectory_figure(results: Mapping[str, Summary], preset: str, path: Path | str, *, per_type: int = 2,
                      data: str | None = None, title: str = "") -> Path:
    """Draw, for a few episodes per room type, each method's trajectory on the room's map (PNG ``path``).

    Args:
        results: method name -> its records on one split (one repeat), all on the same episodes.
        preset: the preset whose caches give the walkable cells.
        path: PNG to write.
        per_type: episodes per room type.
        data: the data folder (default: ``$ACRG_DATA_DIR`` or ``~/.cache/acrg-bench``).
        title: the figure's title.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(results)
    by_id = {n: {r.episode_id: r for r in results[n].results} for n in names}
    chosen = pick_episodes(results[names[0]].results, per_type)
    if not chosen:
        raise ValueError("no episodes to draw")
    root = data_dir(data) / preset
    settings = CacheSettings.for_size(get_preset(preset).size)
    catalog = load_catalog()
    cols = per_type
    rows = int(np.ceil(len(chosen) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.6 * rows), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    cells_of: dict[str, list] = {}
    for ax, ep in zip(axes.flat, chosen):
        if ep.room not in cells_of:
            cache = RoomCache(cache_path(root, ep.room), settings)
            try:
                cells_of[ep.room] = [tuple(int(v) for v in c) for c in cache.graph.cells]
            finally:
                cache.close()
        draw_map(ax, load_spec(ep.room, None, catalog), catalog, cells_of[ep.room])
        for i, n in enumerate(names):
            r = by_id[n].get(ep.episode_id)
            if r is None or not r.trajectory:
                continue
            xy = key_xy(r.trajectory) + (i - (len(names) - 1) / 2) * 0.03  # side by side where paths overlap
            col = colours[i % len(colours)]
            ax.plot(xy[:, 0], xy[:, 1], "-", color=col, lw=1.6, alpha=0.85, zorder=11,
                    label=f"{n}: {'success' if r.success else 'failure'}, {r.length} steps")
            ax.plot(*xy[-1], "s" if r.success else "x", color=col, ms=6, zorder=12)
        start = key_xy(ep.trajectory[:1]) if ep.trajectory else None
        if start is not None and len(start):
            ax.plot(*start[0], "o", color="black", ms=6, zorder=13)
        ax.set_title(f"{ep.episode_id}: find {ep.target}, L_opt {ep.l_opt}", fontsize=8)
        ax.legend(fontsize=6, loc="lower right")
    for ax in list(axes.flat)[len(chosen):]:
        ax.axis("off")
    return save_figure(fig, path, title, fontsize=10)


def save_figure(fig, path: Path | str, title: str = "", fontsize: int = 10) -> Path:
    """Title ``fig`` (if ``title``), lay it out, write it as a PNG to ``path`` (folders made) and close it."""
    import matplotlib.pyplot as plt

    if title:
        fig.suptitle(title, fontsize=fontsize)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def outcome_figure(outcomes: Mapping[str, Mapping[str, float]], path: Path | str, title: str = "") -> Path:
    """A stacked horizontal bar per method: the fraction of episodes in each outcome (PNG ``path``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(outcomes)
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(names) + 1.6))
    colours = ["#2ca02c", "#98df8a", "#ff7f0e", "#d62728", "#7f7f7f"]
    left = np.zeros(len(names))
    for (key, label), col in zip(OUTCOME_LABELS.items(), colours):
        width = np.array([outcomes[n][key] for n in names])
        ax.barh(names, width, left=left, color=col, label=label)
        left += width
    ax.set_xlim(0, 1)
    ax.invert_yaxis()
    ax.set_xlabel("fraction of episodes")
    ax.legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.25))
    return save_figure(fig, path, title, fontsize=8)
