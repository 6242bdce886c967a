"""The furniture and object library: coverage, metadata, sizes, reproducibility, physics."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import pybullet as p
import pytest

import acrg_bullet.library
from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.library import kit
from acrg_bullet.library.kinds import BUILDER_MODULES, builders
from acrg_bullet.library.parts import Placement
from acrg_bullet.library.write import write_library
from acrg_bullet.roomspec.catalog import WALK_ON_KINDS, assets_dir
from acrg_bullet.sim.world import connect


def test_every_target_and_enough_furniture(catalog):
    kinds = set(catalog.by_kind)
    assert set(TARGET_CATEGORIES) <= kinds
    assert len(kinds - set(TARGET_CATEGORIES)) >= 15
    for kind, variants in catalog.by_kind.items():
        assert len(variants) >= 3, kind


def _tree(root: Path) -> dict[str, bytes]:
    return {str(f.relative_to(root)): f.read_bytes() for f in sorted(root.rglob("*")) if f.is_file()}


def test_committed_library_is_reproduced_byte_for_byte(tmp_path):
    """``acrg-bench build-assets`` (write_library) regenerates assets/ exactly: same files, same bytes."""
    written = write_library(tmp_path / "assets")
    fresh, committed = _tree(tmp_path / "assets"), _tree(assets_dir())
    assert set(fresh) == set(written)
    assert set(committed) == set(fresh), (f"assets/ lacks {sorted(set(fresh) - set(committed))[:5]}, has extra "
                                          f"{sorted(set(committed) - set(fresh))[:5]}: run `acrg-bench build-assets`")
    differ = sorted(rel for rel in fresh if fresh[rel] != committed[rel])
    assert not differ, f"{len(differ)} files of assets/ differ, e.g. {differ[:5]}: run `acrg-bench build-assets`"


def test_every_builder_module_is_read_and_registers_kinds():
    """kinds.py imports each module that registers a builder, and each one it imports registers some."""
    registering = {entry.build.__module__ for entry in builders().values()}
    assert registering == {m.__name__ for m in BUILDER_MODULES}
    folder = Path(acrg_bullet.library.__file__).parent
    decorated = {f"acrg_bullet.library.{f.stem}" for f in folder.glob("*.py") if "@register(" in f.read_text()}
    assert decorated == registering, f"builder modules kinds.py does not import: {sorted(decorated - registering)}"


def test_kit_colours_shade_and_tint():
    c = (0.5, 0.2, 0.8, 0.9)
    assert kit.shade(c, 0.5) == (0.25, 0.1, 0.4, 0.9) and kit.shade(c, 2.0) == (1.0, 0.4, 1.0, 0.9)
    assert kit.tint(c, 0.5) == kit.shade(c, 0.5)
    assert kit.tint(c, 1.5) == pytest.approx((0.75, 0.6, 0.9, 0.9)) and kit.tint(c, 3.0) == (1.0, 1.0, 1.0, 0.9)


def test_kit_parts_and_the_collector_centre_the_asset():
    part = kit.box(0.0, 0.4, -0.1, 0.1, 0.5, 0.6, (1.0, 1.0, 1.0, 1.0), tex="wood")
    assert part.size == pytest.approx((0.4, 0.2, 0.1)) and part.xyz == pytest.approx((0.2, 0.0, 0.55))
    assert part.texture == "wood" and part.collide
    handle = kit.bar_handle(0.0, 1.0, 0.3, 0.2, (0.0, 0.0, 0.0, 1.0))
    assert len(handle) == 3 and not any(p.collide for p in handle)  # the bar and its two stand-offs
    assert kit.surface("top", 0.7, -0.5, 0.5, -0.2, 0.2).xmin == pytest.approx(-0.5 + kit.INSET)
    a = kit.Asset()
    a.box((0.2, 0.2, 0.2), (1.0, 2.0, 3.0), (1.0, 0.0, 0.0, 1.0))
    spec = a.spec("Thing", 0, Placement.SURFACE, mass=1.0)
    assert spec.bounds()[0] == pytest.approx((-0.1, -0.1, 0.0)) and spec.mass == 1.0


def _colour_literals(path: Path) -> list[str]:
    """Module-level names of ``path`` bound to an RGBA literal (four numbers)."""
    out = []
    for node in ast.parse(path.read_text()).body:
        target, value = (node.target, node.value) if isinstance(node, ast.AnnAssign) else (None, None)
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            target, value = node.targets[0], node.value
        if (isinstance(target, ast.Name) and isinstance(value, ast.Tuple) and len(value.elts) == 4
                and all(isinstance(e, ast.Constant) and isinstance(e.value, float) for e in value.elts)):
            out.append(target.id)
    return out


def test_colours_are_defined_in_the_palettes_only():
    """One place for each colour: the builders take theirs from ``library/palettes.py``."""
    folder = Path(acrg_bullet.library.__file__).parent
    found = {f.name: _colour_literals(f) for f in sorted(folder.glob("*.py")) if f.name != "palettes.py"}
    assert not any(found.values()), f"colours defined outside palettes.py: { {k: v for k, v in found.items() if v} }"
    assert _colour_literals(folder / "palettes.py")


def test_metadata_is_complete(catalog):
    for info in catalog.assets.values():
        assert info.placement in {"floor_wall", "floor_free", "floor_cover", "surface", "wall"}, info.asset
        assert info.is_target == (info.kind in TARGET_CATEGORIES)
        assert info.footprint[0] > 0 and info.footprint[1] > 0 and info.height > 0
        assert Path(info.urdf_path(catalog.root)).exists()
        for s in info.surfaces:
            assert s.xmin < s.xmax and s.ymin < s.ymax and 0 < s.z <= info.height + 1e-6, info.asset


def _size(catalog, kind):
    return [(v.footprint[0], v.footprint[1], v.height) for v in catalog.variants(kind)]


def test_real_world_sizes(catalog):
    for w, d, h in _size(catalog, "Fridge"):
        assert 0.55 <= w <= 0.95 and 0.6 <= d <= 0.85 and 1.6 <= h <= 1.95
    for w, d, h in _size(catalog, "LightSwitch"):
        assert abs(w - 0.08) < 0.02 and abs(h - 0.12) < 0.02
    for info in catalog.variants("LightSwitch"):
        assert abs(info.mount_height + info.height / 2 - 1.2) < 0.05
    for w, d, h in _size(catalog, "CellPhone"):
        assert sorted((w, d)) == pytest.approx(sorted((0.07, 0.15)), abs=0.015) and h < 0.02
    for w, d, h in _size(catalog, "Chair"):
        assert 0.8 <= h <= 1.0
    for info in catalog.variants("CounterCabinet"):
        assert any(abs(s.z - 0.9) < 1e-6 for s in info.surfaces)


def test_receptacles_and_anchors(catalog):
    for kind in ("CounterCabinet", "KitchenIsland", "DiningTable", "CoffeeTable", "Desk", "Nightstand",
                 "Dresser", "TVStand", "Bookshelf", "Bed", "Sofa", "Vanity", "SideTable"):
        assert all(v.surfaces for v in catalog.variants(kind)), kind
    assert all(len(v.anchors["StoveBurner"]) == 4 for v in catalog.variants("Stove"))
    assert all(v.anchors.get("Sink") for v in catalog.variants("Vanity"))
    assert any(v.anchors.get("Sink") for v in catalog.variants("CounterCabinet"))
    assert catalog.variants("Sink", "kitchen") != catalog.variants("Sink", "bathroom")


def test_variants_differ_in_colour_and_shape(catalog):
    for kind, variants in catalog.by_kind.items():
        texts = {v.urdf_path(catalog.root).read_text().split("-->", 1)[1].replace(v.asset, "") for v in variants}
        assert len(texts) == len(variants), f"{kind} has identical variants"


@pytest.fixture(scope="module")
def plane_client():
    c = connect()
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=[3, 3, 0.05], physicsClientId=c)
    p.createMultiBody(0, col, -1, [0, 0, -0.05], physicsClientId=c)
    yield c
    p.disconnect(c)


def test_surface_objects_stand_when_dropped(catalog, plane_client):
    """Every SURFACE asset dropped from 1 cm onto a plane stays upright and in place."""
    c = plane_client
    for info in catalog.assets.values():
        if info.placement != "surface":
            continue
        uid = p.loadURDF(str(info.urdf_path(catalog.root)), [0, 0, 0.01], physicsClientId=c)
        start, _ = p.getBasePositionAndOrientation(uid, physicsClientId=c)
        for _ in range(240):
            p.stepSimulation(physicsClientId=c)
        pos, quat = p.getBasePositionAndOrientation(uid, physicsClientId=c)
        up = p.getMatrixFromQuaternion(quat)[8]
        p.removeBody(uid, physicsClientId=c)
        assert up > math.cos(math.radians(5)), f"{info.asset} tipped over"
        assert math.dist(start[:2], pos[:2]) < 0.02, f"{info.asset} slid away"


# --- library v2: clutter and the new furniture -----------------------------------------------------

V2_KINDS = {  # kind -> placement
    "Cup": "surface", "WineBottle": "surface", "Fruit": "surface", "KnifeBlock": "surface", "Jar": "surface",
    "DishRack": "surface", "CuttingBoard": "surface", "Vase": "surface", "Magazine": "surface",
    "Candle": "surface", "RemoteHolder": "surface", "Cushion": "surface", "Pillow": "surface",
    "Clothes": "surface", "JewelleryBox": "surface", "WaterGlass": "surface", "PhotoFrame": "surface",
    "Towel": "surface", "Soap": "surface", "ToothbrushCup": "surface", "ToiletPaper": "surface",
    "ShampooBottle": "surface", "Basket": "floor_free", "LaundryBasket": "floor_free", "Shoes": "floor_free",
    "BathMat": "floor_cover", "Ottoman": "floor_free", "OpenShelf": "floor_wall", "WallShelf": "wall",
    "WallCabinet": "wall", "TowelRail": "wall",
}
ROOM_TAGS = {"kitchen", "livingroom", "bedroom", "bathroom"}


def test_v2_kinds_are_tagged_non_targets(catalog):
    for kind, placement in V2_KINDS.items():
        assert kind not in TARGET_CATEGORIES
        vs = catalog.variants(kind)
        assert len(vs) >= 3, kind
        for v in vs:
            assert v.placement == placement and not v.is_target, v.asset
            assert v.tags and set(v.tags) <= ROOM_TAGS, v.asset


def test_v2_small_objects_have_real_sizes(catalog):
    heights = {"Cup": (0.05, 0.13), "WineBottle": (0.28, 0.37), "WaterGlass": (0.08, 0.18), "Pillow": (0.1, 0.2),
               "Cushion": (0.1, 0.2), "ToiletPaper": (0.09, 0.22), "ShampooBottle": (0.15, 0.26),
               "Magazine": (0.003, 0.04), "CuttingBoard": (0.01, 0.04)}
    for kind, (lo, hi) in heights.items():
        for v in catalog.variants(kind):
            assert lo <= v.height <= hi, v.asset
    for info in catalog.assets.values():
        if info.kind in V2_KINDS and info.placement == "surface":
            assert max(info.footprint) <= 0.8 and info.height <= 0.55 and 0.05 <= info.mass <= 3.0, info.asset
    for v in catalog.variants("Pillow"):
        assert 0.45 <= max(v.footprint) <= 0.8


def test_v2_furniture_sizes_surfaces_and_mounts(catalog):
    for v in catalog.variants("WallShelf"):
        w, d = v.footprint
        assert 0.6 <= w <= 1.0 and 0.2 <= d <= 0.255 and 1.1 <= v.mount_height <= 1.4, v.asset
        assert any(s.name == "top" for s in v.surfaces)
    for v in catalog.variants("WallCabinet"):
        w, d = v.footprint
        assert 0.6 <= w <= 0.9 and 0.3 <= d <= 0.35 and 0.6 <= v.height <= 0.75, v.asset
        assert abs(v.mount_height - 1.45) < 0.03
    for v in catalog.variants("TowelRail"):
        assert 0.9 <= v.mount_height <= 1.1 and v.anchors["Towel"], v.asset
        (x0, y0, z0), (x1, y1, z1) = v.bounds
        assert all(x0 <= x <= x1 and y0 <= y <= y1 and z0 <= z <= z1 + 1e-6 for x, y, z in v.anchors["Towel"])
    lightest_bookshelf = min(v.mass for v in catalog.variants("Bookshelf"))
    for v in catalog.variants("OpenShelf"):
        shelves = [s for s in v.surfaces if s.clearance is not None]
        assert len(shelves) >= 2 and len(v.surfaces) >= 3 and v.mass < lightest_bookshelf, v.asset
        assert all(s.clearance > 0.2 for s in shelves)
    assert all(v.surfaces for v in catalog.variants("Ottoman"))
    assert all(v.height < 0.02 for v in catalog.variants("BathMat")) and "BathMat" in WALK_ON_KINDS
    assert any(v.height >= 1.4 for v in catalog.variants("HousePlant"))  # a tall floor plant


def test_chairs_are_tagged_dining_or_desk(catalog):
    for v in catalog.variants("Chair"):
        assert len(set(v.tags) & {"dining", "desk"}) == 1, v.asset
    assert len(catalog.variants("Chair", "desk")) >= 3 and len(catalog.variants("Chair", "dining")) >= 3
