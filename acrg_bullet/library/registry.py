"""Registry of asset builders: a new kind of furniture or object is added in one place.

A builder is a function ``variant -> AssetSpec`` decorated with :func:`register`; it must be
deterministic (the written library is reproduced byte for byte). This module imports no builder:
the builders import it, and :mod:`acrg_bullet.library.kinds` imports them all and reads
:data:`BUILDERS`, so the imports run one way.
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
