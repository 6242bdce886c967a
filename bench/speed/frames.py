"""Compressed size of rendered frames, as the caches store them, and the paper preset's projected disk size.

Usage: ``python -m bench.speed.frames [--rooms Kitchen_01 ...] [--states 96] [--size 300] [--renderer tiny]``.
Renders ``--states`` states per room (spread over the walkable cells, all headings, both
horizons), writes RGB and depth (uint16 mm) one chunk per frame with the caches' filters
(Zstd-9 + Fletcher-32, :data:`acrg_bullet.data.cache.FRAME_FILTERS`) and with gzip-4 (the format-1
codec) and reports the bytes per frame. The projection multiplies the mean per state by the paper
preset's 360,944 states and adds the measured 0.6 KB per state of visibility and path tables.

The design rule it checks (see :mod:`acrg_bullet.library.textures`): textures must be calm enough
that the projection stays under the 12 GB budget with a margin. Far quicker than
``bench/speed/cache.py`` (which builds whole caches), so it is the one to run while tuning textures.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import h5py
import numpy as np
import pybullet as p

from acrg_bullet.data.cache import DEPTH_SCALE, FRAME_FILTERS
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.render import Renderer, view_matrix
from acrg_bullet.sim.world import connect, load_room
from bench.common import machine, parse_with_smoke
from bench.speed.render import states

PAPER_STATES = 360_944
BUDGET_GB = 12.0
OTHER_KB_PER_STATE = 0.6  # vis/ and paths/ tables per state (proto7, Q4)
CODECS = {"zstd-9": FRAME_FILTERS, "gzip-4": {"compression": "gzip", "compression_opts": 4}}


def render_room(name: str, n: int, size: int, backend: str) -> tuple[np.ndarray, np.ndarray]:
    """RGB ``[n, size, size, 3]`` uint8 and depth ``[n, size, size]`` uint16 mm of ``n`` states."""
    client = connect()
    try:
        renderer = Renderer(client, backend)
        room = load_room(load_spec(name), client)
        frames = [renderer.render(view_matrix(*s), size) for s in states(room, n)]
        renderer.close()
    finally:
        p.disconnect(client)
    rgb = np.stack([f.rgb for f in frames])
    depth = np.stack([np.clip(np.round(f.depth * DEPTH_SCALE), 0, 65535).astype(np.uint16) for f in frames])
    return rgb, depth


def chunk_bytes(data: np.ndarray, filters: dict, tmp: Path) -> np.ndarray:
    """Bytes of each frame's chunk when ``data`` is written one chunk per frame with ``filters``."""
    path = tmp / "frames.h5"
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("x", data=data, chunks=(1, *data.shape[1:]), **filters)
        sizes = np.array([ds.id.get_chunk_info(i).size for i in range(ds.id.get_num_chunks())])
    path.unlink()
    return sizes


def measure(rooms: list[str], n: int, size: int, backend: str) -> dict[str, dict[str, dict[str, float]]]:
    """Room -> codec -> ``{"rgb": KB, "depth": KB}`` mean per frame."""
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in rooms:
            rgb, depth = render_room(name, n, size, backend)
            out[name] = {c: {"rgb": chunk_bytes(rgb, f, Path(tmp)).mean() / 1e3,
                             "depth": chunk_bytes(depth, f, Path(tmp)).mean() / 1e3} for c, f in CODECS.items()}
    return out


def projection_gb(kb_per_frame: float) -> float:
    return PAPER_STATES * (kb_per_frame + OTHER_KB_PER_STATE) * 1e3 / 1e9


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", nargs="+", default=["Kitchen_01", "LivingRoom_01", "Bedroom_01", "Bathroom_01"])
    ap.add_argument("--states", type=int, default=96)
    ap.add_argument("--size", type=int, default=300)
    ap.add_argument("--renderer", default="tiny", choices=["tiny", "egl"])
    args = parse_with_smoke(ap, {"rooms": ["Bathroom_01"], "states": 4, "size": 48})
    print(machine())
    print(f"{args.states} states per room at {args.size} px, renderer {args.renderer}; KB per frame")
    res = measure(args.rooms, args.states, args.size, args.renderer)
    print(f"{'room':<14}" + "".join(f"{c + ' rgb':>13}{c + ' depth':>14}" for c in CODECS))
    for name, row in res.items():
        print(f"{name:<14}" + "".join(f"{row[c]['rgb']:>13.2f}{row[c]['depth']:>14.2f}" for c in CODECS))
    for c in CODECS:
        rgb = float(np.mean([r[c]["rgb"] for r in res.values()]))
        depth = float(np.mean([r[c]["depth"] for r in res.values()]))
        gb = projection_gb(rgb + depth)
        print(f"{c}: mean {rgb:.2f} KB RGB + {depth:.2f} KB depth per state -> paper preset "
              f"{gb:.1f} GB ({PAPER_STATES} states; budget {BUDGET_GB:.0f} GB, {gb / BUDGET_GB:.0%} of it)")


if __name__ == "__main__":
    main()
