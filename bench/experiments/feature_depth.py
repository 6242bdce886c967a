"""Per-row predicted depths from SARPN's 56 x 56 scale against its full 112 x 112 output, and the speed of each.

Usage: ``python -m bench.experiments.feature_depth --data-dir D [--preset mini] [--checkpoint P] [--states 256]``.
Over a seeded sample of test-room states, the oracle detector's DETR rows get their mean predicted
depth from ``depth_scales`` 4 (what ``acrg-bench features`` stores) and 5; the figures are the mean
and 95th percentile of the relative difference, beside the rows' error against ground truth, and
the states per second of the encoder + decoder pass of each (threads as given).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import torch

from acrg_bullet.data.presets import data_dir, get_preset
from agents.perception.backbone import normalise01
from agents.perception.data import PerceptionSamples, fixed_sample
from agents.perception.detect import DetectorInputs, OracleDetector, target_labels
from agents.perception.extract import load_perception
from agents.perception.perception_net import to_input
from agents.runtime.precision import autocast
from bench.common import machine


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data-dir", default=None)
    ap.add_argument("--preset", default="mini")
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--states", type=int, default=256)
    ap.add_argument("--threads", type=int, default=len(os.sched_getaffinity(0)))
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    preset = get_preset(args.preset)
    root = data_dir(args.data_dir) / preset.name
    net, _ = load_perception(args.checkpoint or root / "perception" / "sarpn" / "best.pt")
    net.to(memory_format=torch.channels_last)
    test = PerceptionSamples(preset, root, "test")
    ks = fixed_sample(len(test), args.states, 7)
    det = OracleDetector()
    rows = {4: [], 5: []}
    seconds = {4: 0.0, 5: 0.0}
    gt_rows = []
    device = torch.device("cpu")
    for a in range(0, len(ks), 32):
        chunk = ks[a:a + 32]
        b = test.get(chunk)
        for scales in (4, 5):
            t0 = time.perf_counter()
            with torch.no_grad(), autocast(device, "auto"):
                depths, _, levels = net(normalise01(to_input(b.rgb, device)), scales)
            seconds[scales] += time.perf_counter() - t0
            parts = [test.index[k] for k in chunk]
            for (src, i, s), lev3, lev4, pred, gt in zip(parts, levels[3], levels[4], depths[-1], b.depth):
                cache = test.caches[i]
                inp = DetectorInputs(pixels=cache.pixels[[s]], boxes=cache.boxes[[s]],
                                     labels=target_labels(cache.kinds), frame_size=cache.settings.size,
                                     layer3=lev3[None].float(), layer4=lev4[None].float(),
                                     depth_pred=pred.float()[None, 0], depth_gt=gt[None], states=np.array([s]),
                                     room=cache.room)
                d = det.detect(inp)[0]
                rows[scales].append(d.detr_depth[:, 0])
                if scales == 5:
                    gt_rows.append(d.detr_depth[:, 1])
    p4, p5, g = (np.concatenate(x) for x in (rows[4], rows[5], gt_rows))
    ok = g > 0
    rel = np.abs(p4 - p5)[ok] / p5[ok]
    print(machine())
    print(f"torch {torch.__version__}, {args.threads} threads")
    print(f"{preset.name} test rooms, {len(ks)} states, {ok.sum()} DETR rows with ground truth")
    print(f"|row depth 56 px - 112 px| / 112 px: mean {rel.mean():.4f}, p95 {np.percentile(rel, 95):.4f}")
    for name, pr in (("56 px", p4), ("112 px", p5)):
        print(f"row AbsRel vs ground truth, {name}: {(np.abs(pr - g)[ok] / g[ok]).mean():.4f}")
    for scales in (4, 5):
        print(f"encoder + decoder to {7 * 2 ** (scales - 1)} px: {len(ks) / seconds[scales]:.1f} states/s")
    test.close()


if __name__ == "__main__":
    main()
