"""Images per second of the perception models at 224 px, fp32 and bf16, on one thread.

Usage: ``python -m bench.speed.perception [--threads 1] [--iters 2] [--configs nchw-fp32 cl-fp32 cl-bf16]``.

First the float32 and bf16 rates of a 2048 x 2048 (``--matmul``) matrix product (the denominators: a conv net
gets a share of them), then for SARPN-ResNet18, the FastDepth-class SmallDepthNet and the ResNet18
backbone alone (``levels``): inference (``--batch`` 32, eval, no grad) and training (16, forward,
loss, backward and an Adam step; the backbone trains through its presence head), in fp32 and in
``torch.autocast("cpu", dtype=torch.bfloat16)``: by default fp32 in the plain NCHW layout (the
reference) and fp32 and bf16 in channels-last, the layout oneDNN is fastest in (add ``nchw-bf16``
to see bf16 without it). About 3 minutes on a quiet core.
Each figure is the best of ``--iters`` timed runs after one warm-up: on a shared machine, the
fastest run is the one least disturbed. MACs are torch FlopCounterMode FLOPs / 2.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

import torch
import torch.nn.functional as F
from torch import nn

from agents.perception.backbone import PresenceHead, count_macs, resnet18
from agents.perception.depth_baselines import SmallDepthNet
from agents.perception.sarpn import SARPN, sarpn_loss
from agents.runtime.precision import native_bf16
from bench.common import machine, parse_with_smoke

SIDE = 224


def best_time(fn: Callable[[], object], iters: int) -> float:
    fn()  # warm-up: oneDNN picks and caches its kernels on the first call
    times = []
    for _ in range(iters):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def matmul_gflops(dtype: torch.dtype, n: int = 2048, iters: int = 5) -> float:
    a, b = torch.randn(n, n, dtype=dtype), torch.randn(n, n, dtype=dtype)
    return 2 * n ** 3 / best_time(lambda: a @ b, iters) / 1e9


class Backbone(nn.Module):
    """The ResNet18 as the feature store runs it (levels) plus the presence head for training."""

    def __init__(self) -> None:
        super().__init__()
        self.encoder = resnet18()
        self.head = PresenceHead()

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        return self.encoder.levels(x)


def train_loss(name: str, model: nn.Module, x: torch.Tensor, gt: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    if name == "backbone":
        return F.binary_cross_entropy_with_logits(model.head(model(x)[-1]).float(), labels)
    return sarpn_loss(model(x), gt)[0]


def rates(name: str, model: nn.Module, bf16: bool, channels_last: bool, iters: int,
          batch: int = 32) -> tuple[float, float]:
    """(inference, training) images per second, inference at ``batch`` and training at half of it."""
    fmt = torch.channels_last if channels_last else torch.contiguous_format
    model = model.to(memory_format=fmt)
    autocast = lambda: torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16)  # noqa: E731
    x = torch.randn(batch, 3, SIDE, SIDE).contiguous(memory_format=fmt)

    def infer() -> None:
        with torch.no_grad(), autocast():
            model(x)

    model.eval()
    inference = len(x) / best_time(infer, iters)
    half = max(1, batch // 2)
    xt = x[:half].contiguous(memory_format=fmt)
    gt = 1 + 3 * torch.rand(half, 1, SIDE, SIDE)
    labels = (torch.rand(half, 22) < 0.3).float()
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)

    def step() -> None:
        with autocast():
            loss = train_loss(name, model, xt, gt, labels)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    model.train()
    training = len(xt) / best_time(step, iters)
    return inference, training


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--iters", type=int, default=2, help="timed runs per figure, after one warm-up")
    ap.add_argument("--configs", nargs="+", default=["nchw-fp32", "cl-fp32", "cl-bf16"],
                    choices=["nchw-fp32", "nchw-bf16", "cl-fp32", "cl-bf16"], help="memory format - dtype")
    ap.add_argument("--models", nargs="+", default=["sarpn", "small", "backbone"],
                    choices=["sarpn", "small", "backbone"])
    ap.add_argument("--batch", type=int, default=32, help="inference batch; training takes half of it")
    ap.add_argument("--matmul", type=int, default=2048, help="side of the timed matrix product")
    args = parse_with_smoke(ap, {"iters": 1, "configs": ["nchw-fp32"], "batch": 2, "matmul": 256})
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    print(machine())
    print(f"{len(os.sched_getaffinity(0))} core(s) usable; torch {torch.__version__}, "
          f"{torch.get_num_threads()} thread(s)")
    fp32, bf16 = matmul_gflops(torch.float32, args.matmul), matmul_gflops(torch.bfloat16, args.matmul)
    print(f"matmul {args.matmul}^2: fp32 {fp32:.0f} GFLOP/s, bf16 {bf16:.0f} GFLOP/s (x{bf16 / fp32:.1f}); "
          f"--bf16 auto picks {'bf16' if native_bf16(torch.device('cpu')) else 'fp32'} here")
    builders = {"sarpn": lambda: SARPN(resnet18()), "small": SmallDepthNet, "backbone": Backbone}
    print(f"{'model':9s} {'GMAC':>5s} {'params':>7s} {'format':6s} {'dtype':5s} {'infer/s':>8s} {'train/s':>8s} "
          f"{'infer GFLOP/s':>13s}")
    for name in args.models:
        model = builders[name]()
        macs = count_macs(model.eval(), torch.randn(1, 3, SIDE, SIDE))
        # Parameters that run at feature time: not the ImageNet fc, not the presence head.
        params = sum(p.numel() for n, p in model.named_parameters() if not n.startswith(("encoder.fc.", "head.")))
        for config in args.configs:
            fmt, dtype = config.split("-")
            inf, tr = rates(name, model, dtype == "bf16", fmt == "cl", args.iters, args.batch)
            print(f"{name:9s} {macs / 1e9:5.2f} {params / 1e6:6.2f}M {fmt:6s} {dtype:5s} {inf:8.1f} {tr:8.1f} "
                  f"{2 * macs * inf / 1e9:13.0f}", flush=True)


if __name__ == "__main__":
    main()
