"""CLI glue: ``uniact train evaluator``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from uniact_core.paths import models_dir


def default_evaluator_dir() -> Path:
    return models_dir() / "evaluator"


def train_evaluator_command(
    data: Path = typer.Option(..., "--data", help="Dataset directory (uniact data synth)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Checkpoint directory [default: models/evaluator]."),
    steps: int = typer.Option(1200, "--steps"),
    seed: int = typer.Option(0, "--seed"),
    batch_size: int = typer.Option(64, "--batch-size"),
    lr: float = typer.Option(3e-4, "--lr"),
    max_frames: int = typer.Option(100, "--max-frames", help="Longest window the motion encoder sees (frames at 10 fps)."),
    threads: int = typer.Option(1, "--threads", help="torch threads while training."),
    eval_every: int = typer.Option(200, "--eval-every", help="Log test retrieval every N steps."),
    modalities: str = typer.Option("text,music,trajectory", "--modalities", help="Clip kinds whose texts train it."),
) -> None:
    """Train the TMR-style text/motion evaluator (features for FID, R-precision, MM-Dist); resumable."""
    from uniact_core.evaluation.evaluator import EvaluatorConfig, train_evaluator

    config = EvaluatorConfig(steps=steps, seed=seed, batch_size=batch_size, lr=lr, max_frames=max_frames, threads=threads,
                             modalities=tuple(m.strip() for m in modalities.split(",") if m.strip()))  # fmt: skip
    out = out or default_evaluator_dir()
    _, info = train_evaluator(data, out, config, log=typer.echo, eval_every=eval_every)
    test = info.get("test", {})
    shown = ", ".join(f"{k} {v:.4g}" for k, v in test.items() if k != "n")
    typer.echo(f"evaluator → {out} ({info['train_seconds']:.0f}s)" + (f": test {shown}" if shown else ""))
