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
