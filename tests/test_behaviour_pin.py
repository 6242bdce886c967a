"""Behaviour pins: tiny trainings with fixed seeds give the weights recorded in ``tests/data/behaviour_pin.json``.

Written before the agents' house refactor (issue 38), so that moving code cannot change what it trains. A change
that is meant to alter training (a new recipe, a new update rule) rewrites the pins on purpose:
``ACRG_WRITE_PINS=1 pytest tests/test_behaviour_pin.py`` and says so in its commit.

A pin is a fingerprint per tensor (float64 sum and sum of squares), compared with a relative tolerance of 1e-4:
the kernels of another CPU kind round differently in the last bits, while a changed random draw, data order or
update moves the sums by far more.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest
import torch

from agents.train.run import train
from tests.runs import tiny_args

PINS = Path(__file__).parent / "data" / "behaviour_pin.json"
WRITE = os.environ.get("ACRG_WRITE_PINS") == "1"
RTOL = 1e-4


def fingerprint(state: dict[str, torch.Tensor]) -> dict[str, list[float]]:
    out = {}
    for name, t in sorted(state.items()):
        if not torch.is_tensor(t) or not t.is_floating_point():
            continue
        x = t.detach().double()
        out[name] = [float(x.sum()), float((x * x).sum())]
    return out


def check(key: str, weights: dict, counters: dict | None = None) -> None:
    pins = json.loads(PINS.read_text()) if PINS.exists() else {}
    got = {"weights": weights, "counters": counters or {}}
    if WRITE:
        pins[key] = got
        PINS.parent.mkdir(exist_ok=True)
        PINS.write_text(json.dumps(pins, indent=1, sort_keys=True) + "\n")
        return
    assert key in pins, f"no pin {key!r} in {PINS}: write it with ACRG_WRITE_PINS=1"
    want = pins[key]
    assert want["counters"] == got["counters"], f"{key}: counters {got['counters']} != pinned {want['counters']}"
    assert want["weights"].keys() == weights.keys(), f"{key}: the set of tensors changed"
    bad = [n for n, pair in want["weights"].items()
           if not all(math.isclose(a, b, rel_tol=RTOL, abs_tol=1e-6) for a, b in zip(pair, weights[n]))]
    assert not bad, f"{key}: {len(bad)} of {len(weights)} tensors moved, first {bad[:3]}"


# the pins of 2026-12-24 took one A3C step per rollout (``rollout``); one step per episode was pinned after
@pytest.mark.parametrize("update", ["rollout", "episode"])
@pytest.mark.parametrize("method,imitation", [("acrg", "attention+dagger"), ("org", "none"), ("bc", "dagger")])
def test_a_tiny_navigation_training_gives_the_pinned_weights(tiny_store, tmp_path, method, imitation, update):
    out = tmp_path / method
    result = train(tiny_args(tiny_store, out, method=method, imitation=imitation, episodes=4, seed=5,
                             a3c_update=update), progress=False)
    state = torch.load(out / "last.pt", weights_only=False)["state"]
    counters = {k: result[k] for k in ("episodes", "frames", "updates")}
    check(f"train-{method}" + ("-per-episode" if update == "episode" else ""), fingerprint(state), counters)


def test_the_shared_sarpn_run_gives_the_pinned_weights(perception_run):
    _, run, _ = perception_run
    state = torch.load(run / "last.pt", weights_only=False)
    state = state.get("model", state.get("state", state))
    check("pretrain-sarpn", fingerprint(state))


def test_a_tiny_detector_training_gives_the_pinned_weights(tiny_store, tmp_path):
    from agents.perception.detr.training import train_detector
    from tests.test_detr import _detector_args

    train_detector(_detector_args(tiny_store, tmp_path / "detr", dn_groups=3), progress=False)
    state = torch.load(tmp_path / "detr" / "last.pt", weights_only=False)["state"]
    check("pretrain-detr", fingerprint(state))
