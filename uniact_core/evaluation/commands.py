"""CLI glue: ``uniact train evaluator``."""

from __future__ import annotations

from pathlib import Path

import typer

from uniact_core.options import name_values
from uniact_core.paths import models_dir


def default_evaluator_dir() -> Path:
    return models_dir() / "evaluator"


def train_evaluator_command(
    data: Path = typer.Option(..., "--data", help="Dataset directory (uniact data synth)."),
    out: Path | None = typer.Option(None, "--out", help="Checkpoint directory (default: models/evaluator)."),
    steps: int = typer.Option(1200, "--steps"),
    seed: int = typer.Option(0, "--seed"),
    batch_size: int = typer.Option(64, "--batch-size"),
    lr: float = typer.Option(3e-4, "--lr"),
    max_frames: int = typer.Option(100, "--max-frames", help="Longest window the motion encoder sees (frames at 10 fps)."),
    threads: int = typer.Option(1, "--threads", help="torch threads while training."),
    eval_every: int = typer.Option(200, "--eval-every", help="Log test retrieval every N steps."),
    modalities: str = typer.Option("", "--modalities", help="Clip kinds whose texts train it, comma-separated (default: every modality's evaluation category, text first)."),
) -> None:
    """Train the TMR-style text/motion evaluator (features for FID, R-precision, MM-Dist); resumable."""
    from uniact_core.evaluation.evaluator import EvaluatorConfig, train_evaluator

    kinds = tuple(m.strip() for m in modalities.split(",") if m.strip())
    config = EvaluatorConfig(steps=steps, seed=seed, batch_size=batch_size, lr=lr, max_frames=max_frames, threads=threads,
                             **({"modalities": kinds} if kinds else {}))  # fmt: skip
    out = out or default_evaluator_dir()
    _, info = train_evaluator(data, out, config, log=typer.echo, eval_every=eval_every)
    test = info.get("test", {})
    shown = ", ".join(f"{k} {v:.4g}" for k, v in test.items() if k != "n")
    typer.echo(f"evaluator → {out} ({info['train_seconds']:.0f}s)" + (f": test {shown}" if shown else ""))


def eval_generation_command(
    data: Path = typer.Option(..., "--data", help="Dataset directory (its test split is evaluated)."),
    model: list[str] = typer.Option(
        [], "--model", help="NAME=DIR of a generator (repeatable; default: ours=models/generator)."
    ),
    evaluator: Path | None = typer.Option(None, "--evaluator", help="Evaluator directory (default: models/evaluator)."),
    tracker: list[str] = typer.Option([], "--tracker", help="Also run every motion through this tracker (success rate); MODALITY=NAME tracks one modality with another (repeatable), e.g. --tracker beyondmimic --tracker trajectory=twist2."),
    clips: int = typer.Option(64, "--clips", help="Test clips per modality."),
    seconds: float = typer.Option(10.0, "--seconds", help="Music / trajectory condition length."),
    replications: int = typer.Option(20, "--replications"),
    seed: int = typer.Option(0, "--seed"),
    modalities: str = typer.Option("", "--modalities", help="Comma-separated condition modalities (default: every condition the model takes)."),
    json_out: Path | None = typer.Option(None, "--json-out"),
    md_out: Path | None = typer.Option(None, "--md-out"),
    resume: bool = typer.Option(True, "--resume/--no-resume", help="Reuse the finished pieces of an interrupted identical command."),
    mm_instructions: int = typer.Option(10, "--mm-instructions", help="Text instructions generated repeatedly for Multimodality."),
    mm_repeats: int = typer.Option(5, "--mm-repeats", help="Generations per such instruction (< 2: no Multimodality)."),
    held_out: list[str] = typer.Option([], "--held-out", help="Also evaluate a held-out instruction set a plugin ships, e.g. paraphrases (repeatable; with --modalities none, only it)."),
    held_out_template: bool = typer.Option(True, "--held-out-template/--no-held-out-template", help="Also generate each held-out class from a dataset (template) text: the phrasing's cost (doubles the generations)."),
    guidance: float | None = typer.Option(None, "--guidance", help="Classifier-free guidance weight W for every generator (unset: each model's recorded default, none if it records none; 1: none)."),
    search: int = typer.Option(1, "--search", help="Verifier-guided decoding for every generator: N candidates per chunk (1: plain sampling; docs/MODELS.md)."),
    search_horizon: float = typer.Option(0.0, "--search-horizon", help="Seconds of motion each search decision samples, scores and keeps (0: one chunk)."),
) -> None:
    """The Table 1 analog: ground truth, a retrieval baseline and each generator, per modality."""
    from uniact_core.evaluation.generation import evaluate_generation, markdown, write_outputs
    from uniact_core.generator.commands import default_generator_dir
    from uniact_core.generator.sampling import check_guidance

    guidance = check_guidance(guidance, "--guidance")
    from uniact_core import limits
    from uniact_core.generator.search import MAX_HORIZON_S, check_search

    search = check_search(search, "--search")
    search_horizon = limits.number(search_horizon, "--search-horizon", 0.0, MAX_HORIZON_S)
    trackers = name_values([t for t in tracker if "=" in t], "--tracker")
    plain = [t for t in tracker if "=" not in t]
    if len(plain) > 1:
        from uniact_core.errors import UniactInputError

        raise UniactInputError(f"--tracker names {len(plain)} default trackers ({', '.join(plain)}); give one, and MODALITY=NAME for the rest")
    chosen = ({"": plain[0]} if plain else {}) | trackers if trackers else (plain[0] if plain else None)
    models = {name: Path(path) for name, path in name_values(model or [f"ours={default_generator_dir()}"], "--model").items()}
    result = evaluate_generation(data, models, evaluator, clips, seconds, replications, seed, chosen,
                                 tuple(m for m in modalities.split(",") if m), progress=typer.echo, resume=resume,
                                 mm_instructions=mm_instructions, mm_repeats=mm_repeats, held_out=tuple(held_out),
                                 held_out_template=held_out_template, guidance=guidance, search=search,
                                 search_horizon=search_horizon)  # fmt: skip
    write_outputs(result, json_out, md_out)
    typer.echo(markdown(result))


def eval_report_command(
    results: Path = typer.Option(Path("runs/results"), "--results", help="Folder with generation.md, tracking.md, latency.json."),
    out: Path = typer.Option(Path("docs/RESULTS.md"), "--out"),
    keep: bool = typer.Option(False, "--keep", help="Keep the sections of the existing --out whose results are missing (re-run one table)."),
) -> None:
    """Assemble docs/RESULTS.md from the three tables, with the machine and commit that made them."""
    from uniact_core.evaluation.report import write_report

    write_report(results, out, keep)
    typer.echo(f"wrote {out}")
