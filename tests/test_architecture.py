"""The layers of docs/architecture.md hold: import-linter's contracts (pyproject.toml) pass.

Two rules the contracts cannot state are checked here: the simulator has no import cycle (function-level
imports included) and no module takes a private name (a leading underscore) from another.
"""

import ast
import pkgutil
import subprocess
import sys
import tomllib
from pathlib import Path

import grimp

import acrg_bullet
import acrg_bullet.library

ROOT = Path(__file__).resolve().parents[1]
SIMULATOR = Path(acrg_bullet.__file__).parent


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


def test_every_module_of_the_library_is_in_its_layers():
    contract = next(c for c in _contracts() if c.get("containers") == ["acrg_bullet.library"])
    listed = {m.strip() for layer in contract["layers"] for m in layer.split("|")}
    modules = {m.name for m in pkgutil.iter_modules(acrg_bullet.library.__path__)}
    assert modules == listed, f"outside the contract: {sorted(modules - listed)}; gone: {sorted(listed - modules)}"


def _cycles(graph: grimp.ImportGraph, package: str) -> list[tuple[str, ...]]:
    """One cycle through each import ``a -> b`` inside ``package`` that ``b`` leads back from."""
    inside = sorted(m for m in graph.modules if m.startswith(package + "."))
    found = []
    for a in inside:
        for b in sorted(graph.find_modules_directly_imported_by(a)):
            back = graph.find_shortest_chain(importer=b, imported=a) if b.startswith(package + ".") else None
            if back:
                found.append((a, *back))
    return found


def test_the_simulator_has_no_import_cycle():
    """Function-level imports count: a registry importing its builders inside a function is a cycle too."""
    graph = grimp.build_graph("acrg_bullet", cache_dir=None)
    cycles = _cycles(graph, "acrg_bullet")
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c) for c in cycles)


def _private_imports(path: Path) -> list[tuple[int, str]]:
    """``from m import _x`` and ``m._x`` (``m`` an imported name) in ``path``, by line; dunders are public."""
    tree = ast.parse(path.read_text(), str(path))
    private = lambda name: name.startswith("_") and not name.endswith("__")  # noqa: E731
    imported, found = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            imported |= {a.asname or a.name for a in node.names}
            found += [(node.lineno, f"from {node.module} import {a.name}") for a in node.names if private(a.name)]
        elif isinstance(node, ast.Import):
            imported |= {(a.asname or a.name).split(".")[0] for a in node.names}
    found += [(node.lineno, f"{node.value.id}.{node.attr}") for node in ast.walk(tree)
              if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
              and node.value.id in imported and private(node.attr)]
    return sorted(found)


def test_no_module_of_the_simulator_imports_a_private_name():
    """Shared helpers get a public name in the module they belong to (the builders': library/kit.py)."""
    found = [f"{path.relative_to(ROOT)}:{line}: {text}" for path in sorted(SIMULATOR.rglob("*.py"))
             for line, text in _private_imports(path)]
    assert not found, "private names used across modules:\n" + "\n".join(found)


def test_the_private_name_check_sees_both_forms(tmp_path):
    src = tmp_path / "m.py"
    src.write_text("from a.b import _x, y\nimport c\nfrom d import e\nc._z()\ne._w\nself._v\nc.__doc__\n")
    assert _private_imports(src) == [(1, "from a.b import _x"), (4, "c._z"), (5, "e._w")]
