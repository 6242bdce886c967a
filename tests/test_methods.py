"""ORG, VTNet, the ``bc`` network, the registry and ModelAgent: shapes, counts and DETR-style model checks."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from acrg_bullet.task.references import RandomAgent
from agents.methods.agent import EncodeMemo, ModelAgent, obs_to_tensors
from agents.methods.attention import Transformer, sine_position_embedding
from agents.methods.base import NavigationModel, one_hot_actions
from agents.methods.complexity import PAPER_PARAMETERS, component_parameters
from agents.methods.org import ORGVisual, org_nodes
from agents.methods.policy import ActorCritic
from agents.methods.reactive import ReactiveModel, target_summary
from agents.methods.registry import METHODS, build, make_agent, variants
from agents.methods.vtnet import VTNetVisual, all_rows, merge_padding, top_per_label
from agents.perception.detect import DETR_PAD_ROW, NO_OBJECT

torch.set_num_threads(1)
NETWORKS = [("org", None), ("vtnet", None), ("vtnet", "vtnet-release"), ("vtnet", "vtnet-image"), ("bc", None)]


def make_obs(n: int, seed: int = 0, empty: bool = False) -> dict[str, np.ndarray]:
    """Random stored features of ``n`` states as the env serves them (float16, ``target`` int)."""
    rng = np.random.default_rng(seed)
    detr = np.repeat(DETR_PAD_ROW[None, None], n, 0).repeat(100, 1).copy()
    org = np.zeros((n, 22, 517), np.float32)
    for i in range(n if not empty else 0):
        k = rng.integers(1, 30)
        detr[i, :k, :256] = rng.standard_normal((k, 256))
        detr[i, :k, 256] = np.sort(rng.uniform(0.3, 1.0, k))[::-1]
        detr[i, :k, 257] = rng.integers(1, 23, k)
        xy = rng.uniform(0, 290, (k, 2))
        detr[i, :k, 260:262], detr[i, :k, 262:264] = xy, xy + rng.uniform(1, 10, (k, 2))
        present = rng.random(22) < 0.4
        org[i, present, :512] = rng.random((present.sum(), 512))
        org[i, present, 512:516] = detr[i, 0, 260:264]
        org[i, present, 516] = rng.uniform(0.3, 1.0, present.sum())
    return {"target": rng.integers(0, 22, n), "resnet": np.maximum(rng.standard_normal((n, 512, 7, 7)), 0),
            "detr": detr.astype(np.float16), "org": org.astype(np.float16), "rgb": np.zeros((n, 4, 4, 3), np.uint8)}


def tensors(obs: dict[str, np.ndarray]) -> dict[str, torch.Tensor]:
    return obs_to_tensors(obs, ("resnet", "detr", "org"))


@pytest.fixture(scope="module")
def models() -> dict[tuple[str, str | None], torch.nn.Module]:
    torch.manual_seed(0)
    return {key: build(*key).eval() for key in NETWORKS}


@pytest.mark.parametrize("key", NETWORKS, ids=lambda k: k[1] or k[0])
def test_output_shapes(models, key):
    model = models[key]
    obs, prev = tensors(make_obs(3)), one_hot_actions(torch.tensor([-1, 0, 5]))
    with torch.no_grad():
        x = model.visual(obs, prev)
        logits, value, (h, c) = model(obs, prev, model.initial_state(3))
    assert x.shape == (3, model.visual.output_dim)
    assert model.visual.output_dim == {"org": 3136, "vtnet": 3200, "bc": 540}[key[0]]
    assert logits.shape == (3, 6) and value.shape == (3, 1) and h.shape[1] == 3 and c.shape == h.shape


def test_policy_parameter_counts():
    count = lambda m: sum(p.numel() for p in m.parameters())  # noqa: E731
    assert count(ActorCritic(3200)) == 9_743_495
    assert count(ActorCritic(3136)) == 9_612_423


def test_components_beside_the_paper(models, capsys):
    """Every count the paper's complexity table gives is reproduced (thop's convention: attention not counted)."""
    ours = {m: component_parameters(models[(m, None)]) for m in ("org", "vtnet")}
    thop = {m: component_parameters(models[(m, None)], attention=False) for m in ("org", "vtnet")}
    with capsys.disabled():
        print("\ncomponent      ours (all params)   ours (thop)   paper")
        for m in ("org", "vtnet"):
            for part in ("transformer", "graph", "policy", "other", "all"):
                print(f"{m:5} {part:11} {ours[m][part]:>14,} {thop[m][part]:>12,} {PAPER_PARAMETERS[m][part]:>10,}")
    for m in ("org", "vtnet"):
        assert thop[m] == PAPER_PARAMETERS[m]
    assert ours["org"] == PAPER_PARAMETERS["org"]  # ORG has no attention
    assert ours["vtnet"]["transformer"] == 2_636_288  # 2 x 527,104 + 2 x 790,784 + 512 (decoder norm)
    assert component_parameters(models[("vtnet", "vtnet-release")])["transformer"] == 7_907_840


@pytest.mark.parametrize("key", NETWORKS, ids=lambda k: k[1] or k[0])
def test_batched_equals_one_by_one(models, key):
    model = models[key]
    obs, prev = tensors(make_obs(4, seed=1)), one_hot_actions(torch.tensor([-1, 2, 0, 5]))
    hidden = tuple(torch.randn_like(h) for h in model.initial_state(4))
    with torch.no_grad():
        logits, value, _ = model(obs, prev, hidden)
        for i in range(4):
            one = {k: v[i:i + 1] for k, v in obs.items()}
            li, vi, _ = model(one, prev[i:i + 1], tuple(h[:, i:i + 1] for h in hidden))
            torch.testing.assert_close(li, logits[i:i + 1], atol=1e-5, rtol=1e-4)
            torch.testing.assert_close(vi, value[i:i + 1], atol=1e-5, rtol=1e-4)


@pytest.mark.parametrize("key", NETWORKS, ids=lambda k: k[1] or k[0])
def test_eval_mode_deterministic(models, key):
    model = models[key]
    obs, prev = tensors(make_obs(2, seed=2)), one_hot_actions(torch.tensor([1, 3]))
    with torch.no_grad():
        a, b = model.visual(obs, prev), model.visual(obs, prev)
    assert torch.equal(a, b)


def test_dropout_acts_in_train_mode():
    model = VTNetVisual()
    obs, prev = tensors(make_obs(2, seed=2)), one_hot_actions(torch.tensor([1, 3]))
    with torch.no_grad():
        assert not torch.equal(model.train()(obs, prev), model(obs, prev))


@pytest.mark.parametrize("key", NETWORKS, ids=lambda k: k[1] or k[0])
def test_no_detection_in_view(models, key):
    model = models[key]
    obs = tensors(make_obs(2, seed=3, empty=True))
    assert (obs["detr"][..., 257] == NO_OBJECT).all() and not obs["org"].any()
    with torch.no_grad():
        logits, value, _ = model(obs, one_hot_actions(torch.tensor([-1, 4])), model.initial_state(2))
    assert torch.isfinite(logits).all() and torch.isfinite(value).all()
    assert not top_per_label(obs["detr"]).any()  # the "no object" row is zeroed too


@pytest.mark.parametrize("key", [("org", None), ("vtnet", None), ("bc", None)], ids=lambda k: k[0])
def test_forward_sequence_equals_steps(models, key):
    model = models[key]
    t, b = 5, 2
    obs = {k: v.reshape(t, b, *v.shape[1:]) for k, v in tensors(make_obs(t * b, seed=4)).items()}
    prev = one_hot_actions(torch.randint(-1, 6, (t, b), generator=torch.Generator().manual_seed(0)))
    starts = torch.zeros(t, b, dtype=torch.bool)
    starts[0, :], starts[3, 1] = True, True
    hidden = tuple(torch.randn_like(h) for h in model.initial_state(b))
    with torch.no_grad():
        logits, value, last = model.forward_sequence(obs, prev, hidden, starts)
        h = hidden
        for i in range(t):
            keep = (~starts[i]).float()[None, :, None]
            li, vi, h = model({k: v[i] for k, v in obs.items()}, prev[i], tuple(x * keep for x in h))
            torch.testing.assert_close(li, logits[i], atol=1e-5, rtol=1e-4)
            torch.testing.assert_close(vi, value[i], atol=1e-5, rtol=1e-4)
    for x, y in zip(h, last):
        torch.testing.assert_close(x, y, atol=1e-5, rtol=1e-4)


def test_top_per_label_matches_the_public_loop():
    """Against ``process_detr_input`` of the public VTNet code (with ``--detr-padding``, its default)."""
    rows = tensors(make_obs(3, seed=5))["detr"]
    rows[0, 5, 256] = 2.0  # a later row with the best score of its label
    got = top_per_label(rows).numpy()
    for i, feats in enumerate(rows.numpy()):
        want, ind = np.zeros_like(feats), 0
        for cate_id in range(22 + 2):
            index = feats[:, 257] == cate_id
            if index.sum() > 0:
                want[ind] = feats[index][feats[index, 256].argmax(0)]
                ind += 1
        want[want[:, 257] == 23] = 0
        np.testing.assert_array_equal(got[i], want)


def test_position_embedding():
    """The sine embedding VTNet's global descriptor adds (attention.py's, shared with ACRG's ``G_p``)."""
    p = sine_position_embedding(7, 256)
    assert p.shape == (1, 256, 7, 7) and p.abs().max() <= 1
    p = p[0]
    assert torch.unique(p.flatten(1).T, dim=0).shape[0] == 49  # every position distinct
    torch.testing.assert_close(p[0, 2, 5], torch.tensor(3.0).sin())  # y half first: row 3 (1-based)
    torch.testing.assert_close(p[128, 2, 5], torch.tensor(6.0).sin())  # then x: column 6


def test_vtnet_uses_the_shared_transformer(models):
    """VTNet's transformer and embedding are attention.py's, with the paper's and the release's settings."""
    for variant, heads, layers in (("vtnet", 4, 2), ("vtnet-release", 8, 6)):
        visual = models[("vtnet", None if variant == "vtnet" else variant)].visual
        t = visual.transformer
        assert type(t) is Transformer and len(t.encoder) == len(t.decoder) == layers
        assert t.encoder[0].self_attn.num_heads == t.decoder[0].multihead_attn.num_heads == heads
        assert t.encoder[0].linear1.out_features == 512 and t.encoder[0].dropout.p == 0.1
        assert torch.equal(visual.global_descriptor.position, sine_position_embedding(7, 256))
    uneven = Transformer(256, 4, 1, decoder_layers=3)
    assert len(uneven.encoder) == 1 and len(uneven.decoder) == 3
    assert component_parameters(models[("vtnet", "vtnet-image")]) == component_parameters(models[("vtnet", None)])


def test_vtnet_sees_the_frame_without_detections_only_in_vtnet_image(models):
    """The release's decoder input is zeros: with no detection rows its output ignores the frame; vtnet-image's not."""
    obs = tensors(make_obs(2, seed=4, empty=True))
    other = dict(obs, resnet=obs["resnet"].flip(0))  # the two states swap frames, nothing else
    prev = one_hot_actions(torch.tensor([0, 0]))
    with torch.no_grad():
        for variant, blind in ((None, True), ("vtnet-image", False)):
            visual = models[("vtnet", variant)].visual
            x, y = visual(obs, prev), visual(other, prev)
            assert torch.allclose(x[0], x[1], atol=1e-5) is blind  # the same empty rows: the frame alone differs
            assert torch.allclose(x, y, atol=1e-5) is blind


def test_target_inputs():
    obs = tensors(make_obs(3, seed=6))
    _, info = org_nodes(obs["org"], obs["target"])
    assert torch.equal(info[..., 5].argmax(1), obs["target"]) and info[..., 5].sum() == 3
    assert (info[..., :4] <= 1).all()  # boxes / 300
    summary = target_summary(obs["detr"], obs["target"])
    has = (obs["detr"][..., 257] == (obs["target"] + 1)[:, None]).any(1)
    assert torch.equal(summary[:, 0], has.float()) and (summary[~has] == 0).all()


def test_model_agent_act_batch_equals_act(models):
    model = models[("vtnet", None)]
    steps = [make_obs(2, seed=10 + s) for s in range(5)]
    starts = [np.array([True, True]), np.array([False, False]), np.array([False, True]),
              np.array([False, False]), np.array([True, False])]
    batched = ModelAgent(model)
    singles = [ModelAgent(model), ModelAgent(model)]
    for obs, start in zip(steps, starts):
        got = batched.act_batch(obs, start)
        want = []
        for i, agent in enumerate(singles):
            if start[i]:
                agent.reset()
            want.append(agent.act({k: v[i] for k, v in obs.items()}))
        assert got.dtype == np.int64 and got.tolist() == want


def test_model_agent_sampling_and_modes(models):
    model = models[("org", None)].train()
    try:
        obs, start = make_obs(3, seed=7), np.ones(3, bool)
        a = [ModelAgent(model, greedy=False, seed=s).act_batch(obs, start).tolist() for s in (1, 1)]
        assert a[0] == a[1] and model.training  # seeded draws; the model's mode restored
        with pytest.raises(ValueError, match="expected all true"):
            ModelAgent(model).act_batch(obs, np.array([True, False, True]))
        with pytest.raises(RuntimeError, match="reset"):
            ModelAgent(model).act({k: v[0] for k, v in obs.items()})
    finally:
        model.eval()


def test_obs_to_tensors():
    out = obs_to_tensors(make_obs(2), ("detr",))
    assert set(out) == {"target", "detr"} and out["detr"].dtype == torch.float32 and out["target"].dtype == torch.long
    with pytest.raises(KeyError, match="depth_map"):
        obs_to_tensors(make_obs(1), ("depth_map",))


def test_registry_names_and_errors():
    assert METHODS == ("random", "bc", "bc-rnn", "org", "vtnet", "acrg")
    assert variants("vtnet") == ["vtnet", "vtnet-release", "vtnet-image", "score-0.3"]
    with pytest.raises(ValueError, match="random, bc, bc-rnn, org, vtnet, acrg"):
        build("savn")
    with pytest.raises(ValueError, match="vtnet, vtnet-release"):
        build("vtnet", "vtnet-big")
    with pytest.raises(ValueError, match="make_agent"):
        build("random")
    assert isinstance(make_agent("random", seed=3), RandomAgent)
    assert isinstance(build("bc"), ReactiveModel) and isinstance(build("org"), NavigationModel)
    assert isinstance(build("org").visual, ORGVisual)


def test_registry_acrg():
    acrg = pytest.importorskip("agents.methods.acrg")
    assert variants("acrg")[0] == "acrg" and set(variants("acrg")) == set(acrg.VARIANTS)
    model = build("acrg")
    assert component_parameters(model)["policy"] == 9_743_495
    with pytest.raises(ValueError, match="acrg"):
        build("acrg", "no-such-variant")


@pytest.mark.parametrize("variant", [None, "vtnet-image"])
def test_vtnet_merged_padding_gives_the_same_output(models, variant):
    """The zero rows run as one token with a log-count bias: in eval mode the output is the 100-row one."""
    visual = models[("vtnet", variant)].visual.eval()
    obs = tensors(make_obs(4, seed=7))
    obs["detr"][3] = tensors(make_obs(1, seed=8, empty=True))["detr"][0]  # a state without detections
    prev = one_hot_actions(torch.tensor([0, 2, 4, 1]))
    kept = (top_per_label(obs["detr"])[..., 257] > 0).sum(1)
    rows, bias = merge_padding(top_per_label(obs["detr"]))
    assert rows.shape[1] == int(kept.max()) + 1 < 100 and kept[3] == 0
    assert torch.isclose(bias[3, 0].exp(), torch.tensor(100.0)) and torch.isinf(bias[3, 1:]).all()
    assert (bias[0, :kept[0]] == 0).all() and torch.isclose(bias[0, kept[0]].exp(), 100.0 - kept[0])
    with torch.no_grad():
        merged = visual(obs, prev)
        with all_rows(visual):
            full = visual(obs, prev)
    assert visual.merge_padding  # all_rows restores it
    assert torch.allclose(merged, full, atol=1e-5, rtol=1e-4)


def test_vtnet_merged_padding_trains_as_all_rows_without_dropout():
    """Train mode merges too: without dropout, the output and the gradients are the 100-row ones."""
    torch.manual_seed(0)
    visual = VTNetVisual(dropout=0.0).train()
    obs = tensors(make_obs(3, seed=9))
    prev = one_hot_actions(torch.tensor([0, 1, 2]))
    grads = []
    for merge in (True, False):
        visual.merge_padding = merge
        visual.zero_grad()
        out = visual(obs, prev)
        out.pow(2).mean().backward()
        grads.append((out.detach(), visual.transformer.encoder[0].linear1.weight.grad.clone()))
    assert torch.allclose(grads[0][0], grads[1][0], atol=1e-5, rtol=1e-4)
    assert torch.allclose(grads[0][1], grads[1][1], atol=1e-6, rtol=1e-3)


def test_model_agent_memo_gives_the_same_actions_and_forgets_z_when_the_weights_change(models):
    model = models[("vtnet", None)].eval()
    a, b = make_obs(2, seed=21), make_obs(2, seed=22)
    steps = [a, b, a, {k: v[::-1].copy() for k, v in a.items()}, b]  # states seen again, rows swapped too
    starts = [np.ones(2, bool)] + [np.zeros(2, bool)] * 4
    memo, plain = ModelAgent(model), ModelAgent(model, memo=False)
    for obs, start in zip(steps, starts):
        assert memo.act_batch(obs, start).tolist() == plain.act_batch(obs, start).tolist()
    assert (memo.memo.misses, memo.memo.hits) == (4, 6) and plain.memo is None
    p = model.visual.encoder_parameters()[0]
    try:
        with torch.no_grad():
            p.add_(0.5)  # an optimiser step in place: the memo must not serve the old Z
        fresh = ModelAgent(model, memo=False)
        for obs, start in zip(steps, starts):
            assert memo.act_batch(obs, start).tolist() == fresh.act_batch(obs, start).tolist()
        z = memo.memo(obs_to_tensors(a, model.observations))
        assert torch.allclose(z, model.visual.encode(obs_to_tensors(a, model.observations)), atol=1e-5)
    finally:
        with torch.no_grad():
            p.sub_(0.5)
    assert ModelAgent(models[("org", None)]).memo is None  # ORG tiles its action into the map: no Z to reuse
    small = EncodeMemo(model.visual, max_rows=2)
    small(obs_to_tensors(a, model.observations))
    small(obs_to_tensors(b, model.observations))  # full at 2 rows: emptied, then b's two rows stored
    assert small.misses == 4 and len(small._z) == 2


@pytest.mark.parametrize("method", ["org", "vtnet"])
def test_score_threshold_variants_drop_low_rows_and_leave_the_oracles_alone(method):
    """``score-0.3`` of ORG and VTNet reads a learned detector's rows under 0.3 as absent, as ACRG's does: on rows
    that score 1 (the oracle's) it is the default exactly; with low rows it is not; with only low rows it is the
    default on a state without detections."""
    obs = tensors(make_obs(4, seed=3))
    torch.manual_seed(0)
    threshold = build(method, "score-0.3").eval()
    torch.manual_seed(0)
    default = build(method).eval()
    prev = one_hot_actions(torch.tensor([-1, 0, 1, 2]))
    oracle = {k: v.clone() for k, v in obs.items()}
    oracle["detr"][..., 256] = torch.where(oracle["detr"][..., 257] == NO_OBJECT, 0.0, 1.0)
    oracle["org"][..., 516] = torch.where(oracle["org"].abs().sum(-1) > 0, 1.0, 0.0)
    with torch.no_grad():
        assert torch.equal(threshold.visual(oracle, prev), default.visual(oracle, prev))
        low = {k: v.clone() for k, v in obs.items()}
        low["detr"][..., 256] = torch.where(low["detr"][..., 257] == NO_OBJECT, 0.0, 0.1)
        low["org"][..., 516] = torch.where(low["org"].abs().sum(-1) > 0, 0.1, 0.0)
        empty = tensors(make_obs(4, seed=3, empty=True))
        empty["target"], empty["resnet"] = obs["target"], obs["resnet"]
        assert not torch.allclose(threshold.visual(low, prev), default.visual(low, prev))
        assert torch.allclose(threshold.visual(low, prev), default.visual(empty, prev), atol=1e-6)

