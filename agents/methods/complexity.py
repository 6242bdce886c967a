"""Parameters per component (transformer, graph, policy, other), as the ACRG paper's complexity table splits them.

The paper's numbers are what ``thop.profile`` reports: it counts the parameters of the layers it
has a rule for (``Linear``, ``Conv``, ``LayerNorm``, ``LSTM``) and nothing for
``nn.MultiheadAttention`` (its ``in_proj`` is its own parameter and its ``out_proj`` is a
``NonDynamicallyQuantizableLinear``, a type thop does not match). ``attention=False`` reproduces
that convention; the default counts every parameter. The table's FLOPs column is thop's
multiply-accumulates under the same rules.
"""

from __future__ import annotations

from collections.abc import Mapping

from torch import nn

COMPONENTS = ("transformer", "graph", "policy", "other")
DEFAULT_PARTS: Mapping[str, tuple[str, ...]] = {"transformer": ("transformer",), "graph": ("graph",)}
"""Which children of ``model.visual`` make up each component; a Visual overrides it with a ``components`` attribute."""

PAPER_PARAMETERS: dict[str, dict[str, int]] = {
    "org": {"transformer": 0, "graph": 74_931, "policy": 9_612_423, "other": 39_110, "all": 9_726_464},
    "vtnet": {"transformer": 1_057_280, "graph": 0, "policy": 9_743_495, "other": 236_921, "all": 11_037_696},
    "acrg": {"transformer": 528_896, "graph": 148_630, "policy": 9_743_495, "other": 172_928, "all": 10_594_549},
}
"""The paper's complexity table, Params columns (thop's convention: attention weights not counted)."""


def _count(module: nn.Module, attention: bool) -> int:
    skip = set()
    if not attention:
        skip = {id(p) for m in module.modules() if isinstance(m, nn.MultiheadAttention) for p in m.parameters()}
    return sum(p.numel() for p in module.parameters() if id(p) not in skip)


def component_parameters(model: nn.Module, *, attention: bool = True) -> dict[str, int]:
    """Parameters of a navigation model per component, plus ``all``.

    Args:
        model: a model with ``visual`` and ``policy`` children (``NavigationModel``, ``ReactiveModel``).
        attention: count ``nn.MultiheadAttention`` parameters (False: the paper's thop convention).

    Returns:
        ``{"transformer", "graph", "policy", "other", "all"}`` -> parameter count; ``other`` is the
        visual part outside the named components.

    Raises:
        ValueError: the model lacks ``visual`` or ``policy``, or a component names a missing child.
    """
    visual, policy = getattr(model, "visual", None), getattr(model, "policy", None)
    if not isinstance(visual, nn.Module) or not isinstance(policy, nn.Module):
        raise ValueError(f"{type(model).__name__} has no 'visual' and 'policy' modules; component_parameters "
                         "expects a NavigationModel-like model")
    parts = getattr(visual, "components", DEFAULT_PARTS)
    out = dict.fromkeys(COMPONENTS, 0)
    for component, names in parts.items():
        if component not in COMPONENTS:
            raise ValueError(f"{type(visual).__name__}.components names {component!r}; expected one of {COMPONENTS}")
        for name in names:
            child = getattr(visual, name, None)
            if child is None and parts is not DEFAULT_PARTS:
                raise ValueError(f"{type(visual).__name__}.components[{component!r}] names {name!r}, "
                                 "which is not a child module")
            if child is not None:
                out[component] += _count(child, attention)
    out["policy"] = _count(policy, attention)
    total_visual = _count(visual, attention)
    out["other"] = total_visual - out["transformer"] - out["graph"]
    out["all"] = total_visual + out["policy"]
    return out
