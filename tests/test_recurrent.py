"""bc-rnn, the recurrent floor: its category table of detection rows, its GRU over a rollout, its training."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from agents.methods.recurrent import INPUT_DIM, RecurrentModel, detr_table, ground_truth_table
from agents.perception.detect import DETR_BOX, DETR_LABEL, DETR_PAD_ROW, DETR_SCORE, DETR_WIDTH


def _detr(rows: list[tuple[int, float, tuple[float, float, float, float]]], n: int = 100) -> torch.Tensor:
    out = torch.as_tensor(np.tile(DETR_PAD_ROW, (n, 1)))
    for i, (label, score, box) in enumerate(rows):
        out[i, DETR_LABEL], out[i, DETR_SCORE] = label, score
        out[i, DETR_BOX] = torch.tensor(box)
    return out[None]


def test_the_detr_table_keeps_each_category_s_most_confident_row_and_ignores_padding():
    detr = _detr([(3, 0.4, (0, 0, 30, 30)), (3, 0.9, (150, 0, 300, 150)), (7, 0.5, (0, 150, 60, 300))])
    table = detr_table(detr)[0]
    assert table.shape == (22, 6) and detr.shape[-1] == DETR_WIDTH
    assert torch.allclose(table[2], torch.tensor([0.9, 0.5, 0.0, 1.0, 0.5, 0.25]))  # label 3 -> index 2
    assert torch.allclose(table[6], torch.tensor([0.5, 0.0, 0.5, 0.2, 1.0, 0.1]))
    assert table[[i for i in range(22) if i not in (2, 6)]].abs().sum() == 0  # label 23 rows are not detections


def test_the_ground_truth_table_scores_one_and_keeps_the_largest_instance():
    det = torch.zeros(1, 32, 8)
    det[0, 0] = torch.tensor([5, 0.1, 0.2, 0.5, 0.6, 0.08, 2.0, 1.5])  # largest first, as the env lists them
    det[0, 1] = torch.tensor([5, 0.7, 0.7, 0.8, 0.8, 0.01, 3.0, 2.9])
    table = ground_truth_table(det)[0]
    assert torch.allclose(table[4], torch.tensor([1.0, 0.1, 0.2, 0.5, 0.6, 0.08]))
    assert table.abs().sum() == pytest.approx(table[4].abs().sum().item())


def test_the_visible_ground_truth_table_leaves_out_the_instances_under_the_threshold():
    from agents.methods.recurrent import VISIBLE_FRACTION

    det = torch.zeros(1, 32, 8)
    det[0, 0] = torch.tensor([5, 0.1, 0.2, 0.5, 0.6, 10 / 128**2, 2.0, 1.5])  # 10 px of 128 x 128: visible
    det[0, 1] = torch.tensor([7, 0.7, 0.7, 0.8, 0.8, 9 / 128**2, 3.0, 2.9])  # 9 px: not
    table = ground_truth_table(det, VISIBLE_FRACTION)[0]
    assert table[4, 0] == 1.0 and table[6].abs().sum() == 0
    assert ground_truth_table(det)[0][6, 0] == 1.0  # gt-rows keeps it


@pytest.mark.parametrize("variant,rows", [("bc-rnn", "detr"), ("gt-rows", "detections"),
                                          ("gt-rows-visible", "detections")])
def test_the_registry_builds_both_variants_on_their_rows(variant, rows):
    from agents.methods.registry import build

    model = build("bc-rnn", variant)
    assert isinstance(model, RecurrentModel) and model.observations == (rows,)
    assert model.mlp[0].in_features == INPUT_DIM == 166


def test_a_rollout_in_one_pass_equals_stepping_with_the_state_zeroed_at_each_start():
    torch.manual_seed(0)
    model = RecurrentModel("detections", hidden=16)
    t, b = 5, 3
    det = torch.rand(t, b, 32, 8)
    det[..., 0] = torch.randint(0, 23, (t, b, 32)).float()
    obs = {"detections": det, "target": torch.randint(0, 22, (t, b))}
    prev = torch.nn.functional.one_hot(torch.randint(0, 6, (t, b)), 6).float()
    starts = torch.zeros(t, b, dtype=torch.bool)
    starts[0], starts[2, 1] = True, True  # the second column starts a new episode at step 2
    logits, value, _ = model.forward_sequence(obs, prev, model.initial_state(b), starts)
    hidden = model.initial_state(b)
    for i in range(t):
        keep = (~starts[i]).float()[None, :, None]
        hidden = (hidden[0] * keep, hidden[1])
        step_logits, step_value, hidden = model({k: v[i] for k, v in obs.items()}, prev[i], hidden)
        assert torch.allclose(step_logits, logits[i], atol=1e-6) and torch.allclose(step_value, value[i], atol=1e-6)


@pytest.mark.parametrize("variant", ["bc-rnn", "gt-rows"])
def test_bc_rnn_trains_by_dagger_only_and_evaluates(tiny_store, tmp_path, variant):
    import json

    from agents.train.run import train
    from tests.runs import tiny_args

    out = tmp_path / variant
    result = train(tiny_args(tiny_store, out, method="bc-rnn", variant=variant, episodes=None), progress=False)
    recipe = json.loads((out / "recipe.json").read_text())
    assert recipe["imitation"]["mode"] == "dagger" and recipe["a3c"]["episodes"] == 0  # the floor: no A3C
    assert (out / "best.pt").exists() and result is not None
