"""``uniact bench trackers`` (also ``uniact eval tracking``): the options, the run, and the JSON,
markdown and figure it writes."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from uniact_core.evaluation.tracking.references import SETTINGS
from uniact_core.evaluation.tracking.report import markdown
from uniact_core.evaluation.tracking.table import tracking_table
from uniact_core.options import name_values


def _floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x.strip()]


def bench_trackers_command(
    data: Path = typer.Option(..., "--data", help="UniAct dataset folder (e.g. data/ua-net-mini-demo)."),
    split: str = typer.Option("test", "--split", help="Split of the low-quality (noise sweep) references."),
    trackers: str = typer.Option("", "--trackers", help="Comma-separated tracker names (default: every tracker registered for the benchmark, role 'bench')."),
    noise_scale: str = typer.Option("0,1,2,4,8", "--noise-scale", help="Noise-model scales; 0 = clean."),
    fsq: bool = typer.Option(False, "--fsq", help="Also route every reference through the motion tokenizer."),
    tokenizer: Path | None = typer.Option(
        None, "--tokenizer", help="Motion tokenizer checkpoint (default: models/tokenizers/motion)."
    ),
    variant: list[str] = typer.Option(
        [], "--variant", help="NAME=DIR: one more FSQ route through this tokenizer (repeatable; the ablations)."
    ),
    clips: int = typer.Option(20, "--clips", help="Clips per category (and per setting)."),
    seconds: float = typer.Option(10.0, "--seconds", help="Clip length (s); unseen motion is cut to pieces this long."),
    unseen: Path | None = typer.Option(None, "--unseen",
        help="Unseen set: a dataset's held-out clips (e.g. data/real-g1) or a folder of MotionClip .npz files."),
    no_dance: bool = typer.Option(False, "--no-dance", help="Leave holosoma's dance out of the unseen set."),
    unseen_clips: int | None = typer.Option(
        None, "--unseen-clips", help="At most this many pieces per unseen source (default all)."
    ),
    settings: str = typer.Option(",".join(SETTINGS), "--settings", help="Any of low_quality,unseen,reconstruction."),
    workers: int = typer.Option(2, "--workers", help="Tracking processes."),
    seed: int = typer.Option(0, "--seed"),
    json_out: Path | None = typer.Option(None, "--json-out", help="Write the full result (every run) as JSON."),
    md_out: Path | None = typer.Option(None, "--md-out", help="Write the markdown tables."),
    resume: bool = typer.Option(True, "--resume/--no-resume", help="Reuse the finished runs of an interrupted identical command."),
    feed_root: bool = typer.Option(False, "--feed-root", help="Feed references that have a root with it (default: joints only, as generated motion streams)."),
    whole_dance: bool = typer.Option(False, "--whole-dance", help="Add the whole 131.5 s holosoma dance, uncut and without its root, to the unseen set."),
    physics_hz: float = typer.Option(200.0, "--physics-hz", min=50.0, max=2000.0, help="The judge's physics rate (200: the paper's)."),
    isolate: bool = typer.Option(False, "--isolate", help="Run every controller in a process of its own that sees copies only."),
    plot: Path | None = typer.Option(None, "--plot", help="Write a figure (.png): seconds tracked and performed % per tracker and unseen source."),
    policy: list[str] = typer.Option([], "--policy", help="TRACKER=FILE.onnx: that tracker's policy (repeatable); name a row NAME@LABEL in --trackers to compare policies of one tracker."),
) -> None:
    """Trackers on clean / noisy / FSQ-routed references; the paper's Table 2 analog."""
    from uniact_core.atomic import write_text_atomic
    from uniact_core.plugins import get_registry

    names = [t.strip() for t in trackers.split(",") if t.strip()] or get_registry().trackers_with("bench")
    policies = name_values(policy, "--policy")
    stray = sorted(set(policies) - set(names))
    if stray:
        from uniact_core.errors import UniactInputError

        raise UniactInputError(f"--policy names {', '.join(stray)}, not among the trackers ({', '.join(names)})")
    result = tracking_table(
        data, names, noise_scales=_floats(noise_scale), fsq=fsq,
        tokenizer=tokenizer, variants=name_values(variant, "--variant"), split=split, clips=clips, seconds=seconds, unseen_dir=unseen, unseen_dance=not no_dance,
        unseen_clips=unseen_clips, settings=[s.strip() for s in settings.split(",") if s.strip()], workers=workers,
        seed=seed, progress=True, resume=resume, feed_root=feed_root, whole_dance=whole_dance, physics_hz=physics_hz,
        isolate=isolate, tracker_options={name: {"policy": path} for name, path in policies.items()},
    )  # fmt: skip
    text = markdown(result)
    if plot is not None:
        from uniact_core.evaluation.tracking.plot import plot_by_source

        plot_by_source(result, plot)
    if json_out is not None:
        json_out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(json_out, json.dumps(result, indent=1))
    if md_out is not None:
        md_out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(md_out, text + "\n")
    typer.echo(text)
