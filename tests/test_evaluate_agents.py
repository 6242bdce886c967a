"""``acrg-bench eval``: a trained tiny agent on the fixed episodes; records, summary, bad input."""

from __future__ import annotations

import json
import shutil

import pytest

from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.outcomes import OUTCOMES
from agents.config import EvalArgs
from agents.evaluate.run import BUCKETS, eval_agent
from agents.train.run import train
from tests.runs import tiny_args


@pytest.fixture(scope="module")
def org_run(tiny_store, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "org"
    train(tiny_args(tiny_store, out, method="org", episodes=2), progress=False)
    yield tiny_store, out
    shutil.rmtree(out.parent, ignore_errors=True)  # pytest keeps a fixture's folders to the session's end


def test_eval_writes_records_and_the_summary(org_run):
    data, run = org_run
    result = eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="val", data_dir=str(data),
                                 episodes=3, envs=2, allow_dirty=True))
    assert result["preset"] == "tiny" and result["episodes"] == 3 and result["features"] == "oracle"
    assert list(result["table"]) == ["all"] + [f"L>={b}" for b in BUCKETS[1:]]
    records = Summary.from_json((run / "eval-val" / "records.json").read_text())
    assert len(records.results) == 3
    assert all(len(r.trajectory) == r.length + 1 for r in records.results)
    saved = json.loads((run / "eval-val" / "summary.json").read_text())
    assert saved["table"] == result["table"] and saved["commit"]
    assert saved["outcomes"]["n"] == 3 and sum(saved["outcomes"][k] for k in OUTCOMES) == pytest.approx(1.0)
    again = eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="val", data_dir=str(data),
                                episodes=3, envs=1, out=str(run / "again"), allow_dirty=True))
    assert again["table"] == result["table"]  # argmax: the records do not depend on the envs


def test_random_and_bad_input(org_run):
    data, run = org_run
    r = eval_agent(EvalArgs(method="random", preset="tiny", split="test", data_dir=str(data), episodes=4,
                            out=str(run / "random"), allow_dirty=True))
    assert r["episodes"] == 4 and r["variant"] == "random"
    with pytest.raises(ValueError, match="a checkpoint of method 'org', not 'acrg'; pass --method org"):
        eval_agent(EvalArgs(method="acrg", checkpoint=str(run / "best.pt"), data_dir=str(data), allow_dirty=True))
    with pytest.raises(ValueError, match="split 'train'; expected one of val, test"):
        eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="train", data_dir=str(data),
                            allow_dirty=True))
    with pytest.raises(ValueError, match="pass --checkpoint"):
        eval_agent(EvalArgs(method="org", data_dir=str(data), allow_dirty=True))


def test_compare_reuses_runs_and_evaluations_and_repeats_exactly(org_run, tmp_path):
    from agents.config import CompareArgs
    from agents.evaluate.compare import compare

    data, run = org_run
    ckpts = tmp_path / "runs"
    ckpts.mkdir()
    (ckpts / "org-s0").symlink_to(run)
    args = CompareArgs(methods=["random", "org"], preset="tiny", data_dir=str(data), checkpoints=str(ckpts),
                       out=str(tmp_path / "res"), train=False, envs=2, allow_dirty=True)
    first = compare(args, progress=False)
    assert first["repeats"] == 1 and first["reduced_scale"] and set(first["results"]) == {"random", "org"}
    md = (tmp_path / "res" / "compare.md").read_text()
    assert "REDUCED SCALE" in md and "| ORG |" in md and "| Random |" in md
    assert "How the episodes end" in md and first["outcomes"]["org"]["n"] == first["results"]["org"]["all"]["n"]
    # the run was trained with the test's flags, not the tiny recipe: said per key, and in the caption
    assert first["recipes"]["org"][0]["episodes"] == [2, 8] and "val_envs" not in first["recipes"]["org"][0]
    assert "OTHER RECIPE than the preset's (compare.json: recipes): org s0 (" in md
    for png in ("buckets", "learning_curves", "trajectories", "outcomes"):
        assert (tmp_path / "res" / f"{png}.png").stat().st_size > 10_000
    stamp = (run / "eval-test" / "summary.json").stat().st_mtime_ns
    again = compare(args, progress=False)  # reused: nothing evaluated anew
    assert (run / "eval-test" / "summary.json").stat().st_mtime_ns == stamp
    import shutil

    shutil.rmtree(run / "eval-test")
    fresh = compare(args, progress=False)  # the same checkpoint and seed give the same numbers
    assert fresh["results"] == again["results"] == first["results"]
    shutil.rmtree(run / "eval-test")  # a plain `acrg-bench eval` of the run on test is reused as well
    eval_agent(EvalArgs(method="org", checkpoint=str(run / "best.pt"), split="test", data_dir=str(data), envs=2,
                        allow_dirty=True))
    stamp = (run / "eval-test" / "summary.json").stat().st_mtime_ns
    assert compare(args, progress=False)["results"] == first["results"]
    assert (run / "eval-test" / "summary.json").stat().st_mtime_ns == stamp
    partial = compare(CompareArgs(methods=["random", "org"], preset="tiny", data_dir=str(data), repeats=2,
                                  checkpoints=str(ckpts), out=str(tmp_path / "res3"), skip_missing=True, envs=2,
                                  allow_dirty=True),
                      progress=False)  # org has seed 0 only: its row is that one repeat, said so
    assert partial["skipped"] == {"org": [1]} and partial["results"]["org"] == first["results"]["org"]
    assert len(partial["results"]["random"]["all"]["SR"]["per_repeat"]) == 2
    md = (tmp_path / "res3" / "compare.md").read_text()
    assert "FEWER REPEATS for some methods (no finished run, left out): org seed(s) 1" in md
    assert "| ORG |" in md and md.split("| ORG |")[1].split("\n")[0].endswith("| 1 |")
    rows = compare(CompareArgs(methods=["org", "vtnet"], preset="tiny", data_dir=str(data), checkpoints=str(ckpts),
                               out=str(tmp_path / "res6"), skip_missing=True, envs=2, allow_dirty=True), progress=False)
    assert set(rows["results"]) == {"org"} and rows["missing"] == ["vtnet"]  # a row not trained yet: left out
    assert "MISSING ROWS (no finished run, left out): vtnet" in (tmp_path / "res6" / "compare.md").read_text()
    with pytest.raises(FileNotFoundError, match="vtnet: no finished run among seeds 0-1"):
        compare(CompareArgs(methods=["vtnet"], preset="tiny", data_dir=str(data), checkpoints=str(ckpts), repeats=2,
                            out=str(tmp_path / "res4"), skip_missing=True, allow_dirty=True), progress=False)
    # an interrupted run of another recipe is not resumed with the preset's
    cut = tmp_path / "cut"
    shutil.copytree(run, cut / "org-s0")
    (cut / "org-s0" / "result.json").unlink()
    with pytest.raises(ValueError, match="interrupted run with another recipe than the preset's .*episodes=2"):
        compare(CompareArgs(methods=["org"], preset="tiny", data_dir=str(data), checkpoints=str(cut),
                            out=str(tmp_path / "res5"), allow_dirty=True), progress=False)
    with pytest.raises(FileNotFoundError, match="no finished run of vtnet seed 0"):
        compare(CompareArgs(methods=["vtnet"], preset="tiny", data_dir=str(data), checkpoints=str(ckpts),
                            out=str(tmp_path / "res2"), train=False, allow_dirty=True), progress=False)


def test_compare_takes_a_repeat_from_the_archive_when_its_run_is_gone(org_run, tmp_path):
    from agents.config import CompareArgs
    from agents.evaluate.compare import compare

    data, run = org_run
    ckpts = tmp_path / "runs"
    ckpts.mkdir()
    (ckpts / "org-s0").symlink_to(run)
    archive = tmp_path / "archive"
    base = dict(methods=["org"], preset="tiny", data_dir=str(data), train=False, envs=2, archive=str(archive),
                allow_dirty=True)
    live = compare(CompareArgs(**base, checkpoints=str(ckpts), out=str(tmp_path / "a")), progress=False)
    kept = sorted(p.relative_to(archive).as_posix() for p in archive.rglob("*") if p.is_file())
    assert kept == ["org-s0/config.json", "org-s0/eval-test/records.json", "org-s0/eval-test/summary.json",
                    "org-s0/log.csv", "org-s0/result.json"]
    assert live["archived"] == {}
    # another machine: no run folders, only the archive; the same numbers, said to be archived
    gone = tmp_path / "empty"
    gone.mkdir()
    old = compare(CompareArgs(**base, checkpoints=str(gone), out=str(tmp_path / "b")), progress=False)
    assert old["results"] == live["results"] and old["archived"] == {"org": [0]}
    assert "from archived test records" in (tmp_path / "b" / "compare.md").read_text()
    with pytest.raises(ValueError, match="archived with another subset"):
        compare(CompareArgs(**base, checkpoints=str(gone), out=str(tmp_path / "c"), episodes=2), progress=False)
    # records of a store made from other perception weights are not mixed in
    summary = archive / "org-s0" / "eval-test" / "summary.json"
    stored = json.loads(summary.read_text())
    assert len(stored["key"]["store"]) == 16
    live_store = stored["key"]["store"]
    stored["key"]["store"] = "0" * 16
    summary.write_text(json.dumps(stored))
    with pytest.raises(ValueError, match="archived with another store"):
        compare(CompareArgs(**base, checkpoints=str(gone), out=str(tmp_path / "d")), progress=False)
    # nor repeats of another base recipe or architecture version (tiny's base: paper)
    assert {k: stored["key"][k] for k in ("base", "arch_version")} == {"base": "paper", "arch_version": 2}
    for key, other in (("base", "dagger"), ("arch_version", 0)):
        summary.write_text(json.dumps({**stored, "key": {**stored["key"], "store": live_store, key: other}}))
        with pytest.raises(ValueError, match=f"archived with another {key}"):
            compare(CompareArgs(**base, checkpoints=str(gone), out=str(tmp_path / "e")), progress=False)
    with pytest.raises(ValueError, match="base 'nope'; expected one of paper, dagger"):
        compare(CompareArgs(**base, checkpoints=str(gone), out=str(tmp_path / "f"), base="nope"), progress=False)


def test_compare_over_several_stores_writes_the_side_by_side_table(tmp_path, monkeypatch):
    """``--features a,b``: one compare per store into <out>/<store>/, then every method under every store."""
    import agents.evaluate.compare as cmp
    from agents.config import CompareArgs

    def row(sr):
        cell = {"mean": sr, "var": 0.0, "per_repeat": [sr], "ci95": [sr - 0.05, sr + 0.05]}
        return {"all": {"n": 40, "SR": cell, "SPL": {**cell, "mean": sr / 2, "ci95": [sr / 2 - 0.025, sr / 2 + 0.025]}}}

    calls = []

    def fake(args, progress=True):
        calls.append((args.features, args.out))
        results = {"random": row(0.05), "org": row(0.25 if args.features == "oracle" else 0.125)}
        if args.features == "oracle":
            results["acrg"] = row(0.5)
        return {"repeats": 1, "reduced_scale": True, "commit": "abc", "results": results, "out": args.out}

    monkeypatch.setattr(cmp, "compare", fake)
    out = tmp_path / "res"
    result = cmp.compare_stores(CompareArgs(methods=["random", "org", "acrg"], preset="tiny", out=str(out),
                                            features="oracle,detr", note="a note", allow_dirty=True), progress=False)
    assert calls == [("oracle", str(out / "oracle")), ("detr", str(out / "detr"))]
    assert result["stores"] == ["oracle", "detr"] and (out / "perception.json").exists()
    assert (out / "perception.png").stat().st_size > 10_000  # SR and SPL bars, acrg's absent under detr
    md = (out / "perception.md").read_text()
    assert "| Method | SR all, oracle | SPL all, oracle | SR all, detr | SPL all, detr |" in md
    assert "| ORG | 25.0 [20.0, 30.0] | 0.125 [0.100, 0.150] | 12.5 [7.5, 17.5] |" in md
    assert "| ACRG | 50.0 [45.0, 55.0] | 0.250 [0.225, 0.275] | - | - |" in md  # not run under detr
    assert "REDUCED SCALE" in md and "a note" in md
    calls.clear()
    cmp.compare_stores(CompareArgs(methods=["org"], preset="tiny", out=str(out), features="oracle",
                                   allow_dirty=True), progress=False)
    assert calls == [("oracle", str(out))]  # one store: compare itself, into --out
    with pytest.raises(ValueError, match="distinct store names"):
        cmp.compare_stores(CompareArgs(methods=["org"], preset="tiny", features="oracle,oracle",
                                       allow_dirty=True), progress=False)


def test_compare_over_both_bases_shows_a_row_per_method_and_base(tmp_path, monkeypatch):
    """``--base paper,dagger``: one compare per base into <out>/<base>/; the floors and Random, which both bases
    train alike, are trained and shown once, under the preset's base."""
    import agents.evaluate.compare as cmp
    from agents.config import CompareArgs
    from agents.evaluate.tables import BUCKET_KEYS

    def row(sr):
        cell = {"mean": sr, "var": 0.0, "per_repeat": [sr], "ci95": [sr - 0.05, sr + 0.05]}
        return {k: {"n": 40, "SR": cell, "SPL": {**cell, "mean": sr / 2, "ci95": None}} for k in BUCKET_KEYS}

    calls = []

    def fake(args, progress=True):
        calls.append((args.base, args.methods, args.out))
        sr = {"paper": 0.25, "dagger": 0.5}[args.base]
        return {"repeats": 1, "reduced_scale": True, "commit": "abc", "out": args.out,
                "results": {m: row(0.05 if m == "random" else sr) for m in args.methods}}

    monkeypatch.setattr(cmp, "compare", fake)
    out = tmp_path / "res"
    result = cmp.compare_bases(CompareArgs(methods=["random", "bc-rnn", "org"], preset="tiny", out=str(out),
                                           base="dagger,paper", allow_dirty=True), progress=False)
    # tiny's own base is paper: the floors go there; dagger trains only what it changes
    assert calls == [("dagger", ["org"], str(out / "dagger")),
                     ("paper", ["random", "bc-rnn", "org"], str(out / "paper"))]
    assert list(result["results"]) == ["random", "bc-rnn", "org[dagger]", "org[paper]"]
    md = (out / "bases.md").read_text()
    assert "| ORG, dagger recipe | 50.0 [45.0, 55.0] | 65.3 |" in md and "| ORG, paper recipe | 25.0" in md
    assert "| Random | 5.0" in md and "bc-rnn, " not in md.replace("bc-rnn (recurrent, ours)", "")
    assert "BEYOND THE PAPER" in md and (out / "bases_buckets.png").exists()
    with pytest.raises(ValueError, match="distinct names of paper, dagger"):
        cmp.compare_bases(CompareArgs(methods=["org"], preset="tiny", base="paper,paper", allow_dirty=True))
    with pytest.raises(ValueError, match="several bases take one store"):
        cmp.compare_bases(CompareArgs(methods=["org"], preset="tiny", base="paper,dagger", features="oracle,detr",
                                      allow_dirty=True))
