"""mAP of a trained detector on a fixed sample of the states of each split, train rooms included.

Usage: ``python -m bench.probes.detector_map --checkpoint <pretrain detector run>/best.pt --features STORE
[--preset mini] [--data-dir D] [--states 1024]``.

``pretrain detector`` reports val (selection) and test; the same count on train-room states tells
underfitting (low on train too) from a failure to generalise (high on train, low on test). Printed:
the machine, then per split mAP@0.5:0.95, mAP@0.5, recall@100 and the objects counted, and mAP by COCO's
object sizes in the 300 px frame (small < 32^2 <= medium < 96^2 <= large) (pycocotools, as there).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch

from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.data import fixed_sample
from agents.perception.detr.detector import map_of
from agents.perception.detr.training import DetectionSamples, evaluate_map, load_detector
from bench.common import machine


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", required=True)
    p.add_argument("--features", required=True,
                   help="the store whose maps the detector reads (layer4 or layer3, as it was trained)")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--states", type=int, default=1024, help="states per split (a fixed, seeded sample)")
    a = p.parse_args()
    torch.set_num_threads(1)
    net, weights = load_detector(Path(a.checkpoint))
    preset = get_preset(a.preset)
    root = data_dir(a.data_dir) / preset.name
    print(machine())
    print(f"detector {a.checkpoint} (weights {weights}), store {a.features}, {a.states} states per split")
    for split in ("train", "val", "test"):
        samples = DetectionSamples(preset, root, split, a.features, map_of(net.arch["in_channels"]))
        m = evaluate_map(net, samples, fixed_sample(len(samples), a.states, 5), torch.device("cpu"), "off")
        samples.close()
        sizes = "  ".join(f"{k} {v['mAP']:.4f} ({v['objects']})" if v["mAP"] is not None else f"{k} - (0)"
                          for k, v in m["by_area"].items())
        print(f"{split:5s} mAP@0.5:0.95 {m['mAP']:.4f}  mAP@0.5 {m['AP50']:.4f}  recall@100 {m['AR100']:.4f}  "
              f"objects {m['objects']}  by size, mAP (objects): {sizes}")


if __name__ == "__main__":
    main()
