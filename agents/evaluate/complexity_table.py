"""The complexity table: multiply-accumulates of one step and parameters per component, beside the paper's.

One acting step (batch 1, train mode, so that no eval-only fast path hides a layer) is counted by
``torch.utils.flop_counter.FlopCounterMode`` per module; ``nn.LSTM`` counts nothing there, so its
``4 H (I + H)`` MACs per layer are added to the policy. FLOPs = 2 x MACs. Two conventions:

* ``all``: every counted operation (attention projections and products, the graph's ``Z_t . f``);
* ``thop``: only ``Linear`` and ``Conv`` layers outside ``nn.MultiheadAttention``, which is what
  ``thop.profile`` counts (it has no rule for attention nor for bare tensor products). The paper's
  complexity table is this convention, in MACs although its header says FLOPs: ACRG's "other"
  column (8,429,952) is exactly our thop count of the global conv, the output MLP and the action
  embedding, and its total 72,453,728 is within 1 % of ours (the rest: LayerNorms, which thop
  counts and FlopCounterMode does not).
"""

from __future__ import annotations

import torch
from torch import nn
from torch.utils.flop_counter import FlopCounterMode

from agents.methods.base import NavigationModel, one_hot_actions
from agents.methods.complexity import COMPONENTS, DEFAULT_PARTS, PAPER_PARAMETERS, component_parameters
from agents.methods.registry import build
from agents.methods.vtnet import all_rows

PAPER_MACS: dict[str, dict[str, int]] = {
    "org": {"transformer": 0, "graph": 1_642_168, "policy": 9_620_544, "other": 1_906_748, "all": 13_169_460},
    "vtnet": {"transformer": 78_879_744, "graph": 0, "policy": 9_751_616, "other": 14_804_352, "all": 103_435_712},
    "acrg": {"transformer": 39_464_960, "graph": 14_757_200, "policy": 9_751_616, "other": 8_429_952,
             "all": 72_453_728},
}
"""The paper's complexity table, FLOPs columns (thop's multiply-accumulates of one step)."""


def synthetic_observations(n: int = 1, seed: int = 0) -> dict[str, torch.Tensor]:
    """Store-shaped observations of ``n`` states, five real DETR rows and every ORG row filled (for counting)."""
    g = torch.Generator().manual_seed(seed)
    detr = torch.zeros(n, 100, 264)
    detr[..., 257] = 23
    detr[:, :5] = torch.rand(n, 5, 264, generator=g)
    detr[:, :5, 257] = torch.randint(1, 23, (n, 5), generator=g).float()
    detr[:, :5, 260:264] = torch.rand(n, 5, 4, generator=g).sort(-1).values * 300
    return {"target": torch.randint(0, 22, (n,), generator=g), "resnet": torch.randn(n, 512, 7, 7, generator=g),
            "detr": detr, "detr_depth": torch.rand(n, 100, 2, generator=g), "org": torch.rand(n, 22, 517, generator=g),
            "org_depth": torch.rand(n, 22, 2, generator=g)}


def lstm_macs(model: nn.Module) -> int:
    """Forward MACs of one step of the model's LSTM (0 without one): ``4 H (I + H)`` per layer."""
    if not isinstance(model, NavigationModel):
        return 0
    lstm = model.policy.lstm
    return sum(4 * lstm.hidden_size * ((lstm.input_size if i == 0 else lstm.hidden_size) + lstm.hidden_size)
               for i in range(lstm.num_layers))


def _inside(name: str, prefixes: list[str]) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def step_macs(model: nn.Module) -> dict[str, dict[str, int]]:
    """MACs of one step per component (``transformer``, ``graph``, ``policy``, ``other``, ``all``), both conventions.

    Returns:
        ``{"all": {component: MACs}, "thop": {component: MACs}}`` (see the module doc).
    """
    model = model.train()
    with FlopCounterMode(display=False, depth=None) as fc, all_rows(model.visual):  # VTNet: its 100 tokens
        model(synthetic_observations(), one_hot_actions(torch.tensor([-1])), model.initial_state(1))
    root = type(model).__name__
    counts = {k: sum(v.values()) // 2 for k, v in fc.get_flop_counts().items()}
    modules = dict(model.named_modules())
    attention = [n for n, m in modules.items() if isinstance(m, nn.MultiheadAttention)]
    leaves = [n for n, m in modules.items() if isinstance(m, (nn.Linear, nn.Conv2d, nn.Conv1d))
              and not _inside(n, attention)]
    parts = getattr(model.visual, "components", DEFAULT_PARTS)
    owner = {c: [f"visual.{n}" for n in names if n in dict(model.visual.named_children())]
             for c, names in parts.items()}
    out = {}
    for convention in ("all", "thop"):
        if convention == "all":
            total = {n: counts.get(f"{root}.{n}", 0) for n in ("visual", "policy")}
            comp = {c: sum(counts.get(f"{root}.{p}", 0) for p in owner.get(c, [])) for c in ("transformer", "graph")}
        else:
            def leaf_sum(prefix: str) -> int:
                return sum(counts.get(f"{root}.{n}", 0) for n in leaves if _inside(n, [prefix]))

            total = {n: leaf_sum(n) for n in ("visual", "policy")}
            comp = {c: sum(leaf_sum(p) for p in owner.get(c, [])) for c in ("transformer", "graph")}
        row = dict.fromkeys(COMPONENTS, 0)
        row.update(comp)
        row["policy"] = total["policy"] + lstm_macs(model)
        row["other"] = total["visual"] - comp["transformer"] - comp["graph"]
        row["all"] = row["transformer"] + row["graph"] + row["policy"] + row["other"]
        out[convention] = row
    return out


def complexity_rows(methods: list[str]) -> dict[str, dict]:
    """Per method (default variant): MACs of one step (both conventions), parameters, and the paper's."""
    rows = {}
    for method in methods:
        if method == "random":
            continue
        model = build(method)
        rows[method] = {"macs": step_macs(model), "parameters": component_parameters(model),
                        "parameters_thop": component_parameters(model, attention=False),
                        "paper_macs": PAPER_MACS.get(method), "paper_parameters": PAPER_PARAMETERS.get(method)}
    return rows


def complexity_markdown(rows: dict[str, dict]) -> str:
    """The complexity table: per method and component, MACs (ours thop / ours all / paper) and parameters."""
    head = "| Method | " + " | ".join(f"{c} MACs thop / all (paper) | {c} params thop (paper)"
                                     for c in (*COMPONENTS, "all")) + " |"
    lines = ["**Complexity** of one step (MACs; FLOPs = 2 x MACs) and parameters per component. thop: Linear and "
             "Conv layers outside attention, the paper's convention; all: every counted operation.", "", head,
             "|---|" + "---|" * (2 * (len(COMPONENTS) + 1))]
    for method, r in rows.items():
        cells = []
        for c in (*COMPONENTS, "all"):
            pm = (r["paper_macs"] or {}).get(c)
            pp = (r["paper_parameters"] or {}).get(c)
            cells.append(f"{r['macs']['thop'][c]:,} / {r['macs']['all'][c]:,} ({'-' if pm is None else f'{pm:,}'})")
            cells.append(f"{r['parameters_thop'][c]:,} ({'-' if pp is None else f'{pp:,}'})")
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
