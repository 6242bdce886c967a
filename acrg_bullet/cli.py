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

from acrg_bullet.roomspec.catalog import ASSETS_ENV, assets_dir
from acrg_bullet.roomspec.store import SCENES_ENV, scenes_dir

DESCRIPTION = "acrg-bench: rooms, simulator and benchmark for object-goal visual navigation."


def add_folder_options(p: argparse.ArgumentParser, scenes: bool = True) -> argparse.ArgumentParser:
    """``--scenes-dir`` (unless not ``scenes``) and ``--assets-dir``, defined once for every command.

    Their default (None) resolves as the library does: the environment variable, then the
    checkout's folder, then the packaged copy (:mod:`acrg_bullet.roomspec.folders`).
    """
    if scenes:
        p.add_argument("--scenes-dir", default=None,
                       help=f"folder of the room specs (default: ${SCENES_ENV} or {scenes_dir()})")
    p.add_argument("--assets-dir", default=None,
                   help=f"folder of the asset library (default: ${ASSETS_ENV} or {assets_dir()})")
    return p


def add_episodes_option(p: argparse.ArgumentParser) -> None:
    """``--episodes-dir``: the frozen episode files (``<dir>/<preset>/episodes_{val,test}.json``)."""
    from acrg_bullet.data.episodes import EPISODES_ENV, episodes_dir

    p.add_argument("--episodes-dir", default=None,
                   help=f"folder of the frozen val/test episodes, one subfolder per preset (default: ${EPISODES_ENV} "
                        f"or {episodes_dir()})")


def add_backend_options(p: argparse.ArgumentParser) -> None:
    from acrg_bullet.data.parallel import BACKEND_HELP, BACKENDS, RAY_ADDRESS_HELP

    p.add_argument("--backend", default="local", choices=BACKENDS, help=BACKEND_HELP + " (default: %(default)s)")
    p.add_argument("--ray-address", default=None, help=RAY_ADDRESS_HELP)


def add_preset_option(p: argparse.ArgumentParser, text: str = "preset (default: %(default)s)") -> None:
    """``--preset``, one of the registry's, defaulting to :data:`~acrg_bullet.data.presets.DEFAULT_PRESET`."""
    from acrg_bullet.data.presets import DEFAULT_PRESET, PRESETS

    p.add_argument("--preset", default=DEFAULT_PRESET, choices=list(PRESETS), help=text)


def _cmd_build_assets(args: argparse.Namespace) -> int:
    from acrg_bullet.library.write import write_library

    files = write_library(args.out)
    print(f"wrote {len(files)} files ({sum(f.endswith('.urdf') for f in files)} assets) to {args.out}")
    return 0


def _cmd_show_assets(args: argparse.Namespace) -> int:
    from acrg_bullet.tools.show_assets import contact_sheet

    print(contact_sheet(args.out, args.kinds or None, size=args.size, root=args.assets_dir))
    return 0


def _cmd_build_scenes(args: argparse.Namespace) -> int:
    from acrg_bullet.data.presets import get_preset
    from acrg_bullet.scenes.build import build_specs, resolve_rooms

    preset = get_preset(args.preset)
    if args.specs_only:
        rooms = resolve_rooms(args.rooms)
    else:
        rooms = [r for r in resolve_rooms(args.rooms)] if args.rooms else list(preset.rooms)
    scenes = scenes_dir(args.scenes_dir)
    stats = build_specs(scenes, rooms, workers=args.workers, force=args.force, assets=args.assets_dir)
    if stats:
        times = sorted(s.seconds for s in stats)
        print(f"specs: built {len(stats)} rooms: median {times[len(times) // 2]:.1f}s, max {times[-1]:.1f}s, "
              f"rejections {sum(s.rejections for s in stats)}")
    else:
        print(f"specs: all {len(rooms)} rooms up to date in {scenes}")
    if args.specs_only:
        return 0
    from acrg_bullet.data.dataset import build_dataset, preset_root
    from acrg_bullet.data.parallel import Backend

    backend = Backend(args.backend, args.workers, args.ray_address)
    results, episodes = build_dataset(preset, rooms, args.workers, args.data_dir, args.renderer,
                                      scenes_dir=scenes, assets_dir=args.assets_dir, force=args.force,
                                      episodes_dir=args.episodes_dir, freeze_episodes=args.freeze_episodes,
                                      backend=backend)
    root = preset_root(preset, args.data_dir)
    for r in results:
        how = "built by another build-scenes (waited for it)" if r.get("reused") else f"{r['seconds']:.1f}s"
        print(f"cache {r['room']}: {r['states']} states, {r['edges']} edges, {how}, {r['bytes'] / 1e6:.1f} MB")
        for w in r["warnings"]:
            print(f"  WARNING {w}")
    print(f"caches: {len(results)} built, the rest up to date, in {root}")
    if episodes:
        from acrg_bullet.data.episodes import freeze_folder, read_check_report, report_lines

        if args.freeze_episodes:
            print(f"episodes: froze {episodes} into {freeze_folder(preset.name, args.episodes_dir)} "
                  "(commit them: they are the benchmark's episodes)")
        report = read_check_report(root)
        for line in report_lines(report, root) if report else ():
            print(line)
        how = "the frozen set, checked" if report else "generated from the caches: the preset has no frozen set"
        print(f"episodes: {episodes} written to {root} ({how})")
    else:
        print("episodes: not written (some of the preset's rooms have no cache yet)")
    return 0


def _cmd_show_episode(args: argparse.Namespace) -> int:
    from acrg_bullet.tools.show_episode import show_episode

    print(show_episode(args.preset, args.split, args.episode, args.out, args.data_dir,
                       scenes_dir=args.scenes_dir, assets_dir=args.assets_dir))
    return 0


def _cmd_show_scene(args: argparse.Namespace) -> int:
    from acrg_bullet.roomspec.catalog import load_catalog
    from acrg_bullet.tools.show_scene import show_scene

    out = show_scene(args.room, args.out, scenes=scenes_dir(args.scenes_dir), views=args.views, size=args.size,
                     catalog=load_catalog(args.assets_dir))
    print(out)
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from acrg_bullet.tools.demo import demo

    return demo(Path(args.out), preset=args.preset, workers=args.workers, data_dir=args.data_dir,
                scenes_dir=args.scenes_dir, assets_dir=args.assets_dir)


def _cmd_verify(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from acrg_bullet.data.dataset import preset_root
    from acrg_bullet.data.presets import get_preset
    from acrg_bullet.data.verify import repair, verify_preset, verify_zoo

    zoo = verify_zoo(args.weights_dir)
    for f in zoo:
        print(f.line())
    zoo_bad = [f for f in zoo if not f.ok]
    print(f"verify: zoo {len(zoo) - len(zoo_bad)} entries ok, {len(zoo_bad)} with problems")
    if args.zoo_only:
        return 1 if zoo_bad else 0
    preset = get_preset(args.preset)
    kw = dict(override=args.data_dir, scenes_dir=args.scenes_dir, assets_dir=args.assets_dir,
              episodes_dir=args.episodes_dir)
    findings = verify_preset(preset, **kw, on_finding=lambda f: tqdm.write(f.line()))
    bad = [f for f in findings if not f.ok]
    if bad and args.repair:
        rooms = repair(preset, findings, renderer=args.renderer, workers=args.workers, **kw)
        print(f"repair: rebuilt caches {rooms or 'none'} and the episode files; verifying again")
        findings = verify_preset(preset, **kw, on_finding=lambda f: tqdm.write(f.line()))
        bad = [f for f in findings if not f.ok]
    root = preset_root(preset, args.data_dir)
    print(f"verify: {len(findings) - len(bad)} files ok, {len(bad)} with problems, in {root}"
          + ("" if not bad or args.repair else "; `acrg-bench verify --repair` rebuilds them"))
    return 1 if bad or zoo_bad else 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="acrg-bench", description=DESCRIPTION)
    ap.add_argument("-v", "--verbose", action="store_true", help="log each stage (rejections and why)")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("build-assets", help="write the furniture and object library (URDF, OBJ, catalog.json)")
    p.add_argument("--out", default=str(assets_dir()), help="folder to write (default: %(default)s)")
    p.set_defaults(fn=_cmd_build_assets)

    p = sub.add_parser("show-assets", help="render a contact sheet of the asset library")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--kinds", nargs="*", help="asset kinds to show (default: all)")
    p.add_argument("--size", type=int, default=160, help="tile size in pixels (default: %(default)s)")
    add_folder_options(p, scenes=False)
    p.set_defaults(fn=_cmd_show_assets)

    p = sub.add_parser("build-scenes", help="build the room specs and the offline observation caches of a preset")
    add_preset_option(p, "which rooms and frame size: tiny (tests), mini (demo), paper (all 120 at 300 px); "
                         "default %(default)s")
    p.add_argument("--specs-only", action="store_true", help="write only the JSON room specs and manifest")
    p.add_argument("--rooms", nargs="*", help="room names (Kitchen_07) or room types (Kitchen); default: the "
                                              "preset's rooms (all 120 with --specs-only)")
    p.add_argument("--workers", type=int, default=1, help="parallel processes, one room each; with --backend ray "
                                                          "and no address, the local Ray instance's CPUs "
                                                          "(default: %(default)s)")
    add_backend_options(p)
    p.add_argument("--force", action="store_true", help="rebuild specs and caches even when up to date")
    add_folder_options(p)
    p.add_argument("--data-dir", default=None,
                   help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench); one subfolder per preset")
    p.add_argument("--renderer", default=None, choices=["auto", "egl", "tiny"],
                   help="rendering backend (default: $ACRG_RENDERER or auto; see `acrg-bench doctor`)")
    add_episodes_option(p)
    p.add_argument("--freeze-episodes", action="store_true",
                   help="maintainers: generate the val/test episodes from these caches and write them as the "
                        "preset's frozen set, EPISODES_DIR/<preset>/ (then commit them)")
    p.set_defaults(fn=_cmd_build_scenes)

    p = sub.add_parser("verify", help="read a preset's caches and episode files end to end; say what is damaged")
    add_preset_option(p)
    p.add_argument("--data-dir", default=None, help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)")
    p.add_argument("--repair", action="store_true", help="rebuild the damaged or stale caches and episode files")
    p.add_argument("--zoo-only", action="store_true", help="check only the model zoo (weights/: files, sha256, "
                                                           "dependencies, the data each entry was measured on)")
    p.add_argument("--weights-dir", default=None, help="the zoo folder (default: $ACRG_WEIGHTS_DIR or the "
                                                       "repository's weights/)")
    p.add_argument("--workers", type=int, default=1, help="parallel rebuilds with --repair (default: %(default)s)")
    p.add_argument("--renderer", default=None, choices=["auto", "egl", "tiny"],
                   help="rendering backend of --repair (default: $ACRG_RENDERER or auto)")
    add_folder_options(p)
    add_episodes_option(p)
    p.set_defaults(fn=_cmd_verify)

    p = sub.add_parser("show-episode", help="draw an episode's shortest path on the map beside first-person frames")
    add_preset_option(p)
    p.add_argument("--split", default="test", choices=["val", "test"], help="episode split (default: %(default)s)")
    p.add_argument("--episode", type=int, default=0, help="episode index in the split's file (default: %(default)s)")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--data-dir", default=None, help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)")
    add_folder_options(p)
    p.set_defaults(fn=_cmd_show_episode)

    p = sub.add_parser("show-scene", help="draw a room: top-down map and camera views")
    p.add_argument("room", help="room name, e.g. Kitchen_07")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--views", type=int, default=3, help="number of camera views (default: %(default)s)")
    p.add_argument("--size", type=int, default=300, help="camera view size in pixels (default: %(default)s)")
    add_folder_options(p)
    p.set_defaults(fn=_cmd_show_scene)

    p = sub.add_parser("demo-sim", help="the simulator's part of `acrg-bench demo`: room set, caches, reference "
                                        "policies, pictures")
    p.add_argument("--out", default="out/demo", help="folder for the pictures (default: %(default)s)")
    add_preset_option(p)
    p.add_argument("--workers", type=int, default=2, help="parallel cache builders (default: %(default)s)")
    p.add_argument("--data-dir", default=None, help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)")
    add_folder_options(p)
    p.set_defaults(fn=_cmd_demo)

    from acrg_bullet.tools.doctor import add_doctor_command

    add_folder_options(add_doctor_command(sub))
    for ep in entry_points(group="acrg_bench.commands"):
        ep.load()(sub)  # each plug-in adds its sub-parsers
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(message)s")
    from acrg_bullet.data.parallel import MissingExtra
    from acrg_bullet.roomspec.spec import SpecError
    from acrg_bullet.sim.render import BadFrameError, RendererError

    try:
        return int(args.fn(args) or 0)
    except (ValueError, KeyError, FileNotFoundError, SpecError, RendererError, BadFrameError, MissingExtra) as e:
        print(f"acrg-bench {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
