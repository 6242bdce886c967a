"""The recipe of one ``acrg-bench train`` run: every setting, typed and in sections, resolved once.

:func:`resolve_recipe` is the one place that turns a preset, a method, its variant and the flags (a
:class:`~agents.config.TrainArgs`) into a :class:`Recipe`:

1. the method and variant are checked by the registry (:func:`~agents.methods.registry.check_variant`), the
   preset, the imitation mode and the backend against their lists;
2. every scale field left unset (None) takes its value from ``agents/recipes.toml`` in layers, later ones winning:
   the preset's ``train`` table, its table for the method, the method's table for every preset, then the named base
   recipe's table (``[base.paper]`` or ``[base.dagger]``; the preset names its default, ``--base`` another, and an
   explicit ``--warm-start`` the one it implies);
3. ``auto`` imitation becomes the paper's stages (bc: DAgger), ending with DAgger where ``warm_start``; where no
   attention pretraining comes first, the frozen-encoder settings are dropped (frozen, that encoder would keep its
   random initialisation).

``train`` saves the recipe as ``recipe.json`` beside ``config.json`` and ``acrg-bench train --show-recipe`` prints
it. The trainers still read flat arguments: :meth:`Recipe.train_args` gives them, each :class:`TrainArgs` field the
value of one recipe field (``config.json`` keeps that flat form, so old runs still compare and resume; a run from
before the base recipes resolves to its preset's default, which is what it ran).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import typing
from dataclasses import dataclass, field
from typing import Any, ClassVar

from acrg_bullet.data.parallel import Backend
from agents.config import RECIPES, TrainArgs, scale_fields, tables
from agents.methods.registry import ATTENTION_METHODS, CLONED_METHODS, check_variant

IMITATION_MODES = ("auto", "attention", "dagger", "attention+dagger", "none")


A3C_UPDATES = ("episode", "rollout")  # TrainArgs.a3c_update: one optimiser step per episode, or per rollout
BASES = ("paper", "dagger")  # the named base recipes, agents/recipes.toml [base.*]


def _arg(name: str | None) -> Any:
    """A recipe field held by the :class:`TrainArgs` field ``name`` (None: by none), not ``<PREFIX><field>``."""
    return field(metadata={"arg": name})


@dataclass(frozen=True)
class Imitation:
    """What runs before A3C, and the attention pretraining (the paper's section III-E)."""

    PREFIX: ClassVar[str] = "imitation_"
    mode: str = _arg("imitation")  # its stages: attention, dagger, attention+dagger or none (never auto)
    warm_start: bool = _arg("warm_start")  # auto ended with DAgger of the whole agent
    epochs: int
    samples: int
    graph_epochs: int
    batch: int
    lr: float
    weight_decay: float
    lr_step: int
    clip: float


@dataclass(frozen=True)
class Dagger:
    """DAgger rounds: collect with the expert or the learner, aggregate, fit."""

    PREFIX: ClassVar[str] = "dagger_"
    rounds: int
    episodes: int
    epochs: int
    min_updates: int
    frozen_encoder: bool
    lr: float
    lr_pretrained: float
    beta: float
    action_dropout: float
    done_weight: float
    validate: bool = _arg("dagger_val")


@dataclass(frozen=True)
class A3C:
    """The A3C stage: workers, rollouts and the update."""

    PREFIX: ClassVar[str] = ""
    workers: int
    envs: int
    episodes: int
    max_steps: int
    critic_warmup: int
    lr: float
    lr_pretrained: float
    adam_eps: float
    gamma: float
    tau: float
    entropy: float
    value_weight: float
    grad_clip: float
    update: str = _arg("a3c_update")
    frozen_encoder: bool = _arg("a3c_frozen_encoder")
    encodings: int = _arg("a3c_encodings")
    bf16: str
    learn_chunk: int


@dataclass(frozen=True)
class Validation:
    """Validation on the val episodes, which selects ``best.pt``."""

    PREFIX: ClassVar[str] = "val_"
    every: int
    episodes: int
    max_steps: int | None
    envs: int


@dataclass(frozen=True)
class Run:
    """Where and how the run runs and records, not what it learns."""

    PREFIX: ClassVar[str] = ""
    data_dir: str | None
    out: str | None
    device: str
    threads: int
    backend: str
    ray_address: str | None
    ray_max_staleness: int
    checkpoint_every: int
    log_every: int
    resume: bool


@dataclass(frozen=True)
class Recipe:
    """Every setting of one ``train`` run (:func:`resolve_recipe`)."""

    PREFIX: ClassVar[str] = ""
    base: str = _arg("base")  # the named base recipe, BASES: the paper's (paper) or beyond it (dagger)
    preset: str
    method: str
    variant: str
    seed: int
    features: str
    rooms: list[str] | None
    continue_from: str | None
    time_limit: float  # minutes of the whole run, imitation included (0: none)
    imitation: Imitation
    dagger: Dagger
    a3c: A3C
    validation: Validation
    run: Run

    def flat(self) -> dict[str, Any]:
        """``TrainArgs`` field -> value: the recipe in the trainers' (and ``config.json``'s) flat names."""
        return {arg: getattr(self if part is None else getattr(self, part), name) for part, name, arg, _ in _layout()
                if arg is not None}

    def train_args(self) -> TrainArgs:
        """The flat arguments the trainers read, every field set."""
        return TrainArgs(**self.flat())

    def to_json(self) -> str:
        """What ``recipe.json`` holds, sections as objects."""
        return json.dumps(dataclasses.asdict(self), indent=1) + "\n"

    @classmethod
    def from_flat(cls, flat: dict[str, Any]) -> Recipe:
        """The recipe whose :meth:`flat` form is ``flat`` (every ``TrainArgs`` field)."""
        data: dict[str, Any] = {}
        for part, name, arg, _ in _layout():
            if arg is not None:
                (data if part is None else data.setdefault(part, {}))[name] = flat[arg]
        return cls._build(data)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Recipe:
        """A recipe from its ``to_json`` form."""
        return cls._build(data)

    @classmethod
    def _build(cls, data: dict[str, Any]) -> Recipe:
        sections = _sections()
        return cls(**{k: sections[k](**v) if k in sections else v for k, v in data.items()})


@functools.cache
def _sections() -> dict[str, type]:
    """The recipe's section attributes -> their dataclasses."""
    hints = typing.get_type_hints(Recipe)
    return {f.name: hints[f.name] for f in dataclasses.fields(Recipe) if dataclasses.is_dataclass(hints[f.name])}


@functools.cache
def _layout() -> tuple[tuple[str | None, str, str | None, Any], ...]:
    """(section or None, field, ``TrainArgs`` field or None, type) of every leaf of the recipe."""
    def leaves(cls: type, part: str | None) -> list[tuple[str | None, str, str | None, Any]]:
        hints = typing.get_type_hints(cls)
        return [(part, f.name, f.metadata["arg"] if "arg" in f.metadata else cls.PREFIX + f.name, hints[f.name])
                for f in dataclasses.fields(cls) if part is not None or f.name not in _sections()]
    return tuple(leaves(Recipe, None) + [row for part, cls in _sections().items() for row in leaves(cls, part)])


def _switches() -> frozenset[str]:
    """The ``TrainArgs`` fields that are switches (real bools in the recipe)."""
    return frozenset(arg for _, _, arg, kind in _layout() if kind is bool)


# --- resolution --------------------------------------------------------------------------------------------------
def resolve_recipe(args: TrainArgs) -> Recipe:
    """The recipe ``train`` runs for ``args`` (steps 1-3 of the module docstring).

    Raises:
        ValueError: an unknown method, variant, preset, imitation mode, backend or A3C update (each names the
            valid ones);
            a switch that is not 0/1; ``imitation_graph_epochs`` for a method without a graph; the frozen-encoder
            settings asked for by flag where no attention pretraining comes first.
    """
    variant = check_variant(args.method, args.variant)
    if args.imitation not in IMITATION_MODES:
        raise ValueError(f"imitation {args.imitation!r}; expected one of {', '.join(IMITATION_MODES)}")
    Backend(args.backend, address=args.ray_address)  # a bad name, or an address without ray: a clear error
    if args.a3c_update not in A3C_UPDATES:
        raise ValueError(f"a3c_update {args.a3c_update!r}; expected one of {', '.join(A3C_UPDATES)}")
    layers = preset_settings(args.preset, args.method, base_of(args))
    flat = {k: layers[k] if v is None and k in layers else v for k, v in dataclasses.asdict(args).items()}
    flat.update({k: _switch(k, flat[k]) for k in _switches()})
    if flat["imitation_graph_epochs"] and args.method != "acrg":
        raise ValueError(f"imitation_graph_epochs={flat['imitation_graph_epochs']}: only ACRG has a graph to "
                         f"pretrain (method {args.method}); leave it at 0")
    mode = imitation_mode(args.method, variant, args.imitation, flat["warm_start"])
    flat.update(_unfrozen(args, variant, mode), variant=variant, imitation=mode)
    return Recipe.from_flat(flat)


def base_of(args: TrainArgs) -> str | None:
    """The base recipe ``args`` ask for: ``--base``, else the one an explicit ``--warm-start`` implies (dagger's warm
    start or the paper's none), else None (the preset's default).

    Raises:
        ValueError: an unknown base, or ``--warm-start`` against the ``--base`` given.
    """
    if args.base is not None and args.base not in BASES:
        raise ValueError(f"base {args.base!r}; expected one of {', '.join(BASES)}")
    if args.warm_start is None:
        return args.base
    implied = implied_base(_switch("warm_start", args.warm_start))
    if args.base not in (None, implied):
        raise ValueError(f"warm_start={args.warm_start!r} is base {implied!r}'s, not {args.base!r}'s: "
                         f"give --base {implied} or leave --warm-start out")
    return implied


def implied_base(warm_start: bool) -> str:
    """The base recipe a warm start means: dagger's, or the paper's none."""
    return "dagger" if warm_start else "paper"


def default_base(preset: str) -> str:
    """The base recipe ``preset``'s ``train`` table names (``paper`` or ``dagger``)."""
    presets = tables()["preset"]
    if preset not in presets:
        raise ValueError(f"unknown preset {preset!r}; expected one of {', '.join(presets)}")
    return presets[preset]["train"]["base"]


def base_matters(preset: str, method: str, variant: str | None = None) -> bool:
    """Whether ``method`` (``variant``) on ``preset`` trains differently under the base recipes: the floors
    (bc, bc-rnn: DAgger either way) and Random do not, so a table of several bases shows them once."""
    if method == "random":
        return False
    flats = [resolve_recipe(TrainArgs(method=method, variant=variant, preset=preset, base=b)).flat() for b in BASES]
    return any({k: v for k, v in f.items() if k not in ("base", "warm_start")}
               != {k: v for k, v in flats[0].items() if k not in ("base", "warm_start")} for f in flats[1:])


def other_base(preset: str, base: str | None) -> str | None:
    """``base`` where it is not ``preset``'s default, else None: what a run folder's name carries."""
    return base if base is not None and base != default_base(preset) else None


def preset_settings(preset: str, method: str, base: str | None = None) -> dict[str, Any]:
    """Every scale field's value for ``method`` on ``preset`` from ``agents/recipes.toml``: the preset's ``train``
    table, then its table for the method, then ``[train.<method>]`` (every preset's), then ``[base.<base>]`` (None:
    the base the preset names), later layers winning."""
    presets = tables()["preset"]
    if preset not in presets:
        raise ValueError(f"unknown preset {preset!r}; expected one of {', '.join(presets)}")
    train = presets[preset]["train"]
    layers = {f"preset.{preset}.train": {k: v for k, v in train.items() if not isinstance(v, dict)},
              f"preset.{preset}.train.{method}": train.get(method, {}),
              f"train.{method}": tables().get("train", {}).get(method, {})}
    out: dict[str, Any] = {}
    for where, layer in layers.items():
        for key, value in layer.items():
            _check_value(where, key, value)
            out[key] = value
    out["base"] = base or out.get("base")
    if out["base"] not in BASES:
        raise ValueError(f"{RECIPES}: [preset.{preset}.train] base = {out['base']!r}; expected one of "
                         f"{', '.join(BASES)}")
    for key, value in tables()["base"][out["base"]].items():
        _check_value(f"base.{out['base']}", key, value)
        out[key] = value
    if missing := sorted(scale_fields() - out.keys()):
        raise ValueError(f"{RECIPES}: [preset.{preset}.train] sets no value for {', '.join(missing)}")
    return out


def _check_value(where: str, key: str, value: Any) -> None:
    """A clear error for a key of the data that is no scale field, or a value of another type than the field's."""
    if key not in scale_fields():
        raise ValueError(f"{RECIPES}: [{where}] sets {key!r}, which is no scale field of train; expected one of "
                         f"{', '.join(sorted(scale_fields()))}")
    kind = str(next(f.type for f in dataclasses.fields(TrainArgs) if f.name == key)).split(" | ")[0]
    ok = {"bool": isinstance(value, bool), "int": isinstance(value, int) and not isinstance(value, bool),
          "float": isinstance(value, int | float) and not isinstance(value, bool), "str": isinstance(value, str)}[kind]
    if not ok:
        raise ValueError(f"{RECIPES}: [{where}] {key} = {value!r}; expected a {kind}")


def _switch(name: str, value: Any) -> bool:
    if value not in (0, 1):  # True and False are 1 and 0
        raise ValueError(f"{name}={value!r}; expected true or false (1 or 0)")
    return bool(value)


def imitation_mode(method: str, variant: str, asked: str, warm_start: bool = False) -> str:
    """``attention``, ``dagger``, ``attention+dagger`` or ``none``.

    ``auto`` picks the paper's recipe (bc and bc-rnn: DAgger), and with ``warm_start`` ends it with DAgger, except
    for ACRG's variants without pretraining (``no-pretrain``, ...), which start A3C from their initialisation.
    """
    if asked == "auto":
        if method in CLONED_METHODS:
            return "dagger"
        paper = "none"
        if method == "vtnet":
            paper = "attention"
        elif method == "acrg":
            from agents.methods.acrg import pretrains_attention

            if not pretrains_attention(variant):
                return "none"  # Table IV's rows without pretraining get no warm start of any kind either
            paper = "attention"
        if not warm_start:
            return paper
        return "dagger" if paper == "none" else paper + "+dagger"
    if asked.startswith("attention") and method not in ATTENTION_METHODS:
        raise ValueError(f"imitation {asked!r}: {method} has no attention block to pretrain; use --imitation dagger")
    return asked


def imitation_parts(mode: str) -> tuple[str, ...]:
    """The imitation stages of ``mode`` in order (each a checkpoint ``stage``; A3C follows)."""
    return () if mode == "none" else tuple(mode.split("+"))


def _unfrozen(args: TrainArgs, variant: str, mode: str) -> dict[str, Any]:
    """No frozen encoder and no graph epochs where no attention pretraining comes first (ACRG's ``no-pretrain``
    rows of Table IV): frozen, that encoder would keep its random initialisation, so DAgger trains it instead."""
    if args.method not in ATTENTION_METHODS or "attention" in imitation_parts(mode):  # others: no encoder to freeze
        return {}
    if asked := [k for k in ("dagger_frozen_encoder", "imitation_graph_epochs") if getattr(args, k)]:
        raise ValueError(f"{', '.join(asked)}: imitation {mode!r} of {args.method} {variant!r} has no "
                         "attention pretraining, so a frozen encoder would keep its random initialisation; "
                         "leave them at 0")
    return {"dagger_frozen_encoder": False, "imitation_graph_epochs": 0}
