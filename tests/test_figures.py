"""Figures are drawn without pyplot, so importing acrg_bullet never changes a user's matplotlib backend."""

from __future__ import annotations

import json
import subprocess
import sys

IMPORT_ALL_THEN_DRAW = """
import importlib, json, pkgutil, sys
import matplotlib
matplotlib.use("svg")  # the user's choice, made before importing the library
import acrg_bullet
for m in pkgutil.walk_packages(acrg_bullet.__path__, "acrg_bullet."):
    importlib.import_module(m.name)
after_import = matplotlib.get_backend()
from acrg_bullet.tools.show_scene import show_scene
out = show_scene("Bathroom_01", sys.argv[1], views=1, size=32)
print(json.dumps({"after_import": after_import, "after_saving": matplotlib.get_backend(),
                  "pyplot": "matplotlib.pyplot" in sys.modules, "png": open(out, "rb").read(8).hex()}))
"""


def test_importing_and_drawing_keep_the_users_matplotlib_backend(tmp_path):
    run = subprocess.run([sys.executable, "-c", IMPORT_ALL_THEN_DRAW, str(tmp_path / "scene.png")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-3000:]
    got = json.loads(run.stdout.strip().splitlines()[-1])
    assert got["after_import"] == "svg" and got["after_saving"] == "svg"
    assert not got["pyplot"], "pyplot holds process-wide figure state; draw with matplotlib.figure.Figure"
    assert got["png"] == "89504e470d0a1a0a"  # a PNG was written all the same
