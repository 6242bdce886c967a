"""Whether a store's detections say which categories are in view: what ACRG's target node relies on.

Usage: ``python -m bench.probes.target_presence --stores sarpn-mini-4-centres [--preset mini] [--split val]
[--states 2048] [--scores 0.05,0.1,0.2,0.3,0.4,0.5]``.

ACRG's target node is the most confident row of the target's label (:func:`agents.methods.acrg.node_inputs`),
so one false row of that label, at any score the store kept, gives the agent a target to walk to. For each
score threshold this counts, over every (state, category) pair of a fixed sample of states, a category as
predicted present when a row of its label scores at least the threshold, and as truly present when an instance
of it is visible by the task's rule (the caches' objects, as ``pretrain detector`` counts them). Printed: the
machine, then per store and threshold the precision, recall and F1 of presence, and the rows per state.
"""

from __future__ import annotations

import argparse

import numpy as np

from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.data import fixed_sample
from agents.perception.detect import N_CATEGORIES
from agents.perception.detr.training import DetectionSamples
from bench.common import machine


def presence(scores: np.ndarray, labels: np.ndarray, threshold: float) -> np.ndarray:
    """A [n, 22] bool array: a row of category c (label c + 1) scores at least ``threshold``."""
    kept = scores >= threshold
    out = np.zeros((len(scores), N_CATEGORIES), dtype=bool)
    for c in range(N_CATEGORIES):
        out[:, c] = ((labels == c + 1) & kept).any(1)
    return out


def truth_presence(truth: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """A [n, 22] bool array: an instance of category c is visible in the state."""
    out = np.zeros((len(truth), N_CATEGORIES), dtype=bool)
    for i, (labels, _) in enumerate(truth):
        out[i, np.asarray(labels, dtype=np.int64) - 1] = True
    return out


def counts(pred: np.ndarray, true: np.ndarray) -> dict[str, float]:
    """Precision, recall and F1 of ``pred`` against ``true`` over every pair."""
    tp, fp, fn = int((pred & true).sum()), int((pred & ~true).sum()), int((~pred & true).sum())
    precision = tp / (tp + fp) if tp + fp else float("nan")
    recall = tp / (tp + fn) if tp + fn else float("nan")
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {"precision": precision, "recall": recall, "F1": f1}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stores", required=True, help="feature stores, comma-separated")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--split", default="val")
    p.add_argument("--states", type=int, default=2048, help="a fixed, seeded sample of states (0: all)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scores", default="0.05,0.1,0.2,0.3,0.4,0.5", help="score thresholds, comma-separated")
    a = p.parse_args()
    preset = get_preset(a.preset)
    root = data_dir(a.data_dir) / preset.name
    print(machine())
    for store in a.stores.split(","):
        samples = DetectionSamples(preset, root, a.split, store)
        ks = np.arange(len(samples)) if a.states <= 0 else fixed_sample(len(samples), a.states, a.seed)
        scores, labels, _ = samples.stored_detections(ks)
        true = truth_presence(samples.truth(ks))
        print(f"{store} {a.split}: {len(ks)} states, {true.sum()} (state, category) pairs in view, "
              f"{true.mean(0).max():.3f} the most frequent category's rate")
        for t in (float(x) for x in a.scores.split(",")):
            c = counts(presence(scores, labels, t), true)
            rows = float(((scores >= t) & (labels >= 1) & (labels <= N_CATEGORIES)).sum(1).mean())
            print(f"  score >= {t:.2f}: precision {c['precision']:.3f}  recall {c['recall']:.3f}  "
                  f"F1 {c['F1']:.3f}  rows per state {rows:.1f}", flush=True)
        samples.close()


if __name__ == "__main__":
    main()
