"""mAP of the detections a feature store holds: what the agents read, from the oracle, the noisy oracle or DETR.

Usage: ``python -m bench.probes.store_map --stores s700,s700-noisy,s700-detr [--preset mini] [--data-dir D]
[--splits test] [--states 2048]``.

Each store's ``detr`` rows (score, label, box in the 300 px frame) counted against the caches' ground
truth by ``pycocotools``, as ``pretrain detector`` counts its network (rows labelled no object are not
detections). The oracle's rows are the ground truth, so its mAP is 1 up to the float16 boxes; the
noisy oracle's says what its misses, false detections and box noise cost in detection terms; a DETR
store's should match its checkpoint's ``metrics.json`` but for the queries whose no-object class won
(their rows carry label 23, so they are not counted here). Printed: the machine, then per store and
split mAP@0.5:0.95, mAP@0.5, recall@100, and mAP by COCO's object sizes.
"""

from __future__ import annotations

import argparse

import numpy as np

from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.data import fixed_sample
from agents.perception.detr.training import DetectionSamples, coco_map
from bench.common import machine


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stores", required=True, help="feature stores, comma-separated")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--splits", default="test", help="comma-separated: train, val, test")
    p.add_argument("--states", type=int, default=2048, help="states per split (a fixed, seeded sample; 0: all)")
    p.add_argument("--seed", type=int, default=2)
    a = p.parse_args()
    preset = get_preset(a.preset)
    root = data_dir(a.data_dir) / preset.name
    print(machine())
    for store in a.stores.split(","):
        for split in a.splits.split(","):
            samples = DetectionSamples(preset, root, split, store)
            ks = np.arange(len(samples)) if a.states <= 0 else fixed_sample(len(samples), a.states, a.seed)
            m = coco_map(samples, ks, *samples.stored_detections(ks))
            sizes = "  ".join(f"{k} {v['mAP']:.4f} ({v['objects']})" if v["mAP"] is not None else f"{k} -"
                              for k, v in m["by_area"].items())
            print(f"{store:14s} {split:5s} {len(ks):6d} states {m['objects']:6d} objects  mAP {m['mAP']:.4f}  "
                  f"AP50 {m['AP50']:.4f}  AR100 {m['AR100']:.4f}  by size: {sizes}", flush=True)
            samples.close()


if __name__ == "__main__":
    main()
