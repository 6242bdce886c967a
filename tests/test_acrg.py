"""ACRG (agents/methods/acrg.py): shapes, batching, determinism, the empty view, graph inputs, variants, counts."""

from __future__ import annotations

import pytest
import torch

from agents.methods.acrg import (
    VARIANT_ROWS,
    VARIANTS,
    ACRGVisual,
    build_acrg,
    component_parameters,
    graph_input,
    node_inputs,
    pretrains_attention,
    top_per_label,
)
from agents.methods.base import one_hot_actions
from agents.methods.complexity import PAPER_PARAMETERS
from agents.perception.detect import DETR_BOX, DETR_LABEL, DETR_PAD_ROW, DETR_SCORE, NO_OBJECT

torch.set_num_threads(1)


def fake_obs(batch: int, seed: int = 0, k: int = 12) -> dict[str, torch.Tensor]:
    """``batch`` states with ``k`` real DETR rows each (confidence descending), the rest padded; target detected."""
    g = torch.Generator().manual_seed(seed)
    detr = torch.tensor(DETR_PAD_ROW).repeat(batch, 100, 1)
    depth = torch.zeros(batch, 100, 2)
    detr[:, :k, :256] = torch.randn(batch, k, 256, generator=g)
    detr[:, :k, DETR_SCORE] = torch.sort(torch.rand(batch, k, generator=g), dim=1, descending=True).values
    labels = torch.randint(1, 23, (batch, k), generator=g).float()
    detr[:, :k, DETR_LABEL] = labels
    xy = torch.rand(batch, k, 2, generator=g) * 200
    detr[:, :k, DETR_BOX] = torch.cat([xy, xy + 1 + torch.rand(batch, k, 2, generator=g) * 99], dim=-1)
    depth[:, :k] = 0.5 + 4 * torch.rand(batch, k, 2, generator=g)
    # row 3's label: the target is in view (category 1 when nothing is)
    target = labels[:, 3].long() - 1 if k > 3 else torch.zeros(batch, dtype=torch.long)
    resnet = torch.rand(batch, 512, 7, 7, generator=g)
    return {"detr": detr, "detr_depth": depth, "target": target, "resnet": resnet}


def prev_actions(batch: int) -> torch.Tensor:
    return one_hot_actions(torch.arange(batch) % 7 - 1)  # -1 (first step) and 0..5


def test_output_shapes():
    model = build_acrg().eval()
    obs, a = fake_obs(3), prev_actions(3)
    assert model.visual(obs, a).shape == (3, 3200)
    logits, value, (h, c) = model(obs, a, model.initial_state(3))
    assert logits.shape == (3, 6) and value.shape == (3, 1) and h.shape == c.shape == (2, 3, 512)
    assert model.observations == ("resnet", "detr", "detr_depth")
    nodes = node_inputs(obs["detr"], obs["target"], obs["detr_depth"])
    f = obs["detr"][..., :256]
    z = model.visual.graph.relations(nodes)
    assert list(z) == ["ohrg", "atdrg"] and all(v.shape == (3, 100, 100) for v in z.values())  # Z_h, Z_d
    assert model.visual.graph(nodes, f).shape == (3, 100, 256)  # F
    assert model.visual.global_feature(obs["resnet"]).shape == (3, 49, 256)  # G_p
    assert model.visual(obs, a, skip_graph=True).shape == (3, 3200)


def test_pretraining_pass_skips_the_relations_but_sees_the_target():
    """The transformer pretraining's labels depend on the target, so its input must too (not the graphs)."""
    model = build_acrg().train()
    torch.manual_seed(0)
    obs, a = fake_obs(3), prev_actions(3)
    model.visual(obs, a, skip_graph=True).square().sum().backward()
    graphs = [p.grad for p in model.visual.graph.graphs.parameters()]
    assert all(g is None for g in graphs)  # Z_h, Z_d and the fusion are not run
    assert model.visual.graph.projection.weight.grad.abs().sum() > 0  # box, label, indicator enter here
    visual = model.visual.eval()
    other = dict(obs, target=(obs["target"] + 1) % 22)
    with torch.no_grad():
        assert not torch.allclose(visual(obs, a, skip_graph=True), visual(other, a, skip_graph=True))


@pytest.mark.parametrize("variant", ["acrg", "release"])
def test_batched_equals_one_at_a_time(variant):
    visual = build_acrg(variant).visual.eval()
    obs, a = fake_obs(4, seed=1), prev_actions(4)
    with torch.no_grad():
        batched = visual(obs, a)
        single = torch.cat([visual({k: v[i:i + 1] for k, v in obs.items()}, a[i:i + 1]) for i in range(4)])
    torch.testing.assert_close(batched, single, atol=1e-5, rtol=1e-5)


def test_eval_deterministic_and_dropout_in_train():
    visual = build_acrg().visual
    obs, a = fake_obs(2, seed=2), prev_actions(2)
    visual.eval()
    with torch.no_grad():
        assert torch.equal(visual(obs, a), visual(obs, a))
        visual.train()
        torch.manual_seed(0)
        assert not torch.equal(visual(obs, a), visual(obs, a))  # the transformer's dropout is on


def test_empty_view_is_finite_and_depthless():
    obs = fake_obs(2, seed=3, k=0)  # every row label 23
    assert bool((obs["detr"][..., DETR_LABEL] == NO_OBJECT).all())
    nodes = node_inputs(obs["detr"], obs["target"], obs["detr_depth"] + 1.0)  # even with nonzero pad depths
    assert all(float(v.abs().sum()) == 0 for v in nodes.values())  # null nodes are all zero (paper III-B)
    for variant in ("acrg", "release", "no-transformer", "simple-depth"):
        model = build_acrg(variant).eval()
        with torch.no_grad():
            logits, value, _ = model(obs, prev_actions(2), model.initial_state(2))
            out = model.visual(obs, prev_actions(2))
        assert torch.isfinite(out).all() and torch.isfinite(logits).all() and torch.isfinite(value).all(), variant


def test_only_the_target_row_carries_depth():
    obs = fake_obs(1, seed=4)
    detr, depth = obs["detr"], obs["detr_depth"]
    detr[0, 2, DETR_LABEL] = detr[0, 7, DETR_LABEL] = 5.0  # two detections of category 5 (target index 4) ...
    detr[0, [2, 7], DETR_SCORE] = torch.tensor([0.6, 0.9])  # ... the later one more confident
    others = [r for r in range(12) if r not in (2, 7)]
    detr[0, others, DETR_LABEL] = 1.0
    target = torch.tensor([4])
    nodes = node_inputs(detr, target, depth)
    X_d = graph_input(nodes, ("v1", "v2", "d", "s", "c"))
    assert X_d.shape == (1, 100, 5)
    d = X_d[0, :, 2]
    assert d[7] == depth[0, 7, 0] and d[7] > 0  # SARPN's predicted mean depth of the target's best row
    assert int((d != 0).sum()) == 1  # no other node, not even the other target-label row
    assert torch.equal(nodes["i"][0].nonzero().flatten(), torch.tensor([2, 7]))
    gt = node_inputs(detr, target, depth, ground_truth_depth=True)["d"][0]
    assert gt[7] == depth[0, 7, 1] and int((gt != 0).sum()) == 1
    multi = node_inputs(detr, target, depth, depth_all_nodes=True)["d"][0]
    assert torch.equal(multi[:12], depth[0, :12, 0]) and float(multi[12:].abs().sum()) == 0
    # X_h = [h1, h2, c, s]: pixels / 300, the confidence, the label / 22
    X_h = graph_input(nodes, ("h1", "h2", "c", "s"))[0, 7]
    box = detr[0, 7, DETR_BOX]
    torch.testing.assert_close(X_h, torch.stack([box[0] / 300, box[2] / 300, detr[0, 7, DETR_SCORE],
                                                 torch.tensor(5 / 22)]))
    # the target not detected: nobody gets a depth
    none = node_inputs(detr, torch.tensor([21]), depth)
    assert float(none["d"].abs().sum()) == 0 and float(none["i"].sum()) == 0


def test_top_per_label_keeps_the_best_row_per_label():
    obs = fake_obs(2, seed=5)
    detr, depth = top_per_label(obs["detr"], obs["detr_depth"])
    for b in range(2):
        labels = obs["detr"][b, :12, DETR_LABEL]
        distinct = sorted(set(labels.tolist()))
        kept = detr[b, :, DETR_LABEL]
        assert kept[:len(distinct)].tolist() == distinct and bool((kept[len(distinct):] == NO_OBJECT).all())
        for j, lab in enumerate(distinct):
            rows = (labels == lab).nonzero().flatten()
            best = rows[obs["detr"][b, rows, DETR_SCORE].argmax()]
            assert torch.equal(detr[b, j], obs["detr"][b, best])
            assert torch.equal(depth[b, j], obs["detr_depth"][b, best])


def test_label_order_sorts_the_slots_by_label_and_ignores_the_store_order():
    from agents.methods.acrg import by_label

    obs = fake_obs(2, seed=7)
    g = torch.Generator().manual_seed(1)
    for b in range(2):  # one row per label, so that the label order is the whole order
        obs["detr"][b, :12, DETR_LABEL] = (torch.randperm(22, generator=g)[:12] + 1).float()
    obs["target"] = obs["detr"][:, 3, DETR_LABEL].long() - 1
    detr, depth = by_label(obs["detr"], obs["detr_depth"])
    labels = detr[..., DETR_LABEL]
    assert bool((labels[:, 1:] >= labels[:, :-1]).all()) and bool((labels[:, 12:] == NO_OBJECT).all())
    model = build_acrg("label-order").eval()
    perm = torch.randperm(12, generator=torch.Generator().manual_seed(0))  # the real rows shuffled, padding after
    shuffled = dict(obs, detr=obs["detr"].clone(), detr_depth=obs["detr_depth"].clone())
    shuffled["detr"][:, :12], shuffled["detr_depth"][:, :12] = obs["detr"][:, perm], obs["detr_depth"][:, perm]
    assert torch.allclose(model.visual.encode(obs), model.visual.encode(shuffled), atol=1e-5)
    store_order = build_acrg().eval()  # the default reads the slots as stored: the shuffle changes Z
    assert not torch.allclose(store_order.visual.encode(obs), store_order.visual.encode(shuffled), atol=1e-5)


def test_score_threshold_reads_low_rows_as_padding_and_leaves_the_oracles_alone():
    from agents.methods.acrg import drop_below

    obs = fake_obs(2, seed=8)
    obs["detr"][..., DETR_SCORE] = torch.linspace(0.0, 1.0, obs["detr"].shape[1])
    detr, depth = drop_below(obs["detr"], obs["detr_depth"], 0.3)
    low = obs["detr"][..., DETR_SCORE] < 0.3
    assert bool((detr[low][:, DETR_LABEL] == NO_OBJECT).all()) and bool((depth[low] == 0).all())
    assert torch.equal(detr[~low], obs["detr"][~low]) and torch.equal(depth[~low], obs["detr_depth"][~low])
    torch.manual_seed(0)
    model = build_acrg("score-0.3").eval()
    torch.manual_seed(0)
    default = build_acrg().eval()
    oracle = dict(obs, detr=obs["detr"].clone())
    oracle["detr"][..., DETR_SCORE] = 1.0  # the oracle's rows: nothing dropped, the default's Z exactly
    assert torch.equal(model.visual.encode(oracle), default.visual.encode(oracle))
    assert not torch.allclose(model.visual.encode(obs), default.visual.encode(obs), atol=1e-5)


def test_unit_confidence_scores_the_kept_rows_1_and_leaves_padding_and_the_oracle_alone():
    from agents.methods.acrg import unit_confidence

    obs = fake_obs(2, seed=9)
    obs["detr"][..., DETR_SCORE] = torch.linspace(0.0, 1.0, obs["detr"].shape[1])
    obs["detr"][:, -5:, DETR_LABEL] = NO_OBJECT
    detr = unit_confidence(obs["detr"])
    real = obs["detr"][..., DETR_LABEL] != NO_OBJECT
    assert bool((detr[real][:, DETR_SCORE] == 1).all())
    assert torch.equal(detr[~real], obs["detr"][~real])
    others = [c for c in range(detr.shape[-1]) if c != DETR_SCORE]
    assert torch.equal(detr[..., others], obs["detr"][..., others])
    torch.manual_seed(0)
    model = build_acrg("score-0.3-c1").eval()
    torch.manual_seed(0)
    default = build_acrg().eval()
    oracle = dict(obs, detr=obs["detr"].clone())
    oracle["detr"][..., DETR_SCORE] = torch.where(real, 1.0, 0.0)  # the oracle's rows: the default's Z exactly
    assert torch.equal(model.visual.encode(oracle), default.visual.encode(oracle))


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_every_variant_builds_and_runs(variant):
    model = build_acrg(variant)
    obs, a = fake_obs(2, seed=6), prev_actions(2)
    logits, value, _ = model(obs, a, model.initial_state(2))
    out = model.visual(obs, a)
    assert out.shape == (2, 3200) and logits.shape == (2, 6) and torch.isfinite(out).all()
    assert variant in VARIANT_ROWS and isinstance(pretrains_attention(variant), bool)


def test_variant_options_reach_the_model():
    assert isinstance(build_acrg("acrg").visual, ACRGVisual)
    assert list(build_acrg("graphs-h-d-v").visual.graph.graphs) == ["h", "d", "v"]
    assert build_acrg("ohrg-only").visual.graph.fusion is None
    enc = build_acrg("heads4-layers4").visual.transformer
    assert len(enc.encoder) == len(enc.decoder) == 4 and enc.encoder[0].self_attn.num_heads == 4
    assert not pretrains_attention("no-pretrain") and pretrains_attention("acrg")
    with pytest.raises(ValueError, match="expected one of acrg, ohrg-only"):
        build_acrg("ohrg")


def test_component_parameters_beside_the_paper():
    model = build_acrg()
    ours, thop = component_parameters(model), component_parameters(model, attention=False)
    paper = PAPER_PARAMETERS["acrg"]
    print("\nACRG parameters   ours (all)  ours (thop rule)      paper")
    for key in ("transformer", "graph", "policy", "other", "all"):
        print(f"  {key:<12} {ours[key]:>12,} {thop[key]:>17,} {paper[key]:>10,}")
    assert ours["policy"] == thop["policy"] == paper["policy"] == 9_743_495
    assert ours["other"] == paper["other"] == 172_928  # global conv, output MLP, action embedding
    # the paper's thop leaves out nn.MultiheadAttention: 1 encoder + 1 decoder layer, FFN 512, final norm
    assert thop["transformer"] == paper["transformer"] == 528_896
    assert ours["transformer"] == 1_318_400
    # graph: the paper's column leaves out W_d (600; its ALL has it) and its fusion layer has 2, not 3
    assert ours["graph"] == 149_231 == paper["graph"] + 600 + 1
    assert thop["all"] == paper["all"] + 1 and ours["all"] == 11_384_054
    # the same rule gives the paper's VTNet transformer ("4 heads, 2 layers") from our layer stack
    vt = component_parameters(build_acrg("heads4-layers2"), attention=False)["transformer"]
    assert vt == PAPER_PARAMETERS["vtnet"]["transformer"] == 1_057_280


def test_forward_sequence_equals_stepping():
    model = build_acrg().eval()
    t, b = 3, 2
    steps = [fake_obs(b, seed=10 + i) for i in range(t)]
    actions = torch.stack([prev_actions(b).roll(i, 0) for i in range(t)])
    seq_obs = {k: torch.stack([s[k] for s in steps]) for k in steps[0]}
    with torch.no_grad():
        logits, value, hidden = model.forward_sequence(seq_obs, actions, model.initial_state(b))
        h = model.initial_state(b)
        for i in range(t):
            lg, v, h = model(steps[i], actions[i], h)
            torch.testing.assert_close(lg, logits[i], atol=1e-5, rtol=1e-5)
            torch.testing.assert_close(v, value[i], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(h[0], hidden[0], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(h[1], hidden[1], atol=1e-5, rtol=1e-5)


def test_only_the_coordinates_a_graph_names_enter_the_node_projection():
    from agents.methods.acrg import build_acrg

    def coordinates(variant: str) -> tuple[str, ...]:
        return build_acrg(variant).visual.graph.coordinates

    assert coordinates("acrg") == ("h1", "v1", "h2", "v2")  # both graphs: the release's projection
    assert coordinates("ohrg-only") == ("h1", "h2")  # no vertical coordinate reaches the transformer
    assert coordinates("atdrg-only") == ("v1", "v2")
    assert coordinates("release") == ("h1", "v1", "h2", "v2")  # the release's projection as it is
    assert build_acrg("ohrg-only").visual.graph.projection.in_features == 256 + 2 + 2
