"""Where an agent on a learned detector's store loses against the same recipe on the oracle store: per target.

    python -m bench.experiments.learned_vs_oracle --learned RUN [RUN ...] --oracle RUN [RUN ...] --split val
        [--detector zoo:detector-mini] [--out docs/results/.../learned_vs_oracle.json]

Reads each run folder's ``eval-<split>/records.json`` (written by ``acrg-bench eval --split`` or ``compare``),
pools the repeats of each store, and reports per target category: episodes, SR on each store, their ratio, and
the detector entry's AP50 for that category on test (the zoo manifest's). Also each store's outcome fractions
(success, Done near, Done far in view, Done far not in view, step limit) and the Spearman rank correlation
between a category's AP50 and its SR ratio, and the learned-over-oracle SR ratio with a 95 % interval from a
bootstrap over seeds, then episodes (:func:`ratio_interval`). Prints the machine first; nothing is trained or
evaluated here.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from acrg_bullet.data.zoo import Zoo
from acrg_bullet.roomspec.folders import checkout_commit
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.metrics import Summary
from bench.common import machine


def pooled(runs: list[str], split: str) -> Summary:
    """The records of every run in ``runs`` on ``split``, as one summary."""
    results: list = []
    for run in runs:
        path = Path(run) / f"eval-{split}" / "records.json"
        if not path.is_file():
            raise SystemExit(f"{path}: no records; evaluate it first (`acrg-bench eval --checkpoint {run}/best.pt "
                             f"--split {split} --out {run}/eval-{split}`)")
        results += Summary.from_json(path.read_text()).results
    return Summary(results)


def successes(runs: list[str], split: str) -> list[np.ndarray]:
    """Each run's per-episode success (0/1) on ``split``, in its records' order."""
    return [np.array([r.success > 0 for r in Summary.from_json((Path(run) / f"eval-{split}" / "records.json")
                                                                .read_text()).results], float) for run in runs]


def ratio_interval(learned: list[np.ndarray], oracle: list[np.ndarray], seed: int = 0, resamples: int = 2000
                   ) -> tuple[float, float]:
    """95 % percentile interval of mean SR(learned) / mean SR(oracle), resampling each store's seeds with
    replacement, then each drawn seed's episodes: the seed-level spread counts, not the episodes' alone."""
    rng = np.random.default_rng(seed)

    def draw(runs: list[np.ndarray]) -> float:
        picked = rng.integers(len(runs), size=len(runs))
        return float(np.mean([runs[i][rng.integers(len(runs[i]), size=len(runs[i]))].mean() for i in picked]))

    ratios = [draw(learned) / max(draw(oracle), 1e-9) for _ in range(resamples)]
    return float(np.percentile(ratios, 2.5)), float(np.percentile(ratios, 97.5))


def mean_outcomes(runs: list[str], split: str) -> dict[str, float]:
    """The runs' mean outcome fractions, as each evaluation's ``summary.json`` stores them."""
    each = [json.loads((Path(run) / f"eval-{split}" / "summary.json").read_text())["outcomes"] for run in runs]
    return {k: float(np.mean([o[k] for o in each])) for k in each[0] if k != "n"}


def per_target(summary: Summary) -> dict[str, tuple[int, float]]:
    """Each target category's episodes and SR."""
    hits: dict[str, list[float]] = defaultdict(list)
    for r in summary.results:
        hits[r.target].append(float(r.success > 0))
    return {t: (len(v), float(np.mean(v))) for t, v in sorted(hits.items())}


def spearman(x: list[float], y: list[float]) -> float:
    """Spearman's rank correlation (average ranks for ties)."""
    def ranks(v: list[float]) -> np.ndarray:
        v = np.asarray(v)
        order = v.argsort()
        r = np.empty(len(v))
        r[order] = np.arange(len(v))
        for value in np.unique(v):  # ties share their mean rank
            r[v == value] = r[v == value].mean()
        return r
    return float(np.corrcoef(ranks(x), ranks(y))[0, 1]) if len(x) > 2 else float("nan")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--learned", nargs="+", required=True, help="run folders on the learned detector's store")
    p.add_argument("--oracle", nargs="+", required=True, help="run folders of the same recipe on the oracle store")
    p.add_argument("--split", default="val")
    p.add_argument("--detector", default="zoo:detector-mini", help="zoo entry whose per-category AP50 is shown")
    p.add_argument("--out", default=None, help="JSON to write (a .md beside it)")
    a = p.parse_args()
    print(machine())
    learned, oracle = pooled(a.learned, a.split), pooled(a.oracle, a.split)
    ap = Zoo().resolve(a.detector).record["metrics"]["test"]["detection"]["per_category"]
    def sr(summary: Summary) -> float:
        return float(np.mean([r.success > 0 for r in summary.results]))

    rows, on_learned = {}, per_target(learned)
    for target, (n, sr_o) in per_target(oracle).items():
        n_l, sr_l = on_learned.get(target, (0, float("nan")))
        rows[target] = {"episodes_oracle": n, "episodes_learned": n_l, "SR_oracle": sr_o, "SR_learned": sr_l,
                        "ratio": sr_l / sr_o if sr_o > 0 else None, "AP50": ap.get(target, {}).get("AP50")}
    both = [(r["AP50"], r["ratio"]) for r in rows.values() if r["AP50"] is not None and r["ratio"] is not None]
    per_seed = {"learned": successes(a.learned, a.split), "oracle": successes(a.oracle, a.split)}
    ratio = sr(learned) / sr(oracle) if sr(oracle) > 0 else None
    result = {"split": a.split, "learned": a.learned, "oracle": a.oracle, "detector": a.detector,
              "SR": {"learned": sr(learned), "oracle": sr(oracle)},
              "SR_per_seed": {k: [float(v.mean()) for v in runs] for k, runs in per_seed.items()},
              "ratio": ratio, "ratio_ci95": ratio_interval(per_seed["learned"], per_seed["oracle"]),
              "outcomes": {"learned": mean_outcomes(a.learned, a.split), "oracle": mean_outcomes(a.oracle, a.split)},
              "targets": rows, "spearman_AP50_ratio": spearman(*map(list, zip(*both))) if both else None,
              "machine": machine(), "commit": checkout_commit()}
    lines = [f"**Learned against oracle store, per target ({a.split}, {len(a.learned)} + {len(a.oracle)} runs "
             f"pooled)**: SR {100 * result['SR']['learned']:.1f} % against {100 * result['SR']['oracle']:.1f} %, "
             f"ratio {ratio:.2f} [{result['ratio_ci95'][0]:.2f}, {result['ratio_ci95'][1]:.2f}] (95 %, bootstrap over "
             f"seeds, then episodes); Spearman(AP50, SR ratio) = {result['spearman_AP50_ratio']:.2f}", "",
             "Per seed, SR (%): learned " + ", ".join(f"{100 * v:.2f}" for v in result["SR_per_seed"]["learned"])
             + "; oracle " + ", ".join(f"{100 * v:.2f}" for v in result["SR_per_seed"]["oracle"]), "",
             "| target | episodes | SR oracle (%) | SR learned (%) | ratio | detector AP50 (test) |",
             "|---|---|---|---|---|---|"]
    for t, r in sorted(rows.items(), key=lambda kv: -(kv[1]["AP50"] or 0)):
        ratio = "-" if r["ratio"] is None else f"{r['ratio']:.2f}"
        ap50 = "-" if r["AP50"] is None else f"{r['AP50']:.2f}"
        lines.append(f"| {t} | {r['episodes_oracle']} | {100 * r['SR_oracle']:.1f} | {100 * r['SR_learned']:.1f} | "
                     f"{ratio} | {ap50} |")
    lines += ["", "| outcome | oracle | learned |", "|---|---|---|"]
    lines += [f"| {o} | {result['outcomes']['oracle'].get(o, 0):.3f} | {result['outcomes']['learned'].get(o, 0):.3f} |"
              for o in result["outcomes"]["oracle"]]
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        atomic_write(Path(a.out), json.dumps(result, indent=1) + "\n")
        atomic_write(Path(a.out).with_suffix(".md"), text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
