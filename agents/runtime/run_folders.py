"""Where a run's files go: ``--out``, else a folder named by what it trains under ``<data>/<preset>/``.

* SARPN pretraining: ``<data>/<preset>/perception/<model>``;
* the DETR detector: ``<data>/<preset>/perception/detr``;
* navigation training: ``<data>/<preset>/runs/<method>[-<variant>][-<store>]-s<seed>``
  (:func:`agents.methods.registry.run_dirname` names it).
"""

from __future__ import annotations

import os
from pathlib import Path

from acrg_bullet.data.presets import data_dir

PERCEPTION, RUNS = "perception", "runs"  # the preset folder's sub-folders of pretraining and training runs


def preset_root(data: str | os.PathLike | None, preset: str) -> Path:
    """``<data>/<preset>``: the preset's caches, feature stores and runs (``data`` None: ``$ACRG_DATA_DIR``)."""
    return data_dir(data) / preset


def run_folder(out: str | os.PathLike | None, root: Path, *parts: str) -> Path:
    """``out`` when given, else ``root/parts...`` (``root`` a :func:`preset_root`, or the demo's runs folder)."""
    return Path(out) if out else root.joinpath(*parts)
