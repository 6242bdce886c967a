"""Every asset kind: imports each builder module (each registers its kinds on import) and builds them.

The one module above the builders; :mod:`.write` reads the library from here. A new builder
module is added to :data:`BUILDER_MODULES`.
"""

from __future__ import annotations

from types import ModuleType

from acrg_bullet.library import clutter, furnishings, furniture, structure, targets
from acrg_bullet.library.parts import AssetSpec
from acrg_bullet.library.registry import BUILDERS, Entry

BUILDER_MODULES: tuple[ModuleType, ...] = (clutter, furnishings, furniture, structure, targets)


def builders() -> dict[str, Entry]:
    """Every registered kind's entry, by kind (all builder modules are imported above)."""
    return dict(BUILDERS)


def build_all() -> list[AssetSpec]:
    """Every variant of every registered kind, sorted by asset id."""
    specs = []
    for kind, entry in sorted(builders().items()):
        for v in range(entry.n_variants):
            spec = entry.build(v)
            if spec.kind != kind or spec.variant != v:
                raise ValueError(
                    f"builder of {kind!r} variant {v} returned {spec.kind!r} variant {spec.variant}"
                )
            specs.append(spec)
    return specs
