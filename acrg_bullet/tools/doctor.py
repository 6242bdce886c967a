"""``acrg-bench doctor``: what this machine's PyBullet can render, how fast, and which backend ``auto`` picks.

It loads a committed room with each backend, renders a few states at two sizes, checks every
frame (:func:`acrg_bullet.sim.render.check_frame`) and compares the backends' masks and depth.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import platform
import time
from importlib.metadata import PackageNotFoundError, version

import numpy as np
import pybullet as p

from acrg_bullet.sim.render import (
    RENDERER_ENV,
    BadFrameError,
    Frame,
    GlInfo,
    Renderer,
    RendererError,
    cached_probe,
    check_frame,
    compare_frames,
    decide,
    egl_plugin_path,
    resolve_backend,
    view_matrix,
)
from acrg_bullet.sim.visibility import instance_mask

DOCTOR_ROOM = "Kitchen_01"
DOCTOR_SIZES = (128, 300)


def _package_version(name: str) -> str:
    try:
        return version(name)
    except PackageNotFoundError:
        return "unknown"


def _states(room, n: int) -> list[tuple[float, float, int, int]]:
    """``n`` states spread over the walkable cells: headings and both horizons in turn."""
    from acrg_bullet.sim.grid import cell_xy, walk_on_ids, walkable_cells

    cells = walkable_cells(room, walk_on_ids(room))
    step = max(1, len(cells) // n)
    return [(*cell_xy(c), (45 * 3 * k) % 360, 30 * (k % 2)) for k, c in enumerate(cells[::step][:n])]


def _load(spec, backend: str, catalog) -> tuple[int, Renderer, object]:
    from acrg_bullet.sim.world import connect, load_room

    client = connect()
    renderer = Renderer(client, backend)
    return client, renderer, load_room(spec, client, catalog)


def _render_all(renderer: Renderer, room, states, size: int) -> tuple[list[Frame], float, list[str]]:
    """Frames, frames per second (after one warm-up frame) and the problems found."""
    uids = list(room.uids.values())
    views = [view_matrix(*s) for s in states]
    renderer.render(views[0], size)
    start = time.perf_counter()
    frames = [renderer.render(v, size) for v in views]
    fps = len(frames) / (time.perf_counter() - start)
    problems = []
    for s, f in zip(states, frames):
        try:
            check_frame(f, uids)
        except BadFrameError as e:
            problems.append(f"state {s}: {e}")
    if not any((instance_mask(f.seg, room) >= 0).any() for f in frames):
        problems.append("no object instance in any frame (only structure: are uids mapped right?)")
    return frames, fps, problems


def _gl_line(gl: GlInfo) -> str:
    if not gl.renderer:
        return "not reported"
    kind = "software" if gl.software else "GPU"
    return f"{gl.vendor} / {gl.renderer} / GL {gl.version} ({kind}, {gl.devices} EGL device(s))"


def run_doctor(room_name: str = DOCTOR_ROOM, sizes: tuple[int, ...] = DOCTOR_SIZES, frames: int = 16,
               echo: bool = True, scenes_dir: str | None = None, assets_dir: str | None = None) -> dict:
    """Check the rendering set-up; print a report when ``echo``; return the findings as a dict.

    The room is read from ``scenes_dir`` and loaded from the library ``assets_dir`` (defaults as
    :func:`~acrg_bullet.roomspec.store.load_spec`).
    """
    from acrg_bullet.roomspec.catalog import load_catalog
    from acrg_bullet.roomspec.store import load_spec

    out: dict = {
        "python": platform.python_version(), "platform": platform.platform(),
        "pybullet": {"version": _package_version("pybullet"), "api": p.getAPIVersion(),
                     "numpy": bool(p.isNumpyEnabled())},
        "nvidia_devices": sorted(glob.glob("/dev/nvidia*")),
        "env": {RENDERER_ENV: os.environ.get(RENDERER_ENV)},
        "egl": {"plugin": egl_plugin_path(), "loads": False, "error": ""},
        "room": room_name, "backends": {}, "agreement": {}, "problems": [],
    }
    catalog = load_catalog(assets_dir)
    spec = load_spec(room_name, scenes_dir, catalog)
    loaded = {}
    for backend in ("tiny", "egl"):
        try:
            loaded[backend] = _load(spec, backend, catalog)
        except RendererError as e:
            out["egl"]["error"] = str(e)
    if "egl" in loaded:
        gl = loaded["egl"][1].gl
        out["egl"].update(loads=True, gl_vendor=gl.vendor, gl_renderer=gl.renderer, gl_version=gl.version,
                          devices=gl.devices, software=gl.software)
    elif not out["nvidia_devices"]:
        out["egl"]["gl_renderer"] = "none (no /dev/nvidia*: it would be Mesa software at best)"
    try:
        states = _states(loaded["tiny"][2], frames)
        for size in sizes:
            got = {}
            for backend, (_, renderer, room) in loaded.items():
                fr, fps, problems = _render_all(renderer, room, states, size)
                got[backend] = fr
                out["backends"].setdefault(backend, {})[str(size)] = {"fps": round(fps, 1),
                                                                      "bad_frames": len(problems)}
                out["problems"] += [f"{backend} {size}px {m}" for m in problems]
            if "egl" in got:
                pairs = [compare_frames(a, b) for a, b in zip(got["tiny"], got["egl"])]
                rgb = [float(np.abs(a.rgb.astype(np.int16) - b.rgb).mean()) for a, b in zip(got["tiny"], got["egl"])]
                out["agreement"][str(size)] = {
                    "mask_min": round(min(a for a, _ in pairs), 4),
                    "mask_mean": round(float(np.mean([a for a, _ in pairs])), 4),
                    "depth_median_gap_max_m": round(max(g for _, g in pairs), 4),
                    "rgb_mad_mean": round(float(np.mean(rgb)), 1),
                }
    finally:
        for client, renderer, _ in loaded.values():
            renderer.close()
            p.disconnect(client)
    out["auto"] = {}
    for size in sizes:
        choice = decide(cached_probe(size))
        out["auto"][str(size)] = {"backend": choice.backend, "reason": choice.reason}
    try:
        resolved = resolve_backend(None, sizes[0])
        out["resolved"] = {"backend": resolved.backend, "reason": resolved.reason}
    except (RendererError, ValueError) as e:
        out["resolved"] = {"backend": None, "reason": str(e)}
    out["segmentation_sane"] = not out["problems"]
    if echo:
        print(format_report(out))
    return out


def format_report(r: dict) -> str:
    pb = r["pybullet"]
    egl = r["egl"]
    lines = [
        f"python {r['python']} on {r['platform']}",
        f"pybullet {pb['version']} (API {pb['api']}, numpy {'on' if pb['numpy'] else 'off'})",
        f"nvidia devices: {', '.join(r['nvidia_devices']) or 'none'}",
        f"EGL plugin: {egl['plugin'] or 'missing'}; loads: {'yes' if egl['loads'] else 'no'}"
        + (f" ({egl['error']})" if egl["error"] else ""),
        f"EGL GL: {_gl_line(GlInfo(egl.get('gl_vendor', ''), egl.get('gl_renderer', ''), egl.get('gl_version', ''), egl.get('devices')))}"  # noqa: E501
        if egl["loads"] else f"EGL GL: {egl.get('gl_renderer', 'n/a')}",
        f"frames per second on {r['room']} (one process):",
    ]
    for backend, by_size in r["backends"].items():
        cells = ", ".join(f"{s} px {v['fps']:.1f} fps ({v['bad_frames']} bad)" for s, v in by_size.items())
        lines.append(f"  {backend:5s} {cells}")
    for size, a in r["agreement"].items():
        lines.append(f"tiny vs egl at {size} px: masks agree on {a['mask_min']:.1%} (worst) / {a['mask_mean']:.1%} "
                     f"(mean) of pixels; depth median gap <= {a['depth_median_gap_max_m']:.3f} m; "
                     f"RGB mean abs diff {a['rgb_mad_mean']:.1f}")
    lines.append(f"segmentation sane: {'yes' if r['segmentation_sane'] else 'NO'}")
    lines += [f"  problem: {m}" for m in r["problems"][:10]]
    for size, c in r["auto"].items():
        lines.append(f"auto at {size} px: {c['backend']} ({c['reason']})")
    env = r["env"][RENDERER_ENV]
    lines.append(f"{RENDERER_ENV}={env or '(unset)'} -> {r['resolved']['backend']} ({r['resolved']['reason']})")
    return "\n".join(lines)


def _cmd_doctor(args: argparse.Namespace) -> int:
    # the folder options are the CLI's (cli.add_folder_options): absent when registered elsewhere
    report = run_doctor(args.room, tuple(args.sizes), args.frames, echo=not args.json,
                        scenes_dir=getattr(args, "scenes_dir", None), assets_dir=getattr(args, "assets_dir", None))
    if args.json:
        print(json.dumps(report, indent=1))
    return 0 if report["segmentation_sane"] else 1


def add_doctor_command(subparsers) -> argparse.ArgumentParser:
    """Register ``acrg-bench doctor`` on the CLI's sub-parsers; returns its parser."""
    d = subparsers.add_parser("doctor", help="check rendering: PyBullet, EGL, speed per backend, masks, auto choice")
    d.add_argument("--room", default=DOCTOR_ROOM, help="committed room to render (default: %(default)s)")
    d.add_argument("--sizes", type=int, nargs="+", default=list(DOCTOR_SIZES),
                   help="frame sizes in pixels (default: %(default)s)")
    d.add_argument("--frames", type=int, default=16, help="states rendered per backend and size (default: %(default)s)")
    d.add_argument("--json", action="store_true", help="print the findings as JSON instead of text")
    d.set_defaults(fn=_cmd_doctor)
    return d
