"""``acrg-bench compare``: train what is missing, evaluate every method's repeats on test, write the tables.

For each method (``acrg`` with each of ``--variants``) and each repeat ``r`` (the training seed):

1. the run folder ``<checkpoints>/<method>[-<variant>][-<store>]-s<r>`` (default ``<data>/<preset>/runs``): a
   finished run (``result.json``) is reused, an interrupted one (``last.pt``) resumed, a missing one
   trained with the preset's recipe (:func:`agents.recipe.resolve_recipe`); ``random`` needs none;
   with ``--skip-missing`` a repeat without a finished run is left out instead (Table I counts each
   method's repeats, the caption names the seeds left out), and a method or variant with none at all
   loses its row (named in the caption and ``compare.json``'s ``missing``: an ablation in progress);
2. its ``best.pt`` (chosen on val) evaluated on the test episodes (:func:`agents.evaluate.run.eval_agent`)
   into ``<run>/eval-test/``; an evaluation is reused when its key (checkpoint digest, episode file
   digest, preset, split, features) matches, so an interrupted compare picks up where it stopped (a
   plain ``acrg-bench eval`` of the run's ``best.pt`` on test writes the same key, and is reused too);
3. the repeats aggregated (:func:`agents.evaluate.tables.aggregate`).

In code, :func:`compare` is four parts, each testable alone: :func:`collect_repeats` sources each repeat
(:func:`source_repeat`: a :class:`Repeat` record from the archive, skipped, or from its run, trained and
evaluated where needed), :func:`aggregate_repeats` makes the table's :class:`Rows`, :func:`write_report` writes
``compare.json`` (:func:`compare_record`) and ``compare.md`` under the :func:`caption`, and :func:`draw_figures`
draws.

Every reused run's ``config.json`` is checked against the recipe compare would train
(:func:`recipe_differences`): a run made with other flags is reported, per key, in ``compare.json``
(``recipes``) and named in the tables' caption, and an interrupted one is not resumed with the preset's
recipe (an error says so).

With ``--archive DIR`` every evaluated repeat's small outputs (:data:`ARCHIVED` and the test records)
are copied into ``DIR/<run folder name>/``, a folder meant for git: checkpoints live in the data
directory, which a later machine may not have, so a repeat whose run is absent here (no ``best.pt``)
is taken from its archived records instead of being trained again, provided their key matches in
everything but the checkpoint digest (kept as the record of which checkpoint it was): the same episodes,
split and feature store (:func:`~acrg_bullet.data.features.store_stamp`: the same perception weights,
detector and caches). Repeats thus accumulate over machines; ``compare.json`` lists which came from
the archive.

A comparison is a result: it is refused from a tree with uncommitted changes unless ``--allow-dirty``
(:func:`~acrg_bullet.roomspec.folders.result_stamp`, checked before anything is trained), which ``compare.json``
records (``dirty``, ``dirty_files``, ``allow_dirty``) and, on a dirty tree, the caption says.

Written into ``--out`` (default ``results/<preset>/``): ``compare.json`` (per method and bucket the
mean and variance over repeats and the bootstrap interval, the episodes, repeats, preset, commit and
the full config), ``compare.md`` (Tables I and II beside the paper's numbers, and the complexity table of
:mod:`agents.evaluate.complexity_table`) and the figures
``learning_curves.png`` (every trained method's first repeat), ``buckets.png`` (SR and SPL by
L_opt bucket), ``outcomes.png`` (how the episodes ended: success, near miss, a wrong Done with or
without the target in view, the step limit; :mod:`acrg_bullet.task.outcomes`), ``trajectories.png``
(every method's path in a few test episodes per room type) and
``attention_<method>.png`` for the transformer methods (ACRG, VTNet: the region attention to the
target on the frames of a test episode per room type, the paper's figures 10 and 11).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from acrg_bullet.data.cache import CacheSettings
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.roomspec.folders import result_stamp
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.outcomes import RoomCaches, outcome_fractions
from agents.config import CompareArgs, EvalArgs, TrainArgs, per_preset
from agents.evaluate.complexity_table import complexity_markdown, complexity_rows
from agents.evaluate.figures import outcome_figure, trajectory_figure
from agents.evaluate.run import eval_agent, eval_key
from agents.evaluate.tables import (
    BUCKET_KEYS,
    LABELS,
    aggregate,
    based,
    markdown,
    mean_outcomes,
    outcome_markdown,
    perception_markdown,
)
from agents.methods.registry import run_dirname, run_name
from agents.recipe import BASES, base_matters, default_base, other_base, resolve_recipe
from agents.runtime.checkpoints import ARCH_VERSIONS
from agents.train.curves import plot_curves, read_run

log = logging.getLogger(__name__)
DEFAULT_REPEATS: dict[str, int] = per_preset("repeats")  # training seeds per method (agents/recipes.toml)


def entries(args: CompareArgs) -> list[tuple[str, str | None]]:
    """(method, variant) pairs: each method once, ``acrg`` once per ``--variants`` name (None: its default)."""
    out: list[tuple[str, str | None]] = []
    for m in args.methods:
        if m == "acrg" and args.variants:
            out += [("acrg", None if v in ("full", "acrg") else v) for v in args.variants]
        else:
            out.append((m, None))
    return list(dict.fromkeys(out))  # once each: a row aggregates every repeat of its name (full == acrg)


def _run_folder(args: CompareArgs, method: str, variant: str | None, seed: int) -> Path:
    base = Path(args.checkpoints) if args.checkpoints else data_dir(args.data_dir) / args.preset / "runs"
    return base / run_dirname(method, variant, seed, args.features, other_base(args.preset, args.base))


def base_recipe(args: CompareArgs) -> str:
    """The base recipe of the repeats compare trains: ``--base``, else the preset's."""
    if args.base is not None and args.base not in BASES:
        raise ValueError(f"base {args.base!r}; expected one of {', '.join(BASES)}")
    return args.base or default_base(args.preset)


# TrainArgs fields that say where and how fast a run ran, not what it learned: left out of the recipe check
RUN_LOCAL = frozenset({"data_dir", "out", "device", "threads", "resume", "backend", "ray_address", "ray_max_staleness",
                       "checkpoint_every", "log_every", "val_envs", "imitation", "variant"})


def recipe_differences(args: CompareArgs, method: str, variant: str | None, seed: int, config: Path
                       ) -> dict[str, list]:
    """Where a run's ``config.json`` departs from the preset's recipe for ``method``: key -> [run's, recipe's].

    The recipe is what compare would train (:func:`agents.recipe.resolve_recipe`, flat). Keys the
    run's code did not record yet (older runs) and :data:`RUN_LOCAL` are not compared. Empty for ``random`` and
    for a run without a config.
    """
    if method == "random" or not config.exists():
        return {}
    stored = json.loads(config.read_text())
    recipe = resolve_recipe(TrainArgs(method=method, variant=variant, preset=args.preset, features=args.features,
                                      seed=seed, base=args.base)).flat()
    if "val_episodes" in stored:  # a run records the count it validated on; the recipe's 0 means all of them
        total = len(json.loads((data_dir(args.data_dir) / args.preset / "episodes_val.json").read_text())["episodes"])
        recipe["val_episodes"] = min(recipe["val_episodes"] or total, total)
    differ = {k: [stored[k], v] for k, v in recipe.items() if k not in RUN_LOCAL and k in stored and stored[k] != v}
    if (have := stored.get("arch_version", 1)) != ARCH_VERSIONS[method]:  # runs before the key: version 1
        differ["arch_version"] = [have, ARCH_VERSIONS[method]]
    return differ


def _recipe_note(recipes: dict[str, dict[int, dict]]) -> str:
    """The caption's words for the repeats trained with another recipe than the preset's, e.g. ``; OTHER ...``."""
    if not recipes:
        return ""
    return "; OTHER RECIPE than the preset's (compare.json: recipes): " + ", ".join(
        f"{name} s{seed} ({', '.join(diff)})" for name, per_seed in recipes.items() for seed, diff in per_seed.items())


def ensure_trained(args: CompareArgs, method: str, variant: str | None, seed: int, progress: bool) -> Path | None:
    """The run's ``best.pt`` (training or resuming it first if allowed); None for ``random``.

    Raises:
        ValueError: an interrupted run to resume was started with another recipe than the preset's (resuming
            it with the preset's would mix the two).
    """
    if method == "random":
        return None
    from agents.train.run import train

    run = _run_folder(args, method, variant, seed)
    if not (run / "result.json").exists():
        if not args.train:
            raise FileNotFoundError(f"{run}: no finished run of {run_name(method, variant)} seed {seed}; "
                                    "drop --no-train to train it, or pass --checkpoints with the runs")
        differ = recipe_differences(args, method, variant, seed, run / "config.json") \
            if (run / "last.pt").exists() else {}
        if differ:
            raise ValueError(f"{run}: an interrupted run with another recipe than the preset's "
                             f"({', '.join(f'{k}={a!r}, recipe {b!r}' for k, (a, b) in differ.items())}); resume it "
                             "with `acrg-bench train --resume` and its own flags, or move it away to train anew")
        log.info("training %s seed %d into %s", run_name(method, variant), seed, run)
        train(TrainArgs(method=method, variant=variant, preset=args.preset, data_dir=args.data_dir, out=str(run),
                        features=args.features, seed=seed, threads=args.threads, resume=(run / "last.pt").exists(),
                        base=args.base),
              progress=progress)
    best = run / "best.pt"
    if not best.exists():
        raise FileNotFoundError(f"{best}: the run finished without a best checkpoint; look at {run / 'log.csv'}")
    return best


def _eval_key(args: CompareArgs, method: str, checkpoint: Path | None, seed: int) -> dict:
    """The evaluation's key (:func:`~agents.evaluate.run.eval_key`): a run's own base recipe, or without a
    checkpoint (an archived repeat) the one compare asks for, so that another recipe's repeat is never merged."""
    return eval_key(method, args.preset, args.split, args.features, checkpoint, args.episodes, seed, args.data_dir,
                    None if checkpoint is not None else base_recipe(args))


def evaluate_repeat(args: CompareArgs, method: str, variant: str | None, seed: int, checkpoint: Path | None
                    ) -> Summary:
    """The test records of one repeat: reused when the stored evaluation's key matches, else evaluated."""
    out = (checkpoint.parent if checkpoint else _run_folder(args, method, variant, seed)) / f"eval-{args.split}"
    key = _eval_key(args, method, checkpoint, seed)
    summary, records = out / "summary.json", out / "records.json"
    if summary.exists() and records.exists() and json.loads(summary.read_text()).get("key") == key:
        return Summary.from_json(records.read_text())
    eval_agent(EvalArgs(method=method, checkpoint=None if checkpoint is None else str(checkpoint), split=args.split,
                        preset=args.preset, data_dir=args.data_dir, features=args.features, out=str(out),
                        envs=args.envs, episodes=args.episodes, seed=seed, threads=args.threads,
                        allow_dirty=args.allow_dirty), extra={"key": key})
    return Summary.from_json(records.read_text())


ARCHIVED = ("config.json", "result.json", "log.csv")  # a run's small outputs, besides eval-<split>/


def archive_repeat(archive: Path, run: Path, split: str) -> Path:
    """Copy run folder ``run``'s small outputs and its ``eval-<split>`` records into ``archive/<run name>/``."""
    dest = archive / run.name
    for rel in (*ARCHIVED, f"eval-{split}/summary.json", f"eval-{split}/records.json"):
        if (run / rel).exists():
            atomic_write(dest / rel, (run / rel).read_text())
    return dest


def archived_repeat(args: CompareArgs, method: str, variant: str | None, seed: int) -> tuple[Summary, Path] | None:
    """An archived repeat's records and folder, or None if the archive has none.

    Raises:
        ValueError: the archived evaluation was made on other episodes, split, store or preset (its key
            differs in more than the checkpoint); the message names the keys.
    """
    folder = Path(args.archive) / run_dirname(method, variant, seed, args.features, other_base(args.preset, args.base))
    summary, records = folder / f"eval-{args.split}" / "summary.json", folder / f"eval-{args.split}" / "records.json"
    if not (summary.exists() and records.exists()):
        return None
    stored = json.loads(summary.read_text()).get("key") or {}
    want = _eval_key(args, method, None, seed)
    differ = sorted(k for k in want if k != "checkpoint" and stored.get(k) != want[k])
    if differ:
        raise ValueError(f"{summary}: archived with another {', '.join(differ)} "
                         f"({', '.join(f'{k}={stored.get(k)!r}, now {want[k]!r}' for k in differ)}); "
                         "retrain that repeat or remove the archived folder")
    return Summary.from_json(records.read_text()), folder


def _archived_note(from_archive: dict[str, list[int]]) -> str:
    """The caption's words for the repeats taken from the archive, e.g. ``; ... bc s1/s2``."""
    if not from_archive:
        return ""
    return "; from archived test records (runs of an earlier machine): " + ", ".join(
        f"{name} s{'/s'.join(map(str, seeds))}" for name, seeds in from_archive.items())


def _skipped_note(skipped: dict[str, list[int]]) -> str:
    if not skipped:
        return ""
    return ("; FEWER REPEATS for some methods (no finished run, left out): "
            + ", ".join(f"{m} seed(s) {', '.join(map(str, s))}" for m, s in skipped.items()))


# --- one repeat ---------------------------------------------------------------------------------------
SOURCES = ("run", "archive", "skipped")  # where a Repeat's test records came from


@dataclass(frozen=True)
class Repeat:
    """One repeat of a table row: a training seed of a method (variant), and where its test records came from.

    ``source`` is one of :data:`SOURCES`:

    * ``run``: its run folder here (``folder``; trained, resumed or reused first), or for ``random``, which
      trains nothing, no folder;
    * ``archive``: the records an earlier machine archived (``folder``: the archived folder);
    * ``skipped``: ``--skip-missing`` and no finished run (``folder``: where it would be; no ``summary``).

    ``recipe``: where the run's ``config.json`` departs from the preset's recipe (:func:`recipe_differences`).
    """

    method: str
    variant: str | None
    seed: int
    source: str
    folder: Path | None
    summary: Summary | None = None
    recipe: dict[str, list] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.source not in SOURCES:
            raise ValueError(f"repeat source {self.source!r}; expected one of {', '.join(SOURCES)}")
        if (self.summary is None) != (self.source == "skipped"):
            raise ValueError(f"a {self.source} repeat {'needs' if self.summary is None else 'has'} test records")

    @property
    def name(self) -> str:
        """The row's name: the method, or ``acrg-<variant>``."""
        return run_name(self.method, self.variant)


# --- collecting --------------------------------------------------------------------------------------
def collect_repeats(args: CompareArgs, repeats: int, progress: bool = True) -> list[Repeat]:
    """Seeds ``0 .. repeats - 1`` of every :func:`entries` row, in table order (see :func:`source_repeat`)."""
    return [source_repeat(args, method, variant, seed, progress)
            for method, variant in entries(args) for seed in range(repeats)]


def source_repeat(args: CompareArgs, method: str, variant: str | None, seed: int, progress: bool = True) -> Repeat:
    """One repeat's test records: archived when its run is not on this machine, skipped (``--skip-missing``,
    no finished run), or its run's: trained where missing, evaluated where not yet (and archived, with
    ``--archive``)."""
    folder = _run_folder(args, method, variant, seed)
    trains = method != "random"
    if args.archive and trains and not (folder / "best.pt").exists():
        if (old := archived_repeat(args, method, variant, seed)) is not None:
            summary, where = old
            return Repeat(method, variant, seed, "archive", where, summary,
                          recipe_differences(args, method, variant, seed, where / "config.json"))
    if args.skip_missing and trains and not (folder / "result.json").exists():
        return Repeat(method, variant, seed, "skipped", folder)
    best = ensure_trained(args, method, variant, seed, progress)
    summary = evaluate_repeat(args, method, variant, seed, best)
    if best is None:  # random: no run folder
        return Repeat(method, variant, seed, "run", None, summary)
    if args.archive:
        archive_repeat(Path(args.archive), best.parent, args.split)
    return Repeat(method, variant, seed, "run", best.parent, summary,
                  recipe_differences(args, method, variant, seed, best.parent / "config.json"))


# --- aggregating -------------------------------------------------------------------------------------
@dataclass
class Rows:
    """The repeats aggregated into the table's rows (keyed by row name, in table order), and what the caption
    says about them."""

    results: dict[str, dict] = field(default_factory=dict)  # :func:`~agents.evaluate.tables.aggregate`
    outcomes: dict[str, dict[str, float]] = field(default_factory=dict)  # mean outcome fractions
    first: dict[str, Repeat] = field(default_factory=dict)  # the figures' repeat: the first one not skipped
    runs: dict[str, list[str | None]] = field(default_factory=dict)  # each repeat's folder (None: random's)
    archived: dict[str, list[int]] = field(default_factory=dict)  # seeds taken from the archive
    skipped: dict[str, list[int]] = field(default_factory=dict)  # seeds left out (--skip-missing)
    missing: list[str] = field(default_factory=list)  # rows without any repeat, left out
    recipes: dict[str, dict[int, dict]] = field(default_factory=dict)  # seed -> its recipe_differences


def aggregate_repeats(repeats: list[Repeat], outcomes_of: Callable[[Summary], dict[str, float]], seed: int) -> Rows:
    """The rows of ``repeats`` (grouped by :attr:`Repeat.name`): each one's aggregate over its repeats not
    skipped (bootstrap ``seed``) and mean ``outcomes_of`` (a Summary's outcome fractions); a row whose every
    repeat was skipped is left out, named in ``missing``.

    Raises:
        FileNotFoundError: every row is missing; names each row's run folder.
    """
    rows = Rows()
    groups: dict[str, list[Repeat]] = {}
    for r in repeats:
        groups.setdefault(r.name, []).append(r)
    for name, group in groups.items():
        done = [r for r in group if r.source != "skipped"]
        rows.runs[name] = [None if r.folder is None else str(r.folder) for r in done]
        if not done:
            log.warning("%s; its row is left out", _no_run(group))
            rows.missing.append(name)
            continue
        _set_if(rows.skipped, name, [r.seed for r in group if r.source == "skipped"])
        _set_if(rows.archived, name, [r.seed for r in done if r.source == "archive"])
        _set_if(rows.recipes, name, {r.seed: r.recipe for r in done if r.recipe})
        rows.results[name] = aggregate([r.summary for r in done], seed=seed)
        rows.first[name] = done[0]
        rows.outcomes[name] = mean_outcomes([outcomes_of(r.summary) for r in done])
    if not rows.results:
        raise FileNotFoundError("; ".join(_no_run(groups[name]) for name in rows.missing))
    return rows


def _set_if(table: dict, key: str, value: list | dict) -> None:
    """``table[key] = value`` unless ``value`` is empty: the caption and compare.json list only what happened."""
    if value:
        table[key] = value


def _no_run(group: list[Repeat]) -> str:
    """Why a row has no repeat: its seeds and the folder they were looked for in."""
    return (f"{group[0].name}: no finished run among seeds 0-{len(group) - 1} in {group[0].folder.parent}; "
            "train one, or leave --skip-missing out to train them")


# --- the report --------------------------------------------------------------------------------------
def caption(args: CompareArgs, preset: str, repeats: int, rows: Rows, stamp: dict | None = None) -> str:
    """The tables' and figures' caption: the scale, the subset, the note, and every departure from a plain run
    (archived, skipped and missing repeats, other recipes, a dirty tree in ``stamp``: see :func:`dirty_note`)."""
    return (f"{preset} preset, {args.split} split, {repeats} repeat(s), base recipe {_base_words(args)}"
            + (f", {args.episodes} of the split's episodes (a SUBSET, evenly spaced)" if args.episodes else "")
            + (" (REDUCED SCALE: not the paper's 120 rooms and 2M-episode schedule)" if preset != "paper" else "")
            + (f"; {args.note}" if args.note else "")
            + _archived_note(rows.archived) + _skipped_note(rows.skipped) + _recipe_note(rows.recipes)
            + (f"; MISSING ROWS (no finished run, left out): {', '.join(rows.missing)}" if rows.missing else "")
            + dirty_note(stamp))


def _base_words(args: CompareArgs) -> str:
    base = base_recipe(args)
    return "paper (the paper's imitation, then A3C)" if base == "paper" else \
        f"{base} (BEYOND THE PAPER: DAgger of the whole agent before A3C)"


def dirty_note(stamp: dict | None) -> str:
    """The caption's words for a result made from a dirty tree (``--allow-dirty``; :func:`result_stamp`)."""
    if not stamp or not stamp["dirty"]:
        return ""
    return (f"; FROM A DIRTY TREE (--allow-dirty: {stamp['commit'][:12]}+dirty, {len(stamp['dirty_files'])} "
            "file(s) changed, listed in the json's dirty_files)")


def compare_record(args: CompareArgs, preset: str, repeats: int, rows: Rows, stamp: dict) -> dict:
    """What ``compare.json`` holds (see the module doc); ``stamp``: :func:`result_stamp`'s, the code's commit."""
    return {"preset": preset, "split": args.split, "repeats": repeats, "reduced_scale": preset != "paper",
            "episodes": next(iter(rows.results.values()))["all"]["n"] if rows.results else 0,
            "buckets": list(BUCKET_KEYS), **stamp, "config": asdict(args),
            "runs": rows.runs, "archived": rows.archived, "skipped": rows.skipped, "missing": rows.missing,
            "recipes": rows.recipes, "results": rows.results, "outcomes": rows.outcomes,
            "complexity": complexity_rows([m for m, _ in entries(args)])}


def write_report(out: Path, record: dict, text: str) -> None:
    """``compare.json`` (``record``) and ``compare.md`` (Tables I and II, the outcomes and the complexity table,
    captioned ``text``) into ``out``."""
    atomic_write(out / "compare.json", json.dumps(record, indent=1) + "\n")
    atomic_write(out / "compare.md", markdown(record["results"], text) + "\n"
                 + outcome_markdown(record["outcomes"], text) + "\n" + complexity_markdown(record["complexity"]))


# --- the figures -------------------------------------------------------------------------------------
def draw_figures(args: CompareArgs, preset: str, out: Path, rows: Rows, text: str) -> None:
    """The module doc's figures into ``out``, captioned ``text``: the learning curves of each row's first repeat
    with a training log, buckets, outcomes, trajectories, and attention maps where a first repeat's checkpoint
    is here (not for an archived one)."""
    trained = [read_run(r.folder) for r in rows.first.values() if r.folder is not None
               and (r.folder / "log.csv").exists()]
    if trained:
        plot_curves(trained, out / "learning_curves.png",  # the runs' own val curves, not the table's test split
                    f"learning curves of each method's first repeat (val and training episodes); table: {text}")
    bucket_figure(rows.results, out / "buckets.png", text)
    outcome_figure(rows.outcomes, out / "outcomes.png", text)
    if rows.first:
        trajectory_figure({name: r.summary for name, r in rows.first.items()}, preset, out / "trajectories.png",
                          data=args.data_dir, title=f"trajectories (first repeat), {text}")
    for name, r in rows.first.items():
        if r.folder is not None and (r.folder / "best.pt").exists():
            attention_maps(args, r.folder / "best.pt", r.summary, out / f"attention_{name}.png",
                           f"{name}: region attention to the target (first repeat), {text}")


# --- compare -----------------------------------------------------------------------------------------
def compare(args: CompareArgs, progress: bool = True) -> dict:
    """Run the comparison (see the module doc); returns what ``compare.json`` holds, and ``out``.

    Raises:
        DirtyTree: the code has uncommitted changes and not ``args.allow_dirty`` (before anything runs).
    """
    stamp = result_stamp("a comparison", args.allow_dirty)
    preset = get_preset(args.preset)
    base_recipe(args)  # a bad --base: refused before any run folder is named after it
    repeats = args.repeats or DEFAULT_REPEATS[preset.name]
    out = Path(args.out) if args.out else Path("results") / preset.name
    found = collect_repeats(args, repeats, progress)
    with RoomCaches(data_dir(args.data_dir) / preset.name, CacheSettings.for_size(preset.size)) as caches:
        rows = aggregate_repeats(found, lambda s: outcome_fractions(s.results, caches), args.seed)
    text = caption(args, preset.name, repeats, rows, stamp)
    record = compare_record(args, preset.name, repeats, rows, stamp)
    write_report(out, record, text)
    draw_figures(args, preset.name, out, rows, text)
    return {**record, "out": str(out)}


def compare_stores(args: CompareArgs, progress: bool = True) -> dict:
    """``--features a,b,...``: :func:`compare` once per feature store, into ``<out>/<store>/``, then
    ``perception.md``, ``perception.json`` and ``perception.png`` in ``<out>``: every method under every
    store side by side (oracle, noisy-oracle and learned detections: how much of each method's success is
    perception).
    One store is :func:`compare` itself."""
    stores = [s for s in args.features.split(",") if s]
    if len(set(stores)) != len(stores) or not stores:
        raise ValueError(f"features {args.features!r}: expected distinct store names separated by commas")
    if len(stores) == 1:
        return compare(replace(args, features=stores[0]), progress)
    stamp = result_stamp("a comparison", args.allow_dirty)  # before the first store's compare
    preset = get_preset(args.preset)
    out = Path(args.out) if args.out else Path("results") / preset.name
    records = {s: compare(replace(args, features=s, out=str(out / s)), progress) for s in stores}
    first = next(iter(records.values()))
    caption = (f"{preset.name} preset, {args.split} split, up to {first['repeats']} repeat(s) per store"
               + (" (REDUCED SCALE: not the paper's 120 rooms and 2M-episode schedule)" if first["reduced_scale"]
                  else "") + (f"; {args.note}" if args.note else "") + dirty_note(stamp))
    summary = {"preset": preset.name, "split": args.split, "stores": stores, **stamp,
               "results": {s: r["results"] for s, r in records.items()},
               "folders": {s: r["out"] for s, r in records.items()}}
    atomic_write(out / "perception.json", json.dumps(summary, indent=1) + "\n")
    atomic_write(out / "perception.md", perception_markdown(records, caption))
    perception_figure(records, out / "perception.png", caption)
    return {**summary, "out": str(out)}


def compare_bases(args: CompareArgs, progress: bool = True) -> dict:
    """``--base paper,dagger``: :func:`compare` once per base recipe, into ``<out>/<base>/``, then ``bases.md``
    and ``bases.json`` in ``<out>``: Tables I and II with a row per method and base (``ACRG, paper recipe``).
    A method the bases train alike (:func:`~agents.recipe.base_matters`: Random and the floors) is trained and
    shown once, under the preset's base (or the first one named). One base is :func:`compare_stores` itself."""
    bases = [b for b in (args.base or "").split(",") if b] or [None]
    if len(bases) == 1:
        return compare_stores(replace(args, base=bases[0]), progress)
    if len(set(bases)) != len(bases) or any(b not in BASES for b in bases):
        raise ValueError(f"base {args.base!r}: expected distinct names of {', '.join(BASES)} separated by commas")
    if "," in args.features:
        raise ValueError(f"--base {args.base} with --features {args.features}: several bases take one store")
    stamp = result_stamp("a comparison", args.allow_dirty)  # before the first base's compare
    preset = get_preset(args.preset)
    out = Path(args.out) if args.out else Path("results") / preset.name
    home = default_base(preset.name) if default_base(preset.name) in bases else bases[0]
    records, results = {}, {}
    once = {run_name(m, v) for m, v in entries(args) if not base_matters(preset.name, m, v)}
    for b in bases:
        rows = [(m, v) for m, v in entries(args) if b == home or run_name(m, v) not in once]
        if rows:
            records[b] = compare(replace(args, base=b, methods=list(dict.fromkeys(m for m, _ in rows)),
                                         variants=[v or "full" for m, v in rows if m == "acrg"] if args.variants
                                         else args.variants, out=str(out / b)), progress)
    for name in dict.fromkeys(run_name(m, v) for m, v in entries(args)):  # table order, then base order
        for b, r in records.items():
            if name in r["results"] and (name not in once or b == home):
                results[name if name in once else based(name, b)] = r["results"][name]
    first = records[home]
    text = (f"{preset.name} preset, {args.split} split, up to {first['repeats']} repeat(s) per row, base recipes "
            + " and ".join(_base_words(replace(args, base=b)) for b in bases)
            + "; Random and the floors, which the bases train alike, once"
            + (" (REDUCED SCALE: not the paper's 120 rooms and 2M-episode schedule)" if first["reduced_scale"]
               else "") + (f"; {args.note}" if args.note else "") + dirty_note(stamp))
    summary = {"preset": preset.name, "split": args.split, "bases": bases, **stamp, "results": results,
               "folders": {b: r["out"] for b, r in records.items()}}
    atomic_write(out / "bases.json", json.dumps(summary, indent=1) + "\n")
    atomic_write(out / "bases.md", markdown(results, text))
    bucket_figure(results, out / "bases_buckets.png", text)
    return {**summary, "out": str(out)}


def _bars(ax, groups: list[str], series: dict[str, list[dict | None]], metric: str) -> None:
    """One bar group per ``groups`` entry and one bar per ``series`` name; a series holds each group's
    aggregated row (its ``metric``'s mean and 95 % CI as error bars) or None, drawn as no bar."""
    import numpy as np

    width = 0.8 / max(len(series), 1)
    for i, (name, rows) in enumerate(series.items()):
        means = [r[metric]["mean"] if r and r[metric]["mean"] is not None else np.nan for r in rows]
        cis = [r[metric]["ci95"] if r and r[metric]["ci95"] else None for r in rows]
        lo = [m - c[0] if c else 0 for m, c in zip(means, cis)]
        hi = [c[1] - m if c else 0 for m, c in zip(means, cis)]
        ax.bar(np.arange(len(groups)) + i * width, means, width, yerr=[lo, hi], capsize=2, label=name)
    ax.set_xticks(np.arange(len(groups)) + width * (len(series) - 1) / 2, groups)
    ax.set_ylabel(metric)
    ax.set_ylim(0, 1)
    ax.grid(axis="y", alpha=0.3)


def _two_panel_figure(draw, path: Path, title: str) -> Path:
    """An SR panel and an SPL panel, ``draw(ax, metric)`` filling each, saved to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4))
    for ax, metric in zip(axes, ("SR", "SPL")):
        draw(ax, metric)
    axes[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def bucket_figure(results: dict[str, dict], path: Path, caption: str) -> Path:
    """SR and SPL by L_opt bucket, one bar group per bucket and one bar per method (error bars: the 95 % CI)."""
    series = {name: [agg[k] for k in BUCKET_KEYS] for name, agg in results.items()}
    return _two_panel_figure(lambda ax, metric: _bars(ax, list(BUCKET_KEYS), series, metric), path,
                             f"success and SPL by L_opt bucket: {caption}")


def perception_figure(records: dict[str, dict], path: Path, caption: str) -> Path:
    """SR and SPL (all episodes) per method, one bar per feature store: how much of each method's success
    is perception. ``records``: store -> its ``compare.json`` record; a method a store lacks has no bar."""
    methods = list(dict.fromkeys(m for r in records.values() for m in r["results"]))
    series = {s: [r["results"].get(m, {}).get("all") for m in methods] for s, r in records.items()}
    return _two_panel_figure(lambda ax, metric: _bars(ax, [LABELS.get(m, m) for m in methods], series, metric), path,
                             f"success and SPL under each store's detections: {caption}")


def attention_maps(args: CompareArgs, checkpoint: Path, records: Summary, path: Path, title: str) -> Path | None:
    """The paper's figures 10-11 for one run: region attention on the frames of a test episode per room type.

    None (nothing drawn) for a network without a transformer decoder (ORG, bc, ACRG's attention variants).
    """
    from agents.evaluate.attention_maps import attention_figure, cross_attention_module, pick_attention_episodes
    from agents.train.navigation_checkpoint import load_model
    from agents.train.rollout import LockstepEnvs

    model, _ = load_model(checkpoint)
    try:
        cross_attention_module(model)
    except ValueError:
        return None
    envs = LockstepEnvs(1, model.observations, preset=args.preset, split=args.split, data_dir=args.data_dir,
                        features=args.features)
    try:
        return attention_figure(model, pick_attention_episodes(records.results), envs, path, title=title)
    finally:
        envs.close()
