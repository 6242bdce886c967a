"""Which object instances a frame sees, with per-instance pixel statistics (SPEC 1 "success").

An instance is visible when at least ``min_pixels(size)`` pixels of the segmentation show it
and its nearest pixel lies within ``VISIBILITY_DISTANCE`` of the camera (Euclidean, along the
pixel's ray). Boxes are ``(x1, y1, x2, y2)`` in pixel-edge coordinates: ``x1, y1`` inclusive,
``x2, y2`` exclusive, so the box covers columns ``x1 .. x2-1`` and its width is ``x2 - x1``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pybullet as p

from acrg_bullet.config import CAMERA_HEIGHT, FOV_DEG, TARGET_CATEGORIES, VISIBILITY_DISTANCE
from acrg_bullet.sim.graph import StateGraph
from acrg_bullet.sim.grid import cell_xy
from acrg_bullet.sim.render import Frame, render, view_matrix
from acrg_bullet.sim.world import LoadedRoom

# At 300 x 300 about a 7 x 7 patch: a phone face-on at 1.5 m covers ~75 pixels, a light switch ~150.
MIN_VISIBLE_PIXELS_300 = 50
MIN_VISIBLE_PIXELS_FLOOR = 2  # never trust a single pixel (edge aliasing) at tiny resolutions
REFERENCE_SIZE = 300


def min_pixels(size: int) -> int:
    """Pixel threshold at a ``size`` x ``size`` frame: the 300 px one scaled by pixel area."""
    if size <= 0:
        raise ValueError(f"frame size {size!r}; expected a positive number of pixels")
    return max(MIN_VISIBLE_PIXELS_FLOOR, math.ceil(MIN_VISIBLE_PIXELS_300 * (size / REFERENCE_SIZE) ** 2))


@lru_cache(maxsize=16)
def ray_factors(height: int, width: int, fov_deg: float = FOV_DEG) -> np.ndarray:
    """Per pixel, ray length over axis depth: ``sqrt(1 + ((u-cx)/f)^2 + ((v-cy)/f)^2)``.

    Pinhole camera with a vertical field of view ``fov_deg`` and square pixels (PyBullet's
    ``computeProjectionMatrixFOV``), ``f = (height/2) / tan(fov/2)``, pixel centres at ``u + 0.5``.
    """
    f = (height / 2) / math.tan(math.radians(fov_deg) / 2)
    du = (np.arange(width) + 0.5 - width / 2) / f
    dv = (np.arange(height) + 0.5 - height / 2) / f
    out = np.sqrt(1.0 + du[None, :] ** 2 + dv[:, None] ** 2)
    out.setflags(write=False)
    return out


@dataclass(frozen=True)
class LabelStats:
    """Per-label statistics of one frame (arrays indexed by label; absent labels have 0 pixels,
    box ``(0, 0, 0, 0)``, NaN mean depth and infinite nearest distance)."""

    pixels: np.ndarray  # int64 [L]
    boxes: np.ndarray  # int32 [L, 4] x1, y1, x2, y2 (x2, y2 exclusive)
    mean_depth: np.ndarray  # float64 [L] metres along the optical axis
    nearest: np.ndarray  # float64 [L] metres from the camera, along the ray


def label_stats(labels: np.ndarray, depth: np.ndarray, n_labels: int, fov_deg: float = FOV_DEG) -> LabelStats:
    """Statistics of each label in ``0 .. n_labels-1`` of an ``(H, W)`` label image (-1 = none).

    Pixels with a non-finite depth count in ``pixels`` and ``boxes`` but not in the depth
    statistics (a label with only such pixels gets NaN mean depth and infinite nearest distance).
    """
    h, w = labels.shape
    if depth.shape != (h, w):
        raise ValueError(f"depth shape {depth.shape}; expected the label image's {(h, w)}")
    mask = labels >= 0
    lab = labels[mask].astype(np.int64)
    if lab.size and lab.max() >= n_labels:
        raise ValueError(f"label {int(lab.max())} >= n_labels {n_labels}")
    vs, us = np.nonzero(mask)  # row-major, the order of labels[mask]
    d = depth[mask].astype(np.float64)
    pixels = np.bincount(lab, minlength=n_labels)
    # TinyRenderer writes NaN depth on some edge-on faces: those pixels count, their depth not
    fin = np.isfinite(d)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_depth = (np.bincount(lab[fin], weights=d[fin], minlength=n_labels)
                      / np.bincount(lab[fin], minlength=n_labels))
    nearest = np.full(n_labels, np.inf)
    np.minimum.at(nearest, lab[fin], (d * ray_factors(h, w, fov_deg)[mask])[fin])
    rows = np.bincount(lab * h + vs, minlength=n_labels * h).reshape(n_labels, h) > 0
    cols = np.bincount(lab * w + us, minlength=n_labels * w).reshape(n_labels, w) > 0
    present = pixels > 0
    boxes = np.stack([cols.argmax(1), rows.argmax(1), w - cols[:, ::-1].argmax(1), h - rows[:, ::-1].argmax(1)], 1)
    boxes[~present] = 0
    return LabelStats(pixels, boxes.astype(np.int32), mean_depth, nearest)


@dataclass(frozen=True)
class InstanceView:
    """How one instance appears in a frame."""

    pixels: int
    box: tuple[int, int, int, int]  # x1, y1 inclusive; x2, y2 exclusive
    mean_depth: float
    nearest: float


def _label_image(seg: np.ndarray, lut: np.ndarray) -> np.ndarray:
    """Map body uids to labels through ``lut`` (index uid + 1; its first and last entries are -1,
    so background and uids beyond the table give -1)."""
    return lut[np.clip(seg.astype(np.int64) + 1, 0, len(lut) - 1)]


def _lookup(uid_to_instance: Mapping[int, str]) -> tuple[list[str], np.ndarray]:
    names = sorted(set(uid_to_instance.values()))
    col = {n: k for k, n in enumerate(names)}
    lut = np.full(max(uid_to_instance, default=-1) + 3, -1, dtype=np.int64)
    for uid, name in uid_to_instance.items():
        if uid < 0:
            raise ValueError(f"body uid {uid} for {name!r}; expected a PyBullet uid >= 0")
        lut[uid + 1] = col[name]
    return names, lut


def visible_instances(frame: Frame, uid_to_instance: Mapping[int, str], min_px: int | None = None,
                      max_distance: float = VISIBILITY_DISTANCE, fov_deg: float = FOV_DEG) -> dict[str, InstanceView]:
    """The visible instances of ``frame`` (name -> view), in name order.

    Args:
        frame: a rendered frame (``seg`` holds body uids, ``depth`` axis depth in metres).
        uid_to_instance: body uid -> instance id; bodies not listed (walls, floor) are ignored.
        min_px: pixel threshold; default :func:`min_pixels` of the frame's height.
        max_distance: the nearest pixel must be at most this far from the camera.
        fov_deg: the camera's field of view.
    """
    names, lut = _lookup(uid_to_instance)
    stats = label_stats(_label_image(frame.seg, lut), frame.depth, len(names), fov_deg)
    min_px = min_pixels(frame.seg.shape[0]) if min_px is None else min_px
    ok = (stats.pixels >= min_px) & (stats.nearest <= max_distance)
    return {names[k]: InstanceView(int(stats.pixels[k]), tuple(int(v) for v in stats.boxes[k]),
                                   float(stats.mean_depth[k]), float(stats.nearest[k]))
            for k in np.flatnonzero(ok)}


def instance_uids(room: LoadedRoom) -> dict[int, str]:
    """Body uid -> instance id of every non-structural body of a loaded room."""
    return {uid: name for name, uid in room.uids.items() if name not in room.structure}


@dataclass(frozen=True, eq=False)
class VisibilityTable:
    """Per state of a graph and per instance: pixel count, box, mean depth, nearest distance."""

    instances: tuple[str, ...]
    pixels: np.ndarray  # int32 [n_states, n_instances]
    boxes: np.ndarray  # int16 [n_states, n_instances, 4]
    mean_depth: np.ndarray  # float32, NaN where not seen
    nearest: np.ndarray  # float32, inf where not seen
    min_px: int
    max_distance: float = VISIBILITY_DISTANCE

    @property
    def visible(self) -> np.ndarray:
        """Visible flags, bool [n_states, n_instances]."""
        return (self.pixels >= self.min_px) & (self.nearest <= self.max_distance)

    def goals(self, instance_kind: Mapping[str, str],
              categories: Iterable[str] = TARGET_CATEGORIES) -> dict[str, np.ndarray]:
        """Per category with an instance here, the bool mask of states where one is visible."""
        vis = self.visible
        out = {}
        for cat in categories:
            cols = [k for k, name in enumerate(self.instances) if instance_kind.get(name) == cat]
            if cols:
                out[cat] = vis[:, cols].any(axis=1)
        return out


def render_state(room: LoadedRoom, state, size: int, renderer: int = p.ER_TINY_RENDERER) -> Frame:
    """The frame a state sees (camera at the cell, ``CAMERA_HEIGHT`` up)."""
    x, y = cell_xy((state[0], state[1]))
    return render(room.client, view_matrix(x, y, state[2], state[3], CAMERA_HEIGHT), size, renderer)


def room_visibility(room: LoadedRoom, graph: StateGraph, size: int, renderer: int = p.ER_TINY_RENDERER,
                    min_px: int | None = None, max_distance: float = VISIBILITY_DISTANCE) -> VisibilityTable:
    """Render every state of ``graph`` at ``size`` px and tabulate every instance's view."""
    names, lut = _lookup(instance_uids(room))
    n, m = graph.n_states, len(names)
    pixels = np.zeros((n, m), np.int32)
    boxes = np.zeros((n, m, 4), np.int16)
    mean_depth = np.full((n, m), np.nan, np.float32)
    nearest = np.full((n, m), np.inf, np.float32)
    for k, s in enumerate(graph.states):
        frame = render_state(room, s, size, renderer)
        st = label_stats(_label_image(frame.seg, lut), frame.depth, m)
        pixels[k], boxes[k], mean_depth[k], nearest[k] = st.pixels, st.boxes, st.mean_depth, st.nearest
    return VisibilityTable(tuple(names), pixels, boxes, mean_depth, nearest,
                           min_pixels(size) if min_px is None else min_px, max_distance)
