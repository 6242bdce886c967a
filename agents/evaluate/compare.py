"""``acrg-bench compare``: train what is missing, evaluate every method's repeats on test, write the tables.

For each method (``acrg`` with each of ``--variants``) and each repeat ``r`` (the training seed):

1. the run folder ``<checkpoints>/<method>[-<variant>][-<store>]-s<r>`` (default ``<data>/<preset>/runs``): a
   finished run (``result.json``) is reused, an interrupted one (``last.pt``) resumed, a missing one
   trained with the preset's default budget (:data:`agents.config.TRAIN_SCALE`); ``random`` needs none;
   with ``--skip-missing`` a repeat without a finished run is left out instead (Table I counts each
   method's repeats, the caption names the seeds left out), and a method or variant with none at all
   loses its row (named in the caption and ``compare.json``'s ``missing``: an ablation in progress);
2. its ``best.pt`` (chosen on val) evaluated on the test episodes (:func:`agents.evaluate.run.eval_agent`)
   into ``<run>/eval-test/``; an evaluation is reused when its key (checkpoint digest, episode file
   digest, preset, split, features) matches, so an interrupted compare picks up where it stopped (a
   plain ``acrg-bench eval`` of the run's ``best.pt`` on test writes the same key, and is reused too);
3. the repeats aggregated (:func:`agents.evaluate.tables.aggregate`).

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
from dataclasses import asdict, replace
from pathlib import Path

from acrg_bullet.data.cache import CacheSettings
from acrg_bullet.data.presets import data_dir, get_preset
from acrg_bullet.roomspec.folders import checkout_commit
from acrg_bullet.roomspec.io import atomic_write
from acrg_bullet.task.metrics import Summary
from acrg_bullet.task.outcomes import RoomCaches, outcome_fractions
from agents.config import CompareArgs, EvalArgs, TrainArgs
from agents.evaluate.complexity_table import complexity_markdown, complexity_rows
from agents.evaluate.figures import outcome_figure, trajectory_figure
from agents.evaluate.run import eval_agent, eval_key
from agents.evaluate.tables import (
    BUCKET_KEYS,
    LABELS,
    aggregate,
    markdown,
    mean_outcomes,
    outcome_markdown,
    perception_markdown,
)
from agents.methods.registry import run_dirname, run_name
from agents.train.curves import plot_curves, read_run
from agents.train.run import recipe as train_recipe

log = logging.getLogger(__name__)
DEFAULT_REPEATS = {"tiny": 1, "demo": 1, "mini": 3, "mini-wide": 3, "paper": 5}


def entries(args: CompareArgs) -> list[tuple[str, str | None]]:
    """(method, variant) pairs: each method once, ``acrg`` once per ``--variants`` name (None: its default)."""
    out: list[tuple[str, str | None]] = []
    for m in args.methods:
        if m == "acrg" and args.variants:
            out += [("acrg", None if v in ("full", "acrg") else v) for v in args.variants]
        else:
            out.append((m, None))
    return out


def _run_folder(args: CompareArgs, method: str, variant: str | None, seed: int) -> Path:
    base = Path(args.checkpoints) if args.checkpoints else data_dir(args.data_dir) / args.preset / "runs"
    return base / run_dirname(method, variant, seed, args.features)


# TrainArgs fields that say where and how fast a run ran, not what it learned: left out of the recipe check
RUN_LOCAL = frozenset({"data_dir", "out", "device", "threads", "resume", "backend", "ray_address", "ray_max_staleness",
                       "checkpoint_every", "log_every", "val_envs", "imitation", "variant"})


def recipe_differences(args: CompareArgs, method: str, variant: str | None, seed: int, config: Path
                       ) -> dict[str, list]:
    """Where a run's ``config.json`` departs from the preset's recipe for ``method``: key -> [run's, recipe's].

    The recipe is what compare would train (:func:`agents.train.run.recipe`: TRAIN_SCALE, METHOD_SCALE). Keys the
    run's code did not record yet (older runs) and :data:`RUN_LOCAL` are not compared. Empty for ``random`` and
    for a run without a config.
    """
    if method == "random" or not config.exists():
        return {}
    stored = json.loads(config.read_text())
    recipe = asdict(train_recipe(TrainArgs(method=method, variant=variant, preset=args.preset,
                                           features=args.features, seed=seed)))
    if "val_episodes" in stored:  # a run records the count it validated on; the recipe's 0 means all of them
        total = len(json.loads((data_dir(args.data_dir) / args.preset / "episodes_val.json").read_text())["episodes"])
        recipe["val_episodes"] = min(recipe["val_episodes"] or total, total)
    return {k: [stored[k], v] for k, v in recipe.items() if k not in RUN_LOCAL and k in stored and stored[k] != v}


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
                        features=args.features, seed=seed, threads=args.threads, resume=(run / "last.pt").exists()),
              progress=progress)
    best = run / "best.pt"
    if not best.exists():
        raise FileNotFoundError(f"{best}: the run finished without a best checkpoint; look at {run / 'log.csv'}")
    return best


def _eval_key(args: CompareArgs, method: str, checkpoint: Path | None, seed: int) -> dict:
    return eval_key(method, args.preset, args.split, args.features, checkpoint, args.episodes, seed, args.data_dir)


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
                        envs=args.envs, episodes=args.episodes, seed=seed, threads=args.threads), extra={"key": key})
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
    folder = Path(args.archive) / run_dirname(method, variant, seed, args.features)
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


def compare(args: CompareArgs, progress: bool = True) -> dict:
    """Run the comparison (see the module doc); returns what ``compare.json`` holds."""
    preset = get_preset(args.preset)
    repeats = args.repeats or DEFAULT_REPEATS[preset.name]
    out = Path(args.out) if args.out else Path("results") / preset.name
    results: dict[str, dict] = {}
    runs: dict[str, list[str]] = {}
    first_repeat: dict[str, Summary] = {}
    outcomes: dict[str, dict[str, float]] = {}
    from_archive: dict[str, list[int]] = {}
    skipped: dict[str, list[int]] = {}  # --skip-missing: seeds without a finished run, per method
    missing: list[str] = []  # --skip-missing: methods (variants) without any, their rows left out
    recipes: dict[str, dict[int, dict]] = {}  # repeats trained with another recipe than the preset's
    caches = RoomCaches(data_dir(args.data_dir) / preset.name, CacheSettings.for_size(preset.size))
    with caches:
        for method, variant in entries(args):
            name = run_name(method, variant)
            summaries, runs[name] = [], []
            for seed in range(repeats):
                folder = _run_folder(args, method, variant, seed)
                here = (folder / "best.pt").exists()
                old = archived_repeat(args, method, variant, seed) \
                    if args.archive and method != "random" and not here else None
                if old is not None:
                    summaries.append(old[0])
                    runs[name].append(str(old[1]))
                    from_archive.setdefault(name, []).append(seed)
                    if differ := recipe_differences(args, method, variant, seed, old[1] / "config.json"):
                        recipes.setdefault(name, {})[seed] = differ
                    continue
                if args.skip_missing and method != "random" and not (folder / "result.json").exists():
                    skipped.setdefault(name, []).append(seed)
                    continue
                best = ensure_trained(args, method, variant, seed, progress)
                summaries.append(evaluate_repeat(args, method, variant, seed, best))
                runs[name].append(None if best is None else str(best.parent))
                if best is not None and (differ := recipe_differences(args, method, variant, seed,
                                                                      best.parent / "config.json")):
                    recipes.setdefault(name, {})[seed] = differ
                if args.archive and best is not None:
                    archive_repeat(Path(args.archive), best.parent, args.split)
            if not summaries:
                none = (f"{name}: no finished run among seeds 0-{repeats - 1} in "
                        f"{_run_folder(args, method, variant, 0).parent}; train one, or leave --skip-missing out "
                        "to train them")
                log.warning("%s; its row is left out", none)
                missing.append(name)
                skipped.pop(name, None)
                continue
            results[name] = aggregate(summaries, seed=args.seed)
            first_repeat[name] = summaries[0]
            outcomes[name] = mean_outcomes([outcome_fractions(s.results, caches) for s in summaries])
    if not results:
        raise FileNotFoundError(none)
    reduced = preset.name != "paper"
    caption = (f"{preset.name} preset, {args.split} split, {repeats} repeat(s)"
               + (f", {args.episodes} of the split's episodes (a SUBSET, evenly spaced)" if args.episodes else "")
               + (" (REDUCED SCALE: not the paper's 120 rooms and 2M-episode schedule)" if reduced else "")
               + (f"; {args.note}" if args.note else "")
               + _archived_note(from_archive) + _skipped_note(skipped) + _recipe_note(recipes)
               + (f"; MISSING ROWS (no finished run, left out): {', '.join(missing)}" if missing else ""))
    record = {"preset": preset.name, "split": args.split, "repeats": repeats, "reduced_scale": reduced,
              "episodes": next(iter(results.values()))["all"]["n"] if results else 0, "buckets": list(BUCKET_KEYS),
              "commit": checkout_commit() or "unknown", "config": asdict(args), "runs": runs, "archived": from_archive,
              "skipped": skipped, "missing": missing, "recipes": recipes,
              "results": results, "outcomes": outcomes,
              "complexity": complexity_rows([m for m, _ in entries(args)])}
    atomic_write(out / "compare.json", json.dumps(record, indent=1) + "\n")
    atomic_write(out / "compare.md", markdown(results, caption) + "\n" + outcome_markdown(outcomes, caption)
                 + "\n" + complexity_markdown(record["complexity"]))
    trained = [read_run(r[0]) for r in runs.values() if r and r[0] is not None and (Path(r[0]) / "log.csv").exists()]
    if trained:
        plot_curves(trained, out / "learning_curves.png",  # the runs' own val curves, not the table's test split
                    f"learning curves of each method's first repeat (val and training episodes); table: {caption}")
    bucket_figure(results, out / "buckets.png", caption)
    outcome_figure(outcomes, out / "outcomes.png", caption)
    if first_repeat:
        trajectory_figure(first_repeat, preset.name, out / "trajectories.png", data=args.data_dir,
                          title=f"trajectories (first repeat), {caption}")
    for name, run in runs.items():
        if run and run[0] is not None and (Path(run[0]) / "best.pt").exists():  # not for an archived repeat
            attention_maps(args, Path(run[0]) / "best.pt", first_repeat[name], out / f"attention_{name}.png",
                           f"{name}: region attention to the target (first repeat), {caption}")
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
    preset = get_preset(args.preset)
    out = Path(args.out) if args.out else Path("results") / preset.name
    records = {s: compare(replace(args, features=s, out=str(out / s)), progress) for s in stores}
    first = next(iter(records.values()))
    caption = (f"{preset.name} preset, {args.split} split, up to {first['repeats']} repeat(s) per store"
               + (" (REDUCED SCALE: not the paper's 120 rooms and 2M-episode schedule)" if first["reduced_scale"]
                  else "") + (f"; {args.note}" if args.note else ""))
    summary = {"preset": preset.name, "split": args.split, "stores": stores, "commit": first["commit"],
               "results": {s: r["results"] for s, r in records.items()},
               "folders": {s: r["out"] for s, r in records.items()}}
    atomic_write(out / "perception.json", json.dumps(summary, indent=1) + "\n")
    atomic_write(out / "perception.md", perception_markdown(records, caption))
    perception_figure(records, out / "perception.png", caption)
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
