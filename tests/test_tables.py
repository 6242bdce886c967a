"""The comparison's numbers on hand-built records: means and variances over repeats, intervals, the tables."""

from __future__ import annotations

import numpy as np
import pytest

from acrg_bullet.task.metrics import EpisodeResult, Summary
from agents.evaluate.tables import BUCKET_KEYS, aggregate, bootstrap_interval, markdown


def _summary(successes, l_opts, lengths) -> Summary:
    return Summary([EpisodeResult(f"e{i}", "Kitchen_22", "Mug", lo, n, float(s))
                    for i, (s, lo, n) in enumerate(zip(successes, l_opts, lengths))])


def test_aggregate_means_variances_and_buckets():
    l_opts, lengths = [3, 6, 12, 30], [3, 12, 12, 40]
    a = _summary([1, 1, 0, 0], l_opts, lengths)
    b = _summary([1, 1, 1, 0], l_opts, lengths)
    agg = aggregate([a, b])
    assert list(agg) == list(BUCKET_KEYS)
    assert agg["all"]["n"] == 4 and agg["L>=5"]["n"] == 3 and agg["L>=25"]["n"] == 1
    assert agg["all"]["SR"]["mean"] == pytest.approx(0.625)
    assert agg["all"]["SR"]["var"] == pytest.approx(np.var([0.5, 0.75], ddof=1))
    assert agg["L>=5"]["SR"]["per_repeat"] == pytest.approx([1 / 3, 2 / 3])
    # SPL = S * L_opt / max(L, L_opt): repeat a has 1 + 0.5, repeat b 1 + 0.5 + 1 over 4 episodes
    assert agg["all"]["SPL"]["mean"] == pytest.approx(((1 + 0.5) / 4 + (1 + 0.5 + 1) / 4) / 2)
    lo, hi = agg["all"]["SR"]["ci95"]
    assert 0 <= lo <= 0.625 <= hi <= 1


def test_empty_buckets_and_mismatched_repeats():
    agg = aggregate([_summary([1], [3], [3])])
    assert agg["L>=5"]["n"] == 0 and agg["L>=5"]["SR"]["mean"] is None and agg["all"]["SR"]["ci95"] is None
    with pytest.raises(ValueError, match="different episodes"):
        aggregate([_summary([1], [3], [3]), _summary([1, 0], [3, 3], [3, 3])])
    with pytest.raises(ValueError, match="no repeats"):
        aggregate([])


def test_bootstrap_interval_is_seeded_and_covers_the_mean():
    v = np.random.default_rng(0).random(200) < 0.3
    a, b = bootstrap_interval(v.astype(float), seed=1), bootstrap_interval(v.astype(float), seed=1)
    assert a == b and a[0] < v.mean() < a[1] and a[1] - a[0] < 0.2


def test_markdown_lays_out_tables_i_and_ii_with_the_papers_numbers():
    s = _summary([1, 0, 1, 1], [3, 6, 12, 30], [3, 12, 12, 40])
    text = markdown({"random": aggregate([s]), "acrg": aggregate([s, s])}, "mini preset (reduced scale)")
    assert "**Table I.** mini preset (reduced scale)" in text and "**Table II.**" in text
    assert "| Random | 75.0" in text and "| 8.0 |" in text  # ours, then the paper's Random SR
    assert "77.6" in text and "9.3" in text  # ACRG's all and L>=25 SR from the paper
    assert "75.0 (0.0)" in text  # two repeats: the variance in brackets
