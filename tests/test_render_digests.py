"""Frames stay byte-identical: digests of RGB, depth, masks and instance statistics against a record.

``tests/data/render_digests.json`` holds SHA-256 digests (first 16 hex digits) of frames rendered
by the code of main before the render-speed work (issue 41): one room of every type, sample states
spread over the walkable cells with every heading and both horizons, at the tiny, mini and paper
frame sizes, per backend. A speed-up must reproduce every one of them: the caches, the frozen
episodes and the feature stores built from earlier frames then stay valid.

The record is of one PyBullet build (its version is stored): TinyRenderer's float arithmetic is
that binary's, so another version is skipped, not failed. EGL frames depend on the GL driver too,
so they are compared only under the GL renderer they were recorded with (here Mesa llvmpipe).

Re-record (only for a deliberate change of pixels, which also bumps the cache format):
``python -m tests.test_render_digests --record``.
"""

from __future__ import annotations

import hashlib
import json
import sys
from importlib.metadata import version
from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells
from acrg_bullet.sim.render import Renderer, RendererError, view_matrix
from acrg_bullet.sim.visibility import instance_ids, instance_stats
from acrg_bullet.sim.world import connect, load_room

RECORD = Path(__file__).parent / "data" / "render_digests.json"
ROOMS = ("Kitchen_01", "LivingRoom_01", "Bedroom_01", "Bathroom_01")  # one per room type (mini's train rooms)
SIZES = {48: 4, 128: 8, 300: 2}  # frame size -> states rendered (the first n of STATES_PER_ROOM)
STATES_PER_ROOM = 8


def sample_states(room) -> list[tuple[float, float, int, int]]:
    """Cells spread over the room (a stride prime to the count), headings 0..315, horizons 0 and 30."""
    cells = walkable_cells(room, walk_on_ids(room))
    return [(*cell_xy(cells[(k * 7919) % len(cells)]), 45 * k, 30 * (k % 2)) for k in range(STATES_PER_ROOM)]


def digest(array: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()[:16]


def room_digests(name: str, backend: str) -> tuple[dict[str, dict[str, str]], str]:
    """``{"<size>/<k>": {rgb, depth, seg, stats}}`` of one room with ``backend``, and the GL renderer."""
    client = connect()
    try:
        renderer = Renderer(client, backend)
        room = load_room(load_spec(name), client)
        ids = instance_ids(room)
        out = {}
        for size, n in SIZES.items():
            for k, state in enumerate(sample_states(room)[:n]):
                frame = renderer.render(view_matrix(*state), size, expected_uids=room.uids.values())
                st = instance_stats(frame, room, ids)
                stats = b"".join(np.ascontiguousarray(a).tobytes()
                                 for a in (st.pixels, st.boxes, st.mean_depth, st.nearest))
                out[f"{size}/{k}"] = {"rgb": digest(frame.rgb), "depth": digest(frame.depth),
                                      "seg": digest(frame.seg), "stats": hashlib.sha256(stats).hexdigest()[:16]}
        gl = f"{renderer.gl.renderer} {renderer.gl.version}".strip()
        renderer.close()
        return out, gl
    finally:
        p.disconnect(client)


def load_record() -> dict:
    record = json.loads(RECORD.read_text())
    if record["pybullet"] != version("pybullet"):
        pytest.skip(f"digests recorded with pybullet {record['pybullet']}, this is {version('pybullet')}")
    return record


@pytest.mark.parametrize("name", ROOMS)
def test_tiny_frames_match_the_record(name):
    want = load_record()["tiny"][name]
    got, _ = room_digests(name, "tiny")
    bad = {k: [a for a in v if got[k][a] != v[a]] for k, v in want.items() if got[k] != v}
    assert not bad, f"{name}: frames differ from the record (size/state: outputs): {bad}"


@pytest.mark.parametrize("name", ROOMS)
def test_egl_frames_match_the_record(name):
    record = load_record().get("egl")
    try:
        got, gl = room_digests(name, "egl")
    except RendererError as e:
        pytest.skip(f"EGL unavailable here: {e}")
    if not record or record["gl"] != gl:
        pytest.skip(f"EGL digests recorded under {record and record['gl']!r}, this GL is {gl!r}")
    want = record["rooms"][name]
    bad = {k: [a for a in v if got[k][a] != v[a]] for k, v in want.items() if got[k] != v}
    assert not bad, f"{name}: EGL frames differ from the record (size/state: outputs): {bad}"


def record() -> None:
    """Write the digests of this checkout's frames (every room, TinyRenderer and, where it loads, EGL)."""
    out: dict = {"pybullet": version("pybullet"), "numpy": np.__version__, "rooms": list(ROOMS),
                 "sizes": {str(s): n for s, n in SIZES.items()},
                 "tiny": {name: room_digests(name, "tiny")[0] for name in ROOMS}}
    try:
        egl = {name: room_digests(name, "egl") for name in ROOMS}
        out["egl"] = {"gl": next(iter(egl.values()))[1], "rooms": {n: d for n, (d, _) in egl.items()}}
    except RendererError as e:
        print(f"EGL not recorded: {e}", file=sys.stderr)
    RECORD.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(f"wrote {RECORD}")


if __name__ == "__main__":
    if sys.argv[1:] != ["--record"]:
        sys.exit("usage: python -m tests.test_render_digests --record")
    record()
