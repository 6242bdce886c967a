"""The arguments of the agents' commands: one dataclass per command, its field docs are the ``--help``.

CleanRL's ``Args`` habit: every hyperparameter is a field with a default and a one-line doc
(``field(metadata={"help": ...})``); :func:`add_arguments` turns a dataclass into argparse options
and :func:`from_namespace` back, and the full config is saved into every run directory.
Per-preset defaults (the pretraining budget, the extra views, the detector's and the training scale) are data,
``agents/recipes.toml``, read here (:func:`tables`); ``train``'s are resolved by :func:`agents.recipe.resolve_recipe`.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from acrg_bullet.data.parallel import BACKEND_HELP, RAY_ADDRESS_HELP

T = TypeVar("T")
RECIPES = Path(__file__).with_name("recipes.toml")


@functools.cache
def tables() -> dict[str, Any]:
    """``agents/recipes.toml`` with every table's ``extends`` merged in (read once; treat it as read-only)."""
    with RECIPES.open("rb") as f:
        doc = tomllib.load(f)
    return _extended(doc, doc, ())


def _extended(node: dict, doc: dict, trail: tuple[str, ...]) -> dict:
    """``node`` with the tables its ``extends`` names merged under its own keys, recursively."""
    out: dict[str, Any] = {}
    parents = node.get("extends", [])
    for name in [parents] if isinstance(parents, str) else parents:
        if name in trail:
            raise ValueError(f"{RECIPES}: `extends` loops: {' -> '.join(trail + (name,))}")
        _merge(out, _extended(_table(doc, name), doc, trail + (name,)))
    _merge(out, {k: _extended(v, doc, trail) if isinstance(v, dict) else v for k, v in node.items() if k != "extends"})
    return out


def _table(doc: dict, name: str) -> dict:
    """The table at the dotted ``name`` of the file, e.g. ``preset.mini.train``."""
    node: Any = doc
    for key in name.split("."):
        node = node.get(key) if isinstance(node, dict) else None
    if not isinstance(node, dict):
        raise ValueError(f"{RECIPES}: `extends` names {name!r}, which is no table of the file")
    return node


def _merge(into: dict, new: dict) -> None:
    """``new``'s keys into ``into``, over its own; tables on both sides merge key by key."""
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            _merge(into[k], v)
        else:
            into[k] = dict(v) if isinstance(v, dict) else v


def per_preset(key: str) -> dict[str, Any]:
    """Preset -> its ``key`` in ``agents/recipes.toml`` (``pretrain_steps``, ``extra_views``, ``repeats``, ...)."""
    return {name: preset[key] for name, preset in tables()["preset"].items()}


PRETRAIN_BUDGET: dict[str, int] = per_preset("pretrain_steps")
EXTRA_VIEWS: dict[str, int] = per_preset("extra_views")
DETECTOR_SCALE: dict[str, dict[str, int]] = per_preset("detector")


BF16_HELP = ("bf16 autocast: auto (where a one-second test finds bf16 matrix products at least 1.3x as fast: "
             "AMX, avx512_bf16, CUDA), on or off")


def _help(text: str, default: Any = dataclasses.MISSING, flag: str | None = None) -> Any:
    """A field with its help text; ``flag`` names its option when the field's name cannot (``--continue``)."""
    meta = {"help": text, **({"flag": flag} if flag else {})}
    if isinstance(default, list):  # a mutable default: each instance gets its own copy
        return field(default_factory=lambda: list(default), metadata=meta)
    return field(default=default, metadata=meta)


def _detector(text: str) -> Any:
    """A field whose default comes from the preset's ``detector`` table (:data:`DETECTOR_SCALE`)."""
    return _help(text + " (default: the preset's, [preset.<name>.detector] in agents/recipes.toml)", None)


def _scale(text: str) -> Any:
    """A field whose default comes from the preset's ``train`` table (a scale field of the recipe)."""
    return field(default=None, metadata={"help": text + " (default: the preset's and method's, agents/recipes.toml)",
                                         "scale": True})


@functools.cache
def scale_fields() -> frozenset[str]:
    """The :class:`TrainArgs` fields whose value left unset comes from ``agents/recipes.toml``."""
    return frozenset(f.name for f in dataclasses.fields(TrainArgs) if f.metadata.get("scale"))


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
    centre_weight: float = _help("weight of the object-centre loss (CenterNet's heatmap, size and offset of every "
                                 "target object, agents/perception/centres.py), so that the shared encoder holds "
                                 "boxes and the head detects them; 0: no centre head", 0.0)
    input_size: int = _help("the side frames are resized to before the encoder: 224 (ImageNet's) or e.g. 128, mini's "
                            "frames at their own size, for a third of the cost", 224)
    centre_stride: int = _help("the centre head's map: 8 (a pyramid over layer2 to layer4, 28 x 28), 16 (layer3 "
                               "and layer4) or 32 (layer4 alone, the first head's)", 8)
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
    detector: str = _help("oracle, oracle-noisy, centres (the backbone's own centre head: a checkpoint pretrained "
                          "with --centre-weight) or detr (the learned detector of `pretrain detector`); several, "
                          "comma-separated, share one encoder pass and write a store each", "oracle")
    detector_checkpoint: str | None = _help("detr: the detector checkpoint (default: "
                                            "<data>/<preset>/perception/detr/best.pt); centres: a detector "
                                            "network of its own (`pretrain backbone --centre-weight`; default: "
                                            "the backbone's own head)", None)
    org_threshold: float = _help("detr and centres: confidence an ORG row needs (ORG keeps the top-scoring "
                                 "detection per category above a threshold)", 0.3)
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


@dataclass
class TrainArgs:
    """``acrg-bench train``: imitation (where the method has it), then A3C; selection on val, never test.

    Fields left at None take the preset's (and method's) value from ``agents/recipes.toml``: the trainers read the
    arguments of :func:`agents.recipe.resolve_recipe`, never these.
    """

    method: str = _help("random, bc, bc-rnn, org, vtnet or acrg", "acrg")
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
    a3c_update: str = _help("episode: one optimiser step per episode, each episode of a lockstep rollout its own "
                            "gradient and step, as the public code's asynchronous workers take them (the step "
                            "counter equals the episode counter); rollout: one step per rollout of --envs "
                            "episodes with their loss averaged (the update before 2026-12-24)", "episode")
    a3c_frozen_encoder: bool = _help("VTNet, ACRG: the pretrained encoder stays fixed during A3C and its output Z is "
                                     "kept per (state, target), so that a frame costs the LSTM's passes "
                                     "(agents/train/encodings.py)", False)
    a3c_encodings: int = _help("with --a3c-frozen-encoder: Z kept per worker at most (float16, the least recently "
                               "used dropped; ACRG: 6 KB each)", 65536)
    bf16: str = _help(BF16_HELP + "; of the learning pass, off by default: its small matrices gain little "
                      "(bench/speed/train.py measures both)", "off")
    learn_chunk: int = _help("frames per checkpointed chunk of the learning pass beyond which the visual part is "
                             "recomputed in the backward: bounds a worker's memory, about 8 MB per ACRG frame and "
                             "15 per VTNet frame (0: no bound)", 32)
    imitation: str = _help("auto (attention pretraining for vtnet and acrg unless the variant skips it, DAgger "
                           "for bc, none for org; then DAgger as well where warm_start is 1), attention, dagger, "
                           "attention+dagger (the paper's pretraining, then DAgger of the whole agent as a warm "
                           "start for A3C) or none", "auto")
    base: str | None = _scale("the named base recipe (agents/recipes.toml [base.*]): paper (the paper's: imitation "
                              "pretraining of VTNet's and ACRG's transformer, none for ORG, then A3C) or dagger "
                              "(beyond the paper: that, then DAgger of the whole agent as A3C's warm start); an "
                              "explicit --warm-start picks the base it implies")
    warm_start: bool | None = _scale("1: auto imitation ends with DAgger of the whole agent, a warm start for A3C "
                                     "(set by the base recipe)")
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
    dagger_frozen_encoder: bool | None = _scale("1: DAgger leaves VTNet's and ACRG's visual encoder (all but the "
                                                "action embedding) as attention pretraining left it, and stores its "
                                                "output Z once per (room, target, state): a round then costs the "
                                                "LSTM's passes, not the transformer's (0: the whole agent trains)")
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
    dagger_val: bool | None = _scale("1: validate after every DAgger round, and keep the best round as best.pt "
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


@dataclass
class EvalArgs:
    """``acrg-bench eval``: a trained agent on a split's fixed episodes, argmax actions, evaluation step limits."""

    method: str = _help("random, bc, bc-rnn, org, vtnet or acrg", "acrg")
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

    methods: list[str] = _help("methods to compare", ["random", "bc", "bc-rnn", "org", "vtnet", "acrg"])
    variants: list[str] | None = _help("acrg variants, one row each (full = the default ACRG), e.g. full "
                                       "ohrg-only atdrg-only (Table III)", None)
    repeats: int | None = _help("training seeds per method (default: tiny 1, mini 3, paper 5)", None)
    preset: str = _help("preset: tiny, demo, mini, mini-wide, mini-full or paper", "mini")
    data_dir: str | None = _help("cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)", None)
    out: str | None = _help("results folder (default: results/<preset>/)", None)
    checkpoints: str | None = _help("folder of run folders <method>[-<variant>][-<store>]-s<seed>/ (default: "
                                    "<data>/<preset>/runs)", None)
    train: bool = _help("with --no-train a missing run is an error (default: train or resume it)", True)
    skip_missing: bool = _help("leave out a repeat that has no finished run (result.json) instead of training it; "
                               "the tables give each method's repeats, and a method with none is an error", False)
    base: str | None = _help("the base recipe of the repeats it trains: paper or dagger (default: the preset's, "
                             "agents/recipes.toml), or both (paper,dagger: one compare per base and bases.md, a row "
                             "per method and base); runs of another base than the preset's get folders of their own "
                             "(<method>-<base>-s<seed>), and the caption names it", None)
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
    # bc-rnn joins once the zoo holds a bc-rnn-mini agent (the zoo demo evaluates zoo agents only)
    methods: list[str] = _help("methods trained and compared", ["random", "bc", "bc-rnn", "org", "vtnet", "acrg"])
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
        elif kind == "bool | None":  # a switch whose unset value is the preset's: --dagger-val 1 (or true)
            p.add_argument(name, type=switch, default=None, metavar="{1,0}", help=text, dest=f.name)
        elif kind.startswith("list"):  # space- or comma-separated: --methods org vtnet, --methods org,vtnet
            p.add_argument(name, nargs="+", type=_comma_list, action=_Flatten, default=default, help=text)
        else:
            typ = int if kind.startswith("int") else float if kind.startswith("float") else str
            shown = "" if default is None else f" (default: {default})"
            p.add_argument(name, type=typ, default=default, help=text + shown, dest=f.name)
    return p


def switch(text: str) -> bool:
    """``1``/``true``/``yes``/``on`` or ``0``/``false``/``no``/``off`` as a bool (a switch's command-line value)."""
    words = {"1": True, "true": True, "yes": True, "on": True, "0": False, "false": False, "no": False, "off": False}
    if text.lower() not in words:
        raise argparse.ArgumentTypeError(f"{text!r}: expected 1 or 0 (true or false)")
    return words[text.lower()]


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
