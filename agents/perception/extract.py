"""``acrg-bench features``: every state's perception outputs, written once into a feature store.

Per state, one encoder pass of the pretrained SARPN gives the backbone map (layer4, 512 x 7 x 7),
layer3 for the DETR rows' RoI features, and the predicted depth; the detector (``oracle`` by
default, see :mod:`.detect`) turns the cache's ground-truth boxes into DETR rows, ORG rows and
per-row depths. The store (:mod:`acrg_bullet.data.features`) is named after the detector, sits
next to the room caches, and is stamped with the checkpoint's weights hash, the detector and its
settings, and the cache's content stamp, so that readers refuse a stale one. Several detectors
(``--detector oracle,oracle-noisy,detr``) share one encoder pass, each writing its own store: the
encoder is about 95 % of a state's cost. Arrays:

* ``resnet`` float16 [512,7,7] (dense);
* ``detr`` float16 rows [264], up to 100 per state, padded with label 23 (DETR's format);
* ``detr_depth`` float16 rows [2]: mean SARPN-predicted and ground-truth depth in each DETR box;
* ``org`` float16 rows [517] in 22 category slots (ORG's format), ``org_depth`` likewise [2];
* ``depth_map`` float16 [28,28], the predicted depth at 28 x 28 (with ``--depth-map``, for figures);
* ``layer3`` float16 [256,14,14], the backbone's layer3 (with ``--layer3-map``, for ``pretrain detector
  --map layer3``).

Writes are resumable block by block and the finished store is renamed into place atomically.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.data.cache import RoomCache, cache_path
from acrg_bullet.data.features import FeatureSpec, FeatureWriter, features_root
from acrg_bullet.data.parallel import Backend, map_rooms
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.data.zoo import is_ref
from agents.config import FeaturesArgs
from agents.perception.centre_detector import CentreDetector
from agents.perception.centres import decode_centres
from agents.perception.detect import (
    DETR_PAD_ROW,
    MAX_DETR_ROWS,
    Detections,
    Detector,
    DetectorInputs,
    NoiseModel,
    OracleDetector,
    target_labels,
)
from agents.perception.detr.detector import DETRDetector
from agents.perception.detr.training import load_detector
from agents.perception.perception_checkpoint import load_checkpoint, load_encoder_weights
from agents.perception.perception_net import PerceptionNet, to_input
from agents.runtime.checkpoints import weights_hash
from agents.runtime.device import pick_device
from agents.runtime.precision import autocast, bf16_used
from agents.runtime.threads import set_threads

log = logging.getLogger(__name__)
FEATURES_FORMAT = 1
DEPTH_MAP_SIZE = 28
N_CATEGORIES = len(TARGET_CATEGORIES)


def store_specs(depth_map: bool = False, layer3_map: bool = False) -> list[FeatureSpec]:
    """The arrays of a store written by this command."""
    specs = [
        FeatureSpec("resnet", "dense", "float16", (512, 7, 7)),
        FeatureSpec("detr", "rows", "float16", (264,), max_rows=MAX_DETR_ROWS, pad=DETR_PAD_ROW.tolist()),
        FeatureSpec("detr_depth", "rows", "float16", (2,), max_rows=MAX_DETR_ROWS, pad=[0.0, 0.0]),
        FeatureSpec("org", "rows", "float16", (517,), max_rows=N_CATEGORIES, pad=[0.0] * 517),
        FeatureSpec("org_depth", "rows", "float16", (2,), max_rows=N_CATEGORIES, pad=[0.0, 0.0]),
    ]
    if depth_map:
        specs.append(FeatureSpec("depth_map", "dense", "float16", (DEPTH_MAP_SIZE, DEPTH_MAP_SIZE)))
    if layer3_map:
        specs.append(FeatureSpec("layer3", "dense", "float16", (256, 14, 14)))
    return specs


def make_detector(name: str, noise_seed: int = 0, checkpoint: str | Path | None = None,
                  org_threshold: float = 0.3) -> Detector:
    """``oracle``, ``oracle-noisy`` (seeded by ``noise_seed``), ``centres`` (the backbone's own centre head) or
    ``detr`` (the ``pretrain detector`` checkpoint)."""
    if name == "oracle":
        return OracleDetector()
    if name == "oracle-noisy":
        return OracleDetector(noise=NoiseModel(seed=noise_seed))
    if name == "centres":  # the backbone's own head, or with --detector-checkpoint a network of its own
        own = load_centre_net(checkpoint) if checkpoint is not None else (None, None)
        return CentreDetector(*own, org_threshold=org_threshold)
    if name == "detr":
        if checkpoint is None or not Path(checkpoint).exists():
            raise ValueError(f"detector detr needs a checkpoint; {checkpoint} does not exist (train one with "
                             "`acrg-bench pretrain detector`, or pass --detector-checkpoint)")
        net, weights = load_detector(Path(checkpoint))
        return DETRDetector(net, weights, org_threshold)
    raise ValueError(f"detector {name!r}; expected oracle, oracle-noisy, centres or detr")


def detectors_for(args: FeaturesArgs, root: Path) -> list[tuple[Detector, Path]]:
    """Each detector ``args`` ask for (comma-separated) with its store folder (``--store``, likewise
    comma-separated, or the detectors' names); a detr checkpoint defaults to ``<root>/perception/detr/best.pt``."""
    names = [n for n in args.detector.split(",") if n]
    stores = [n for n in args.store.split(",") if n] if args.store else names
    if not names or len(stores) != len(names) or len(set(stores)) != len(stores):
        raise ValueError(f"detectors {args.detector!r} and stores {args.store!r}: expected one distinct store name "
                         "per detector, comma-separated")
    detr = args.detector_checkpoint or root / "perception" / "detr" / "best.pt"
    return [(make_detector(n, args.noise_seed, detr if n == "detr" else args.detector_checkpoint, args.org_threshold),
             features_root(root, s)) for n, s in zip(names, stores)]


def load_centre_net(path: Path | str) -> tuple[PerceptionNet, str]:
    """A ``pretrain backbone --centre-weight`` (or depth) checkpoint's network with its centre head, and its hash."""
    ck = load_checkpoint(path, arch_defaults=PerceptionNet.ARCH_ADDED)
    if not ck["arch"]["centres"]:
        raise ValueError(f"{path}: no centre head (pretrain with --centre-weight > 0)")
    net = PerceptionNet(**{k: v for k, v in ck["arch"].items() if v is not None})
    net.load_state_dict(ck["state"])
    return net.eval(), weights_hash(net.state_dict())


def load_perception(path: Path | str, backbone_weights: str | None = None) -> tuple[PerceptionNet, str]:
    """The SARPN network of a ``pretrain depth`` checkpoint or zoo entry (``zoo:sarpn-mini``), and the hash
    naming its weights (a zoo entry's: of its float16 values widened to float32, the same on every machine)."""
    ck = load_checkpoint(path, arch_defaults=PerceptionNet.ARCH_ADDED)
    if ck["arch"]["model"] != "sarpn":
        raise ValueError(f"{path}: a {ck['arch']['model']!r} checkpoint; features need a sarpn one "
                         f"(acrg-bench pretrain depth)")
    net = PerceptionNet("sarpn", ck["arch"]["encoder"], ck["arch"]["centres"], ck["arch"]["centre_stride"],
                        ck["arch"]["input_size"])
    net.load_state_dict(ck["state"])
    if backbone_weights:
        load_encoder_weights(net.encoder, backbone_weights)
    return net.eval(), weights_hash(net.state_dict())


def room_stamps(cache: RoomCache, weights: str, detector: Detector, depth_map: bool,
                depth_scales: int, layer3_map: bool = False, precision: str = "fp32") -> dict[str, str]:
    """What a room of a store is made from: the backbone weights, detector, cache, options and the encoder's
    ``precision`` (``fp32`` or ``bf16``: a store is the same on two machines only at the same precision)."""
    stamps = {"features_format": str(FEATURES_FORMAT), "checkpoint": weights, "detector": detector.name,
              "detector_settings": json.dumps(detector.settings(), sort_keys=True), "cache": cache.content_stamp,
              "depth_map": str(depth_map), "depth_scales": str(depth_scales), "precision": precision}
    if layer3_map:  # only then: the stores written before the option keep their stamps
        stamps["layer3_map"] = "True"
    return stamps


@torch.no_grad()
def encode(net: PerceptionNet, cache: RoomCache, states: np.ndarray, device: torch.device, bf16: str,
           depth_scales: int = 4, centres: bool = False) -> DetectorInputs:
    """The frames of ``states`` through the SARPN encoder and depth decoder: what every detector reads
    (layer3, layer4 and the predicted depth on the CPU in float32, with the cache's boxes and depths), and with
    ``centres`` the backbone's own centre head decoded (only then: the head and its top-k cost about 7 % of the
    encoder pass, wasted on an oracle store)."""
    rgb = np.stack([cache.rgb(int(s)) for s in states])
    depth_gt = np.stack([cache.depth(int(s)) for s in states]).astype(np.float32)
    with autocast(device, bf16):
        depths, _, levels = net(net.prepare(to_input(rgb, device)), depth_scales)
        heads = net.centres(levels) if centres and net.centres is not None else None
    centres = tuple(t.cpu() for t in decode_centres(*heads)) if heads is not None else None
    return DetectorInputs(pixels=cache.pixels[states], boxes=cache.boxes[states], labels=target_labels(cache.kinds),
                          frame_size=cache.settings.size, layer3=levels[3].float().cpu(),
                          layer4=levels[4].float().cpu(), depth_pred=depths[-1].float()[:, 0].cpu(),
                          depth_gt=depth_gt, states=states, room=cache.room, rgb=rgb, centres=centres)


@torch.no_grad()
def extract_room(net: PerceptionNet, weights: str, cache: RoomCache, outputs: list[tuple[Detector, Path]],
                 batch: int, device: torch.device, bf16: str, depth_map: bool = False, depth_scales: int = 4,
                 bar: tqdm | None = None, layer3_map: bool = False) -> int:
    """Write one room into the store folder of each (detector, folder) in ``outputs``, resuming partial ones;
    one encoder pass over the states any of them lacks. Returns the states encoded now."""
    precision = "bf16" if bf16_used(device, bf16) else "fp32"
    writers = [(d, FeatureWriter(folder, cache.graph.n_states, store_specs(depth_map, layer3_map),
                                 room_stamps(cache, weights, d, depth_map, depth_scales, layer3_map, precision)))
               for d, folder in outputs]
    pending = [set(w.pending()) for _, w in writers]
    todo = np.array(sorted(set().union(*pending)), dtype=np.int64)
    wants_centres = any(d.reads_backbone_centres for d, _ in outputs)
    for a in range(0, len(todo), batch):
        states = todo[a:a + batch]
        inputs = encode(net, cache, states, device, bf16, depth_scales, wants_centres)
        dense = {"resnet": inputs.layer4.numpy().astype(np.float16)}
        if layer3_map:
            dense["layer3"] = inputs.layer3.numpy().astype(np.float16)
        if depth_map:
            small = F.adaptive_avg_pool2d(inputs.depth_pred[:, None], DEPTH_MAP_SIZE)[:, 0]
            dense["depth_map"] = small.numpy().astype(np.float16)
        for (detector, writer), wanted in zip(writers, pending):
            keep = np.flatnonzero([int(s) in wanted for s in states])  # this store's missing states
            if len(keep):
                dets = detector.detect(inputs)
                writer.write(states[keep].tolist(), {k: v[keep] for k, v in dense.items()},
                             _rows([dets[i] for i in keep]))
        if bar is not None:
            bar.update(len(states))
    for _, writer in writers:
        writer.finish()
    return len(todo)


def _rows(dets: list[Detections]) -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """The row arrays of a batch of detections, each row with its slot (DETR rows packed, ORG rows by category)."""
    packed = [np.arange(len(d.detr), dtype=np.int16) for d in dets]
    slots = [np.flatnonzero(d.org_present).astype(np.int16) for d in dets]
    return {"detr": [(d.detr.astype(np.float16), s) for d, s in zip(dets, packed)],
            "detr_depth": [(d.detr_depth.astype(np.float16), s) for d, s in zip(dets, packed)],
            "org": [(d.org[sl].astype(np.float16), sl) for d, sl in zip(dets, slots)],
            "org_depth": [(d.org_depth[sl].astype(np.float16), sl) for d, sl in zip(dets, slots)]}


def extract(args: FeaturesArgs, progress: bool = True) -> dict:
    """Write the store of each detector (``args.store``, default: the detector's name) for every room of the
    preset in one encoder pass; timings and sizes (``stores``: their folders; ``computed``: states encoded now).

    One worker on the local backend runs the rooms in turn in this process; otherwise each room is
    a job of :func:`~acrg_bullet.data.parallel.map_rooms` (local processes or Ray tasks) that writes
    the same store folder, so both give the same arrays and a partial store resumes either way.
    """
    preset = get_preset(args.preset)
    root = data_dir(args.data_dir) / preset.name
    backend = Backend(args.backend, args.workers, args.ray_address)
    ck = args.checkpoint if is_ref(args.checkpoint) else \
        Path(args.checkpoint) if args.checkpoint else root / "perception" / "sarpn" / "best.pt"
    rooms = args.rooms or list(preset.rooms)
    unknown = [r for r in rooms if r not in preset.rooms]
    if unknown:
        raise ValueError(f"rooms {unknown} are not in preset {preset.name!r}")
    outputs = detectors_for(args, root)
    stores = [folder for _, folder in outputs]
    label = ",".join(f.name for f in stores)
    t0 = time.perf_counter()
    if backend.name == "local" and backend.workers == 1:
        done, total, weights = _extract_here(args, root, ck, rooms, outputs, label, progress)
    else:
        done, total, weights = 0, 0, None
        bar = tqdm(total=len(rooms), desc=f"features {label}", unit="room", disable=not progress)
        # the largest rooms first, so that no worker is left with a big one at the end (LivingRoom_03: 6,544
        # states, Bathroom_02: 912); the cache file's size stands in for its state count
        sizes = {r: cache_path(root, r).stat().st_size if cache_path(root, r).exists() else 0 for r in rooms}
        by_size = sorted(rooms, key=lambda r: -sizes[r])
        jobs = [(args, str(root), ck if is_ref(ck) else str(ck), room) for room in by_size]
        for r in map_rooms(_extract_job, jobs, backend, cpus_per_job=max(args.threads, 1)):
            done, total, weights = done + r["computed"], total + r["states"], r["weights"]
            bar.set_postfix_str(f"{r['room']}: {r['computed']} states")
            bar.update()
        bar.close()
    seconds = time.perf_counter() - t0
    size = sum(f.stat().st_size for store in stores for f in store.rglob("*") if f.is_file())
    return {"stores": [str(f) for f in stores], "rooms": len(rooms), "states": total, "computed": done,
            "seconds": round(seconds, 1), "states_per_s": round(done / seconds, 1) if done else None,
            "bytes": size, "bytes_per_state": round(size / max(total, 1)), "checkpoint": str(ck), "weights": weights,
            "backend": backend.name, "workers": backend.workers}


def _extract_here(args: FeaturesArgs, root: Path, ck: Path, rooms: list[str], outputs: list[tuple[Detector, Path]],
                  label: str, progress: bool) -> tuple[int, int, str]:
    """Every room in turn in this process, one progress bar over all their states."""
    set_threads(args.threads)
    device = pick_device(args.device)
    net, weights = load_perception(ck, args.backbone_weights)
    net.to(device, memory_format=torch.channels_last)
    caches = [RoomCache(cache_path(root, r)) for r in rooms]
    total = sum(c.graph.n_states for c in caches)
    bar = tqdm(total=total, desc=f"features {label}", unit="state", disable=not progress)
    done = 0
    for c in caches:
        done += extract_room(net, weights, c, [(d, store / c.room) for d, store in outputs], args.batch_size,
                             device, args.bf16, args.depth_map, args.depth_scales, bar, args.layer3_map)
        bar.refresh()
        c.close()
    bar.close()
    return done, total, weights


def _extract_job(job: tuple[FeaturesArgs, str, str, str]) -> dict:
    """One room of every store, in a worker process or Ray task (loads the networks itself; ``threads`` 0 is 1
    here)."""
    args, root, ck, room = job
    set_threads(max(args.threads, 1))  # a job's share of the cores, not all of them
    device = pick_device(args.device)
    net, weights = load_perception(ck, args.backbone_weights)
    net.to(device, memory_format=torch.channels_last)
    cache = RoomCache(cache_path(Path(root), room))
    try:
        outputs = [(d, store / room) for d, store in detectors_for(args, Path(root))]
        computed = extract_room(net, weights, cache, outputs, args.batch_size, device, args.bf16, args.depth_map,
                                args.depth_scales, layer3_map=args.layer3_map)
        return {"room": room, "computed": computed, "states": cache.graph.n_states, "weights": weights}
    finally:
        cache.close()
