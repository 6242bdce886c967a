"""Perception pretraining and feature extraction on the tiny preset: resumable, guarded, stamped, served.

One fixture (``perception_run``) trains SARPN for a few steps on tiny (a randomly initialised
network, a handful of SARPN batches, two extra views per room); the tests read its outputs.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from dataclasses import replace

import numpy as np
import pytest
import torch

from agents.config import PretrainArgs
from tests.runs import STEPS
from tests.runs import pretrain_args as _args


def test_pretrain_writes_its_run_folder(perception_run):
    _, out, result = perception_run
    for name in ("best.pt", "last.pt", "metrics.json", "log.csv", "config.json"):
        assert (out / name).is_file(), name
    assert any((out / "tb").iterdir())
    m = json.loads((out / "metrics.json").read_text())
    assert m == json.loads(json.dumps(result))
    assert m["steps"] == STEPS and m["extra_views"] == 2 * 2  # two train rooms in tiny
    from agents.runtime.precision import native_bf16

    assert m["bf16_used"] is native_bf16(torch.device("cpu"))  # auto: what ran, recorded
    precision = json.loads((out / "config.json").read_text())["precision"]
    assert precision["bf16_used"] is m["bf16_used"] and set(precision["matmul_gflops"]) == {"fp32", "bf16"}
    for key in ("AbsRel", "RMSE", "delta1"):
        assert np.isfinite(m["depth"][key]) and np.isfinite(m["mean_depth_baseline"][key])
    assert 0 <= m["backbone"]["presence_map"] <= 1
    rows = (out / "log.csv").read_text().splitlines()
    assert rows[0] == "group,step,name,value" and any(r.startswith("val,") for r in rows)
    from agents.perception.perception_checkpoint import load_checkpoint

    best, last = load_checkpoint(out / "best.pt"), load_checkpoint(out / "last.pt")
    assert best["optimizer"] is None and best["rng"] is None  # best.pt is read for its weights only
    assert last["optimizer"] is not None and last["rng"] is not None  # last.pt resumes
    assert (out / "best.pt").stat().st_size < 0.5 * (out / "last.pt").stat().st_size


def test_resume_continues_exactly(perception_run, tmp_path):
    from agents.perception.perception_checkpoint import load_checkpoint
    from agents.perception.pretrain import pretrain
    from agents.runtime.checkpoints import weights_hash

    root, out, _ = perception_run
    part = tmp_path / "resumed"
    assert pretrain(_args(root, part), progress=False, stop_after=3) is None  # killed after step 3
    assert load_checkpoint(part / "last.pt")["step"] == 2  # step 3 was lost with the kill
    pretrain(_args(root, part, resume=True), progress=False)
    a, b = load_checkpoint(out / "last.pt"), load_checkpoint(part / "last.pt")
    assert a["step"] == b["step"] == STEPS
    assert weights_hash(a["state"]) == weights_hash(b["state"])


def test_non_finite_loss_stops_with_the_step(perception_run, tmp_path, monkeypatch):
    import agents.perception.pretrain as T
    from agents.runtime.nan_guard import NonFiniteLoss

    root, out, _ = perception_run
    real = T.sarpn_loss
    calls = {"n": 0}

    def broken(*a, **k):
        calls["n"] += 1
        total, terms = real(*a, **k)
        return (total * float("nan"), terms) if calls["n"] == 3 else (total, terms)

    monkeypatch.setattr(T, "sarpn_loss", broken)
    with pytest.raises(NonFiniteLoss, match="step 2"):
        T.pretrain(_args(root, tmp_path / "nan"), progress=False)
    assert T.load_checkpoint(tmp_path / "nan" / "last.pt")["step"] == 2


def test_checkpoints_of_another_architecture_or_preset_are_refused(perception_run, tmp_path):
    from agents.perception.perception_checkpoint import CheckpointError, load_checkpoint

    _, out, _ = perception_run
    with pytest.raises(CheckpointError, match="architecture"):
        load_checkpoint(out / "best.pt", {"model": "small", "encoder": None})
    with pytest.raises(CheckpointError, match="preset 'tiny'"):
        load_checkpoint(out / "best.pt", preset="mini")
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="junk.pt"):
        load_checkpoint(tmp_path / "junk.pt")


def test_training_is_deterministic(perception_run, tmp_path):
    from agents.perception.perception_checkpoint import load_checkpoint
    from agents.perception.pretrain import pretrain
    from agents.runtime.checkpoints import weights_hash

    root, out, _ = perception_run
    pretrain(_args(root, tmp_path / "again"), progress=False, stop_after=3)
    a = load_checkpoint(tmp_path / "again" / "last.pt")
    pretrain(_args(root, tmp_path / "again2"), progress=False, stop_after=3)
    b = load_checkpoint(tmp_path / "again2" / "last.pt")
    assert weights_hash(a["state"]) == weights_hash(b["state"])


@pytest.fixture(scope="module")
def feature_store(perception_run, tiny_store, tmp_path_factory):
    """The oracle store of the smallest tiny room, written with the fixture's checkpoint and its layer3 maps,
    and in the same encoder pass the noisy oracle's store ``pair-noisy`` and the store ``detr`` of a DETR
    detector trained two steps on the synthetic store (each pass over a room costs about 40 s here, so the
    tests share this one)."""
    from acrg_bullet.data.cache import RoomCache, cache_path
    from acrg_bullet.data.presets import get_preset
    from agents.config import DetectorArgs, FeaturesArgs
    from agents.perception.detr.training import train_detector
    from agents.perception.extract import extract

    root, out, _ = perception_run
    preset = get_preset("tiny")
    sizes = {r: RoomCache(cache_path(root / "tiny", r)).graph.n_states for r in preset.rooms}
    room = min(sizes, key=sizes.get)
    data = tmp_path_factory.mktemp("feat")
    shutil.copytree(root / "tiny", data / "tiny", ignore=shutil.ignore_patterns("features"))  # its own stores only
    # two depth scales (finest 14 x 14) instead of four: the decoder's finer scales cost a third of the pass
    args = FeaturesArgs(preset="tiny", data_dir=str(data), checkpoint=str(out / "best.pt"), rooms=[room],
                        batch_size=32, threads=1, depth_map=True, depth_scales=2, layer3_map=True)
    detr = data / "detr-run"
    train_detector(DetectorArgs(preset="tiny", data_dir=str(tiny_store), out=str(detr), steps=2, batch_size=4,
                                queries=100, d_model=256, heads=4, enc_layers=1, dec_layers=2, ffn=128, val_every=2,
                                val_states=8, test_states=8, log_every=1, threads=1, bf16="off", device="cpu"),
                   progress=False)
    summary = extract(replace(args, detector="oracle,oracle-noisy,detr", store="oracle,pair-noisy,detr",
                              detector_checkpoint=str(detr / "best.pt")), progress=False)
    yield data, room, summary, args
    shutil.rmtree(data, ignore_errors=True)  # pytest keeps a fixture's folders to the session's end


def test_features_store_holds_every_state(feature_store):
    from acrg_bullet.data.cache import RoomCache, cache_path
    from acrg_bullet.data.features import FeatureStore, features_root

    data, room, summary, _ = feature_store
    cache = RoomCache(cache_path(data / "tiny", room))
    store = FeatureStore(features_root(data / "tiny", "oracle") / room, verify=True)
    assert store.n_states == cache.graph.n_states == summary["states"]
    assert store.space_shape("resnet") == (512, 7, 7) and store.space_shape("detr") == (100, 264)
    assert store.space_shape("org") == (22, 517) and store.space_shape("depth_map") == (28, 28)
    detr = store.get_batch("detr", np.arange(store.n_states)).astype(np.float32)
    real = detr[..., 257] != 23
    assert real.any() and (detr[~real][:, :257] == 0).all()
    assert set(np.unique(detr[real][:, 257])) <= set(range(1, 23))
    assert (detr[real][:, 260:264] <= 300).all()
    assert store.stamps["cache"] == cache.content_stamp
    assert store.stamps["detector"] == "oracle"


def test_features_resume_and_skip_finished_rooms(feature_store):
    from agents.perception.extract import extract

    data, room, summary, args = feature_store
    again = extract(args, progress=False)  # complete and current: nothing to compute
    assert again["computed"] == 0 and again["states"] == summary["states"]


def test_several_detectors_share_one_encoder_pass(feature_store):
    from acrg_bullet.data.features import features_root
    from agents.perception.extract import extract

    data, room, summary, args = feature_store  # oracle, pair-noisy and detr: written in one pass
    assert summary["computed"] == summary["states"] and len(summary["stores"]) == 3  # one pass for three stores
    root = data / "tiny"

    def same(x: str, y: str) -> bool:  # the same files, byte for byte
        a, b = features_root(root, x) / room, features_root(root, y) / room
        names = sorted(p.name for p in a.iterdir())
        return names == sorted(p.name for p in b.iterdir()) and all(
            (a / n).read_bytes() == (b / n).read_bytes() for n in names)

    stamp = (features_root(root, "oracle") / room / "meta.json").stat().st_mtime_ns
    # the noisy store again, alone, through the workers' job path (workers=2: a job per room, here one, run in
    # this process) beside the complete oracle store: one pass checks that only the missing store is written,
    # and that it holds the same bytes as the one written beside another detector in this process
    alone = extract(replace(args, detector="oracle,oracle-noisy", store="oracle,alone-noisy", workers=2),
                    progress=False)
    assert alone["workers"] == 2 and alone["backend"] == "local"
    assert alone["computed"] == summary["states"] and same("pair-noisy", "alone-noisy")
    assert (features_root(root, "oracle") / room / "meta.json").stat().st_mtime_ns == stamp  # oracle left alone
    with pytest.raises(ValueError, match="one distinct store name per detector"):
        extract(replace(args, detector="oracle,oracle-noisy", store="pair-a"), progress=False)


def test_features_with_the_detr_detector(feature_store):
    from acrg_bullet.data.features import FeatureStore, features_root
    from agents.perception.detect import DETR_LABEL

    data, room, _, _ = feature_store
    store = FeatureStore(features_root(data / "tiny", "detr") / room)
    assert store.space_shape("layer3") == (256, 14, 14) and store.stamps["layer3_map"] == "True"
    rows = store.get_batch("detr", np.arange(4)).astype(np.float32)
    assert rows.shape == (4, 100, 264) and (rows[..., DETR_LABEL] >= 1).all()
    assert json.loads(store.stamps["detector_settings"])["weights"] != ""


def test_env_serves_the_feature_store(feature_store):
    from gymnasium.utils.env_checker import check_env

    from acrg_bullet.config import parse_room_name, split_of
    from acrg_bullet.task.env import ObjectNavEnv

    data, room, _, _ = feature_store
    split = split_of(parse_room_name(room)[1])
    env = ObjectNavEnv("tiny", split, data_dir=data, rooms=[room], features="oracle",
                       observations=("resnet", "detr", "detr_depth"))
    obs, _ = env.reset(seed=0)
    assert obs["resnet"].shape == (512, 7, 7) and obs["detr"].shape == (100, 264)
    check_env(env, skip_render_check=True)
    env.close()


def test_config_is_the_help(capsys):
    from acrg_bullet.cli import main

    with pytest.raises(SystemExit):
        main(["pretrain", "depth", "--help"])
    text = capsys.readouterr().out
    for f in dataclasses.fields(PretrainArgs):
        if f.name != "model":
            assert f.metadata.get("flag", "--" + f.name.replace("_", "-")) in text


def test_lr_schedule_even_cuts_or_one_cut_at_a_fraction():
    from agents.perception.pretrain import lr_at

    even = PretrainArgs(preset="tiny", lr=1e-3, lr_drops=2)
    assert [lr_at(s, even, 300) for s in (0, 99, 100, 199, 200, 299)] == pytest.approx(
        [1e-3, 1e-3, 1e-4, 1e-4, 1e-5, 1e-5])
    late = PretrainArgs(preset="tiny", lr=1e-3, lr_drops=2, lr_cut_at=0.8)
    assert [lr_at(s, late, 1000) for s in (0, 799, 800, 999)] == pytest.approx([1e-3, 1e-3, 1e-4, 1e-4])
    with pytest.raises(ValueError, match="lr_cut_at 1.5"):
        lr_at(0, PretrainArgs(preset="tiny", lr_cut_at=1.5), 10)


def test_bf16_auto_takes_bf16_where_the_measured_products_are_faster(monkeypatch):
    from agents.runtime import precision as pt

    cpu = torch.device("cpu")
    rates = pt.matmul_rates()
    assert rates["fp32"] > 0 and rates["bf16"] > 0 and pt.matmul_rates() is rates  # measured once
    state = torch.get_rng_state()
    pt._rates.cache_clear()
    pt.matmul_rates()
    assert torch.equal(torch.get_rng_state(), state)  # the test leaves torch's random stream alone
    monkeypatch.setattr(torch.ops.mkldnn, "_is_mkldnn_bf16_supported", lambda: True)
    for fp32, bf16, used in ((100.0, 250.0, True), (100.0, 120.0, False), (100.0, 7.0, False)):
        monkeypatch.setattr(pt, "matmul_rates", lambda f=fp32, b=bf16: {"fp32": f, "bf16": b})
        assert pt.native_bf16(cpu) is used and pt.precision_record(cpu, "auto")["bf16_used"] is used
    assert "matmul_gflops" not in pt.precision_record(cpu, "off")


def test_bf16_auto_follows_the_hardware(monkeypatch):
    from agents.runtime import precision as pt

    cpu = torch.device("cpu")
    for native in (False, True):
        monkeypatch.setattr(pt, "native_bf16", lambda device, n=native: n)
        with pt.autocast(cpu, "auto"):
            assert torch.is_autocast_enabled("cpu") is native  # AVX2-only CPUs emulate bf16: off
        with pt.autocast(cpu, "on"):
            assert torch.is_autocast_enabled("cpu")
        with pt.autocast(cpu, "off"):
            assert not torch.is_autocast_enabled("cpu")
    with pytest.raises(ValueError, match="bf16 'yes'"):
        pt.autocast(cpu, "yes")


def test_a_backbone_without_the_centre_head_has_nothing_to_evaluate():
    from agents.perception.perception_net import PerceptionNet
    from agents.perception.scoring import evaluate

    # no depth decoder and no centre head: no pass over the states (they are not even read)
    assert evaluate(PerceptionNet("backbone"), None, np.arange(4), torch.device("cpu"), "off") == {}
