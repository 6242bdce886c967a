"""The comparison's numbers: SR / SPL per L_opt bucket over repeats, bootstrap intervals, the paper's tables.

One method's repeats (separate training seeds, the same fixed episodes) are reduced by
:func:`aggregate`: per bucket the mean and variance over the repeats of SR and SPL, and a
bootstrap 95 % interval over episodes (``scipy.stats.bootstrap``, percentile method, seeded) of
each episode's value averaged over the repeats, so that the interval says how much the episode
sample alone moves the number. :func:`markdown` lays the result out as the paper's Table I (all,
L_opt >= 5) and Table II (L_opt >= 10 .. 25), in percent for SR as the paper prints it, with the
paper's published numbers beside ours.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.outcomes import NEAR_MOVES, OUTCOMES

BUCKETS = (1, 5, 10, 15, 20, 25)  # "all", then L_opt >= 5 .. 25
BUCKET_KEYS = tuple(Summary().table(BUCKETS))  # the keys Summary.table names them by
TABLE_I, TABLE_II = ("all", "L>=5"), ("L>=10", "L>=15", "L>=20", "L>=25")

# The paper's Table I and II (SR in percent, SPL as a fraction; variance over 5 repeats in brackets there)
PAPER: dict[str, dict[str, tuple[float, float]]] = {
    "random": {"all": (8.0, 0.036), "L>=5": (0.3, 0.001)},
    "org": {"all": (65.3, 0.375), "L>=5": (54.8, 0.361), "L>=10": (34.6, 0.229), "L>=15": (12.37, 0.084),
            "L>=20": (6.15, 0.040), "L>=25": (0.0, 0.0)},
    "vtnet": {"all": (72.2, 0.449), "L>=5": (63.4, 0.440), "L>=10": (44.21, 0.277), "L>=15": (17.92, 0.103),
              "L>=20": (6.18, 0.038), "L>=25": (2.40, 0.014)},
    "acrg": {"all": (77.6, 0.439), "L>=5": (71.0, 0.423), "L>=10": (55.8, 0.351), "L>=15": (32.3, 0.203),
             "L>=20": (21.2, 0.141), "L>=25": (9.33, 0.067)},
}
LABELS = {"random": "Random", "bc": "bc (reactive, ours)", "bc-rnn": "bc-rnn (recurrent, ours)", "org": "ORG",
          "vtnet": "VTNet", "acrg": "ACRG"}


def based(name: str, base: str) -> str:
    """The row name of ``name`` (a method or ``acrg-<variant>``) trained with base recipe ``base``, in a table that
    shows several bases: ``acrg[paper]``."""
    return f"{name}[{base}]"


def row_name(row: str) -> str:
    """The method (variant) of a row name: ``acrg[paper]`` -> ``acrg``; a plain name is its own."""
    return row.split("[", 1)[0]


def row_label(row: str) -> str:
    """A row's label in the tables: ``ACRG``, or ``ACRG, paper recipe`` for a :func:`based` row."""
    name, _, base = row.partition("[")
    label = LABELS.get(name, name)
    return f"{label}, {base.rstrip(']')} recipe" if base else label


def _values(summary: Summary, bucket: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    rs = [r for r in summary.results if r.l_opt >= bucket]
    ids = np.array([r.episode_id for r in rs])
    return {"SR": (ids, np.array([r.success for r in rs], float)), "SPL": (ids, np.array([r.spl for r in rs], float))}


def bootstrap_interval(values: np.ndarray, seed: int = 0, resamples: int = 2000) -> tuple[float, float] | None:
    """95 % percentile-bootstrap interval of the mean of ``values`` (None for fewer than 2 values)."""
    from scipy.stats import bootstrap

    if len(values) < 2:
        return None
    if np.all(values == values[0]):
        return float(values[0]), float(values[0])
    res = bootstrap((values,), np.mean, n_resamples=resamples, confidence_level=0.95, method="percentile",
                    random_state=np.random.default_rng(seed))
    return float(res.confidence_interval.low), float(res.confidence_interval.high)


def aggregate(repeats: Sequence[Summary], seed: int = 0) -> dict[str, dict]:
    """Per bucket key: ``n`` episodes, and for SR and SPL the ``mean`` and ``var`` over repeats, ``per_repeat``
    values and the bootstrap ``ci95`` over episodes (None where a bucket is empty).

    Raises:
        ValueError: no repeats, or repeats evaluated on different episodes.
    """
    if not repeats:
        raise ValueError("no repeats to aggregate")
    ids = [tuple(r.episode_id for r in s.results) for s in repeats]
    if any(i != ids[0] for i in ids):
        raise ValueError("the repeats were evaluated on different episodes; expected one fixed episode set")
    out: dict[str, dict] = {}
    for bucket, key in zip(BUCKETS, BUCKET_KEYS):
        per = [_values(s, bucket) for s in repeats]
        n = len(per[0]["SR"][1])
        row: dict = {"n": n}
        for metric in ("SR", "SPL"):
            if n == 0:
                row[metric] = {"mean": None, "var": None, "per_repeat": [], "ci95": None}
                continue
            stack = np.stack([p[metric][1] for p in per])  # [repeats, episodes]
            means = stack.mean(1)
            row[metric] = {"mean": float(means.mean()), "var": float(means.var(ddof=1)) if len(means) > 1 else 0.0,
                           "per_repeat": means.tolist(), "ci95": bootstrap_interval(stack.mean(0), seed)}
        out[key] = row
    return out


def _cell(row: Mapping | None, metric: str) -> str:
    if row is None or row[metric]["mean"] is None:
        return "-"
    m = row[metric]
    scale, digits = (100, 1) if metric == "SR" else (1, 3)
    text = f"{scale * m['mean']:.{digits}f}"
    if m.get("per_repeat") and len(m["per_repeat"]) > 1:
        text += f" ({scale * scale * m['var'] if metric == 'SR' else m['var']:.{digits}f})"
    if m.get("ci95"):
        lo, hi = m["ci95"]
        text += f" [{scale * lo:.{digits}f}, {scale * hi:.{digits}f}]"
    return text


def _paper(method: str, key: str, metric: str) -> str:
    v = PAPER.get(row_name(method), {}).get(key)
    if v is None:
        return "-"
    return f"{v[0]:.1f}" if metric == "SR" else f"{v[1]:.3f}"


def markdown(results: Mapping[str, Mapping[str, dict]], caption: str) -> str:
    """Table I and Table II of ``results`` (method -> :func:`aggregate` output) with the paper's numbers.

    Cells: mean over repeats (variance over repeats, SR in percent squared) [bootstrap 95 % interval].
    """
    lines = [f"**Table I.** {caption}", "",
             "| Method | SR all | SR all (paper) | SPL all | SPL all (paper) | SR L>=5 | SR L>=5 (paper) "
             "| SPL L>=5 | SPL L>=5 (paper) | episodes | repeats |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for method, agg in results.items():
        cells = []
        for key in TABLE_I:
            for metric in ("SR", "SPL"):
                cells += [_cell(agg.get(key), metric), _paper(method, key, metric)]
        repeats = len(agg["all"]["SR"]["per_repeat"])
        lines.append(f"| {row_label(method)} | " + " | ".join(cells) + f" | {agg['all']['n']} | {repeats} |")
    lines += ["", f"**Table II.** {caption}", "",
              "| Method | " + " | ".join(f"{m} {k} | {m} {k} (paper)" for k in TABLE_II for m in ("SR", "SPL"))
              + " |", "|---|" + "---|" * (4 * len(TABLE_II))]
    for method, agg in results.items():
        cells = []
        for key in TABLE_II:
            for metric in ("SR", "SPL"):
                cells += [_cell(agg.get(key), metric), _paper(method, key, metric)]
        lines.append(f"| {row_label(method)} | " + " | ".join(cells) + " |")
    counts = ", ".join(f"{k}: {next(iter(results.values()))[k]['n']}" for k in BUCKET_KEYS) if results else ""
    lines += ["", f"Episodes per bucket: {counts}. SR in percent, SPL as a fraction; the paper's columns are its "
              "AI2-THOR numbers (Tables I and II), printed for reference, not a like-for-like comparison."]
    return "\n".join(lines) + "\n"


OUTCOME_LABELS = dict(zip(OUTCOMES, ("success", f"Done near (<= {NEAR_MOVES} moves)", "Done far, target in view",
                                     "Done far, target not in view", "step limit")))
"""Column titles of :func:`outcome_markdown`, keyed by :data:`acrg_bullet.task.outcomes.OUTCOMES`."""


def mean_outcomes(repeats: Sequence[Mapping[str, float]]) -> dict[str, float]:
    """The repeats' outcome fractions (:func:`~acrg_bullet.task.outcomes.outcome_fractions`), averaged."""
    if not repeats:
        raise ValueError("no repeats to average")
    out = {k: float(np.mean([r[k] for r in repeats])) for k in OUTCOMES}
    return {**out, "n": int(repeats[0]["n"]), "repeats": len(repeats)}


def outcome_markdown(outcomes: Mapping[str, Mapping[str, float]], caption: str) -> str:
    """How the episodes ended, per method: percent of episodes in each outcome (mean over repeats)."""
    lines = [f"**How the episodes end.** {caption}", "",
             "| Method | " + " | ".join(OUTCOME_LABELS.values()) + " | episodes |",
             "|---|" + "---|" * (len(OUTCOME_LABELS) + 1)]
    for method, row in outcomes.items():
        lines.append(f"| {row_label(method)} | "
                     + " | ".join(f"{100 * row[k]:.1f}" for k in OUTCOME_LABELS) + f" | {row['n']} |")
    lines += ["", f"Percent of episodes. A wrong Done is near when a success state is at most {NEAR_MOVES} moves away; "
              "otherwise the target is in view or not in its last frame (`acrg_bullet/task/outcomes.py`)."]
    return "\n".join(lines) + "\n"


def sr_ratio(row: Mapping | None, ref: Mapping | None) -> str:
    """The ratio of two rows' mean SR (all episodes), e.g. a learned store's against the oracle's; ``-`` if
    either is missing or the reference is 0."""
    if not row or not ref or row["all"]["SR"]["mean"] is None or not ref["all"]["SR"]["mean"]:
        return "-"
    return f"{row['all']['SR']['mean'] / ref['all']['SR']['mean']:.2f}"


def perception_markdown(records: Mapping[str, Mapping], caption: str) -> str:
    """Methods (rows) under each feature store (columns): SR all and SPL all, the detection issue's table.

    ``records``: store name -> that store's ``compare.json`` record (its ``results``). A method missing
    under a store is ``-``. Cells as in :func:`markdown`.
    """
    stores = list(records)
    methods = list(dict.fromkeys(m for r in records.values() for m in r["results"]))
    ref = stores[0]
    lines = [f"**Perception.** {caption}", "",
             "| Method | " + " | ".join(f"SR all, {s} | SPL all, {s}" for s in stores)
             + "".join(f" | SR {s} / {ref}" for s in stores[1:]) + " |",
             "|---|" + "---|" * (3 * len(stores) - 1)]
    for method in methods:
        cells = []
        for s in stores:
            row = records[s]["results"].get(method, {}).get("all")
            cells += [_cell(row, "SR"), _cell(row, "SPL")]
        cells += [sr_ratio(records[s]["results"].get(method), records[ref]["results"].get(method))
                  for s in stores[1:]]
        lines.append(f"| {row_label(method)} | " + " | ".join(cells) + " |")
    lines += ["", "SR in percent, SPL as a fraction: mean over repeats (variance) [bootstrap 95 % interval]; "
              f"SR s / {ref}: the ratio of the mean SRs; each store's own tables are in its folder."]
    return "\n".join(lines) + "\n"
