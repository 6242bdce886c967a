"""Zoo agents on tiny: add records the backbone a store was built from, eval and ``compare --zoo`` read
``zoo:`` names and reproduce the manifest, ``train --continue`` carries the episodes, a missing backbone fails
verification."""

from __future__ import annotations

import json

import pytest
import torch

from acrg_bullet.data.verify import verify_zoo
from acrg_bullet.data.zoo import Zoo, ZooError
from agents.zoo import export_weights
from tests.runs import tiny_args


@pytest.fixture()
def zoo_bc(tiny_store, tmp_path, monkeypatch):
    """A bc agent trained on tiny's synthetic store and added to a fresh zoo, beside a backbone entry that stands
    for the store's ``synthetic`` weights."""
    from agents.train.run import train
    from agents.zoo import add

    monkeypatch.setenv("ACRG_WEIGHTS_DIR", str(tmp_path / "weights"))
    f = tmp_path / "backbone.safetensors"
    sha = export_weights({"w": torch.ones(4)}, f)
    Zoo().add({"name": "sarpn-tiny", "version": 1, "sha256": sha, "kind": "backbone", "method": "sarpn",
               "checkpoint_kind": "acrg-bench perception", "preset": "tiny", "arch": {}, "arch_version": 1,
               "weights_hash": "synthetic", "cumulative": {"steps": 0}, "metrics": {}, "depends": {"entries": {}}}, f)
    run = tmp_path / "bc-s0"
    train(tiny_args(tiny_store, run, method="bc"), progress=False)
    return tiny_store, run, add(run, "bc-tiny", data=str(tiny_store), allow_dirty=True)


def test_add_records_the_store_and_backbone(zoo_bc):
    _, run, entry = zoo_bc
    rec = entry.record
    assert rec["kind"] == "agent" and rec["method"] == "bc" and rec["depends"]["entries"]["backbone"] == "sarpn-tiny.1"
    store = rec["depends"]["store"]
    assert store["name"] == "oracle" and store["precision"] == "fp32" and len(store["room_stamps"]) == 4
    ck = torch.load(run / "best.pt", weights_only=False)
    assert rec["cumulative"] == {"a3c_episodes": ck["counters"]["episodes"]}
    assert set(rec["metrics"]["test"]) >= {"SR", "SPL", "episodes", "successes"}


def test_compare_zoo_reproduces_the_manifest(zoo_bc, tmp_path):
    from agents.config import CompareArgs, EvalArgs
    from agents.evaluate.run import eval_agent
    from agents.zoo import compare_zoo

    data, _, entry = zoo_bc
    r = compare_zoo(CompareArgs(methods=["random", "bc"], preset="tiny", data_dir=str(data), out=str(tmp_path / "c"),
                                allow_dirty=True))
    bc = r["rows"]["bc"]
    assert bc["entry"] == "bc-tiny.1" and bc["outcomes_differ"] == 0 and bc["difference"] == 0
    assert "ZOO AGENTS, ONE SEED EACH" in (tmp_path / "c" / "zoo.md").read_text()
    assert r["rows"]["random"]["entry"] is None
    one = eval_agent(EvalArgs(method="bc", checkpoint="zoo:bc-tiny", split="val", data_dir=str(data), allow_dirty=True))
    assert one["table"]["all"]["SR"] == entry.record["metrics"]["val"]["SR"]
    assert "zoo" in one["out"] and one["key"]["checkpoint"] == entry.record["sha256"][:16]


def test_measure_reproduces_an_agent_entry_and_refuses_another_store(zoo_bc, tmp_path):
    from agents.zoo import measure

    data, _, entry = zoo_bc
    r = measure("bc-tiny", data=str(data), allow_dirty=True, out=tmp_path / "m")
    assert r["within_tolerance"] and r["rows"]["test"]["outcomes_differ"] == 0 and r["rows"]["val"]["SR"]["now"] == \
        entry.record["metrics"]["val"]["SR"]
    zoo = Zoo()  # the store recorded as built from other stamps: measured on it would be another agent's number
    zoo.manifest["entries"]["bc-tiny.1"]["depends"]["store"]["room_stamps"] = {}
    zoo.write()
    with pytest.raises(ZooError, match="were not built as bc-tiny.1's store"):
        measure("bc-tiny", data=str(data), allow_dirty=True, out=tmp_path / "m")


def test_a_continued_agent_skips_imitation_and_carries_the_episodes(zoo_bc, tmp_path):
    from agents.train.run import train

    data, _, entry = zoo_bc
    out = tmp_path / "continued"
    train(tiny_args(data, out, method="bc", continue_from="zoo:bc-tiny"), progress=False)
    config = json.loads((out / "config.json").read_text())
    assert config["continued_from"]["entry"] == "bc-tiny.1" and config["imitation"] == "none (continued)"
    assert config["continued_from"]["cumulative"] == entry.record["cumulative"]
    with pytest.raises(ValueError, match="not acrg"):
        train(tiny_args(data, tmp_path / "wrong", method="acrg", continue_from="zoo:bc-tiny"), progress=False)


def test_an_agent_whose_backbone_left_the_zoo_fails_verification(zoo_bc):
    zoo = Zoo()
    del zoo.manifest["entries"]["sarpn-tiny.1"], zoo.manifest["current"]["sarpn-tiny"]
    zoo.write()
    bad = [f for f in verify_zoo() if not f.ok]
    assert len(bad) == 1 and "bc-tiny.1" in str(bad[0].path) and "sarpn-tiny.1" in bad[0].problem
