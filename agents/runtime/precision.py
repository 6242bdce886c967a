"""``--bf16 auto|on|off``: whether a forward pass runs under bf16 autocast.

``auto`` decides by measurement: bf16 where its matrix products run at least :data:`BF16_MIN_GAIN` times as
fast as float32's in a one-second test at the start (:func:`matmul_rates`, once per process and thread count).
CPUs differ by more than a factor of 100 here: an AVX2-only EPYC emulates bf16 (a SARPN step under autocast
took 54 s, 15x fp32), an EPYC with avx512_bf16 runs its products about 2.5x fp32, and AMX about 8x.
"""

from __future__ import annotations

import functools
import time

import torch

BF16_CHOICES = ("auto", "on", "off")
BF16_MIN_GAIN = 1.3  # auto takes bf16 where its products are at least this much faster: rounding is not free
RATE_SIZE = 512  # the test's square matrices: the size of SARPN's and the transformers' larger products
RATE_SECONDS = 0.5  # per precision


@functools.cache
def _rates(threads: int) -> dict[str, float]:
    out = {}
    gen = torch.Generator().manual_seed(0)  # its own generator: the test leaves torch's global stream alone
    for name, dtype in (("fp32", torch.float32), ("bf16", torch.bfloat16)):
        a, b = (torch.randn(RATE_SIZE, RATE_SIZE, generator=gen).to(dtype) for _ in range(2))
        a @ b  # warm-up: oneDNN's first call picks its kernel
        reps, t0 = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - t0) < RATE_SECONDS:
            a @ b
            reps += 1
        out[name] = round(2 * RATE_SIZE**3 * reps / elapsed / 1e9, 1)
    return out


def matmul_rates() -> dict[str, float]:
    """GFLOP/s of :data:`RATE_SIZE`-square matrix products in float32 and bfloat16 on this CPU, at torch's current
    thread count (measured once per process and thread count, about a second)."""
    return _rates(torch.get_num_threads())


def native_bf16(device: torch.device) -> bool:
    """Whether bf16 pays on ``device``: a CUDA GPU that supports it, or a CPU whose oneDNN has bf16 kernels and
    whose measured bf16 products are at least :data:`BF16_MIN_GAIN` times float32's (:func:`matmul_rates`)."""
    if device.type == "cuda":
        return torch.cuda.is_bf16_supported()
    if device.type != "cpu" or not torch.ops.mkldnn._is_mkldnn_bf16_supported():
        return False
    rates = matmul_rates()
    return rates["bf16"] >= BF16_MIN_GAIN * rates["fp32"]


def bf16_used(device: torch.device, bf16: str) -> bool:
    """What ``--bf16 auto|on|off`` means on ``device``: ``auto`` is on where bf16 pays (:func:`native_bf16`)."""
    if bf16 not in BF16_CHOICES:
        raise ValueError(f"bf16 {bf16!r}; expected auto, on or off")
    return bf16 == "on" or (bf16 == "auto" and native_bf16(device))


def precision_record(device: torch.device, bf16: str) -> dict:
    """What a run's ``config.json`` records of its precision: the flag, the choice, and on a CPU with ``auto``
    the measured rates that made it."""
    record: dict = {"bf16": bf16, "bf16_used": bf16_used(device, bf16)}
    if bf16 == "auto" and device.type == "cpu":
        record.update(matmul_gflops=matmul_rates(), min_gain=BF16_MIN_GAIN)
    return record


def autocast(device: torch.device, bf16: str) -> torch.autocast:
    """bf16 autocast where :func:`bf16_used` says so (a no-op context otherwise)."""
    return torch.autocast(device.type, dtype=torch.bfloat16, enabled=bf16_used(device, bf16))
