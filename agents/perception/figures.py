"""The figures of ``pretrain``: RGB, ground-truth depth, SARPN's prediction and its error, per state; and the
centre head's boxes against the true ones."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def depth_figure(rgb: np.ndarray, gt: np.ndarray, pred: np.ndarray, path: Path, title: str = "") -> Path:
    """Write one row per state: RGB, ground truth, prediction (one colour scale per row) and |error|.

    Args:
        rgb: uint8 [n,S,S,3] frames.
        gt: float [n,S,S] ground-truth depth, metres.
        pred: float [n,S,S] predicted depth, metres.
        path: PNG to write.
        title: the figure's title.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(rgb)
    fig, axes = plt.subplots(n, 4, figsize=(10, 2.5 * n), squeeze=False)
    for i in range(n):
        hi = float(max(gt[i].max(), pred[i].max()))
        err = np.abs(pred[i] - gt[i])
        rel = float((err[gt[i] > 0] / gt[i][gt[i] > 0]).mean())
        panels = [(rgb[i], None, "RGB"), (gt[i], (0, hi), "ground truth (m)"), (pred[i], (0, hi), "SARPN (m)"),
                  (err, (0, max(float(err.max()), 1e-3)), f"|error|, AbsRel {rel:.3f}")]
        for ax, (img, lim, name) in zip(axes[i], panels):
            im = ax.imshow(img, cmap=None if lim is None else ("magma" if name.startswith("|") else "viridis"),
                           vmin=None if lim is None else lim[0], vmax=None if lim is None else lim[1])
            if lim is not None:
                fig.colorbar(im, ax=ax, fraction=0.046, pad=0.02)
            ax.set_title(name, fontsize=8)
            ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def box_figure(rgb: np.ndarray, truth: list[tuple[np.ndarray, np.ndarray]],
               predicted: list[tuple[np.ndarray, np.ndarray, np.ndarray]], path: Path, title: str = "",
               min_score: float = 0.3, columns: int = 4) -> Path:
    """Predicted boxes against true ones on frames: true boxes green, detections above ``min_score`` orange with
    their label and confidence.

    Args:
        rgb: uint8 [n,S,S,3] frames.
        truth: per frame (labels 1..22, boxes xyxy in [0, 1]).
        predicted: per frame (scores [k], labels [k] 1..22, boxes [k, 4] xyxy in [0, 1]).
        path: PNG to write.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    from acrg_bullet.config import TARGET_CATEGORIES

    n = len(rgb)
    rows = -(-n // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3 * columns, 3 * rows), squeeze=False)
    for ax in axes.flat:
        ax.axis("off")
    for i, ax in enumerate(axes.flat[:n]):
        s = rgb[i].shape[0]
        ax.imshow(rgb[i])
        for x1, y1, x2, y2 in np.asarray(truth[i][1]).reshape(-1, 4) * s:
            ax.add_patch(Rectangle((x1, y1), x2 - x1, y2 - y1, fill=False, ec="lime", lw=1.2))
        scores, labels, boxes = predicted[i]
        for sc, lab, (x1, y1, x2, y2) in zip(scores, labels, np.asarray(boxes).reshape(-1, 4) * s):
            if sc < min_score:
                continue
            ax.add_patch(Rectangle((x1, y1), x2 - x1, y2 - y1, fill=False, ec="orange", lw=1.0, ls="--"))
            ax.text(x1, y1, f"{TARGET_CATEGORIES[int(lab) - 1]} {sc:.2f}", fontsize=5, color="orange", va="bottom")
        ax.set_title(f"{len(truth[i][0])} true, {int((scores >= min_score).sum())} detected", fontsize=7)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
