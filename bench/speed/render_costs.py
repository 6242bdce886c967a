"""What parts of a TinyRenderer frame cost, measured by taking them away (docs/rendering.md).

    python -m bench.speed.render_costs [all]                # each of the four below
    python -m bench.speed.render_costs objects              # per render object and per off-screen triangle
    python -m bench.speed.render_costs groups [--room R]    # floor, ceiling, walls, furniture and objects
    python -m bench.speed.render_costs oracle [--room R]    # bodies in view that win no pixel (occlusion bound)
    python -m bench.speed.render_costs tiles [--room R]     # the structure's faces split into tiles
    (each also takes --size 128 and --smoke)

``objects``: 400 off-screen boxes as 400 visuals, as one mesh of 400 boxes, and none, before a
wall. ``groups``: a room's frames with each group hidden (alpha 0) in turn, no culling.
``oracle``: every body that shows in no pixel of a frame hidden, after the fact: what exact
occlusion culling could add to frustum culling (the frames stay the same, which it checks).
``tiles``: the floor, ceiling and walls loaded as meshes whose faces are split into tiles of at most
1 m, against today's 12-triangle boxes: the speed and how many pixels change (it changes pixels: an
exploration, not the code). CPU milliseconds per frame, the best of 3 passes over 48 states.
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pybullet as p

from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import Frame, Renderer, projection_matrix, view_matrix
from acrg_bullet.sim.world import LoadedRoom, connect, load_room


def best_ms(render: Callable[[list[float]], object], views: list, passes: int = 3) -> float:
    """CPU ms per frame of ``render`` over ``views``: the best of ``passes`` (other jobs only add time)."""
    best = math.inf
    for _ in range(passes):
        t = time.process_time()
        for v in views:
            render(v)
        best = min(best, time.process_time() - t)
    return 1e3 * best / len(views)


def room_views(room: LoadedRoom, n: int) -> list[list[float]]:
    cells = walkable_cells(room, walk_on_ids(room))
    return [view_matrix(*cell_xy(cells[(k * 7919) % len(cells)]), 45 * (k % 8), 30 * ((k // 8) % 2)) for k in range(n)]


class Hider:
    """Alpha 0 for some bodies of a client and their own colours back (read before any change)."""

    def __init__(self, client: int, uids):
        self.client = client
        self.colours = {u: p.getVisualShapeData(u, physicsClientId=client) for u in uids}

    def hide(self, uids) -> None:
        for u in uids:
            p.changeVisualShape(u, -1, rgbaColor=[0, 0, 0, 0], physicsClientId=self.client)

    def show(self, uids) -> None:
        for u in uids:
            for k, s in enumerate(self.colours[u]):
                p.changeVisualShape(u, s[1], shapeIndex=k, rgbaColor=s[7], physicsClientId=self.client)


def objects(size: int, count: int) -> None:
    """Per render object and per off-screen triangle, from three scenes before one wall."""
    def scene(kind: str) -> int:
        c = connect()
        wall = p.createVisualShape(p.GEOM_BOX, halfExtents=[3, 0.05, 3], physicsClientId=c)
        p.createMultiBody(0, -1, wall, [0, 2, 1.5], physicsClientId=c)
        spots = [(0.2 * (k % 20), -3 - 0.2 * (k // 20), 1.0) for k in range(count)]  # behind the camera
        if kind == "visuals":
            box = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.05] * 3, physicsClientId=c)
            for xyz in spots:
                p.createMultiBody(0, -1, box, xyz, physicsClientId=c)
        elif kind == "mesh":
            p.createMultiBody(0, -1, p.createVisualShape(p.GEOM_MESH, fileName=boxes_obj(spots), physicsClientId=c),
                              [0, 0, 0], physicsClientId=c)
        return c

    ms = {}
    for kind in ("none", "visuals", "mesh"):
        c = scene(kind)
        r = Renderer(c, "tiny", cull=False)
        ms[kind] = best_ms(lambda v: r.render(v, size), [view_matrix(0.0, 0.0, 0, 0)] * 100)
        p.disconnect(c)
    print(f"{size} px: one wall {ms['none']:.3f} ms; + {count} boxes as visuals {ms['visuals']:.3f} ms, "
          f"as one mesh {ms['mesh']:.3f} ms")
    print(f"  per render object {1e3 * (ms['visuals'] - ms['mesh']) / (count - 1):.2f} us beyond its triangles; "
          f"per off-screen triangle {1e6 * (ms['mesh'] - ms['none']) / (12 * count):.0f} ns")


def boxes_obj(spots) -> str:
    """An OBJ file of 10 cm boxes at ``spots`` (12 triangles each), in a temporary folder."""
    lines, faces = [], []
    quads = ((1, 3, 7), (1, 7, 5), (2, 6, 8), (2, 8, 4), (1, 5, 6), (1, 6, 2), (3, 4, 8), (3, 8, 7), (1, 2, 4),
             (1, 4, 3), (5, 7, 8), (5, 8, 6))
    for x, y, z in spots:
        base = len(lines)
        lines += [f"v {x + dx} {y + dy} {z + dz}" for dx in (-.05, .05) for dy in (-.05, .05) for dz in (-.05, .05)]
        faces += [f"f {base + a} {base + b} {base + c}" for a, b, c in quads]
    path = Path(tempfile.mkdtemp(prefix="acrg-bench-costs-")) / "boxes.obj"
    path.write_text("\n".join(lines + faces) + "\n")
    return str(path)


def groups(room_name: str, size: int, n: int) -> None:
    c = connect()
    r = Renderer(c, "tiny", cull=False)
    room = load_room(load_spec(room_name), c)
    views = room_views(room, n)
    hider = Hider(c, room.uids.values())
    parts = {"floor": [room.uids["Floor"]], "ceiling": [room.uids["Ceiling"]],
             "walls": [room.uids[k] for k in room.structure if k.startswith("Wall")],
             "furniture and objects": [u for k, u in room.uids.items() if k not in room.structure]}
    full = best_ms(lambda v: r.render(v, size), views)
    print(f"{room_name} at {size} px, no culling: {full:.2f} ms a frame")
    for name, uids in parts.items():
        hider.hide(uids)
        ms = best_ms(lambda v: r.render(v, size), views)
        hider.show(uids)
        print(f"  {name:22s} costs {full - ms:5.2f} ms ({100 * (full - ms) / full:4.1f} %)")
    p.disconnect(c)


def oracle(room_name: str, size: int, n: int) -> None:
    c = connect()
    r = Renderer(c, "tiny", cull=False)
    culled = Renderer(c, "tiny")
    room = load_room(load_spec(room_name), c)
    views = room_views(room, n)
    hider = Hider(c, room.uids.values())
    frames = [r.render(v, size) for v in views]
    unseen = [sorted(set(room.uids.values()) - set(np.unique(f.seg).tolist())) for f in frames]
    outside = [{b.uid for b in culled.culler.culled(v, projection_matrix())} for v in views]
    by_view = {id(v): u for v, u in zip(views, unseen)}

    def hidden_render(v) -> Frame:
        hider.hide(by_view[id(v)])
        f = r.render(v, size)
        hider.show(by_view[id(v)])
        return f

    same = all(np.array_equal(a.rgb, b.rgb) and np.array_equal(a.seg, b.seg) and np.array_equal(a.depth, b.depth)
               for a, b in zip(frames, map(hidden_render, views)))
    plain, frustum = best_ms(lambda v: r.render(v, size), views), best_ms(lambda v: culled.render(v, size), views)
    print(f"{room_name} at {size} px: per frame {np.mean([len(o) for o in outside]):.1f} bodies outside the view, "
          f"{np.mean([len(set(u) - o) for u, o in zip(unseen, outside)]):.1f} more in view but winning no pixel, "
          f"of {len(room.uids)}")
    print(f"  no culling {plain:.2f} ms, frustum culling {frustum:.2f} ms, every body without a pixel hidden "
          f"{best_ms(hidden_render, views):.2f} ms; those frames identical: {same}")
    p.disconnect(c)


def tiles(room_name: str, size: int, n: int, tile: float) -> None:
    import acrg_bullet.sim.world as world

    plain_box = world.uv_box_obj
    out = {}
    for split in (False, True):
        world.uv_box_obj = tiled_box(plain_box, tile) if split else plain_box
        c = connect()
        r = Renderer(c, "tiny")
        views = room_views(load_room(load_spec(room_name), c), n)
        out[split] = ([r.render(v, size) for v in views], best_ms(lambda v: r.render(v, size), views))
        p.disconnect(c)
    world.uv_box_obj = plain_box
    (a, ta), (b, tb) = out[False], out[True]
    rgb = np.mean([(x.rgb != y.rgb).any(-1).mean() for x, y in zip(a, b)])
    mm = np.mean([(np.rint(x.depth * 1e3) != np.rint(y.depth * 1e3)).mean() for x, y in zip(a, b)])
    gap = max(float(np.abs(x.depth - y.depth).max()) for x, y in zip(a, b))
    print(f"{room_name} at {size} px, structure faces in tiles of at most {tile} m: {ta:.2f} -> {tb:.2f} ms "
          f"({ta / tb:.2f}x); pixels changed: RGB {rgb:.3%}, millimetre depth {mm:.3%}, largest depth change "
          f"{1e3 * gap:.2f} mm")


def tiled_box(plain_box, tile: float):
    """``uv_box_obj`` with each face split into a grid of tiles (the same surfaces and UVs, more triangles)."""
    from acrg_bullet.library import textures as tx

    def box(name, half, uv_per_metre, material=None, origin=(0.0, 0.0, 0.0), phase=(0.0, 0.0), grain="long"):
        verts, uvs, normals, faces = [], [], [], []
        for nrm, a, b in tx._BOX_FACES:
            c = tuple(nrm[k] * half[k] for k in range(3))
            ea, eb = abs(tx._dot(a, half)), abs(tx._dot(b, half))
            na, nb = max(1, math.ceil(2 * ea / tile)), max(1, math.ceil(2 * eb / tile))
            normals.append(tuple(float(v) for v in nrm))
            k, grid = len(normals) - 1, {}
            for i in range(na + 1):
                for j in range(nb + 1):
                    q = tuple(c[m] + (2 * i / na - 1) * a[m] * ea + (2 * j / nb - 1) * b[m] * eb for m in range(3))
                    grid[i, j] = len(verts)
                    verts.append(q)
                    w = tuple(q[m] + origin[m] for m in range(3))
                    uvs.append((tx._dot(w, tuple(map(abs, a))) * uv_per_metre + phase[0],
                                tx._dot(w, tuple(map(abs, b))) * uv_per_metre + phase[1]))
            for i in range(na):
                for j in range(nb):
                    v0, v1, v2, v3 = grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]
                    faces += [((v0, v0, k), (v1, v1, k), (v2, v2, k)), ((v0, v0, k), (v2, v2, k), (v3, v3, k))]
        return tx._obj(name, material, verts, uvs, normals, faces)

    return box


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", nargs="?", default="all", choices=["all", "objects", "groups", "oracle", "tiles"])
    ap.add_argument("--room", default="Kitchen_01")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--states", type=int, default=48, help="frames per pass (groups, oracle, tiles)")
    ap.add_argument("--boxes", type=int, default=400, help="objects: off-screen boxes")
    ap.add_argument("--tile", type=float, default=1.0, help="tiles: largest tile side, metres")
    from bench.common import machine, parse_with_smoke
    from bench.speed.trees import cpu_line

    args = parse_with_smoke(ap, {"room": "Bathroom_01", "size": 48, "states": 8, "boxes": 40})
    print(machine())
    print(cpu_line())
    run = {"objects": lambda: objects(args.size, args.boxes),
           "groups": lambda: groups(args.room, args.size, args.states),
           "oracle": lambda: oracle(args.room, args.size, args.states),
           "tiles": lambda: tiles(args.room, args.size, args.states, args.tile)}
    for name in run if args.what == "all" else [args.what]:
        run[name]()


if __name__ == "__main__":
    main()
