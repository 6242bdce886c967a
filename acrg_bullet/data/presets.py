"""Scale presets sharing one code path: ``tiny`` (tests), ``demo`` (``make demo``: 12 of mini's rooms),
``mini`` (the reduced-scale benchmark), ``mini-wide`` (mini with 40 train rooms),
``mini-full`` (mini with all 80 train rooms), ``paper`` (all 120 rooms).

A preset fixes the rooms, the frame size of the offline caches and the number of fixed
evaluation episodes (frozen per preset in ``episodes/<preset>/``, see :mod:`acrg_bullet.data.episodes`);
everything else (actions, grid, camera, rewards) is the task's.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from acrg_bullet.config import ROOM_TYPES, all_room_names, parse_room_name, room_name, split_of

DATA_ENV = "ACRG_DATA_DIR"


@dataclass(frozen=True)
class Preset:
    """One scale of the benchmark.

    Attributes:
        name: ``tiny`` | ``demo`` | ``mini`` | ``mini-wide`` | ``mini-full`` | ``paper``.
        rooms: the rooms it covers (all splits).
        size: square frame size of the cached observations, pixels.
        episodes_per_room: fixed val / test episodes per room (paper: 50, i.e. 250 per room type).
        frozen_from: the preset whose frozen val/test episodes it takes (its val/test rooms, size and
            episodes per room are that preset's); None: its own (``episodes/<name>/``), if any.
    """

    name: str
    rooms: tuple[str, ...]
    size: int
    episodes_per_room: int
    frozen_from: str | None = None

    def split_rooms(self, split: str) -> list[str]:
        """The preset's rooms of ``split`` (``train`` | ``val`` | ``test``), in preset order."""
        return [r for r in self.rooms if split_of(parse_room_name(r)[1]) == split]


def _per_type(indices: tuple[int, ...], types: tuple[str, ...] = ROOM_TYPES) -> tuple[str, ...]:
    return tuple(room_name(t, i) for t in types for i in indices)


PRESETS: dict[str, Preset] = {
    # two small room types, one room per split each: the whole build takes seconds
    "tiny": Preset("tiny", _per_type((1, 21, 22), ("Bathroom",)) + _per_type((2,), ("Bedroom",)), 48, 6),
    # about five rooms per type: 3 train, 1 val, 1 test; 100 episodes per room (400 per split), frozen in episodes/mini/
    "mini": Preset("mini", _per_type((1, 2, 3, 21, 22)), 128, 100),
    # what `make demo` runs on: mini's val and test rooms and one of its train rooms per type (room 2, the
    # fewest states of the three: 26,432 states in all, 53 % of mini's 50,224), mini's frame size and
    # episodes, so that the feature extraction fits the demo's hour on a 2-core CPU without AMX
    "demo": Preset("demo", _per_type((2, 21, 22)), 128, 100, frozen_from="mini"),
    # mini's val and test rooms, frame size and episodes (so its val/test episodes are mini's: the sampler
    # seeds each room on its own), with 10 train rooms per type instead of 3: what more train rooms buy
    "mini-wide": Preset("mini-wide", _per_type(tuple(range(1, 11)) + (21, 22)), 128, 100),
    # the same with every train room of the benchmark (20 per type), for perception pretraining, where
    # 12 -> 40 train rooms more than doubled the centre head's val AP50 (docs/log/2026-12-24-sarpn-mini-3.md)
    "mini-full": Preset("mini-full", _per_type(tuple(range(1, 21)) + (21, 22)), 128, 100),
    "paper": Preset("paper", tuple(all_room_names()), 300, 50),
}
DEFAULT_PRESET = "mini"  # the env's and every command's default


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"unknown preset {name!r}; expected one of {sorted(PRESETS)}") from None


def data_dir(override: str | os.PathLike | None = None) -> Path:
    """Where caches live: ``override``, else ``$ACRG_DATA_DIR``, else the user cache directory."""
    if override:
        return Path(override)
    if os.environ.get(DATA_ENV):
        return Path(os.environ[DATA_ENV])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "acrg-bench"
