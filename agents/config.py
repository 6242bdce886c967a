"""The arguments of the agents' commands: one dataclass per command, its field docs are the ``--help``.

CleanRL's ``Args`` habit: every hyperparameter is a field with a default and a one-line doc
(``field(metadata={"help": ...})``); :func:`add_arguments` turns a dataclass into argparse options
and :func:`from_namespace` back, and the full config is saved into every run directory.
Per-preset defaults (the pretraining budget, the extra views) live in :data:`PRETRAIN_BUDGET` and
:data:`EXTRA_VIEWS`, one place each.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass, field
from typing import Any, TypeVar

T = TypeVar("T")

# Optimiser steps of `pretrain` per preset (batch 16): mini is sized to about 30 minutes on this
# 2-core machine (bench/bench_perception.py gives the images per second); paper is SARPN's own
# schedule, 20 epochs of batch 16 over the train states, for a GPU box.
PRETRAIN_BUDGET = {"tiny": 4, "mini": 1000, "paper": 250_000}
# Off-grid views rendered live per train room, added to the cached states (see perception/views.py).
EXTRA_VIEWS = {"tiny": 4, "mini": 400, "paper": 1000}


def _help(text: str, default: Any = dataclasses.MISSING) -> Any:
    return field(default=default, metadata={"help": text})


@dataclass
class PretrainArgs:
    """``acrg-bench pretrain {depth,backbone,depth-baseline}``: perception pretraining on the train rooms."""

    model: str = _help("what to train: sarpn (depth + presence head; its encoder is the backbone), "
                       "backbone (encoder + presence head only) or small (the FastDepth-class depth baseline)",
                       "sarpn")
    preset: str = _help("preset whose train rooms are trained on (val selects, test reports)", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str | None = _help("run folder (default: <data>/<preset>/perception/<model>)", None)
    encoder: str = _help("ResNet encoder: resnet18, resnet34 or resnet50", "resnet18")
    backbone_weights: str | None = _help("torchvision ResNet state dict to start the encoder from", None)
    depth_weights: str | None = _help("one of our SARPN checkpoints to start from", None)
    steps: int | None = _help("optimiser steps (default: the preset's budget, PRETRAIN_BUDGET)", None)
    batch_size: int = _help("images per step", 16)
    lr: float = _help("Adam learning rate (3e-4 from scratch; SARPN's release used 1e-4 on an ImageNet encoder)", 3e-4)
    weight_decay: float = _help("Adam weight decay (SARPN's release: 1e-5)", 1e-5)
    lr_drops: int = _help("times the learning rate is cut by 10, evenly over the steps", 2)
    presence_weight: float = _help("weight of the 22-way presence loss beside the depth loss (0: depth only)", 1.0)
    extra_views: int | None = _help("off-grid live views per train room (default: EXTRA_VIEWS of the preset)", None)
    views_renderer: str = _help("renderer of the extra views: auto (EGL, else TinyRenderer), egl or tiny", "auto")
    val_every: int = _help("steps between validations (checkpoint selection on val rooms)", 400)
    val_states: int = _help("val states per validation (a fixed, seeded sample)", 256)
    test_states: int = _help("test states for the final metrics (a fixed, seeded sample)", 1024)
    probe_states: int = _help("train states that fit the linear probes and the mean-depth baseline", 2048)
    log_every: int = _help("steps between TensorBoard/CSV rows", 20)
    seed: int = _help("seed of sampling, augmentation and initialisation", 0)
    device: str = _help("auto, cpu or cuda", "auto")
    bf16: str = _help("bf16 autocast: auto (on CPU and CUDA), on or off", "auto")
    threads: int = _help("torch CPU threads (0: one per core)", 0)
    resume: bool = _help("continue from the run folder's last checkpoint", False)


@dataclass
class FeaturesArgs:
    """``acrg-bench features``: per-state perception outputs written into a feature store."""

    preset: str = _help("preset whose rooms (all splits) get features", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    checkpoint: str | None = _help("SARPN checkpoint (default: <data>/<preset>/perception/sarpn/best.pt)", None)
    backbone_weights: str | None = _help("torchvision ResNet18 state dict used as the backbone instead of "
                                         "the checkpoint's encoder", None)
    detector: str = _help("oracle or oracle-noisy", "oracle")
    noise_seed: int = _help("seed of the oracle-noisy detector", 0)
    rooms: list[str] | None = _help("only these rooms", None)
    batch_size: int = _help("states per forward pass", 64)
    depth_scales: int = _help("SARPN scales decoded for the per-row depths: 4 stops at 56 x 56, 1.47x fewer "
                              "MACs than all 5 (the effect on the row means is in docs/perception.md)", 4)
    depth_map: bool = _help("also store the predicted depth map at 28 x 28 (for figures)", False)
    device: str = _help("auto, cpu or cuda", "auto")
    bf16: str = _help("bf16 autocast: auto, on or off", "auto")
    threads: int = _help("torch CPU threads (0: one per core)", 0)


def add_arguments(p: argparse.ArgumentParser, cls: type, exclude: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """One ``--option`` per field of dataclass ``cls`` (but ``exclude``), its metadata help and default in the help."""
    for f in dataclasses.fields(cls):
        if f.name in exclude:
            continue
        name = "--" + f.name.replace("_", "-")
        default = f.default
        text = f.metadata.get("help", "")
        kind = str(f.type)
        if kind == "bool":
            p.add_argument(name, action="store_true", help=text)
        elif kind.startswith("list"):
            p.add_argument(name, nargs="+", default=default, help=text)
        else:
            typ = int if kind.startswith("int") else float if kind.startswith("float") else str
            shown = "" if default is None else f" (default: {default})"
            p.add_argument(name, type=typ, default=default, help=text + shown)
    return p


def from_namespace(cls: type[T], ns: argparse.Namespace, **override: Any) -> T:
    """The dataclass ``cls`` from the parsed options (fields absent from ``ns`` keep their defaults)."""
    values = {f.name: getattr(ns, f.name) for f in dataclasses.fields(cls) if hasattr(ns, f.name)}
    return cls(**{**values, **override})
