"""``acrg-bench pretrain``: SARPN depth and the backbone's presence head, trained on the train rooms' renders.

One readable loop (CleanRL style) serves the three models of :class:`~.perception_net.PerceptionNet`
(``sarpn``, ``backbone``, ``small``); :mod:`.scoring` measures them.

Samples are the train rooms' cached states plus extra off-grid views (:mod:`.data`, :mod:`.views`),
frames resized to 224 x 224. Loss: SARPN's multi-scale loss (:func:`~.sarpn.sarpn_loss`) plus
``presence_weight`` times the presence head's binary cross-entropy, plus with ``centre_weight`` the
object-centre head's CenterNet loss at ``centre_stride`` (:mod:`.centres`; its own mAP is logged).
Adam (SARPN's release: lr 1e-4, weight decay 1e-5), the rate cut by 10 ``lr_drops`` times evenly over the steps. Every
``val_every`` steps the val rooms' depth metrics select ``best.pt``; the test rooms are measured
once, at the end, with the best checkpoint. Checkpoints are atomic and carry the optimiser and
random states, so ``--resume`` continues exactly; a non-finite loss stops the run with the last
good checkpoint kept. TensorBoard scalars and a CSV go into the run folder.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from acrg_bullet.data.presets import get_preset
from acrg_bullet.data.zoo import Zoo
from acrg_bullet.roomspec.folders import code_version
from acrg_bullet.roomspec.io import atomic_write
from agents.config import EXTRA_VIEWS, PRETRAIN_BUDGET, PretrainArgs
from agents.perception.centres import centre_loss, centre_targets, weighted_centre_loss
from agents.perception.data import PerceptionSamples, augment, fixed_sample
from agents.perception.depth_baselines import MeanDepth
from agents.perception.figures import box_figure, depth_figure
from agents.perception.perception_checkpoint import (
    load_checkpoint,
    load_encoder_weights,
    load_start_weights,
    save_checkpoint,
)
from agents.perception.perception_net import PerceptionNet, to_input
from agents.perception.sarpn import sarpn_loss
from agents.perception.scoring import (
    backbone_probes,
    evaluate,
    evaluate_mean,
    pooled_features,
    predict_boxes,
    predict_states,
)
from agents.runtime.checkpoints import weights_hash
from agents.runtime.device import pick_device
from agents.runtime.logs import RunLog
from agents.runtime.nan_guard import check_finite
from agents.runtime.precision import autocast, bf16_used, precision_record
from agents.runtime.run_folders import PERCEPTION, preset_root, run_folder
from agents.runtime.threads import set_threads

log = logging.getLogger(__name__)


# --- set-up helpers ------------------------------------------------------------------------------
def lr_at(step: int, args: PretrainArgs, steps: int) -> float:
    """Step decay: ``lr / 10**k`` after the k-th of ``lr_drops`` even cuts, or one cut at ``lr_cut_at`` x steps."""
    if not 0.0 <= args.lr_cut_at < 1.0:
        raise ValueError(f"lr_cut_at {args.lr_cut_at}; expected a fraction of the steps in [0, 1)")
    if args.lr_cut_at > 0:
        return args.lr * (0.1 if step >= args.lr_cut_at * steps else 1.0)
    k = min(args.lr_drops, step * (args.lr_drops + 1) // max(steps, 1))
    return args.lr * 0.1**k


def schedule_args(args: PretrainArgs) -> PretrainArgs:
    """The arguments :func:`lr_at` runs on: a continued run (``--continue``) starts at ``continue_lr`` and makes
    one cut by 10 at ``lr_cut_at`` (0.8 when that is 0), so that repeated continuations never rerun the high rate."""
    if not args.continue_from:
        return args
    return replace(args, lr=args.continue_lr, lr_cut_at=args.lr_cut_at or 0.8)


def schedule(args: PretrainArgs) -> dict:
    """The learning-rate schedule in words and numbers, for the run's config."""
    a = schedule_args(args)
    cuts = f"one cut by 10 at {a.lr_cut_at:.0%} of the steps" if a.lr_cut_at else f"{a.lr_drops} even cuts by 10"
    return {"start": a.lr, "cuts": cuts, "warmup": None, "continued": bool(args.continue_from)}


def continued_from(args: PretrainArgs) -> dict | None:
    """What a ``--continue`` run starts from: the entry, its sha256 and its cumulative count (None from scratch)."""
    if not args.continue_from:
        return None
    if args.depth_weights:
        raise ValueError("pass --continue or --depth-weights, not both: --continue carries the zoo entry's count, "
                         "--depth-weights starts a fresh one")
    entry = Zoo().resolve(args.continue_from)
    return {"entry": entry.key, "sha256": entry.record["sha256"], "cumulative": dict(entry.record["cumulative"])}


def selection_score(metrics: dict[str, float]) -> float:
    """What ``best.pt`` minimises on val: depth AbsRel; without depth, the centre head's mAP, else the presence
    head's (negated)."""
    if "AbsRel" in metrics:
        return metrics["AbsRel"]
    return -metrics["centre_mAP"] if "centre_mAP" in metrics else -metrics["presence_map"]


# --- the loop ----------------------------------------------------------------------------------------
def pretrain(args: PretrainArgs, progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Train, select on val, report on test; returns the run's metrics (also in ``metrics.json``).

    ``stop_after`` ends this call after that many steps, as a kill would (nothing saved beyond the
    last checkpoint; returns None): the resume tests use it.
    """
    preset = get_preset(args.preset)
    root = preset_root(args.data_dir, preset.name)
    out = run_folder(args.out, root, PERCEPTION, args.model)
    out.mkdir(parents=True, exist_ok=True)
    set_threads(args.threads)
    device = pick_device(args.device)
    steps = args.steps if args.steps is not None else PRETRAIN_BUDGET[preset.name]
    n_views = args.extra_views if args.extra_views is not None else EXTRA_VIEWS[preset.name]
    torch.manual_seed(args.seed)
    net = PerceptionNet(args.model, args.encoder, args.centre_weight > 0, args.centre_stride, args.input_size)
    net.to(device, memory_format=torch.channels_last)
    opt = torch.optim.Adam(net.parameters(), lr=args.lr, weight_decay=args.weight_decay)
    gen = torch.Generator().manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    step, best = 0, {"step": -1, "score": math.inf}
    last = out / "last.pt"
    if args.resume and last.exists():
        ck = load_checkpoint(last, net.arch, preset.name, PerceptionNet.ARCH_ADDED)
        net.load_state_dict(ck["state"])
        opt.load_state_dict(ck["optimizer"])
        gen.set_state(ck["rng"]["torch"])
        rng.bit_generator.state = ck["rng"]["numpy"]
        step, best = ck["step"], ck["best"]
        log.info("resumed %s at step %d", last, step)
    else:
        if args.backbone_weights and net.encoder is not None:
            load_encoder_weights(net.encoder, args.backbone_weights)
        for start in (args.depth_weights, args.continue_from):
            if start:  # the centre head may differ: one the start lacks starts fresh, one the run lacks is dropped
                load_start_weights(start, net, net.arch, PerceptionNet.ARCH_ADDED,
                                   optional={"centres", "centre_stride", "input_size"})
    continued = continued_from(args)
    atomic_write(out / "config.json", json.dumps({**asdict(args), "steps": steps, "extra_views": n_views,
                                                  "continued_from": continued, "lr_schedule": schedule(args),
                                                  "precision": precision_record(device, args.bf16),
                                                  **code_version()}, indent=1))

    train = PerceptionSamples(preset, root, "train", n_views, args.seed, args.views_renderer,
                              objects=net.centres is not None)
    val = PerceptionSamples(preset, root, "val", objects=net.centres is not None)
    ks_val = fixed_sample(len(val), args.val_states, args.seed + 1)
    logs = RunLog(out)

    def checkpoint(path: Path) -> None:  # best.pt is read for its weights only: no optimiser or RNG (2/3 of last.pt)
        resumable = path == last
        save_checkpoint(path, {"arch": net.arch, "preset": preset.name, "step": step, "state": net.state_dict(),
                               "optimizer": opt.state_dict() if resumable else None, "best": best,
                               "args": asdict(args), "view_renderers": train.view_renderers,
                               "rng": {"torch": gen.get_state(), "numpy": rng.bit_generator.state} if resumable
                               else None})

    bar = tqdm(total=steps, initial=step, desc=f"pretrain {args.model}", unit="step", disable=not progress)
    t0, seen = time.perf_counter(), 0
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = lr_at(step, schedule_args(args), steps)
        b = train.get(rng.integers(len(train), size=args.batch_size))
        rgb01 = to_input(b.rgb, device)
        depth = torch.from_numpy(b.depth).to(device)[:, None]
        rgb01, depth, flip = augment(rgb01, depth, gen)
        with autocast(device, args.bf16):
            depths, logits, levels = net(net.prepare(rgb01))
            centres = net.centres(levels) if net.centres is not None else None
        terms: dict[str, torch.Tensor] = {}
        loss = torch.zeros((), device=device)
        if depths is not None:
            d_loss, terms = sarpn_loss([d.float() for d in depths], depth)
            loss = loss + d_loss
        if logits is not None and args.presence_weight > 0:
            target = torch.from_numpy(b.presence).to(device)
            terms["presence"] = F.binary_cross_entropy_with_logits(logits.float(), target)
            loss = loss + args.presence_weight * terms["presence"]
        if centres is not None:
            c_terms = centre_loss(*centres, centre_targets(b.objects, flip, tuple(centres[0].shape[-2:])))
            terms.update(c_terms)
            loss = loss + args.centre_weight * weighted_centre_loss(c_terms)
        check_finite(loss, f"step {step}: loss", "lower --lr or try --bf16 off", last)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        step += 1
        seen += args.batch_size
        if stop_after is not None and seen >= stop_after * args.batch_size:  # this call's steps
            bar.close()
            return None
        bar.update(1)
        if step % args.log_every == 0 or step == steps:
            row = {"loss": loss.item(), "lr": opt.param_groups[0]["lr"],
                   "images_per_s": seen / (time.perf_counter() - t0), **{k: v.item() for k, v in terms.items()}}
            logs.row("train", step, row)
            bar.set_postfix(loss=f"{row['loss']:.3f}")
        if step % args.val_every == 0 or step == steps:
            metrics = _validate(net, val, ks_val, device, args)
            logs.row("val", step, metrics)
            score = selection_score(metrics)
            if score < best["score"]:
                best = {"step": step, "score": score}
                checkpoint(out / "best.pt")
            checkpoint(last)
    bar.close()
    train_time = time.perf_counter() - t0
    result = _final_report(args, preset, root, out, train, device, train_time, steps)
    train.close()
    val.close()
    logs.close()
    return result


def _validate(net: PerceptionNet, val: PerceptionSamples, ks: np.ndarray, device: torch.device,
              args: PretrainArgs) -> dict[str, float]:
    scores = evaluate(net, val, ks, device, args.bf16)
    centres = {}
    if "centres" in scores:  # logged; selected on only where there is no depth (selection_score)
        centres = {"centre_mAP": scores["centres"]["mAP"], "centre_AP50": scores["centres"]["AP50"]}
    if "depth" in scores:
        return {**scores["depth"], **centres}
    _, probs, labels = pooled_features(net, val, ks, device, args.bf16)
    from sklearn.metrics import average_precision_score

    aps = [average_precision_score(labels[:, c], probs[:, c]) for c in range(labels.shape[1])
           if 0 < labels[:, c].sum() < len(labels)]
    return {"presence_map": float(np.mean(aps)) if aps else 0.0, **centres}


def _final_report(args: PretrainArgs, preset, root: Path, out: Path, train: PerceptionSamples,
                  device: torch.device, train_time: float, steps: int) -> dict:
    """Test-room metrics of the best checkpoint (and of the mean-depth baseline), into ``metrics.json``."""
    ck = load_checkpoint(out / "best.pt")
    net = PerceptionNet(**{k: v for k, v in ck["arch"].items() if v is not None})
    net.to(device, memory_format=torch.channels_last)
    net.load_state_dict(ck["state"])
    test = PerceptionSamples(preset, root, "test", objects=net.centres is not None)
    ks_test = fixed_sample(len(test), args.test_states, args.seed + 2)
    result: dict = {"model": args.model, "preset": preset.name, "steps": steps, "best_step": ck["step"],
                    "train_seconds": round(train_time, 1), "train_samples": len(train),
                    "extra_views": train.n_views, "view_renderers": train.view_renderers,
                    "test_states": len(ks_test), "weights_hash": weights_hash(ck["state"]),
                    "threads": torch.get_num_threads(), "device": str(device), "bf16": args.bf16,
                    "bf16_used": bf16_used(device, args.bf16)}
    result.update(evaluate(net, test, ks_test, device, args.bf16))  # depth and centres, in one pass
    if net.depth is not None:
        shown = ks_test[np.linspace(0, len(ks_test) - 1, min(4, len(ks_test))).astype(int)]
        depth_figure(*predict_states(net, test, shown, device, args.bf16), out / "depth_examples.png",
                     f"{args.model} on {preset.name} test rooms (step {ck['step']}, AbsRel "
                     f"{result['depth']['AbsRel']:.3f} over {len(ks_test)} states)")
        mean = MeanDepth()
        mean.fit(train.get(np.array([k])).depth[0] for k in fixed_sample(len(train), args.probe_states, args.seed + 3))
        result["mean_depth_baseline"] = evaluate_mean(mean, test, ks_test)
    if net.centres is not None:
        shown = ks_test[np.linspace(0, len(ks_test) - 1, min(8, len(ks_test))).astype(int)]
        box_figure(*predict_boxes(net, test, shown, device, args.bf16), out / "box_examples.png",
                   f"centre head on {preset.name} test rooms (step {ck['step']}, mAP@0.5 "
                   f"{result['centres']['AP50']:.3f} over {len(ks_test)} states); green: true, orange: detected")
    if net.presence is not None:
        ks_probe = fixed_sample(len(train), args.probe_states, args.seed + 4)
        result["backbone"] = backbone_probes(net, train, test, ks_probe, ks_test, device, args.bf16)
    test.close()
    (out / "metrics.json").write_text(json.dumps(result, indent=1) + "\n")
    return result
