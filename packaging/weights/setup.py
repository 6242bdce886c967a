"""Ship the repository's ``weights/`` (the model zoo) as ``acrg_bench_weights/zoo``: a distribution of its own,
since with the zoo the acrg-bench wheel would pass 100 MB (issue 37). Build it from the repository:
``pip wheel packaging/weights``; ``acrg_bullet.data.zoo.weights_dir`` finds it once installed."""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
WEIGHTS = HERE.parents[1] / "weights"  # the repository's zoo


class BuildPyWithZoo(build_py):
    """``build_py``, then copy ``weights/`` into the build as ``acrg_bench_weights/zoo``."""

    def run(self) -> None:
        super().run()
        if not (WEIGHTS / "manifest.json").is_file():
            raise FileNotFoundError(f"{WEIGHTS}: missing or without manifest.json; build from an acrg-bench checkout")
        dst = Path(self.build_lib) / "acrg_bench_weights" / "zoo"
        shutil.rmtree(dst, ignore_errors=True)  # a stale build/ must not keep removed files
        shutil.copytree(WEIGHTS, dst, ignore=shutil.ignore_patterns(".*", "__pycache__"))


setup(cmdclass={"build_py": BuildPyWithZoo})
