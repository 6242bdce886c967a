"""Ship the committed ``assets/``, ``scenes/`` and ``episodes/`` in the wheel, as ``acrg_bullet/_data/<name>``.

The model zoo, ``weights/``, ships as a distribution of its own (``packaging/weights``: ``acrg-bench-weights``),
since with it this wheel would pass 100 MB.

Everything else is in pyproject.toml. The folders stay at the top of the repository (where the
builders write them and a source checkout reads them, see ``acrg_bullet/roomspec/folders.py``);
``_data`` keeps them clear of the ``acrg_bullet.scenes`` subpackage.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
DATA_FOLDERS = ("assets", "scenes", "episodes")
# a file each folder must hold for the wheel to be built: the catalog, the manifests, a frozen episode set
REQUIRED = {"assets": "catalog.json", "scenes": "manifest.json", "episodes": "mini/episodes_test.json"}


class BuildPyWithData(build_py):
    """``build_py``, then copy the data folders into the build (not for editable installs)."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):  # an editable install reads the checkout's folders
            return
        for name in DATA_FOLDERS:
            src, dst = HERE / name, Path(self.build_lib) / "acrg_bullet" / "_data" / name
            if not (src / REQUIRED[name]).is_file():
                raise FileNotFoundError(f"{src}: missing or incomplete; the wheel must ship the committed {name}/")
            shutil.rmtree(dst, ignore_errors=True)  # a stale build/ must not keep removed files
            shutil.copytree(src, dst, ignore=shutil.ignore_patterns(".*", "__pycache__"))


setup(cmdclass={"build_py": BuildPyWithData})
