"""Training and inference speed of the DETR-style detector head, to size ``DETECTOR_SCALE``.

Usage: ``python -m bench.speed.detector [--threads 1] [--steps 6] [--batch 64] [--sizes default,small-q32]
[--precisions fp32,bf16] [--maps layer4,layer3]``.

A training step of ``acrg-bench pretrain detector`` is the head's forward, the set loss (Hungarian
matching included) and the backward on a batch of frozen layer4 maps, so its time does not depend
on the data: random maps (layer4 ``[B, 512, 7, 7]``, or layer3 ``[B, 256, 14, 14]``: ``--map layer3``,
four times the cells) and 3 random objects per state stand in. For each size
of the transformer, fp32 and bf16 autocast are timed alternately in one run (the first step of
each is a warm-up and not counted). Printed: the machine, parameters, seconds per step, training
and inference images per second, and the minutes that ``--budget`` steps would take at this rate.
"""

from __future__ import annotations

import argparse
import time

import torch

from agents.config import DETECTOR_SCALE
from agents.perception.detr.criterion import SetCriterion
from agents.perception.detr.model import DETRHead
from agents.runtime.precision import autocast
from bench.common import machine, parse_with_smoke

# sizes: (encoder layers, decoder layers, feed-forward width, queries); the width stays 256. Fewer queries
# than the 100 rows are padded to 100 in the store; a mini state has at most 15 objects (train rooms)
SIZES = {"default": (2, 3, 1024, 100), "small": (1, 2, 512, 100), "small-q32": (1, 2, 512, 32),
         "default-q32": (2, 3, 1024, 32), "detr-coco": (6, 6, 2048, 100)}


MAP_SHAPES = {"layer4": (512, 7, 7), "layer3": (256, 14, 14)}


def batch(b: int, seed: int, shape: tuple[int, int, int] = MAP_SHAPES["layer4"]
          ) -> tuple[torch.Tensor, list[dict[str, torch.Tensor]]]:
    g = torch.Generator().manual_seed(seed)
    maps = torch.rand(b, *shape, generator=g)
    targets = []
    for _ in range(b):
        centre, size = 0.2 + 0.6 * torch.rand(3, 2, generator=g), 0.05 + 0.3 * torch.rand(3, 2, generator=g)
        targets.append({"labels": torch.randint(0, 22, (3,), generator=g), "boxes": torch.cat([centre, size], 1)})
    return maps, targets


def time_steps(net: DETRHead, criterion: SetCriterion, b: int, steps: int, bf16: str, shape: tuple) -> float:
    """Seconds per training step (forward, set loss, backward, AdamW), the first step not counted."""
    opt = torch.optim.AdamW(net.parameters(), lr=1e-4)
    maps, targets = batch(b, 0, shape)
    times = []
    for _ in range(steps + 1):
        t = time.perf_counter()
        with autocast(torch.device("cpu"), bf16):
            out = net(maps)
        loss, _ = criterion(out, targets)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        times.append(time.perf_counter() - t)
    return sum(times[1:]) / steps


@torch.no_grad()
def time_inference(net: DETRHead, b: int, reps: int, bf16: str, shape: tuple) -> float:
    net.eval()
    maps, _ = batch(b, 1, shape)
    with autocast(torch.device("cpu"), bf16):
        net(maps)
        t = time.perf_counter()
        for _ in range(reps):
            net(maps)
    net.train()
    return reps * b / (time.perf_counter() - t)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--steps", type=int, default=6, help="timed training steps per setting")
    p.add_argument("--batch", type=int, default=64, help="states per step (pretrain detector's --batch-size)")
    p.add_argument("--sizes", default="default,small-q32", help=f"comma-separated, of {', '.join(SIZES)}")
    p.add_argument("--precisions", default="fp32,bf16", help="comma-separated, of fp32, bf16 (bf16 autocast)")
    p.add_argument("--maps", default="layer4", help="comma-separated, of layer4, layer3 (pretrain detector's --map)")
    p.add_argument("--infer-batch", type=int, default=128, help="states per inference pass")
    p.add_argument("--budget", type=int, default=DETECTOR_SCALE["mini"]["steps"], help="steps to project the time of")
    a = parse_with_smoke(p, {"steps": 1, "batch": 4, "sizes": "small-q32", "precisions": "fp32", "infer_batch": 8})
    torch.set_num_threads(a.threads)
    print(machine())
    print(f"torch {torch.__version__}, {torch.get_num_threads()} thread(s), batch {a.batch}, {a.steps} timed steps")
    print("| map | size (enc, dec, ffn, queries) | params | precision | s / step | train img/s | infer img/s | "
          f"{a.budget} steps |")
    print("|---|---|---:|---|---:|---:|---:|---:|")
    criterion = SetCriterion(22, eos_coef=0.1)
    for map_name, name in [(m, n) for m in a.maps.split(",") for n in a.sizes.split(",")]:
        if map_name not in MAP_SHAPES:
            raise SystemExit(f"--maps: unknown map {map_name!r}; expected some of {', '.join(MAP_SHAPES)}")
        shape = MAP_SHAPES[map_name]
        if name not in SIZES:
            raise SystemExit(f"--sizes: unknown size {name!r}; expected some of {', '.join(SIZES)}")
        enc, dec, ffn, queries = SIZES[name]
        for precision in a.precisions.split(","):
            if precision not in ("fp32", "bf16"):
                raise SystemExit(f"--precisions: unknown {precision!r}; expected fp32 or bf16")
            bf16 = "on" if precision == "bf16" else "off"
            torch.manual_seed(0)
            net = DETRHead(shape[0], queries=queries, enc_layers=enc, dec_layers=dec, ffn=ffn).train()
            s = time_steps(net, criterion, a.batch, a.steps, bf16, shape)
            infer = time_inference(net, a.infer_batch, 3, bf16, shape)
            n = sum(q.numel() for q in net.parameters())
            print(f"| {map_name} | {name} ({enc}, {dec}, {ffn}, {queries}) | {n / 1e6:.1f} M | {precision} | "
                  f"{s:.2f} | {a.batch / s:.1f} | {infer:.0f} | {a.budget * s / 60:.0f} min |", flush=True)


if __name__ == "__main__":
    main()
