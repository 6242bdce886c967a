"""The arguments of the agents' commands: one dataclass per command, its field docs are the ``--help``.

CleanRL's ``Args`` habit: every hyperparameter is a field with a default and a one-line doc
(``field(metadata={"help": ...})``); :func:`add_arguments` turns a dataclass into argparse options
and :func:`from_namespace` back, and the full config is saved into every run directory.
Per-preset defaults (the pretraining budget, the extra views, the training scale) live in
:data:`PRETRAIN_BUDGET`, :data:`EXTRA_VIEWS` and :data:`TRAIN_SCALE`, one place each.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass, field
from typing import Any, TypeVar

from acrg_bullet.data.parallel import BACKEND_HELP, RAY_ADDRESS_HELP, Backend

T = TypeVar("T")

# Optimiser steps of `pretrain` per preset (batch 16). mini: about 30 minutes on this 2-core machine
# (1,000 steps took 33 min at 2 threads, docs/log/2026-12-13-sarpn-first-mini-run.md). paper: about 14
# epochs over the paper preset's ~284,000 train samples (204,000 cached states + 80,000 extra views), for
# a GPU box (SARPN's release: 20 epochs from an ImageNet encoder).
PRETRAIN_BUDGET = {"tiny": 4, "demo": 1000, "mini": 1000, "mini-wide": 1000, "paper": 250_000}
# Off-grid views rendered live per train room, added to the cached states (see perception/views.py): in
# mini, 400 per room add 14 % to the 33,440 train states. Their gain on depth is not measured yet.
EXTRA_VIEWS = {"tiny": 4, "demo": 400, "mini": 400, "mini-wide": 400, "paper": 1000}


BF16_HELP = "bf16 autocast: auto (where bf16 has fast kernels: AVX-512, AMX, CUDA), on or off"


def _help(text: str, default: Any = dataclasses.MISSING, flag: str | None = None) -> Any:
    """A field with its help text; ``flag`` names its option when the field's name cannot (``--continue``)."""
    meta = {"help": text, **({"flag": flag} if flag else {})}
    if isinstance(default, list):  # a mutable default: each instance gets its own copy
        return field(default_factory=lambda: list(default), metadata=meta)
    return field(default=default, metadata=meta)


def _detector(text: str) -> Any:
    """A field whose default comes from the preset's :data:`DETECTOR_SCALE` entry."""
    return _help(text + " (default: the preset's, DETECTOR_SCALE in agents/config.py)", None)


def _scale(text: str) -> Any:
    """A field whose default comes from the preset's :data:`TRAIN_SCALE` entry."""
    return _help(text + " (default: the preset's, TRAIN_SCALE in agents/config.py)", None)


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
    depth_weights: str | None = _help("one of our SARPN checkpoints, or a zoo name, to start from (a fresh count)",
                                      None)
    continue_from: str | None = _help("continue a zoo backbone, e.g. zoo:sarpn-mini: its weights, a fresh optimiser, "
                                      "and the step count carried on (zoo add records the sum); the rate starts at "
                                      "--continue-lr with no warm-up and is cut by 10 at --lr-cut-at (0.8 if 0)",
                                      None, flag="--continue")
    continue_lr: float = _help("a continued run's starting rate: a third of a scratch run's, so that each "
                               "continuation refines instead of re-running the high-rate phase", 1e-4)
    steps: int | None = _help("optimiser steps (default: the preset's budget, PRETRAIN_BUDGET)", None)
    batch_size: int = _help("images per step", 16)
    lr: float = _help("Adam learning rate (3e-4 from scratch; SARPN's release used 1e-4 on an ImageNet encoder)", 3e-4)
    weight_decay: float = _help("Adam weight decay (SARPN's release: 1e-5)", 1e-5)
    lr_drops: int = _help("times the learning rate is cut by 10, evenly over the steps", 2)
    lr_cut_at: float = _help("instead of lr_drops' even cuts, one cut by 10 after this fraction of the steps "
                             "(e.g. 0.8; 0: the even cuts)", 0.0)
    presence_weight: float = _help("weight of the 22-way presence loss beside the depth loss (0: depth only)", 1.0)
    centre_weight: float = _help("weight of the object-centre loss on layer4 (CenterNet's heatmap, size and offset "
                                 "of every target object, agents/perception/centres.py), so that layer4 holds "
                                 "boxes for the detector; 0: no centre head", 0.0)
    extra_views: int | None = _help("off-grid live views per train room (default: EXTRA_VIEWS of the preset)", None)
    views_renderer: str = _help("renderer of the extra views: auto (EGL, else TinyRenderer), egl or tiny", "auto")
    val_every: int = _help("steps between validations (checkpoint selection on val rooms)", 400)
    val_states: int = _help("val states per validation (a fixed, seeded sample)", 256)
    test_states: int = _help("test states for the final metrics (a fixed, seeded sample)", 1024)
    probe_states: int = _help("train states that fit the linear probes and the mean-depth baseline", 2048)
    log_every: int = _help("steps between TensorBoard/CSV rows", 20)
    seed: int = _help("seed of sampling, augmentation and initialisation", 0)
    device: str = _help("auto, cpu or cuda", "auto")
    bf16: str = _help(BF16_HELP, "auto")
    threads: int = _help("torch CPU threads (0: one per core)", 0)
    resume: bool = _help("continue from the run folder's last checkpoint", False)


# `pretrain detector` per preset: optimiser steps, batch, and the transformer's size (frozen layer4 maps
# from a feature store, so a step runs no CNN; `bench/speed/detector.py` times each size). mini: the
# issue allows about 90 minutes of training here. The first sizes (2 encoder and 3 decoder layers,
# feed-forward 1024, 100 queries, batch 64) took 6.6 s a step at one thread on this AVX2 CPU beside two
# training runs, 11 hours for 6,000 steps (bf16 autocast: 15x slower still without AMX). One encoder
# and two decoder layers, feed-forward 512 and 32 queries took 1.3 s a step of 64 there: a mini state
# holds at most 15 target objects (train rooms; 2.5 on average), and the store pads the 32 rows to
# the DETR format's 100. 7,000 steps of 32 are 224,000 images, about 7 epochs of the 33,440 train
# states. paper: the first sizes, for a GPU box (not run).
_DETECTOR_SMALL = {"queries": 32, "enc_layers": 1, "dec_layers": 2, "ffn": 512}
DETECTOR_SCALE = {
    "tiny": {"steps": 4, "batch_size": 8, **_DETECTOR_SMALL},
    "mini": {"steps": 7000, "batch_size": 32, **_DETECTOR_SMALL},
    "paper": {"steps": 150_000, "batch_size": 64, "queries": 100, "enc_layers": 2, "dec_layers": 3, "ffn": 1024},
}
DETECTOR_SCALE["demo"] = DETECTOR_SCALE["mini-wide"] = DETECTOR_SCALE["mini"]


@dataclass
class DetectorArgs:
    """``acrg-bench pretrain detector``: the DETR-style detector on frozen backbone maps of the train rooms."""

    preset: str = _help("preset whose train rooms are trained on (val selects, test reports)", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str | None = _help("run folder (default: <data>/<preset>/perception/detr)", None)
    features: str = _help("feature store whose backbone maps it reads (frozen, so that a step runs no CNN)",
                          "oracle")
    map: str = _help("the map it reads: layer4 (the store's `resnet`, 512 x 7 x 7) or layer3 (256 x 14 x 14, "
                     "a store written with `features --layer3-map`: stride 16 for the small objects)", "layer4")
    steps: int | None = _detector("optimiser steps")
    batch_size: int | None = _detector("states per step")
    lr: float = _help("AdamW learning rate (DETR's transformer rate)", 1e-4)
    weight_decay: float = _help("AdamW weight decay (DETR's)", 1e-4)
    grad_clip: float = _help("gradient norm clip (DETR's 0.1)", 0.1)
    lr_drop: float = _help("fraction of the steps after which the learning rate is cut by 10 (DETR: 200 of 300 "
                           "epochs)", 0.67)
    queries: int | None = _detector("object queries, at most the DETR format's 100 rows (fewer are padded to 100 "
                                    "with no-object rows)")
    d_model: int = _help("transformer width: the row feature the agents read", 256)
    heads: int = _help("attention heads", 8)
    enc_layers: int | None = _detector("encoder layers (DETR's COCO model: 6; the 49 cells of a 7 x 7 map need "
                                       "fewer)")
    dec_layers: int | None = _detector("decoder layers (DETR's COCO model: 6), each with its auxiliary loss")
    ffn: int | None = _detector("feed-forward width (DETR's: 2048)")
    dropout: float = _help("dropout in the transformer", 0.1)
    eos_coef: float = _help("weight of the no-object class in the classification loss (DETR's)", 0.1)
    dn_groups: int = _help("DN-DETR's denoising groups: noised copies of every object as extra training queries, "
                           "each reconstructing its own object (DN-DETR: 5; 0: none)", 0)
    val_every: int = _help("steps between validations (best.pt by val mAP@0.5:0.95)", 500)
    val_states: int = _help("val states per validation (a fixed, seeded sample)", 512)
    test_states: int = _help("test states for the final mAP (a fixed, seeded sample; 0: all)", 0)
    log_every: int = _help("steps between TensorBoard/CSV rows", 50)
    seed: int = _help("seed of sampling and initialisation", 0)
    device: str = _help("auto, cpu or cuda", "auto")
    bf16: str = _help(BF16_HELP, "auto")
    threads: int = _help("torch CPU threads (0: one per core)", 0)
    resume: bool = _help("continue from the run folder's last checkpoint", False)

    def resolved(self) -> DetectorArgs:
        """A copy with every None field filled from the preset's :data:`DETECTOR_SCALE`."""
        if self.preset not in DETECTOR_SCALE:
            raise ValueError(f"unknown preset {self.preset!r}; expected one of {sorted(DETECTOR_SCALE)}")
        out = dataclasses.replace(self, **{k: v for k, v in DETECTOR_SCALE[self.preset].items()
                                           if getattr(self, k) is None})
        if not 1 <= out.queries <= 100:
            raise ValueError(f"queries {out.queries}; expected 1..100 (the DETR format's rows)")
        return out


@dataclass
class FeaturesArgs:
    """``acrg-bench features``: per-state perception outputs written into a feature store."""

    preset: str = _help("preset whose rooms (all splits) get features", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    checkpoint: str | None = _help("SARPN checkpoint: a run's best.pt or a zoo name, e.g. zoo:sarpn-mini (default: "
                                   "<data>/<preset>/perception/sarpn/best.pt)", None)
    backbone_weights: str | None = _help("torchvision ResNet18 state dict used as the backbone instead of "
                                         "the checkpoint's encoder", None)
    detector: str = _help("oracle, oracle-noisy or detr (the learned detector of `pretrain detector`); several, "
                          "comma-separated, share one encoder pass and write a store each", "oracle")
    detector_checkpoint: str | None = _help("detr: the detector checkpoint (default: "
                                            "<data>/<preset>/perception/detr/best.pt)", None)
    org_threshold: float = _help("detr: confidence an ORG row needs (ORG keeps the top-scoring detection per "
                                 "category above a threshold)", 0.3)
    store: str | None = _help("feature store name, what `train --features` reads (default: the detector's name); "
                              "comma-separated, one per detector, with several", None)
    noise_seed: int = _help("seed of the oracle-noisy detector", 0)
    rooms: list[str] | None = _help("only these rooms", None)
    batch_size: int = _help("states per forward pass", 64)
    depth_scales: int = _help("SARPN scales decoded for the per-row depths: 4 stops at 56 x 56, 1.47x fewer "
                              "MACs than all 5 (the effect on the row means is in docs/perception.md)", 4)
    depth_map: bool = _help("also store the predicted depth map at 28 x 28 (for figures)", False)
    layer3_map: bool = _help("also store the backbone's layer3 map, 256 x 14 x 14 (100 KB a state), which "
                             "`pretrain detector --map layer3` reads", False)
    device: str = _help("auto, cpu or cuda", "auto")
    bf16: str = _help("bf16 autocast of the encoder: off (the default: float32, so that every machine builds the "
                      "same store from the same zoo weights), on, or auto (on where bf16 is native); the store's "
                      "stamp names the precision", "off")
    threads: int = _help("torch CPU threads (0: one per core; with several workers or Ray: per room, 0 is 1)", 0)
    workers: int = _help("rooms written at once: local processes, or the local Ray instance's CPUs (1: this "
                         "process, one batched pass over the rooms in turn)", 1)
    backend: str = _help(BACKEND_HELP, "local")
    ray_address: str | None = _help(RAY_ADDRESS_HELP, None)


# `train` per preset: the fields of TrainArgs whose default is None. tiny is the test suite's few
# seconds. mini is the budget of docs/training.md: 50 minutes of one core per method (two runs side
# by side on this 2-core machine), one deterministic worker, the paper's attention pretraining cut to
# 4 epochs, then DAgger of the whole agent as a warm start (warm_start), then 400 episodes in which
# only the critic learns (critic_warmup), then A3C until the time limit, validating on 100 of the 400
# val episodes (DAgger rounds are validated only with --dagger-val 1: about 150 s a round for ACRG
# before the agents reused the encoder output of states seen before, ModelAgent(memo=...), about a third since).
# paper is the paper's schedule (2M episodes, 16 workers, no warm start).
TRAIN_SCALE: dict[str, dict[str, float]] = {
    "tiny": {"workers": 1, "envs": 2, "episodes": 8, "imitation_epochs": 1, "imitation_samples": 64,
             "dagger_rounds": 2, "dagger_episodes": 4, "dagger_epochs": 2, "warm_start": 0, "dagger_val": 0,
             "critic_warmup": 0, "val_every": 4, "dagger_done_weight": 1.0, "dagger_lr_pretrained": 0.0,
             "dagger_frozen_encoder": 0, "imitation_graph_epochs": 0, "val_episodes": 0, "checkpoint_every": 4,
             "log_every": 2, "time_limit": 0},
    "mini": {"workers": 1, "envs": 8, "episodes": 100_000, "imitation_epochs": 4, "imitation_samples": 2048,
             "dagger_rounds": 6, "dagger_episodes": 128, "dagger_epochs": 3, "warm_start": 1, "dagger_val": 0,
             "critic_warmup": 400, "val_every": 400, "dagger_done_weight": 1.0, "dagger_lr_pretrained": 0.0,
             "dagger_frozen_encoder": 0, "imitation_graph_epochs": 0, "val_episodes": 100, "checkpoint_every": 200,
             "log_every": 64, "time_limit": 50},
    "paper": {"workers": 16, "envs": 8, "episodes": 2_000_000, "imitation_epochs": 20, "imitation_samples": 0,
              "dagger_rounds": 10, "dagger_episodes": 2000, "dagger_epochs": 4, "warm_start": 0, "dagger_val": 0,
              "critic_warmup": 0, "val_every": 20_000, "dagger_done_weight": 1.0,
              "dagger_lr_pretrained": 0.0, "dagger_frozen_encoder": 0, "imitation_graph_epochs": 0,
              "val_episodes": 0, "checkpoint_every": 5000, "log_every": 1000, "time_limit": 0},
}
TRAIN_SCALE["mini-wide"] = TRAIN_SCALE["mini"]  # the same budget on 40 train rooms: what more rooms buy
TRAIN_SCALE["demo"] = TRAIN_SCALE["mini"]  # `acrg-bench demo` cuts it further (agents/demo.py)

# Per preset and method, what replaces TRAIN_SCALE's values: the recipes measured in docs/log (docs/training.md).
# On mini, ORG memorised the 6 x 128-episode DAgger set (0.96 of the expert's actions, 0.13 val success);
# 8 rounds of 1,024 episodes, 2 epochs each, took it to 0.28, bc's level, in 49 minutes. bc gets the same
# DAgger, so that the two are compared at one imitation budget (it scores as with 8 x 256: 0.27).
# Every DAgger round is validated on all 400 val episodes, as are the A3C validations (val_episodes 0).
BIG_DAGGER = {"dagger_rounds": 8, "dagger_episodes": 1024, "dagger_epochs": 2, "dagger_val": 1, "val_episodes": 0}
# VTNet costs about 8x ORG per step, so it got fewer episodes per round and one epoch, after an attention
# pretraining where it learns to read the target. At DAgger's 3e-4 for its pretrained transformer its DAgger
# accuracy fell 0.57 -> 0.37 and val success stayed 0; at 3e-5 it reached 0.26 on all 400 val episodes at 54
# minutes. Done weighs 3, as Done is about one label in eight: at weight 1 an ACRG seed never chose Done in
# rounds 1-4 (val 11.0 % on all 400), at 3 it stopped from round 1 and reached 19.75 % (demosarpn store).
# VTNet's and ACRG's recipe until 2026-12-22:
ATTENTION_DAGGER_MINI = {"imitation_epochs": 4, "imitation_samples": 16384, "dagger_rounds": 5,
                         "dagger_episodes": 512, "dagger_epochs": 1, "dagger_lr_pretrained": 3e-5,
                         "dagger_done_weight": 3.0, "dagger_val": 1, "val_episodes": 200, "time_limit": 60}
# Then DAgger with the pretrained encoder frozen and its output Z stored (a round costs the LSTM's passes), which
# buys bc's DAgger size, 1,024 episodes and 2 epochs a round, within the hour. ACRG also runs its graph in the
# last 2 of the 4 attention epochs (the paper's pretraining skips it, and frozen it would stay random). On store
# demosarpn-b (docs/log/2026-12-22-*.md): ACRG s0, s1 val 0.32 and 0.35 (200 episodes) at 60 minutes, against 0.265 and
# 0.235 with the graph left random and 0.24 (s0) for the former recipe; VTNet s0 0.295 after DAgger (44 minutes),
# then 0.325 in A3C.
FROZEN_DAGGER = {"dagger_frozen_encoder": 1, "dagger_episodes": 1024, "dagger_epochs": 2}
VTNET_MINI = {**ATTENTION_DAGGER_MINI, **FROZEN_DAGGER}
ACRG_MINI = {**VTNET_MINI, "imitation_graph_epochs": 2}
METHOD_SCALE: dict[str, dict[str, dict[str, float]]] = {
    "mini": {"bc": BIG_DAGGER, "org": {**BIG_DAGGER, "val_every": 800, "time_limit": 60}, "vtnet": VTNET_MINI,
             "acrg": ACRG_MINI},
}
METHOD_SCALE["mini-wide"] = METHOD_SCALE["demo"] = METHOD_SCALE["mini"]
IMITATION_MODES = ("auto", "attention", "dagger", "attention+dagger", "none")


@dataclass
class TrainArgs:
    """``acrg-bench train``: imitation (where the method has it), then A3C; selection on val, never test.

    Fields left at None take the preset's value from :data:`TRAIN_SCALE` (:meth:`resolved`).
    """

    method: str = _help("random, bc, org, vtnet or acrg", "acrg")
    variant: str | None = _help("the method's variant (default: the method's own)", None)
    preset: str = _help("preset whose train rooms are trained on (val selects the checkpoint)", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str | None = _help("run folder (default: <data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>)", None)
    features: str = _help("feature store the env serves observations from", "oracle")
    continue_from: str | None = _help("continue a zoo agent, e.g. zoo:acrg-mini: its weights, imitation skipped, A3C "
                                      "with its imitation-trained parameters at lr_pretrained; zoo add sums the "
                                      "episodes", None, flag="--continue")
    rooms: list[str] | None = _help("only these train rooms", None)
    seed: int = _help("seed of episodes, sampling, dropout and initialisation", 0)
    device: str = _help("auto, cpu or cuda (the workers' forward and backward passes)", "auto")
    threads: int = _help("torch CPU threads per A3C worker (1 with workers = cores; imitation uses threads x "
                         "workers)", 1)
    workers: int | None = _scale("A3C workers: Hogwild processes (1 runs in this process, deterministically), or "
                                 "Ray actors with --backend ray")
    backend: str = _help("local (this process or Hogwild processes) or ray (rollout actors on a Ray cluster; the "
                         "driver applies their gradients; a local instance unless --ray-address)", "local")
    ray_address: str | None = _help(RAY_ADDRESS_HELP, None)
    ray_max_staleness: int = _help("Ray: a gradient computed on weights more than this many updates old is "
                                   "dropped and its rollout rerun on fresh weights (0: 2 x workers)", 0)
    envs: int | None = _scale("environments per worker, stepped in lockstep with batched forward passes")
    episodes: int | None = _scale("A3C training episodes (bc: 0, behaviour cloning only)")
    max_steps: int = _help("training step limit per episode (one update per episode)", 50)
    lr: float = _help("SharedAdam learning rate of the parameters not pretrained", 1e-4)
    lr_pretrained: float = _help("learning rate of the parameters that imitation trained", 1e-5)
    adam_eps: float = _help("SharedAdam epsilon (public code: 1e-3; amsgrad, betas 0.9 / 0.999)", 1e-3)
    gamma: float = _help("discount", 0.99)
    tau: float = _help("GAE lambda", 1.0)
    entropy: float = _help("entropy bonus weight", 0.01)
    value_weight: float = _help("value loss weight (loss = policy + value_weight x value)", 0.5)
    grad_clip: float = _help("gradient norm clip of each A3C update", 100.0)
    bf16: str = _help(BF16_HELP + "; of the learning pass, off by default: its small matrices gain little "
                      "(bench/speed/train.py measures both)", "off")
    learn_chunk: int = _help("frames per checkpointed chunk of the learning pass beyond which the visual part is "
                             "recomputed in the backward: bounds a worker's memory, about 8 MB per ACRG frame and "
                             "15 per VTNet frame (0: no bound)", 32)
    imitation: str = _help("auto (attention pretraining for vtnet and acrg unless the variant skips it, DAgger "
                           "for bc, none for org; then DAgger as well where warm_start is 1), attention, dagger, "
                           "attention+dagger (the paper's pretraining, then DAgger of the whole agent as a warm "
                           "start for A3C) or none", "auto")
    warm_start: int | None = _scale("1: auto imitation ends with DAgger of the whole agent, a warm start for A3C")
    imitation_epochs: int | None = _scale("imitation epochs (attention pretraining)")
    imitation_samples: int | None = _scale("(state, target) samples per epoch, drawn anew each epoch (0: all)")
    imitation_graph_epochs: int | None = _scale("ACRG: the last N attention-pretraining epochs run the graph "
                                                "(Eqs. 1-4) as well (all of them if N >= imitation_epochs), which the "
                                                "paper's pretraining skips; with --dagger-frozen-encoder nothing "
                                                "else would train it (0: skipped throughout)")
    imitation_batch: int = _help("imitation batch size (states; DAgger: episodes x steps)", 128)
    imitation_lr: float = _help("AdamW learning rate of imitation", 1e-4)
    imitation_weight_decay: float = _help("AdamW weight decay of imitation", 1e-4)
    imitation_lr_step: int = _help("epochs between x0.1 cuts of the imitation learning rate (StepLR)", 10)
    imitation_clip: float = _help("gradient norm clip of imitation", 0.1)
    dagger_rounds: int | None = _scale("DAgger rounds (round 0 follows the expert)")
    dagger_episodes: int | None = _scale("episodes collected per DAgger round")
    dagger_epochs: int | None = _scale("epochs over the aggregated DAgger data per round")
    dagger_min_updates: int = _help("DAgger: at least this many AdamW updates per round (whole epochs over the "
                                    "aggregate, at least dagger_epochs; 0: off). One epoch over the first "
                                    "round's 512 expert episodes is about 30 updates, which left ACRG's fresh "
                                    "LSTM policy predicting one action on 2 of 3 mini seeds", 0)
    dagger_frozen_encoder: int | None = _scale("1: DAgger leaves VTNet's and ACRG's visual encoder (all but the action "
                                               "embedding) as attention pretraining left it, and stores its output Z "
                                               "once per (room, target, state): a round then costs the LSTM's passes, "
                                               "not the transformer's (0: the whole agent trains)")
    dagger_lr: float = _help("AdamW learning rate of DAgger (0.1 x per 10 rounds)", 3e-4)
    dagger_lr_pretrained: float | None = _scale("AdamW learning rate in DAgger of the parameters that attention "
                                                "pretraining trained (0: dagger_lr), so that the pretrained "
                                                "transformer moves slower than the fresh policy, as A3C's "
                                                "lr_pretrained (VTNet on mini: 3e-5; at 3e-4 it never learned)")
    dagger_beta: float = _help("round r follows the expert with probability beta^r, else the learner", 0.5)
    dagger_action_dropout: float = _help("DAgger: probability that a step's previous action is hidden (zeros) in "
                                         "training, so that the policy cannot just repeat the expert's last "
                                         "action (the copycat problem of imitation with history)", 0.0)
    dagger_done_weight: float | None = _scale("DAgger: cross-entropy weight of the Done label (the other actions "
                                              "weigh 1): Done is one label in eight of the expert's rollouts (mini), "
                                              "rarer once the learner wanders, and early greedy policies never stop")
    dagger_val: int | None = _scale("1: validate after every DAgger round, and keep the best round as best.pt "
                                    "(selection on val, as in A3C)")
    critic_warmup: int | None = _scale("first A3C episodes in which only the critic learns (the value loss on the "
                                       "critic's own parameters; the policy and its features stay as imitation "
                                       "left them), so that A3C's first advantages are not an untrained critic's")
    val_every: int | None = _scale("A3C episodes between validations (keeps best.pt by val success)")
    val_episodes: int | None = _scale("val episodes per validation (0: all; fewer are taken evenly spaced over "
                                      "the file, so over every val room)")
    val_max_steps: int | None = _help("step limit of validation episodes (default: the task's 100 / 200; "
                                      "smaller only for smoke tests)", None)
    val_envs: int = _help("environments stepped together in validation", 8)
    checkpoint_every: int | None = _scale("A3C episodes between checkpoints (last.pt)")
    log_every: int | None = _scale("A3C episodes between TensorBoard/CSV rows")
    time_limit: float | None = _scale("wall-clock budget of the whole run in minutes, imitation included (0: "
                                      "none): the epoch, DAgger round or A3C rollout that crosses it is the last "
                                      "(later imitation stages and A3C are skipped), then a validation")
    resume: bool = _help("continue from the run folder's last checkpoint", False)

    def resolved(self) -> TrainArgs:
        """A copy with every None scale field filled from the preset's :data:`TRAIN_SCALE`, overridden by the
        method's :data:`METHOD_SCALE` (bc: 0 episodes)."""
        if self.preset not in TRAIN_SCALE:
            raise ValueError(f"unknown preset {self.preset!r}; expected one of {sorted(TRAIN_SCALE)}")
        if self.imitation not in IMITATION_MODES:
            raise ValueError(f"imitation {self.imitation!r}; expected one of {', '.join(IMITATION_MODES)}")
        Backend(self.backend, address=self.ray_address)  # a bad name, or an address without ray: a clear error
        scale = {**TRAIN_SCALE[self.preset], **METHOD_SCALE.get(self.preset, {}).get(self.method, {})}
        if self.method == "bc":
            scale["episodes"] = 0  # the reactive baseline is behaviour cloning only
        fill = {k: v for k, v in scale.items() if getattr(self, k) is None}
        out = dataclasses.replace(self, **fill)
        if out.imitation_graph_epochs and self.method != "acrg":
            raise ValueError(f"imitation_graph_epochs={out.imitation_graph_epochs}: only ACRG has a graph to "
                             f"pretrain (method {self.method}); leave it at 0")
        return out


@dataclass
class EvalArgs:
    """``acrg-bench eval``: a trained agent on a split's fixed episodes, argmax actions, evaluation step limits."""

    method: str = _help("random, bc, org, vtnet or acrg", "acrg")
    checkpoint: str | None = _help("the run's checkpoint (best.pt: chosen on val) or a zoo agent, e.g. zoo:acrg-mini; "
                                   "not for random", None)
    split: str = _help("val or test (test only reports: checkpoints are chosen on val)", "val")
    preset: str | None = _help("preset of the episodes (default: the checkpoint's)", None)
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    features: str | None = _help("feature store (default: the one the run trained on)", None)
    out: str | None = _help("folder for records.json and summary.json (default: eval-<split> beside the "
                            "checkpoint; random: <data>/<preset>/runs/random-s<seed>/eval-<split>)", None)
    episodes: int | None = _help("only this many episodes, evenly spaced over the file so over every room "
                                 "(default: all)", None)
    envs: int = _help("environments stepped together (the records do not depend on it)", 8)
    seed: int = _help("random's action stream", 0)
    threads: int = _help("torch CPU threads", 1)
    allow_dirty: bool = _help("evaluate from a tree with uncommitted changes (refused otherwise: a result comes "
                              "from a commit); recorded in summary.json", False)


@dataclass
class CompareArgs:
    """``acrg-bench compare``: every method's repeats trained (where missing) and evaluated on test; the tables."""

    methods: list[str] = _help("methods to compare", ["random", "bc", "org", "vtnet", "acrg"])
    variants: list[str] | None = _help("acrg variants, one row each (full = the default ACRG), e.g. full "
                                       "ohrg-only atdrg-only (Table III)", None)
    repeats: int | None = _help("training seeds per method (default: tiny 1, mini 3, paper 5)", None)
    preset: str = _help("preset: tiny, demo, mini, mini-wide or paper", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str | None = _help("results folder (default: results/<preset>/)", None)
    checkpoints: str | None = _help("folder of run folders <method>[-<variant>][-<store>]-s<seed>/ (default: "
                                    "<data>/<preset>/runs)", None)
    train: bool = _help("with --no-train a missing run is an error (default: train or resume it)", True)
    skip_missing: bool = _help("leave out a repeat that has no finished run (result.json) instead of training it; "
                               "the tables give each method's repeats, and a method with none is an error", False)
    archive: str | None = _help("folder of archived runs (e.g. docs/results/mini/runs): each evaluated repeat's "
                                "small outputs (config, result, log.csv, test records) are copied there, and a "
                                "repeat whose run is not on this machine is taken from its archived records", None)
    split: str = _help("the split reported (test; val only to inspect selection)", "test")
    features: str = _help("feature store the agents read; several, comma-separated (e.g. oracle,oracle-noisy,detr): "
                          "one compare per store into <out>/<store>/, and perception.md with every method under "
                          "every store", "oracle")
    envs: int = _help("environments stepped together in evaluation", 8)
    episodes: int | None = _help("evaluate only this many of the split's episodes, evenly spaced over every room "
                                 "(a quick look, e.g. the demo; the tables say so; default: all)", None)
    seed: int = _help("seed of the bootstrap intervals", 0)
    threads: int = _help("torch CPU threads", 1)
    note: str = _help("words added to the tables' and figures' caption (e.g. the demo's budget)", "")
    zoo: bool = _help("evaluate the zoo's agents (weights/: <method>-<preset>) instead of training any: one seed "
                      "each, a table of its own (zoo.md) beside the manifest's numbers, on the store each agent "
                      "records", False)
    allow_dirty: bool = _help("compare from a tree with uncommitted changes (refused otherwise: a result comes "
                              "from a commit); recorded in compare.json and the caption", False)


@dataclass
class DemoArgs:
    """``acrg-bench demo``: the pipeline end to end (build, pretrain, features, train, compare) on a demo budget."""

    preset: str = _help("preset (the demo's budget is sized for demo: 12 of mini's rooms)", "demo")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str = _help("folder for the pictures, the results and stages.json", "out/demo")
    methods: list[str] = _help("methods trained and compared", ["random", "bc", "org", "vtnet", "acrg"])
    pretrain_steps: int = _help("SARPN pretraining steps (batch 16)", 120)
    train_minutes: float = _help("wall-clock budget of the continued run (zoo demo), or of each method's training "
                                 "with --from-scratch, imitation included", 3.0)
    episodes: int = _help("test episodes evaluated per method, spread over the test rooms", 80)
    workers: int = _help("parallel cache builders and feature writers (processes)", 2)
    threads: int = _help("torch CPU threads (0: one per core)", 0)
    from_scratch: bool = _help("the former demo: pretrain SARPN, build the store `demo`, train every method for "
                               "train_minutes and compare (its agents barely learn); default: the zoo's agents", False)


def add_arguments(p: argparse.ArgumentParser, cls: type, exclude: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """One ``--option`` per field of dataclass ``cls`` (but ``exclude``), its metadata help and default in the help."""
    for f in dataclasses.fields(cls):
        if f.name in exclude:
            continue
        name = f.metadata.get("flag") or "--" + f.name.replace("_", "-")
        default = f.default_factory() if f.default is dataclasses.MISSING and \
            f.default_factory is not dataclasses.MISSING else f.default
        text = f.metadata.get("help", "")
        kind = str(f.type)
        if kind == "bool" and default is True:
            p.add_argument("--no-" + f.name.replace("_", "-"), dest=f.name, action="store_false", help=text)
        elif kind == "bool":
            p.add_argument(name, action="store_true", help=text)
        elif kind.startswith("list"):  # space- or comma-separated: --methods org vtnet, --methods org,vtnet
            p.add_argument(name, nargs="+", type=_comma_list, action=_Flatten, default=default, help=text)
        else:
            typ = int if kind.startswith("int") else float if kind.startswith("float") else str
            shown = "" if default is None else f" (default: {default})"
            p.add_argument(name, type=typ, default=default, help=text + shown, dest=f.name)
    return p


def _comma_list(text: str) -> list[str]:
    return [part for part in text.split(",") if part]


class _Flatten(argparse.Action):
    """``nargs="+"`` of comma lists, flattened: ``org,vtnet acrg`` -> ``["org", "vtnet", "acrg"]``."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, [item for group in values for item in group])


def from_namespace(cls: type[T], ns: argparse.Namespace, **override: Any) -> T:
    """The dataclass ``cls`` from the parsed options (fields absent from ``ns`` keep their defaults)."""
    values = {f.name: getattr(ns, f.name) for f in dataclasses.fields(cls) if hasattr(ns, f.name)}
    return cls(**{**values, **override})
