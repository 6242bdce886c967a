"""Registry of asset builders: a new kind of furniture or object is added in one place.

A builder is a function ``variant -> AssetSpec`` decorated with :func:`register`; it must be
deterministic (the written library is reproduced byte for byte).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from acrg_bullet.library.parts import AssetSpec

Builder = Callable[[int], AssetSpec]


@dataclass(frozen=True)
class Entry:
    kind: str
    n_variants: int
    build: Builder


BUILDERS: dict[str, Entry] = {}


def register(kind: str, n_variants: int = 3) -> Callable[[Builder], Builder]:
    """Register ``fn(variant) -> AssetSpec`` as the builder of ``kind``."""

    def deco(fn: Builder) -> Builder:
        if kind in BUILDERS:
            raise ValueError(f"asset kind {kind!r} registered twice")
        if n_variants < 1:
            raise ValueError(f"asset kind {kind!r}: n_variants must be >= 1")
        BUILDERS[kind] = Entry(kind, n_variants, fn)
        return fn

    return deco


def load_builders() -> dict[str, Entry]:
    """Import the builder modules (they register on import) and return the registry."""
    from acrg_bullet.library import clutter, furnishings, furniture, structure, targets  # noqa: F401

    return BUILDERS


def build_all() -> list[AssetSpec]:
    """Every variant of every registered kind, sorted by asset id."""
    specs = []
    for kind, entry in sorted(load_builders().items()):
        for v in range(entry.n_variants):
            spec = entry.build(v)
            if spec.kind != kind or spec.variant != v:
                raise ValueError(
                    f"builder of {kind!r} variant {v} returned {spec.kind!r} variant {spec.variant}"
                )
            specs.append(spec)
    return specs
