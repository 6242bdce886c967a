"""Where per-room jobs run: this machine's processes (``local``) or a Ray cluster (``ray``).

``build-scenes``, ``features`` and ``train`` take ``--backend local|ray`` and ``--ray-address``.
The local backend is a spawn process pool (or this process with one worker); the Ray backend runs
one Ray task per room, retried on a lost worker (``max_retries``; an exception raised by the job
itself is not retried, it propagates with its message). A task writes its outputs where the driver
reads them, so on a cluster the data directory must be shared (NFS or the like; see docs/setup.md).
The jobs are the same functions on both backends and write atomically (temp file, then rename),
so a Ray build gives the same files as a local one and resumes the same way.

Ray is an optional extra (``pip install 'acrg-bench[ray]'``): :func:`import_ray` says so when it is missing.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

log = logging.getLogger(__name__)
BACKENDS = ("local", "ray")
RAY_INSTALL = "pip install 'acrg-bench[ray]'  (or: pip install ray)"
BACKEND_HELP = "where the per-room jobs run: local (this machine's processes) or ray (Ray tasks; a local instance " \
               "unless --ray-address)"
RAY_ADDRESS_HELP = "a running Ray cluster to join (host:port, or auto); default: start a local Ray instance"
TASK_RETRIES = 3  # reruns of a room whose Ray worker died (node lost, OOM kill)


@dataclass(frozen=True)
class Backend:
    """A backend choice: ``name`` (local or ray), ``workers`` (local processes, or the local Ray
    instance's CPUs), ``address`` (a running Ray cluster; None starts a local instance)."""

    name: str = "local"
    workers: int = 1
    address: str | None = None

    def __post_init__(self):
        if self.name not in BACKENDS:
            raise ValueError(f"backend {self.name!r}; expected one of {', '.join(BACKENDS)}")
        if self.workers < 1:
            raise ValueError(f"workers {self.workers}; expected at least 1")
        if self.address and self.name != "ray":
            raise ValueError(f"--ray-address {self.address!r} needs --backend ray")


class MissingExtra(ImportError):
    """An optional dependency is not installed; the message says how to install it."""


def import_ray():
    """The ``ray`` module, or :class:`MissingExtra` saying how to install it."""
    try:
        import ray
    except ImportError as e:
        raise MissingExtra(f"--backend ray needs Ray, which is not installed: {RAY_INSTALL}") from e
    return ray


@contextmanager
def ray_session(address: str | None, cpus: int):
    """Ray, connected: to ``address`` (a running cluster, or ``auto``), else a local instance of ``cpus`` CPUs.

    A session this call started is shut down on exit; one that was already up is left as it was.
    """
    ray = import_ray()
    started = not ray.is_initialized()
    if started:
        kw: dict[str, Any] = {"include_dashboard": False, "configure_logging": False}
        if address:
            ray.init(address=address, **kw)
        else:
            ray.init(num_cpus=cpus, **kw)
        log.info("ray: %s, %s CPUs", address or "local instance", ray.cluster_resources().get("CPU"))
    try:
        yield ray
    finally:
        if started:
            ray.shutdown()


def map_rooms(fn: Callable[[Any], Any], jobs: Iterable[Any], backend: Backend, cpus_per_job: float = 1.0
              ) -> Iterator[Any]:
    """``fn(job)`` for every job, results in completion order, on ``backend``.

    ``fn`` must be a module-level function (pickled by reference) and ``jobs`` picklable. On Ray
    each job is a task of ``cpus_per_job`` CPUs, rerun up to :data:`TASK_RETRIES` times if its
    worker dies; the local backend runs ``backend.workers`` spawn processes (one: this process).
    """
    jobs = list(jobs)
    if backend.name == "ray":
        yield from _map_ray(fn, jobs, backend, cpus_per_job)
    elif backend.workers > 1 and len(jobs) > 1:
        with mp.get_context("spawn").Pool(min(backend.workers, len(jobs))) as pool:  # fork after OpenMP can hang
            yield from pool.imap_unordered(fn, jobs)
    else:
        for job in jobs:
            yield fn(job)


def _map_ray(fn: Callable[[Any], Any], jobs: list[Any], backend: Backend, cpus_per_job: float) -> Iterator[Any]:
    with ray_session(backend.address, backend.workers) as ray:
        task = ray.remote(num_cpus=cpus_per_job, max_retries=TASK_RETRIES)(fn)
        pending = [task.remote(job) for job in jobs]
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                try:
                    yield ray.get(done[0])
                except ray.exceptions.RayTaskError as e:  # the job's own exception: re-raise it as itself
                    raise e.as_instanceof_cause() from None
        finally:
            for ref in pending:  # an error or a closed generator: stop what is still queued
                ray.cancel(ref, force=True)
