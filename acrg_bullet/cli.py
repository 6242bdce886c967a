"""The ``acrg-bench`` command line.

Commands of other packages (the agents' ``train`` and ``compare``) are mounted through the
``acrg_bench.commands`` entry-point group, so this package never imports them.
"""

from __future__ import annotations

import argparse
import logging
import sys
from importlib.metadata import entry_points
from pathlib import Path

from acrg_bullet.catalog import assets_dir


def _cmd_build_assets(args: argparse.Namespace) -> int:
    from acrg_bullet.library.write import write_library

    files = write_library(args.out)
    print(f"wrote {len(files)} files ({sum(f.endswith('.urdf') for f in files)} assets) to {args.out}")
    return 0


def _cmd_show_assets(args: argparse.Namespace) -> int:
    from acrg_bullet.library.preview import contact_sheet

    print(contact_sheet(args.out, args.kinds or None, size=args.size))
    return 0


def _cmd_build_scenes(args: argparse.Namespace) -> int:
    from acrg_bullet.scenes.build import build_specs, resolve_rooms

    if not args.specs_only:
        print("build-scenes: the offline observation caches are not part of this version yet; "
              "run with --specs-only to build the room specifications", file=sys.stderr)
        return 2
    rooms = resolve_rooms(args.rooms)
    stats = build_specs(Path(args.scenes_dir), rooms, workers=args.workers, force=args.force)
    if stats:
        times = sorted(s.seconds for s in stats)
        print(f"built {len(stats)} rooms: median {times[len(times) // 2]:.1f}s, max {times[-1]:.1f}s, "
              f"rejections {sum(s.rejections for s in stats)}")
    else:
        print(f"all {len(rooms)} rooms up to date in {args.scenes_dir}")
    return 0


def _cmd_show_scene(args: argparse.Namespace) -> int:
    from acrg_bullet.scenes.show import show_scene

    out = show_scene(args.room, args.out, scenes=Path(args.scenes_dir), views=args.views, size=args.size)
    print(out)
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from acrg_bullet.scenes.demo import demo

    return demo(Path(args.out))


def build_parser() -> argparse.ArgumentParser:
    from acrg_bullet.scenes.store import scenes_dir

    ap = argparse.ArgumentParser(prog="acrg-bench", description="acrg-bench: rooms, simulator and benchmark for object-goal visual navigation.")
    ap.add_argument("-v", "--verbose", action="store_true", help="log each stage (rejections and why)")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("build-assets", help="write the furniture and object library (URDF, OBJ, catalog.json)")
    p.add_argument("--out", default=str(assets_dir()), help="folder to write (default: %(default)s)")
    p.set_defaults(fn=_cmd_build_assets)

    p = sub.add_parser("show-assets", help="render a contact sheet of the asset library")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--kinds", nargs="*", help="asset kinds to show (default: all)")
    p.add_argument("--size", type=int, default=160, help="tile size in pixels (default: %(default)s)")
    p.set_defaults(fn=_cmd_show_assets)

    p = sub.add_parser("build-scenes", help="generate the room specifications (and, later, offline caches)")
    p.add_argument("--specs-only", action="store_true", help="write only the JSON room specs and manifest")
    p.add_argument("--rooms", nargs="*", help="room names (Kitchen_07) or room types (Kitchen); default all 120")
    p.add_argument("--workers", type=int, default=1, help="parallel processes (default: %(default)s)")
    p.add_argument("--force", action="store_true", help="regenerate rooms even when their spec is up to date")
    p.add_argument("--scenes-dir", default=str(scenes_dir()),
                   help="folder of the room specs (default: %(default)s; env ACRG_SCENES_DIR)")
    p.set_defaults(fn=_cmd_build_scenes)

    p = sub.add_parser("show-scene", help="draw a room: top-down map and camera views")
    p.add_argument("room", help="room name, e.g. Kitchen_07")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--views", type=int, default=3, help="number of camera views (default: %(default)s)")
    p.add_argument("--size", type=int, default=300, help="camera view size in pixels (default: %(default)s)")
    p.add_argument("--scenes-dir", default=str(scenes_dir()), help="folder of the room specs (default: %(default)s)")
    p.set_defaults(fn=_cmd_show_scene)

    p = sub.add_parser("demo", help="what `make demo` runs: check the room set, regenerate a sample, draw rooms")
    p.add_argument("--out", default="out/demo", help="folder for the pictures (default: %(default)s)")
    p.set_defaults(fn=_cmd_demo)

    for ep in entry_points(group="acrg_bench.commands"):
        ep.load()(sub)  # each plug-in adds its sub-parsers
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(message)s")
    try:
        return int(args.fn(args) or 0)
    except (ValueError, KeyError, FileNotFoundError) as e:
        print(f"acrg-bench {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
