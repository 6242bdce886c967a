"""Which object instances a frame sees, with per-instance pixel statistics (SPEC 1 "success").

Instances are a room's non-structural bodies; their index order is :func:`instance_ids` (sorted).
One lookup table (:func:`instance_lut`) maps the body uids of a segmentation mask to instance
indices, for :func:`instance_mask` (a room's frame) and :func:`visible_instances` (any mapping).

An instance is visible when at least ``min_pixels(size)`` pixels of the segmentation show it
and its nearest pixel lies within ``VISIBILITY_DISTANCE`` of the camera (Euclidean, along the
pixel's ray). Boxes are ``(x1, y1, x2, y2)`` in pixel-edge coordinates: ``x1, y1`` inclusive,
``x2, y2`` exclusive, so the box covers columns ``x1 .. x2-1`` and its width is ``x2 - x1``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from acrg_bullet.config import FOV_DEG, TARGET_CATEGORIES, VISIBILITY_DISTANCE
from acrg_bullet.sim.render import BadFrameError, Frame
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
    at = np.flatnonzero(labels >= 0)  # row-major, as labels[mask] would be
    lab = labels.ravel()[at].astype(np.int64)
    if lab.size and lab.max() >= n_labels:
        raise ValueError(f"label {int(lab.max())} >= n_labels {n_labels}")
    vs, us = np.divmod(at, w)
    d = depth.ravel()[at].astype(np.float64)
    pixels = np.bincount(lab, minlength=n_labels)
    dist = d * ray_factors(h, w, fov_deg).ravel()[at]
    # TinyRenderer writes NaN depth on some edge-on faces: those pixels count, their depth not. The
    # cache and the env pass millimetre depth, always finite: then no pixel needs leaving out
    lab_f = lab
    fin = np.isfinite(d)
    if not fin.all():
        lab_f, d, dist = lab[fin], d[fin], dist[fin]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_depth = (np.bincount(lab_f, weights=d, minlength=n_labels)
                      / (pixels if lab_f is lab else np.bincount(lab_f, minlength=n_labels)))
    nearest = np.full(n_labels, np.inf)
    np.minimum.at(nearest, lab_f, dist)
    rows = np.bincount(lab * h + vs, minlength=n_labels * h).reshape(n_labels, h) > 0
    cols = np.bincount(lab * w + us, minlength=n_labels * w).reshape(n_labels, w) > 0
    present = pixels > 0
    boxes = np.stack([cols.argmax(1), rows.argmax(1), w - cols[:, ::-1].argmax(1), h - rows[:, ::-1].argmax(1)], 1)
    boxes[~present] = 0
    return LabelStats(pixels, boxes.astype(np.int32), mean_depth, nearest)


# --- instance masks -----------------------------------------------------------------------------

def instance_uids(room: LoadedRoom) -> dict[int, str]:
    """Body uid -> instance id of every non-structural body of a loaded room."""
    return {uid: name for name, uid in room.uids.items() if name not in room.structure}


def instance_ids(room: LoadedRoom) -> list[str]:
    """The room's non-structural body ids, sorted: index ``k`` of an instance mask names ``ids[k]``."""
    return sorted(instance_uids(room).values())


def instance_lut(uid_to_instance: Mapping[int, str], ids: Sequence[str] | None = None) -> np.ndarray:
    """The lookup table ``lut[uid + 1]`` -> index of the uid's instance in ``ids`` (int16).

    Args:
        uid_to_instance: body uid -> instance id; bodies not listed (walls, floor) map to -1.
        ids: instance ids in index order; default the sorted ids of ``uid_to_instance``.

    Its first entry (background, uid -1) and its last are -1, so :func:`label_image` can clip
    any uid beyond the table onto -1.
    """
    ids = sorted(set(uid_to_instance.values())) if ids is None else ids
    col = {name: k for k, name in enumerate(ids)}
    missing = sorted(set(ids) - set(uid_to_instance.values()))
    if missing:
        raise ValueError(f"instance ids {missing[:5]} have no body uid here")
    lut = np.full(max(uid_to_instance, default=-1) + 3, -1, dtype=np.int16)
    for uid, name in uid_to_instance.items():
        if uid < 0:
            raise ValueError(f"body uid {uid} for {name!r}; expected a PyBullet uid >= 0")
        lut[uid + 1] = col.get(name, -1)
    return lut


def label_image(seg: np.ndarray, lut: np.ndarray) -> np.ndarray:
    """Map a mask of body uids (-1 for background) to labels through ``lut`` (:func:`instance_lut`)."""
    return lut[np.clip(seg.astype(np.int64) + 1, 0, len(lut) - 1)]


class InstanceLabels:
    """The uid -> instance index table of a loaded room, made once for all its frames.

    Args:
        room: the ``LoadedRoom`` whose frames are labelled.
        ids: instance ids in index order; default :func:`instance_ids` (sorted).
    """

    def __init__(self, room: LoadedRoom, ids: Sequence[str] | None = None):
        self.ids = list(instance_ids(room) if ids is None else ids)
        self.lut = instance_lut(instance_uids(room), self.ids)
        self.top = max(room.uids.values())

    def mask(self, seg: np.ndarray) -> np.ndarray:
        """:func:`instance_mask` of ``seg`` (:class:`BadFrameError` for uids that are no body of the room)."""
        if seg.size and (seg.min() < -1 or seg.max() > self.top):
            raise BadFrameError(f"segmentation ids in [{seg.min()}, {seg.max()}] outside the room's uids "
                                f"[-1, {self.top}]")
        return label_image(seg, self.lut)

    def stats(self, frame: Frame, depth: np.ndarray | None = None, fov_deg: float = FOV_DEG) -> LabelStats:
        """:func:`instance_stats` of ``frame`` (``depth``: what to measure on, default ``frame.depth``)."""
        depth = frame.depth if depth is None else depth
        return label_stats(self.mask(frame.seg), depth, len(self.ids), fov_deg)


def instance_mask(seg: np.ndarray, room: LoadedRoom, ids: Sequence[str] | None = None) -> np.ndarray:
    """Map a mask of PyBullet uids (``Frame.seg``) to instance indices into ``ids`` (int16).

    Args:
        seg: int array of body uids, -1 for background.
        room: the ``LoadedRoom`` the uids belong to.
        ids: instance ids in index order; default :func:`instance_ids` (sorted).

    Returns:
        int16 array shaped like ``seg``: the index of the instance, -1 for structure (floor,
        ceiling, walls) and background.

    Raises:
        BadFrameError: ``seg`` holds uids that are no body of the room.
    """
    return InstanceLabels(room, ids).mask(seg)


def instance_stats(frame: Frame, room: LoadedRoom, ids: Sequence[str], depth: np.ndarray | None = None,
                   fov_deg: float = FOV_DEG) -> LabelStats:
    """Statistics of every instance of ``ids`` in a frame of ``room`` (row ``k`` is ``ids[k]``).

    Args:
        frame: the rendered frame.
        room: the room it shows.
        ids: instance ids in index order.
        depth: the depth to measure on, default ``frame.depth`` (the cache passes the depth it
            stores, rounded to millimetres, so that live and cached detections agree).
        fov_deg: the camera's field of view.

    For many frames of one room, :class:`InstanceLabels` makes the uid table once.
    """
    return InstanceLabels(room, ids).stats(frame, depth, fov_deg)


# --- what a frame sees ---------------------------------------------------------------------------

def is_visible(pixels: np.ndarray, nearest: np.ndarray, min_px: int,
               max_distance: float = VISIBILITY_DISTANCE) -> np.ndarray:
    """The visibility rule on per-instance statistics: enough pixels, and the nearest one close enough."""
    return (np.asarray(pixels) >= min_px) & (np.asarray(nearest) <= max_distance)


@dataclass(frozen=True)
class InstanceView:
    """How one instance appears in a frame."""

    pixels: int
    box: tuple[int, int, int, int]  # x1, y1 inclusive; x2, y2 exclusive
    mean_depth: float
    nearest: float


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
    names = sorted(set(uid_to_instance.values()))
    stats = label_stats(label_image(frame.seg, instance_lut(uid_to_instance, names)), frame.depth, len(names),
                        fov_deg)
    min_px = min_pixels(frame.seg.shape[0]) if min_px is None else min_px
    ok = is_visible(stats.pixels, stats.nearest, min_px, max_distance)
    return {names[k]: InstanceView(int(stats.pixels[k]), tuple(int(v) for v in stats.boxes[k]),
                                   float(stats.mean_depth[k]), float(stats.nearest[k]))
            for k in np.flatnonzero(ok)}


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
        return is_visible(self.pixels, self.nearest, self.min_px, self.max_distance)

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
