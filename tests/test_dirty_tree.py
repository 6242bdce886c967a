"""Results refuse a dirty tree: ``eval``, ``compare`` and ``zoo add`` stop unless ``--allow-dirty``, which they
stamp in what they write. The tree is faked (``folders._tree``) except in the test of the git check itself, so
that these tests say the same on a clean clone and in a working tree with edits."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from acrg_bullet.cli import main
from acrg_bullet.roomspec import folders
from acrg_bullet.roomspec.folders import DirtyTree, refuse_dirty, result_stamp

SHA = "0123456789abcdef0123456789abcdef01234567"


@pytest.fixture()
def dirty(monkeypatch):
    """A checkout at SHA with one changed file."""
    monkeypatch.setattr(folders, "_tree", lambda: (SHA, ["agents/evaluate/run.py"]))


# --- the check --------------------------------------------------------------------------------------------
@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_the_check_reads_the_checkouts_changed_files(tmp_path, monkeypatch):
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@t", "-C", str(tmp_path)]
    subprocess.run([*git, "init", "-q"], check=True)
    (tmp_path / "a.py").write_text("1\n")
    subprocess.run([*git, "add", "a.py"], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "a"], check=True)
    head = subprocess.run([*git, "rev-parse", "HEAD"], check=True, capture_output=True, text=True).stdout.strip()
    monkeypatch.setattr(folders, "CHECKOUT", tmp_path)
    (tmp_path / "new.py").write_text("untracked: not a change to committed code\n")
    assert result_stamp("an evaluation") == {"commit": head, "dirty": False, "dirty_files": [], "allow_dirty": False}
    (tmp_path / "a.py").write_text("2\n")
    with pytest.raises(DirtyTree, match=rf"{tmp_path} \(commit {head[:12]}\): a dirty tree, 1 file\(s\) changed "
                                        r"\(a.py\); an evaluation must come from a commit; commit \(or stash\) the "
                                        "changes and run again, or pass --allow-dirty to record it as dirty"):
        result_stamp("an evaluation")
    assert result_stamp("an evaluation", allow_dirty=True) == {"commit": head + "+dirty", "dirty": True,
                                                               "dirty_files": ["a.py"], "allow_dirty": True}
    assert folders.checkout_commit() == head + "+dirty"


def test_outside_a_git_checkout_there_is_no_tree_to_be_dirty(tmp_path, monkeypatch):
    monkeypatch.setattr(folders, "CHECKOUT", tmp_path)  # an installed wheel: no .git
    assert result_stamp("an evaluation") == {"commit": "unknown", "dirty": None, "dirty_files": [],
                                             "allow_dirty": False}
    assert folders.code_version()["commit"] is None


def test_the_refusal_counts_many_files_and_takes_a_runs_flag():
    with pytest.raises(DirtyTree, match=r"8 file\(s\) changed \(f0.py, f1.py, f2.py, f3.py, f4.py and 3 more\)"):
        refuse_dirty("here", [f"f{i}.py" for i in range(8)], False, "a comparison")
    with pytest.raises(DirtyTree, match=r"run/config.json: trained from a dirty tree \(abc\+dirty\); a zoo entry "
                                        "must come from a commit; retrain it"):
        refuse_dirty("run/config.json", True, False, "a zoo entry", "trained from a dirty tree (abc+dirty)",
                     "retrain it from a clean commit")
    refuse_dirty("here", ["a.py"], True, "a comparison")  # allowed
    refuse_dirty("here", [], False, "a comparison")  # clean
    refuse_dirty("here", None, False, "a comparison")  # unknown: no tree to be dirty


# --- the commands ----------------------------------------------------------------------------------------
def test_eval_refuses_a_dirty_tree_and_stamps_allow_dirty(tiny_store, tmp_path, dirty, capsys):
    out = tmp_path / "eval"
    argv = ["eval", "--method", "random", "--preset", "tiny", "--split", "test", "--data-dir", str(tiny_store),
            "--episodes", "2", "--envs", "1", "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "acrg-bench eval: error:" in err and "agents/evaluate/run.py" in err and "--allow-dirty" in err
    assert not out.exists()  # refused before anything ran
    assert main([*argv, "--allow-dirty"]) == 0
    saved = json.loads((out / "summary.json").read_text())
    assert saved["commit"] == SHA + "+dirty" and saved["dirty"] is True and saved["allow_dirty"] is True
    assert saved["dirty_files"] == ["agents/evaluate/run.py"] and saved["args"]["allow_dirty"] is True


def test_compare_refuses_a_dirty_tree_and_stamps_allow_dirty(tiny_store, tmp_path, dirty, capsys):
    out = tmp_path / "res"
    argv = ["compare", "--methods", "random", "--preset", "tiny", "--data-dir", str(tiny_store), "--episodes", "2",
            "--envs", "1", "--checkpoints", str(tmp_path / "runs"), "--out", str(out)]
    for extra in ([], ["--zoo"], ["--features", "oracle,oracle-noisy"]):  # every kind of compare
        assert main([*argv, *extra]) == 2
        assert "comparison must come from a commit" in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "runs").exists()  # refused before anything ran
    assert main([*argv, "--allow-dirty"]) == 0
    record = json.loads((out / "compare.json").read_text())
    assert record["commit"] == SHA + "+dirty" and record["dirty"] is True and record["allow_dirty"] is True
    assert record["config"]["allow_dirty"] is True
    assert "FROM A DIRTY TREE (--allow-dirty: 0123456789ab+dirty, 1 file(s) changed" in (out / "compare.md").read_text()
    # its evaluation is stamped too
    summary = json.loads((tmp_path / "runs" / "random-s0" / "eval-test" / "summary.json").read_text())
    assert summary["allow_dirty"] is True and summary["dirty"] is True


def test_zoo_add_refuses_a_dirty_tree_before_reading_the_run(tmp_path, dirty):
    from agents.zoo import add

    with pytest.raises(DirtyTree, match="a zoo entry must come from a commit"):
        add(tmp_path / "no-run", "sarpn-tiny")


def test_the_demo_compares_with_allow_dirty(monkeypatch, tmp_path):
    """The demo is a demonstration, not a result: it passes allow_dirty, and a dirty tree is stamped all the same."""
    import agents.demo as demo_mod
    import agents.evaluate.compare as cmp
    import agents.zoo as zoo
    from agents.config import DemoArgs

    seen = []
    monkeypatch.setattr(cmp, "compare", lambda args: seen.append(args.allow_dirty))
    monkeypatch.setattr(zoo, "compare_zoo", lambda args: seen.append(args.allow_dirty))
    args = DemoArgs(preset="tiny", out=str(tmp_path))
    demo_mod._compare(args, tmp_path / "runs", tmp_path / "out", 1)
    demo_mod._zoo_compare(args, tmp_path / "out", 1)
    assert seen == [True, True]
