"""``acrg-bench demo``: every stage of the pipeline runs on the tiny preset and resumes."""

from __future__ import annotations

import json
import shutil

import pytest

import agents.demo as demo_mod
from agents.config import CompareArgs, DemoArgs
from agents.evaluate.compare import _run_folder


@pytest.mark.slow
def test_the_demo_runs_every_stage_and_reuses_them(tiny_data, tmp_path, monkeypatch):
    data = tmp_path / "data"
    shutil.copytree(tiny_data, data)
    monkeypatch.setattr(demo_mod, "DEMO_IMITATION", {**demo_mod.DEMO_IMITATION, "dagger_rounds": 1,
                                                     "dagger_episodes": 2, "dagger_epochs": 1, "episodes": 4,
                                                     "envs": 2, "max_steps": 6, "val_episodes": 2,
                                                     "val_max_steps": 6})
    args = DemoArgs(preset="tiny", data_dir=str(data), out=str(tmp_path / "demo"), methods=["random", "org"],
                    pretrain_steps=2, train_minutes=0.01, episodes=3, workers=1, threads=1, from_scratch=True)
    assert demo_mod.demo(args) == 0
    stages = json.loads((tmp_path / "demo" / "stages.json").read_text())["stages_s"]
    assert list(stages) == ["sim", "pretrain", "features", "train org", "compare"]
    result = json.loads((tmp_path / "demo" / "results" / "compare.json").read_text())
    assert result["episodes"] == 3 and set(result["results"]) == {"random", "org"}
    assert "DEMO BUDGET" in (tmp_path / "demo" / "results" / "compare.md").read_text()
    assert (data / "tiny" / "features" / "demo").is_dir()  # its own store: a full run's oracle store is untouched
    assert demo_mod.demo(args) == 0  # a second run reuses every stage


def test_the_demo_trains_where_compare_looks(tmp_path):
    """The demo's last stage reads its runs with ``--checkpoints``: one folder name for both (it once differed)."""
    args = CompareArgs(preset="demo", checkpoints=str(tmp_path), features=demo_mod.STORE)
    for method in ("bc", "org", "vtnet", "acrg"):
        assert demo_mod.method_folder(tmp_path, method) == _run_folder(args, method, None, 0)


def test_the_demo_budget_resolves_for_every_method():
    """The demo cuts the mini recipes (one attention epoch); ACRG's graph epochs (2 on mini) then cover that epoch."""
    from agents.config import TrainArgs
    from agents.recipe import resolve_recipe

    for method in ("bc", "org", "vtnet", "acrg"):
        r = resolve_recipe(TrainArgs(method=method, preset="demo", time_limit=3.0, **demo_mod.DEMO_IMITATION))
        assert r.imitation.epochs == 1 and r.imitation.graph_epochs == (2 if method == "acrg" else 0)


@pytest.mark.slow
def test_the_zoo_demo_evaluates_the_zoo_agents_and_continues_one(perception_run, tmp_path, monkeypatch):
    """The default demo: features from the zoo backbone, the zoo agents beside the manifest, one continued run."""
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract
    from agents.train.run import train
    from agents.zoo import add
    from tests.runs import tiny_args

    monkeypatch.setenv("ACRG_WEIGHTS_DIR", str(tmp_path / "weights"))
    data, sarpn, _ = perception_run
    trained = tmp_path / "trained"
    shutil.copytree(data, trained, ignore=shutil.ignore_patterns("features", "runs"))
    add(sarpn, "sarpn-tiny", data=str(trained), allow_dirty=True)
    extract(FeaturesArgs(preset="tiny", data_dir=str(trained), checkpoint="zoo:sarpn-tiny", store="zoo1", threads=1),
            progress=False)
    train(tiny_args(trained, tmp_path / "bc", method="bc", features="zoo1"), progress=False)
    add(tmp_path / "bc", "bc-tiny", data=str(trained), allow_dirty=True)
    fresh = tmp_path / "fresh"  # a newcomer's machine: caches only
    shutil.copytree(data, fresh, ignore=shutil.ignore_patterns("features", "runs", "perception"))
    args = DemoArgs(preset="tiny", data_dir=str(fresh), out=str(tmp_path / "demo"), methods=["random", "bc"],
                    train_minutes=0.05, workers=1, threads=1)
    monkeypatch.setattr(demo_mod, "ZOO_OWNER", "tiny")
    assert demo_mod.demo(args) == 0
    stages = json.loads((tmp_path / "demo" / "stages.json").read_text())["stages_s"]
    assert list(stages) == ["sim", "features", "zoo agents", "continue bc"]
    zoo = json.loads((tmp_path / "demo" / "results" / "zoo.json").read_text())
    assert zoo["rows"]["bc"]["outcomes_differ"] == 0  # the same store, rebuilt from the same zoo weights
    assert (tmp_path / "demo" / "results" / "continued_curve.png").is_file()


def test_the_demo_continues_an_agent_this_code_can_train():
    """The committed zoo's VTNet and ACRG are architecture version 1, which this code evaluates but does not train
    on: the demo continues the first trainable agent (bc) instead of failing at that stage."""
    from agents.demo import continued_method, zoo_agents

    agents = zoo_agents(["bc", "org", "vtnet", "acrg"])
    assert {agents[m].record["arch_version"] for m in ("vtnet", "acrg")} == {1}
    assert continued_method(agents) == "bc"


def test_the_demo_builds_each_store_its_zoo_agents_read(tmp_path):
    """While the zoo moves to a new backbone one agent at a time, its agents read two stores: the demo builds both,
    each from its own backbone, and refuses one store name claimed by two backbones."""
    from acrg_bullet.data.zoo import Entry, ZooError
    from agents.demo import agent_stores

    def agent(key: str, store: str, backbone: str) -> Entry:
        return Entry(key, {"depends": {"store": {"name": store}, "entries": {"backbone": backbone}}}, tmp_path)

    agents = {"bc": agent("bc-mini.1", "old", "sarpn-mini.1"), "acrg": agent("acrg-mini.2", "new", "sarpn-mini.4"),
              "org": agent("org-mini.1", "old", "sarpn-mini.1")}
    assert agent_stores(agents) == {"old": "zoo:sarpn-mini.1", "new": "zoo:sarpn-mini.4"}
    agents["vtnet"] = agent("vtnet-mini.2", "new", "sarpn-mini.3")
    with pytest.raises(ZooError, match="different backbones"):
        agent_stores(agents)
