"""``compare``'s parts, each alone on hand-built inputs: the Repeat record, collecting, aggregating, the report,
the figures. The whole command on trained runs is in test_evaluate_agents.py."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import agents.evaluate.compare as cmp
from acrg_bullet.task.metrics import EpisodeResult, Summary
from acrg_bullet.task.outcomes import OUTCOMES
from agents.config import CompareArgs
from agents.evaluate.compare import Repeat, Rows
from agents.evaluate.tables import aggregate


def _summary(successes: list[int]) -> Summary:
    return Summary([EpisodeResult(f"e{i}", "Kitchen_22", "Mug", 6, 8, float(s)) for i, s in enumerate(successes)])


def _outcomes(summary: Summary) -> dict[str, float]:
    """Stand-in outcome fractions: successes, the rest at the step limit (no caches needed)."""
    sr = sum(r.success for r in summary.results) / len(summary.results)
    return {**{k: 0.0 for k in OUTCOMES}, "success": sr, "step_limit": 1 - sr, "n": len(summary.results)}


# --- the record -----------------------------------------------------------------------------------------
def test_a_repeat_names_its_row_and_checks_its_source(tmp_path):
    r = Repeat("acrg", "ohrg-only", 1, "run", tmp_path, _summary([1]))
    assert r.name == "acrg-ohrg-only" and Repeat("acrg", None, 0, "skipped", tmp_path).name == "acrg"
    assert r.recipe == {}
    with pytest.raises(ValueError, match="repeat source 'trained'; expected one of run, archive, skipped"):
        Repeat("org", None, 0, "trained", tmp_path, _summary([1]))
    with pytest.raises(ValueError, match="a run repeat needs test records"):
        Repeat("org", None, 0, "run", tmp_path)
    with pytest.raises(ValueError, match="a skipped repeat has test records"):
        Repeat("org", None, 0, "skipped", tmp_path, _summary([1]))


# --- collecting -----------------------------------------------------------------------------------------
@pytest.fixture()
def sourced(tmp_path, monkeypatch):
    """Fakes for what sourcing calls (training, evaluating, the archive, the recipe check): the calls they got."""
    calls: dict[str, list] = {"trained": [], "evaluated": [], "archived": []}
    archived = {1: tmp_path / "archive" / "org-s1"}  # org seed 1 is only in the archive

    def ensure_trained(args, method, variant, seed, progress):
        calls["trained"].append((method, seed))
        return None if method == "random" else cmp._run_folder(args, method, variant, seed) / "best.pt"

    def evaluate_repeat(args, method, variant, seed, best):
        calls["evaluated"].append((method, seed))
        return _summary([seed % 2])

    monkeypatch.setattr(cmp, "ensure_trained", ensure_trained)
    monkeypatch.setattr(cmp, "evaluate_repeat", evaluate_repeat)
    monkeypatch.setattr(cmp, "archived_repeat", lambda args, m, v, seed: (_summary([1]), archived[seed])
                        if m == "org" and seed in archived else None)
    monkeypatch.setattr(cmp, "archive_repeat", lambda archive, run, split: calls["archived"].append(run.name))
    monkeypatch.setattr(cmp, "recipe_differences", lambda args, m, v, seed, config: {"episodes": [2, 8]}
                        if seed == 0 else {})
    runs = tmp_path / "runs"
    (runs / "org-s0").mkdir(parents=True)  # a finished run here
    (runs / "org-s0" / "result.json").write_text("{}")
    (runs / "org-s0" / "best.pt").write_text("")
    args = CompareArgs(methods=["random", "org"], preset="tiny", checkpoints=str(runs),
                       archive=str(tmp_path / "archive"), skip_missing=True)
    return args, calls, runs, archived


def test_collecting_sources_each_repeat_from_its_run_the_archive_or_skips_it(sourced):
    args, calls, runs, archived = sourced
    got = cmp.collect_repeats(args, 3, progress=False)
    assert [(r.name, r.seed, r.source) for r in got] == [
        ("random", 0, "run"), ("random", 1, "run"), ("random", 2, "run"),
        ("org", 0, "run"), ("org", 1, "archive"), ("org", 2, "skipped")]
    assert [r.folder for r in got] == [None, None, None, runs / "org-s0", archived[1], runs / "org-s2"]
    assert got[2].summary.results == _summary([0]).results and got[5].summary is None
    assert got[3].recipe == {"episodes": [2, 8]} and got[4].recipe == {}
    # only what has a run here is trained and evaluated; each evaluated run is archived, random (no run) not
    assert calls["trained"] == calls["evaluated"] == [("random", 0), ("random", 1), ("random", 2), ("org", 0)]
    assert calls["archived"] == ["org-s0"]


def test_a_run_here_is_preferred_to_the_archive_and_nothing_is_skipped_without_the_flag(sourced):
    args, calls, runs, archived = sourced
    (runs / "org-s1").mkdir()  # finished here now: its own evaluation, not the archived records
    (runs / "org-s1" / "result.json").write_text("{}")
    (runs / "org-s1" / "best.pt").write_text("")
    assert cmp.source_repeat(args, "org", None, 1, progress=False).source == "run"
    args.skip_missing = False  # seed 2 has no run: trained (the fake "trains" it)
    assert cmp.source_repeat(args, "org", None, 2, progress=False).source == "run"
    assert calls["trained"] == [("org", 1), ("org", 2)]


def test_collecting_without_training_names_the_missing_run(tmp_path):
    args = CompareArgs(methods=["org"], preset="tiny", checkpoints=str(tmp_path), train=False)
    with pytest.raises(FileNotFoundError, match="org-s0: no finished run of org seed 0; drop --no-train"):
        cmp.collect_repeats(args, 1, progress=False)


# --- aggregating ----------------------------------------------------------------------------------------
def test_aggregating_groups_the_repeats_into_rows_and_says_what_is_left_out(tmp_path):
    a, b = _summary([1, 0, 1]), _summary([0, 0, 1])
    repeats = [Repeat("random", None, 0, "run", None, a),
               Repeat("org", None, 0, "archive", tmp_path / "arch" / "org-s0", a, {"episodes": [2, 8]}),
               Repeat("org", None, 1, "skipped", tmp_path / "org-s1"),
               Repeat("org", None, 2, "run", tmp_path / "org-s2", b),
               Repeat("vtnet", None, 0, "skipped", tmp_path / "vtnet-s0"),
               Repeat("vtnet", None, 1, "skipped", tmp_path / "vtnet-s1")]
    rows = cmp.aggregate_repeats(repeats, _outcomes, seed=3)
    assert list(rows.results) == ["random", "org"] and rows.missing == ["vtnet"]
    assert rows.results["org"] == aggregate([a, b], seed=3) and rows.results["random"] == aggregate([a], seed=3)
    assert rows.runs == {"random": [None], "org": [str(tmp_path / "arch" / "org-s0"), str(tmp_path / "org-s2")],
                         "vtnet": []}
    # a missing row's seeds are not listed as skipped: the row itself is named missing
    assert rows.archived == {"org": [0]} and rows.skipped == {"org": [1]}
    assert rows.recipes == {"org": {0: {"episodes": [2, 8]}}}
    assert rows.first["org"] is repeats[1] and rows.first["random"] is repeats[0]
    assert rows.outcomes["org"]["success"] == pytest.approx((2 / 3 + 1 / 3) / 2)
    assert rows.outcomes["org"]["repeats"] == 2


def test_aggregating_nothing_but_skipped_repeats_names_each_row(tmp_path):
    repeats = [Repeat(m, None, s, "skipped", tmp_path / f"{m}-s{s}") for m in ("org", "vtnet") for s in (0, 1)]
    with pytest.raises(FileNotFoundError, match=f"org: no finished run among seeds 0-1 in {tmp_path}; .*; "
                                                f"vtnet: no finished run among seeds 0-1 in {tmp_path}"):
        cmp.aggregate_repeats(repeats, _outcomes, seed=0)


# --- the report -----------------------------------------------------------------------------------------
def _rows(tmp_path: Path) -> Rows:
    repeats = [Repeat("random", None, 0, "run", None, _summary([0, 1])),
               Repeat("org", None, 0, "archive", tmp_path / "org-s0", _summary([1, 1]), {"lr": [1, 2]}),
               Repeat("org", None, 1, "skipped", tmp_path / "org-s1"),
               Repeat("vtnet", None, 0, "skipped", tmp_path / "vtnet-s0"),
               Repeat("vtnet", None, 1, "skipped", tmp_path / "vtnet-s1")]
    return cmp.aggregate_repeats(repeats, _outcomes, seed=0)


def test_the_caption_names_every_departure_from_a_plain_run(tmp_path):
    rows = _rows(tmp_path)
    text = cmp.caption(CompareArgs(preset="tiny", episodes=2, note="a note"), "tiny", 2, rows)
    assert text.startswith("tiny preset, test split, 2 repeat(s), base recipe paper (the paper's imitation, then "
                           "A3C), 2 of the split's episodes (a SUBSET, evenly spaced) (REDUCED SCALE: not the paper's "
                           "120 rooms and 2M-episode schedule); a note")
    for words in ("from archived test records (runs of an earlier machine): org s0",
                  "FEWER REPEATS for some methods (no finished run, left out): org seed(s) 1",
                  "OTHER RECIPE than the preset's (compare.json: recipes): org s0 (lr)",
                  "MISSING ROWS (no finished run, left out): vtnet"):
        assert words in text
    plain = cmp.caption(CompareArgs(preset="paper"), "paper", 5, Rows(results={"random": {}}))
    assert plain == "paper preset, test split, 5 repeat(s), base recipe paper (the paper's imitation, then A3C)"
    assert "base recipe dagger (BEYOND THE PAPER: DAgger of the whole agent before A3C)" in cmp.caption(
        CompareArgs(preset="mini"), "mini", 3, Rows())
    stamp = {"commit": "0123456789abcdef+dirty", "dirty": True, "dirty_files": ["a.py", "b.py"], "allow_dirty": True}
    assert cmp.caption(CompareArgs(preset="paper"), "paper", 5, Rows(), stamp) == plain + (
        "; FROM A DIRTY TREE (--allow-dirty: 0123456789ab+dirty, 2 file(s) changed, listed in the json's dirty_files)")
    assert cmp.caption(CompareArgs(preset="paper"), "paper", 5, Rows(), {**stamp, "dirty": False}) == plain


def test_the_report_writes_the_record_and_the_tables(tmp_path):
    rows = _rows(tmp_path)
    args = CompareArgs(methods=["random", "org", "vtnet"], preset="tiny", repeats=2)
    stamp = {"commit": "abc", "dirty": False, "dirty_files": [], "allow_dirty": False}
    record = cmp.compare_record(args, "tiny", 2, rows, stamp)
    assert record.items() >= stamp.items()
    assert record["episodes"] == 2 and record["reduced_scale"] and record["missing"] == ["vtnet"]
    assert record["config"]["repeats"] == 2 and set(record["complexity"]) == {"org", "vtnet"}
    cmp.write_report(tmp_path / "out", record, "the caption")
    assert json.loads((tmp_path / "out" / "compare.json").read_text()) == json.loads(json.dumps(record))
    md = (tmp_path / "out" / "compare.md").read_text()
    assert "**Table I.** the caption" in md and "**How the episodes end.** the caption" in md
    assert "| ORG |" in md and "| Random |" in md and "**Complexity**" in md


# --- the figures ----------------------------------------------------------------------------------------
def test_the_figures_draw_curves_and_attention_only_where_the_first_repeat_has_them(tmp_path, monkeypatch):
    drawn: dict[str, object] = {}
    monkeypatch.setattr(cmp, "read_run", lambda folder: Path(folder).name)
    monkeypatch.setattr(cmp, "plot_curves", lambda runs, path, title: drawn.setdefault("curves", runs))
    monkeypatch.setattr(cmp, "bucket_figure", lambda results, path, text: drawn.setdefault("buckets", list(results)))
    monkeypatch.setattr(cmp, "outcome_figure", lambda outcomes, path, text: drawn.setdefault("outcomes",
                                                                                              list(outcomes)))
    monkeypatch.setattr(cmp, "trajectory_figure", lambda first, preset, path, data, title:
                        drawn.setdefault("trajectories", list(first)))
    monkeypatch.setattr(cmp, "attention_maps", lambda args, best, records, path, title:
                        drawn.setdefault("attention", []).append(path.name))
    here, archived, untrained = tmp_path / "acrg-s0", tmp_path / "archive" / "org-s0", tmp_path / "bc-s0"
    for folder, files in ((here, ("log.csv", "best.pt")), (archived, ("log.csv",)), (untrained, ())):
        folder.mkdir(parents=True)
        for f in files:
            (folder / f).write_text("")
    s = _summary([1, 0])
    rows = cmp.aggregate_repeats([Repeat("random", None, 0, "run", None, s), Repeat("acrg", None, 0, "run", here, s),
                                  Repeat("org", None, 0, "archive", archived, s),
                                  Repeat("bc", None, 0, "run", untrained, s)], _outcomes, seed=0)
    cmp.draw_figures(CompareArgs(preset="tiny"), "tiny", tmp_path / "out", rows, "caption")
    assert drawn["curves"] == ["acrg-s0", "org-s0"]  # the runs with a training log, archived ones included
    assert drawn["buckets"] == drawn["outcomes"] == drawn["trajectories"] == ["random", "acrg", "org", "bc"]
    assert drawn["attention"] == ["attention_acrg.png"]  # a checkpoint here: not archived, not random


def test_entries_are_each_row_once():
    args = CompareArgs(methods=["random", "acrg"], variants=["full", "acrg", "ohrg-only"])
    assert cmp.entries(args) == [("random", None), ("acrg", None), ("acrg", "ohrg-only")]
