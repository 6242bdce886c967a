"""A3C over Ray (``train --backend ray``): rollout actors send gradients, the driver applies them.

The same algorithm as the Hogwild trainer of :mod:`agents.train.a3c`, on another engine:

* ``workers`` Ray actors each hold an :class:`~agents.train.a3c.A3CWorker` (its ``envs`` lockstep
  environments and a local model) and run one rollout at a time: act on the weights they were
  sent, compute the clipped gradients of their own rollout, return them with the stats;
* the driver holds the shared parameters and the same :class:`~agents.train.a3c.SharedAdam`; it
  applies each gradient as it arrives (:func:`ray.wait`, first come first served), puts the new
  weights into the object store once per update, and sends them with the actor's next rollout.

Where it differs from Hogwild. Hogwild workers write into shared memory without a lock, so an
update may mix with another's; here the driver applies updates one at a time, each whole. The price
is staleness: a gradient was computed on weights some updates old. It is measured per rollout
(:attr:`~agents.train.rollout.RolloutStats.staleness`, the ``staleness`` column of the training
log) and bounded: a gradient more than ``ray_max_staleness`` updates old (default 2 x workers) is
dropped and its rollout rerun on fresh weights (a rollout is a pure function of the weights and its
number). With one actor there is no staleness and the run equals the local one-worker run.

A lost actor (its process or node died) is replaced by a new one and its rollout rerun, up to
:data:`RESTARTS_PER_WORKER` times per worker; checkpoints and ``--resume`` are the trainer's, as
for the local backend (the counters say which rollout comes next).
"""

from __future__ import annotations

import logging
import time
import warnings
from collections import deque
from collections.abc import Generator, Mapping
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from acrg_bullet.data.parallel import ray_session
from agents.config import TrainArgs
from agents.runtime.threads import set_threads
from agents.train.a3c import A3CWorker, SharedAdam, WorkerFactory, apply_updates
from agents.train.rollout import RolloutResult, RolloutStats

log = logging.getLogger(__name__)
Tensor = torch.Tensor
RESTARTS_PER_WORKER = 3


def to_numpy(tensors: Mapping[str, Tensor]) -> dict[str, np.ndarray]:
    """Tensors as numpy arrays, which Ray stores once and reads without a copy (pickled tensors: both ways)."""
    return {k: v.detach().cpu().numpy() for k, v in tensors.items()}


def to_torch(arrays: Mapping[str, np.ndarray]) -> dict[str, Tensor]:
    """The inverse of :func:`to_numpy`; the arrays may be the object store's read-only ones (not written to)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="The given NumPy array is not writable")
        return {k: torch.from_numpy(v) for k, v in arrays.items()}


class RolloutActor:
    """The body of a Ray actor (``ray.remote`` is applied when the backend starts): one worker, its rollouts.

    Weights come and gradients go as numpy arrays (:func:`to_numpy`): measured on ORG's 38.9 MB of
    weights, ``ray.put`` takes 40 ms and ``ray.get`` 0.8 ms, against 95 and 39 ms as tensors.
    """

    def __init__(self, args: TrainArgs, make_worker: WorkerFactory):
        set_threads(args.threads)
        self.worker = make_worker(args)

    def run_rollout(self, weights: Mapping[str, np.ndarray], index: int
                    ) -> tuple[list[dict[str, np.ndarray]] | None, RolloutStats]:
        result = self.worker.run_rollout(to_torch(weights), index)  # load_state_dict copies them
        return (None if result.gradients is None else [to_numpy(g) for g in result.gradients]), result.stats


@dataclass
class RayReport:
    """What the driver saw: updates applied, gradients dropped as too stale, actors replaced, its own time."""

    updates: int = 0
    dropped: int = 0
    restarts: int = 0
    max_staleness: int = 0
    apply_seconds: float = 0.0  # optimiser steps
    put_seconds: float = 0.0  # weights into the object store


def run_a3c_ray(args: TrainArgs, shared: nn.Module, optimizer: SharedAdam, first_rollout: int, rollouts: int,
                make_worker: WorkerFactory = A3CWorker) -> Generator[RolloutStats, None, RayReport]:
    """Run rollouts ``first_rollout .. rollouts - 1`` on ``args.workers`` Ray actors; yield each one's stats.

    As :func:`~agents.train.a3c.run_a3c`: a rollout's gradients are applied before its stats are yielded,
    and closing the generator (time limit, a non-finite loss) kills the actors. It returns (as its
    ``StopIteration`` value) the driver's :class:`RayReport`, which it also logs.
    """
    bound = args.ray_max_staleness or 2 * args.workers
    report = RayReport()
    with ray_session(args.ray_address, args.workers * args.threads) as ray:
        make_actor = ray.remote(num_cpus=args.threads, max_restarts=0)(RolloutActor).remote
        actors = [make_actor(args, make_worker) for _ in range(args.workers)]
        restarts = [0] * args.workers
        rerun: deque[int] = deque()  # rollouts to run again (lost actor, too stale), before new ones
        following = first_rollout
        version, weights = 0, ray.put(to_numpy(shared.state_dict()))
        inflight: dict = {}  # object ref -> (worker slot, rollout number, weights version)

        def submit(slot: int) -> None:
            nonlocal following
            if rerun:
                index = rerun.popleft()
            elif following < rollouts:
                index, following = following, following + 1
            else:
                return
            inflight[actors[slot].run_rollout.remote(weights, index)] = (slot, index, version)

        try:
            for slot in range(args.workers):
                submit(slot)
            while inflight:
                (ref,), _ = ray.wait(list(inflight), num_returns=1)
                slot, index, seen = inflight.pop(ref)
                try:
                    grads, stats = ray.get(ref)
                    result = RolloutResult(None if grads is None else [to_torch(g) for g in grads], stats)
                except ray.exceptions.RayActorError as e:
                    restarts[slot] += 1
                    if restarts[slot] > RESTARTS_PER_WORKER:
                        raise RuntimeError(f"Ray actor {slot} was lost {restarts[slot]} times; giving up") from e
                    log.warning("Ray actor %d lost during rollout %d (%s); starting a new one", slot, index,
                                type(e).__name__)
                    report.restarts += 1
                    actors[slot] = make_actor(args, make_worker)
                    rerun.appendleft(index)
                    submit(slot)
                    continue
                except ray.exceptions.RayTaskError as e:  # the rollout's own exception: re-raise it as itself
                    raise e.as_instanceof_cause() from None
                staleness = version - seen
                if result.gradients is not None and staleness > bound:
                    report.dropped += 1
                    rerun.appendleft(index)
                    submit(slot)
                    continue
                if result.gradients is not None:
                    t0 = time.perf_counter()
                    result.stats.updates = apply_updates(optimizer, result.gradients)
                    t1 = time.perf_counter()
                    version, weights = version + 1, ray.put(to_numpy(shared.state_dict()))
                    report.apply_seconds += t1 - t0
                    report.put_seconds += time.perf_counter() - t1
                    report.updates += result.stats.updates
                    report.max_staleness = max(report.max_staleness, staleness)
                result.stats.staleness = staleness
                yield result.stats
                if result.stats.nonfinite:
                    break
                submit(slot)
        finally:
            for actor in actors:
                ray.kill(actor)
    log.info("ray: %s", report)
    return report
