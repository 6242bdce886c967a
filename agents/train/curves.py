"""Learning curves of training runs: success and episode length against A3C episodes and wall time.

``acrg-bench curves RUN [RUN ...] --out curves.png`` reads each run folder's ``log.csv`` (written by
:mod:`agents.train.run`) and draws one figure, all runs on it:

* top row: val success (markers: the periodic validations, argmax actions, the val split) and the
  training episodes' success (thin line: sampled actions, the means between log rows);
* bottom row: episode length, val (markers) and training (thin line);
* left column against A3C training episodes (imitation ends at episode 0), right column against the
  run's wall time in minutes, imitation included; there, dashed with squares, the validations of the
  DAgger rounds (``--dagger-val``), where bc, ORG, VTNet and ACRG do most of their learning on mini.

A run without A3C episodes (``bc``: behaviour cloning only) is a horizontal reference line of its
val success. Wall time comes from the rows' ``wall`` column; logs written before that column
existed take it from their TensorBoard events (seconds since the event file was opened).
"""

from __future__ import annotations

import csv
import dataclasses
import json
import textwrap
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Curve:
    """One logged group of a run: x (episodes), wall seconds and values per name, in logging order."""

    episode: list[int] = field(default_factory=list)
    wall: list[float] = field(default_factory=list)
    values: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))


@dataclass
class RunCurves:
    """The ``train`` and ``val`` curves and the imitation stages' wall time of one run folder."""

    name: str
    train: Curve
    val: Curve
    imitation_seconds: float
    folder: str = ""  # the run folder's name: the label where two runs share a method and seed
    dagger: Curve = field(default_factory=Curve)  # the validated DAgger rounds (episode: the round)


def run_name(folder: Path) -> str:
    """``method[-variant]`` (plus ``-s<seed>`` unless 0) from ``config.json``, else the folder's name."""
    cfg = folder / "config.json"
    if not cfg.exists():
        return folder.name
    from agents.methods.registry import run_name

    c = json.loads(cfg.read_text())
    name = run_name(c["method"], c.get("variant"))
    return name if not c.get("seed") else f"{name}-s{c['seed']}"


def _tb_walls(folder: Path) -> dict[tuple[str, int], float]:
    """(group, step) -> seconds since the first TensorBoard event, for logs without a ``wall`` column."""
    try:
        from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    except ImportError:
        return {}
    ea = EventAccumulator(str(folder / "tb"), size_guidance={"scalars": 0})
    ea.Reload()
    t0 = ea.FirstEventTimestamp()
    out: dict[tuple[str, int], float] = {}
    for tag in ea.Tags().get("scalars", []):
        group = tag.split("/", 1)[0]
        for ev in ea.Scalars(tag):
            out.setdefault((group, ev.step), ev.wall_time - t0)
    return out


def read_run(folder: Path | str) -> RunCurves:
    """The curves of one run folder (``log.csv``; FileNotFoundError naming it if absent)."""
    folder = Path(folder)
    path = folder / "log.csv"
    if not path.exists():
        raise FileNotFoundError(f"{path}: no training log here; expected a run folder of `acrg-bench train`")
    rows: dict[tuple[str, int], dict[str, float]] = defaultdict(dict)
    order: list[tuple[str, int]] = []
    with path.open() as f:
        for r in csv.DictReader(f):
            key = (r["group"], int(r["step"]))
            if key not in rows:
                order.append(key)
            rows[key][r["name"]] = float(r["value"])
    tb = None if all("wall" in v for v in rows.values()) else _tb_walls(folder)
    curves, dagger = {"train": Curve(), "val": Curve()}, Curve()
    imitation = 0.0
    for key in order:
        group, step = key
        values = rows[key]
        wall = values.pop("wall", None)
        if wall is None:
            wall = (tb or {}).get(key, float("nan"))
        if group.startswith("imitation"):
            imitation = max(imitation, wall)
            if group == "imitation-dagger" and "val_success" in values:
                dagger.episode.append(step)
                dagger.wall.append(wall)
                for k in ("success", "spl", "length"):
                    if f"val_{k}" in values:
                        dagger.values[k].append(values[f"val_{k}"])
            continue
        if group not in curves:
            continue
        c = curves[group]
        c.episode.append(step)
        c.wall.append(wall)
        for k, v in values.items():
            c.values[k].append(v)
    return RunCurves(run_name(folder), curves["train"], curves["val"], imitation, folder.name, dagger)


def plot_curves(runs: list[RunCurves], path: Path | str, title: str = "") -> Path:
    """Write the 2 x 2 learning-curve figure of ``runs`` (see the module doc) to ``path`` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), sharex="col")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    if len({r.name for r in runs}) < len(runs):  # e.g. two recipes of one method: name them by folder
        runs = [dataclasses.replace(r, name=r.folder or r.name) for r in runs]
    for i, run in enumerate(runs):
        col = colours[i % len(colours)]
        trained = bool(run.train.episode) or any(e > 0 for e in run.val.episode)
        for j, (x_val, x_train) in enumerate(((run.val.episode, run.train.episode),
                                              ([w / 60 for w in run.val.wall], [w / 60 for w in run.train.wall]))):
            for r, key in enumerate(("success", "length")):
                ax = axes[r, j]
                if j == 1 and run.dagger.values.get(key):
                    ax.plot([w / 60 for w in run.dagger.wall], run.dagger.values[key], "s--", color=col, ms=4,
                            lw=1, label=f"{run.name} DAgger rounds (val)")
                if not trained:  # imitation only: a reference level
                    if run.val.values.get(key):
                        ax.axhline(run.val.values[key][-1], color=col, ls=":", label=f"{run.name} (val, no A3C)")
                    continue
                if run.val.values.get(key):
                    ax.plot(x_val, run.val.values[key], "o-", color=col, ms=4, label=f"{run.name} val")
                if run.train.values.get(key):
                    ax.plot(x_train, run.train.values[key], "-", color=col, lw=0.8, alpha=0.5,
                            label=f"{run.name} train (sampled)")
    for r, key in enumerate(("success rate", "episode length (steps)")):
        axes[r, 0].set_ylabel(key)
    axes[1, 0].set_xlabel("A3C training episodes (imitation before episode 0)")
    axes[1, 1].set_xlabel("wall time of the run (minutes, imitation included)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    axes[0, 0].set_ylim(bottom=0)
    seen: dict[str, object] = {}
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, h)
    handles, labels = list(seen.values()), list(seen)
    fig.legend(handles, labels, loc="lower center", ncol=min(4, max(len(labels), 1)), fontsize=8)
    if title:
        fig.suptitle(textwrap.fill(title, 170), fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.97))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def summary_rows(runs: list[RunCurves]) -> list[dict]:
    """Per run: the best val success (and its episode, wall minutes), the last one, imitation minutes."""
    out = []
    for run in runs:
        s = run.val.values.get("success", [])
        if not s:
            out.append({"run": run.name, "validations": 0})
            continue
        b = max(range(len(s)), key=lambda i: (s[i], run.val.values.get("spl", s)[i]))
        out.append({"run": run.name, "validations": len(s), "best_success": s[b], "best_episode": run.val.episode[b],
                    "best_wall_minutes": run.val.wall[b] / 60, "last_success": s[-1],
                    "a3c_episodes": run.val.episode[-1], "imitation_minutes": run.imitation_seconds / 60})
    return out
