"""``acrg-bench pretrain``: SARPN depth and the backbone's presence head, trained on the train rooms' renders.

One readable loop (CleanRL style) serves the three models of :class:`PerceptionNet`:

* ``sarpn``: SARPN (Chen et al. 2019) on a ResNet encoder, with a 22-way presence head on the same
  encoder's layer4 (issue 9: one run gives the depth network and the global features, and one
  encoder pass per state serves both at feature time);
* ``backbone``: the encoder and the presence head alone;
* ``small``: the FastDepth-class depth baseline.

Samples are the train rooms' cached states plus extra off-grid views (:mod:`.data`, :mod:`.views`),
frames resized to 224 x 224. Loss: SARPN's multi-scale loss (:func:`~.sarpn.sarpn_loss`) plus
``presence_weight`` times the presence head's binary cross-entropy, plus with ``centre_weight`` the
object-centre head's CenterNet loss on layer4 (:mod:`.centres`; its own mAP is logged). Adam (SARPN's release: lr
1e-4, weight decay 1e-5), the rate cut by 10 ``lr_drops`` times evenly over the steps. Every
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
from torch import nn
from tqdm import tqdm

from acrg_bullet.data.presets import get_preset
from acrg_bullet.data.zoo import Zoo
from acrg_bullet.roomspec.folders import code_version
from acrg_bullet.roomspec.io import atomic_write
from agents.config import EXTRA_VIEWS, PRETRAIN_BUDGET, PretrainArgs
from agents.perception.backbone import (
    PresenceHead,
    ResNet,
    normalise01,
    resnet18,
    resnet34,
    resnet50,
)
from agents.perception.centres import CentreHead, centre_loss, centre_targets, decode_centres
from agents.perception.coco import detection_map
from agents.perception.data import PerceptionSamples, augment, fixed_sample
from agents.perception.depth_baselines import MeanDepth, SmallDepthNet
from agents.perception.depth_metrics import DepthMetrics
from agents.perception.figures import depth_figure
from agents.perception.perception_checkpoint import (
    load_checkpoint,
    load_encoder_weights,
    load_start_weights,
    save_checkpoint,
)
from agents.perception.sarpn import SARPN, sarpn_loss
from agents.runtime.checkpoints import weights_hash
from agents.runtime.device import pick_device
from agents.runtime.folders import PERCEPTION, preset_root, run_folder
from agents.runtime.logs import RunLog
from agents.runtime.nan_guard import check_finite
from agents.runtime.precision import autocast, bf16_used
from agents.runtime.threads import set_threads

log = logging.getLogger(__name__)
Tensors = list[torch.Tensor]
ENCODERS = {"resnet18": resnet18, "resnet34": resnet34, "resnet50": resnet50}
MODELS = ("sarpn", "backbone", "small")


# --- the network ---------------------------------------------------------------------------------
class PerceptionNet(nn.Module):
    """What ``pretrain`` trains: a depth model and/or a presence head on a ResNet encoder.

    Args:
        model: ``sarpn`` | ``backbone`` | ``small``.
        encoder: ``resnet18`` | ``resnet34`` | ``resnet50`` (ignored by ``small``).
        centres: with the object-centre head on layer4 (:class:`~.centres.CentreHead`).
    """

    ARCH_ADDED = {"centres": False}  # arch keys newer than the first checkpoints, as those were built

    def __init__(self, model: str = "sarpn", encoder: str = "resnet18", centres: bool = False):
        super().__init__()
        if model not in MODELS:
            raise ValueError(f"model {model!r}; expected one of {MODELS}")
        if encoder not in ENCODERS:
            raise ValueError(f"encoder {encoder!r}; expected one of {sorted(ENCODERS)}")
        self.model, self.encoder_name = model, encoder
        if centres and model == "small":
            raise ValueError("the object-centre head needs a ResNet encoder; model 'small' has none")
        self.arch = {"model": model, "encoder": encoder if model != "small" else None, "centres": centres}
        self.depth: nn.Module | None = None
        self.encoder: ResNet | None = None
        self.presence: PresenceHead | None = None
        self.centres: CentreHead | None = None
        if model == "small":
            self.depth = SmallDepthNet()
            return
        self.encoder = ENCODERS[encoder]()
        self.presence = PresenceHead(self.encoder.fc.in_features)
        if centres:
            self.centres = CentreHead(self.encoder.fc.in_features)
        if model == "sarpn":
            self.depth = SARPN(self.encoder)

    def forward(self, x: torch.Tensor, scales: int | None = None) -> tuple[Tensors | None, torch.Tensor | None,
                                                                           Tensors | None]:
        """Depths, presence logits and encoder levels of a normalised batch.

        Args:
            x: float [B,3,224,224], ImageNet-normalised.
            scales: SARPN decodes only its coarsest that many depth scales (None: all five).

        Returns:
            ``(depths, presence, levels)``: the depth outputs ([B,1,h,w] metres, coarsest to finest;
            None for ``backbone``), the presence logits [B,22] (None for ``small``) and the five
            encoder levels (None for ``small``).
        """
        if self.model == "small":
            return self.depth(x), None, None
        if self.model == "sarpn":
            depths, levels = self.depth.forward_with_levels(x, scales)
        else:
            depths, levels = None, self.encoder.levels(x)
        return depths, self.presence(levels[-1]), levels


def to_input(rgb: np.ndarray | torch.Tensor, device: torch.device) -> torch.Tensor:
    """uint8 [B,S,S,3] frames -> float [B,3,S,S] in 0..1 on ``device``."""
    t = torch.as_tensor(rgb, device=device)
    return t.permute(0, 3, 1, 2).float() / 255


def finest(depths: list[torch.Tensor], size: int) -> torch.Tensor:
    """The finest depth output, resized (bilinear) to the frame size: float [B,size,size]."""
    d = depths[-1].float()
    return F.interpolate(d, size=(size, size), mode="bilinear", align_corners=False)[:, 0]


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


# --- evaluation ------------------------------------------------------------------------------------
@torch.no_grad()
def evaluate(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
             bf16: str, batch: int = 32) -> dict[str, dict]:
    """One pass of ``net`` over samples ``ks``, scoring each head it has.

    Returns:
        ``depth``: depth metrics at the frame size (:class:`DepthMetrics`), when ``net`` decodes depth;
        ``centres``: COCO mAP of the object-centre head's own detections (:func:`~.centres.decode_centres`),
        how well layer4 holds the boxes, when it has that head (``samples`` made with ``objects``).
    """
    if net.depth is None and net.centres is None:
        return {}  # nothing to score: no pass
    net.eval()
    depth = DepthMetrics() if net.depth is not None else None
    parts, truth = [], []
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        with autocast(device, bf16):
            depths, _, levels = net(normalise01(to_input(b.rgb, device)))
            heads = net.centres(levels[-1]) if net.centres is not None else None
        if depth is not None:
            depth.update(finest(depths, samples.size).cpu(), torch.from_numpy(b.depth))
        if heads is not None:
            parts.append([x.cpu().numpy() for x in decode_centres(*heads)])
            truth += b.objects
    net.train()
    result = {}
    if depth is not None:
        result["depth"] = depth.compute()
    if parts:
        result["centres"] = detection_map(truth, *(np.concatenate(p) for p in zip(*parts)))
    return result


@torch.no_grad()
def predict_states(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
                   bf16: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rgb, ground-truth depth, predicted depth at the frame size) of samples ``ks``, for figures."""
    net.eval()
    b = samples.get(ks)
    with autocast(device, bf16):
        depths, _, _ = net(normalise01(to_input(b.rgb, device)))
    net.train()
    return b.rgb, b.depth, finest(depths, samples.size).cpu().numpy()


@torch.no_grad()
def evaluate_mean(mean: MeanDepth, samples: PerceptionSamples, ks: np.ndarray, batch: int = 64) -> dict[str, float]:
    m = DepthMetrics()
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        m.update(mean.predict(len(b.depth))[:, 0], torch.from_numpy(b.depth))
    return m.compute()


@torch.no_grad()
def pooled_features(net: PerceptionNet, samples: PerceptionSamples, ks: np.ndarray, device: torch.device,
                    bf16: str, batch: int = 32) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(pooled layer4 [n,C], presence probabilities [n,22], presence labels [n,22]) of samples ``ks``."""
    net.eval()
    feats, probs, labels = [], [], []
    for a in range(0, len(ks), batch):
        b = samples.get(ks[a:a + batch])
        with autocast(device, bf16):
            _, logits, levels = net(normalise01(to_input(b.rgb, device)))
        feats.append(levels[-1].float().mean((2, 3)).cpu().numpy())
        probs.append(torch.sigmoid(logits.float()).cpu().numpy())
        labels.append(b.presence)
    net.train()
    return np.concatenate(feats), np.concatenate(probs), np.concatenate(labels)


def backbone_probes(net: PerceptionNet, train: PerceptionSamples, test: PerceptionSamples, ks_train: np.ndarray,
                    ks_test: np.ndarray, device: torch.device, bf16: str) -> dict[str, float]:
    """The backbone's probes on test rooms: the presence head's multi-label mAP, and linear probes.

    The linear probes are one logistic regression per category on the pooled layer4 feature,
    fitted on train-room states and scored on test-room states: does the frame show the
    category (the target-visible bit of a navigation step)? Balanced accuracy, averaged over the
    categories with both labels in both sets. scikit-learn supplies the average precision and the
    logistic regression (well-kept reference implementations).
    """
    from sklearn.linear_model import LogisticRegression
    from sklearn.metrics import average_precision_score, balanced_accuracy_score

    f_tr, _, y_tr = pooled_features(net, train, ks_train, device, bf16)
    f_te, p_te, y_te = pooled_features(net, test, ks_test, device, bf16)
    aps, accs = [], []
    mu, sd = f_tr.mean(0), f_tr.std(0) + 1e-6
    for c in range(y_te.shape[1]):
        if 0 < y_te[:, c].sum() < len(y_te):
            aps.append(average_precision_score(y_te[:, c], p_te[:, c]))
        if 0 < y_tr[:, c].sum() < len(y_tr) and 0 < y_te[:, c].sum() < len(y_te):
            clf = LogisticRegression(max_iter=500, C=1.0).fit((f_tr - mu) / sd, y_tr[:, c])
            accs.append(balanced_accuracy_score(y_te[:, c], clf.predict((f_te - mu) / sd)))
    return {"presence_map": float(np.mean(aps)) if aps else float("nan"), "presence_categories": len(aps),
            "probe_balanced_accuracy": float(np.mean(accs)) if accs else float("nan"), "probe_categories": len(accs)}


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
    net = PerceptionNet(args.model, args.encoder, args.centre_weight > 0).to(device, memory_format=torch.channels_last)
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
                load_start_weights(start, net, net.arch, PerceptionNet.ARCH_ADDED, optional={"centres"})
    continued = continued_from(args)
    atomic_write(out / "config.json", json.dumps({**asdict(args), "steps": steps, "extra_views": n_views,
                                                  "continued_from": continued, "lr_schedule": schedule(args),
                                                  **code_version()}, indent=1))

    train = PerceptionSamples(preset, root, "train", n_views, args.seed, args.views_renderer,
                              objects=net.centres is not None)
    val = PerceptionSamples(preset, root, "val", objects=net.centres is not None)
    ks_val = fixed_sample(len(val), args.val_states, args.seed + 1)
    logs = RunLog(out)

    def checkpoint(path: Path) -> None:
        save_checkpoint(path, {"arch": net.arch, "preset": preset.name, "step": step, "state": net.state_dict(),
                               "optimizer": opt.state_dict(), "best": best, "args": asdict(args),
                               "rng": {"torch": gen.get_state(), "numpy": rng.bit_generator.state},
                               "view_renderers": train.view_renderers})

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
            depths, logits, levels = net(normalise01(rgb01))
            centres = net.centres(levels[-1]) if net.centres is not None else None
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
            loss = loss + args.centre_weight * sum(c_terms.values())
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
            # selection on val: depth AbsRel, or (backbone alone) the presence mAP; lower is better
            score = metrics["AbsRel"] if "AbsRel" in metrics else -metrics["presence_map"]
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
    if "centres" in scores:  # logged, not selected on: the run stays a depth (or presence) run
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
    if net.presence is not None:
        ks_probe = fixed_sample(len(train), args.probe_states, args.seed + 4)
        result["backbone"] = backbone_probes(net, train, test, ks_probe, ks_test, device, args.bf16)
    test.close()
    (out / "metrics.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


def format_table(results: dict[str, dict]) -> str:
    """The depth metric table of some runs (``metrics.json`` dicts by model name), as Markdown."""
    cols = ("AbsRel", "RMSE", "log10", "delta1", "delta2", "delta3", "edge_f1")
    lines = ["| model | " + " | ".join(cols) + " |", "|---|" + "---:|" * len(cols)]
    rows = []
    for name, r in results.items():
        if "depth" in r:
            rows.append((name, r["depth"]))
    means = [r["mean_depth_baseline"] for r in results.values() if "mean_depth_baseline" in r]
    if means:
        rows.append(("mean depth", means[0]))
    for name, m in rows:
        lines.append(f"| {name} | " + " | ".join(f"{m.get(c, float('nan')):.3f}" for c in cols) + " |")
    return "\n".join(lines)
