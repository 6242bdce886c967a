"""``acrg-bench pretrain detector``: the DETR-style detector on frozen backbone maps, selected on val, mAP on test.

Reads top to bottom (:func:`train_detector`): the train rooms' states give (map, objects) pairs,
the maps from a feature store's ``resnet`` array (the backbone's layer4 of every state, written
once by ``acrg-bench features``, so a step runs no CNN) or, with ``--map layer3``, its ``layer3``
array (written with ``--layer3-map``: a 14 x 14 map, where most of our objects are smaller than a
7 x 7 cell) and the objects from the caches' ground
truth (target instances with at least the task's visible pixels, as the oracle detects them);
AdamW with DETR's settings, the set loss with auxiliary losses per decoder layer; every
``val_every`` steps mAP@0.5:0.95 on a fixed sample of val-room states keeps ``best.pt``; atomic
``last.pt`` with the RNG states for an exact resume; a NaN guard; TensorBoard and CSV. At the end
``metrics.json``: mAP@0.5 and mAP@0.5:0.95 overall and per category on the test rooms, counted by
``pycocotools`` (COCO's reference evaluation: 101-point interpolated precision, up to 100
detections per image), and training and inference images per second.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.features import FeatureStore, store_folder
from acrg_bullet.data.presets import Preset, get_preset
from acrg_bullet.roomspec.io import atomic_write
from agents.config import DetectorArgs
from agents.perception.coco import detection_map
from agents.perception.data import fixed_sample, room_objects
from agents.perception.detect import (
    BOX_FRAME,
    DETR_BOX,
    DETR_LABEL,
    DETR_SCORE,
)
from agents.perception.detr.box_ops import box_xyxy_to_cxcywh
from agents.perception.detr.criterion import SetCriterion
from agents.perception.detr.denoising import make_denoising_queries
from agents.perception.detr.detector import map_spec, postprocess
from agents.perception.detr.model import DETRHead
from agents.perception.perception_checkpoint import load_checkpoint, save_checkpoint
from agents.runtime.checkpoints import weights_hash
from agents.runtime.device import pick_device
from agents.runtime.logs import RunLog
from agents.runtime.nan_guard import check_finite
from agents.runtime.precision import autocast, bf16_used
from agents.runtime.run_folders import PERCEPTION, preset_root, run_folder
from agents.runtime.threads import set_threads

log = logging.getLogger(__name__)


# --- data -------------------------------------------------------------------------------------------
class DetectionSamples:
    """The states of a split's rooms: backbone maps (``map``: layer4 or layer3) from a feature store, objects
    from the caches.

    Sample ``k`` is state ``k - offset[room]`` of its room, rooms in preset order.
    """

    def __init__(self, preset: Preset, root: Path, split: str, store: str, map: str = "layer4"):
        self.array = map_spec(map)[0]
        self.rooms = preset.split_rooms(split)
        self.stores, self.objects = [], []
        for room in self.rooms:
            fs = FeatureStore(store_folder(root, store, room))
            if self.array not in fs.names:
                flag = " --layer3-map" if map == "layer3" else ""
                raise ValueError(f"feature store {fs.folder} has no `{self.array}` maps ({map}); write it with "
                                 f"`acrg-bench features{flag}`")
            self.stores.append(fs)
            cache = RoomCache(cache_path(root, room))
            if cache.graph.n_states != fs.n_states:
                raise ValueError(f"{fs.folder}: {fs.n_states} states, its cache {cache.path} {cache.graph.n_states}; "
                                 "rebuild the store with `acrg-bench features`")
            self.objects.append(room_objects(cache))
            cache.close()
        self.offsets = np.cumsum([0] + [fs.n_states for fs in self.stores])

    def __len__(self) -> int:
        return int(self.offsets[-1])

    def _where(self, ks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        room = np.searchsorted(self.offsets, ks, side="right") - 1
        return room, ks - self.offsets[room]

    def _gather(self, name: str, ks: np.ndarray) -> np.ndarray:
        """float32 values of the stores' array ``name`` at samples ``ks``, room by room."""
        room, state = self._where(np.asarray(ks))
        out = np.empty((len(ks), *self.stores[0].space_shape(name)), np.float32)
        for r in np.unique(room):
            m = room == r
            out[m] = self.stores[r].get_batch(name, state[m])
        return out

    def maps(self, ks: np.ndarray) -> torch.Tensor:
        """float32 ``[B, 512, 7, 7]`` (layer4) or ``[B, 256, 14, 14]`` (layer3)."""
        return torch.from_numpy(self._gather(self.array, ks))

    def stored_detections(self, ks: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The detections the store's ``detr`` rows hold for samples ``ks``, as :func:`predict` gives them:
        ``scores [n, 100]``, ``labels [n, 100]`` (1..22, or 23 for no object and padding), ``boxes [n, 100, 4]``
        xyxy in [0, 1]."""
        rows = self._gather("detr", ks)
        return rows[..., DETR_SCORE], rows[..., DETR_LABEL].round().astype(np.int64), rows[..., DETR_BOX] / BOX_FRAME

    def truth(self, ks: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per state (labels 1..22, boxes xyxy in [0, 1]): :func:`~agents.perception.data.room_objects`."""
        return [self.objects[r][s] for r, s in zip(*self._where(np.asarray(ks)))]

    def targets(self, ks: np.ndarray) -> list[dict[str, torch.Tensor]]:
        """Per state ``labels`` (0-based: category ``c`` is ``c - 1``) and ``boxes`` (cxcywh in [0, 1])."""
        return [{"labels": torch.from_numpy(labels - 1), "boxes": box_xyxy_to_cxcywh(torch.from_numpy(boxes))}
                for labels, boxes in self.truth(ks)]

    def close(self) -> None:
        for fs in self.stores:
            fs.close()


# --- evaluation ----------------------------------------------------------------------------------------
@torch.no_grad()
def predict(net: DETRHead, samples: DetectionSamples, ks: np.ndarray, device: torch.device, bf16: str,
            batch: int = 128) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``scores [n, Q]``, ``labels [n, Q]`` (1..22), ``boxes [n, Q, 4]`` xyxy in [0, 1] of samples ``ks``."""
    was = net.training
    net.eval()
    parts = []
    for a in range(0, len(ks), batch):
        with autocast(device, bf16):
            out = net(samples.maps(ks[a:a + batch]).to(device))
        scores, labels, _, boxes, _ = postprocess(out)
        parts.append((scores.cpu().numpy(), labels.cpu().numpy(), boxes.cpu().numpy()))
    net.train(was)
    return tuple(np.concatenate(p) for p in zip(*parts))


def coco_map(samples: DetectionSamples, ks: np.ndarray, scores: np.ndarray, labels: np.ndarray, boxes: np.ndarray
             ) -> dict:
    """:func:`~agents.perception.coco.detection_map` of detections on samples ``ks``' ground truth."""
    return detection_map(samples.truth(ks), scores, labels, boxes)


def evaluate_map(net: DETRHead, samples: DetectionSamples, ks: np.ndarray, device: torch.device, bf16: str) -> dict:
    return coco_map(samples, ks, *predict(net, samples, ks, device, bf16))


# --- the loop ------------------------------------------------------------------------------------------
def build_net(args: DetectorArgs) -> DETRHead:
    return DETRHead(map_spec(args.map)[1], len(TARGET_CATEGORIES), args.queries, args.d_model, args.heads,
                    args.enc_layers, args.dec_layers, args.ffn, args.dropout, denoising=args.dn_groups > 0)


def build_training(args: DetectorArgs, device: torch.device
                   ) -> tuple[DETRHead, torch.optim.Optimizer, SetCriterion]:
    """The head on ``device``, its AdamW (DETR's settings) and the set loss: what ``pretrain detector`` trains."""
    net = build_net(args).to(device)
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=args.weight_decay)
    return net, opt, SetCriterion(len(TARGET_CATEGORIES), eos_coef=args.eos_coef)


def train_step(net: DETRHead, opt: torch.optim.Optimizer, criterion: SetCriterion, samples: DetectionSamples,
               ks: np.ndarray, args: DetectorArgs, device: torch.device, where: str = "detector loss",
               kept: Path | None = None) -> tuple[torch.Tensor, dict]:
    """One optimiser step on samples ``ks``: the set loss (with ``args.dn_groups`` of DN-DETR's denoising
    queries), DETR's gradient clip; the loss and its last-layer terms.

    A non-finite loss raises :class:`~agents.runtime.nan_guard.NonFiniteLoss` before the step, naming
    ``where`` and the last good checkpoint ``kept``."""
    maps = samples.maps(ks).to(device)
    targets = [{k: v.to(device) for k, v in t.items()} for t in samples.targets(ks)]
    dn = make_denoising_queries(targets, args.dn_groups, len(TARGET_CATEGORIES))
    with autocast(device, args.bf16):
        outputs = net(maps, dn)
    loss, terms = criterion(outputs, targets, dn)
    check_finite(loss, where, "lower --lr or try --bf16 off", kept)
    opt.zero_grad(set_to_none=True)
    loss.backward()
    torch.nn.utils.clip_grad_norm_(net.parameters(), args.grad_clip)
    opt.step()
    return loss, terms


def train_detector(args: DetectorArgs, progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Train, select on val, report on test; returns the metrics (also ``metrics.json``).

    ``stop_after`` ends this call after that many steps, as a kill would (returns None).
    """
    args = args.resolved()
    preset = get_preset(args.preset)
    root = preset_root(args.data_dir, preset.name)
    out = run_folder(args.out, root, PERCEPTION, "detr")
    out.mkdir(parents=True, exist_ok=True)
    set_threads(args.threads)
    device = pick_device(args.device)
    steps = args.steps
    torch.manual_seed(args.seed)
    net, opt, criterion = build_training(args, device)
    rng = np.random.default_rng(args.seed)
    step, best = 0, {"step": -1, "mAP": -math.inf}
    last = out / "last.pt"
    if args.resume and last.exists():
        ck = load_checkpoint(last, {"model": "detr", **net.arch}, preset.name, DETRHead.ARCH_ADDED)
        net.load_state_dict(ck["state"])
        opt.load_state_dict(ck["optimizer"])
        rng.bit_generator.state = ck["rng"]["numpy"]
        torch.set_rng_state(ck["rng"]["torch"])
        step, best = ck["step"], ck["best"]
        log.info("resumed %s at step %d", last, step)
    atomic_write(out / "config.json", json.dumps(asdict(args), indent=1) + "\n")
    train = DetectionSamples(preset, root, "train", args.features, args.map)
    val = DetectionSamples(preset, root, "val", args.features, args.map)
    ks_val = fixed_sample(len(val), args.val_states, args.seed + 1)
    logs = RunLog(out)

    def checkpoint(path: Path) -> None:  # best.pt is read for its weights only: no optimiser or RNG
        resumable = path == last
        save_checkpoint(path, {"arch": {"model": "detr", **net.arch}, "preset": preset.name, "step": step,
                               "state": net.state_dict(), "optimizer": opt.state_dict() if resumable else None,
                               "best": best, "args": asdict(args), "features": args.features,
                               "rng": {"torch": torch.get_rng_state(), "numpy": rng.bit_generator.state}
                               if resumable else None})

    bar = tqdm(total=steps, initial=step, desc="pretrain detector", unit="step", disable=not progress)
    t0, seen, calls = time.perf_counter(), 0, 0
    net.train()
    while step < steps:
        for g in opt.param_groups:
            g["lr"] = args.lr * (0.1 if step >= args.lr_drop * steps else 1.0)
        ks = rng.integers(len(train), size=args.batch_size)
        loss, terms = train_step(net, opt, criterion, train, ks, args, device, f"step {step}: detector loss", last)
        step, seen, calls = step + 1, seen + len(ks), calls + 1
        if stop_after is not None and calls >= stop_after:
            bar.close()
            return None
        bar.update(1)
        if step % args.log_every == 0 or step == steps:
            row = {"loss": loss.item(), "lr": opt.param_groups[0]["lr"],
                   "images_per_s": seen / (time.perf_counter() - t0), **terms}
            logs.row("train", step, row)
            bar.set_postfix(loss=f"{row['loss']:.3f}")
        if step % args.val_every == 0 or step == steps:
            metrics = evaluate_map(net, val, ks_val, device, args.bf16)
            logs.row("val", step, {"mAP": metrics["mAP"], "AP50": metrics["AP50"]})
            if metrics["mAP"] > best["mAP"]:
                best = {"step": step, "mAP": metrics["mAP"], "AP50": metrics["AP50"]}
                checkpoint(out / "best.pt")
            checkpoint(last)
    bar.close()
    train_seconds = time.perf_counter() - t0
    train.close()
    val.close()
    result = _final_report(args, preset, root, out, device, steps, seen / max(train_seconds, 1e-9))
    logs.close()
    return result


def _final_report(args: DetectorArgs, preset: Preset, root: Path, out: Path, device: torch.device, steps: int,
                  train_rate: float) -> dict:
    ck = load_checkpoint(out / "best.pt")
    net = build_net(args).to(device)
    net.load_state_dict(ck["state"])
    test = DetectionSamples(preset, root, "test", args.features, args.map)
    ks = np.arange(len(test)) if args.test_states <= 0 else fixed_sample(len(test), args.test_states, args.seed + 2)
    t = time.perf_counter()
    predict(net, test, ks[: min(len(ks), 512)], device, args.bf16)
    infer_rate = min(len(ks), 512) / (time.perf_counter() - t)
    result = {"preset": preset.name, "steps": steps, "best_step": ck["step"], "val": ck["best"],
              "test": evaluate_map(net, test, ks, device, args.bf16), "train_images_per_s": round(train_rate, 1),
              "inference_images_per_s": round(infer_rate, 1), "weights_hash": weights_hash(ck["state"]),
              "threads": torch.get_num_threads(), "device": str(device), "bf16": args.bf16,
              "bf16_used": bf16_used(device, args.bf16), "parameters": sum(p.numel() for p in net.parameters())}
    test.close()
    (out / "metrics.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


def load_detector(path: Path) -> tuple[DETRHead, str]:
    """The network of a ``pretrain detector`` checkpoint and the hash naming its weights."""
    ck = load_checkpoint(path, arch_defaults=DETRHead.ARCH_ADDED)
    arch = dict(ck["arch"])
    if arch.pop("model", None) != "detr":
        raise ValueError(f"{path}: not a detector checkpoint (acrg-bench pretrain detector)")
    net = DETRHead(**arch)
    net.load_state_dict(ck["state"])
    return net.eval(), weights_hash(ck["state"])
