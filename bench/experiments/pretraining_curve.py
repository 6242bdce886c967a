"""One learning curve over continued pretraining runs: val depth (and centre AP50) against cumulative steps.

Usage: ``python -m bench.experiments.pretraining_curve --out curve.png LOG.csv[:OFFSET] ...``: each run's
``log.csv`` with the cumulative steps before it (``zoo add`` records them: a run continued from an entry of
1,500 steps is ``log.csv:1500``). Later rows of a step win (a resumed run logs its last steps twice). Prints
the machine, then per run the val rows it read.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

from bench.common import machine

SHOWN = ("AbsRel", "delta1", "centre_AP50")


def val_rows(path: Path, offset: int) -> dict[int, dict[str, float]]:
    """``{cumulative step: {metric: value}}`` of a pretraining ``log.csv``'s val rows."""
    out: dict[int, dict[str, float]] = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["group"] == "val" and row["name"] in SHOWN:
                out.setdefault(int(row["step"]) + offset, {})[row["name"]] = float(row["value"])
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("logs", nargs="+", help="LOG.csv[:OFFSET], in training order")
    p.add_argument("--out", required=True)
    p.add_argument("--title", default="SARPN on mini, continued through the zoo")
    a = p.parse_args()
    print(machine())
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(SHOWN), figsize=(4 * len(SHOWN), 3.2))
    for i, spec in enumerate(a.logs):
        path, _, offset = spec.partition(":")
        rows = val_rows(Path(path), int(offset or 0))
        steps = sorted(rows)
        print(f"{path} (+{offset or 0}): " + ", ".join(f"{s}: " + " ".join(f"{k} {v:.4f}" for k, v in rows[s].items())
                                                      for s in steps))
        for ax, key in zip(axes, SHOWN):
            pts = [(s, rows[s][key]) for s in steps if key in rows[s]]
            if pts:
                ax.plot(*zip(*pts), marker="o", ms=3, color=f"C{i}", label=Path(path).stem)
    for ax, key in zip(axes, SHOWN):
        ax.set_xlabel("cumulative steps (batch 16)")
        ax.set_title(f"val {key}", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
