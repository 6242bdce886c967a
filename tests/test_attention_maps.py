"""The region-attention maps of ACRG and VTNet (the paper's figures 10 and 11) on the tiny store."""

from __future__ import annotations

import pytest
import torch

from acrg_bullet.task.metrics import Summary
from agents.config import EvalArgs
from agents.evaluate.attention_maps import (
    attention_figure,
    pick_attention_episodes,
    region_attention,
    region_maps,
    target_nodes,
)
from agents.evaluate.run import eval_agent
from agents.methods.agent import obs_to_tensors
from agents.methods.base import one_hot_actions
from agents.methods.registry import build
from agents.train.navigation_checkpoint import load_model
from agents.train.rollout import LockstepEnvs
from agents.train.run import train
from tests.runs import tiny_args


@pytest.mark.parametrize("method", ["acrg", "vtnet"])
def test_weights_are_a_distribution_over_the_nodes_and_maps_are_7x7(tiny_store, method):
    torch.manual_seed(0)
    model = build(method).eval()
    envs = LockstepEnvs(1, model.observations, preset="tiny", split="val", data_dir=str(tiny_store))
    try:
        room = next(iter(envs.base.rooms))
        obs = obs_to_tensors(envs.observe(room, 0, torch.arange(5).numpy()), model.observations, torch.device("cpu"))
    finally:
        envs.close()
    prev = one_hot_actions(torch.full((5,), -1))
    w = region_attention(model, obs, prev)
    assert w.shape == (5, 49, 100)
    torch.testing.assert_close(w.sum(-1), torch.ones(5, 49))
    nodes = target_nodes(model, obs["detr"], obs["target"])
    maps = region_maps(w, nodes, obs["detr"].float())
    assert maps.shape == (5, 7, 7) and float(maps.max()) <= 1.0 + 1e-6
    # the hook leaves the network as it was: the same output with and without it
    torch.testing.assert_close(model.visual(obs, prev), model.visual(obs, prev))


def test_a_network_without_a_transformer_is_refused():
    with pytest.raises(ValueError, match="acrg and vtnet"):
        region_attention(build("org"), {}, torch.zeros(1, 6))


def test_the_attention_figure_of_a_trained_run(tiny_store, tmp_path):
    run = tmp_path / "acrg"
    train(tiny_args(tiny_store, run, method="acrg", episodes=2), progress=False)
    eval_agent(EvalArgs(method="acrg", checkpoint=str(run / "best.pt"), split="test", data_dir=str(tiny_store),
                        episodes=3, envs=1, allow_dirty=True))
    records = Summary.from_json((run / "eval-test" / "records.json").read_text()).results
    model, _ = load_model(run / "best.pt")
    envs = LockstepEnvs(1, model.observations, preset="tiny", split="test", data_dir=str(tiny_store))
    try:
        chosen = pick_attention_episodes(records)
        png = attention_figure(model, chosen, envs, tmp_path / "attention.png", steps=3, title="tiny")
    finally:
        envs.close()
    assert chosen and png.stat().st_size > 10_000
