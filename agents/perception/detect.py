"""Detections per state in DETR's format (VTNet, ACRG) and ORG's format, behind one detector interface.

A :class:`Detector` turns a batch of one room's states (:class:`DetectorInputs`: ground-truth
visibility, backbone maps, predicted and true depth) into one :class:`Detections` per state:

* DETR rows (SPEC 3, 7), ``[k, 264]`` with ``k <= 100`` real detections, sorted by confidence then
  visible pixels: ``[0:256]`` feature, ``[256]`` confidence, ``[257]`` label 1..22, ``[258:260]``
  zero, ``[260:264]`` box x1 y1 x2 y2 in pixels of a 300 x 300 frame (models divide by 300, as the
  public VTNet code does). Stores keep only real rows; :func:`pad_detr` pads with
  :data:`DETR_PAD_ROW` (label 23, zeros elsewhere) to 100 rows on read.
* ORG rows (SPEC 4, 7), ``[22, 517]``, row ``c - 1`` for category ``c``: ``[0:512]`` appearance,
  ``[512:516]`` box (the same 300 px frame as the DETR rows), ``[516]`` confidence; zeros where the
  category was not detected (``org_present`` False).
* per row, the mean SARPN-predicted depth and the mean ground-truth depth inside its box, metres
  (``detr_depth``, ``org_depth``: ATDRG reads column 0, the ground-truth ablation column 1).

:class:`OracleDetector` (``--detector oracle``) reads boxes and labels from the ground-truth instance
visibility with confidence 1; with a :class:`NoiseModel` (``oracle-noisy``) it misses small objects,
jitters boxes, confuses labels and lowers confidences, seeded per (seed, room, state). The learned
DETR-style detector (:mod:`.detr.detector`) and the backbone's centre head (:mod:`.centre_detector`) implement
the same :class:`Detector` interface.
"""

from __future__ import annotations

import zlib
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field

import numpy as np
import torch
from torch import Tensor

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.sim.visibility import MIN_VISIBLE_PIXELS_300, MIN_VISIBLE_PIXELS_FLOOR, REFERENCE_SIZE, min_pixels

from .roi_align import group_by_image, roi_align_mean, select_images

# --- formats ---------------------------------------------------------------------------------------

N_CATEGORIES = len(TARGET_CATEGORIES)  # 22; labels 1..22 in TARGET_CATEGORIES order
NO_OBJECT = N_CATEGORIES + 1  # 23, DETR's "no object" label
MAX_DETR_ROWS = 100
DETR_WIDTH = 264
DETR_FEATURE = slice(0, 256)
DETR_SCORE = 256
DETR_LABEL = 257
DETR_UNUSED = slice(258, 260)
DETR_BOX = slice(260, 264)
ORG_WIDTH = 517
ORG_FEATURE = slice(0, 512)
ORG_BOX = slice(512, 516)
ORG_SCORE = 516
BOX_FRAME = 300  # boxes are stored in pixels of a 300 x 300 frame, the public data's frame size
ORACLE_VERSION = 1  # in the oracle's settings: bump when its output changes for the same settings

DETR_PAD_ROW = np.zeros(DETR_WIDTH, np.float32)
DETR_PAD_ROW[DETR_LABEL] = NO_OBJECT
DETR_PAD_ROW.setflags(write=False)


def target_labels(kinds: Sequence[str]) -> np.ndarray:
    """Detector labels of a room's instances: 1..22 for target categories, 0 for the rest.

    Args:
        kinds: per instance (cache ``instances/kinds``, in index order) its category name (str or bytes).

    Returns:
        int64 ``[M]``.
    """
    index = {name: i + 1 for i, name in enumerate(TARGET_CATEGORIES)}
    return np.array([index.get(k.decode() if isinstance(k, bytes) else k, 0) for k in kinds], np.int64)


def pad_detr(rows: np.ndarray, n: int = MAX_DETR_ROWS) -> np.ndarray:
    """``[k, 264]`` real rows -> ``[n, 264]``, padded with :data:`DETR_PAD_ROW` (what models read)."""
    if rows.ndim != 2 or rows.shape[1] != DETR_WIDTH or rows.shape[0] > n:
        raise ValueError(f"DETR rows of shape {rows.shape}; expected [k <= {n}, {DETR_WIDTH}]")
    out = np.repeat(DETR_PAD_ROW[None], n, axis=0)
    out[: rows.shape[0]] = rows
    return out


@dataclass
class DetectorInputs:
    """A batch of ``B`` states of one room, with everything a detector may read.

    Attributes:
        pixels: int32 ``[B, M]`` visible pixels of each instance (cache ``vis/pixels``).
        boxes: int16 ``[B, M, 4]`` x1, y1 inclusive, x2, y2 exclusive, in cache pixels (``vis/boxes``).
        labels: int64 ``[M]`` 1..22 for target categories, 0 for other instances (never detected);
            see :func:`target_labels`.
        frame_size: the cache's frame size ``S``.
        layer3: ``[B, 256, 14, 14]`` backbone map of the 224 x 224 resized frame.
        layer4: ``[B, 512, 7, 7]`` backbone map of the same frame.
        depth_pred: ``[B, h, w]`` SARPN's finest prediction, metres, any resolution.
        depth_gt: float32 ``[B, S, S]`` ground-truth depth, metres (0 where unknown).
        states: int64 ``[B]`` state indices (they seed the noise).
        room: the room's name (it seeds the noise).
        rgb: uint8 ``[B, S, S, 3]`` the frames (a detector with its own network reads them); None if not given.
        centres: the backbone's centre head decoded (:func:`~.centres.decode_centres`: scores ``[B, k]``, labels
            ``[B, k]`` 1..22, boxes ``[B, k, 4]`` xyxy in [0, 1]); None where the backbone has no head.
    """

    pixels: np.ndarray
    boxes: np.ndarray
    labels: np.ndarray
    frame_size: int
    layer3: Tensor
    layer4: Tensor
    depth_pred: Tensor
    depth_gt: np.ndarray
    states: np.ndarray
    room: str
    rgb: np.ndarray | None = None
    centres: tuple[Tensor, Tensor, Tensor] | None = None

    def __post_init__(self) -> None:
        b, m = np.shape(self.pixels)
        s = self.frame_size
        want = {"boxes": (np.shape(self.boxes), (b, m, 4)), "labels": (np.shape(self.labels), (m,)),
                "depth_gt": (np.shape(self.depth_gt), (b, s, s)), "states": (np.shape(self.states), (b,))}
        bad = [f"{k} {tuple(have)} (expected {exp})" for k, (have, exp) in want.items() if tuple(have) != exp]
        for name, t, dims in (("layer3", self.layer3, "B,C,H,W"), ("layer4", self.layer4, "B,C,H,W"),
                              ("depth_pred", self.depth_pred, "B,h,w")):
            if t.dim() != dims.count(",") + 1 or t.shape[0] != b:
                bad.append(f"{name} {tuple(t.shape)} (expected [{dims}] with B={b})")
        if bad:
            raise ValueError(f"DetectorInputs of room {self.room!r} for pixels [B={b}, M={m}], S={s}: "
                             f"inconsistent {', '.join(bad)}")
        if m and (self.labels.min() < 0 or self.labels.max() > N_CATEGORIES):
            raise ValueError(f"labels span {self.labels.min()}..{self.labels.max()}; expected 0 (not a target) "
                             f"or 1..{N_CATEGORIES}")

    @property
    def batch_size(self) -> int:
        return int(np.shape(self.pixels)[0])


@dataclass
class Detections:
    """One state's detections (numpy, float32 unless noted).

    Attributes:
        detr: ``[k, 264]`` real DETR rows, ``k <= 100``, by confidence then visible pixels, descending.
        detr_depth: ``[k, 2]`` mean predicted depth, mean ground-truth depth inside each row's box.
        org: ``[22, 517]`` one row per target category, zeros where absent.
        org_present: bool ``[22]``.
        org_depth: ``[22, 2]`` as ``detr_depth``, zeros where absent.
        detr_instance: int32 ``[k]`` the instance index of each DETR row (for checks and figures).
        org_instance: int32 ``[22]`` the instance index of each ORG row, -1 where absent.
    """

    detr: np.ndarray
    detr_depth: np.ndarray
    org: np.ndarray
    org_present: np.ndarray
    org_depth: np.ndarray
    detr_instance: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int32))
    org_instance: np.ndarray = field(default_factory=lambda: np.full(N_CATEGORIES, -1, np.int32))


class Detector(ABC):
    """What the feature extraction calls: ``detect(batch) -> one Detections per state``.

    ``name`` names the feature store; ``settings()`` goes into its stamps, so that a store made
    with other settings is refused.
    """

    name: str
    reads_backbone_centres: bool = False  # it reads DetectorInputs.centres: the encoder pass decodes the head

    @abstractmethod
    def settings(self) -> dict:
        """JSON-serialisable settings that determine the output (recorded in the feature store stamps)."""

    @abstractmethod
    def detect(self, batch: DetectorInputs) -> list[Detections]:
        """Detections for each of the batch's ``B`` states, in order."""


# --- noise -----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NoiseModel:
    """Imperfect perception on top of the oracle: misses, box jitter, label confusion, confidences.

    Deterministic per (seed, room, state): each state draws from its own generator, and always the
    same number of numbers per instance, so a state's noise does not depend on its batch.
    Areas are visible pixels over the frame's ``S * S`` pixels, so the rates do not change with ``S``.

    Attributes:
        seed: the noise's seed.
        miss_p0: miss probability added for a vanishingly small object.
        miss_area: area fraction at which that extra probability falls by 1/e (0.002: 180 px at 300 px).
        miss_floor: miss probability of any object, however large.
        jitter: std of each box edge's shift, as a fraction of the box's width (x) or height (y).
        confusion: probability that a detection's label becomes another category (uniform over the 21).
        conf_a: Beta ``a`` of the confidence.
        conf_b: Beta ``b`` of the confidence of a large, correctly labelled object (mean a / (a + b)).
        conf_small_b: added to ``b`` times ``exp(-area / miss_area)``: small objects score lower.
        conf_confused_b: added to ``b`` for a confused label: wrong labels score lower.
    """

    seed: int = 0
    miss_p0: float = 0.5
    miss_area: float = 0.002
    miss_floor: float = 0.02
    jitter: float = 0.1
    confusion: float = 0.03
    conf_a: float = 8.0
    conf_b: float = 1.0
    conf_small_b: float = 3.0
    conf_confused_b: float = 4.0

    def generator(self, room: str, state: int) -> np.random.Generator:
        # crc32, not hash(): str hashes change between Python processes
        return np.random.default_rng([self.seed, zlib.crc32(room.encode()), int(state)])

    def miss_probability(self, area: np.ndarray) -> np.ndarray:
        """``clip(p0 * exp(-area / a0) + floor, 0, 1)`` for area fractions ``area``."""
        return np.clip(self.miss_p0 * np.exp(-np.asarray(area) / self.miss_area) + self.miss_floor, 0.0, 1.0)

    def perturb(self, room: str, state: int, pixels: np.ndarray, boxes: np.ndarray, labels: np.ndarray,
                frame_size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """One state's noisy detections of its ``M`` instances.

        Args:
            room: the room's name.
            state: the state's index.
            pixels: ``[M]`` visible pixels.
            boxes: ``[M, 4]`` ground-truth boxes, cache pixels.
            labels: ``[M]`` true labels (1..22; others are returned unchanged).
            frame_size: ``S``.

        Returns:
            ``kept`` bool ``[M]`` (not missed), ``boxes`` float64 ``[M, 4]`` (jittered, inside the
            frame, at least 1 px wide and high), ``labels`` int64 ``[M]``, ``confidence`` float64 ``[M]``.
        """
        rng = self.generator(room, state)
        m = len(pixels)
        s = float(frame_size)
        # a fixed draw order with M numbers each: an instance's misses, shifts and confusions do not
        # depend on the other instances' values
        u_miss = rng.random(m)
        shift = rng.standard_normal((m, 4))
        u_confuse = rng.random(m)
        other = rng.integers(1, N_CATEGORIES, size=m)  # 1..21, mapped past the true label below

        area = np.asarray(pixels, np.float64) / (s * s)
        kept = u_miss >= self.miss_probability(area)
        boxes = np.asarray(boxes, np.float64)
        wh = np.concatenate([boxes[:, 2:] - boxes[:, :2]] * 2, axis=1)  # [M, 4]: w, h, w, h
        noisy = boxes + self.jitter * wh * shift
        lo = np.clip(noisy[:, :2], 0.0, s - 1.0)
        hi = np.maximum(np.clip(noisy[:, 2:], 1.0, s), lo + 1.0)  # inside the frame, at least one pixel
        noisy = np.concatenate([lo, hi], axis=1)
        labels = np.asarray(labels, np.int64)
        confused = (u_confuse < self.confusion) & (labels > 0)
        new = np.where(confused, other + (other >= labels), labels)
        b = self.conf_b + self.conf_small_b * np.exp(-area / self.miss_area) + self.conf_confused_b * confused
        # last: the Beta sampler consumes a data-dependent share of the stream
        confidence = rng.beta(self.conf_a, b)
        return kept, noisy, new, confidence


# --- pooling and per-box depth ---------------------------------------------------------------------


def pool_boxes(features: Tensor, batch: np.ndarray, boxes: np.ndarray, frame_size: int, roi_size: int,
               sampling_ratio: int = 2) -> Tensor:
    """Mean over the RoIAlign bins of each box: one appearance vector per box.

    Args:
        features: ``[B, C, H, W]`` backbone map of the resized frame (it covers the whole frame, so a
            cache pixel maps to ``W / S`` cells).
        batch: int ``[K]`` the state of each box.
        boxes: ``[K, 4]`` x1 y1 x2 y2, cache pixels.
        frame_size: ``S``.
        roi_size: RoIAlign bins per side.
        sampling_ratio: samples per bin and axis.

    Returns:
        float32 ``[K, C]`` on ``features``' device.
    """
    rois = torch.cat([torch.as_tensor(batch, dtype=torch.float64)[:, None],
                      torch.as_tensor(boxes, dtype=torch.float64).reshape(-1, 4)], dim=1)
    # roi_align_mean == roi_align(...).mean((2, 3)) (tests/test_detect.py), >100x faster than sampling
    return roi_align_mean(features.float(), rois, roi_size, features.shape[-1] / frame_size, sampling_ratio,
                          aligned=True)


def _cells(boxes: np.ndarray, frame_size: int, h: int, w: int) -> Tensor:
    """Cache-pixel boxes -> int ``[K, 4]`` cell ranges of an ``h x w`` map covering them, at least one cell."""
    x1 = np.clip(np.floor(boxes[:, 0] * w / frame_size), 0, w - 1)
    y1 = np.clip(np.floor(boxes[:, 1] * h / frame_size), 0, h - 1)
    x2 = np.clip(np.ceil(boxes[:, 2] * w / frame_size), x1 + 1, w)
    y2 = np.clip(np.ceil(boxes[:, 3] * h / frame_size), y1 + 1, h)
    return torch.from_numpy(np.stack([x1, y1, x2, y2], axis=1).astype(np.int64))


def _box_sums(maps: Tensor, batch: Tensor, cells: Tensor) -> Tensor:
    """Sum of each box's cells, ``rows^T @ map @ cols`` batched over images: float64 ``[K, P]``.

    ``maps`` ``[B, P, h, w]`` holds ``P`` planes per image (e.g. depth and valid flags). A batched
    matrix product with 0/1 row and column indicators beats summed-area tables here (float64
    cumsums of 32 frames of 300 x 300 took 20-80 ms, these products a few), and float32 sums of
    non-negative numbers stay within 1e-6 relative, with no cancellation.
    """
    _, planes, h, w = maps.shape
    x1, y1, x2, y2 = cells.unbind(1)
    cols = ((torch.arange(w) >= x1[:, None]) & (torch.arange(w) < x2[:, None])).float()  # [K, w]
    rows = ((torch.arange(h) >= y1[:, None]) & (torch.arange(h) < y2[:, None])).float()  # [K, h]
    present, group, rank, kmax = group_by_image(batch)
    u = present.numel()
    padded_cols = cols.new_zeros((u, kmax, w))
    padded_cols[group, rank] = cols
    padded_rows = rows.new_zeros((u, kmax, h))
    padded_rows[group, rank] = rows
    per_row = torch.bmm(select_images(maps, present).float().reshape(u, planes * h, w), padded_cols.transpose(1, 2))
    sums = (per_row.view(u, planes, h, kmax) * padded_rows.transpose(1, 2)[:, None]).sum(2)  # [U, P, kmax]
    return sums.permute(0, 2, 1)[group, rank].double()


def box_depths(depth_pred: Tensor, depth_gt: np.ndarray, batch: np.ndarray, boxes: np.ndarray,
               frame_size: int) -> np.ndarray:
    """Mean predicted and mean ground-truth depth inside each box (box sums as batched matrix products).

    Args:
        depth_pred: ``[B, h, w]`` predicted depth, metres; a box covers the cells its scaled
            ``floor(x1)..ceil(x2)`` range touches, at least one.
        depth_gt: ``[B, S, S]`` true depth, metres; averaged over the box's pixels with depth > 0
            (0 where none has).
        batch: int ``[K]`` the state of each box.
        boxes: ``[K, 4]`` x1 y1 x2 y2, cache pixels (x2, y2 exclusive; fractional after jitter).
        frame_size: ``S``.

    Returns:
        float32 ``[K, 2]``: predicted, ground truth.
    """
    out = np.zeros((len(batch), 2), np.float32)
    if len(batch) == 0:
        return out
    index = torch.as_tensor(np.asarray(batch, np.int64))
    boxes = np.asarray(boxes, np.float64).reshape(-1, 4)
    pred = depth_pred.detach().float().cpu()
    cells = _cells(boxes, frame_size, pred.shape[1], pred.shape[2])
    area = (cells[:, 2] - cells[:, 0]) * (cells[:, 3] - cells[:, 1])
    out[:, 0] = (_box_sums(pred[:, None], index, cells)[:, 0] / area).numpy()
    gt = torch.as_tensor(np.asarray(depth_gt, np.float32))
    cells = _cells(boxes, frame_size, gt.shape[1], gt.shape[2])
    if float(gt.amin()) > 0:  # the usual case (closed rooms): the count is the box's area, one plane less
        total = _box_sums(gt[:, None], index, cells)[:, 0]
        count = ((cells[:, 2] - cells[:, 0]) * (cells[:, 3] - cells[:, 1])).double()
    else:
        valid = gt > 0
        total, count = _box_sums(torch.stack([torch.where(valid, gt, 0.0), valid.float()], 1), index, cells).unbind(1)
    out[:, 1] = torch.where(count > 0, total / count.clamp(min=1), 0.0).numpy()
    return out


# --- rows: one assembly for every detector ---------------------------------------------------------


@dataclass(frozen=True)
class RankedBoxes:
    """Boxes of a batch, grouped by state and best first within a state, as rows are written.

    Attributes:
        state: int ``[K]`` the state of each box, ascending.
        boxes: float64 ``[K, 4]`` x1 y1 x2 y2, cache pixels.
        score: ``[K]`` confidences.
        label: int ``[K]`` 1..22 (DETR rows may hold ``NO_OBJECT``).
        instance: int ``[K]`` the true instance of each box (the oracle's), or None (a learned detector's: -1).
    """

    state: np.ndarray
    boxes: np.ndarray
    score: np.ndarray
    label: np.ndarray
    instance: np.ndarray | None = None

    def take(self, index: np.ndarray) -> RankedBoxes:
        """The boxes at ``index`` (ascending, so that they stay grouped by state)."""
        return RankedBoxes(self.state[index], self.boxes[index], self.score[index], self.label[index],
                           None if self.instance is None else self.instance[index])


def best_per_label(boxes: RankedBoxes, threshold: float = 0.0) -> np.ndarray:
    """Indices of the ORG rows among ranked ``boxes``: per state, the first (best) box of each real label with
    confidence at least ``threshold``; ascending, by state, then label."""
    picks = []
    for b in np.unique(boxes.state):
        idx = np.flatnonzero(boxes.state == b)
        idx = idx[(boxes.label[idx] != NO_OBJECT) & (boxes.score[idx] >= threshold)]
        picks.append(idx[np.unique(boxes.label[idx], return_index=True)[1]])
    return np.concatenate(picks + [np.zeros(0, np.int64)]).astype(np.int64)


def assemble(batch: DetectorInputs, detr: RankedBoxes, org: RankedBoxes, roi_size: int, sampling_ratio: int,
             detr_features: np.ndarray | None = None) -> list[Detections]:
    """Every detector's rows from its chosen boxes: the DETR rows (features ``detr_features``, else pooled from
    layer3) and per category the ORG row (pooled from layer4), each with its box's mean predicted and true depth.

    Args:
        batch: the encoder pass's inputs.
        detr: the DETR rows of every state, at most 100 per state.
        org: the ORG rows, at most one per label and state.
        roi_size, sampling_ratio: the RoIAlign pooling (:func:`pool_boxes`).
        detr_features: ``[len(detr.state), 256]`` the detector's own features, or None.
    """
    n, s = batch.batch_size, batch.frame_size
    if detr_features is None:
        detr_features = pool_boxes(batch.layer3, detr.state, detr.boxes, s, roi_size, sampling_ratio).cpu().numpy()
    o_feat = pool_boxes(batch.layer4, org.state, org.boxes, s, roi_size, sampling_ratio).cpu().numpy()
    depth = box_depths(batch.depth_pred, batch.depth_gt, np.concatenate([detr.state, org.state]),
                       np.concatenate([detr.boxes, org.boxes]), s)
    d_depth, o_depth = depth[:len(detr.state)], depth[len(detr.state):]
    rows = np.zeros((len(detr.state), DETR_WIDTH), np.float32)
    rows[:, DETR_FEATURE], rows[:, DETR_SCORE], rows[:, DETR_LABEL] = detr_features, detr.score, detr.label
    rows[:, DETR_BOX] = detr.boxes * (BOX_FRAME / s)
    d_at, o_at = (np.searchsorted(r.state, np.arange(n + 1)) for r in (detr, org))
    out = []
    for b in range(n):
        d, o = slice(d_at[b], d_at[b + 1]), slice(o_at[b], o_at[b + 1])
        cats = np.asarray(org.label[o], np.int64) - 1
        org_rows = np.zeros((N_CATEGORIES, ORG_WIDTH), np.float32)
        org_rows[cats, ORG_FEATURE] = o_feat[o]
        org_rows[cats, ORG_BOX] = org.boxes[o] * (BOX_FRAME / s)
        org_rows[cats, ORG_SCORE] = org.score[o]
        org_depth = np.zeros((N_CATEGORIES, 2), np.float32)
        org_depth[cats] = o_depth[o]
        present = np.zeros(N_CATEGORIES, bool)
        present[cats] = True
        org_instance = np.full(N_CATEGORIES, -1, np.int32)
        if org.instance is not None:
            org_instance[cats] = org.instance[o]
        detr_instance = np.full(d.stop - d.start, -1, np.int32) if detr.instance is None \
            else detr.instance[d].astype(np.int32)
        out.append(Detections(detr=rows[d], detr_depth=d_depth[d], org=org_rows, org_present=present,
                              org_depth=org_depth, detr_instance=detr_instance, org_instance=org_instance))
    return out


# --- the oracle ------------------------------------------------------------------------------------


class OracleDetector(Detector):
    """Detections from the ground-truth instance visibility, optionally degraded by a :class:`NoiseModel`.

    An instance is a candidate when it is a target (label > 0) with at least ``min_pixels`` visible
    pixels. Candidates are sorted by confidence, then visible pixels (descending; ties by instance
    index); the first 100 are the DETR rows, and the first of each label the ORG row, which is
    the instance of that category with the most visible pixels (for the noisy oracle: the most
    confident, as ORG's and VTNet's "top-scoring detection per label"). Appearance: RoIAlign inside
    the box (``roi_size`` bins, ``sampling_ratio`` samples per bin and axis, aligned), averaged over
    the bins: layer3 (256 channels) for DETR rows, layer4 (512) for ORG rows.

    Args:
        min_pixels: visible pixels an instance needs. ``None`` (default) takes the task's own
            visibility threshold at the cache's frame size, :func:`acrg_bullet.sim.visibility.min_pixels`
            (50 px at 300 px, about a 7 x 7 patch, a third of a layer3 cell's side, scaled by pixel
            area, at least 2: 10 px at 128, 2 at 48). The oracle then detects what the task counts as
            seen pixel-wise (without the task's distance limit: a detector sees far objects too), and
            no row pools a box smaller than the task would accept as the goal.
        roi_size: RoIAlign bins per side (7, as Faster R-CNN's box head).
        sampling_ratio: samples per bin and axis (2, torchvision's usual).
        noise: the noise model of ``oracle-noisy``; ``None`` for the exact oracle.
    """

    def __init__(self, min_pixels: int | None = None, roi_size: int = 7, sampling_ratio: int = 2,
                 noise: NoiseModel | None = None):
        if min_pixels is not None and min_pixels < 1:
            raise ValueError(f"min_pixels {min_pixels}; expected at least 1 (or None for the task's threshold)")
        self.min_pixels = min_pixels
        self.roi_size = int(roi_size)
        self.sampling_ratio = int(sampling_ratio)
        self.noise = noise
        self.name = "oracle" if noise is None else "oracle-noisy"

    def settings(self) -> dict:
        rule = None if self.min_pixels is not None else {
            "at_300": MIN_VISIBLE_PIXELS_300, "reference": REFERENCE_SIZE, "floor": MIN_VISIBLE_PIXELS_FLOOR}
        return {"detector": self.name, "version": ORACLE_VERSION, "min_pixels": self.min_pixels,
                "min_pixels_rule": rule,
                "roi_size": self.roi_size, "sampling_ratio": self.sampling_ratio, "aligned": True,
                "max_detr_rows": MAX_DETR_ROWS, "box_frame": BOX_FRAME, "detr_layer": "layer3",
                "org_layer": "layer4", "noise": None if self.noise is None else asdict(self.noise)}

    def threshold(self, frame_size: int) -> int:
        """Visible pixels needed at frame size ``frame_size``."""
        return min_pixels(frame_size) if self.min_pixels is None else self.min_pixels

    def _candidates(self, batch: DetectorInputs) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``eligible`` bool, ``boxes`` float64 [.., 4], ``labels`` int64, ``confidence`` float64, all ``[B, M]``."""
        n, m = batch.pixels.shape
        pixels = np.asarray(batch.pixels)
        labels = np.broadcast_to(np.asarray(batch.labels, np.int64), (n, m)).copy()
        boxes = np.asarray(batch.boxes, np.float64).copy()
        confidence = np.ones((n, m))
        eligible = (labels > 0) & (pixels >= self.threshold(batch.frame_size))
        if self.noise is not None:
            for b in range(n):
                kept, boxes[b], labels[b], confidence[b] = self.noise.perturb(
                    batch.room, int(batch.states[b]), pixels[b], boxes[b], labels[b], batch.frame_size)
                eligible[b] &= kept
        return eligible, boxes, labels, confidence

    @torch.no_grad()
    def detect(self, batch: DetectorInputs) -> list[Detections]:
        """Detections of every state of ``batch`` (one roi_align pass per map for the whole batch)."""
        n = batch.batch_size
        eligible, boxes, labels, confidence = self._candidates(batch)
        pixels = np.asarray(batch.pixels)
        detr_sel, org_sel = [], []
        for b in range(n):  # sorting per state: O(M log M) each, microseconds
            idx = np.flatnonzero(eligible[b])
            idx = idx[np.lexsort((idx, -pixels[b, idx], -confidence[b, idx]))]
            detr_sel.append(idx[:MAX_DETR_ROWS])
            _, first = np.unique(labels[b, idx], return_index=True)  # first = best of each label
            org_sel.append(idx[first])
        d_b = np.repeat(np.arange(n), [len(i) for i in detr_sel])
        o_b = np.repeat(np.arange(n), [len(i) for i in org_sel])
        d_m = np.concatenate(detr_sel + [np.zeros(0, np.int64)])
        o_m = np.concatenate(org_sel + [np.zeros(0, np.int64)])
        detr = RankedBoxes(d_b, boxes[d_b, d_m], confidence[d_b, d_m], labels[d_b, d_m], d_m)
        org = RankedBoxes(o_b, boxes[o_b, o_m], confidence[o_b, o_m], labels[o_b, o_m], o_m)
        return assemble(batch, detr, org, self.roi_size, self.sampling_ratio)
