"""The model zoo: safetensors round trip, references, refusals (bad sha, worse on val, missing dependency),
a continued pretraining's cumulative count, and the store stamp that ties a store to its zoo backbone."""

from __future__ import annotations

import json
import shutil

import pytest
import torch
from torch import nn

from acrg_bullet.data.zoo import Zoo, ZooError, parse_ref
from acrg_bullet.roomspec.folders import DirtyTree
from agents.perception.perception_checkpoint import CheckpointError, load_checkpoint
from agents.zoo import export_weights, rounded
from tests.runs import STEPS, pretrain_args


def _net() -> nn.Module:
    torch.manual_seed(0)
    return nn.Sequential(nn.Conv2d(3, 4, 3), nn.BatchNorm2d(4), nn.Flatten(), nn.Linear(4 * 36, 2))


def _record(name: str, version: int, sha: str, **kw) -> dict:
    return {"name": name, "version": version, "sha256": sha, "kind": "backbone", "checkpoint_kind": "x",
            "method": "sarpn", "preset": "tiny", "arch": {}, "arch_version": 1, "cumulative": {"steps": 1},
            "metrics": {}, "depends": {"entries": {}}, **kw}


# --- the file and the manifest ------------------------------------------------------------------------
def test_safetensors_round_trip_is_the_half_precision_state(tmp_path):
    state = _net().state_dict()
    back, path, sha = rounded(state, tmp_path)
    assert set(back) == set(state)
    for k, v in state.items():
        if v.is_floating_point():
            assert back[k].dtype == torch.float32 and torch.equal(back[k], v.half().float()), k
        else:  # num_batches_tracked stays an integer
            assert back[k].dtype == v.dtype and torch.equal(back[k], v), k
    assert path.read_bytes()[:8] != b"PK\x03\x04"  # not a zip/pickle: a safetensors header
    assert export_weights(state, tmp_path / "again.safetensors") == sha  # same weights, same bytes


def test_a_tensor_shared_under_two_names_is_stored_once(tmp_path):
    a = nn.Linear(256, 256)
    both = nn.ModuleDict({"encoder": a, "depth": nn.ModuleDict({"encoder": a})})
    back, path, _ = rounded(both.state_dict(), tmp_path)
    assert set(back) == set(both.state_dict()) and torch.equal(back["depth.encoder.weight"], back["encoder.weight"])
    single, _, _ = rounded(a.state_dict(), tmp_path / "single")
    assert path.stat().st_size < 1.2 * (tmp_path / "single" / "candidate.safetensors").stat().st_size


def test_half_precision_overflow_is_refused(tmp_path):
    with pytest.raises(ValueError, match="float16's range"):
        export_weights({"w": torch.tensor([1e6])}, tmp_path / "w.safetensors")


def test_references_resolve_current_and_pinned_versions(tmp_path):
    zoo = Zoo(tmp_path / "weights")
    for v in (1, 2):
        f = tmp_path / f"c{v}.safetensors"
        sha = export_weights({"w": torch.full((3,), float(v))}, f)
        zoo.add(_record("sarpn-tiny", v, sha), f)
    zoo = Zoo(tmp_path / "weights")  # read back from disk
    assert zoo.resolve("zoo:sarpn-tiny").key == "sarpn-tiny.2"
    assert zoo.resolve("zoo:sarpn-tiny.1").key == "sarpn-tiny.1"
    assert float(zoo.resolve("zoo:sarpn-tiny.1").arrays()["w"][0]) == 1.0
    assert parse_ref("zoo:acrg-mini") == ("acrg-mini", None)
    with pytest.raises(ZooError, match="no zoo name 'acrg-tiny'"):
        zoo.resolve("zoo:acrg-tiny")
    with pytest.raises(ZooError, match="no zoo entry 'sarpn-tiny.7'"):
        zoo.resolve("zoo:sarpn-tiny.7")
    with pytest.raises(ValueError, match="zoo:NAME"):
        parse_ref("zoo:Bad Name")
    with pytest.raises(ZooError, match="immutable"):
        zoo.add(_record("sarpn-tiny", 2, zoo.entry("sarpn-tiny.2").record["sha256"]),
                zoo.entry("sarpn-tiny.2").path)
    assert [p for _, p in zoo.problems(data=False)] == [None, None]


def test_a_bad_sha_is_refused_by_name(tmp_path):
    zoo = Zoo(tmp_path / "weights")
    f = tmp_path / "c.safetensors"
    sha = export_weights({"w": torch.arange(64.0)}, f)
    with pytest.raises(ZooError, match="is not the record's"):
        zoo.add(_record("sarpn-tiny", 1, "0" * 64), f)
    entry = zoo.add(_record("sarpn-tiny", 1, sha), f)
    raw = bytearray(entry.path.read_bytes())
    raw[-5] ^= 0x01
    entry.path.write_bytes(bytes(raw))
    with pytest.raises(ZooError, match="zoo entry sarpn-tiny.1: sha256 .* the manifest says"):
        Zoo(tmp_path / "weights").resolve("zoo:sarpn-tiny").check_file(memo=False)
    [(key, problem)] = Zoo(tmp_path / "weights").problems(data=False)
    assert key == "sarpn-tiny.1" and "sha256" in problem
    entry.path.unlink()
    with pytest.raises(ZooError, match="weights file missing"):
        Zoo(tmp_path / "weights").resolve("zoo:sarpn-tiny").check_file()


def test_a_missing_dependency_names_both_entries(tmp_path):
    zoo = Zoo(tmp_path / "weights")
    f = tmp_path / "a.safetensors"
    sha = export_weights({"w": torch.ones(2)}, f)
    zoo.add(_record("acrg-tiny", 1, sha, kind="agent", depends={"entries": {"backbone": "sarpn-tiny.3"}}), f)
    [(key, problem)] = zoo.problems(data=False)
    assert key == "acrg-tiny.1" and "depends on backbone sarpn-tiny.3, which is not in the zoo" in problem


def test_remove_refuses_a_dependency_and_keeps_the_record(tmp_path):
    zoo = Zoo(tmp_path / "weights")
    for v in (1, 2):
        f = tmp_path / f"c{v}.safetensors"
        zoo.add(_record("sarpn-tiny", v, export_weights({"w": torch.full((3,), float(v))}, f)), f)
    f = tmp_path / "a.safetensors"
    zoo.add(_record("acrg-tiny", 1, export_weights({"w": torch.ones(2)}, f), kind="agent",
                    depends={"entries": {"backbone": "sarpn-tiny.1"}}), f)
    with pytest.raises(ZooError, match="sarpn-tiny.1 is a dependency of acrg-tiny.1"):
        zoo.remove("sarpn-tiny.1")
    size, path = zoo.size(), zoo.entry("sarpn-tiny.2").path
    zoo.remove("sarpn-tiny.2")  # the current version: current falls back to the highest one left
    zoo = Zoo(tmp_path / "weights")
    assert zoo.resolve("zoo:sarpn-tiny").key == "sarpn-tiny.1" and not path.exists()
    assert zoo.size() < size and zoo.manifest["removed"]["sarpn-tiny.2"]["sha256"]
    assert zoo.next_version("sarpn-tiny") == 3  # a removed version's number is never given again
    assert [p for _, p in zoo.problems(data=False)] == [None, None]
    with pytest.raises(ZooError, match="no zoo entry 'sarpn-tiny.2'"):
        zoo.remove("sarpn-tiny.2")


def test_another_architecture_version_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("ACRG_WEIGHTS_DIR", str(tmp_path / "weights"))
    f = tmp_path / "a.safetensors"
    sha = export_weights({"w": torch.ones(2)}, f)
    Zoo().add(_record("sarpn-tiny", 1, sha, checkpoint_kind="acrg-bench perception", arch_version=99), f)
    with pytest.raises(CheckpointError, match="architecture version 99 of sarpn, this code builds version 1"):
        load_checkpoint("zoo:sarpn-tiny")


# --- add, continue, stores --------------------------------------------------------------------------------
@pytest.fixture()
def zoo_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("ACRG_WEIGHTS_DIR", str(tmp_path / "weights"))
    return tmp_path / "weights"


def test_add_measures_the_rounded_weights_and_refuses_a_worse_candidate(perception_run, zoo_dir, tmp_path):
    from agents.zoo import add

    data, run, _ = perception_run
    entry = add(run, "sarpn-tiny", data=str(data), allow_dirty=True)
    rec = entry.record
    assert entry.key == "sarpn-tiny.1" and rec["cumulative"] == {"steps": STEPS} and rec["continued_from"] is None
    assert rec["training"]["commit"] == json.loads((run / "config.json").read_text())["commit"]
    assert set(rec["metrics"]) >= {"val", "test"} and rec["metrics"]["val"]["states"] == 4
    assert set(rec["depends"]["data"]) == {"scenes_manifest", "assets", "episodes"}
    ck = load_checkpoint("zoo:sarpn-tiny")  # what --depth-weights, features --checkpoint read
    assert ck["arch"]["model"] == "sarpn" and ck["step"] == STEPS
    zoo = Zoo()  # a current version that is perfect on val: the same run again is worse
    zoo.manifest["entries"]["sarpn-tiny.1"]["metrics"]["val"]["AbsRel"] = 0.0
    zoo.write()
    with pytest.raises(ZooError, match="worse on val than sarpn-tiny.1"):
        add(run, "sarpn-tiny", data=str(data), allow_dirty=True)
    assert Zoo().manifest["current"] == {"sarpn-tiny": 1}


def test_measure_reproduces_a_backbone_entry_from_its_file_alone(perception_run, zoo_dir, tmp_path):
    """``zoo measure`` rebuilds the network from the manifest's arch and the file, on the same seeded samples:
    the numbers equal the manifest's here (one machine), and a manifest number changed by hand shows."""
    from agents.zoo import add, measure

    data, run, _ = perception_run
    entry = add(run, "sarpn-tiny", data=str(data), allow_dirty=True)
    assert entry.record["metrics"]["sample_seed"] == json.loads((run / "config.json").read_text())["seed"]
    r = measure("sarpn-tiny", data=str(data), allow_dirty=True, out=tmp_path / "m")
    assert r["entry"] == "sarpn-tiny.1" and r["within_tolerance"] and r["max_difference"] < 1e-6
    assert {"AbsRel", "delta1", "RMSE"} <= set(r["rows"]["test"])
    assert "| test | AbsRel |" in (tmp_path / "m" / "measure.md").read_text()
    zoo = Zoo()
    zoo.manifest["entries"]["sarpn-tiny.1"]["metrics"]["test"]["AbsRel"] += 0.1
    zoo.write()
    r = measure("zoo:sarpn-tiny.1", data=str(data), allow_dirty=True, out=tmp_path / "m")
    assert not r["within_tolerance"] and abs(r["rows"]["test"]["AbsRel"]["difference"] + 0.1) < 1e-9


def test_a_detector_entry_is_a_backbone_entrys_centre_head(tiny_data, zoo_dir, tmp_path):
    from agents.perception.pretrain import pretrain
    from agents.runtime.checkpoints import weights_hash
    from agents.zoo import add

    torch.set_num_threads(1)
    run = tmp_path / "sarpn"
    pretrain(pretrain_args(tiny_data, run, steps=2, val_every=2, centre_weight=1.0), progress=False)
    with pytest.raises(ZooError, match="add the backbone first"):
        add(run, "detector-tiny", data=str(tiny_data), allow_dirty=True)
    backbone = add(run, "sarpn-tiny", data=str(tiny_data), allow_dirty=True)
    det = add(run, "detector-tiny", data=str(tiny_data), allow_dirty=True)
    rec = det.record
    assert rec["kind"] == "detector" and rec["depends"]["entries"] == {"backbone": "sarpn-tiny.1"}
    assert set(det.arrays()) == {k for k in backbone.arrays() if k.startswith("centres.")}  # the head alone
    assert rec["bytes"] < backbone.record["bytes"] / 4 and rec["params"] < backbone.record["params"] / 4
    assert rec["metrics"]["val"]["detection"] == backbone.record["metrics"]["val"]["detection"]  # the same weights
    ck = load_checkpoint("zoo:detector-tiny")  # the head on its backbone's encoder: the network that detects
    assert weights_hash(ck["state"]) == rec["weights_hash"] == backbone.record["weights_hash"]
    with pytest.raises(ZooError, match="sarpn-tiny.1 is a dependency of detector-tiny.1"):
        Zoo().remove("sarpn-tiny.1")


def test_a_dirty_run_is_refused_unless_allowed(perception_run, zoo_dir, tmp_path, monkeypatch):
    from acrg_bullet.roomspec import folders
    from agents.zoo import add

    monkeypatch.setattr(folders, "_tree", lambda: ("abc", []))  # measured from a clean tree: the run is refused
    data, run, _ = perception_run
    dirty = tmp_path / "dirty"
    shutil.copytree(run, dirty)
    config = json.loads((dirty / "config.json").read_text())
    (dirty / "config.json").write_text(json.dumps({**config, "commit": "abc", "dirty": True}))
    with pytest.raises(DirtyTree, match="config.json: trained from a dirty tree .*retrain it from a clean commit"):
        add(dirty, "sarpn-tiny", data=str(data))


def test_a_continued_pretraining_carries_the_cumulative_count(perception_run, zoo_dir, tmp_path):
    from agents.perception.pretrain import pretrain
    from agents.zoo import add

    data, run, _ = perception_run
    add(run, "sarpn-tiny", data=str(data), allow_dirty=True)
    out = tmp_path / "continued"
    pretrain(pretrain_args(data, out, steps=5, continue_from="zoo:sarpn-tiny"), progress=False)
    config = json.loads((out / "config.json").read_text())
    assert config["continued_from"]["entry"] == "sarpn-tiny.1"
    assert config["continued_from"]["cumulative"] == {"steps": STEPS}
    assert config["lr_schedule"] == {"start": 1e-4, "cuts": "one cut by 10 at 80% of the steps", "warmup": None,
                                     "continued": True}
    rows = [r.split(",") for r in (out / "log.csv").read_text().splitlines()[1:]]
    assert {float(v) for g, s, k, v in rows if k == "lr"} == {1e-4, 1e-5}  # step 5 of 5 is past 80 %
    zoo = Zoo()  # make the current entry look poor on val so that the continuation is taken
    zoo.manifest["entries"]["sarpn-tiny.1"]["metrics"]["val"]["AbsRel"] = 1e9
    zoo.write()
    entry = add(out, "sarpn-tiny", data=str(data), allow_dirty=True)
    assert entry.record["cumulative"] == {"steps": STEPS + 5}
    assert entry.record["continued_from"]["entry"] == "sarpn-tiny.1"
    with pytest.raises(ValueError, match="not both"):
        pretrain(pretrain_args(data, tmp_path / "x", continue_from="zoo:sarpn-tiny",
                               depth_weights=str(run / "best.pt")), progress=False)


# the stores' depth decoded at two scales (14 x 14), not the default four: the finer ones cost a third of each
# 40-second pass; the encoder, the rows and the threads' sums are the same code either way
ZOO_STORE_SCALES = 2


@pytest.fixture(scope="module")
def zoo_store(perception_run, tmp_path_factory):
    """The fixture's run added to a zoo of its own as ``sarpn-tiny.1``, and the smallest tiny room's oracle store
    written from ``zoo:sarpn-tiny`` at one thread (store ``t1``) in a copy of the data: (weights folder, entry,
    data copy, room). The stamp test and the thread test read it; the thread test writes ``t2`` beside it."""
    from acrg_bullet.data.cache import RoomCache, cache_path
    from acrg_bullet.data.presets import get_preset
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract
    from agents.zoo import add

    data, run, _ = perception_run
    weights = tmp_path_factory.mktemp("zoo") / "weights"
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("ACRG_WEIGHTS_DIR", str(weights))
        entry = add(run, "sarpn-tiny", data=str(data), allow_dirty=True)
        sizes = {r: RoomCache(cache_path(data / "tiny", r)).graph.n_states for r in get_preset("tiny").rooms}
        room = min(sizes, key=sizes.get)
        copy = tmp_path_factory.mktemp("zoo-data")
        shutil.copytree(data / "tiny", copy / "tiny", ignore=shutil.ignore_patterns("features", "runs"))
        extract(FeaturesArgs(preset="tiny", data_dir=str(copy), checkpoint="zoo:sarpn-tiny", rooms=[room],
                             threads=1, store="t1", depth_scales=ZOO_STORE_SCALES), progress=False)
    yield weights, entry, copy, room
    for folder in (weights.parent, copy):  # pytest keeps a fixture's folders to the session's end
        shutil.rmtree(folder, ignore_errors=True)


def test_a_store_from_a_zoo_backbone_is_stamped_with_its_weights_and_precision(zoo_store):
    from acrg_bullet.data.features import META, store_folder

    _, entry, copy, room = zoo_store
    stamps = json.loads((store_folder(copy / "tiny", "t1", room) / META).read_text())["stamps"]
    assert stamps["checkpoint"] == entry.record["weights_hash"]  # the widened float16 weights, on any machine
    assert stamps["precision"] == "fp32"  # features default to float32


def test_a_store_from_zoo_weights_is_the_same_at_one_and_two_threads(zoo_store, monkeypatch):
    """The thread count changes the order of oneDNN's float32 sums, so activations differ by float32 rounding,
    and after the store's rounding to float16 some land one float16 step apart. The stated tolerance, per
    array: no element further from the other build than one float16 step at the array's largest magnitude
    (2**-10 of it), and at most 1 % of the elements further than one step at their own value (values near 0,
    where the steps are fine, move by several)."""
    import numpy as np

    from acrg_bullet.data.features import FeatureStore, store_folder
    from agents.config import FeaturesArgs
    from agents.perception.extract import extract

    weights, _, copy, room = zoo_store  # t1: written at one thread by the fixture
    monkeypatch.setenv("ACRG_WEIGHTS_DIR", str(weights))
    extract(FeaturesArgs(preset="tiny", data_dir=str(copy), checkpoint="zoo:sarpn-tiny", rooms=[room],
                         threads=2, store="t2", depth_scales=ZOO_STORE_SCALES), progress=False)
    one, two = (FeatureStore(store_folder(copy / "tiny", f"t{t}", room)) for t in (1, 2))
    assert one.stamps == two.stamps  # the same weights, detector, cache and precision
    for name in ("resnet", "org", "detr_depth"):
        a, b = (np.asarray(s._arrays[name][0], dtype=np.float32) for s in (one, two))
        assert a.shape == b.shape, name
        d = np.abs(a - b)
        assert d.max() <= 2.0**-10 * np.abs(a).max(), (name, float(d.max()), float(np.abs(a).max()))
        assert (d > np.abs(a) * 2.0**-10 + 2.0**-24).mean() <= 0.01, name


def test_the_committed_zoo_verifies():
    """weights/ as committed: every file's sha256, every dependency, the data each entry was measured on."""
    from acrg_bullet.data.verify import verify_zoo
    from acrg_bullet.data.zoo import weights_dir

    findings = verify_zoo(weights_dir())
    assert findings and all(f.ok for f in findings), [f.line() for f in findings if not f.ok]


def test_an_installed_acrg_bench_finds_the_zoo_in_the_weights_distribution(tmp_path, monkeypatch):
    """The wheel has no weights/ (packaging/weights ships them as acrg-bench-weights): weights_dir finds that copy,
    and without it a zoo name's error says what to install."""
    import sys
    from pathlib import Path

    from acrg_bullet.data import zoo as zoo_module

    packaged = tmp_path / "site" / "acrg_bullet" / "_data" / "weights"  # what an installed wheel would look in
    monkeypatch.setattr(zoo_module, "data_folder", lambda name, env, override=None: Path(override or packaged))
    monkeypatch.delitem(sys.modules, "acrg_bench_weights", raising=False)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if "packaging" not in p])
    assert zoo_module.weights_dir() == packaged  # not installed: the packaged path, empty
    with pytest.raises(zoo_module.ZooError, match="pip install acrg-bench-weights"):
        zoo_module.Zoo().resolve("zoo:sarpn-mini")
    monkeypatch.syspath_prepend(str(Path(__file__).parents[1] / "packaging" / "weights"))
    import acrg_bench_weights

    assert zoo_module.weights_dir() == acrg_bench_weights.ZOO and acrg_bench_weights.ZOO.name == "zoo"
    assert zoo_module.weights_dir(tmp_path / "mine") == tmp_path / "mine"  # an explicit folder still wins
