"""``--bf16 auto|on|off``: whether a forward pass runs under bf16 autocast."""

from __future__ import annotations

import torch

BF16_CHOICES = ("auto", "on", "off")


def native_bf16(device: torch.device) -> bool:
    """Whether bf16 has fast kernels on ``device``: a CUDA GPU that supports it, or a CPU for which oneDNN has
    bf16 kernels (AVX-512 or AMX). An AVX2-only CPU emulates bf16: on an AVX2 EPYC a SARPN step took 54 s
    under autocast (``bench/speed/perception.py`` measures both)."""
    if device.type == "cuda":
        return torch.cuda.is_bf16_supported()
    return device.type == "cpu" and bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())


def bf16_used(device: torch.device, bf16: str) -> bool:
    """What ``--bf16 auto|on|off`` means on ``device``: ``auto`` is on where bf16 is native (:func:`native_bf16`)."""
    if bf16 not in BF16_CHOICES:
        raise ValueError(f"bf16 {bf16!r}; expected auto, on or off")
    return bf16 == "on" or (bf16 == "auto" and native_bf16(device))


def autocast(device: torch.device, bf16: str) -> torch.autocast:
    """bf16 autocast where :func:`bf16_used` says so (a no-op context otherwise)."""
    return torch.autocast(device.type, dtype=torch.bfloat16, enabled=bf16_used(device, bf16))
