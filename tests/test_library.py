"""The furniture and object library: coverage, metadata, sizes, reproducibility, physics."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import pybullet as p
import pytest

import acrg_bullet.library
from acrg_bullet.config import TARGET_CATEGORIES
from acrg_bullet.library.registry import build_all
from acrg_bullet.library.write import library_files
from acrg_bullet.roomspec.catalog import assets_dir
from acrg_bullet.sim.world import connect


def test_every_target_and_enough_furniture(catalog):
    kinds = set(catalog.by_kind)
    assert set(TARGET_CATEGORIES) <= kinds
    assert len(kinds - set(TARGET_CATEGORIES)) >= 15
    for kind, variants in catalog.by_kind.items():
        assert len(variants) >= 3, kind


def test_committed_library_is_reproduced_byte_for_byte():
    files = library_files(build_all())
    root = assets_dir()
    on_disk = {str(f.relative_to(root)) for f in root.rglob("*") if f.is_file()}
    assert on_disk == set(files), "assets/ has files the writer does not produce (or misses some)"
    for rel, text in files.items():
        assert (root / rel).read_text() == text, f"assets/{rel} differs: run `acrg-bench build-assets`"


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
