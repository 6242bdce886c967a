"""The depth figure of ``pretrain``: RGB, ground-truth depth, SARPN's prediction and its error, per state."""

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
