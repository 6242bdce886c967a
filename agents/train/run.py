"""``acrg-bench train``: imitation, then A3C, with validation, checkpoints, logs and resume; one trainer for all.

Reads top to bottom (:func:`train`):

1. resolve the arguments (preset scale from :data:`agents.config.TRAIN_SCALE`), check method and
   variant (the registry lists the valid ones), open the train and val envs on the feature store
   (a missing or stale store names the command that builds it);
2. resume from ``last.pt`` if asked (refused for another method, variant, preset or feature store);
3. imitation: attention pretraining (:mod:`agents.train.attention_pretraining`) for VTNet and ACRG, DAgger
   (:mod:`agents.train.dagger`) for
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
The run folder is ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>/`` (``config.json`` holds
the full resolved config). ``random`` needs no training: a run record is written, no checkpoint.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field, replace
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
from agents.methods.registry import ATTENTION_METHODS, build, run_dirname, variants
from agents.runtime.device import pick_device
from agents.runtime.folders import RUNS, preset_root, run_folder
from agents.runtime.logs import RunLog
from agents.runtime.nan_guard import NonFiniteLoss
from agents.runtime.threads import set_threads
from agents.train.a3c import make_optimizer, run_a3c, running_mean
from agents.train.attention_pretraining import ImitationSamples, pretrain_attention
from agents.train.dagger import dagger
from agents.train.navigation_checkpoint import CheckpointError, features_digest, load_checkpoint, save_checkpoint
from agents.train.rollout import LockstepEnvs, RolloutStats

log = logging.getLogger(__name__)


class Interrupted(Exception):
    """Raised inside a run by ``stop_after`` (tests): the run stops as a kill would, after its last checkpoint."""


class OverBudget(Exception):
    """Raised by the A3C callback once the run's wall time passes ``--time-limit``: A3C ends there."""


# --- names, folders, modes -------------------------------------------------------------------------------
def resolve_variant(method: str, variant: str | None) -> str:
    """The variant's name (None: the method's default); ``ValueError`` listing the valid ones otherwise."""
    names = variants(method)
    if variant is None:
        return names[0]
    if variant not in names:
        raise ValueError(f"unknown variant {variant!r} of method {method!r}; expected one of {', '.join(names)}")
    return variant


def train_folder(args: TrainArgs) -> Path:
    """``--out``, else ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>`` (the default variant and
    the ``oracle`` store are not named): :func:`agents.runtime.folders.run_folder`."""
    name = run_dirname(args.method, resolve_variant(args.method, args.variant), args.seed, args.features)
    return run_folder(args.out, preset_root(args.data_dir, args.preset), RUNS, name)


def imitation_mode(method: str, variant: str, asked: str, warm_start: bool = False) -> str:
    """``attention``, ``dagger``, ``attention+dagger`` or ``none``.

    ``auto`` picks the paper's recipe (bc: DAgger), and with ``warm_start`` ends it with DAgger.
    """
    if asked == "auto":
        if method == "bc":
            return "dagger"
        paper = "none"
        if method == "vtnet":
            paper = "attention"
        elif method == "acrg":
            from agents.methods.acrg import pretrains_attention

            paper = "attention" if pretrains_attention(variant) else "none"
        if not warm_start:
            return paper
        return "dagger" if paper == "none" else paper + "+dagger"
    if asked.startswith("attention") and method not in ATTENTION_METHODS:
        raise ValueError(f"imitation {asked!r}: {method} has no attention block to pretrain; use --imitation dagger")
    return asked


def imitation_parts(mode: str) -> tuple[str, ...]:
    """The imitation stages of ``mode`` in order (each a checkpoint ``stage``; A3C follows)."""
    return () if mode == "none" else tuple(mode.split("+"))


def recipe(args: TrainArgs) -> TrainArgs:
    """What ``train`` runs: :meth:`TrainArgs.resolved`, less a preset's frozen-encoder settings where no attention
    pretraining comes first (ACRG's ``no-pretrain`` rows of Table IV): frozen, that encoder would stay at its
    random initialisation, so DAgger trains it instead.

    Raises:
        ValueError: ``dagger_frozen_encoder`` or ``imitation_graph_epochs`` asked for by flag on such a run.
    """
    out = args.resolved()
    variant = resolve_variant(out.method, out.variant)
    mode = imitation_mode(out.method, variant, out.imitation, bool(out.warm_start))
    if out.method not in ATTENTION_METHODS or "attention" in imitation_parts(mode):  # others: no encoder to freeze
        return out
    asked = [k for k in ("dagger_frozen_encoder", "imitation_graph_epochs") if getattr(args, k)]
    if asked:
        raise ValueError(f"{', '.join(asked)}: imitation {mode!r} of {out.method} {variant!r} has no "
                         "attention pretraining, so a frozen encoder would keep its random initialisation; "
                         "leave them at 0")
    return replace(out, dagger_frozen_encoder=0, imitation_graph_epochs=0)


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
    args = recipe(args)
    get_preset(args.preset)
    if args.backend == "ray":
        import_ray()  # before imitation, not after it: say now that Ray is missing
    variant = resolve_variant(args.method, args.variant)
    out = train_folder(args)
    if args.method == "random":
        return _random_record(args, out)
    device = pick_device(args.device)
    set_threads(args.threads * max(args.workers, 1))  # imitation and validation use every worker's share
    torch.manual_seed(args.seed)
    model = build(args.method, variant)
    mode = imitation_mode(args.method, variant, args.imitation, bool(args.warm_start))
    envs = LockstepEnvs(args.envs, model.observations, preset=args.preset, data_dir=args.data_dir,
                        features=args.features, rooms=args.rooms, max_steps=args.max_steps)
    validate = Validator(args, variant, model.observations, progress)
    root = preset_root(args.data_dir, args.preset)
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
    t_call, wall0 = time.perf_counter(), st.counters.wall

    def elapsed() -> float:
        return wall0 + time.perf_counter() - t_call

    logs = RunLog(out, elapsed)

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


def _random_record(args: TrainArgs, out: Path) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    record = {"method": "random", "preset": args.preset, "seed": args.seed, "trained": False,
              "note": "random needs no training: uniform actions (Done included); evaluate it directly"}
    atomic_write(out / "config.json", json.dumps(asdict(args), indent=1) + "\n")
    (out / "result.json").write_text(json.dumps(record, indent=1) + "\n")
    return {**record, "run": str(out)}


def _imitation(args: TrainArgs, mode: str, model: nn.Module, envs: LockstepEnvs, validate: Validator,
               device: torch.device, st: RunState, logs: RunLog, save, out: Path, stop_after: int | None,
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


def _a3c(args: TrainArgs, model: nn.Module, validate: Validator, st: RunState, logs: RunLog, save, ck: dict | None,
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
