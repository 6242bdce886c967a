"""Pretraining samples: RGB, ground-truth depth and category presence from cached states and extra views.

A :class:`PerceptionSamples` draws from the rooms of one split: every cached state of each room
(frames read from the room caches on demand, so that the paper preset needs no copy in memory)
plus, for the train split, the room's extra off-grid views (:mod:`agents.perception.views`).
Presence labels come from the caches' visibility tables: a category is present in a state when
one of its instances shows at least ``min_pixels`` pixels (any distance; the success rule's
1.5 m is a navigation matter). With ``objects``, each cached state also carries those instances'
boxes (the object-centre target; extra views have none). Augmentation (train only): horizontal
flips and colour jitter.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.data.cache import DEPTH_SCALE, RoomCache, cache_path
from acrg_bullet.data.presets import Preset
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.visibility import min_pixels
from agents.perception.detect import target_labels
from agents.perception.views import ViewSet, load_or_render_views

JITTER = 0.2  # colour jitter: brightness, contrast and saturation factors in 1 +- JITTER


def presence_table(cache: RoomCache, size: int) -> np.ndarray:
    """Bool [n_states, 22]: which target categories show at least ``min_pixels(size)`` pixels per state."""
    out = np.zeros((cache.graph.n_states, len(TARGET_CATEGORIES)), bool)
    seen = cache.pixels >= min_pixels(size)
    for k, kind in enumerate(cache.kinds):
        if kind in TARGET_CATEGORIES:
            out[:, TARGET_CATEGORIES.index(kind)] |= seen[:, k]
    return out


def room_objects(cache: RoomCache) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per state, (labels 1..22, boxes xyxy in [0, 1]) of the targets the oracle would detect."""
    size = cache.settings.size
    labels = target_labels(cache.kinds)
    pixels, boxes = np.asarray(cache.pixels), np.asarray(cache.boxes, np.float32) / size
    ok = (labels[None] > 0) & (pixels >= min_pixels(size))
    return [(labels[ok[s]], boxes[s, ok[s]]) for s in range(len(pixels))]


@dataclass
class Batch:
    """A batch of samples: ``rgb`` uint8 [B,S,S,3], ``depth`` float32 [B,S,S] metres, ``presence`` float32 [B,22],
    and with ``objects`` per sample its :func:`room_objects` entry (None for an extra view)."""

    rgb: np.ndarray
    depth: np.ndarray
    presence: np.ndarray
    objects: list[tuple[np.ndarray, np.ndarray] | None] | None = None


class PerceptionSamples:
    """Samples of one split of a preset; index ``k`` runs over the cached states, then the extra views."""

    def __init__(self, preset: Preset, root: Path, split: str, extra_views: int = 0, seed: int = 0,
                 views_renderer: str = "auto", rooms: list[str] | None = None, objects: bool = False):
        self.preset, self.size = preset, preset.size
        self.rooms = rooms or preset.split_rooms(split)
        if not self.rooms:
            raise ValueError(f"preset {preset.name!r} has no {split} rooms")
        self.caches = [RoomCache(cache_path(root, r)) for r in self.rooms]
        self.presence = [presence_table(c, self.size) for c in self.caches]
        self.objects = [room_objects(c) for c in self.caches] if objects else None
        self.views: list[ViewSet] = []
        if extra_views:
            self.views = [load_or_render_views(root, load_spec(r), extra_views, self.size, seed, views_renderer)
                          for r in self.rooms]
        # index: (source, room, item) rows; source 0 = cache state, 1 = extra view
        rows = [(0, i, s) for i, c in enumerate(self.caches) for s in range(c.graph.n_states)]
        rows += [(1, i, s) for i, v in enumerate(self.views) for s in range(len(v.rgb))]
        self.index = np.array(rows, dtype=np.int64).reshape(-1, 3)

    def __len__(self) -> int:
        return len(self.index)

    @property
    def n_views(self) -> int:
        return sum(len(v.rgb) for v in self.views)

    @property
    def view_renderers(self) -> list[str]:
        return sorted({v.renderer for v in self.views})

    def get(self, ks: np.ndarray) -> Batch:
        """The samples ``ks`` (indices into this set), unaugmented."""
        rgb, depth, pres, objects = [], [], [], []
        for src, i, s in self.index[ks]:
            if src == 0:
                c = self.caches[i]
                rgb.append(c.rgb(int(s)))
                depth.append(c.depth(int(s)))
                pres.append(self.presence[i][s])
                objects.append(self.objects[i][s] if self.objects is not None else None)
            else:
                v = self.views[i]
                rgb.append(v.rgb[s])
                depth.append(v.depth_mm[s].astype(np.float32) / DEPTH_SCALE)
                pres.append(v.presence[s])
                objects.append(None)
        return Batch(np.stack(rgb), np.stack(depth).astype(np.float32), np.stack(pres).astype(np.float32),
                     objects if self.objects is not None else None)

    def close(self) -> None:
        for c in self.caches:
            c.close()


def fixed_sample(n_total: int, n: int, seed: int) -> np.ndarray:
    """``min(n, n_total)`` sorted indices, the same for the same seed (validation and test sets)."""
    rng = np.random.default_rng(seed)
    return np.sort(rng.choice(n_total, size=min(n, n_total), replace=False))


def augment(rgb: torch.Tensor, depth: torch.Tensor, gen: torch.Generator
            ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Random horizontal flips and colour jitter of a batch.

    Args:
        rgb: float [B,3,H,W] in 0..1.
        depth: float [B,1,h,w].
        gen: the generator all randomness comes from (seeded, saved in checkpoints).

    Returns:
        The augmented ``(rgb, depth)`` and the flipped samples ``flip`` (bool [B]: their boxes mirror);
        presence is unchanged by both.
    """
    b = rgb.shape[0]
    flip = torch.rand(b, generator=gen) < 0.5
    rgb = torch.where(flip[:, None, None, None], rgb.flip(-1), rgb)
    depth = torch.where(flip[:, None, None, None], depth.flip(-1), depth)
    f = 1 + JITTER * (2 * torch.rand(3, b, 1, 1, 1, generator=gen) - 1)
    grey = rgb.mean(1, keepdim=True)
    rgb = grey + (rgb - grey) * f[0]  # saturation
    mean = rgb.mean((1, 2, 3), keepdim=True)
    rgb = mean + (rgb - mean) * f[1]  # contrast
    return (rgb * f[2]).clamp(0, 1), depth, flip  # brightness
