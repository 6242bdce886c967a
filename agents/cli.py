"""The agents' commands, mounted into ``acrg-bench`` through the ``acrg_bench.commands`` entry-point group.

``acrg-bench pretrain depth|backbone|depth-baseline``, ``features``, ``train``, ``eval``,
``compare`` and ``curves``; their options are the fields of the ``*Args`` dataclasses of
:mod:`agents.config`. Heavy imports (torch and the models) wait until a command runs, so
``acrg-bench --help`` stays fast; the variant list of ``train --help`` is read only when that help
is shown.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from agents.config import (
    CompareArgs,
    DemoArgs,
    DetectorArgs,
    EvalArgs,
    FeaturesArgs,
    PretrainArgs,
    TrainArgs,
    add_arguments,
    from_namespace,
)

# `pretrain` targets -> PerceptionNet models
PRETRAIN_TARGETS = {"depth": "sarpn", "backbone": "backbone", "depth-baseline": "small"}


def _command(sub: argparse._SubParsersAction, name: str, text: str, args_cls: type | None, fn,
             exclude: tuple[str, ...] = ()) -> argparse.ArgumentParser:
    """A sub-command whose options are the fields of ``args_cls`` (but ``exclude``), run by ``fn``."""
    p = sub.add_parser(name, help=text)
    if args_cls is not None:
        add_arguments(p, args_cls, exclude=exclude)
    p.set_defaults(fn=fn)
    return p


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add the agents' commands to the ``acrg-bench`` sub-parsers (the entry point)."""
    p = sub.add_parser("pretrain", help="pretrain perception on the train rooms: SARPN depth (with the backbone's "
                                        "presence head), the backbone alone, the small depth baseline, or the "
                                        "DETR-style detector")
    targets = p.add_subparsers(dest="target", required=True, metavar="TARGET")
    for name, text in (("depth", "SARPN + presence head (its encoder is the backbone)"),
                       ("backbone", "the encoder + presence head"),
                       ("depth-baseline", "the FastDepth-class depth baseline")):
        _command(targets, name, text, PretrainArgs, _cmd_pretrain, exclude=("model",))
    _command(targets, "detector", "the DETR-style detector (Conditional DETR's decoder, Hungarian matching) on the "
                                  "frozen layer4 maps of a feature store; mAP on the test rooms", DetectorArgs,
             _cmd_pretrain_detector)

    _command(sub, "features", "write every state's backbone map, detections and depths into a feature store, "
                              "for training without a CNN", FeaturesArgs, _cmd_features)

    p = _command(sub, "train", "train a navigation method on the feature store: imitation, then A3C; the best val "
                               "checkpoint is kept", TrainArgs, _cmd_train, exclude=("method", "variant"))
    p.add_argument("--method", required=True, help="random, bc, bc-rnn, org, vtnet or acrg")
    p.add_argument("--variant", default=None, help=_LazyHelp(_variant_help))
    p.add_argument("--show-recipe", action="store_true", help="print the resolved recipe (what the run folder's "
                                                              "recipe.json holds) and exit without training")

    _command(sub, "eval", "evaluate a trained agent on a split's fixed episodes (argmax actions): per-episode "
                          "records and SR / SPL per L_opt bucket", EvalArgs, _cmd_eval)
    _command(sub, "compare", "train what is missing, evaluate every method's repeats on the test episodes, and "
                             "write compare.json, compare.md (Tables I, II) and figures", CompareArgs, _cmd_compare)
    _command(sub, "demo", "what `make demo` runs: build the mini preset, pretrain perception, write the features, "
                          "train every method and compare them, all on a demo budget (about an hour on 2 cores)",
             DemoArgs, _cmd_demo)
    p = sub.add_parser("zoo", help="the model zoo in weights/: list its entries, add a run's best weights as a new "
                                   "version (measured again with the stored weights, refused if worse on val), or "
                                   "remove one that nothing depends on")
    zoo = p.add_subparsers(dest="zoo_command", required=True, metavar="ZOO_COMMAND")
    z = zoo.add_parser("list", help="every entry: version (* current), kind, size, cumulative steps, val and test")
    z.add_argument("--weights-dir", default=None, help="the zoo folder (default: $ACRG_WEIGHTS_DIR or weights/)")
    z.set_defaults(fn=_cmd_zoo_list)
    z = zoo.add_parser("add", help="export RUN's best.pt (a `pretrain depth` or `train` run) as the next version of "
                                   "NAME; compared with the current version on val only")
    z.add_argument("run", help="the run folder (holds best.pt and config.json)")
    z.add_argument("--name", required=True, help="the zoo name, e.g. sarpn-mini, acrg-mini")
    z.add_argument("--data-dir", default=None, help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)")
    z.add_argument("--weights-dir", default=None, help="the zoo folder (default: $ACRG_WEIGHTS_DIR or weights/)")
    z.add_argument("--allow-dirty", action="store_true", help="accept a dirty tree: a run trained from one, or this "
                                                                  "checkout with uncommitted changes (recorded)")
    z.add_argument("--threads", type=int, default=1, help="torch CPU threads of the measurement")
    z.set_defaults(fn=_cmd_zoo_add)
    z = zoo.add_parser("measure", help="measure an entry's val and test numbers again from its zoo file alone, beside "
                                       "the manifest's (the zoo found as $ACRG_WEIGHTS_DIR or weights/)")
    z.add_argument("entry", help="NAME (the current version) or NAME.VERSION, e.g. sarpn-mini, acrg-mini.1")
    z.add_argument("--data-dir", default=None, help="cache folder (default: $ACRG_DATA_DIR or ~/.cache/acrg-bench)")
    z.add_argument("--out", default=None, help="folder of measure.json and measure.md "
                                               "(default: results/zoo-measure/<entry>)")
    z.add_argument("--allow-dirty", action="store_true", help="measure from a tree with uncommitted changes "
                                                              "(stamped in measure.json)")
    z.add_argument("--threads", type=int, default=1, help="torch CPU threads of the measurement")
    z.set_defaults(fn=_cmd_zoo_measure)
    z = zoo.add_parser("remove", help="delete an entry and its file (refused while another entry depends on it); "
                                      "its record stays under the manifest's `removed`")
    z.add_argument("entry", help="the entry, NAME.VERSION (e.g. sarpn-mini.2)")
    z.add_argument("--weights-dir", default=None, help="the zoo folder (default: $ACRG_WEIGHTS_DIR or weights/)")
    z.set_defaults(fn=_cmd_zoo_remove)

    p = _command(sub, "curves", "learning curves of training runs (val and training success and episode length "
                                "against episodes and wall time), all runs on one PNG", None, _cmd_curves)
    p.add_argument("runs", nargs="+", help="run folders of `acrg-bench train` (each with its log.csv)")
    p.add_argument("--out", required=True, help="PNG to write; a JSON summary of each run is written beside it")
    p.add_argument("--title", default="", help="the figure's title (say the preset and the budget)")


class _LazyHelp:
    """A help text computed when argparse formats it (the variant names need torch and the models)."""

    def __init__(self, make):
        self.make = make

    def __str__(self) -> str:
        return self.make()

    def strip(self) -> str:
        return str(self).strip()

    def __mod__(self, params) -> str:
        return str(self) % params


def _variant_help() -> str:
    from agents.methods.registry import METHODS, variants

    listed = "; ".join(f"{m}: {', '.join(variants(m))}" for m in METHODS if m != "random")
    return f"the method's variant (default: the method's own). Variants: {listed}"


def _cmd_pretrain(args: argparse.Namespace) -> int:
    from agents.perception.pretrain import pretrain
    from agents.perception.scoring import format_table

    model = PRETRAIN_TARGETS[args.target]
    result = pretrain(from_namespace(PretrainArgs, args, model=model))
    print(json.dumps({k: v for k, v in result.items() if not isinstance(v, dict)}, indent=1))
    if "depth" in result:
        print(format_table({model: result}))
    if "backbone" in result:
        print("backbone probes (test rooms):", json.dumps(result["backbone"]))
    return 0


def _cmd_pretrain_detector(args: argparse.Namespace) -> int:
    from agents.perception.detr.training import train_detector

    result = train_detector(from_namespace(DetectorArgs, args))
    test = result["test"]
    print(json.dumps({k: v for k, v in result.items() if not isinstance(v, dict)}, indent=1))
    print(f"test rooms: mAP@0.5:0.95 {test['mAP']:.3f}, mAP@0.5 {test['AP50']:.3f} over {test['states']} states, "
          f"{test['objects']} objects")
    return 0


def _cmd_demo(args: argparse.Namespace) -> int:
    from agents.demo import demo

    return demo(from_namespace(DemoArgs, args))


def _cmd_features(args: argparse.Namespace) -> int:
    from agents.perception.extract import extract

    print(json.dumps(extract(from_namespace(FeaturesArgs, args)), indent=1))
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    import sys

    from agents.runtime.nan_guard import NonFiniteLoss
    from agents.train.run import train

    if args.show_recipe:
        from agents.recipe import resolve_recipe

        print(resolve_recipe(from_namespace(TrainArgs, args)).to_json(), end="")
        return 0
    try:
        result = train(from_namespace(TrainArgs, args))
    except NonFiniteLoss as e:
        print(f"acrg-bench train: error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=1))
    return 0


def _cmd_eval(args: argparse.Namespace) -> int:
    from agents.evaluate.run import eval_agent, format_summary

    result = eval_agent(from_namespace(EvalArgs, args))
    print(format_summary(result))
    print(f"wrote {result['out']}/records.json and summary.json")
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    from agents.evaluate.compare import compare_bases

    if args.zoo:
        from agents.zoo import compare_zoo

        result = compare_zoo(from_namespace(CompareArgs, args))
        print((Path(result["out"]) / "zoo.md").read_text())
        print(f"wrote {result['out']}/zoo.json and zoo.md")
        return 0

    result = compare_bases(from_namespace(CompareArgs, args))
    if "bases" in result:  # --base paper,dagger: one compare per base, and the table of both
        print((Path(result["out"]) / "bases.md").read_text())
        print(f"wrote {result['out']}/bases.json, bases.md, and each base's compare in its folder")
        return 0
    if "stores" in result:  # --features a,b: one compare per store, and the side-by-side table
        print((Path(result["out"]) / "perception.md").read_text())
        print(f"wrote {result['out']}/perception.json, perception.md, and each store's compare in its folder")
        return 0
    print((Path(result["out"]) / "compare.md").read_text())
    print(f"wrote {result['out']}/compare.json, compare.md and the figures")
    return 0


def _cmd_zoo_list(args: argparse.Namespace) -> int:
    from agents.zoo import list_rows

    print("\n".join(list_rows(args.weights_dir)))
    return 0


def _cmd_zoo_add(args: argparse.Namespace) -> int:
    from agents.zoo import add, list_rows

    entry = add(args.run, args.name, args.data_dir, args.weights_dir, args.allow_dirty, args.threads)
    print(json.dumps({"added": entry.ref, "file": str(entry.path), "metrics": entry.record["metrics"]}, indent=1))
    print("\n".join(list_rows(args.weights_dir)))
    return 0


def _cmd_zoo_measure(args: argparse.Namespace) -> int:
    from agents.zoo import measure, measure_markdown

    record = measure(args.entry, args.data_dir, args.threads, args.allow_dirty, args.out)
    print(measure_markdown(record) + f"wrote {record['out']}/measure.json and measure.md")
    return 0 if record["within_tolerance"] else 1


def _cmd_zoo_remove(args: argparse.Namespace) -> int:
    from acrg_bullet.data.zoo import Zoo
    from agents.zoo import list_rows

    zoo = Zoo(args.weights_dir)
    record = zoo.remove(args.entry)
    print(f"removed {args.entry} ({int(record['bytes']) / 1e6:.1f} MB); the zoo is {zoo.size() / 1e6:.1f} MB")
    print("\n".join(list_rows(args.weights_dir)))
    return 0


def _cmd_curves(args: argparse.Namespace) -> int:
    from agents.train.curves import plot_curves, read_run, summary_rows

    runs = [read_run(r) for r in args.runs]
    out = plot_curves(runs, args.out, args.title)
    rows = summary_rows(runs)
    out.with_suffix(".json").write_text(json.dumps({"runs": [str(Path(r)) for r in args.runs], "summary": rows},
                                                   indent=1) + "\n")
    print(json.dumps(rows, indent=1))
    print(f"wrote {out}")
    return 0
