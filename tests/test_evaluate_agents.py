"""``acrg-bench eval``: a trained tiny agent on the fixed episodes; records, summary, bad input."""

from __future__ import annotations

import json

import pytest

from acrg_bullet.task.metrics import Summary
from agents.config import EvalArgs
from agents.evaluate.run import BUCKETS, eval_agent
from agents.train.run import train
from tests.test_train import tiny_args, tiny_store  # noqa: F401 (the fixture)


@pytest.fixture(scope="module")
def org_run(tiny_store, tmp_path_factory):  # noqa: F811
    out = tmp_path_factory.mktemp("runs") / "org"
    train(tiny_args(tiny_store, out, method="org", episodes=2), progress=False)
    return tiny_store, out


def test_eval_writes_records_and_the_summary(org_run):
    data, run = org_run
    result = eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="val", data_dir=str(data),
                                 episodes=3, envs=2))
    assert result["preset"] == "tiny" and result["episodes"] == 3 and result["features"] == "oracle"
    assert list(result["table"]) == ["all"] + [f"L>={b}" for b in BUCKETS[1:]]
    records = Summary.from_json((run / "eval-val" / "records.json").read_text())
    assert len(records.results) == 3
    assert all(len(r.trajectory) == r.length + 1 for r in records.results)
    saved = json.loads((run / "eval-val" / "summary.json").read_text())
    assert saved["table"] == result["table"] and saved["commit"]
    again = eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="val", data_dir=str(data),
                                episodes=3, envs=1, out=str(run / "again")))
    assert again["table"] == result["table"]  # argmax: the records do not depend on the envs


def test_random_and_bad_input(org_run):
    data, run = org_run
    r = eval_agent(EvalArgs(method="random", preset="tiny", split="test", data_dir=str(data), episodes=4,
                            out=str(run / "random")))
    assert r["episodes"] == 4 and r["variant"] == "random"
    with pytest.raises(ValueError, match="a checkpoint of method 'org', not 'acrg'; pass --method org"):
        eval_agent(EvalArgs(method="acrg", checkpoint=str(run / "best.pt"), data_dir=str(data)))
    with pytest.raises(ValueError, match="split 'train'; expected one of val, test"):
        eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="train", data_dir=str(data)))
    with pytest.raises(ValueError, match="pass --checkpoint"):
        eval_agent(EvalArgs(method="org", data_dir=str(data)))
