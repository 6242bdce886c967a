"""The layers of docs/architecture.md hold: import-linter's contracts (pyproject.toml) pass."""

import pkgutil
import subprocess
import sys
import tomllib
from pathlib import Path

import acrg_bullet

ROOT = Path(__file__).resolve().parents[1]


def _contracts() -> list[dict]:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]


def test_import_contracts_are_kept():
    lint = Path(sys.executable).with_name("lint-imports")
    run = subprocess.run([str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-2000:]
    assert "broken" in run.stdout and ", 0 broken" in run.stdout


def test_every_module_of_acrg_bullet_is_in_a_layer():
    layers = next(c for c in _contracts() if c["type"] == "layers")["layers"]
    top = {m.name for m in pkgutil.iter_modules(acrg_bullet.__path__)}
    assert top == set(layers), f"modules outside the layers contract: {sorted(top - set(layers))}"
