"""The centre head's mAP on train-room states beside val: object categories learned, or the train rooms.

Usage: ``python -m bench.probes.centre_map CHECKPOINT_OR_ZOO --out PREFIX [--preset mini] [--train-states 512]
[--val-states 256]``.

A perception checkpoint with a centre head (``pretrain ... --centre-weight``, or a zoo backbone with one) is
scored by :func:`agents.perception.scoring.evaluate` (pycocotools, over the instances the task counts as visible)
on a fixed sample of train-room states (seed 9) and on the pretraining's own val sample (seed 1). A high train
and low val score is a failure to generalise; low on both, underfitting. Writes ``PREFIX.json`` (both splits)
and ``PREFIX.png`` (predicted against true boxes on 8 of the fixed test states, seed 2). Prints the machine and
both splits.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.data import PerceptionSamples, fixed_sample
from agents.perception.extract import load_centre_net
from agents.perception.figures import box_figure
from agents.perception.scoring import evaluate, predict_boxes
from bench.common import machine


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkpoint")
    p.add_argument("--out", required=True, help="prefix of the .json and .png written")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--train-states", type=int, default=512)
    p.add_argument("--val-states", type=int, default=256)
    a = p.parse_args()
    torch.set_num_threads(1)
    print(machine())
    net, weights = load_centre_net(a.checkpoint)
    preset, root = get_preset(a.preset), data_dir(a.data_dir) / a.preset
    out: dict = {"checkpoint": a.checkpoint, "weights_hash": weights}
    for split, n, seed in (("train", a.train_states, 9), ("val", a.val_states, 1)):
        samples = PerceptionSamples(preset, root, split, objects=True)
        m = evaluate(net, samples, fixed_sample(len(samples), n, seed), torch.device("cpu"), "auto")["centres"]
        out[split] = {k: m[k] for k in ("mAP", "AP50", "AR100", "objects", "states")}
        print(split, out[split], flush=True)
        samples.close()
    test = PerceptionSamples(preset, root, "test", objects=True)
    ks = fixed_sample(len(test), 1024, 2)
    shown = ks[np.linspace(0, len(ks) - 1, 8).astype(int)]
    prefix = Path(a.out)
    box_figure(*predict_boxes(net, test, shown, torch.device("cpu"), "auto"), prefix.with_suffix(".png"),
               f"centre head of {a.checkpoint}, {a.preset} test rooms; green: true, orange: detected (>= 0.3)")
    prefix.with_suffix(".json").write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {prefix.with_suffix('.json')} and {prefix.with_suffix('.png')}")


if __name__ == "__main__":
    main()
