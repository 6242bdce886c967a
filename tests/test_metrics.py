import pytest

from acrg_bullet.task.metrics import EpisodeResult, PathLength, Success, Summary, spl


def test_spl_on_hand_built_trajectories():
    assert spl(1, 5, 5) == 1.0  # the shortest path
    assert spl(1, 5, 10) == 0.5  # twice as long
    assert spl(0, 5, 5) == 0.0  # failed
    assert spl(1, 5, 3) == 1.0  # cannot beat the optimum; max(L, L_opt) guards it
    with pytest.raises(ValueError, match="l_opt 0"):
        spl(1, 0, 3)


def test_measures_follow_an_episode():
    s, length = Success(), PathLength()
    s.reset()
    length.reset()
    for done in (False, False, True):
        info = {"success": done}
        s.update(info, terminated=done)
        length.update(info, terminated=done)
    assert s.get() == 1.0 and length.get() == 3


def test_summary_columns():
    summ = Summary()
    summ.add(EpisodeResult("a", "r", "Sink", 3, 3, 1.0))
    summ.add(EpisodeResult("b", "r", "Sink", 6, 12, 1.0))
    summ.add(EpisodeResult("c", "r", "Sink", 8, 100, 0.0))
    t = summ.table((1, 5))
    assert t["all"]["n"] == 3 and t["all"]["SR"] == pytest.approx(2 / 3)
    assert t["all"]["SPL"] == pytest.approx((1 + 0.5 + 0) / 3)
    assert t["L>=5"]["n"] == 2 and t["L>=5"]["SPL"] == pytest.approx(0.25)
