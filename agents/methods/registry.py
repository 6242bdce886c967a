"""Method and variant names -> networks and agents (the one place that maps a name to a constructor).

``build(method, variant)`` gives the trainable network (``random`` has none); ``make_agent`` gives
an :class:`~acrg_bullet.task.agent.Agent` for any method, ``random`` included. ``acrg``'s variants
live in :mod:`agents.methods.acrg` (``VARIANTS``, ``build_acrg``), imported when first asked for.
"""

from __future__ import annotations

from torch import nn

from acrg_bullet.task.agent import Agent
from agents.methods.base import NavigationModel

METHODS = ("random", "bc", "bc-rnn", "org", "vtnet", "acrg")
CLONED_METHODS = ("bc", "bc-rnn")  # the floors: DAgger only, no A3C
# the methods with a transformer: imitation can pretrain it (the paper's attention stage) and DAgger freeze it
ATTENTION_METHODS = ("vtnet", "acrg")
ORG_DROPOUT = 0.5  # the rate of org's dropout variant (the public code's dropout_rate is 0)
ORG_MIN_SCORE = 0.3  # org's score-0.3 variant: a learned detector's rows under it read as absent (as ACRG's)
_FIXED_VARIANTS: dict[str, tuple[str, ...]] = {
    "random": ("random",),
    "bc": ("bc",),
    "bc-rnn": ("bc-rnn", "gt-rows", "gt-rows-visible"),
    "org": ("org", "dropout", "score-0.3"),
    "vtnet": ("vtnet", "vtnet-release", "vtnet-image", "score-0.3"),
}


def _check_method(method: str) -> None:
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; expected one of {', '.join(METHODS)}")


def variants(method: str) -> list[str]:
    """The variant names of ``method``; the first is its default (the method's own name)."""
    _check_method(method)
    if method == "acrg":
        from agents.methods.acrg import VARIANTS  # lazily: written separately, heavy variant table

        return list(VARIANTS)
    return list(_FIXED_VARIANTS[method])


def run_name(method: str, variant: str | None = None) -> str:
    """A run's name: ``method``, or ``method-variant`` for a variant other than the method's own (the default)."""
    return method if variant in (None, method) else f"{method}-{variant}"


def run_dirname(method: str, variant: str | None, seed: int, features: str = "oracle", base: str | None = None
                ) -> str:
    """A run folder's name: ``<run_name>-s<seed>``, with ``-<store>`` before the seed for a feature store
    other than ``oracle`` (so that runs of one method on other detections do not share a folder), and
    ``-<base>`` for a base recipe other than the preset's (:func:`agents.recipe.other_base`)."""
    store = "" if features == "oracle" else f"-{features}"
    return f"{run_name(method, variant)}{store}{'' if base is None else '-' + base}-s{seed}"


def check_variant(method: str, variant: str | None) -> str:
    """The variant's name (None: the method's default), checked: the one place that checks a method and variant.

    Raises:
        ValueError: an unknown method or variant; the message lists the valid names.
    """
    names = variants(method)
    variant = names[0] if variant is None else variant
    if variant not in names:
        raise ValueError(f"unknown variant {variant!r} of method {method!r}; expected one of {', '.join(names)}")
    return variant


def build(method: str, variant: str | None = None) -> nn.Module:
    """The network of ``method`` (and ``variant``; None: the default), freshly initialised.

    Returns:
        A :class:`~agents.methods.base.NavigationModel` (``org``, ``vtnet``, ``acrg``) or a
        :class:`~agents.methods.reactive.ReactiveModel` (``bc``) or a
        :class:`~agents.methods.recurrent.RecurrentModel` (``bc-rnn``); all have ``observations``,
        ``initial_state``, ``forward`` and ``forward_sequence``.

    Raises:
        ValueError: an unknown method or variant (the message lists the valid names), or ``random``,
            which has no network (use :func:`make_agent`).
    """
    variant = check_variant(method, variant)
    if method == "random":
        raise ValueError("method 'random' has no network to build; use make_agent('random', seed=...)")
    if method == "bc":
        from agents.methods.reactive import ReactiveModel

        return ReactiveModel()
    if method == "bc-rnn":
        from agents.methods.recurrent import VARIANTS, RecurrentModel

        return RecurrentModel(VARIANTS[variant])
    if method == "org":
        from agents.methods.org import ORGVisual

        # variant dropout: 0.5 on the image and fused maps, against the memorising of 12 train rooms
        return NavigationModel(ORGVisual(dropout=ORG_DROPOUT if variant == "dropout" else 0.0,
                                         min_score=ORG_MIN_SCORE if variant == "score-0.3" else 0.0))
    if method == "vtnet":
        from agents.methods.vtnet import VARIANTS, VTNetVisual

        return NavigationModel(VTNetVisual(**VARIANTS[variant]))
    from agents.methods.acrg import build_acrg

    return build_acrg(variant)


def make_agent(method: str, variant: str | None = None, *, model: nn.Module | None = None, seed: int = 0,
               greedy: bool = True, device: str | None = None) -> Agent:
    """An :class:`~acrg_bullet.task.agent.Agent` for ``method``.

    Args:
        method: one of :data:`METHODS`.
        variant: its variant (None: the default); checked even when ``model`` is given.
        model: trained network to act with (None: a fresh one from :func:`build`); ignored by ``random``.
        seed: the random stream of ``random``, and of sampling when ``greedy`` is False.
        greedy: argmax actions (evaluation) rather than sampled ones.
        device: where the network runs (None: where its parameters are).

    Raises:
        ValueError: an unknown method or variant.
    """
    variant = check_variant(method, variant)
    if method == "random":
        from agents.methods.random import RandomAgent

        return RandomAgent(seed)
    from agents.methods.agent import ModelAgent

    return ModelAgent(build(method, variant) if model is None else model, greedy=greedy, seed=seed, device=device)
