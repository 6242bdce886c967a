"""Recipe pins: every preset x method x variant, and a few flag sets, resolve to the settings recorded in
``tests/data/recipes_today.json``.

Written before the recipe refactor (issue 38) against the code of that time, so that moving the tables into one
resolver cannot change what a run trains. A pinned case is what ``train`` ran with: the resolved arguments, the
variant and the imitation mode, the settings part of its ``config.json``; a case that failed to resolve is pinned as
its exception's type. The per-preset budgets of the other commands (pretrain, detector, compare, demo) are pinned
too. A change meant to alter a recipe rewrites the pins on purpose, ``ACRG_WRITE_PINS=1 pytest
tests/test_recipe_pin.py``, and says so in its commit.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path

import pytest

from acrg_bullet.data.presets import PRESETS
from agents.config import TrainArgs
from agents.methods.registry import METHODS, variants

PINS = Path(__file__).parent / "data" / "recipes_today.json"
WRITE = os.environ.get("ACRG_WRITE_PINS") == "1"
TINY = dict(method="acrg", preset="tiny", data_dir="data", out="out", device="cpu", threads=1, workers=1, envs=2,
            episodes=4, max_steps=6, imitation_epochs=1, imitation_samples=16, imitation_batch=8, dagger_rounds=2,
            dagger_episodes=2, dagger_epochs=1, val_every=4, val_episodes=2, val_max_steps=6, val_envs=2,
            checkpoint_every=4, log_every=2)  # tests/runs.py's tiny_args of that time
DEMO = dict(preset="demo", time_limit=3.0, imitation_epochs=1, imitation_samples=512, dagger_rounds=3,
            dagger_episodes=48, dagger_epochs=3, dagger_val=0, critic_warmup=0, val_every=200, val_episodes=40,
            checkpoint_every=100)  # agents/demo.py's training runs of that time
FLAGS: dict[str, dict] = {
    "org-mini-dagger_rounds": dict(method="org", preset="mini", dagger_rounds=2),
    "acrg-mini-imitation-dagger": dict(method="acrg", preset="mini", imitation="dagger"),
    "acrg-mini-imitation-none": dict(method="acrg", preset="mini", imitation="none"),
    "acrg-mini-frozen-0": dict(method="acrg", preset="mini", dagger_frozen_encoder=0),
    "acrg-mini-dagger_val-0": dict(method="acrg", preset="mini", dagger_val=0, val_episodes=0),
    "acrg-no-pretrain-frozen": dict(method="acrg", variant="no-pretrain", preset="mini", dagger_frozen_encoder=1),
    "acrg-no-pretrain-graph": dict(method="acrg", variant="no-pretrain", preset="mini", imitation_graph_epochs=2),
    "acrg-no-pretrain-attention": dict(method="acrg", variant="no-pretrain", preset="mini", imitation="attention"),
    "vtnet-tiny-graph": dict(method="vtnet", preset="tiny", imitation_graph_epochs=1),
    "vtnet-mini-warm_start-0": dict(method="vtnet", preset="mini", warm_start=0),
    "vtnet-image-mini-imitation-none": dict(method="vtnet", variant="vtnet-image", preset="mini", imitation="none"),
    "acrg-tiny-warm_start-1": dict(method="acrg", preset="tiny", warm_start=1),
    "org-tiny-warm_start-1": dict(method="org", preset="tiny", warm_start=1),
    "org-mini-imitation-attention": dict(method="org", preset="mini", imitation="attention"),
    "bc-mini-episodes": dict(method="bc", preset="mini", episodes=500),
    "paper-acrg-workers": dict(method="acrg", preset="paper", workers=2, time_limit=30.0, seed=4),
    "acrg-identity": dict(method="acrg", variant="ohrg-only", preset="mini", features="detr", seed=3,
                          rooms=["Kitchen_01", "Bedroom_02"], continue_from="zoo:acrg-mini", lr=3e-4, bf16="on"),
    "tiny-pin-acrg": dict(TINY, imitation="attention+dagger", seed=5),
    "tiny-pin-org": dict(TINY, method="org", imitation="none", seed=5),
    "tiny-pin-bc": dict(TINY, method="bc", imitation="dagger", seed=5),
    **{f"demo-{m}": dict(DEMO, method=m) for m in METHODS},
    "demo-continue": dict(method="acrg", preset="demo", time_limit=3.0, continue_from="zoo:acrg-mini",
                          critic_warmup=0, val_every=200, val_episodes=40, checkpoint_every=100, threads=2),
    "unknown-preset": dict(method="acrg", preset="huge"),
    "unknown-method": dict(method="dqn", preset="mini"),
    "unknown-variant": dict(method="org", variant="ohrg-only", preset="mini"),
    "unknown-imitation": dict(method="acrg", preset="mini", imitation="bogus"),
    "unknown-backend": dict(method="acrg", preset="tiny", backend="spark"),
}


def resolve(kw: dict) -> dict:
    """What ``train`` runs with for these arguments: the resolved arguments, variant and imitation mode (since the
    recipe refactor the flat form of :class:`agents.recipe.Recipe`, where they are one)."""
    from agents.recipe import resolve_recipe

    recipe = resolve_recipe(TrainArgs(**kw))
    assert recipe.flat() == asdict(recipe.train_args())
    return recipe.flat()


def budgets() -> dict:
    """The per-preset budgets of the other commands."""
    from agents.config import EXTRA_VIEWS, PRETRAIN_BUDGET, DetectorArgs
    from agents.demo import DEMO_IMITATION
    from agents.evaluate.compare import DEFAULT_REPEATS

    return {"pretrain_steps": PRETRAIN_BUDGET, "extra_views": EXTRA_VIEWS, "repeats": DEFAULT_REPEATS,
            "detector": {p: asdict(DetectorArgs(preset=p).resolved()) for p in PRESETS},
            "demo_imitation": DEMO_IMITATION}


def cases() -> dict[str, dict]:
    every = {f"{p}/{m}/{v}": dict(method=m, variant=v, preset=p) for p in PRESETS for m in METHODS
             for v in variants(m)}
    defaults = {f"{p}/{m}/default": dict(method=m, preset=p) for p in PRESETS for m in METHODS}
    return {**every, **defaults, **{f"flags/{k}": v for k, v in FLAGS.items()}}


def outcome(kw: dict) -> dict:
    try:
        return resolve(kw)
    except ValueError as e:
        return {"error": type(e).__name__}


def _json(value):
    return json.loads(json.dumps(value))


def same(want, got) -> bool:
    """Equal, and of one JSON type, but where a 0/1 int became a real bool."""
    if isinstance(want, dict) and isinstance(got, dict):
        return want.keys() == got.keys() and all(same(want[k], got[k]) for k in want)
    if isinstance(want, list) and isinstance(got, list):
        return len(want) == len(got) and all(same(a, b) for a, b in zip(want, got))
    kinds = {type(want), type(got)}
    return want == got and (len(kinds) == 1 or kinds == {int, bool})


def test_write_pins():
    if not WRITE:
        pytest.skip("ACRG_WRITE_PINS=1 writes the pins")
    pins = {"cases": {k: outcome(kw) for k, kw in cases().items()}, "budgets": budgets()}
    PINS.parent.mkdir(exist_ok=True)
    PINS.write_text(json.dumps(_json(pins), indent=1, sort_keys=True) + "\n")


@pytest.mark.skipif(WRITE, reason="writing the pins")
def test_every_case_resolves_as_pinned():
    want = json.loads(PINS.read_text())["cases"]
    got = {k: _json(outcome(kw)) for k, kw in cases().items()}
    assert got.keys() == want.keys()
    bad = [k for k in want if not same(want[k], got[k])]
    diffs = {k: {f: (want[k].get(f), got[k].get(f)) for f in want[k].keys() | got[k].keys()
                 if not same(want[k].get(f), got[k].get(f))} for k in bad[:3]}
    assert not bad, f"{len(bad)} of {len(want)} cases resolve otherwise, first {diffs}"


@pytest.mark.skipif(WRITE, reason="writing the pins")
def test_the_other_budgets_are_as_pinned():
    want = json.loads(PINS.read_text())["budgets"]
    got = _json(budgets())
    assert same(want, got), {k: (want[k], got.get(k)) for k in want if not same(want[k], got.get(k))}
