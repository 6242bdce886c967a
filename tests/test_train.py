"""Training on a synthetic tiny feature store: every method trains, checkpoints round-trip, resume is exact.

The store is written like ``acrg-bench features`` writes it (same arrays, stamps and layout), but
without SARPN: the backbone maps are random, the oracle detector turns the caches' ground-truth
boxes into DETR and ORG rows (so the target's row is there to learn from), and depths are the
cache's ground truth. Torch runs on one thread (the machine's cores are shared).
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil

import numpy as np
import pytest
import torch

from acrg_bullet.data.features import store_folder
from acrg_bullet.data.presets import get_preset
from agents.config import TrainArgs
from agents.methods.agent import obs_to_tensors
from agents.methods.registry import build
from agents.perception.perception_checkpoint import CheckpointError
from agents.runtime.nan_guard import NonFiniteLoss
from agents.train import a3c as a3c_mod
from agents.train.a3c import SharedAdam, a3c_loss, gae
from agents.train.navigation_checkpoint import load_checkpoint, load_model
from agents.train.run import train
from tests.runs import tiny_args

TINY = get_preset("tiny")


# --- numerics ------------------------------------------------------------------------------------------
def _reference_episode(rewards, values, bootstrap, gamma, tau):
    """The public code's loop (SAVN a3c_loss) for one episode: returns and GAE, newest step first."""
    R, gae_t, next_v = bootstrap, 0.0, bootstrap
    rets, advs = [0.0] * len(rewards), [0.0] * len(rewards)
    for i in reversed(range(len(rewards))):
        R = gamma * R + rewards[i]
        delta = rewards[i] + gamma * next_v - values[i]
        gae_t = gae_t * gamma * tau + delta
        next_v = values[i]
        rets[i], advs[i] = R, gae_t
    return rets, advs


@pytest.mark.parametrize("tau", [1.0, 0.95])
def test_gae_matches_the_reference_loop(tau):
    rng = np.random.default_rng(0)
    t, k = 9, 5
    lengths = rng.integers(1, t + 1, k)
    valid = np.arange(t)[:, None] < lengths[None]
    rewards = rng.normal(size=(t, k)) * valid
    values = rng.normal(size=(t, k))
    bootstrap = rng.normal(size=k) * (rng.random(k) < 0.5)
    R, A = gae(*(torch.tensor(x, dtype=torch.float64) for x in (rewards, values, bootstrap)),
               torch.tensor(valid), 0.99, tau)
    for c in range(k):
        n = lengths[c]
        rets, advs = _reference_episode(rewards[:n, c], values[:n, c], bootstrap[c], 0.99, tau)
        np.testing.assert_allclose(R[:n, c].numpy(), rets, rtol=1e-12)
        np.testing.assert_allclose(A[:n, c].numpy(), advs, rtol=1e-12)
        assert not R[n:, c].any() and not A[n:, c].any()


def test_a3c_loss_is_the_public_codes_sum():
    rng = np.random.default_rng(1)
    t, k = 6, 3
    logits = torch.tensor(rng.normal(size=(t, k, 6)), requires_grad=True)
    values = torch.tensor(rng.normal(size=(t, k)), requires_grad=True)
    actions = torch.tensor(rng.integers(0, 6, (t, k)))
    rewards = torch.tensor(rng.normal(size=(t, k)))
    valid = torch.ones(t, k, dtype=torch.bool)
    loss, _ = a3c_loss(logits, values, actions, rewards, torch.zeros(k, dtype=torch.float64), valid,
                       0.99, 1.0, 0.01, 0.5)
    ref = 0.0
    for c in range(k):
        rets, advs = _reference_episode(rewards[:, c].tolist(), values[:, c].tolist(), 0.0, 0.99, 1.0)
        logp = torch.log_softmax(logits[:, c].double(), -1)
        ent = -(logp.exp() * logp).sum(-1)
        pol = sum(-logp[i, actions[i, c]] * advs[i] - 0.01 * ent[i] for i in range(t))
        val = sum(0.5 * (rets[i] - values[i, c]) ** 2 for i in range(t))
        ref = ref + (pol + 0.5 * val) / k
    assert torch.allclose(loss.double(), ref)


def test_shared_adam_is_amsgrad_with_eager_state():
    p = torch.nn.Parameter(torch.ones(3))
    opt = SharedAdam([p]).share_memory()
    assert opt.defaults["amsgrad"] and opt.defaults["eps"] == 1e-3 and opt.defaults["betas"] == (0.9, 0.999)
    assert opt.state[p]["exp_avg"].is_shared()
    p.grad = torch.ones(3)
    opt.step()
    assert float(opt.state[p]["step"]) == 1 and (p < 1).all()


def test_acting_step_equals_the_models_forward(tiny_store):
    from agents.methods.agent import obs_to_tensors
    from agents.methods.base import one_hot_actions
    from agents.methods.registry import build
    from agents.train.rollout import LockstepEnvs, act_step, stack

    model = build("org").eval()
    envs = LockstepEnvs(2, model.observations, preset="tiny", data_dir=str(tiny_store))
    first, second = envs.sample_episodes(0)
    obs = envs.reset([first, second])
    envs.envs[0].step(0)  # the second env shares the rooms, not the episode state
    assert envs.envs[1].state_index == envs.envs[1].room_cache.graph.index(second.start)
    x = obs_to_tensors(stack(obs, model.observations), model.observations)
    prev = one_hot_actions(torch.tensor([-1, 2]))
    hidden = tuple(torch.randn_like(h) for h in model.initial_state(2))
    with torch.no_grad():
        want, got = model(x, prev, hidden), act_step(model, x, prev, hidden)
    for a, b in zip([want[0], want[1], *want[2]], [got[0], got[1], *got[2]]):
        torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-5)
    envs.close()


def test_the_chunked_learning_pass_equals_one_pass():
    from agents.methods.base import one_hot_actions
    from agents.methods.registry import build
    from agents.train.rollout import sequence_forward

    model = build("acrg").eval()  # no dropout: both passes see the same network
    g = torch.Generator().manual_seed(0)
    valid = torch.tensor([[True, True], [True, False], [True, False]])
    n = int(valid.sum())
    detr = torch.zeros(n, 100, 264)
    detr[..., 257] = 23
    detr[:, :3, 257] = torch.tensor([3.0, 7.0, 3.0])
    detr[:, :3, 260:] = torch.tensor([10.0, 20.0, 100.0, 200.0])
    obs = {"target": torch.tensor([2, 2, 6, 2]), "resnet": torch.randn(n, 512, 7, 7, generator=g), "detr": detr,
           "detr_depth": torch.rand(n, 100, 2, generator=g)}
    prev = one_hot_actions(torch.tensor([[-1, -1], [0, -1], [1, -1]]))
    grads = []
    for chunk in (0, 2):
        model.zero_grad()
        logits, values = sequence_forward(model, obs, prev, valid, chunk)
        (logits[valid].logsumexp(-1).sum() + values[valid].sum()).backward()
        grads.append({k: p.grad.clone() for k, p in model.named_parameters() if p.grad is not None})
    assert grads[0].keys() == grads[1].keys()
    for k in grads[0]:
        torch.testing.assert_close(grads[0][k], grads[1][k], rtol=1e-4, atol=1e-6)


# --- training -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("method", ["bc", "org", "vtnet", "acrg"])
def test_each_method_trains_a_few_seconds(tiny_store, tmp_path, method):
    episodes = None if method == "bc" else 4  # bc: the preset's 0 A3C episodes
    result = train(tiny_args(tiny_store, tmp_path / method, method=method, episodes=episodes), progress=False)
    ck = load_checkpoint(tmp_path / method / "last.pt", {"method": method, "variant": method}, "tiny")
    assert ck["stage"] == "a3c" and math.isfinite(result["best"]["success"])
    rows = (tmp_path / method / "log.csv").read_text().splitlines()
    losses = [float(r.split(",")[3]) for r in rows[1:] if ",loss," in r]
    assert losses and all(math.isfinite(v) for v in losses)
    if method == "bc":  # DAgger only
        assert result["episodes"] == 0 and any(r.startswith("imitation-dagger") for r in rows)
    else:
        assert result["episodes"] == 4 and result["frames"] > 0
    if method in ("vtnet", "acrg"):  # attention pretraining ran; its parameters get the smaller rate
        assert ck["pretrained"] and all(n.startswith("visual.") for n in ck["pretrained"])
        # ACRG skips its relation graphs (Eqs. 1-4); only the node projection after them is pretrained
        assert not any(n.startswith(("visual.graph.graphs.", "visual.graph.fusion")) for n in ck["pretrained"])
        assert (method == "acrg") == any(n.startswith("visual.graph.projection") for n in ck["pretrained"])
        groups = {g["lr"] for g in ck["optimizer"]["param_groups"]}
        assert groups == {1e-4, 1e-5}
    model, _ = load_model(tmp_path / method / "best.pt")
    state = torch.load(tmp_path / method / "best.pt", weights_only=False)["state"]
    assert all(torch.equal(v, state[k]) for k, v in model.state_dict().items())  # round trip


def test_resume_continues_exactly_with_one_worker(tiny_store, tmp_path):
    full = train(tiny_args(tiny_store, tmp_path / "full", method="org", episodes=6), progress=False)
    args = tiny_args(tiny_store, tmp_path / "cut", method="org", episodes=6)
    assert train(args, progress=False, stop_after=3) is None  # killed after rollout 3; last.pt after rollout 2
    ck = load_checkpoint(tmp_path / "cut" / "last.pt")
    assert ck["counters"]["episodes"] == 4 and ck["counters"]["rollouts"] == 2
    resumed = train(dataclasses.replace(args, resume=True), progress=False)
    keys = ("episodes", "frames", "updates", "rollouts")
    assert {k: resumed[k] for k in keys} == {k: full[k] for k in keys}
    a = torch.load(tmp_path / "full" / "last.pt", weights_only=False)
    b = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)
    assert all(torch.equal(a["state"][k], b["state"][k]) for k in a["state"])


def test_two_hogwild_workers_train(tiny_store, tmp_path):
    result = train(tiny_args(tiny_store, tmp_path / "hog", method="bc", imitation="none", episodes=4, workers=2),
                   progress=False)
    assert result["episodes"] == 4 and result["updates"] == 4  # one optimiser step per episode


def test_a_checkpoint_of_another_run_is_refused(tiny_store, tmp_path):
    train(tiny_args(tiny_store, tmp_path / "bc", method="bc"), progress=False)
    with pytest.raises(ValueError, match="already holds a run"):
        train(tiny_args(tiny_store, tmp_path / "bc", method="bc"), progress=False)
    with pytest.raises(CheckpointError, match="made for method 'bc'.*expected method 'org'"):
        train(tiny_args(tiny_store, tmp_path / "bc", method="org", resume=True), progress=False)
    shutil.copytree(tmp_path / "bc", tmp_path / "other")
    ck = torch.load(tmp_path / "other" / "last.pt", weights_only=False)
    ck["preset"] = "mini"
    torch.save(ck, tmp_path / "other" / "last.pt")
    with pytest.raises(CheckpointError, match="trained on preset 'mini', expected 'tiny'"):
        train(tiny_args(tiny_store, tmp_path / "other", method="bc", resume=True), progress=False)


def test_a_nan_loss_stops_and_keeps_the_last_good_checkpoint(tiny_store, tmp_path, monkeypatch):
    real, calls = a3c_mod.a3c_loss, []

    def poisoned(*a, **kw):
        loss, terms = real(*a, **kw)
        calls.append(1)
        # one loss per episode: the 5th is the third rollout's first (2 envs), after 4 good episodes
        return (loss * float("nan"), terms) if len(calls) >= 5 else (loss, terms)

    monkeypatch.setattr(a3c_mod, "a3c_loss", poisoned)
    args = tiny_args(tiny_store, tmp_path / "nan", method="bc", imitation="none", episodes=8)
    with pytest.raises(NonFiniteLoss, match="last good checkpoint"):
        train(args, progress=False)
    ck = load_checkpoint(tmp_path / "nan" / "last.pt")
    assert ck["counters"]["episodes"] == 4
    assert all(torch.isfinite(v).all() for v in ck["state"].values())


def test_bad_input_names_the_valid_choices_and_the_features_command(tiny_store, tmp_path):
    with pytest.raises(ValueError, match="unknown method 'acgr'; expected one of random, bc, bc-rnn, org"):
        train(tiny_args(tiny_store, tmp_path / "x", method="acgr"), progress=False)
    with pytest.raises(ValueError, match="unknown variant 'nope' of method 'acrg'; expected one of acrg, ohrg"):
        train(tiny_args(tiny_store, tmp_path / "x", variant="nope"), progress=False)
    with pytest.raises(ValueError, match="acrg-bench features --preset tiny --detector missing"):
        train(tiny_args(tiny_store, tmp_path / "x", features="missing"), progress=False)
    result = train(tiny_args(tiny_store, tmp_path / "random", method="random"), progress=False)
    assert result["trained"] is False and not (tmp_path / "random" / "last.pt").exists()


def test_stale_features_give_the_command_that_rebuilds_them(tiny_store, tmp_path):
    stale = tmp_path / "data"
    shutil.copytree(tiny_store, stale, copy_function=os.link)  # hard links: the shared store (236 MB) is only read
    meta = store_folder(stale / "tiny", "oracle", "Bathroom_01") / "meta.json"
    text = meta.read_text()
    meta.unlink()  # a file of its own, so that the shared store's meta.json stays as it is
    meta.write_text(text.replace('"cache": "', '"cache": "0'))
    with pytest.raises(ValueError, match="stamp 'cache'.*acrg-bench features --preset tiny --detector oracle"):
        train(tiny_args(stale, tmp_path / "x"), progress=False)


def test_the_train_command(tiny_store, tmp_path, capsys):
    from acrg_bullet.cli import main

    with pytest.raises(SystemExit):
        main(["train", "--help"])
    assert "ohrg-only" in capsys.readouterr().out  # every variant is listed in --help
    argv = ["train", "--preset", "tiny", "--data-dir", str(tiny_store), "--out", str(tmp_path / "r")]
    assert main(argv + ["--method", "acrg", "--variant", "nope"]) == 2
    assert "unknown variant 'nope' of method 'acrg'" in capsys.readouterr().err
    assert main(argv + ["--method", "random"]) == 0
    assert '"trained": false' in capsys.readouterr().out


def test_attention_then_dagger_then_a3c_within_a_time_limit(tiny_store, tmp_path):
    from agents.train.curves import plot_curves, read_run, summary_rows

    out = tmp_path / "both"
    result = train(tiny_args(tiny_store, out, imitation="attention+dagger", episodes=8, imitation_epochs=2,
                             time_limit=1e-6), progress=False)
    assert result["episodes"] == 0  # the limit cut imitation: no A3C rollout, no second validation
    groups = [r.split(",")[0] for r in (out / "log.csv").read_text().splitlines()[1:]]
    epochs = {r.split(",")[1] for r in (out / "log.csv").read_text().splitlines()[1:] if r.startswith("imitation-")}
    # the limit ends the attention stage after the epoch that crossed it; DAgger is skipped
    assert "imitation-attention" in groups and "imitation-dagger" not in groups and epochs == {"1"}
    assert groups.index("imitation-attention") < groups.index("val")
    ck = load_checkpoint(out / "last.pt")
    assert ck["stage"] == "a3c" and ck["pretrained"] and ck["counters"]["wall"] > 0
    run = read_run(out)
    assert run.val.episode == [0] and all(w > 0 for w in run.val.wall) and run.imitation_seconds > 0
    assert summary_rows([run])[0]["validations"] == 1
    assert plot_curves([run], tmp_path / "curves.png").stat().st_size > 10_000
    # a DAgger cut after round 1 of 2, validated: that round's val row starts the curves, and resume finds it done
    dag = tmp_path / "dagger"
    kw = dict(imitation="dagger", dagger_val=1, episodes=8, time_limit=1e-6)
    assert train(tiny_args(tiny_store, dag, **kw), progress=False)["episodes"] == 0
    rows = (dag / "log.csv").read_text().splitlines()[1:]
    assert {r.split(",")[1] for r in rows if r.startswith("imitation-dagger")} == {"1"}
    assert read_run(dag).val.episode == [0]
    assert train(tiny_args(tiny_store, dag, resume=True, **kw), progress=False)["episodes"] == 0
    assert (dag / "log.csv").read_text().splitlines()[1:] == rows  # nothing ran again
    # without imitation, A3C runs until a rollout crosses the limit
    a3c = train(tiny_args(tiny_store, tmp_path / "a3c", imitation="none", episodes=8, time_limit=1e-6),
                progress=False)
    assert a3c["episodes"] == 2  # the first rollout (2 envs) crossed the limit; the other 3 never ran
    assert read_run(tmp_path / "a3c").val.episode == [0, 2]


@pytest.mark.parametrize("stop_after,stage", [(1, "attention"), (2, "dagger")])
def test_resume_across_the_imitation_stages_is_exact(tiny_store, tmp_path, stop_after, stage):
    # the pretrained parameters at their own DAgger rate: a resumed DAgger must rebuild the same two groups
    kw = dict(imitation="attention+dagger", episodes=2, dagger_lr_pretrained=3e-5 if stage == "dagger" else 0.0)
    train(tiny_args(tiny_store, tmp_path / "full", **kw), progress=False)
    args = tiny_args(tiny_store, tmp_path / "cut", **kw)
    assert train(args, progress=False, stop_after=stop_after) is None  # killed after the attention epoch / round 1
    assert load_checkpoint(tmp_path / "cut" / "last.pt")["stage"] == stage
    train(dataclasses.replace(args, resume=True), progress=False)
    a = torch.load(tmp_path / "full" / "last.pt", weights_only=False)
    b = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)
    assert a["pretrained"] == b["pretrained"]
    assert all(torch.equal(a["state"][k], b["state"][k]) for k in a["state"])


def test_a_val_subset_is_spread_over_the_episode_file(tiny_store, tmp_path):
    from agents.train.run import Validator

    full = Validator(tiny_args(tiny_store, tmp_path, method="org", val_episodes=None), "org", ("resnet",))
    every = [e.episode_id for e in full.envs.base.episodes]
    full.close()
    part = Validator(tiny_args(tiny_store, tmp_path, method="org", val_episodes=2), "org", ("resnet",))
    try:
        assert [e.episode_id for e in part.envs.envs[0].episodes] == [every[0], every[-1]]
        assert all(env.episodes is part.envs.envs[0].episodes for env in part.envs.envs)
    finally:
        part.close()


def test_dagger_trained_parameters_take_the_pretrained_rate_in_a3c(tiny_store, tmp_path):
    train(tiny_args(tiny_store, tmp_path / "d", method="org", imitation="dagger", episodes=2), progress=False)
    ck = load_checkpoint(tmp_path / "d" / "last.pt")
    assert any(n.startswith("policy.lstm") for n in ck["pretrained"]) and any(n.startswith("visual.")
                                                                               for n in ck["pretrained"])
    assert not any(n.startswith("policy.critic") for n in ck["pretrained"])  # DAgger trains no value
    assert {g["lr"] for g in ck["optimizer"]["param_groups"]} == {1e-4, 1e-5}


def test_auto_imitation_is_the_papers_recipe_plus_the_presets_warm_start():
    from agents.recipe import imitation_mode

    assert imitation_mode("acrg", "acrg", "auto") == "attention" and imitation_mode("org", "org", "auto") == "none"
    assert imitation_mode("acrg", "acrg", "auto", True) == "attention+dagger"
    assert imitation_mode("acrg", "no-pretrain", "auto", True) == "none"  # no warm start of any kind
    assert imitation_mode("org", "org", "auto", True) == "dagger" and imitation_mode("bc", "bc", "auto") == "dagger"
    with pytest.raises(ValueError, match="no attention block"):
        imitation_mode("org", "org", "attention+dagger")


def test_the_recipe_takes_the_presets_then_the_methods_values_and_flags_win():
    from acrg_bullet.data.presets import PRESETS
    from agents.config import scale_fields, tables
    from agents.recipe import preset_settings, resolve_recipe

    scaled = {f.name for f in dataclasses.fields(TrainArgs) if f.default is None and f.name not in
              ("variant", "data_dir", "out", "rooms", "val_max_steps", "ray_address", "continue_from")}
    assert scale_fields() == scaled
    for preset in PRESETS:  # every preset sets every scale field, and the recipe leaves none unset
        assert set(preset_settings(preset, "acrg")) == scaled, preset
        flat = resolve_recipe(TrainArgs(preset=preset)).flat()
        assert all(flat[k] is not None for k in scaled), preset
    mini = tables()["preset"]["mini"]["train"]
    for method in ("bc", "org", "vtnet", "acrg"):  # the method's table replaces the preset's values
        got = resolve_recipe(TrainArgs(method=method, preset="mini")).flat()
        assert all(got[k] == v for k, v in mini[method].items() if k != "extends")
    r = resolve_recipe(TrainArgs(method="org", preset="mini", dagger_rounds=2))
    assert r.dagger.rounds == 2  # flags win
    assert r.train_args().dagger_rounds == 2 and r.flat()["dagger_val"] is True  # switches are real bools
    tiny = tables()["preset"]["tiny"]["train"]
    assert not any(isinstance(v, dict) for v in tiny.values())  # no method tables: the preset's values for all
    assert resolve_recipe(TrainArgs(method="vtnet", preset="tiny")).dagger.episodes == tiny["dagger_episodes"]
    for method in ("vtnet", "acrg"):  # VTNet's mini recipe, and ACRG's built on it
        r = resolve_recipe(TrainArgs(method=method, preset="mini")).flat()
        assert (r["dagger_done_weight"], r["dagger_lr_pretrained"], r["dagger_rounds"], r["time_limit"]) == \
            (3.0, 3e-5, 5, 60)
        assert (r["dagger_frozen_encoder"], r["dagger_episodes"], r["dagger_epochs"]) == (True, 1024, 2)
        assert r["imitation_graph_epochs"] == (2 if method == "acrg" else 0)
    assert resolve_recipe(TrainArgs(method="org", preset="mini")).dagger.lr_pretrained == 0.0  # nothing pretrained
    for preset in PRESETS:  # the reactive floor: no A3C on any preset
        assert resolve_recipe(TrainArgs(method="bc", preset=preset)).a3c.episodes == 0


def test_each_dagger_round_is_validated_and_may_become_best(tiny_store, tmp_path):
    out = tmp_path / "dv"
    result = train(tiny_args(tiny_store, out, method="org", imitation="dagger", episodes=2, dagger_val=1),
                   progress=False)
    rows = [r.split(",") for r in (out / "log.csv").read_text().splitlines()[1:]]
    per_round = [int(r[1]) for r in rows if r[0] == "imitation-dagger" and r[2] == "val_success"]
    assert per_round == [1, 2]
    val_steps = [int(r[1]) for r in rows if r[0] == "val" and r[2] == "success"]
    assert val_steps == [0, 2]  # the last round stands for episode 0: A3C does not validate it again
    from agents.train.curves import plot_curves, read_run

    run = read_run(out)  # the rounds' validations are a curve of their own, against wall time
    assert run.dagger.episode == [1, 2] and len(run.dagger.values["success"]) == 2 and run.dagger.wall[0] > 0
    assert plot_curves([run], tmp_path / "c.png", "x " * 200).stat().st_size > 10_000
    best = torch.load(out / "best.pt", weights_only=False)
    assert best["best"] == result["best"] and math.isfinite(result["best"]["success"])
    assert best["optimizer"] is None and best["imitation"] is None  # evaluation weights, not a resume point
    assert (out / "best.pt").stat().st_size < 0.5 * (out / "last.pt").stat().st_size
    if "dagger_round" in result["best"]:  # a DAgger round won: best.pt holds that round's weights
        assert best["stage"] == "dagger"


def test_the_critic_warmup_moves_the_critic_alone(tiny_store, tmp_path):
    from agents.recipe import resolve_recipe
    from agents.train.a3c import A3CWorker, critic_names

    args = resolve_recipe(tiny_args(tiny_store, tmp_path, method="org", critic_warmup=2)).train_args()
    worker = A3CWorker(args)
    try:
        warm = worker.run_rollout(None, 0).gradients[0]  # episodes 0-1: within the warm-up
        after = worker.run_rollout(None, 1).gradients[0]  # episodes 2-3: past it
    finally:
        worker.close()
    critic = critic_names(worker.model)
    assert set(warm) == critic and critic < set(after)
    assert all(n.startswith("policy.critic.") for n in critic)


def test_dagger_action_dropout_hides_the_previous_action(tiny_store, tmp_path):
    torch.manual_seed(0)
    init = build("org").visual.embed_action.weight.detach().clone()  # what train() builds under seed 0
    train(tiny_args(tiny_store, tmp_path / "a", method="org", imitation="dagger", episodes=0,
                    dagger_action_dropout=1.0), progress=False)
    state = torch.load(tmp_path / "a" / "last.pt", weights_only=False)["state"]
    # every previous action hidden: the action embedding's weight never gets a gradient (weight decay aside)
    torch.testing.assert_close(state["visual.embed_action.weight"], init, rtol=1e-4, atol=1e-6)
    train(tiny_args(tiny_store, tmp_path / "b", method="org", imitation="dagger", episodes=0), progress=False)
    shown = torch.load(tmp_path / "b" / "last.pt", weights_only=False)["state"]["visual.embed_action.weight"]
    assert (shown - init).abs().max() > 1e-4  # shown, the previous action is learned from


def test_a_run_on_another_feature_store_gets_its_own_folder(tmp_path):
    from agents.train.run import train_folder

    base = dict(method="acrg", preset="tiny", data_dir=str(tmp_path))
    assert train_folder(TrainArgs(**base)).name == "acrg-s0"
    assert train_folder(TrainArgs(**base, features="detr", seed=2)).name == "acrg-detr-s2"
    noisy = TrainArgs(**base, variant="ohrg-only", features="oracle-noisy")
    assert train_folder(noisy).name == "acrg-ohrg-only-oracle-noisy-s0"


def test_dagger_done_weight_scales_the_done_labels_only():
    import torch.nn.functional as F

    from agents.train.dagger import done_weighted

    assert done_weighted(1.0, torch.device("cpu")) is None  # the plain cross-entropy, as before the option
    w = done_weighted(4.0, torch.device("cpu"))
    assert w.tolist() == [1.0, 1.0, 1.0, 1.0, 1.0, 4.0]
    logits, y = torch.randn(7, 6), torch.tensor([0, 5, 5, 1, 2, 3, 4])
    per = F.cross_entropy(logits, y, reduction="none")
    expect = (per * torch.where(y == 5, 4.0, 1.0)).sum() / (5 + 2 * 4.0)
    torch.testing.assert_close(F.cross_entropy(logits, y, weight=w), expect)
    with pytest.raises(ValueError, match="dagger_done_weight"):
        done_weighted(0.0, torch.device("cpu"))


def test_dagger_min_updates_adds_whole_epochs_to_small_rounds(tiny_store, tmp_path):
    from agents.train.dagger import dagger_epochs

    lengths = np.array([8, 8, 8, 8, 8, 8, 8, 8])  # 64 steps: 2 batches of 32 steps an epoch
    at = lambda **kw: dagger_epochs(lengths, TrainArgs(imitation_batch=32, dagger_epochs=1, **kw))  # noqa: E731
    assert at() == 1 and at(dagger_min_updates=2) == 1  # off, or already met: the round as before
    assert at(dagger_min_updates=3) == 2 and at(dagger_min_updates=7) == 4  # whole epochs, rounded up
    with pytest.raises(ValueError, match="dagger_min_updates"):
        at(dagger_min_updates=-1)
    train(tiny_args(tiny_store, tmp_path, method="org", imitation="dagger", episodes=0, dagger_min_updates=50),
          progress=False)
    rows = [r.split(",") for r in (tmp_path / "log.csv").read_text().splitlines()[1:]]
    epochs = [float(r[3]) for r in rows if r[0] == "imitation-dagger" and r[2] == "epochs"]
    assert len(epochs) == 2 and min(epochs) > 1  # tiny's dagger_epochs is 1: the minimum added epochs


@pytest.mark.parametrize("method", ["vtnet", "acrg"])
def test_stored_encodings_equal_the_encoder_and_act_the_same(tiny_store, method):
    """Z does not depend on which states asked first or with which others; acting from it is acting from obs."""
    from agents.train.encodings import EncodingCache
    from agents.train.rollout import LockstepEnvs, collect

    torch.manual_seed(0)
    model = build(method)
    envs = LockstepEnvs(2, model.observations, preset="tiny", data_dir=str(tiny_store))
    room = next(iter(envs.base.rooms))
    states = np.array([19, 1, 0, 19])
    cpu = torch.device("cpu")
    a, b = EncodingCache(model.visual, envs, cpu), EncodingCache(model.visual, envs, cpu)
    za = a.get(room, 2, states)
    zb = torch.cat([b.get(room, 2, [s]) for s in states[::-1]]).flip(0)  # another order of first use
    assert torch.equal(za, zb) and za.shape == (4, model.visual.encoding_dim) and torch.equal(za[0], za[3])
    assert a.computed == 3 and model.training  # each state once; the model's mode is left as it was
    with torch.no_grad():
        want = model.eval().visual.encode(obs_to_tensors(envs.observe(room, 2, states), model.observations))
    torch.testing.assert_close(za, want, rtol=1e-5, atol=1e-5)
    eps = envs.sample_episodes(3)
    plain = collect(model, envs, eps, torch.Generator().manual_seed(1), greedy=True)
    stored = collect(model, envs, eps, torch.Generator().manual_seed(1), greedy=True, encodings=a)
    assert np.array_equal(plain.actions, stored.actions) and np.array_equal(plain.states, stored.states)
    envs.close()


def test_dagger_with_a_frozen_encoder_trains_only_what_follows_it(tiny_store, tmp_path):
    kw = dict(imitation="attention+dagger", episodes=0, dagger_frozen_encoder=1)
    train(tiny_args(tiny_store, tmp_path / "attn", **{**kw, "dagger_rounds": 0}), progress=False)
    train(tiny_args(tiny_store, tmp_path / "both", **kw), progress=False)
    before = torch.load(tmp_path / "attn" / "last.pt", weights_only=False)["state"]
    after = torch.load(tmp_path / "both" / "last.pt", weights_only=False)["state"]
    moved = {k for k in before if not torch.equal(before[k], after[k])}
    assert moved and all(k.startswith(("policy.", "visual.embed_action.")) for k in moved)
    assert any(k.startswith("policy.lstm") for k in moved)
    rows = [r.split(",") for r in (tmp_path / "both" / "log.csv").read_text().splitlines()[1:]]
    assert any(r[2] == "encoded_states" and float(r[3]) > 0 for r in rows)
    # the resume starts with an empty store of Z and continues exactly (Z is computed per fixed block)
    cut = tiny_args(tiny_store, tmp_path / "cut", **kw)
    assert train(cut, progress=False, stop_after=2) is None  # killed after a DAgger round
    train(dataclasses.replace(cut, resume=True), progress=False)
    resumed = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)["state"]
    assert all(torch.equal(after[k], resumed[k]) for k in after)
    with pytest.raises(TypeError, match="frozen-encoder"):
        train(tiny_args(tiny_store, tmp_path / "org", method="org", imitation="dagger", episodes=0,
                        dagger_frozen_encoder=1), progress=False)


def test_graph_epochs_pretrain_acrgs_graph_before_it_is_frozen(tiny_store, tmp_path):
    """The paper's pretraining skips Eqs. (1)-(4); a frozen-encoder DAgger would then keep the graph random."""
    kw = dict(imitation="attention", episodes=0, imitation_epochs=2)
    train(tiny_args(tiny_store, tmp_path / "g1", imitation_graph_epochs=1, **kw), progress=False)
    ck = load_checkpoint(tmp_path / "g1" / "last.pt", {"method": "acrg", "variant": "acrg"}, "tiny")
    assert any(n.startswith("visual.graph.graphs.ohrg.") for n in ck["pretrained"])
    assert any(n.startswith("visual.graph.fusion") for n in ck["pretrained"])
    rows = [r.split(",") for r in (tmp_path / "g1" / "log.csv").read_text().splitlines()[1:]]
    assert [float(r[3]) for r in rows if r[0] == "imitation-attention" and r[2] == "graph"] == [0.0, 1.0]
    train(tiny_args(tiny_store, tmp_path / "g5", imitation_graph_epochs=5, **kw), progress=False)  # all of them
    rows = [r.split(",") for r in (tmp_path / "g5" / "log.csv").read_text().splitlines()[1:]]
    assert [float(r[3]) for r in rows if r[0] == "imitation-attention" and r[2] == "graph"] == [1.0, 1.0]
    with pytest.raises(ValueError, match="imitation_graph_epochs=1: only ACRG has a graph"):
        train(tiny_args(tiny_store, tmp_path / "bad", **{**kw, "method": "vtnet", "imitation_graph_epochs": 1}),
              progress=False)


def test_variants_without_pretraining_get_no_warm_start_and_no_frozen_encoder():
    """ACRG_MINI freezes the pretrained encoder for DAgger; Table IV's w/o-pretraining rows have none to freeze, and
    since 2026-12-24 no DAgger warm start either (A3C from their initialisation)."""
    from agents.recipe import resolve_recipe

    full = resolve_recipe(TrainArgs(method="acrg", preset="mini"))
    assert (full.dagger.frozen_encoder, full.imitation.graph_epochs) == (True, 2)
    for variant in ("no-pretrain", "mha-no-pretrain", "no-transformer"):
        r = resolve_recipe(TrainArgs(method="acrg", variant=variant, preset="mini"))
        assert (r.dagger.frozen_encoder, r.imitation.graph_epochs, r.imitation.mode) == (False, 0, "none")
    with pytest.raises(ValueError, match="dagger_frozen_encoder: imitation 'none' of acrg 'no-pretrain'"):
        resolve_recipe(TrainArgs(method="acrg", variant="no-pretrain", preset="mini", dagger_frozen_encoder=1))


def test_every_preset_has_its_budgets():
    """A preset added to acrg_bullet's PRESETS needs its budgets here, or its commands fail with a KeyError."""
    from acrg_bullet.data.presets import PRESETS
    from agents.config import DETECTOR_SCALE, EXTRA_VIEWS, PRETRAIN_BUDGET, per_preset
    from agents.evaluate.compare import DEFAULT_REPEATS

    for table in (PRETRAIN_BUDGET, EXTRA_VIEWS, DETECTOR_SCALE, per_preset("train"), DEFAULT_REPEATS):
        assert set(table) == set(PRESETS)


def test_list_options_take_spaces_or_commas():
    """`--methods org,vtnet,acrg` (as the docs write it) and `--methods org vtnet acrg` mean the same."""
    import argparse

    from agents.config import CompareArgs, add_arguments, from_namespace

    p = add_arguments(argparse.ArgumentParser(), CompareArgs)
    for argv in (["--methods", "org,vtnet,acrg"], ["--methods", "org", "vtnet", "acrg"],
                 ["--methods", "org,", "vtnet,acrg"]):
        assert from_namespace(CompareArgs, p.parse_args(argv)).methods == ["org", "vtnet", "acrg"]
    assert from_namespace(CompareArgs, p.parse_args([])).methods == CompareArgs().methods


def test_dagger_gives_the_pretrained_parameters_their_own_rate():
    from agents.train.dagger import dagger_optimizer

    model = build("vtnet")
    pre = {n for n, _ in model.named_parameters() if n.startswith("visual.transformer.")}
    one = dagger_optimizer(model, TrainArgs(dagger_lr=3e-4), pre)  # no split asked: one group, as before
    assert len(one.param_groups) == 1 and one.param_groups[0]["lr"] == 3e-4
    two = dagger_optimizer(model, TrainArgs(dagger_lr=3e-4, dagger_lr_pretrained=3e-5), pre)
    new, old = two.param_groups
    assert (new["lr"], old["lr"]) == (3e-4, 3e-5)
    ids = {id(p): n for n, p in model.named_parameters()}
    assert {ids[id(p)] for p in old["params"]} == pre
    assert len(new["params"]) + len(old["params"]) == len(list(model.parameters()))
    with pytest.raises(ValueError, match="dagger_lr_pretrained"):
        dagger_optimizer(model, TrainArgs(dagger_lr_pretrained=-1.0), pre)


@pytest.mark.parametrize("update,steps_per_rollout", [("episode", 2), ("rollout", 1)])
def test_a3c_takes_one_step_per_episode_unless_asked_per_rollout(tiny_store, tmp_path, update, steps_per_rollout):
    import json

    out = tmp_path / update
    train(tiny_args(tiny_store, out, method="org", imitation="none", episodes=4, a3c_update=update), progress=False)
    c = json.loads((out / "result.json").read_text())
    assert c["episodes"] == 4 and c["rollouts"] == 2 and c["updates"] == 2 * steps_per_rollout


def test_each_episode_s_gradient_equals_a_one_env_learner_s_on_that_episode(tiny_store, tmp_path):
    """The per-episode update of a lockstep rollout: episode k's gradient, from its own batched pass, equals a
    reference that steps the model through episode k alone and sums the public code's loss."""
    from agents.methods.base import one_hot_actions
    from agents.recipe import resolve_recipe
    from agents.train.a3c import A3CWorker, a3c_loss
    from agents.train.rollout import collect

    args = resolve_recipe(tiny_args(tiny_store, tmp_path, method="org", critic_warmup=0)).train_args()
    worker = A3CWorker(args)
    try:
        result = worker.run_rollout(None, 0)
        torch.manual_seed(0)
        gen = torch.Generator().manual_seed(0)
        ro = collect(worker.model.eval(), worker.envs, worker.envs.sample_episodes(3), gen)
        worker.model.train()
        grads = [worker._learn(ro, [k], False)[0] for k in range(ro.valid.shape[1])]
        model, names = worker.model, worker.model.observations
        for k, want in enumerate(grads):
            n = int(ro.valid[:, k].sum())
            hidden, logits, values = model.initial_state(1), [], []
            for t in range(n):
                obs = obs_to_tensors({key: v[t, k:k + 1] for key, v in ro.obs.items()}, names)
                prev = torch.as_tensor(ro.actions[t - 1:t, k] if t else [-1])
                lg, v, hidden = model(obs, one_hot_actions(prev), hidden)
                logits.append(lg)
                values.append(v[:, 0])
            loss, _ = a3c_loss(torch.stack(logits), torch.stack(values), torch.as_tensor(ro.actions[:n, k:k + 1]),
                               torch.as_tensor(ro.rewards[:n, k:k + 1]), torch.as_tensor(ro.bootstrap[k:k + 1]),
                               torch.ones(n, 1, dtype=torch.bool), args.gamma, args.tau, args.entropy,
                               args.value_weight)
            model.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), args.grad_clip)
            for name, p in model.named_parameters():
                if p.grad is not None:
                    assert torch.allclose(want[name], p.grad, rtol=1e-4, atol=1e-6), (k, name)
    finally:
        worker.close()
    assert len(result.gradients) == args.envs  # one update per episode


def test_a_bounded_encoding_cache_drops_the_least_recently_used_and_recomputes_it_the_same(tiny_store):
    from agents.train.encodings import EncodingCache
    from agents.train.rollout import LockstepEnvs

    torch.manual_seed(0)
    model = build("acrg")
    envs = LockstepEnvs(1, model.observations, preset="tiny", data_dir=str(tiny_store))
    room = next(iter(envs.base.rooms))
    try:
        full = EncodingCache(model.visual, envs, torch.device("cpu"))
        small = EncodingCache(model.visual, envs, torch.device("cpu"), max_entries=2, dtype=torch.float16)
        want = full.get(room, 1, [0, 1, 2, 0])
        got = small.get(room, 1, [0, 1, 2, 0])  # 0 is dropped at 2 and computed again
        assert len(small) == 2 and small.computed == 4 and got.dtype == torch.float32
        torch.testing.assert_close(got, want, rtol=2e-3, atol=2e-3)  # float16 storage
        small.get(room, 1, [2])  # 2 is now the most recent: asking for 1 drops 0
        small.get(room, 1, [1])
        assert set(small._z) == {(room, 1, 2), (room, 1, 1)}
    finally:
        envs.close()


def test_a3c_with_a_frozen_encoder_moves_only_what_follows_it(tiny_store, tmp_path):
    kw = dict(method="vtnet", imitation="attention", episodes=0)
    train(tiny_args(tiny_store, tmp_path / "attn", **kw), progress=False)
    train(tiny_args(tiny_store, tmp_path / "a3c", **{**kw, "episodes": 4, "a3c_frozen_encoder": 1,
                                                    "critic_warmup": 0}), progress=False)
    before = torch.load(tmp_path / "attn" / "last.pt", weights_only=False)["state"]
    after = torch.load(tmp_path / "a3c" / "last.pt", weights_only=False)["state"]
    moved = {k for k in before if not torch.equal(before[k], after[k])}
    encoder = {n for n, _ in build("vtnet").visual.named_parameters() if not n.startswith("embed_action")}
    assert moved and not moved & {f"visual.{n}" for n in encoder}  # the encoder stayed as pretrained
    assert any(k.startswith("policy.") for k in moved) and any(k.startswith("visual.embed_action") for k in moved)


def test_the_critic_is_the_public_codes_and_version_1_weights_still_act(tmp_path):
    """Version 2 of ORG, VTNet and ACRG has the public code's critic, affine in the LSTM output (no ReLU). A
    version-1 checkpoint (no ``arch_version`` key) keeps its parameter names: it loads and acts (acting reads the
    actor alone), and training on it is refused naming the change."""
    from agents.methods.registry import build
    from agents.train.navigation_checkpoint import CheckpointError, load_checkpoint, load_model, save_checkpoint

    torch.manual_seed(0)
    model = build("acrg")
    critic = model.policy.critic
    h1, h2 = torch.randn(3, 512), torch.randn(3, 512)
    assert torch.allclose(critic(0.3 * h1 + 0.7 * h2), 0.3 * critic(h1) + 0.7 * critic(h2), atol=1e-5)
    old = {"arch": {"method": "acrg", "variant": "acrg"}, "preset": "tiny", "state": model.state_dict()}
    save_checkpoint(tmp_path / "old.pt", old)
    with pytest.raises(CheckpointError, match="architecture version 1 of acrg, this code trains version 2 .*no ReLU"):
        load_checkpoint(tmp_path / "old.pt")
    loaded, ck = load_model(tmp_path / "old.pt")  # evaluation: the same actor, the same actions
    x = torch.randn(2, model.policy.input_dim)
    hidden = model.policy.initial_state(2)
    assert torch.equal(loaded.policy(x, hidden)[0], model.policy(x, hidden)[0])
    save_checkpoint(tmp_path / "new.pt", {**old, "arch_version": 2})
    assert load_checkpoint(tmp_path / "new.pt")["arch_version"] == 2


def test_the_score_threshold_variants_train_as_the_default_on_oracle_rows(tiny_store, tmp_path):
    """On an oracle store every row scores 1, so ``score-0.3`` and ``score-0.3-c1`` train exactly as ACRG's
    default does: the learned-versus-oracle table may pair either with the default's oracle runs."""
    states = {}
    for variant in ("acrg", "score-0.3", "score-0.3-c1"):
        train(tiny_args(tiny_store, tmp_path / variant, variant=variant), progress=False)
        states[variant] = torch.load(tmp_path / variant / "last.pt", weights_only=False)["state"]
    for variant in ("score-0.3", "score-0.3-c1"):
        assert all(torch.equal(states["acrg"][k], states[variant][k]) for k in states["acrg"]), variant
