"""COCO's box detection metrics by ``pycocotools`` (its reference evaluation), for every detector here.

The ground truth and the detections are in the 300 px frame of :data:`~.detect.BOX_FRAME`, whatever
the cache's frame size, so that COCO's object-size ranges (small < 32^2, medium < 96^2) mean the same
in every preset.
"""

from __future__ import annotations

import contextlib
import io
from collections.abc import Sequence

import numpy as np

from acrg_bullet.config import TARGET_CATEGORIES
from agents.perception.detect import BOX_FRAME, NO_OBJECT


def detection_map(truth: Sequence[tuple[np.ndarray, np.ndarray]], scores: np.ndarray, labels: np.ndarray,
                  boxes: np.ndarray) -> dict:
    """mAP@0.5:0.95, mAP@0.5 and @0.75 and recall@100, overall, per category and by COCO's object sizes
    (``by_area``: mAP and object count).

    ``truth``: per image (labels 1..22, boxes xyxy in [0, 1]). ``scores``, ``labels`` and ``boxes``
    (xyxy in [0, 1]): ``[n, Q]`` detections per image, each of its best real class (1..22) with that
    class's probability (DETR's post-processing); COCO keeps the 100 best per image. Rows labelled no
    object (23: a store's padding, or a stored query whose no-object class won) are not detections.
    """
    from pycocotools.coco import COCO
    from pycocotools.cocoeval import COCOeval

    images, annotations, dets = [], [], []
    for i, (truth_labels, truth_boxes) in enumerate(truth):
        images.append({"id": i, "width": BOX_FRAME, "height": BOX_FRAME})
        for lab, (x1, y1, x2, y2) in zip(truth_labels, np.asarray(truth_boxes, np.float64) * BOX_FRAME):
            annotations.append({"id": len(annotations) + 1, "image_id": i, "category_id": int(lab), "iscrowd": 0,
                                "bbox": [float(x1), float(y1), float(x2 - x1), float(y2 - y1)],
                                "area": float((x2 - x1) * (y2 - y1))})
        b = boxes[i] * BOX_FRAME
        for q in range(len(b)):
            if labels[i, q] == NO_OBJECT:
                continue
            x1, y1, x2, y2 = b[q]
            dets.append({"image_id": i, "category_id": int(labels[i, q]), "score": float(scores[i, q]),
                         "bbox": [float(x1), float(y1), float(x2 - x1), float(y2 - y1)]})
    categories = [{"id": c + 1, "name": n} for c, n in enumerate(TARGET_CATEGORIES)]
    with contextlib.redirect_stdout(io.StringIO()):  # pycocotools prints its progress
        gt = COCO()
        gt.dataset = {"images": images, "annotations": annotations, "categories": categories}
        gt.createIndex()
        dt = gt.loadRes(dets) if dets else COCO()
        ev = COCOeval(gt, dt, "bbox")
        ev.evaluate()
        ev.accumulate()
        ev.summarize()
    precision = ev.eval["precision"]  # [iou thresholds, recall points, categories, areas, max dets]
    per_cat = {}
    for c, name in enumerate(TARGET_CATEGORIES):
        p = precision[:, :, c, 0, -1]
        if (p > -1).any():  # categories with objects in these states
            per_cat[name] = {"mAP": float(np.mean(p[p > -1])), "AP50": float(np.mean(p[0][p[0] > -1])),
                             "objects": sum(a["category_id"] == c + 1 for a in annotations)}
    areas = np.array([a["area"] for a in annotations])
    by_area = {}  # COCO's own size ranges (small < 32^2 <= medium < 96^2 <= large), its stats 3..5, in order
    for j, (name, (lo, hi)) in enumerate(zip(ev.params.areaRngLbl[1:], ev.params.areaRng[1:])):
        ap = float(ev.stats[3 + j])
        by_area[name] = {"mAP": ap if ap >= 0 else None, "objects": int(((areas >= lo) & (areas < hi)).sum())}
    return {"mAP": float(ev.stats[0]), "AP50": float(ev.stats[1]), "AP75": float(ev.stats[2]),
            "AR100": float(ev.stats[8]), "by_area": by_area, "objects": len(annotations), "states": len(images),
            "per_category": per_cat}
