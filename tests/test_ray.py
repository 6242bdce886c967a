"""``--backend ray``: the same outputs as the local backend, a lost worker survived, a clear error without Ray.

The Ray tests start a local Ray instance (a few seconds each) and are ``slow``-marked; they are
skipped where Ray is not installed (``pip install 'acrg-bench[ray]'``). The others run by default.
"""

from __future__ import annotations

import builtins
import importlib.util
import os
import signal
import sys
from dataclasses import replace
from pathlib import Path

import h5py
import numpy as np
import pytest
import torch

from acrg_bullet.data.parallel import Backend, MissingExtra, import_ray, map_rooms
from agents.config import TrainArgs
from agents.recipe import resolve_recipe

needs_ray = pytest.mark.skipif(importlib.util.find_spec("ray") is None,
                               reason="Ray is not installed (pip install 'acrg-bench[ray]')")


@pytest.fixture()
def no_ray(monkeypatch):
    """Ray made unimportable, as on an install without the extra."""
    real = builtins.__import__

    def fake(name, *a, **kw):
        if name == "ray" or name.startswith("ray."):
            raise ImportError("No module named 'ray'")
        return real(name, *a, **kw)

    monkeypatch.delitem(sys.modules, "ray", raising=False)
    monkeypatch.setattr(builtins, "__import__", fake)


# --- without Ray ----------------------------------------------------------------------------------------
def test_a_backend_is_checked_by_name_and_address():
    with pytest.raises(ValueError, match="expected one of local, ray"):
        Backend("dask")
    with pytest.raises(ValueError, match="needs --backend ray"):
        Backend("local", 1, "auto")
    with pytest.raises(ValueError, match="expected one of local, ray"):
        resolve_recipe(TrainArgs(preset="tiny", backend="spark"))


def test_without_ray_the_error_says_how_to_install_it(no_ray, tmp_path, capsys):
    from acrg_bullet.cli import main

    with pytest.raises(MissingExtra, match=r"pip install 'acrg-bench\[ray\]'"):
        import_ray()
    assert main(["build-scenes", "--preset", "tiny", "--backend", "ray", "--data-dir", str(tmp_path)]) == 2
    assert "acrg-bench[ray]" in capsys.readouterr().err
    from agents.train.run import train

    with pytest.raises(MissingExtra):  # at once, not after imitation
        train(TrainArgs(method="bc", preset="tiny", data_dir=str(tmp_path), backend="ray"), progress=False)


def _square(x: int) -> int:
    return x * x


def test_the_local_backend_maps_in_processes_and_in_turn():
    assert list(map_rooms(_square, [1, 2, 3], Backend("local", 1))) == [1, 4, 9]
    assert sorted(map_rooms(_square, [1, 2, 3], Backend("local", 2))) == [1, 4, 9]


# --- with Ray -------------------------------------------------------------------------------------------
def _die_once(job: tuple[str, int]) -> int:
    """Kill this worker process the first time (a lost node), then answer."""
    marker, x = job
    if not os.path.exists(marker):
        Path(marker).write_text("died")
        os.kill(os.getpid(), signal.SIGKILL)
    return x + 1


def _fail(x: int) -> int:
    raise ValueError(f"room {x} is broken")


@pytest.mark.slow
@needs_ray
def test_ray_retries_a_lost_worker_and_passes_a_jobs_own_error(tmp_path):
    ray = import_ray()
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the test module is not on the workers' path
    backend = Backend("ray", 2)
    assert list(map_rooms(_die_once, [(str(tmp_path / "m"), 1)], backend)) == [2]
    with pytest.raises(ValueError, match="room 7 is broken"):
        list(map_rooms(_fail, [7], backend))


def _h5_items(path: Path) -> dict:
    """Every dataset's bytes and every attribute of an HDF5 file, by name."""
    out = {}
    with h5py.File(path, "r") as f:
        out["/"] = {k: np.asarray(v).tolist() for k, v in f.attrs.items()}

        def visit(name, obj):
            out[name + "@"] = {k: np.asarray(v).tolist() for k, v in obj.attrs.items()}
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()].tobytes()
        f.visititems(visit)
    return out


@pytest.mark.slow
@needs_ray
def test_a_ray_build_and_ray_features_equal_the_local_ones(tiny_data, tmp_path):
    from acrg_bullet.data.cache import cache_path
    from acrg_bullet.data.dataset import build_dataset
    from acrg_bullet.data.features import features_root
    from acrg_bullet.data.presets import get_preset
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract
    from agents.perception.perception_checkpoint import save_checkpoint
    from agents.perception.perception_net import PerceptionNet

    tiny = get_preset("tiny")
    rooms = list(tiny.rooms)
    results, episodes = build_dataset(tiny, override=tmp_path, renderer="tiny", progress=False,
                                      backend=Backend("ray", 2))
    assert sorted(r["room"] for r in results) == sorted(rooms) and episodes == {"val": 6, "test": 6}
    for room in rooms:
        assert _h5_items(cache_path(tmp_path / "tiny", room)) == _h5_items(cache_path(tiny_data / "tiny", room)), room

    torch.manual_seed(0)
    net = PerceptionNet("sarpn", "resnet18")
    ck = tmp_path / "sarpn.pt"
    save_checkpoint(ck, {"arch": net.arch, "preset": "tiny", "state": net.state_dict()})
    room = rooms[0]
    base = dict(preset="tiny", data_dir=str(tmp_path), checkpoint=str(ck), rooms=[room], batch_size=32, threads=1)
    here = extract(FeaturesArgs(**base, store="here"), progress=False)
    there = extract(FeaturesArgs(**base, store="there", backend="ray", workers=2), progress=False)
    assert here["computed"] == there["computed"] > 0 and here["weights"] == there["weights"]
    root = tmp_path / "tiny"
    a, b = features_root(root, "here") / room, features_root(root, "there") / room
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def _tiny_train(data, out, **kw) -> TrainArgs:
    base = dict(method="bc", preset="tiny", data_dir=str(data), out=str(out), device="cpu", threads=1, workers=1,
                envs=2, episodes=8, max_steps=6, imitation="none", val_every=8, val_episodes=2, val_max_steps=6,
                val_envs=2, checkpoint_every=4, log_every=2)
    return TrainArgs(**{**base, **kw})


def _actor_pids() -> list[int]:
    """The processes of this machine's Ray rollout actors (their title names the actor class)."""
    pids = []
    for p in Path("/proc").iterdir():
        try:
            if p.name.isdigit() and b"RolloutActor" in (p / "cmdline").read_bytes():
                pids.append(int(p.name))
        except OSError:
            continue
    return pids


@pytest.mark.slow
@needs_ray
def test_ray_a3c_with_one_actor_is_the_local_run(tiny_store, tmp_path):
    from agents.train.navigation_checkpoint import load_checkpoint
    from agents.train.run import train

    local = train(_tiny_train(tiny_store, tmp_path / "local"), progress=False)
    ray = train(_tiny_train(tiny_store, tmp_path / "ray", backend="ray"), progress=False)
    assert ray["episodes"] == local["episodes"] == 8 and ray["updates"] == local["updates"]
    a = load_checkpoint(tmp_path / "local" / "last.pt", {"method": "bc", "variant": "bc"}, "tiny")["state"]
    b = load_checkpoint(tmp_path / "ray" / "last.pt", {"method": "bc", "variant": "bc"}, "tiny")["state"]
    assert all(torch.equal(a[k], b[k]) for k in a)
    log = (tmp_path / "ray" / "log.csv").read_text()
    assert ",staleness," in log  # measured and logged (0 with one actor)


def _kill_after_first(rollouts, killed: list[int]):
    """The rollouts' stats, one actor killed mid-rollout after the first update; returns the driver's report."""
    while True:
        try:
            stats = next(rollouts)
        except StopIteration as done:
            return done.value
        yield stats
        if not killed:
            pid = _actor_pids()[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)


@pytest.mark.slow
@needs_ray
def test_ray_a3c_survives_a_killed_actor_and_resumes(tiny_store, tmp_path, monkeypatch):
    from agents.train import ray_a3c
    from agents.train.navigation_checkpoint import load_checkpoint
    from agents.train.run import train

    killed: list[int] = []
    real = ray_a3c.run_a3c_ray

    def chaos(args, shared, optimizer, first, rollouts, **kw):
        report = yield from _kill_after_first(real(args, shared, optimizer, first, rollouts, **kw), killed)
        assert report.restarts == 1
        return report

    monkeypatch.setattr(ray_a3c, "run_a3c_ray", chaos)
    args = _tiny_train(tiny_store, tmp_path / "run", backend="ray", workers=2, episodes=12)
    result = train(args, progress=False)
    assert killed and result["episodes"] == 12 and result["rollouts"] == 6
    monkeypatch.setattr(ray_a3c, "run_a3c_ray", real)

    # a run stopped after 2 rollouts resumes from its checkpoint and finishes its episodes
    args = _tiny_train(tiny_store, tmp_path / "resume", backend="ray", workers=2, episodes=12)
    assert train(args, progress=False, stop_after=2) is None  # stopped as a kill would, after a checkpoint
    saved = load_checkpoint(tmp_path / "resume" / "last.pt", {"method": "bc", "variant": "bc"}, "tiny")["counters"]
    assert saved["updates"] == 2 and saved["episodes"] == 4
    done = train(replace(args, resume=True), progress=False)
    # the resume runs the rollouts from the saved next number on; one still in flight at the stop is not rerun
    assert done["rollouts"] == 6 and done["episodes"] == 4 + 2 * (6 - saved["rollouts"])
