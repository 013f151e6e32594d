"""CLI commands: ``uniact track``, ``uniact train tracker`` and ``uniact bench trackers``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
import typer


def track_command(
    reference: Path = typer.Argument(..., help="Reference MotionClip .npz (29 joint positions)."),
    tracker: str = typer.Option("holosoma-wbt", "--tracker", help="Tracker name (see `uniact plugins`)."),
    policy: Optional[Path] = typer.Option(None, "--policy", help="ONNX policy file for policy trackers."),
    seed: int = typer.Option(0, "--seed"),
    out: Path = typer.Option(Path("result.npz"), "--out", help="Where to write the result .npz."),
) -> None:
    """Track a reference in MuJoCo and write what the robot did."""
    from uniact_core.motion import MotionClip
    from uniact_core.plugins import get_registry

    from uniact_beyondmimic.evaluation import save_result, track_clip

    clip = MotionClip.load(reference)
    options = {"policy": str(policy)} if policy is not None else {}
    t = get_registry().tracker(tracker, **options)
    summary = save_result(out, *track_clip(t, clip, seed=seed))
    fall = f" at {summary['fall_time_s']:.2f} s" if summary["fell"] else ""
    typer.echo(
        f"{tracker}: {summary['frames']} frames ({summary['frames'] / 50:.1f} s), "
        f"fell={summary['fell']}{fall}, "
        f"joint error {summary['mean_joint_error']:.3f} rad, MPJPE {summary['mpjpe_cm']:.1f} cm -> {out}"
    )


def train_tracker_command(
    out: Path = typer.Option(..., "--out", help="Output folder (checkpoint, data, policy.onnx)."),
    iterations: int = typer.Option(6, "--iterations"),
    seed: int = typer.Option(0, "--seed"),
    data: Optional[Path] = typer.Option(None, "--data", help="Folder of MotionClip .npz files (e.g. UA-Net-mini)."),
    references: int = typer.Option(40, "--references", help="Random references per iteration."),
    hidden: str = typer.Option("512,256,128", "--hidden", help="Actor widths; 'paper' = 2048,1024,512,256,128."),
    no_randomization: bool = typer.Option(False, "--no-randomization"),
    evaluate_n: int = typer.Option(20, "--evaluate", help="Fresh references to evaluate the student on (0: skip)."),
) -> None:
    """Distill the holosoma-wbt teacher into UniAct's 151-D tracker (DAgger); resumable."""
    import json

    from uniact_beyondmimic.distill import PAPER_HIDDEN, DistillConfig, evaluate, train
    from uniact_beyondmimic.trackers import BeyondMimicTracker

    widths = PAPER_HIDDEN if hidden == "paper" else tuple(int(h) for h in hidden.split(","))
    config = DistillConfig(
        iterations=iterations, seed=seed, data=str(data) if data else None, references_per_iter=references,
        hidden=widths, randomize=not no_randomization,
    )
    train(out, config, log=typer.echo)
    if evaluate_n:
        result = evaluate(BeyondMimicTracker(out / "policy.onnx"), n=evaluate_n)
        (out / "evaluation.json").write_text(json.dumps(result, indent=2))
        typer.echo(f"student on {result['references']} fresh references: {result['falls']} falls, "
                   f"mean joint error {result['mean_joint_error']:.3f} rad")


def register(app: typer.Typer) -> None:
    from uniact_core.cli import group

    app.command("track")(track_command)
    group(app, "train").command("tracker")(train_tracker_command)
    from uniact_beyondmimic.benchmark import bench_trackers_command

    group(app, "bench").command("trackers")(bench_trackers_command)
    group(app, "eval").command("tracking")(bench_trackers_command)  # the Table 2 analog
