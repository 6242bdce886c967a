"""Scores of a :class:`~.perception_net.PerceptionNet` on a split's states: depth metrics, the centre head's mAP,
the presence head's mAP and linear probes of layer4; the mean-depth baseline; the depth table.

``pretrain`` selects on val and reports on test with them; ``zoo add`` measures a SARPN entry with :func:`evaluate`.
"""

from __future__ import annotations

import numpy as np
import torch

from agents.perception.centres import decode_centres
from agents.perception.coco import detection_map
from agents.perception.data import PerceptionSamples
from agents.perception.depth_baselines import MeanDepth
from agents.perception.depth_metrics import DepthMetrics
from agents.perception.perception_net import PerceptionNet, finest, to_input
from agents.runtime.precision import autocast


@torch.no_grad()
def evaluate(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
             bf16: str, batch: int = 32) -> dict[str, dict]:
    """One pass of ``net`` over samples ``ks``, scoring each head it has.

    Returns:
        ``depth``: depth metrics at the frame size (:class:`DepthMetrics`), when ``net`` decodes depth;
        ``centres``: COCO mAP of the object-centre head's own detections (:func:`~.centres.decode_centres`),
        how well layer4 holds the boxes, when it has that head (``samples`` made with ``objects``).
    """
    if net.depth is None and net.centres is None:
        return {}  # nothing to score: no pass
    net.eval()
    depth = DepthMetrics() if net.depth is not None else None
    parts, truth = [], []
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        with autocast(device, bf16):
            depths, _, levels = net(net.prepare(to_input(b.rgb, device)))
            heads = net.centres(levels) if net.centres is not None else None
        if depth is not None:
            depth.update(finest(depths, samples.size).cpu(), torch.from_numpy(b.depth))
        if heads is not None:
            parts.append([x.cpu().numpy() for x in decode_centres(*heads)])
            truth += b.objects
    net.train()
    result = {}
    if depth is not None:
        result["depth"] = depth.compute()
    if parts:
        result["centres"] = detection_map(truth, *(np.concatenate(p) for p in zip(*parts)))
    return result


@torch.no_grad()
def predict_states(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
                   bf16: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rgb, ground-truth depth, predicted depth at the frame size) of samples ``ks``, for figures."""
    net.eval()
    b = samples.get(ks)
    with autocast(device, bf16):
        depths, _, _ = net(net.prepare(to_input(b.rgb, device)))
    net.train()
    return b.rgb, b.depth, finest(depths, samples.size).cpu().numpy()


@torch.no_grad()
def predict_boxes(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device, bf16: str
                  ) -> tuple[np.ndarray, list, list]:
    """(rgb, true objects, the centre head's decoded detections per state) of samples ``ks``, for figures."""
    net.eval()
    b = samples.get(ks)
    with autocast(device, bf16):
        _, _, levels = net(net.prepare(to_input(b.rgb, device)))
        heads = net.centres(levels)
    net.train()
    scores, labels, boxes = (x.cpu().numpy() for x in decode_centres(*heads))
    return b.rgb, b.objects, list(zip(scores, labels, boxes))


@torch.no_grad()
def evaluate_mean(mean: MeanDepth, samples: PerceptionSamples, ks: np.ndarray, batch: int = 64) -> dict[str, float]:
    m = DepthMetrics()
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        m.update(mean.predict(len(b.depth))[:, 0], torch.from_numpy(b.depth))
    return m.compute()


@torch.no_grad()
def pooled_features(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
                    bf16: str, batch: int = 32) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(pooled layer4 [n,C], presence probabilities [n,22], presence labels [n,22]) of samples ``ks``."""
    net.eval()
    feats, probs, labels = [], [], []
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        with autocast(device, bf16):
            _, logits, levels = net(net.prepare(to_input(b.rgb, device)))
        feats.append(levels[-1].float().mean((2, 3)).cpu().numpy())
        probs.append(torch.sigmoid(logits.float()).cpu().numpy())
        labels.append(b.presence)
    net.train()
    return np.concatenate(feats), np.concatenate(probs), np.concatenate(labels)


def backbone_probes(net: PerceptionNet, train: PerceptionSamples, test: PerceptionSamples, ks_train: np.ndarray,
                    ks_test: np.ndarray, device: torch.device, bf16: str) -> dict[str, float]:
    """The backbone's probes on test rooms: the presence head's multi-label mAP, and linear probes.

    The linear probes are one logistic regression per category on the pooled layer4 feature,
    fitted on train-room states and scored on test-room states: does the frame show the
    category (the target-visible bit of a navigation step)? Balanced accuracy, averaged over the
    categories with both labels in both sets. scikit-learn supplies the average precision and the
    logistic regression (well-kept reference implementations).
    """
    from sklearn.linear_model import LogisticRegression
    from sklearn.metrics import average_precision_score, balanced_accuracy_score

    f_tr, _, y_tr = pooled_features(net, train, ks_train, device, bf16)
    f_te, p_te, y_te = pooled_features(net, test, ks_test, device, bf16)
    aps, accs = [], []
    mu, sd = f_tr.mean(0), f_tr.std(0) + 1e-6
    for c in range(y_te.shape[1]):
        if 0 < y_te[:, c].sum() < len(y_te):
            aps.append(average_precision_score(y_te[:, c], p_te[:, c]))
        if 0 < y_tr[:, c].sum() < len(y_tr) and 0 < y_te[:, c].sum() < len(y_te):
            clf = LogisticRegression(max_iter=500, C=1.0).fit((f_tr - mu) / sd, y_tr[:, c])
            accs.append(balanced_accuracy_score(y_te[:, c], clf.predict((f_te - mu) / sd)))
    return {"presence_map": float(np.mean(aps)) if aps else float("nan"), "presence_categories": len(aps),
            "probe_balanced_accuracy": float(np.mean(accs)) if accs else float("nan"), "probe_categories": len(accs)}


def format_table(results: dict[str, dict]) -> str:
    """The depth metric table of some runs (``metrics.json`` dicts by model name), as Markdown."""
    cols = ("AbsRel", "RMSE", "log10", "delta1", "delta2", "delta3", "edge_f1")
    lines = ["| model | " + " | ".join(cols) + " |", "|---|" + "---:|" * len(cols)]
    rows = []
    for name, r in results.items():
        if "depth" in r:
            rows.append((name, r["depth"]))
    means = [r["mean_depth_baseline"] for r in results.values() if "mean_depth_baseline" in r]
    if means:
        rows.append(("mean depth", means[0]))
    for name, m in rows:
        lines.append(f"| {name} | " + " | ".join(f"{m.get(c, float('nan')):.3f}" for c in cols) + " |")
    return "\n".join(lines)
