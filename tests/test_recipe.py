"""The typed recipe (agents/recipe.py) and its data (agents/recipes.toml): one resolver, clear errors, old runs."""

from __future__ import annotations

import dataclasses
import json

import pytest
import torch

import agents.config as config_mod
from acrg_bullet.data.presets import PRESETS
from agents.config import TrainArgs, scale_fields
from agents.methods.registry import METHODS, variants
from agents.recipe import Recipe, resolve_recipe
from tests.runs import tiny_args

EVERY = [(p, m, v) for p in PRESETS for m in METHODS for v in variants(m)]


def test_every_train_argument_is_one_recipe_field():
    r = resolve_recipe(TrainArgs(preset="tiny"))
    assert set(r.flat()) == {f.name for f in dataclasses.fields(TrainArgs)}
    assert len(r.flat()) == len(dataclasses.fields(TrainArgs))  # no two recipe fields share one argument


@pytest.mark.parametrize("preset,method,variant", EVERY)
def test_a_recipe_is_typed_and_resolving_it_again_changes_nothing(preset, method, variant):
    try:
        r = resolve_recipe(TrainArgs(method=method, variant=variant, preset=preset))
    except ValueError:
        pytest.skip("does not resolve (pinned in test_recipe_pin)")
    assert all(isinstance(getattr(s, k), bool) for s, k in ((r.imitation, "warm_start"), (r.dagger, "frozen_encoder"),
                                                               (r.dagger, "validate"), (r.run, "resume")))
    assert r.imitation.mode in ("attention", "dagger", "attention+dagger", "none") and r.variant == variant
    assert resolve_recipe(r.train_args()) == r  # the flat arguments of a recipe are that recipe
    assert Recipe.from_dict(json.loads(r.to_json())) == r  # recipe.json reads back


@pytest.mark.parametrize("kw,match", [
    (dict(preset="huge"), "unknown preset 'huge'; expected one of tiny, mini, mini-wide, mini-full, demo, paper"),
    (dict(method="dqn"), "unknown method 'dqn'; expected one of random, bc, bc-rnn, org, vtnet, acrg"),
    (dict(method="org", variant="ohrg-only"), "unknown variant 'ohrg-only' of method 'org'; expected one of org, "
                                              "dropout"),
    (dict(imitation="bogus"), "imitation 'bogus'; expected one of auto, attention, dagger"),
    (dict(dagger_val=2), "dagger_val=2; expected true or false"),
])
def test_an_unknown_name_or_value_names_the_valid_ones(kw, match):
    with pytest.raises(ValueError, match=match):
        resolve_recipe(TrainArgs(**kw))


def _with_data(monkeypatch, edit) -> None:
    """The resolver reading an edited copy of agents/recipes.toml."""
    data = json.loads(json.dumps(config_mod.tables()))
    edit(data)
    monkeypatch.setattr("agents.recipe.tables", lambda: data)


def test_the_data_is_checked_key_by_key(monkeypatch):
    _with_data(monkeypatch, lambda d: d["preset"]["tiny"]["train"].update(lr=3e-4))
    with pytest.raises(ValueError, match=r"\[preset.tiny.train\] sets 'lr', which is no scale field"):
        resolve_recipe(TrainArgs(preset="tiny"))
    _with_data(monkeypatch, lambda d: d["preset"]["tiny"]["train"].update(dagger_rounds=2.5))
    with pytest.raises(ValueError, match=r"\[preset.tiny.train\] dagger_rounds = 2.5; expected a int"):
        resolve_recipe(TrainArgs(preset="tiny"))
    _with_data(monkeypatch, lambda d: d["preset"]["tiny"]["train"].update(dagger_val=1))
    with pytest.raises(ValueError, match="dagger_val = 1; expected a bool"):
        resolve_recipe(TrainArgs(preset="tiny"))
    _with_data(monkeypatch, lambda d: d["preset"]["tiny"]["train"].pop("envs"))
    with pytest.raises(ValueError, match=r"\[preset.tiny.train\] sets no value for envs"):
        resolve_recipe(TrainArgs(preset="tiny"))


def test_extends_merges_in_order_and_refuses_a_loop():
    doc = {"a": {"x": 1, "sub": {"p": 1, "q": 1}}, "b": {"x": 2, "y": 2},
           "c": {"extends": ["a", "b"], "sub": {"q": 3}}, "loop": {"extends": "loop"}}
    assert config_mod._extended(doc["c"], doc, ()) == {"x": 2, "y": 2, "sub": {"p": 1, "q": 3}}
    with pytest.raises(ValueError, match="`extends` loops: loop -> loop"):
        config_mod._extended(doc, doc, ())
    with pytest.raises(ValueError, match="`extends` names 'nope', which is no table"):
        config_mod._extended({"extends": "nope"}, doc, ())


def test_every_method_table_names_a_method_and_only_scale_fields():
    tables = config_mod.tables()
    for name, preset in tables["preset"].items():
        methods = {k: v for k, v in preset["train"].items() if isinstance(v, dict)}
        assert set(methods) <= set(METHODS), name
        assert all(set(t) <= scale_fields() for t in methods.values()), name
    assert set(tables["train"]) <= set(METHODS)
    assert set(tables["demo"]["train"]) <= scale_fields() and set(tables["demo"]["continue"]) <= scale_fields()


def test_the_demo_continues_with_the_flags_it_passed_before_the_data():
    from agents.demo import DEMO_CONTINUE

    assert DEMO_CONTINUE == {"critic_warmup": 0, "val_every": 200, "val_episodes": 40, "checkpoint_every": 100}


def test_a_switch_takes_1_0_true_false_on_the_command_line():
    import argparse

    from agents.config import add_arguments, from_namespace

    p = add_arguments(argparse.ArgumentParser(), TrainArgs)
    assert from_namespace(TrainArgs, p.parse_args([])).dagger_val is None  # unset: the preset's
    for text, value in (("1", True), ("0", False), ("true", True), ("off", False)):
        assert from_namespace(TrainArgs, p.parse_args(["--dagger-val", text])).dagger_val is value
    with pytest.raises(SystemExit):
        p.parse_args(["--warm-start", "2"])


def test_show_recipe_prints_it_and_trains_nothing(tmp_path, capsys):
    from acrg_bullet.cli import main

    out = tmp_path / "run"
    argv = ["train", "--method", "acrg", "--preset", "mini", "--dagger-rounds", "3", "--out", str(out)]
    assert main(argv + ["--show-recipe"]) == 0
    shown = Recipe.from_dict(json.loads(capsys.readouterr().out))
    assert shown == resolve_recipe(TrainArgs(method="acrg", preset="mini", dagger_rounds=3, out=str(out)))
    assert shown.dagger.rounds == 3 and shown.imitation.mode == "attention+dagger" and not out.exists()
    assert main(["train", "--method", "acrg", "--preset", "huge", "--show-recipe"]) == 2
    assert "unknown preset 'huge'" in capsys.readouterr().err


def _as_before(run, args: TrainArgs) -> None:
    """Make ``run`` look written by the code before the recipe: no recipe.json, switches as 0/1 in config.json and
    last.pt, the checkpoint's arguments unresolved (variant None, imitation auto)."""
    (run / "recipe.json").unlink()
    config = json.loads((run / "config.json").read_text())
    switches = ("warm_start", "dagger_val", "dagger_frozen_encoder")
    (run / "config.json").write_text(json.dumps({**config, **{k: int(config[k]) for k in switches}}, indent=1))
    ck = torch.load(run / "last.pt", weights_only=False)
    ck["args"] = {**ck["args"], **{k: int(ck["args"][k]) for k in switches}, "variant": args.variant,
                  "imitation": args.imitation}
    torch.save(ck, run / "last.pt")


def test_a_run_holds_its_recipe_and_a_run_of_the_code_before_resumes_and_compares(tiny_store, tmp_path):
    from agents.config import CompareArgs
    from agents.evaluate.compare import recipe_differences
    from agents.train.run import train

    full_args = tiny_args(tiny_store, tmp_path / "full", method="org", episodes=6)
    full = train(full_args, progress=False)
    recipe = Recipe.from_dict(json.loads((tmp_path / "full" / "recipe.json").read_text()))
    assert recipe == resolve_recipe(full_args)  # the run folder holds the recipe, beside the same settings flat
    config = json.loads((tmp_path / "full" / "config.json").read_text())
    assert {k: config[k] for k in recipe.flat()} == json.loads(json.dumps(recipe.flat()))
    args = tiny_args(tiny_store, tmp_path / "cut", method="org", episodes=6)
    assert train(args, progress=False, stop_after=2) is None
    _as_before(tmp_path / "cut", args)
    resumed = train(dataclasses.replace(args, resume=True), progress=False)
    assert {k: resumed[k] for k in ("episodes", "frames", "updates")} == \
        {k: full[k] for k in ("episodes", "frames", "updates")}
    a = torch.load(tmp_path / "full" / "last.pt", weights_only=False)["state"]
    b = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)["state"]
    assert all(torch.equal(a[k], b[k]) for k in a)
    old = tmp_path / "old-config.json"  # a config.json of before: 0/1 switches compare equal to the recipe's bools
    old.write_text(json.dumps({**config, "dagger_val": 0, "warm_start": 0, "dagger_frozen_encoder": 0}))
    compare = CompareArgs(preset="tiny", data_dir=str(tiny_store))
    differ = recipe_differences(compare, "org", None, 0, old)
    assert differ["episodes"] == [6, 8]  # tiny_args' flags, not tiny's recipe
    assert not {"dagger_val", "warm_start", "dagger_frozen_encoder"} & set(differ)
    assert config["arch_version"] == 2 and "arch_version" not in recipe_differences(compare, "org", None, 0,
                                                                                     tmp_path / "full" / "config.json")
    del config["arch_version"]  # a run of the code before the key: version 1, the critic with a ReLU
    old.write_text(json.dumps(config))
    assert recipe_differences(compare, "org", None, 0, old)["arch_version"] == [1, 2]


def test_an_unknown_a3c_update_names_the_valid_ones():
    from agents.recipe import resolve_recipe

    with pytest.raises(ValueError, match="a3c_update 'sync'; expected one of episode, rollout"):
        resolve_recipe(TrainArgs(method="org", preset="tiny", a3c_update="sync"))


def test_the_base_recipes_paper_and_dagger():
    """The preset names its base; --base picks another, an explicit --warm-start the one it implies."""
    from agents.recipe import resolve_recipe

    def resolved(**kw):
        r = resolve_recipe(TrainArgs(**kw))
        return r.base, r.imitation.mode, r.imitation.warm_start

    assert resolved(method="vtnet", preset="mini") == ("dagger", "attention+dagger", True)  # mini's default
    assert resolved(method="vtnet", preset="mini", base="paper") == ("paper", "attention", False)
    assert resolved(method="org", preset="mini", base="paper") == ("paper", "none", False)  # ORG: no imitation
    assert resolved(method="org", preset="mini") == ("dagger", "dagger", True)
    assert resolved(method="acrg", preset="paper") == ("paper", "attention", False)
    assert resolved(method="acrg", preset="tiny", base="dagger") == ("dagger", "attention+dagger", True)
    assert resolved(method="vtnet", preset="mini", warm_start=0) == ("paper", "attention", False)
    assert resolved(method="vtnet", preset="mini", warm_start=1, base="dagger")[0] == "dagger"
    with pytest.raises(ValueError, match="base 'nope'; expected one of paper, dagger"):
        resolved(method="acrg", preset="mini", base="nope")
    with pytest.raises(ValueError, match="is base 'dagger''s, not 'paper''s"):
        resolved(method="acrg", preset="mini", base="paper", warm_start=1)


def test_a_run_of_another_base_than_the_presets_gets_a_folder_of_its_own(tmp_path):
    from agents.train.run import train_folder

    def name(**kw) -> str:
        return train_folder(TrainArgs(method="acrg", data_dir=str(tmp_path), **kw)).name

    assert name(preset="mini") == name(preset="mini", base="dagger") == "acrg-s0"
    assert name(preset="mini", base="paper") == name(preset="mini", warm_start=0) == "acrg-paper-s0"
    assert name(preset="tiny", base="dagger", features="detr", seed=2) == "acrg-detr-dagger-s2"
