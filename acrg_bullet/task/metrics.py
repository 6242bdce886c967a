"""Episode metrics as small measures (habitat-lab style): reset at the start, update each step, get at the end.

SPL = S * L_opt / max(L, L_opt) with L the actions taken including Done (SPEC 3).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field

import numpy as np

SUMMARY_FORMAT = 1  # version of Summary.to_json's layout; from_json refuses others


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


@dataclass(frozen=True)
class EpisodeResult:
    """One evaluated episode: what it asked, what the agent did, and how it scored.

    Attributes:
        episode_id: id in the split's episode file.
        room: room name, e.g. ``Kitchen_22``.
        target: target category.
        l_opt: shortest-path length in actions, Done included.
        length: actions taken, Done included.
        success: 1.0 for a successful Done, else 0.0.
        trajectory: state keys visited (``info["state"]``), the start first: ``length + 1`` of them;
            empty when not recorded (hand-built records).
        actions: the actions taken, ``length`` of them; empty when not recorded.
    """

    episode_id: str
    room: str
    target: str
    l_opt: int
    length: int
    success: float
    trajectory: tuple[str, ...] = ()
    actions: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        # tuples, so that records from JSON lists compare equal to the ones evaluate made
        object.__setattr__(self, "trajectory", tuple(self.trajectory))
        object.__setattr__(self, "actions", tuple(self.actions))
        if (self.trajectory or self.actions) and (len(self.actions) != self.length
                                                  or len(self.trajectory) != self.length + 1):
            raise ValueError(f"episode {self.episode_id}: {len(self.actions)} actions and {len(self.trajectory)} "
                             f"states for length {self.length}; expected {self.length} and {self.length + 1}")

    @property
    def spl(self) -> float:
        return spl(self.success, self.l_opt, self.length)

    @property
    def start(self) -> str:
        """The start state's key."""
        if not self.trajectory:
            raise ValueError(f"episode {self.episode_id}: no trajectory recorded, so no start state")
        return self.trajectory[0]


@dataclass
class Summary:
    """SR and SPL over episodes, all and with L_opt >= each threshold (Table I / II columns).

    Saved with :meth:`to_json` and read back with :meth:`from_json` (exactly: floats keep every bit),
    so that tables can be built from stored evaluation runs.
    """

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

    def to_json(self) -> str:
        """The records as JSON text: ``{"format": 1, "results": [{episode_id, ..., actions}, ...]}``, one line each."""
        rows = ",\n".join(json.dumps(asdict(r)) for r in self.results)  # one line per episode
        return f'{{"format": {SUMMARY_FORMAT}, "results": [\n{rows}\n]}}\n'

    @classmethod
    def from_json(cls, text: str) -> Summary:
        """Inverse of :meth:`to_json`.

        Raises:
            ValueError: the text is of another format version.
        """
        data = json.loads(text)
        if data.get("format") != SUMMARY_FORMAT:
            raise ValueError(f"summary format {data.get('format')!r}; expected {SUMMARY_FORMAT}")
        return cls([EpisodeResult(**r) for r in data["results"]])
