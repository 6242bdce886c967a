"""The complexity table: our per-component MAC counts against the paper's (thop's convention)."""

from __future__ import annotations

import pytest

from agents.evaluate.complexity_table import PAPER_MACS, complexity_markdown, complexity_rows


@pytest.fixture(scope="module")
def rows():
    return complexity_rows(["random", "org", "vtnet", "acrg"])


def test_the_papers_flops_are_thop_macs_of_one_step(rows, capsys):
    assert "random" not in rows
    for method, r in rows.items():
        ours, paper = r["macs"]["thop"], PAPER_MACS[method]
        print(method, {c: (ours[c], paper[c]) for c in ours})
        assert ours["all"] == pytest.approx(paper["all"], rel=0.01)  # within 1 %: LayerNorms, thop's LSTM extras
        assert ours["other"] == paper["other"]  # convs, MLPs, embeddings: exactly
        assert abs(ours["policy"] - paper["policy"]) == 16_384  # thop's LSTM rule adds 8,192 per layer
    assert rows["org"]["macs"]["thop"]["graph"] == PAPER_MACS["org"]["graph"]
    acrg = rows["acrg"]["macs"]
    assert acrg["all"]["transformer"] > 2 * acrg["thop"]["transformer"]  # attention itself is most of the cost
    assert acrg["all"]["graph"] - acrg["thop"]["graph"] == 100 * 100 * 256  # Eq. 4's Z_t . f, a bare product


def test_the_markdown_table(rows):
    text = complexity_markdown(rows)
    assert "| acrg |" in text and "72,453,728" in text and "9,743,495" in text
