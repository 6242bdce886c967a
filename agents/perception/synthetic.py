"""A synthetic feature store, for tests and benchmarks: random backbone maps, real oracle rows, true depths.

It has the layout and stamps that ``acrg-bench features`` writes (:func:`~.extract.store_specs`,
:func:`~.extract.room_stamps`), with ``checkpoint`` stamped ``synthetic``: the detection rows come
from the caches' ground-truth boxes (so a target is learnable), the appearance features and the
backbone maps are seeded noise, and the per-row "predicted" depth is the ground truth. No CNN
runs, so a store for the tiny preset takes seconds.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.features import FeatureWriter, store_folder
from acrg_bullet.data.presets import get_preset
from agents.perception.detect import DetectorInputs, OracleDetector, target_labels
from agents.perception.extract import room_stamps, store_specs


def write_synthetic_store(data: str | Path, preset: str = "tiny", store: str = "oracle", seed: int = 0,
                          layer3_map: bool = False) -> None:
    """Write the store ``store`` for every room of ``preset`` under the data folder ``data`` (with
    ``layer3_map`` a ``layer3`` array too, as ``features --layer3-map`` writes it)."""
    root = Path(data) / preset
    detector = OracleDetector()
    for room in get_preset(preset).rooms:
        cache = RoomCache(cache_path(root, room))
        n = cache.graph.n_states
        gen = torch.Generator().manual_seed(seed)
        with FeatureWriter(store_folder(root, store, room), n, store_specs(layer3_map=layer3_map),
                           room_stamps(cache, "synthetic", detector, False, 4, layer3_map)) as w:
            for a in range(0, n, 256):
                states = np.arange(a, min(a + 256, n))
                depth = np.stack([cache.depth(int(s)) for s in states]).astype(np.float32)
                b = len(states)
                dets = detector.detect(DetectorInputs(
                    pixels=cache.pixels[states], boxes=cache.boxes[states], labels=target_labels(cache.kinds),
                    frame_size=cache.settings.size, layer3=torch.randn(b, 256, 14, 14, generator=gen),
                    layer4=torch.randn(b, 512, 7, 7, generator=gen), depth_pred=torch.from_numpy(depth),
                    depth_gt=depth, states=states, room=room))
                slots = [np.flatnonzero(d.org_present) for d in dets]
                dense = {"resnet": torch.randn(b, 512, 7, 7, generator=gen).numpy()}
                if layer3_map:
                    dense["layer3"] = torch.randn(b, 256, 14, 14, generator=gen).numpy()
                w.write(states.tolist(), dense,
                        {"detr": [d.detr for d in dets], "detr_depth": [d.detr_depth for d in dets],
                         "org": [(d.org[s], s) for d, s in zip(dets, slots)],
                         "org_depth": [(d.org_depth[s], s) for d, s in zip(dets, slots)]})
            w.finish()
        cache.close()
