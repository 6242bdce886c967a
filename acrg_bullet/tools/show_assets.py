"""Contact sheets of the asset library: every variant rendered from the front at 3/4 view."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pybullet as p

from acrg_bullet.roomspec.catalog import load_catalog
from acrg_bullet.sim.render import render
from acrg_bullet.sim.world import connect


def _view_of(lo, hi) -> list[float]:
    cx, cy, cz = ((a + b) / 2 for a, b in zip(lo, hi))
    r = max(0.25, max(b - a for a, b in zip(lo, hi)))
    eye = (cx + 0.9 * r, cy + 1.6 * r, cz + 0.9 * r)  # front (+y), right, above
    return p.computeViewMatrix(eye, (cx, cy, cz), (0, 0, 1))


def render_asset(asset: str, size: int = 200, root: Path | None = None) -> np.ndarray:
    """RGB image of one asset standing on a grey floor."""
    cat = load_catalog(root)
    info = cat[asset]
    client = connect()
    try:
        floor = p.createCollisionShape(p.GEOM_BOX, halfExtents=[5, 5, 0.01], physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[5, 5, 0.01], rgbaColor=[0.75, 0.75, 0.72, 1],
                                  physicsClientId=client)
        p.createMultiBody(0, floor, vis, [0, 0, -0.01], physicsClientId=client)
        z = info.mount_height if info.placement == "wall" else 0.0
        p.loadURDF(str(info.urdf_path(cat.root)), [0, 0, z], useFixedBase=True, physicsClientId=client)
        lo = (info.bounds[0][0], info.bounds[0][1], info.bounds[0][2] + z)
        hi = (info.bounds[1][0], info.bounds[1][1], info.bounds[1][2] + z)
        return render(client, _view_of(lo, hi), size, fov_deg=50).rgb
    finally:
        p.disconnect(client)


def contact_sheet(out: str | Path, kinds: list[str] | None = None, size: int = 160,
                  root: Path | None = None) -> Path:
    """Write a PNG grid: one row per kind, one column per variant, labelled."""
    cat = load_catalog(root)
    kinds = kinds or sorted(cat.by_kind)
    ncol = max(len(cat.by_kind[k]) for k in kinds)
    rows = []
    for kind in kinds:
        tiles = []
        for info in cat.by_kind[kind]:
            img = render_asset(info.asset, size, root)[..., ::-1].copy()
            cv2.putText(img, info.asset, (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1)
            tiles.append(img)
        tiles += [np.full((size, size, 3), 255, np.uint8)] * (ncol - len(tiles))
        rows.append(np.concatenate(tiles, axis=1))
    sheet = np.concatenate(rows, axis=0)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), sheet)
    return out


if __name__ == "__main__":
    import sys

    contact_sheet(sys.argv[1], sys.argv[2:] or None)
