"""``acrg-bench train``: imitation, then A3C, with validation, checkpoints, logs and resume; one trainer for all.

Reads top to bottom (:func:`train`):

1. resolve the recipe (:func:`agents.recipe.resolve_recipe`: the flags over ``agents/recipes.toml``'s preset and
   method tables; the registry checks method and variant), open the train and val envs on the feature store
   (a missing or stale store names the command that builds it);
2. resume from ``last.pt`` if asked (refused for another method, variant, preset or feature store);
3. imitation (:mod:`agents.train.imitation`): attention pretraining for VTNet and ACRG, DAgger for
   ``bc``, none for ORG (``--imitation`` overrides; ``attention+dagger`` runs both, DAgger of the
   whole agent as a warm start for A3C), checkpointed every epoch or round;
4. A3C (:mod:`agents.train.a3c`, or :mod:`agents.train.ray_a3c` with ``--backend ray``), after a
   validation of the starting weights: the pretrained parameters at ``lr_pretrained``, the new ones
   at ``lr``; every ``log_every`` episodes a
   TensorBoard / CSV row, every ``val_every`` a validation on the val episodes (argmax actions)
   that keeps ``best.pt`` by val success, every ``checkpoint_every`` an atomic ``last.pt`` (model,
   optimiser, counters, RNG states); ``--time-limit`` ends it after the rollout that crosses the
   run's wall-clock budget;
5. ``result.json``: counters, time, frames per second, the best validation.

Determinism: with one worker, a seed gives the same run on CPU and a resume continues it exactly
(every rollout is seeded by its number, see :mod:`agents.train.rollout`). With several Hogwild
workers the order of updates varies, so runs differ: compare them over repeated seeds.
The run folder is ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>/`` (``recipe.json`` holds the
recipe in sections, ``config.json`` the same settings flat, with the rooms, store digest and code version).
``random`` needs no training: a run record is written, no checkpoint.
"""

from __future__ import annotations

import csv
import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from acrg_bullet.data.parallel import import_ray
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.roomspec.folders import code_version
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.evaluate import evaluate
from agents.config import TrainArgs
from agents.methods.agent import ModelAgent
from agents.methods.registry import build, check_variant, run_dirname
from agents.perception.train import NonFiniteLoss, pick_device, set_threads
from agents.recipe import Recipe, imitation_parts, resolve_recipe
from agents.train.a3c import make_optimizer, run_a3c, running_mean
from agents.train.checkpoint import CheckpointError, features_digest, load_checkpoint, save_checkpoint
from agents.train.imitation import ImitationSamples, dagger, pretrain_attention
from agents.train.rollout import LockstepEnvs, RolloutStats

log = logging.getLogger(__name__)


class Interrupted(Exception):
    """Raised inside a run by ``stop_after`` (tests): the run stops as a kill would, after its last checkpoint."""


class OverBudget(Exception):
    """Raised by the A3C callback once the run's wall time passes ``--time-limit``: A3C ends there."""


# --- names, folders, modes -------------------------------------------------------------------------------
def run_folder(args: TrainArgs) -> Path:
    """``--out``, else ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>`` (the default variant and
    the ``oracle`` store are not named)."""
    if args.out:
        return Path(args.out)
    name = run_dirname(args.method, check_variant(args.method, args.variant), args.seed, args.features)
    return data_dir(args.data_dir) / args.preset / "runs" / name


# --- logs -------------------------------------------------------------------------------------------------
class Logs:
    """TensorBoard scalars and a long CSV (``group, step, name, value``) in the run folder.

    ``clock`` gives the run's wall seconds (over resumes); every row then also records it as ``wall``,
    the x axis of the learning curves against time (:mod:`agents.train.curves`).
    """

    def __init__(self, folder: Path, clock=None):
        self.csv = folder / "log.csv"
        self.clock = clock
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tb = SummaryWriter(str(folder / "tb"))
        except ImportError:  # tensorboard is a dependency; a broken install should not stop a run
            log.warning("tensorboard is not importable; logging to the CSV only")
            self.tb = None

    def row(self, group: str, step: int, values: dict[str, float]) -> None:
        if self.clock is not None:
            values = {**values, "wall": self.clock()}
        new = not self.csv.exists()
        with self.csv.open("a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(["group", "step", "name", "value"])
            for k, v in values.items():
                w.writerow([group, step, k, v])
                if self.tb is not None:
                    self.tb.add_scalar(f"{group}/{k}", v, step)

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()


# --- validation -------------------------------------------------------------------------------------------
class Validator:
    """Argmax episodes of the val split with a copy of the network (:func:`acrg_bullet.task.evaluate.evaluate`)."""

    def __init__(self, args: TrainArgs, variant: str, names: tuple[str, ...], progress: bool = False):
        self.progress = progress
        self.envs = LockstepEnvs(args.val_envs, names, preset=args.preset, split="val", data_dir=args.data_dir,
                                 features=args.features, max_steps=args.val_max_steps)
        self.episodes = self.envs.spread(args.val_episodes)  # over every val room
        self.vec = self.envs.vector_env()
        self.model = build(args.method, variant)

    def __call__(self, state: dict[str, torch.Tensor]) -> dict[str, float]:
        self.model.load_state_dict(state)
        summary = evaluate(self.vec, ModelAgent(self.model, greedy=True, device="cpu"), self.episodes,
                           progress="val" if self.progress else None)
        table = summary.table()["all"]
        return {"success": table["SR"], "spl": table["SPL"], "episodes": len(summary.results),
                "length": float(np.mean([r.length for r in summary.results]))}

    def close(self) -> None:
        self.vec.close()


# --- the run's state ---------------------------------------------------------------------------------------
@dataclass
class Counters:
    """What a resume restores besides the weights: how far each stage got."""

    episodes: int = 0
    frames: int = 0
    rollouts: int = 0  # the next rollout number
    updates: int = 0
    seconds: float = 0.0  # A3C wall time over all calls
    wall: float = 0.0  # the whole run's wall time (imitation, A3C, validations) over all calls


@dataclass
class RunState:
    stage: str = "a3c"  # an imitation part (attention, dagger), then a3c
    counters: Counters = field(default_factory=Counters)
    pretrained: list[str] = field(default_factory=list)
    imitation: dict | None = None  # the imitation stage's resume state
    best: dict = field(default_factory=lambda: {"episode": -1, "success": -math.inf, "spl": -math.inf})
    last_val: dict | None = None


def _payload(args: TrainArgs, variant: str, digest: str, model: nn.Module, st: RunState,
             optimizer: torch.optim.Optimizer | None) -> dict[str, Any]:
    return {"arch": {"method": args.method, "variant": variant}, "preset": args.preset, "stage": st.stage,
            "counters": asdict(st.counters), "state": model.state_dict(), "pretrained": st.pretrained,
            "optimizer": None if optimizer is None else optimizer.state_dict(), "imitation": st.imitation,
            "best": st.best, "last_val": st.last_val, "args": asdict(args), "features": digest,
            "rng": {"torch": torch.get_rng_state(), "numpy": np.random.get_state()}}


def _restore(ck: dict, model: nn.Module, digest: str, path: Path) -> RunState:
    if ck.get("features") != digest:
        raise CheckpointError(path, "the feature store changed since this run started (other stamps)",
                              "start a new run (another --out or --seed), or rebuild the features it trained on")
    model.load_state_dict(ck["state"])
    torch.set_rng_state(ck["rng"]["torch"])
    np.random.set_state(ck["rng"]["numpy"])
    return RunState(stage=ck["stage"], counters=Counters(**ck["counters"]), pretrained=list(ck["pretrained"]),
                    imitation=ck["imitation"], best=dict(ck["best"]), last_val=ck.get("last_val"))


# --- the command ------------------------------------------------------------------------------------------
def train(args: TrainArgs, progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Train ``args.method`` (imitation, then A3C); returns the run's summary (also in ``result.json``).

    ``stop_after`` ends this call after that many A3C rollouts (or imitation epochs / rounds), as a
    kill would (nothing saved beyond the last checkpoint; returns None): the resume tests use it.

    Raises:
        ValueError: an unknown method, variant or preset, features missing or stale (the message
            names the command that builds them), a checkpoint of another run.
        NonFiniteLoss: a NaN or infinite loss; the last good checkpoint stays.
    """
    recipe = resolve_recipe(args)
    args = recipe.train_args()
    get_preset(args.preset)
    if args.backend == "ray":
        import_ray()  # before imitation, not after it: say now that Ray is missing
    variant = recipe.variant
    out = run_folder(args)
    if args.method == "random":
        return _random_record(args, recipe, out)
    device = pick_device(args.device)
    set_threads(args.threads * max(args.workers, 1))  # imitation and validation use every worker's share
    torch.manual_seed(args.seed)
    model = build(args.method, variant)
    mode = recipe.imitation.mode
    envs = LockstepEnvs(args.envs, model.observations, preset=args.preset, data_dir=args.data_dir,
                        features=args.features, rooms=args.rooms, max_steps=args.max_steps)
    validate = Validator(args, variant, model.observations, progress)
    root = data_dir(args.data_dir) / args.preset
    digest = features_digest(root, args.features, list(envs.base.rooms) + list(validate.envs.base.rooms))
    last = out / "last.pt"
    parts = () if args.continue_from else imitation_parts(mode)  # a continued agent starts at A3C
    st = RunState(stage=parts[0] if parts else "a3c")
    if last.exists() and not args.resume:
        raise ValueError(f"{out} already holds a run (last.pt); pass --resume to continue it, or another --out/--seed")
    ck = load_checkpoint(last, {"method": args.method, "variant": variant}, args.preset) if args.resume and \
        last.exists() else None
    if ck is not None:
        st = _restore(ck, model, digest, last)
        log.info("resumed %s: stage %s, %d episodes", last, st.stage, st.counters.episodes)
    continued = _continue(args, variant, model, st) if args.continue_from else None
    if continued is not None and ck is not None:  # a resumed continuation keeps its counters and weights
        continued = json.loads((out / "config.json").read_text())["continued_from"]
    out.mkdir(parents=True, exist_ok=True)
    config = {**asdict(args), "variant": variant, "imitation": "none (continued)" if continued else mode,
              "continued_from": continued, "train_rooms": list(envs.base.rooms),
              "val_episodes": validate.episodes, "features_digest": digest, "device": str(device),
              **code_version()}
    atomic_write(out / "config.json", json.dumps(config, indent=1) + "\n")
    atomic_write(out / "recipe.json", recipe.to_json())
    t_call, wall0 = time.perf_counter(), st.counters.wall

    def elapsed() -> float:
        return wall0 + time.perf_counter() - t_call

    logs = Logs(out, elapsed)

    def save(optimizer: torch.optim.Optimizer | None = None, path: Path = last) -> None:
        st.counters.wall = elapsed()
        payload = _payload(args, variant, digest, model, st, optimizer)
        if path != last:  # best.pt is for evaluation: no optimizer or imitation state (3/4 of last.pt)
            payload.update(optimizer=None, imitation=None)
        save_checkpoint(path, payload)

    try:
        for i, part in enumerate(parts):
            if st.stage != part:
                continue
            cut = _imitation(args, part, model, envs, validate, device, st, logs, save, out, stop_after, progress,
                             elapsed)
            model.cpu()
            st.stage, st.imitation = (parts[i + 1] if i + 1 < len(parts) and not cut else "a3c"), None
            save()
            if cut:  # the time limit bounds imitation too: its later epochs, rounds and stages are skipped
                log.info("time limit of %.1f min reached in imitation stage %s", args.time_limit, part)
                break
        envs.close()  # the A3C workers open their own
        _a3c(args, model, validate, st, logs, save, ck, out, progress, stop_after, elapsed, imitated=bool(parts))
    except Interrupted:
        return None
    finally:
        logs.close()
        validate.close()
        envs.close()
    result = {"method": args.method, "variant": variant, "preset": args.preset, "seed": args.seed,
              "imitation": mode, "time_limit_minutes": args.time_limit, **asdict(st.counters),
              "fps": st.counters.frames / max(st.counters.seconds, 1e-9),
              "best": st.best, "last_val": st.last_val, "run": str(out)}
    (out / "result.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


def _continue(args: TrainArgs, variant: str, model: nn.Module, st: RunState) -> dict:
    """``--continue zoo:NAME``: the entry's weights into ``model``, its imitation-trained parameters as the
    ``pretrained`` ones (``lr_pretrained`` in A3C, as after imitation); what the run's config records."""
    ck = load_checkpoint(args.continue_from)
    if ck["arch"] != {"method": args.method, "variant": variant}:
        raise ValueError(f"{args.continue_from} is {ck['arch']['method']} ({ck['arch']['variant']}), not "
                         f"{args.method} ({variant}); pass --method {ck['arch']['method']}")
    model.load_state_dict(ck["state"])
    st.pretrained = sorted(ck.get("pretrained") or [])
    entry = ck["zoo"]
    return {"entry": entry.key, "sha256": entry.record["sha256"], "cumulative": dict(entry.record["cumulative"])}


def _random_record(args: TrainArgs, recipe: Recipe, out: Path) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    record = {"method": "random", "preset": args.preset, "seed": args.seed, "trained": False,
              "note": "random needs no training: uniform actions (Done included); evaluate it directly"}
    atomic_write(out / "config.json", json.dumps(asdict(args), indent=1) + "\n")
    atomic_write(out / "recipe.json", recipe.to_json())
    (out / "result.json").write_text(json.dumps(record, indent=1) + "\n")
    return {**record, "run": str(out)}


def _imitation(args: TrainArgs, mode: str, model: nn.Module, envs: LockstepEnvs, validate: Validator,
               device: torch.device, st: RunState, logs: Logs, save, out: Path, stop_after: int | None,
               progress: bool, elapsed=lambda: 0.0) -> bool:
    """One imitation stage (``attention`` or ``dagger``), checkpointed after every epoch or round; True when
    the run's time limit (``elapsed()`` seconds against ``time_limit`` minutes) ended it after an epoch or round.

    With ``dagger_val`` each DAgger round is validated like an A3C checkpoint and may become ``best.pt``.
    """
    model.to(device)
    calls = 0

    def on_epoch(epoch: int, metrics: dict[str, float], state: dict) -> None:
        nonlocal calls
        over = over_time_limit(args, elapsed())
        st.imitation = state
        if mode == "attention":
            st.pretrained = sorted(_pretrained_so_far(state))
        else:  # the whole agent: names are full ones; keep the attention stage's
            st.pretrained = sorted(set(st.pretrained) | {n for n, hit in state["touched"].items() if hit})
            if args.dagger_val:  # every round is a candidate for best.pt, as the A3C validations are
                val = {"episode": st.counters.episodes, "dagger_round": epoch, **validate(model.state_dict())}
                metrics = {**metrics, **{f"val_{k}": v for k, v in val.items() if k in ("success", "spl", "length")}}
                st.last_val = val  # the A3C stage then starts without validating these weights again
                keep_best(st, val, lambda: save(None, out / "best.pt"))
                if epoch == args.dagger_rounds or over:  # the last round's weights start A3C: the curves' episode 0
                    logs.row("val", st.counters.episodes, val)
        logs.row(f"imitation-{mode}", epoch, metrics)
        save()
        calls += 1
        if stop_after is not None and calls >= stop_after:
            raise Interrupted
        if over:
            raise OverBudget

    try:
        _imitation_stage(args, mode, model, envs, validate, device, st, on_epoch, progress)
    except OverBudget:
        return True
    return False


def _imitation_stage(args: TrainArgs, mode: str, model: nn.Module, envs: LockstepEnvs, validate: Validator,
                     device: torch.device, st: RunState, on_epoch, progress: bool) -> None:
    if mode == "attention":
        val = ImitationSamples(validate.envs)
        skip = max(args.imitation_epochs - args.imitation_graph_epochs, 0) if args.method == "acrg" else 0
        names = pretrain_attention(model, ImitationSamples(envs), args, device, skip_graph_epochs=skip,
                                   val=val, state=st.imitation, on_epoch=on_epoch, progress=progress)
        st.pretrained = sorted(names)
    else:
        st.pretrained = sorted(set(st.pretrained) | dagger(model, envs, args, device, pretrained=set(st.pretrained),
                                                           state=st.imitation, on_round=on_epoch,
                                                           progress=progress))


def over_time_limit(args: TrainArgs, elapsed_s: float) -> bool:
    """Whether a run that has trained ``elapsed_s`` seconds has used its ``--time-limit`` (minutes; 0: none)."""
    return args.time_limit > 0 and elapsed_s >= 60 * args.time_limit


def keep_best(st: RunState, val: dict, save_best) -> None:
    """Make ``val``'s weights ``best.pt`` (``save_best()``) when they beat the best so far: success, then SPL."""
    if (val["success"], val["spl"]) > (st.best["success"], st.best["spl"]):
        st.best = dict(val)
        save_best()


def _pretrained_so_far(state: dict) -> set[str]:
    return {f"visual.{n}" for n, hit in state["touched"].items() if hit}


def _crossed(total: int, added: int, every: int) -> bool:
    """Whether ``total - added .. total`` passed a multiple of ``every``."""
    return every > 0 and total // every > (total - added) // every


def _a3c(args: TrainArgs, model: nn.Module, validate: Validator, st: RunState, logs: Logs, save, ck: dict | None,
         out: Path, progress: bool, stop_after: int | None, elapsed, imitated: bool = False) -> None:
    """A validation of the starting weights, the A3C stage, then a last validation (unless one just ran) and checkpoint.

    The first validation puts the imitation result (or the initial policy) at episode 0 of the
    curves, and lets ``best.pt`` keep it when A3C never improves on it. When imitation has used the time
    limit up, no A3C rollout runs (the limit otherwise stops A3C after the rollout that crosses it).
    """
    set_threads(args.threads)
    c = st.counters
    rollouts = math.ceil(args.episodes / args.envs)
    optimizer = make_optimizer(model, set(st.pretrained), args)
    if ck is not None and ck["stage"] == "a3c" and ck["optimizer"] is not None:
        optimizer.load_state_dict(ck["optimizer"])
    window: list[RolloutStats] = []
    successes: list[float] = []
    bar = tqdm(total=rollouts * args.envs, initial=c.episodes, desc=f"a3c {args.method}", unit="ep",
               disable=not progress or rollouts == 0)
    t0, frames0, seconds0, calls = time.perf_counter(), c.frames, c.seconds, 0
    over_budget = lambda: over_time_limit(args, elapsed())  # noqa: E731

    def validation() -> None:
        st.last_val = {"episode": c.episodes, **validate(model.state_dict())}
        logs.row("val", c.episodes, st.last_val)
        keep_best(st, st.last_val, lambda: save(optimizer, out / "best.pt"))

    def on_result(s: RolloutStats) -> None:
        nonlocal calls
        if s.nonfinite:
            raise NonFiniteLoss(f"rollout {s.index}: A3C loss is {s.loss.get('loss')}; the last good checkpoint "
                                f"is {out / 'last.pt'} (lower --lr, or --bf16 off)")
        c.episodes += s.episodes
        c.frames += s.frames
        c.updates += 1
        c.rollouts = max(c.rollouts, s.index + 1)
        c.seconds = seconds0 + time.perf_counter() - t0
        window.append(s)
        successes.extend(s.success)
        fps = (c.frames - frames0) / max(time.perf_counter() - t0, 1e-9)
        bar.update(s.episodes)
        bar.set_postfix(success=f"{running_mean(successes):.2f}", fps=f"{fps:.0f}")
        if _crossed(c.episodes, s.episodes, args.log_every):
            logs.row("train", c.episodes, _summary(window, fps))
            window.clear()
        if _crossed(c.episodes, s.episodes, args.val_every):
            validation()
        if _crossed(c.episodes, s.episodes, args.checkpoint_every):
            save(optimizer)
        calls += 1
        if stop_after is not None and calls >= stop_after:
            raise Interrupted
        if over_budget():
            raise OverBudget

    if st.last_val is None:
        validation()
        save(optimizer)
    if imitated and over_budget() and c.rollouts < rollouts:
        # imitation used the budget up: no A3C rollout, and so no second validation of the same weights
        log.info("time limit of %.1f min reached before A3C (imitation took it)", args.time_limit)
        save(optimizer)
        return
    try:
        if args.backend == "ray":
            from agents.train.ray_a3c import run_a3c_ray

            run_a3c_ray(args, model, optimizer, c.rollouts, rollouts, on_result)
        else:
            run_a3c(args, model, optimizer, c.rollouts, rollouts, on_result)
    except OverBudget:
        log.info("time limit of %.1f min reached after %d episodes", args.time_limit, c.episodes)
    finally:
        bar.close()
    if st.last_val is None or st.last_val["episode"] != c.episodes:
        validation()
    save(optimizer)


def _summary(window: list[RolloutStats], fps: float) -> dict[str, float]:
    """Means over the episodes (and rollouts) since the last row."""
    ep = lambda key: float(np.mean([v for s in window for v in getattr(s, key)]))  # noqa: E731
    loss = {k: float(np.mean([s.loss[k] for s in window])) for k in window[0].loss}
    act = sum(s.act_seconds for s in window)
    learn = sum(s.learn_seconds for s in window)
    row = {"reward": ep("reward"), "success": ep("success"), "spl": ep("spl"), "length": ep("length"), **loss,
           "fps": fps, "learn_share": learn / max(act + learn, 1e-9)}
    stale = [s.staleness for s in window if s.staleness is not None]
    if stale:  # the Ray backend measures it
        row["staleness"], row["staleness_max"] = float(np.mean(stale)), float(max(stale))
    return row
