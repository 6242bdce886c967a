"""How far two builds of one store from one zoo backbone differ, and whether a zoo agent notices.

    python -m bench.experiments.store_agreement --preset mini --backbone zoo:sarpn-mini --agent zoo:acrg-mini
        [--rooms Kitchen_22 Bathroom_22 ...] [--threads 1 2] [--out docs/results/zoo/agreement.json]

Builds the store of ``--rooms`` (default: the preset's test rooms) from ``--backbone`` once per thread count of
``--threads`` (float32, one process), each into its own store folder under a temporary copy of the caches'
data folder, then reports per array the largest absolute difference and the largest difference in float16
units in the last place (ULP). With ``--agent`` it evaluates that zoo agent on the test episodes of those rooms
on each build and counts the episodes whose outcome differs. A second kind of CPU is compared by running this
on it and comparing the JSON outputs' digests (``array_sha256``). Prints the machine first.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from acrg_bullet.data.features import FeatureStore, store_folder
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.roomspec.folders import checkout_commit
from bench.common import machine


def ulps(a: np.ndarray, b: np.ndarray) -> int:
    """The largest distance between two float16 arrays in representable float16 steps."""
    ia, ib = (x.astype(np.float16).view(np.int16).astype(np.int32) for x in (a, b))
    ia = np.where(ia < 0, -32768 - ia, ia)  # sign-magnitude to a monotone integer line
    ib = np.where(ib < 0, -32768 - ib, ib)
    return int(np.abs(ia - ib).max()) if ia.size else 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--preset", default="mini")
    p.add_argument("--data-dir", default=None)
    p.add_argument("--backbone", default="zoo:sarpn-mini")
    p.add_argument("--agent", default=None, help="a zoo agent evaluated on each build (e.g. zoo:acrg-mini)")
    p.add_argument("--rooms", nargs="*", default=None)
    p.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    p.add_argument("--out", default=None, help="JSON to write")
    a = p.parse_args()
    print(machine())
    import torch

    from agents.config import EvalArgs, FeaturesArgs
    from agents.evaluate.run import eval_agent
    from agents.perception.extract import extract

    preset = get_preset(a.preset)
    rooms = a.rooms or preset.split_rooms("test")
    src = data_dir(a.data_dir) / preset.name
    result: dict = {"machine": machine(), "commit": checkout_commit(), "backbone": a.backbone, "rooms": rooms,
                    "builds": {}}
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / preset.name
        root.mkdir()
        for f in src.glob("*"):  # the caches and episode files, linked: the builds write only their stores
            if f.is_file() and f.suffix in (".h5", ".json"):
                (root / f.name).symlink_to(f)
        for t in a.threads:
            t0 = time.perf_counter()
            extract(FeaturesArgs(preset=preset.name, data_dir=tmp, checkpoint=a.backbone, rooms=rooms, threads=t,
                                 store=f"t{t}"), progress=False)
            result["builds"][t] = {"seconds": round(time.perf_counter() - t0, 1), "torch_threads": t}
        first, rest = a.threads[0], a.threads[1:]
        arrays: dict = {}
        for room in rooms:
            stores = {t: FeatureStore(store_folder(root, f"t{t}", room)) for t in a.threads}
            for name in stores[first].specs:
                base = np.asarray(stores[first]._arrays[name][0])
                row = arrays.setdefault(name, {"max_abs": 0.0, "max_ulp": 0, "elements_differing": 0, "elements": 0,
                                               "max_value": 0.0})
                row["elements"] += int(base.size)
                top = float(np.abs(base.astype(np.float32)).max()) if base.size else 0.0
                row["max_value"] = max(row["max_value"], top)
                for t in rest:
                    other = np.asarray(stores[t]._arrays[name][0])
                    d = np.abs(base.astype(np.float32) - other.astype(np.float32))
                    row["max_abs"] = max(row["max_abs"], float(d.max()) if d.size else 0.0)
                    row["max_ulp"] = max(row["max_ulp"], ulps(base, other) if base.dtype == np.float16 else 0)
                    row["elements_differing"] += int((d > 0).sum())
            for t, s in stores.items():
                h = hashlib.sha256()
                for name in sorted(s.specs):
                    h.update(np.ascontiguousarray(s._arrays[name][0]).tobytes())
                result["builds"][t].setdefault("array_sha256", {})[room] = h.hexdigest()[:16]
        result["arrays"] = arrays
        if a.agent:
            torch.set_num_threads(1)
            outcomes = {}
            for t in a.threads:
                r = eval_agent(EvalArgs(method=a.agent.split(":")[1].split("-")[0], checkpoint=a.agent, split="test",
                                        preset=preset.name, data_dir=tmp, features=f"t{t}",
                                        out=str(Path(tmp) / f"eval-{t}")))
                recs = json.loads((Path(tmp) / f"eval-{t}" / "records.json").read_text())["results"]
                outcomes[t] = [x["success"] for x in recs]
                result["builds"][t]["test_SR"] = r["table"]["all"]["SR"]
                result["builds"][t]["episodes"] = r["episodes"]
            result["episodes_differing"] = {t: int(sum(x != y for x, y in zip(outcomes[first], outcomes[t])))
                                            for t in rest}
    print(json.dumps(result, indent=1))
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
