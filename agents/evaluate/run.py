"""``acrg-bench eval``: one agent on a split's fixed episodes, per-episode records and the summary.

The agent acts greedily (argmax; ``random`` samples uniformly from its seed) under the task's
evaluation step limits (100, living rooms 200), on the feature store its run trained on. Output,
in ``--out`` (default ``eval-<split>/`` beside the checkpoint):

* ``records.json``: one record per episode (:class:`~acrg_bullet.task.metrics.EpisodeResult`):
  episode id, room, target, L_opt, steps, success, the states visited (start first) and the
  actions; SPL follows from them (:attr:`EpisodeResult.spl`);
* ``summary.json``: SR and SPL over all episodes and those with L_opt >= 5, 10, 15, 20, 25 (the
  paper's Table II buckets), how the episodes ended (:mod:`acrg_bullet.task.outcomes`: success,
  wrong Done near / far with the target in view / far without it, step limit), with the method,
  variant, checkpoint, split, preset, feature store, git commit and the arguments.

An evaluation is a result: it is refused from a tree with uncommitted changes unless ``--allow-dirty``
(:func:`~acrg_bullet.roomspec.folders.result_stamp`), which ``summary.json`` records (``dirty``,
``dirty_files``, ``allow_dirty``).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict
from pathlib import Path

import torch

from acrg_bullet.data.features import file_digest, store_stamp
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.data.zoo import Zoo, is_ref
from acrg_bullet.roomspec.folders import result_stamp
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.evaluate import evaluate
from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.outcomes import OUTCOMES, outcome_fractions
from agents.config import EvalArgs
from agents.evaluate.tables import BUCKETS
from agents.methods.registry import make_agent
from agents.recipe import implied_base
from agents.runtime.checkpoints import ARCH_VERSIONS
from agents.runtime.threads import set_threads
from agents.train.navigation_checkpoint import load_model
from agents.train.rollout import LockstepEnvs

SPLITS = ("val", "test")


def summary_table(summary: Summary) -> dict[str, dict[str, float | None]]:
    """``{"all" | "L>=5" ..: {"n", "SR", "SPL"}}`` over :data:`BUCKETS`: fractions, None for an empty bucket."""
    return {key: {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in row.items()}
            for key, row in summary.table(BUCKETS).items()}


def eval_key(method: str, preset: str, split: str, features: str, checkpoint: str | Path | None,
             subset: int | None, seed: int, data: str | None, base: str | None = None) -> dict:
    """What an evaluation's records depend on, stored in ``summary.json`` as ``key``: ``compare`` reuses the
    records when it asks for the same key (``seed`` is the run's training seed, or random's action stream).

    A trained method's key holds its architecture version and the base recipe of its run (``base``, else read
    from the run's ``config.json``, :func:`run_base`), so that ``compare`` never merges repeats of two recipes or
    two networks."""
    root = data_dir(data) / preset
    trained = method != "random"
    return {"method": method, "preset": preset, "split": split, "features": features,
            "checkpoint": None if checkpoint is None else checkpoint_digest(checkpoint),
            "episodes": file_digest(root / f"episodes_{split}.json")[:16], "subset": subset, "seed": seed,
            "store": store_stamp(root, features)[:16],
            "base": (base or run_base(checkpoint)) if trained else None,
            "arch_version": checkpoint_arch(checkpoint, method) if trained else None}


def checkpoint_arch(checkpoint: str | Path | None, method: str) -> int:
    """The architecture version of an agent's weights: a zoo entry's, its run's ``config.json``'s (1 before the
    key), the checkpoint's own; without a checkpoint (an archived repeat asked for) the version this code trains."""
    if checkpoint is None:
        return ARCH_VERSIONS[method]
    if is_ref(checkpoint):
        return int(Zoo().resolve(str(checkpoint)).record["arch_version"])
    config = Path(checkpoint).parent / "config.json"
    if config.is_file():
        return int(json.loads(config.read_text()).get("arch_version", 1))
    return int(torch.load(checkpoint, map_location="cpu", weights_only=False).get("arch_version", 1))


def run_base(checkpoint: str | Path | None) -> str | None:
    """The base recipe of the run that wrote ``checkpoint``: its ``config.json``'s ``base``, or for a run from
    before the base recipes the one its ``warm_start`` implies; None for a zoo entry or a file without a run."""
    if checkpoint is None or is_ref(checkpoint) or not (Path(checkpoint).parent / "config.json").is_file():
        return None
    config = json.loads((Path(checkpoint).parent / "config.json").read_text())
    if config.get("base"):
        return config["base"]
    return None if config.get("warm_start") is None else implied_base(bool(config["warm_start"]))


def checkpoint_digest(checkpoint: str | Path) -> str:
    """16 hex digits naming an agent's weights: a checkpoint file's SHA-256, or a zoo entry's."""
    if is_ref(checkpoint):
        return Zoo().resolve(str(checkpoint)).record["sha256"][:16]
    return file_digest(Path(checkpoint))[:16]


def eval_agent(args: EvalArgs, extra: dict | None = None) -> dict:
    """Evaluate ``args.method`` (its checkpoint) on ``args.split``; write and return the summary.

    ``summary.json`` holds the evaluation's :func:`eval_key` unless ``extra`` brings one (``compare``
    passes the key it looks up); ``extra``'s entries are stored there too.

    Raises:
        ValueError: an unknown method or split, a checkpoint missing or of another method, random
            given a checkpoint, features missing for the preset (the message names the command).
        DirtyTree: the code has uncommitted changes and not ``args.allow_dirty``.
    """
    if args.split not in SPLITS:
        raise ValueError(f"split {args.split!r}; expected one of {', '.join(SPLITS)}")
    stamp = result_stamp("an evaluation", args.allow_dirty)
    set_threads(args.threads)
    model, ck, variant = None, None, args.method
    if args.method == "random":
        if args.checkpoint:
            raise ValueError("method 'random' has no checkpoint; leave --checkpoint out")
        if args.preset is None:
            raise ValueError("method 'random': pass --preset (there is no checkpoint to take it from)")
        preset, features, observations = args.preset, args.features or "oracle", ()
    else:
        if not args.checkpoint:
            raise ValueError(f"method {args.method!r}: pass --checkpoint (a run's best.pt, chosen on val)")
        model, ck = load_model(args.checkpoint)
        variant = ck["arch"]["variant"]
        if ck["arch"]["method"] != args.method:
            raise ValueError(f"{args.checkpoint}: a checkpoint of method {ck['arch']['method']!r}, not "
                             f"{args.method!r}; pass --method {ck['arch']['method']}")
        preset = args.preset or ck["preset"]
        if preset != ck["preset"] and get_preset(preset).frozen_from != ck["preset"]:  # demo: mini's episodes
            raise ValueError(f"{args.checkpoint}: trained on preset {ck['preset']!r}, asked to evaluate on "
                             f"{preset!r}; features and episodes differ between presets")
        features = args.features or ck["args"]["features"]
        observations = model.observations
    out = _out_folder(args, preset)
    envs = LockstepEnvs(args.envs, observations, preset=preset, split=args.split, data_dir=args.data_dir,
                        features=features)
    episode_check = envs.base.episode_check  # the frozen episodes' check against these caches (issue 12)
    n = envs.spread(args.episodes)
    vec = envs.vector_env()
    agent = make_agent(args.method, variant, model=model, seed=args.seed, greedy=True, device="cpu")
    t0 = time.perf_counter()
    try:
        summary = evaluate(vec, agent, n, progress=f"eval {args.method} {args.split}")
        outcomes = outcome_fractions(summary.results, lambda room: envs.base.rooms[room].cache)
    finally:
        vec.close()
        envs.close()
    seconds = time.perf_counter() - t0
    frames = sum(r.length for r in summary.results)
    result = {"method": args.method, "variant": variant, "split": args.split, "preset": preset,
              "features": features, "checkpoint": args.checkpoint, "episodes": len(summary.results),
              "table": summary_table(summary), "outcomes": outcomes, "seconds": seconds,
              "frames_per_s": frames / max(seconds, 1e-9),
              "episode_check": episode_check, **stamp, "args": asdict(args),
              "trained": None if ck is None else {"counters": ck["counters"], "best": ck.get("best")},
              **(extra or {})}
    if "key" not in result:  # compare passes the key it looks up; a plain eval writes the same one
        result["key"] = eval_key(args.method, preset, args.split, features, args.checkpoint, args.episodes,
                                 args.seed if ck is None else ck["args"]["seed"], args.data_dir)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "records.json", summary.to_json())
    atomic_write(out / "summary.json", json.dumps(result, indent=1) + "\n")
    return {**result, "out": str(out)}


def _out_folder(args: EvalArgs, preset: str) -> Path:
    if args.out:
        return Path(args.out)
    if is_ref(args.checkpoint):  # zoo:acrg-mini -> <data>/<preset>/zoo/acrg-mini.1/eval-<split>
        return data_dir(args.data_dir) / preset / "zoo" / Zoo().resolve(args.checkpoint).key / f"eval-{args.split}"
    if args.checkpoint:
        return Path(args.checkpoint).parent / f"eval-{args.split}"
    return data_dir(args.data_dir) / preset / "runs" / f"random-s{args.seed}" / f"eval-{args.split}"


def format_summary(result: dict) -> str:
    """The summary as a few lines: SR and SPL (percent) per L_opt bucket."""
    lines = [f"{result['method']} ({result['variant']}) on {result['preset']} {result['split']}: "
             f"{result['episodes']} episodes, {result['seconds']:.0f} s"]
    for key, row in result["table"].items():
        if row["n"]:
            lines.append(f"  {key:>6}  n={row['n']:4d}  SR {100 * row['SR']:5.1f}  SPL {100 * row['SPL']:5.1f}")
    if result.get("outcomes"):
        lines.append("  ended: " + ", ".join(f"{k} {100 * result['outcomes'][k]:.1f} %" for k in OUTCOMES))
    return "\n".join(lines)
