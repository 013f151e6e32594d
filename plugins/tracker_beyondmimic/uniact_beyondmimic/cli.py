"""CLI command ``uniact train tracker`` (``uniact track`` and ``uniact bench trackers`` are the core's:
the judge is not a contestant)."""

from __future__ import annotations

from pathlib import Path

import typer


def train_tracker_command(
    out: Path = typer.Option(..., "--out", help="Output folder (checkpoint, data, policy.onnx)."),
    iterations: int = typer.Option(6, "--iterations"),
    seed: int = typer.Option(0, "--seed"),
    data: Path | None = typer.Option(None, "--data", help="Folder of MotionClip .npz files (e.g. UA-Net-mini)."),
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

    group(app, "train").command("tracker")(train_tracker_command)
