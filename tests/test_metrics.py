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


def _recorded() -> EpisodeResult:
    return EpisodeResult("val_0007", "Kitchen_21", "Sink", 2, 3, 1.0, trajectory=("1.00|2.00|0|0", "1.00|2.25|0|0",
                         "1.00|2.25|45|0", "1.00|2.25|45|0"), actions=(0, 2, 5))


def test_summary_round_trips_through_json_exactly():
    summ = Summary([_recorded(), EpisodeResult("b", "r", "Sink", 6, 12, 1.0),
                    EpisodeResult("c", "r", "Pan", 8, 100, 0.0, ("s",) * 101, (1,) * 100)])
    back = Summary.from_json(summ.to_json())
    assert back == summ and back.results[0].actions == (0, 2, 5)
    assert back.table((1, 5)) == summ.table((1, 5))
    assert Summary.from_json(Summary().to_json()) == Summary()
    with pytest.raises(ValueError, match="summary format 0; expected 1"):
        Summary.from_json('{"format": 0, "results": []}')


def test_records_keep_trajectory_and_actions_consistent():
    r = _recorded()
    assert r.start == "1.00|2.00|0|0" and r.spl == pytest.approx(2 / 3)
    with pytest.raises(ValueError, match="2 actions and 4 states for length 3; expected 3 and 4"):
        EpisodeResult("x", "r", "Sink", 2, 3, 1.0, r.trajectory, (0, 5))
    with pytest.raises(ValueError, match="episode b: no trajectory recorded"):
        EpisodeResult("b", "r", "Sink", 6, 12, 1.0).start
