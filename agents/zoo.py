"""``acrg-bench zoo list | add``: trained weights into the committed zoo (:mod:`acrg_bullet.data.zoo`).

``add RUN --name NAME`` exports a run's ``best.pt`` (a ``pretrain depth`` or a ``train`` run) as the next
version of ``NAME``: the weights in half precision as safetensors, then measured again *with those rounded
weights* on val and test in float32, so that the manifest's numbers are the shipped file's. The candidate
is compared with the current version on val only (the test number is recorded, never used to choose), and
a worse one is refused. The record copies the run's provenance (command, commit, dirty flag, machine, wall
time), counts its steps or episodes over every continuation, and names what it depends on: for an agent,
the backbone (and detector) entries its store was built from, the store's precision and digest; for every
entry, the digests of the room specs, asset library and frozen episodes it was measured on.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from safetensors.torch import save_file
from torch import nn

from acrg_bullet.data.features import META, store_folder
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.data.zoo import ALIASES, PREFIX, Entry, Zoo, ZooError, data_digests, file_sha256
from acrg_bullet.roomspec.folders import code_version, machine, refuse_dirty, result_stamp
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.metrics import Summary
from agents.perception.perception_checkpoint import KIND as PERCEPTION
from agents.runtime.checkpoints import ARCH_VERSIONS, read_checkpoint, weights_hash, zoo_state
from agents.train.navigation_checkpoint import KIND as NAVIGATION
from agents.train.navigation_checkpoint import features_digest

DTYPE = torch.float16  # half precision: half the bytes; the measured metrics are the rounded weights'


# --- the file -------------------------------------------------------------------------------------------
def export_weights(state: dict[str, torch.Tensor], path: Path, meta: dict[str, str] | None = None) -> str:
    """Write ``state`` to ``path`` as safetensors, floating point in :data:`DTYPE`, integers as they are;
    returns the file's SHA-256. A tensor shared under several names (SARPN's encoder is also its depth
    network's) is stored once, the other names listed in the metadata's ``aliases``. Refuses a weight that half
    precision cannot hold (it would become inf)."""
    out, aliases, seen = {}, {}, {}
    for k in sorted(state):
        v = state[k].detach().cpu()
        where = (v.untyped_storage().data_ptr(), v.storage_offset(), tuple(v.shape), tuple(v.stride()), v.dtype)
        if v.numel() and where in seen:
            aliases[k] = seen[where]
            continue
        seen[where] = k
        v = v.contiguous()
        if v.is_floating_point():
            half = v.to(DTYPE)
            if not torch.isfinite(half).all() and torch.isfinite(v).all():
                raise ValueError(f"weight {k}: values beyond float16's range ({v.abs().max().item():.3g})")
            v = half
        out[k] = v
    path.parent.mkdir(parents=True, exist_ok=True)
    save_file(out, str(path), metadata={**(meta or {}), ALIASES: json.dumps(aliases, sort_keys=True)})
    return file_sha256(path, memo=False)


def rounded(state: dict[str, torch.Tensor], folder: Path) -> tuple[dict[str, torch.Tensor], Path, str]:
    """``state`` through a safetensors file in ``folder`` and back: the weights exactly as the zoo serves them."""
    path = folder / "candidate.safetensors"
    sha = export_weights(state, path)
    return zoo_state(Entry("candidate", {"sha256": sha}, path)), path, sha


def n_params(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


# --- measuring --------------------------------------------------------------------------------------------
def measure_backbone(net: nn.Module, preset: str, data: str | None, config: dict) -> dict[str, dict]:
    """Depth metrics of ``net`` on the run's fixed val and test states, in float32 (the same samples as
    ``pretrain``: ``val_states`` seeded ``seed + 1``, ``test_states`` seeded ``seed + 2``), and with a centre
    head its detections' COCO metrics (``detection``: over the instances the task counts as visible)."""
    from agents.perception.data import PerceptionSamples, fixed_sample
    from agents.perception.scoring import evaluate

    p, root = get_preset(preset), data_dir(data) / preset
    out = {}
    for split, n, seed in (("val", config["val_states"], config["seed"] + 1),
                           ("test", config["test_states"], config["seed"] + 2)):
        samples = PerceptionSamples(p, root, split, objects=net.centres is not None)
        ks = fixed_sample(len(samples), n, seed)
        scores = evaluate(net, samples, ks, torch.device("cpu"), "off")
        out[split] = {**scores["depth"], "states": int(len(ks))}
        if "centres" in scores:
            out[split]["detection"] = scores["centres"]
        samples.close()
    return out


def measure_agent(ck: dict, state: dict[str, torch.Tensor], data: str | None, features: str,
                  threads: int = 1, allow_dirty: bool = False) -> dict[str, dict]:
    """SR and SPL of the agent with weights ``state`` on every val and test episode (argmax actions)."""
    from agents.config import EvalArgs
    from agents.evaluate.run import eval_agent

    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "rounded.pt"
        torch.save({**ck, "state": state}, path)
        for split in ("val", "test"):
            r = eval_agent(EvalArgs(method=ck["arch"]["method"], checkpoint=str(path), split=split,
                                    preset=ck["preset"], data_dir=data, features=features, out=str(Path(tmp) / split),
                                    threads=threads, allow_dirty=allow_dirty))
            records = Summary.from_json((Path(tmp) / split / "records.json").read_text())
            out[split] = {"SR": r["table"]["all"]["SR"], "SPL": r["table"]["all"]["SPL"], "episodes": r["episodes"],
                          "successes": success_bits(records)}
    return out


def success_bits(summary: Summary) -> str:
    """Each episode's success, in the records' order, as hex (400 episodes: 100 digits): so that another
    machine's evaluation can say how many outcomes differ, not only whether the rate does."""
    bits = np.packbits(np.array([r.success > 0 for r in summary.results], dtype=bool))
    return bits.tobytes().hex()


def outcomes_differ(a: str, b: str, n: int) -> int:
    """How many of the first ``n`` episodes' outcomes differ between two :func:`success_bits` strings."""
    x = np.unpackbits(np.frombuffer(bytes.fromhex(a), np.uint8))[:n]
    y = np.unpackbits(np.frombuffer(bytes.fromhex(b), np.uint8))[:n]
    return int((x != y).sum()) if len(x) == len(y) else n


def score(kind: str, metrics: dict) -> float:
    """The val number that chooses between versions, higher is better: SR, AP50 for a detector, or minus
    AbsRel for depth."""
    if kind == "detector":
        return metrics["val"]["detection"]["AP50"]
    return metrics["val"]["SR"] if kind == "agent" else -metrics["val"]["AbsRel"]


DETECTOR_PREFIX = "detector-"  # a zoo name of this prefix takes a SARPN run's centre head alone


def head_state(state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """The centre head's tensors of a SARPN state (what a ``detector-*`` entry's file holds)."""
    head = {k: v for k, v in state.items() if k.startswith("centres.")}
    if not head:
        raise ValueError("this SARPN run has no centre head (pretrain depth --centre-weight > 0): no detector")
    return head


def backbone_of(zoo: Zoo, weights: str) -> str | None:
    """The backbone entry whose (rounded) weights hash is ``weights``, or None."""
    return next((e.key for e in zoo.entries() if e.record["kind"] == "backbone"
                 and e.record.get("weights_hash") == weights), None)


# --- what an entry depends on ---------------------------------------------------------------------------
def store_dependencies(zoo: Zoo, ck: dict, data: str | None) -> dict[str, Any]:
    """The backbone and detector entries an agent's store was built from, its precision and its digest."""
    preset, store = ck["preset"], ck["args"]["features"]
    root = data_dir(data) / preset
    rooms = list(get_preset(preset).rooms)
    stamps: dict[str, dict] = {}
    for room in rooms:
        meta = store_folder(root, store, room) / META
        if not meta.is_file():
            raise ZooError(meta, f"store {store!r} has no room {room}: the zoo records what an agent was scored on",
                           f"build it: `acrg-bench features --preset {preset} --checkpoint zoo:sarpn-{preset}.N "
                           f"--store {store}`, N the backbone version it was made from")
        stamps[room] = json.loads(meta.read_text())["stamps"]
    weights = {s["checkpoint"] for s in stamps.values()}
    backbone = [key for key in (backbone_of(zoo, w) for w in weights) if key]
    if len(weights) != 1 or not backbone:
        raise ZooError(root / "features" / store, f"built from backbone weights {sorted(weights)}, none of them a zoo "
                                                  "entry's", "rebuild the store from a zoo backbone "
                                                  f"(`acrg-bench features --checkpoint zoo:sarpn-{preset}`)")
    detector = next(iter(stamps.values()))["detector"]
    det_entry = None
    if detector not in ("oracle", "oracle-noisy"):
        hashes = {json.loads(s["detector_settings"]).get("weights") for s in stamps.values()}
        if hashes == {"backbone"}:  # the backbone's own centre head: the detector entry of that backbone
            hashes = {zoo.entry(backbone[0]).record["weights_hash"]}
        found = [e.key for e in sorted(zoo.entries(), key=lambda e: -e.version)
                 if e.record["kind"] == "detector" and e.record.get("weights_hash") in hashes]
        if not found:
            raise ZooError(root / "features" / store, f"its detector {detector!r} is not a zoo entry",
                           f"add the detector to the zoo first (`acrg-bench zoo add RUN --name "
                           f"{DETECTOR_PREFIX}{preset}` for a backbone's centre head)")
        det_entry = found[0]
    return {"entries": {"backbone": backbone[0], "detector": det_entry},
            "store": {"name": store, "detector": detector, "precision": next(iter(stamps.values())).get("precision"),
                      "digest": features_digest(root, store, rooms), "rooms": len(rooms),
                      "room_stamps": {room: stamp_digest(st) for room, st in stamps.items()}}}


def stamp_digest(stamps: dict) -> str:
    """16 hex digits of one room's store stamps: equal on two machines exactly when the room was built from the
    same backbone, detector, precision and cache content (the arrays may still differ in the last bits)."""
    return hashlib.sha256(json.dumps(stamps, sort_keys=True).encode()).hexdigest()[:16]


# --- add ------------------------------------------------------------------------------------------------
def add(run: str | Path, name: str, data: str | None = None, root: str | Path | None = None,
        allow_dirty: bool = False, threads: int = 1) -> Entry:
    """Export ``run``'s ``best.pt`` as the next version of ``name``; see the module docstring.

    Raises:
        DirtyTree: a run trained from a dirty tree, or measured from one (unless ``allow_dirty``).
        ZooError: a candidate worse on val than the current version, a size past the budget, a store not built
            from a zoo backbone.
    """
    result_stamp("a zoo entry", allow_dirty)  # it is measured by this checkout's code: refused before any reading
    torch.set_num_threads(threads)
    run = Path(run)
    zoo = Zoo(root)
    ck = read_checkpoint(run / "best.pt", (PERCEPTION, NAVIGATION), "zoo add takes a run folder with its best.pt")
    config = json.loads((run / "config.json").read_text())
    refuse_dirty(run / "config.json", config.get("dirty"), allow_dirty, "a zoo entry",
                 f"trained from a dirty tree ({config.get('commit')}+dirty)", "retrain it from a clean commit")
    kind, net = _build(ck)
    if name.startswith(DETECTOR_PREFIX):
        if kind != "backbone":
            raise ValueError(f"zoo name {name!r} is a detector's, and {run} is an agent run")
        kind = "detector"
    net.load_state_dict(ck["state"])
    version = zoo.next_version(name)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        state, path, sha = rounded(net.state_dict(), Path(tmp))
        net.load_state_dict(state)
        net.eval()
        if kind == "agent":
            depends = store_dependencies(zoo, ck, data)
            metrics = measure_agent(ck, state, data, ck["args"]["features"], threads, allow_dirty)
        elif kind == "detector":  # the head alone in the file; the encoder it reads is the backbone entry's
            backbone = backbone_of(zoo, weights_hash(state))
            if backbone is None:
                raise ZooError(zoo.path, f"{run}'s weights are no backbone entry's: a detector entry holds the "
                                         "centre head of a zoo backbone", f"add the backbone first (`acrg-bench zoo "
                                         f"add {run} --name sarpn-{ck['preset']}`)")
            _, path, sha = rounded(head_state(state), Path(tmp) / "head")
            depends = {"entries": {"backbone": backbone}}
        else:
            depends = {"entries": {}}
        if kind != "agent":  # a backbone and its head alone are measured alike: depth and the head's boxes
            metrics = {**measure_backbone(net, ck["preset"], data, config), "sample_seed": config["seed"]}
        depends["data"] = data_digests(ck["preset"])
        record = _record(name, version, kind, ck, config, run, net, state, sha, metrics, depends)
        if kind == "detector":  # its file's parameters; weights_hash stays the whole network's that detects
            record["params"] = n_params(net.centres)
        record["metrics"]["seconds"] = round(time.perf_counter() - t0, 1)
        record["measured_with"]["allow_dirty"] = allow_dirty
        current = zoo.manifest["current"].get(name)
        if current is not None:
            old = zoo.entry(f"{name}.{current}").record
            if score(kind, metrics) < score(kind, old["metrics"]):
                raise ZooError(zoo.path, f"candidate {name}.{version} is worse on val than {name}.{current} "
                                         f"({_val(kind, metrics)} vs {_val(kind, old['metrics'])}): refused",
                               "train longer, or keep the current version")
        return zoo.add(record, path)


def _build(ck: dict) -> tuple[str, nn.Module]:
    """(``backbone`` | ``agent``, the fresh module) of a checkpoint."""
    if ck["kind"] == PERCEPTION:
        from agents.perception.perception_net import PerceptionNet

        if ck["arch"].get("model") != "sarpn":
            raise ValueError(f"zoo add takes SARPN (pretrain depth) and agent runs; this is {ck['arch']}")
        return "backbone", PerceptionNet(**{k: v for k, v in ck["arch"].items() if v is not None})
    if ck["kind"] == NAVIGATION:
        from agents.methods.registry import build

        return "agent", build(ck["arch"]["method"], ck["arch"]["variant"])
    raise ValueError(f"checkpoint kind {ck['kind']!r}; zoo add takes perception or navigation runs")


def _record(name: str, version: int, kind: str, ck: dict, config: dict, run: Path, net: nn.Module,
            state: dict[str, torch.Tensor], sha: str, metrics: dict, depends: dict) -> dict[str, Any]:
    method = ck["arch"].get("method") or ck["arch"].get("model")
    prev = config.get("continued_from")
    if kind == "agent":
        done = {"a3c_episodes": int(ck["counters"]["episodes"])}  # imitation's rounds are in checkpoint.best
        result = json.loads((run / "result.json").read_text()) if (run / "result.json").is_file() else {}
        wall = result.get("wall", ck["counters"]["wall"])  # the whole run's, not the best checkpoint's moment
    else:
        done = {"steps": int(config["steps"])}
        result = json.loads((run / "metrics.json").read_text()) if (run / "metrics.json").is_file() else {}
        wall = result.get("train_seconds")
    cumulative = {k: v + int((prev or {}).get("cumulative", {}).get(k, 0)) for k, v in done.items()}
    record = {"name": name, "version": version, "kind": kind, "checkpoint_kind": ck["kind"], "method": method,
              "variant": ck["arch"].get("variant"), "preset": ck["preset"], "arch": ck["arch"],
              "arch_version": ck.get("arch_version", 1) if kind == "agent" else ARCH_VERSIONS[method],  # as trained
              "sha256": sha, "dtype": str(DTYPE).removeprefix("torch."),
              "params": n_params(net), "weights_hash": weights_hash(state),
              "training": {"command": config.get("command"), "commit": config.get("commit"),
                           "dirty": config.get("dirty"), "machine": config.get("machine"), "wall_seconds": wall,
                           "run": str(run), "this_run": done},
              "cumulative": cumulative, "continued_from": prev and {k: prev[k] for k in ("entry", "sha256")},
              "metrics": {**metrics, "precision": "fp32", "with": "the stored float16 weights, widened to float32"},
              "depends": depends, "added": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
              "measured_with": {k: v for k, v in code_version().items() if k in ("commit", "dirty", "machine")}}
    if kind == "agent":  # what eval needs of a checkpoint beside the weights
        record["checkpoint"] = {"args": {"features": ck["args"]["features"], "seed": ck["args"]["seed"]},
                                "counters": ck["counters"], "best": ck.get("best"),
                                "pretrained": ck.get("pretrained") or []}
    return record


def _val(kind: str, metrics: dict) -> str:
    if kind == "detector":
        return f"val AP50 {metrics['val']['detection']['AP50']:.4f}"
    return f"val SR {metrics['val']['SR']:.4f}" if kind == "agent" else f"val AbsRel {metrics['val']['AbsRel']:.4f}"


# --- list -----------------------------------------------------------------------------------------------
def list_rows(root: str | Path | None = None) -> list[str]:
    """One line per entry: key (``*`` current), kind, params, MB, cumulative count, val and test numbers."""
    zoo = Zoo(root)
    lines = [f"zoo {zoo.root}: {len(zoo.manifest['entries'])} entries, {zoo.size() / 1e6:.1f} MB"]
    for e in zoo.entries():
        r = e.record
        mark = "*" if zoo.manifest["current"].get(r["name"]) == r["version"] else " "
        m = r["metrics"]
        if r["kind"] == "agent":
            nums = f"val SR {m['val']['SR']:.3f} test SR {m['test']['SR']:.3f}"
        elif r["kind"] == "detector":
            nums = (f"val AP50 {m['val']['detection']['AP50']:.3f} test AP50 {m['test']['detection']['AP50']:.3f} "
                    f"mAP {m['test']['detection']['mAP']:.3f}")
        else:
            nums = (f"val AbsRel {m['val']['AbsRel']:.3f} test AbsRel {m['test']['AbsRel']:.3f} "
                    f"delta1 {m['test']['delta1']:.3f}")
        count = ", ".join(f"{v} {k}" for k, v in r["cumulative"].items())
        lines.append(f"{mark} {PREFIX}{e.key:<16} {r['kind']:<8} {r['params'] / 1e6:6.2f} M params "
                     f"{r['bytes'] / 1e6:6.1f} MB  {count:<16} {nums}")
    return lines


# --- compare --zoo --------------------------------------------------------------------------------------
TOLERANCE_SR = 0.02  # |SR - the manifest's| allowed on another machine: 8 of 400 episodes (docs/results/zoo)


def compatible_rooms(entry: Entry, root: Path, store: str, rooms: list[str]) -> list[str]:
    """The rooms of ``rooms`` whose local store stamps differ from those the entry was scored on (empty: the
    store is this entry's on those rooms, whatever preset it was built for)."""
    want = entry.record["depends"]["store"]["room_stamps"]
    bad = []
    for room in rooms:
        meta = store_folder(root, store, room) / META
        have = stamp_digest(json.loads(meta.read_text())["stamps"]) if meta.is_file() else None
        if have != want.get(room):
            bad.append(room)
    return bad


def require_compatible(entry: Entry, root: Path, store: str, rooms: list[str]) -> None:
    """Raise the ZooError that names the rooms of ``rooms`` not built as ``entry``'s store, and the build command."""
    if bad := compatible_rooms(entry, root, store, rooms):
        raise ZooError(root / "features" / store, f"rooms {bad} were not built as {entry.key}'s store (other "
                                                  "backbone, detector, precision or cache)",
                       f"build it: `acrg-bench features --preset {root.name} --checkpoint "
                       f"{PREFIX}{entry.record['depends']['entries']['backbone']} --store {store}`")


def compare_zoo(args, progress: bool = True) -> dict:
    """``compare --zoo``: each method's current zoo agent (``<method>-<preset>``, the preset whose episodes
    ``args.preset`` uses) evaluated on ``args.split`` on the store it records, beside the manifest's number.

    Nothing is trained. The table is labelled ZOO AGENTS, ONE SEED EACH and is not Table I. ``random`` (no
    weights) is evaluated as it is. A store whose stamps differ from the entry's on the split's rooms is an
    error naming the rooms and the command that builds a compatible one. Refused from a dirty tree unless
    ``args.allow_dirty`` (then stamped in zoo.json and the caption).
    """
    from agents.config import EvalArgs
    from agents.evaluate.compare import dirty_note
    from agents.evaluate.run import eval_agent
    from agents.evaluate.tables import aggregate

    stamp = result_stamp("a zoo comparison", args.allow_dirty)
    preset = get_preset(args.preset)
    owner = preset.frozen_from or preset.name
    root = data_dir(args.data_dir) / preset.name
    out = Path(args.out) if args.out else Path("results") / preset.name / "zoo"
    zoo = Zoo()
    rows: dict[str, dict] = {}
    agents = {m: zoo.resolve(f"{PREFIX}{m}-{owner}") for m in args.methods
              if m != "random" and f"{m}-{owner}" in zoo.manifest["current"]}
    missing = [m for m in args.methods if m != "random" and m not in agents]
    rooms = preset.split_rooms(args.split)
    for method in args.methods:
        entry = agents.get(method)
        if method != "random" and entry is None:
            continue
        store = entry.record["depends"]["store"]["name"] if entry else next(
            (e.record["depends"]["store"]["name"] for e in agents.values()), args.features)
        if entry is not None:
            require_compatible(entry, root, store, rooms)
        folder = out / (entry.key if entry else "random") / f"eval-{args.split}"
        r = eval_agent(EvalArgs(method=method, checkpoint=entry.ref if entry else None, split=args.split,
                                preset=preset.name, data_dir=args.data_dir, features=store, out=str(folder),
                                envs=args.envs, episodes=args.episodes, threads=args.threads,
                                allow_dirty=args.allow_dirty))
        summary = Summary.from_json((folder / "records.json").read_text())
        row = {"entry": entry.key if entry else None, "store": store, "aggregate": aggregate([summary], args.seed),
               "SR": r["table"]["all"]["SR"], "SPL": r["table"]["all"]["SPL"], "episodes": r["episodes"]}
        shipped = entry.record["metrics"].get(args.split) if entry else None
        if shipped and not args.episodes:
            row.update(manifest_SR=shipped["SR"], difference=row["SR"] - shipped["SR"],
                       outcomes_differ=outcomes_differ(success_bits(summary), shipped["successes"], r["episodes"]),
                       within_tolerance=abs(row["SR"] - shipped["SR"]) <= TOLERANCE_SR)
        rows[method] = row
    caption = (f"ZOO AGENTS, ONE SEED EACH (not Table I: no repeats, no training): {preset.name} preset, {args.split} "
               f"split, {next(iter(rows.values()))['episodes'] if rows else 0} episodes"
               + (" (REDUCED SCALE)" if preset.name != "paper" else "")
               + (f"; no zoo agent for {', '.join(missing)}" if missing else "")
               + (f"; {args.note}" if args.note else "") + dirty_note(stamp))
    record = {"preset": preset.name, "split": args.split, "caption": caption, "rows": rows, "missing": missing,
              "tolerance_SR": TOLERANCE_SR, **stamp, "machine": machine()}
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "zoo.json", json.dumps(record, indent=1) + "\n")
    atomic_write(out / "zoo.md", zoo_markdown(record))
    return {**record, "out": str(out)}


def zoo_markdown(record: dict) -> str:
    """The zoo table: SR with its bootstrap interval and SPL, beside the manifest's SR and how many outcomes differ."""
    lines = [f"**{record['caption']}**", "",
             "| method | zoo entry | SR (%) [95 % CI] | SPL | manifest SR (%) | difference | outcomes differ |",
             "|---|---|---|---|---|---|---|"]
    for method, r in record["rows"].items():
        ci = r["aggregate"]["all"]["SR"]["ci95"] or (float("nan"), float("nan"))
        shipped = f"{100 * r['manifest_SR']:.1f}" if "manifest_SR" in r else "-"
        diff = f"{100 * r['difference']:+.1f}" if "difference" in r else "-"
        differ = f"{r['outcomes_differ']} of {r['episodes']}" if "outcomes_differ" in r else "-"
        lines.append(f"| {method} | {r['entry'] or '-'} | {100 * r['SR']:.1f} [{100 * ci[0]:.1f}, {100 * ci[1]:.1f}] "
                     f"| {r['SPL']:.3f} | {shipped} | {diff} | {differ} |")
    return "\n".join(lines) + "\n"


# --- measure --------------------------------------------------------------------------------------------
TOLERANCE_METRIC = 0.005  # |a depth or detection number - the manifest's| allowed on another machine (fp32 sums)


def sample_seed(record: dict) -> int:
    """The seed of a backbone entry's fixed val and test samples: recorded since ``zoo measure``, else the
    ``--seed`` of its training command (``pretrain``'s default 0)."""
    if "sample_seed" in record["metrics"]:
        return int(record["metrics"]["sample_seed"])
    words = (record["training"].get("command") or "").split()
    return int(words[words.index("--seed") + 1]) if "--seed" in words else 0


def _flat(metrics: dict, prefix: str = "") -> dict[str, float]:
    """The scalar numbers of a metrics dict by dotted name (``detection.AP50``); counts and lists left out."""
    out: dict[str, float] = {}
    for k, v in metrics.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        elif isinstance(v, float):
            out[f"{prefix}{k}"] = v
    return out


def measure(ref: str, data: str | None = None, threads: int = 1, allow_dirty: bool = False,
            out: str | Path | None = None) -> dict:
    """``zoo measure NAME[.V]``: an entry's val and test numbers measured again from the zoo's file alone, beside
    the manifest's, so that another machine (or a later commit) can check what the zoo says.

    A backbone or detector is scored on its fixed samples (the same states, seed and float32 as ``zoo add``); an
    agent on every val and test episode of the store it records, which must have the entry's stamps on those
    rooms. Each number is within tolerance when it differs from the manifest's by at most
    :data:`TOLERANCE_METRIC` (SR: :data:`TOLERANCE_SR`). Writes ``measure.json`` and ``measure.md`` to ``out`` (default
    ``results/zoo-measure/<entry>``); refused from a dirty tree unless ``allow_dirty``.
    """
    stamp = result_stamp("a zoo measurement", allow_dirty)
    torch.set_num_threads(threads)
    zoo = Zoo()
    entry = zoo.resolve(ref if ref.startswith(PREFIX) else PREFIX + ref)
    rec = entry.record
    t0 = time.perf_counter()
    if rec["kind"] == "agent":
        metrics, tolerance = _measure_agent(entry, data, threads, allow_dirty), TOLERANCE_SR
    else:
        metrics, tolerance = _measure_backbone(entry, data), TOLERANCE_METRIC
    rows = {}
    for split in ("val", "test"):
        shipped, now = _flat(rec["metrics"][split]), _flat(metrics[split])
        rows[split] = {k: {"manifest": shipped[k], "now": now[k], "difference": now[k] - shipped[k]}
                       for k in shipped if k in now}
        if rec["kind"] == "agent":
            rows[split]["outcomes_differ"] = outcomes_differ(metrics[split]["successes"],
                                                             rec["metrics"][split]["successes"],
                                                             metrics[split]["episodes"])
    worst = max(abs(r["difference"]) for split in rows.values() for k, r in split.items()
                if isinstance(r, dict) and "per_category" not in k)  # one small category's AP may tie-break
    record = {"entry": entry.key, "kind": rec["kind"], "sha256": rec["sha256"], "rows": rows,
              "max_difference": worst, "tolerance": tolerance, "within_tolerance": worst <= tolerance,
              "seconds": round(time.perf_counter() - t0, 1), **stamp, "machine": machine(), "threads": threads}
    folder = Path(out) if out else Path("results") / "zoo-measure" / entry.key
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write(folder / "measure.json", json.dumps(record, indent=1) + "\n")
    atomic_write(folder / "measure.md", measure_markdown(record))
    return {**record, "out": str(folder)}


def _measure_backbone(entry: Entry, data: str | None) -> dict[str, dict]:
    from agents.perception.perception_net import PerceptionNet

    rec = entry.record
    state = zoo_state(entry)
    if rec["kind"] == "detector":  # the head alone in its file: on the encoder of the backbone it names
        state = {**zoo_state(Zoo().entry(rec["depends"]["entries"]["backbone"])), **state}
    net = PerceptionNet(**{k: v for k, v in rec["arch"].items() if v is not None})
    net.load_state_dict(state)
    net.eval()
    config = {"val_states": rec["metrics"]["val"]["states"], "test_states": rec["metrics"]["test"]["states"],
              "seed": sample_seed(rec)}
    return measure_backbone(net, rec["preset"], data, config)


def _measure_agent(entry: Entry, data: str | None, threads: int, allow_dirty: bool) -> dict[str, dict]:
    from agents.runtime.checkpoints import zoo_checkpoint

    rec = entry.record
    store = rec["depends"]["store"]["name"]
    preset = get_preset(rec["preset"])
    root = data_dir(data) / preset.name
    rooms = [r for split in ("val", "test") for r in preset.split_rooms(split)]
    require_compatible(entry, root, store, rooms)
    ck = zoo_checkpoint(entry.ref, NAVIGATION)
    return measure_agent(ck, ck["state"], data, store, threads, allow_dirty)


def measure_markdown(record: dict) -> str:
    """The measurement as a table: each number of val and test, the manifest's, now, and the difference."""
    lines = [f"**zoo measure {record['entry']}** ({record['kind']}, sha256 {record['sha256'][:12]}): max |difference| "
             f"{record['max_difference']:.4g}, tolerance {record['tolerance']} -> "
             f"{'within' if record['within_tolerance'] else 'OUTSIDE'}; {record['machine']['cpu']}, "
             f"{record['seconds']:.0f} s", "",
             "| split | number | manifest | now | difference |", "|---|---|---|---|---|"]
    for split, rows in record["rows"].items():
        for k, r in rows.items():
            if isinstance(r, dict) and "per_category" not in k:
                lines.append(f"| {split} | {k} | {r['manifest']:.4f} | {r['now']:.4f} | {r['difference']:+.4f} |")
        if "outcomes_differ" in rows:
            lines.append(f"| {split} | outcomes differ | | {rows['outcomes_differ']} | |")
    return "\n".join(lines) + "\n"
