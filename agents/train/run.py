"""``acrg-bench train``: imitation, then A3C, with validation, checkpoints, logs and resume; one trainer for all.

Reads top to bottom (:func:`train`):

1. resolve the recipe (:func:`agents.recipe.resolve_recipe`: the flags over ``agents/recipes.toml``'s preset and
   method tables; the registry checks method and variant), open the train and val envs on the feature store
   (a missing or stale store names the command that builds it);
2. resume from ``last.pt`` if asked (refused for another method, variant, preset or feature store);
3. imitation: attention pretraining (:mod:`agents.train.attention_pretraining`) for VTNet and ACRG,
   DAgger (:mod:`agents.train.dagger`) for ``bc``, none for ORG (``--imitation`` overrides;
   ``attention+dagger`` runs both, DAgger of the whole agent as a warm start for A3C); each stage
   yields a record per epoch or round, which the loop logs and checkpoints;
4. A3C (:mod:`agents.train.a3c`, or :mod:`agents.train.ray_a3c` with ``--backend ray``), after a
   validation of the starting weights: the pretrained parameters at ``lr_pretrained``, the new ones
   at ``lr``; the backend yields a record per rollout, and the loop writes every ``log_every``
   episodes a TensorBoard / CSV row, every ``val_every`` a validation on the val episodes (argmax
   actions) that keeps ``best.pt`` by val success, every ``checkpoint_every`` an atomic ``last.pt``
   (model, optimiser, counters, RNG states); ``--time-limit`` ends a stage after the epoch, round
   or rollout that crosses the run's wall-clock budget;
5. ``result.json``: counters, time, frames per second, the best validation.

The loop asks the stages for their records and stops by no longer asking (closing the generator stops
the A3C workers): no callbacks, no control flow by exception.

Determinism: with one worker, a seed gives the same run on CPU and a resume continues it exactly
(every rollout is seeded by its number, see :mod:`agents.train.rollout`). With several Hogwild
workers the order of updates varies, so runs differ: compare them over repeated seeds.
The run folder is ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>/`` (``recipe.json`` holds the
recipe in sections; ``config.json`` holds
the full resolved config). ``random`` needs no training: a run record is written, no checkpoint.
"""

from __future__ import annotations

import json
import logging
import math
import time
from collections.abc import Iterator
from contextlib import closing
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from acrg_bullet.data.parallel import import_ray
from acrg_bullet.data.presets import get_preset
from acrg_bullet.roomspec.folders import code_version
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.evaluate import evaluate
from agents.config import TrainArgs
from agents.methods.agent import ModelAgent
from agents.methods.registry import build, check_variant, run_dirname
from agents.recipe import Recipe, base_of, imitation_parts, other_base, resolve_recipe
from agents.runtime.checkpoints import ARCH_VERSIONS
from agents.runtime.device import pick_device
from agents.runtime.logs import RunLog
from agents.runtime.nan_guard import NonFiniteLoss, nonfinite_message
from agents.runtime.precision import precision_record
from agents.runtime.run_folders import RUNS, preset_root, run_folder
from agents.runtime.threads import set_threads
from agents.train.a3c import make_optimizer, run_a3c, running_mean
from agents.train.attention_pretraining import ImitationSamples, pretrain_attention
from agents.train.dagger import dagger
from agents.train.imitation import ImitationRecord
from agents.train.navigation_checkpoint import CheckpointError, features_digest, load_checkpoint, save_checkpoint
from agents.train.rollout import LockstepEnvs, RolloutStats

log = logging.getLogger(__name__)


# --- names, folders, modes -------------------------------------------------------------------------------
def train_folder(args: TrainArgs) -> Path:
    """``--out``, else ``<data>/<preset>/runs/<method>[-<variant>][-<store>][-<base>]-s<seed>`` (the default
    variant, the ``oracle`` store and the preset's base recipe are not named):
    :func:`agents.runtime.run_folders.run_folder`."""
    name = run_dirname(args.method, check_variant(args.method, args.variant), args.seed, args.features,
                       other_base(args.preset, base_of(args)))
    return run_folder(args.out, preset_root(args.data_dir, args.preset), RUNS, name)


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
    return {"arch": {"method": args.method, "variant": variant}, "arch_version": ARCH_VERSIONS[args.method],
            "preset": args.preset, "stage": st.stage,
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


# --- the open run -------------------------------------------------------------------------------------------
@dataclass
class Run:
    """One ``train`` call's open run: what the loop reads and writes, and the three things it does often
    (log a row, checkpoint, validate).

    ``wall0`` is the run's wall time before this call (a resume adds to it); every log row records the
    run's wall seconds as ``wall``, the x axis of the learning curves against time (:mod:`agents.train.curves`).
    """

    args: TrainArgs
    variant: str
    out: Path
    digest: str  # the feature store's stamps (:func:`~agents.train.navigation_checkpoint.features_digest`)
    model: nn.Module
    st: RunState
    envs: LockstepEnvs
    validator: Validator
    logs: RunLog
    wall0: float = 0.0
    started: float = field(default_factory=time.perf_counter)

    @property
    def last(self) -> Path:
        return self.out / "last.pt"

    def elapsed(self) -> float:
        """The run's wall seconds (imitation, A3C, validations) over every call."""
        return self.wall0 + time.perf_counter() - self.started

    def over_budget(self) -> bool:
        return over_time_limit(self.args, self.elapsed())

    def log(self, group: str, step: int, values: dict[str, float]) -> None:
        self.logs.row(group, step, {**values, "wall": self.elapsed()})

    def save(self, optimizer: torch.optim.Optimizer | None = None, best: bool = False) -> None:
        """An atomic ``last.pt`` (model, optimiser, counters, RNG states), or with ``best`` a ``best.pt``: that one
        is for evaluation, so it holds no optimiser or imitation state (3/4 of ``last.pt``)."""
        self.st.counters.wall = self.elapsed()
        payload = _payload(self.args, self.variant, self.digest, self.model, self.st, optimizer)
        if best:
            payload.update(optimizer=None, imitation=None)
        save_checkpoint(self.out / "best.pt" if best else self.last, payload)

    def validated(self, **extra: int) -> dict:
        """Validate the network now (argmax, the val episodes): the run's ``last_val``, and ``best.pt`` when it
        beats the best so far (success, then SPL). ``extra`` keys follow ``episode`` in the record."""
        val = {"episode": self.st.counters.episodes, **extra, **self.validator(self.model.state_dict())}
        self.st.last_val = val
        if (val["success"], val["spl"]) > (self.st.best["success"], self.st.best["spl"]):
            self.st.best = dict(val)
            self.save(best=True)
        return val

    def close(self) -> None:
        self.logs.close()
        self.validator.close()
        self.envs.close()


@dataclass
class A3CTally:
    """The A3C numbers of this call beside the counters: the rows' window, the episodes' successes, its clock."""

    counters: Counters
    t0: float = field(default_factory=time.perf_counter)
    window: list[RolloutStats] = field(default_factory=list)  # the rollouts since the last train row
    successes: list[float] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.frames0, self.seconds0 = self.counters.frames, self.counters.seconds

    def add(self, s: RolloutStats) -> float:
        """Count rollout ``s`` in; returns the frames per second of this call's A3C so far."""
        c = self.counters
        c.episodes += s.episodes
        c.frames += s.frames
        c.updates += s.updates
        c.rollouts = max(c.rollouts, s.index + 1)
        c.seconds = self.seconds0 + time.perf_counter() - self.t0
        self.window.append(s)
        self.successes.extend(s.success)
        return (c.frames - self.frames0) / max(time.perf_counter() - self.t0, 1e-9)


# --- the command ------------------------------------------------------------------------------------------
def train(args: TrainArgs, progress: bool = True, stop_after: int | None = None) -> dict | None:
    """Train ``args.method`` (imitation, then A3C); returns the run's summary (also in ``result.json``).

    ``stop_after`` ends this call after that many imitation epochs or rounds of a stage, or A3C rollouts,
    as a kill would (nothing saved beyond the last checkpoint; returns None): the resume tests use it.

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
    out = train_folder(args)
    if args.method == "random":
        return _random_record(args, recipe, out)
    device = pick_device(args.device)
    set_threads(args.threads * max(args.workers, 1))  # imitation and validation use every worker's share
    torch.manual_seed(args.seed)
    mode = recipe.imitation.mode
    run, ck, parts = _open_run(args, recipe, out, device, progress)
    st, c = run.st, run.st.counters
    try:
        # 1. imitation, stage by stage (a resumed run skips the stages done), a checkpoint after every epoch or round
        for i, part in enumerate(parts):
            if st.stage != part:
                continue
            run.model.to(device)
            calls, cut = 0, False
            with closing(_imitation_records(run, part, device, progress)) as records:
                for record in records:
                    cut = run.over_budget()  # the time limit bounds imitation too: later epochs and stages are skipped
                    _after_imitation(run, part, record, cut)
                    calls += 1
                    if stop_after is not None and calls >= stop_after:
                        return None
                    if cut:
                        break
            run.model.cpu()
            st.stage, st.imitation = (parts[i + 1] if i + 1 < len(parts) and not cut else "a3c"), None
            run.save()
            if cut:
                log.info("time limit of %.1f min reached in imitation stage %s", args.time_limit, part)
                break
        run.envs.close()  # the A3C workers open their own

        # 2. A3C: the starting weights validated (episode 0 of the curves; best.pt keeps them if A3C never
        # improves), then a record per rollout, until the episodes or the time limit are used up
        set_threads(args.threads)
        rollouts = math.ceil(args.episodes / args.envs)
        optimizer = _a3c_optimizer(run, ck)
        tally = A3CTally(c)
        if st.last_val is None:
            run.log("val", c.episodes, run.validated())
            run.save(optimizer)
        if parts and run.over_budget() and c.rollouts < rollouts:  # imitation used the budget up: no A3C rollout
            log.info("time limit of %.1f min reached before A3C (imitation took it)", args.time_limit)
        else:
            calls = 0
            with tqdm(total=rollouts * args.envs, initial=c.episodes, desc=f"a3c {args.method}", unit="ep",
                      disable=not progress or rollouts == 0) as bar, \
                    closing(_a3c_rollouts(args, run.model, optimizer, c.rollouts, rollouts)) as stream:
                for s in stream:
                    if s.nonfinite:
                        raise NonFiniteLoss(nonfinite_message(f"rollout {s.index}: A3C loss", s.loss.get("loss"),
                                                              "lower --lr, or --bf16 off", run.last))
                    _after_rollout(run, s, optimizer, tally, bar)
                    calls += 1
                    if stop_after is not None and calls >= stop_after:
                        return None
                    if run.over_budget():
                        log.info("time limit of %.1f min reached after %d episodes", args.time_limit, c.episodes)
                        break
            if st.last_val is None or st.last_val["episode"] != c.episodes:
                run.log("val", c.episodes, run.validated())
        run.save(optimizer)
    finally:
        run.close()
    return _result(run, mode)


def _open_run(args: TrainArgs, recipe: Recipe, out: Path, device: torch.device, progress: bool
              ) -> tuple[Run, dict | None, tuple[str, ...]]:
    """The network and the envs, the state resumed (``last.pt``) or continued (``--continue``), ``config.json``.

    Returns the open run, the resumed checkpoint (None: a fresh start) and the imitation stages to run.
    """
    variant, mode = recipe.variant, recipe.imitation.mode
    model = build(args.method, variant)
    envs = LockstepEnvs(args.envs, model.observations, preset=args.preset, data_dir=args.data_dir,
                        features=args.features, rooms=args.rooms, max_steps=args.max_steps)
    validator = Validator(args, variant, model.observations, progress)
    root = preset_root(args.data_dir, args.preset)
    digest = features_digest(root, args.features, list(envs.base.rooms) + list(validator.envs.base.rooms))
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
              "arch_version": ARCH_VERSIONS[args.method], "continued_from": continued,
              "train_rooms": list(envs.base.rooms),
              "val_episodes": validator.episodes, "features_digest": digest, "device": str(device),
              "precision": precision_record(device, args.bf16), **code_version()}
    atomic_write(out / "config.json", json.dumps(config, indent=1) + "\n")
    atomic_write(out / "recipe.json", recipe.to_json())
    run = Run(args, variant, out, digest, model, st, envs, validator, RunLog(out), wall0=st.counters.wall)
    return run, ck, parts


def _result(run: Run, mode: str) -> dict:
    """``result.json``: the counters, frames per second, the best and the last validation."""
    args, c = run.args, run.st.counters
    result = {"method": args.method, "variant": run.variant, "preset": args.preset, "seed": args.seed,
              "imitation": mode, "time_limit_minutes": args.time_limit, **asdict(c),
              "fps": c.frames / max(c.seconds, 1e-9),
              "best": run.st.best, "last_val": run.st.last_val, "run": str(run.out)}
    (run.out / "result.json").write_text(json.dumps(result, indent=1) + "\n")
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


# --- imitation ---------------------------------------------------------------------------------------------
def _imitation_records(run: Run, part: str, device: torch.device, progress: bool) -> Iterator[ImitationRecord]:
    """Stage ``part`` (``attention`` or ``dagger``) from its resume state: a record per epoch or round."""
    args, st = run.args, run.st
    if part == "attention":
        val = ImitationSamples(run.validator.envs)
        skip = max(args.imitation_epochs - args.imitation_graph_epochs, 0) if args.method == "acrg" else 0
        return pretrain_attention(run.model, ImitationSamples(run.envs), args, device, skip_graph_epochs=skip,
                                  val=val, state=st.imitation, progress=progress)
    return dagger(run.model, run.envs, args, device, pretrained=set(st.pretrained), state=st.imitation,
                  progress=progress)


def _after_imitation(run: Run, part: str, record: ImitationRecord, over: bool) -> None:
    """Book an epoch or round: the resume state, the trained names, the log row and ``last.pt``.

    With ``dagger_val`` each DAgger round is validated like an A3C checkpoint and may become ``best.pt``;
    the last round's validation (or the one the time limit ends on) is the curves' episode 0.
    """
    st, args = run.st, run.args
    st.imitation = record.state
    metrics = record.metrics
    if part == "attention":
        st.pretrained = sorted(record.trained)
    else:  # the whole agent: names are full ones; keep the attention stage's
        st.pretrained = sorted(set(st.pretrained) | record.trained)
        if args.dagger_val:  # the A3C stage then starts without validating these weights again
            val = run.validated(dagger_round=record.index)
            metrics = {**metrics, **{f"val_{k}": v for k, v in val.items() if k in ("success", "spl", "length")}}
            if record.index == args.dagger_rounds or over:
                run.log("val", st.counters.episodes, val)
    run.log(f"imitation-{part}", record.index, metrics)
    run.save()


def over_time_limit(args: TrainArgs, elapsed_s: float) -> bool:
    """Whether a run that has trained ``elapsed_s`` seconds has used its ``--time-limit`` (minutes; 0: none)."""
    return args.time_limit > 0 and elapsed_s >= 60 * args.time_limit


# --- A3C ----------------------------------------------------------------------------------------------------
def _a3c_optimizer(run: Run, ck: dict | None) -> torch.optim.Optimizer:
    """SharedAdam with the imitation-trained parameters at ``lr_pretrained``; a resumed A3C stage's state."""
    optimizer = make_optimizer(run.model, set(run.st.pretrained), run.args)
    if ck is not None and ck["stage"] == "a3c" and ck["optimizer"] is not None:
        optimizer.load_state_dict(ck["optimizer"])
    return optimizer


def _a3c_rollouts(args: TrainArgs, model: nn.Module, optimizer: torch.optim.Optimizer, first: int, rollouts: int
                  ) -> Iterator[RolloutStats]:
    """Rollouts ``first .. rollouts - 1`` on the local backend (one worker or Hogwild) or on Ray's."""
    if args.backend == "ray":
        from agents.train.ray_a3c import run_a3c_ray

        return run_a3c_ray(args, model, optimizer, first, rollouts)
    return run_a3c(args, model, optimizer, first, rollouts)


def _after_rollout(run: Run, s: RolloutStats, optimizer: torch.optim.Optimizer, tally: A3CTally, bar: tqdm) -> None:
    """Book a rollout: the counters, and where its episodes cross them a train row, a validation, ``last.pt``."""
    args, c = run.args, run.st.counters
    fps = tally.add(s)
    bar.update(s.episodes)
    bar.set_postfix(success=f"{running_mean(tally.successes):.2f}", fps=f"{fps:.0f}")
    if _crossed(c.episodes, s.episodes, args.log_every):
        run.log("train", c.episodes, _summary(tally.window, fps))
        tally.window.clear()
    if _crossed(c.episodes, s.episodes, args.val_every):
        run.log("val", c.episodes, run.validated())
    if _crossed(c.episodes, s.episodes, args.checkpoint_every):
        run.save(optimizer)


def _crossed(total: int, added: int, every: int) -> bool:
    """Whether ``total - added .. total`` passed a multiple of ``every``."""
    return every > 0 and total // every > (total - added) // every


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
