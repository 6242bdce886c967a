"""A run's log: TensorBoard scalars (``tb/``) and a long CSV (``log.csv``: ``group, step, name, value``).

Every trainer writes the same two files, so that :mod:`agents.train.curves` and a spreadsheet read any run.
"""

from __future__ import annotations

import csv
import logging
from pathlib import Path

log = logging.getLogger(__name__)


class RunLog:
    """Rows of named values, each at a step of a group (``train``, ``val``, ``imitation-dagger``, ...).

    Args:
        folder: the run folder (``log.csv`` and ``tb/`` go there).
    """

    def __init__(self, folder: Path):
        self.csv = folder / "log.csv"
        self.tb = _tensorboard(folder / "tb")

    def row(self, group: str, step: int, values: dict[str, object]) -> None:
        """Append ``values`` at ``step`` of ``group``: every value to the CSV, the numbers to TensorBoard."""
        new = not self.csv.exists()
        with self.csv.open("a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(["group", "step", "name", "value"])
            for k, v in values.items():
                w.writerow([group, step, k, v])
                if self.tb is not None and isinstance(v, (int, float)):
                    self.tb.add_scalar(f"{group}/{k}", v, step)

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()


def _tensorboard(folder: Path):
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:  # tensorboard is a dependency; a broken install should not stop a run
        log.warning("tensorboard is not importable; logging to the CSV only")
        return None
    return SummaryWriter(str(folder))
