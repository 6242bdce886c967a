"""How episodes end (acrg_bullet.task.outcomes): each outcome from hand-made records on a tiny cache."""

from __future__ import annotations

import numpy as np
import pytest

from acrg_bullet.sim.states import DONE, ROTATE_LEFT
from acrg_bullet.task.metrics import EpisodeResult
from acrg_bullet.task.outcomes import OUTCOMES, RoomCaches, episode_outcome, outcome_fractions


def _ending(cache, state: int, target: str, *, done: bool = True, success: bool = False) -> EpisodeResult:
    """A one-action record that ends in ``state`` (the start: the same state, so the trajectory is valid)."""
    key = cache.graph.key(state)
    return EpisodeResult("e", cache.room, target, 1, 1, float(success), (key, key), (DONE if done else ROTATE_LEFT,))


@pytest.fixture(scope="module")
def cache_and_target(tiny_data):
    root = tiny_data / "tiny"
    room = sorted(p.stem for p in root.glob("*.h5"))[0]
    with RoomCaches(root) as caches:
        yield caches(room)


def test_each_outcome_from_the_last_state(cache_and_target):
    cache = cache_and_target
    j = int(np.argmax([(cache.dist[:, k] > 4).sum() for k in range(len(cache.categories))]))
    target = cache.categories[j]
    d = cache.dist[:, j]
    of_target = np.array([k == target for k in cache.kinds])
    in_view = (cache.pixels[:, of_target] > 0).any(1)
    goal = int(np.flatnonzero(d == 0)[0])
    assert episode_outcome(_ending(cache, goal, target, success=True), cache) == "success"
    assert episode_outcome(_ending(cache, goal, target, done=False), cache) == "step_limit"
    near = int(np.flatnonzero((d >= 1) & (d <= 2))[0])
    assert episode_outcome(_ending(cache, near, target), cache) == "stop_near"
    far = d > 2
    unseen = np.flatnonzero(far & ~in_view)
    assert len(unseen), "the tiny room should have far states without the target in view"
    assert episode_outcome(_ending(cache, int(unseen[0]), target), cache) == "stop_unseen"
    seen = np.flatnonzero(far & in_view)
    if len(seen):  # not every tiny room has one; the rule is the same either way
        assert episode_outcome(_ending(cache, int(seen[0]), target), cache) == "stop_seen"
    records = [_ending(cache, goal, target, success=True), _ending(cache, near, target),
               _ending(cache, int(unseen[0]), target), _ending(cache, goal, target, done=False)]
    fr = outcome_fractions(records, {cache.room: cache}.__getitem__)
    assert fr["n"] == 4 and sum(fr[k] for k in OUTCOMES) == pytest.approx(1.0)
    assert fr["success"] == fr["stop_near"] == fr["stop_unseen"] == fr["step_limit"] == 0.25


def test_bad_records_are_refused(cache_and_target):
    cache = cache_and_target
    with pytest.raises(ValueError, match="no actions and states recorded"):
        episode_outcome(EpisodeResult("e", cache.room, cache.categories[0], 1, 1, 0.0), cache)
    other = _ending(cache, 0, cache.categories[0])
    other = EpisodeResult(other.episode_id, "Kitchen_99", other.target, 1, 1, 0.0, other.trajectory, other.actions)
    with pytest.raises(ValueError, match="is in room Kitchen_99"):
        episode_outcome(other, cache)
    with pytest.raises(KeyError, match="category 'Unicorn' not reachable"):
        episode_outcome(_ending(cache, 0, "Unicorn"), cache)
