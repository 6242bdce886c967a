"""Can the detector head fit the states it trains on? N fixed train-room states, mAP on them and on val.

Usage: ``python -m bench.experiments.overfit_detector --features STORE [--preset mini] [--data-dir D] [--states 256]
[--steps 1500] [--every 250] [--lr 1e-4] [--grad-clip 0.1] [--dropout 0.1] [--box-prior 0.09] [--dn-groups 5]
[--map layer4] [--threads 1]``.

The same head, loss and optimiser as ``pretrain detector`` (its mini size unless given), trained on a
fixed, seeded sample of ``--states`` train-room states only. A head that cannot fit a few hundred
states (mAP on them far below 1) has a training problem: learning rate, clip, loss or matching. One
that fits them and stays near zero on val has what it needs to learn but not the features or data to
generalise. Printed: the machine, then every ``--every`` steps the last decoder layer's loss terms,
mAP@0.5:0.95 and mAP@0.5 on the training states and on 512 val states, and the seconds so far.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from acrg_bullet.data.presets import data_dir, get_preset
from agents.config import DetectorArgs
from agents.perception.data import fixed_sample
from agents.perception.detr.training import DetectionSamples, build_training, evaluate_map, train_step
from bench.common import machine


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--features", required=True, help="the store whose maps it reads")
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--map", default="layer4", help="layer4 or layer3 (a store written with --layer3-map)")
    p.add_argument("--states", type=int, default=256, help="train-room states it trains on (fixed, seeded)")
    p.add_argument("--steps", type=int, default=1500)
    p.add_argument("--every", type=int, default=250, help="steps between reports")
    p.add_argument("--lr", type=float, default=1e-4)
    p.add_argument("--grad-clip", type=float, default=0.1)
    p.add_argument("--dropout", type=float, default=0.1)
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--box-prior", type=float, default=0.0,
                   help="start the box head's width and height here (fraction of the frame; 0: the head's 0.5)")
    p.add_argument("--dn-groups", type=int, default=0, help="DN-DETR's denoising groups (0: none)")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    args = DetectorArgs(preset=a.preset, data_dir=a.data_dir, features=a.features, map=a.map, lr=a.lr,
                        grad_clip=a.grad_clip, dropout=a.dropout, batch_size=a.batch_size, bf16="off",
                        dn_groups=a.dn_groups, seed=a.seed).resolved()
    preset = get_preset(a.preset)
    root = data_dir(a.data_dir) / preset.name
    print(machine())
    print(f"store {a.features} ({a.map}), {a.states} train states, {a.steps} steps of {a.batch_size}, lr {a.lr}, "
          f"clip {a.grad_clip}, dropout {a.dropout}, box prior {a.box_prior or 0.5}, {a.dn_groups} denoising groups, "
          f"{a.threads} thread(s); "
          f"head: {args.queries} queries, "
          f"{args.enc_layers} encoder / {args.dec_layers} decoder layers, ffn {args.ffn}")
    torch.manual_seed(a.seed)
    device = torch.device("cpu")
    net, opt, criterion = build_training(args, device)
    if a.box_prior > 0:  # the last box layer is zero-initialised: its bias alone sets the first boxes' size
        with torch.no_grad():
            net.bbox_embed.layers[-1].bias[2:] = float(np.log(a.box_prior / (1 - a.box_prior)))
    train = DetectionSamples(preset, root, "train", a.features, a.map)
    val = DetectionSamples(preset, root, "val", a.features, a.map)
    ks_train = fixed_sample(len(train), a.states, a.seed + 3)
    ks_val = fixed_sample(len(val), 512, a.seed + 1)
    rng = np.random.default_rng(a.seed)
    t0 = time.perf_counter()
    for step in range(1, a.steps + 1):
        _, terms = train_step(net, opt, criterion, train, rng.choice(ks_train, a.batch_size), args, device)
        if step % a.every == 0 or step == a.steps:
            fit, gen = (evaluate_map(net, s, k, device, "off") for s, k in ((train, ks_train), (val, ks_val)))
            dn = f"  dn: ce {terms['dn_ce']:.3f} giou {terms['dn_giou']:.3f}" if "dn_ce" in terms else ""
            print(f"step {step:5d}  ce {terms['ce']:.3f} l1 {terms['bbox']:.3f} giou {terms['giou']:.3f}{dn}  "
                  f"train mAP {fit['mAP']:.4f} AP50 {fit['AP50']:.4f}  val mAP {gen['mAP']:.4f} AP50 {gen['AP50']:.4f}"
                  f"  {time.perf_counter() - t0:.0f} s", flush=True)
    train.close()
    val.close()


if __name__ == "__main__":
    main()
