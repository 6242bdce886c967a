"""Episode metrics as small measures (habitat-lab style): reset at the start, update each step, get at the end.

SPL = S * L_opt / max(L, L_opt) with L the actions taken including Done (SPEC 3).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


class Success:
    """1 when the episode ended with a successful Done, else 0."""

    def reset(self) -> None:
        self.value = 0.0

    def update(self, info: dict, terminated: bool) -> None:
        if terminated:
            self.value = float(bool(info["success"]))

    def get(self) -> float:
        return self.value


class PathLength:
    """Actions taken, Done included."""

    def reset(self) -> None:
        self.value = 0

    def update(self, info: dict, terminated: bool) -> None:
        self.value += 1

    def get(self) -> int:
        return self.value


def spl(success: float, l_opt: int, length: int) -> float:
    """Success weighted by (normalised inverse) path length for one episode."""
    if l_opt < 1:
        raise ValueError(f"l_opt {l_opt}; expected >= 1 (actions including Done)")
    if length < 1:
        raise ValueError(f"path length {length}; expected >= 1")
    return float(success) * l_opt / max(length, l_opt)


@dataclass
class EpisodeResult:
    episode_id: str
    room: str
    target: str
    l_opt: int
    length: int
    success: float

    @property
    def spl(self) -> float:
        return spl(self.success, self.l_opt, self.length)


@dataclass
class Summary:
    """SR and SPL over episodes, all and with L_opt >= each threshold (Table I / II columns)."""

    results: list[EpisodeResult] = field(default_factory=list)

    def add(self, r: EpisodeResult) -> None:
        self.results.append(r)

    def table(self, thresholds: tuple[int, ...] = (1, 5)) -> dict[str, dict[str, float]]:
        out = {}
        for t in thresholds:
            rs = [r for r in self.results if r.l_opt >= t]
            key = "all" if t <= 1 else f"L>={t}"
            out[key] = {"n": len(rs), "SR": float(np.mean([r.success for r in rs])) if rs else float("nan"),
                        "SPL": float(np.mean([r.spl for r in rs])) if rs else float("nan")}
        return out
