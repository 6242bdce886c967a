"""bench/: every script imports as a module of the package (no path patching), and ``--smoke`` shrinks a benchmark.

The speed benchmarks themselves run in ``make bench-smoke`` (CI), not here: this is import only, and fast.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
from pathlib import Path

import pytest

import bench
from bench.common import parse_with_smoke

BENCH = Path(bench.__file__).parent
MODULES = sorted(m.name for m in pkgutil.walk_packages(bench.__path__, "bench.") if not m.ispkg)


def test_the_three_folders_hold_every_script():
    loose = sorted(p.name for p in BENCH.glob("*.py"))
    assert loose == ["__init__.py", "common.py", "smoke.py"], f"scripts outside speed/, probes/, experiments/: {loose}"
    for folder in ("speed", "probes", "experiments"):
        assert any(m.startswith(f"bench.{folder}.") for m in MODULES), folder


@pytest.mark.parametrize("name", MODULES)
def test_every_bench_module_imports(name):
    module = importlib.import_module(name)
    if name.startswith(("bench.speed.", "bench.probes.", "bench.experiments.")):
        assert callable(getattr(module, "main", None)), f"{name}: no main()"


def test_no_script_patches_sys_path():
    patched = [str(p.relative_to(BENCH)) for p in BENCH.rglob("*.py") if "sys.path" in p.read_text()]
    assert not patched, f"bench scripts that patch sys.path: {patched}"


def test_smoke_changes_the_defaults_and_explicit_options_win():
    def parser() -> argparse.ArgumentParser:
        ap = argparse.ArgumentParser()
        ap.add_argument("--steps", type=int, default=1000)
        ap.add_argument("--rooms", nargs="*", default=["Kitchen_01", "Bedroom_01"])
        return ap

    smoke = {"steps": 5, "rooms": ["Bathroom_01"]}
    assert vars(parse_with_smoke(parser(), smoke, [])) == {"steps": 1000, "rooms": ["Kitchen_01", "Bedroom_01"],
                                                          "smoke": False}
    assert vars(parse_with_smoke(parser(), smoke, ["--smoke"])) == {"steps": 5, "rooms": ["Bathroom_01"],
                                                                    "smoke": True}
    assert parse_with_smoke(parser(), smoke, ["--smoke", "--steps", "7"]).steps == 7


def test_learned_vs_oracle_pools_runs_per_target(tmp_path):
    """The per-target pooling and the rank correlation of ``experiments.learned_vs_oracle``."""
    from acrg_bullet.task.metrics import EpisodeResult, Summary
    from bench.experiments.learned_vs_oracle import per_target, pooled, spearman

    def result(target: str, success: float) -> EpisodeResult:
        return EpisodeResult(episode_id="e", room="r", target=target, l_opt=3, length=4, success=success)

    for run, rows in (("a", [("Bowl", 1.0), ("Chair", 0.0)]), ("b", [("Bowl", 0.0), ("Chair", 0.0)])):
        (tmp_path / run / "eval-val").mkdir(parents=True)
        (tmp_path / run / "eval-val" / "records.json").write_text(Summary([result(*r) for r in rows]).to_json())
    summary = pooled([str(tmp_path / "a"), str(tmp_path / "b")], "val")
    assert per_target(summary) == {"Bowl": (2, 0.5), "Chair": (2, 0.0)}
    assert spearman([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert spearman([1, 2, 3, 4], [4, 3, 3, 1]) == pytest.approx(-0.9486832980505138)
    with pytest.raises(SystemExit, match="no records"):
        pooled([str(tmp_path / "missing")], "val")


def test_the_learned_over_oracle_ratio_interval_holds_the_ratio_and_widens_with_seed_spread():
    import numpy as np

    from bench.experiments.learned_vs_oracle import ratio_interval

    rng = np.random.default_rng(0)
    oracle = [(rng.random(400) < 0.4).astype(float) for _ in range(3)]
    steady = [(rng.random(400) < 0.28).astype(float) for _ in range(3)]
    spread = [(rng.random(400) < p).astype(float) for p in (0.14, 0.28, 0.42)]  # the same mean, seeds apart
    low, high = ratio_interval(steady, oracle)
    truth = np.mean([r.mean() for r in steady]) / np.mean([r.mean() for r in oracle])
    assert low < truth < high and high - low < 0.3
    wide = ratio_interval(spread, oracle)
    assert wide[1] - wide[0] > 1.5 * (high - low)


def test_target_presence_counts_categories_over_a_threshold():
    import numpy as np

    from bench.probes.target_presence import counts, presence, truth_presence

    scores = np.array([[0.9, 0.2, 0.0], [0.4, 0.0, 0.0]])
    labels = np.array([[1, 2, 23], [3, 23, 23]])
    pred = presence(scores, labels, 0.3)
    assert pred[0, 0] and not pred[0, 1] and pred[1, 2] and pred.sum() == 2
    true = truth_presence([(np.array([1, 2]), np.zeros((2, 4))), (np.array([5]), np.zeros((1, 4)))])
    assert true.sum() == 3 and true[1, 4]
    assert counts(pred, true) == {"precision": 0.5, "recall": 1 / 3, "F1": 0.4}
