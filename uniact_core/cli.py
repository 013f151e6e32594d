"""The ``uniact`` command line.

Importing this module has no side effects: plugins are loaded and their commands attached in
:func:`main`. Errors a user can act on print as one line and exit with code 2 (``--debug``
shows the traceback).
"""

from __future__ import annotations

import contextlib
import importlib
import json
import os
import sys
from pathlib import Path
from typing import Any

import typer
from rich.console import Console
from rich.table import Table

from uniact_core.errors import UniactError

console = Console()
_debug = {"on": bool(os.environ.get("UNIACT_DEBUG"))}


def _root_callback(debug: bool = typer.Option(False, "--debug", help="Show tracebacks on errors.")) -> None:
    if debug:
        _debug["on"] = True


def _id_span(start: int, size: int) -> str:
    return f"{start:,}–{start + size - 1:,}" if size > 1 else f"{start:,}"


def _ids_text(first_last: list[int] | None) -> str:
    return "-" if first_last is None else _id_span(first_last[0], first_last[1] - first_last[0] + 1)


def plugins_command(json_output: bool = typer.Option(False, "--json", help="Machine-readable output.")) -> None:
    """List loaded plugins: distribution, version, hooks, what each registered and its global ids."""
    from uniact_core.plugins import get_registry
    from uniact_core.vocabulary import build_vocabulary

    registry = get_registry()
    try:
        vocab, vocab_error = build_vocabulary("substitute", registry), None
    except UniactError as exc:
        vocab, vocab_error = None, str(exc)

    rows: list[dict[str, Any]] = []
    for info in sorted(registry.plugins.values(), key=lambda p: p.name):
        modalities = []
        for entry in registry.modalities.values():
            if entry.plugin.name != info.name:
                continue
            tok = entry.tokenizer
            ids = vocab.range_of(tok.name) if vocab else None
            modalities.append(
                {
                    "name": tok.name,
                    "codebook_size": tok.codebook_size,
                    "token_rate": tok.token_rate,
                    "global_ids": [ids.start, ids.stop - 1] if ids else None,
                    **tok.describe(),
                }
            )
        trackers = [
            {"name": t.name, "description": t.description} for t in registry.trackers.values() if t.plugin.name == info.name
        ]
        rows.append(
            {
                "name": info.name,
                "distribution": info.distribution,
                "version": info.version,
                "hooks": registry.hooks_of.get(info.name, []),
                "modalities": modalities,
                "trackers": trackers,
            }
        )
    failures = [{"name": f.name, "distribution": f.distribution, "error": f.error, "conflicts_with": f.conflicts_with}
                for f in registry.failures]  # fmt: skip
    if json_output:
        typer.echo(json.dumps({"plugins": rows, "failures": failures, "vocabulary_error": vocab_error}, indent=2))
        return

    table = Table(title="UniAct plugins")
    for column in ("plugin", "distribution", "version", "hooks", "registers", "codes", "global ids"):
        table.add_column(column)
    for row in rows:
        registered = [
            (f"modality {m['name']}", f"{m['codebook_size']:,}", _ids_text(m["global_ids"])) for m in row["modalities"]
        ]
        registered += [(f"tracker {t['name']}", "", "") for t in row["trackers"]]
        registered = registered or [("-", "", "")]
        for i, (what, codes, ids) in enumerate(registered):
            hooks = ", ".join(h.removeprefix("register_") for h in row["hooks"])
            head = (row["name"], row["distribution"] or "-", row["version"] or "-", hooks) if i == 0 else ("", "", "", "")
            table.add_row(*head, what, codes, ids)
    console.print(table)
    for failure in failures:
        what = "disabled (name clash)" if failure["conflicts_with"] else "failed to load"
        console.print(f"[red]{what}[/red] {failure['name']} ({failure['distribution']}): {failure['error']}")
    if vocab_error:
        console.print(f"[yellow]vocabulary:[/yellow] {vocab_error}")


def vocab_command(
    mode: str = typer.Option("substitute", "--mode", help="substitute (paper, Table A1) or append."),
    model: Path | None = typer.Option(None, "--model", help="Show this generator's pinned layout instead (its ids, on the installed plugins)."),
    json_output: bool = typer.Option(False, "--json", help="Print the layout JSON saved with checkpoints."),
) -> None:
    """Show how the unified vocabulary allocates ids to text, special tokens and every codebook.

    Without --model: a fresh allocation of the installed plugins (what a new model is trained on).
    With --model: the layout the model was trained with; installing or removing plugins never
    moves these ids, and modalities installed later are placed after them.
    """
    from uniact_core.vocabulary import build_vocabulary

    status: dict[str, str] = {}
    if model is not None:
        from uniact_core.generator.model import checkpoint_vocabulary, read_checkpoint_meta

        meta = read_checkpoint_meta(model)
        vocab = checkpoint_vocabulary(model, meta=meta)
        pinned = {r["name"] for r in meta["layout"]["ranges"]}
        status = {r.name: "pinned" if r.name in pinned else "new: after the model's ids, untrained" for r in vocab.ranges}
        status |= {name: f"unavailable: {reason}" for name, reason in vocab.unavailable.items()}
        title = f"Vocabulary of {model} ({vocab.mode}, pinned): {vocab.size:,} ids"
    else:
        vocab = build_vocabulary(mode)  # type: ignore[arg-type]
        title = f"Unified vocabulary ({mode}): {vocab.size:,} ids"
    if json_output:
        layout = vocab.layout()
        if status:
            layout["status"] = {name: status[name] for name in (r.name for r in vocab.ranges) if status[name] != "pinned"}
        typer.echo(json.dumps(layout, indent=2))
        return
    table = Table(title=title)
    columns = ("token / modality", "kind", "ids", "size", "plugin") + (("status",) if status else ())
    for column in columns:
        table.add_column(column)
    ranges = vocab.ranges
    i = 0
    while i < len(ranges):
        r = ranges[i]
        extra = (status[r.name],) if status else ()
        if r.kind == "text_special":  # Qwen's 22 own special tokens: one row, not 22
            j = i
            while j + 1 < len(ranges) and ranges[j + 1].kind == "text_special":
                j += 1
            size = ranges[j].stop - r.start
            table.add_row(f"{r.name} … {ranges[j].name}", "text special", _id_span(r.start, size), f"{size:,}", r.distribution or "", *extra)
            i = j + 1
            continue
        plugin = f"{r.distribution} {r.version}" if r.distribution else "core"
        table.add_row(r.name, r.kind, _id_span(r.start, r.size), f"{r.size:,}", plugin, *extra)
        i += 1
    console.print(table)
    if vocab.mode == "substitute":
        console.print(substitute_note(vocab))


def substitute_note(vocab) -> str:
    """Why substitute mode shows more ids than the text model has ranks: only the *ranks* are kept
    in size; the text model's own special tokens and the delimiters come after them."""
    text = vocab.range_of(vocab.text_modality)
    specials = [r for r in vocab.ranges if r.kind == "text_special"]
    ranks = specials[0].start if specials else None
    delimiters = sum(r.size for r in vocab.ranges if r.kind == "delimiter")
    if ranks is None:
        return f"substitute: <SOM>, <EOM> and the codebooks take text ids {text.stop:,} and up"
    return (f"substitute: <SOM>, <EOM> and the codebooks take the {ranks - text.stop:,} highest of the text model's "
            f"{ranks:,} ranks ({text.stop:,}–{ranks - 1:,}); its {len(specials)} special tokens keep their ids and "
            f"the {delimiters} delimiters follow them, so {vocab.size:,} ids in all")


def dataset_summary(data: Path) -> dict[str, Any]:
    from collections import Counter

    from uniact_core.dataset import Dataset
    from uniact_core.dataset.real.build import add_checks

    dataset = Dataset(data)
    summary: dict[str, Any] = {"info": dataset.info, "modalities": {}}
    for modality in sorted({c.modality for c in dataset}):
        clips = dataset.select(modality)
        splits = Counter(c.split for c in clips)
        entry = {
            "clips": len(clips),
            "hours": round(sum(c.duration for c in clips) / 3600, 3),
            "train": splits.get("train", 0),
            "test": splits.get("test", 0),
            "groups": len({c.group for c in clips}),
        }
        verbs = Counter(v for c in clips for v in c.verbs)
        if verbs:
            entry["verbs"] = len(verbs)
            entry["top_verbs"] = dict(verbs.most_common(10))
        genres = Counter(c.labels["genre"] for c in clips if "genre" in c.labels)
        if genres:
            entry["genres"] = dict(sorted(genres.items()))
        summary["modalities"][modality] = entry
    sources: dict[str, dict[str, Any]] = {}  # real corpora: clips say which capture they come from
    for clip in dataset:
        if "source" in clip.labels:
            row = sources.setdefault(clip.labels["source"], {"clips": 0, "hours": 0.0, "split": clip.split})
            if clip.split not in row["split"].split("+"):  # a source split by song (real music) has both
                row["split"] = "+".join(sorted([*row["split"].split("+"), clip.split], key=("train", "test", "eval").index))
            row["clips"] += 1
            row["hours"] = round(row["hours"] + clip.duration / 3600, 4)
            if checks := clip.labels.get("checks"):
                add_checks(row.setdefault("checks", {}), checks, clip.duration)
    if sources:
        summary["sources"] = sources
        summary["missing"] = dataset.info.get("missing", [])
    return summary


CHECK_COLUMNS = ("frames beyond limits", "spikes", "frames penetrating", "most pinned at a limit")


def _checks_cells(row: dict[str, Any]) -> list[str]:
    checks = row.get("checks")
    if not checks:
        return [""] * len(CHECK_COLUMNS)
    from uniact_core.dataset.real.build import SUMMED_CHECKS

    cells = [str(checks[k]) for k in SUMMED_CHECKS]
    if not (pinned := checks.get("seconds_at_limit")):  # a corpus assembled before the check existed
        return [*cells, "–"]
    joint, seconds = max(pinned.items(), key=lambda kv: kv[1])
    share = 100 * seconds / (3600 * row["hours"])
    return [*cells, f"{joint.removesuffix('_joint')} {share:.0f} %" if share >= 0.5 else "none"]


def data_show_command(
    data: Path = typer.Argument(..., help="Dataset directory."),
    json_output: bool = typer.Option(False, "--json"),
) -> None:
    """Hours per modality, verbs, genres and splits of a dataset."""
    summary = dataset_summary(data)
    if json_output:
        typer.echo(json.dumps(summary, indent=2))
        return
    table = Table(title=f"{data} ({summary['info'].get('name')}, scale {summary['info'].get('scale')}, seed {summary['info'].get('seed')})")
    for column in ("modality", "clips", "hours", "train/test", "groups", "details"):
        table.add_column(column)
    for modality, entry in summary["modalities"].items():
        details = []
        if "verbs" in entry:
            details.append(f"{entry['verbs']} verbs (top: {', '.join(list(entry['top_verbs'])[:5])})")
        if "genres" in entry:
            details.append("genres: " + ", ".join(f"{g} {n}" for g, n in entry["genres"].items()))
        table.add_row(modality, str(entry["clips"]), f"{entry['hours']:.2f}", f"{entry['train']}/{entry['test']}",
                      str(entry["groups"]), "; ".join(details))  # fmt: skip
    console.print(table)
    if "sources" in summary:
        by_source = Table(title="sources")
        for column in ("source", "split", "clips", "hours", *CHECK_COLUMNS):
            by_source.add_column(column)
        for name, row in summary["sources"].items():
            by_source.add_row(name, row["split"], str(row["clips"]), f"{row['hours']:.3f}", *_checks_cells(row))
        console.print(by_source)
        for line in summary["missing"]:
            console.print(f"not yet retargeted: {line}")


def render_command(
    clip: Path = typer.Argument(..., help="A MotionClip .npz."),
    out: Path = typer.Option(..., "--out", help=".mp4, .gif or .png (a strip of --strip frames)."),
    fps: float = typer.Option(15.0, "--fps"),
    size: str = typer.Option("640x480", "--size", help="Frame size WIDTHxHEIGHT."),
    camera: str = typer.Option("follow", "--camera", help="follow (turns with the robot), side or front."),
    trajectory: Path | None = typer.Option(None, "--trajectory", help="Target path (.json/.csv) drawn on the floor."),
    strip: int = typer.Option(5, "--strip", help=".png only: frames in the strip (1: the middle frame)."),
) -> None:
    """Render a motion of the real G1 (meshes, shadows, a camera following the pelvis) with MuJoCo."""
    from uniact_core.motion import MotionClip
    from uniact_core.render import parse_size, render_clip, trajectory_points

    target = trajectory_points(trajectory) if trajectory else None
    render_clip(MotionClip.load(clip), out, fps=fps, size=parse_size(size), camera=camera, target_path=target, strip=strip)
    console.print(f"rendered {out}")


def group(app: typer.Typer, name: str) -> typer.Typer:
    """The sub-application ``name`` of ``app`` (e.g. ``train``), for plugins adding commands to it."""
    for info in app.registered_groups:
        if info.name == name and info.typer_instance is not None:
            return info.typer_instance
    raise UniactError(f"no command group {name!r}")


def build_app(registry=None) -> typer.Typer:
    """The core commands, without plugin commands (plugins add theirs in ``main``). ``generate`` and
    ``client`` get one option per instruction modality of ``registry`` (default: the loaded plugins)."""
    from uniact_core.dataset.formats import export_command, import_command
    from uniact_core.dataset.real.command import data_real_command
    from uniact_core.evaluation.commands import eval_generation_command, eval_report_command, train_evaluator_command
    from uniact_core.evaluation.tracking.command import bench_trackers_command
    from uniact_core.generator.commands import generate_command, train_generator_command
    from uniact_core.instructions import with_instruction_options
    from uniact_core.plugins import get_registry
    from uniact_core.sim.commands import track_command
    from uniact_core.streaming.commands import bench_latency_command, client_command, serve_command
    from uniact_core.tokens_command import detokenize_command, tokenize_command

    app = typer.Typer(
        name="uniact",
        help="UniAct: multimodal instructions to streamed whole-body motion for the Unitree G1.",
        no_args_is_help=True,
        add_completion=False,
        pretty_exceptions_enable=False,
    )
    app.callback()(_root_callback)

    def sub(name: str, help: str) -> typer.Typer:
        group_app = typer.Typer(help=help, no_args_is_help=True)
        app.add_typer(group_app, name=name)
        return group_app

    app.command("plugins")(plugins_command)
    app.command("vocab")(vocab_command)
    registry = registry or get_registry()
    app.command("generate")(with_instruction_options(generate_command, registry))
    app.command("render")(render_command)
    app.command("serve")(serve_command)
    app.command("client")(with_instruction_options(client_command, registry))
    app.command("track")(track_command)
    app.command("tokenize")(tokenize_command)
    app.command("detokenize")(detokenize_command)
    data = sub("data", "Build, inspect, import and export datasets.")
    data.command("show")(data_show_command)
    data.command("real")(data_real_command)
    data.command("import")(import_command)
    data.command("export")(export_command)
    train = sub("train", "Train tokenizers, generators, evaluators and trackers.")
    train.command("generator")(train_generator_command)
    train.command("evaluator")(train_evaluator_command)
    bench = sub("bench", "Benchmarks: latency, trackers.")
    bench.command("latency")(bench_latency_command)
    bench.command("trackers")(bench_trackers_command)
    evaluate = sub("eval", "Reproduce the paper's tables on a UniAct dataset.")
    evaluate.command("generation")(eval_generation_command)
    evaluate.command("latency")(bench_latency_command)
    evaluate.command("tracking")(bench_trackers_command)  # the Table 2 analog
    evaluate.command("report")(eval_report_command)
    return app


def _usage_line(exc: Exception) -> str:
    """A click/typer usage error as one line, with where to find help."""
    message = exc.format_message() if hasattr(exc, "format_message") else str(exc)
    ctx = getattr(exc, "ctx", None)
    where = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
    return f"error: {' '.join(message.split())}{where}"


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``uniact`` script: every failure a user can act on is one line on stderr
    and exit code 2 (``--debug`` or ``UNIACT_DEBUG=1`` re-raises for the traceback); Ctrl-C is 130."""
    from uniact_core.paths import path_problem, shown
    from uniact_core.plugins import get_registry

    args = argv if argv is not None else sys.argv[1:]
    _debug["on"] = _debug["on"] or "--debug" in args  # usage errors happen before the callback runs
    # typer ≥ 0.24 vendors click (typer._click) and no longer installs click; older typer uses click.
    # Catch whichever exception classes exist.
    exceptions = []
    for name in ("typer._click.exceptions", "click.exceptions"):
        with contextlib.suppress(ImportError):
            exceptions.append(importlib.import_module(name))
    click_errors = (typer.TyperException, *(m.ClickException for m in exceptions))
    usage_errors = tuple(m.UsageError for m in exceptions)
    no_args_help = tuple(m.NoArgsIsHelpError for m in exceptions if hasattr(m, "NoArgsIsHelpError"))
    exits = (typer.Exit, *(m.Exit for m in exceptions if hasattr(m, "Exit")))
    aborts = (typer.Abort, KeyboardInterrupt, *(m.Abort for m in exceptions if hasattr(m, "Abort")))
    try:
        app = build_app()
        get_registry().register_commands(app)
        command = typer.main.get_command(app)
        code = command.main(args=args, prog_name="uniact", standalone_mode=False)
    except UniactError as exc:
        if _debug["on"]:
            raise
        typer.echo(f"error: {' '.join(str(exc).split())}", err=True)
        raise SystemExit(2) from None
    except (OSError, RuntimeError) as exc:
        # A path the system cannot take (a name over 255 bytes, a path over 4,096, a symlink loop),
        # whichever command or option it came through: the user's input, not a failure of ours.
        problem = path_problem(exc)
        if problem is None or _debug["on"]:
            raise
        name = getattr(exc, "filename", None)
        typer.echo(f"error: {shown(name)}: {problem}" if name else f"error: a path: {problem}", err=True)
        raise SystemExit(2) from None
    except exits as exc:
        raise SystemExit(exc.exit_code) from None
    except aborts:
        typer.echo("interrupted", err=True)
        raise SystemExit(130) from None
    except click_errors as exc:
        if isinstance(exc, no_args_help):  # `uniact` alone, or a group without its command: the help
            exc.show()
            raise SystemExit(0) from None
        if _debug["on"]:
            raise
        typer.echo(_usage_line(exc) if isinstance(exc, usage_errors) else f"error: {exc.format_message()}", err=True)
        raise SystemExit(2) from None
    # In non-standalone mode typer turns Ctrl-C into a returned 130 and `raise typer.Exit(n)` into n.
    if code == 130:
        typer.echo("interrupted", err=True)
    raise SystemExit(code if isinstance(code, int) else 0)
