"""CLI commands ``uniact train tracker``, ``tracker-ppo`` and ``tracker-mjlab`` (``uniact track`` and
``uniact bench trackers`` are the core's: the judge is not a contestant)."""

from __future__ import annotations

from pathlib import Path

import typer


def train_tracker_command(
    out: Path = typer.Option(..., "--out", help="Output folder (checkpoint, data, policy.onnx)."),
    iterations: int = typer.Option(6, "--iterations"),
    seed: int = typer.Option(0, "--seed"),
    data: Path | None = typer.Option(None, "--data", help="UniAct dataset (train split used), e.g. UA-Net-mini."),
    real: Path | None = typer.Option(None, "--real", help="Real corpus (`uniact data real`): its train sources, whole clips."),
    composed: int = typer.Option(0, "--composed", help="Composed upper/lower-body references added to the library."),
    skip_source: list[str] = typer.Option([], "--skip-source", help="Leave out real sources whose name starts with this prefix (repeatable), e.g. climb-."),
    dataset_fraction: float = typer.Option(0.5, "--library-fraction", help="Share of episodes from --data/--real."),
    references: int = typer.Option(40, "--references", help="Episodes per iteration."),
    seconds: float = typer.Option(8.0, "--seconds", help="Episode length (s)."),
    workers: int = typer.Option(2, "--workers", help="Rollout processes (0: this one)."),
    hidden: str = typer.Option("512,256,128", "--hidden", help="Actor widths; 'paper' = 2048,1024,512,256,128."),
    no_randomization: bool = typer.Option(False, "--no-randomization"),
    evaluate_n: int = typer.Option(20, "--evaluate", help="Fresh references to evaluate the student on (0: skip)."),
    teacher: str = typer.Option("holosoma-wbt", "--teacher", help="Teacher: holosoma-wbt (privileged) or any registered tracker, e.g. twist2."),
) -> None:
    """Distill a teacher (holosoma-wbt, twist2, ...) into UniAct's 151-D tracker (DAgger); resumable."""
    import json

    from uniact_beyondmimic.distill import DistillConfig, evaluate, train
    from uniact_beyondmimic.trackers import BeyondMimicTracker
    from uniact_core.errors import UniactInputError

    widths = _widths(hidden)
    for path in (data, real):
        if path is not None and not (path / "index.json").is_file():
            raise UniactInputError(f"{path}: not a UniAct dataset directory (no index.json)")
    if not 0 <= dataset_fraction <= 1 or workers < 0 or references < 1 or seconds <= 0:
        raise UniactInputError("need 0 ≤ --library-fraction ≤ 1, --workers ≥ 0, --references ≥ 1, --seconds > 0")
    config = DistillConfig(
        iterations=iterations, seed=seed, data=str(data) if data else None, real=str(real) if real else None,
        composed=composed, skip_sources=tuple(skip_source), dataset_fraction=dataset_fraction,
        references_per_iter=references, seconds=seconds, hidden=widths, randomize=not no_randomization, workers=workers,
        teacher=teacher,
    )
    train(out, config, log=typer.echo)
    if evaluate_n:
        result = evaluate(BeyondMimicTracker(out / "policy.onnx"), n=evaluate_n)
        (out / "evaluation.json").write_text(json.dumps(result, indent=2))
        typer.echo(f"student on {result['references']} fresh references: {result['falls']} falls, "
                   f"mean joint error {result['mean_joint_error']:.3f} rad")


def _widths(text: str) -> tuple[int, ...]:
    from uniact_beyondmimic.distill import PAPER_HIDDEN
    from uniact_core.errors import UniactInputError

    if text == "paper":
        return PAPER_HIDDEN
    try:
        widths = tuple(int(h) for h in text.split(","))
    except ValueError:
        raise UniactInputError(f"--hidden {text!r}: give comma-separated widths, e.g. 512,256,128") from None
    if not widths or min(widths) < 1:
        raise UniactInputError(f"--hidden {text!r}: widths must be positive")
    return widths


def train_tracker_ppo_command(
    out: Path = typer.Option(..., "--out", help="Output folder (checkpoint.pt, policy.onnx, summary.json)."),
    init: Path | None = typer.Option(None, "--init", help="Student ONNX to start the actor from (e.g. a DAgger policy.onnx)."),
    real: Path | None = typer.Option(None, "--real", help="Real corpus: its train sources, whole clips."),
    data: Path | None = typer.Option(None, "--data", help="UniAct dataset (train split), e.g. UA-Net-mini."),
    composed: int = typer.Option(0, "--composed", help="Composed upper/lower-body references."),
    skip_source: list[str] = typer.Option([], "--skip-source", help="Leave out real sources whose name starts with this prefix (repeatable), e.g. climb-."),
    procedural: int = typer.Option(0, "--procedural", help="Procedural references (10 s each)."),
    max_clips: int | None = typer.Option(None, "--max-clips", help="Cap on --data clips (seeded pick)."),
    iterations: int = typer.Option(1000, "--iterations"),
    envs: int = typer.Option(32, "--envs", help="Parallel environments."),
    workers: int = typer.Option(2, "--workers", help="Simulation processes (0: this one)."),
    device: str = typer.Option("cpu", "--device", help="Torch device of the policy update (cpu, cuda)."),
    steps: int = typer.Option(24, "--steps", help="Steps per environment per iteration."),
    save_every: int = typer.Option(10, "--save-every"),
    init_std: float = typer.Option(0.3, "--init-std", help="Initial action noise std."),
    learning_rate: float = typer.Option(1e-3, "--lr"),
    body_frame: str = typer.Option("world", "--body-frame", help="world or anchor (BeyondMimic's relative body terms)."),
    hidden: str = typer.Option("512,256,128", "--hidden", help="Actor widths (must match --init)."),
    no_randomization: bool = typer.Option(False, "--no-randomization"),
    seed: int = typer.Option(0, "--seed"),
) -> None:
    """Fine-tune the tracker with PPO (rsl-rl-lib): BeyondMimic rewards, asymmetric critic; resumable."""
    from uniact_beyondmimic.motions import LibraryConfig
    from uniact_beyondmimic.ppo import PPOConfig, train_ppo
    from uniact_beyondmimic.ppo_env import EnvConfig
    from uniact_core.errors import UniactInputError

    for path in (data, real):
        if path is not None and not (path / "index.json").is_file():
            raise UniactInputError(f"{path}: not a UniAct dataset directory (no index.json)")
    if init is not None and not init.is_file():
        raise UniactInputError(f"--init {init}: no such file")
    if body_frame not in ("world", "anchor"):
        raise UniactInputError(f"--body-frame {body_frame!r}: world or anchor")
    if envs < 1 or workers < 0 or steps < 1 or iterations < 1 or save_every < 1:
        raise UniactInputError("need --envs ≥ 1, --workers ≥ 0, --steps ≥ 1, --iterations ≥ 1, --save-every ≥ 1")
    if device.startswith("cuda"):
        import torch

        if not torch.cuda.is_available():
            raise UniactInputError(f"--device {device}: no CUDA device here")
    library = LibraryConfig(real=str(real) if real else None, data=str(data) if data else None, composed=composed,
                            procedural=procedural, max_dataset_clips=max_clips,
                            skip_sources=tuple(skip_source), seed=seed)  # fmt: skip
    config = PPOConfig(iterations=iterations, num_envs=envs, workers=min(workers, envs), device=device, steps_per_env=steps,
                       save_every=save_every, seed=seed, init=str(init) if init else None, actor_hidden=_widths(hidden),
                       init_std=init_std, learning_rate=learning_rate, library=library,
                       env=EnvConfig(randomize=not no_randomization, body_frame=body_frame))  # fmt: skip
    summary = train_ppo(out, config, log=typer.echo)
    last = summary["history"][-1] if summary["history"] else {}
    typer.echo(f"wrote {out / 'policy.onnx'} (iteration {last.get('iteration')}, "
               f"{last.get('env_steps_per_s')} env steps/s)")


def train_tracker_mjlab_command(
    datasets: list[Path] = typer.Argument(..., help="UniAct dataset directories (e.g. the real corpus and UA-Net-mini)."),
    out: Path = typer.Option(..., "--out", help="Corpus folder to write (replaced): corpus.npz, motions/, uniact_mjlab.py, train.sh."),
    split: str = typer.Option("train", "--split", help="train, test, eval or all."),
    rootless: str = typer.Option("ground", "--rootless", help="Clips without a root: ground (upright, in place) or odometry (the root their stance feet imply)."),
    skip_source: list[str] = typer.Option([], "--skip-source", help="Leave out clips whose source starts with this prefix (repeatable), e.g. climb-."),
    modality: list[str] = typer.Option([], "--modality", help="Only these modalities (repeatable; default all)."),
    envs: int = typer.Option(4096, "--envs", help="Parallel environments of the training command (printed and in train.sh)."),
    iterations: int = typer.Option(30000, "--iterations", help="PPO iterations of the training command (printed and in train.sh)."),
    dry_run: bool = typer.Option(False, "--dry-run", help="Also build mjlab's env config for the corpus (in mjlab's environment), without training."),
    build: bool = typer.Option(False, "--build", help="With --dry-run: also build and step the environment (CPU unless CUDA is there)."),
    dry_iterations: int = typer.Option(0, "--dry-iterations", help="With --dry-run: train this many PPO iterations."),
    mjlab_python: Path | None = typer.Option(None, "--mjlab-python", help="Python of mjlab's environment (default $UNIACT_CACHE/mjlab-venv/bin/python)."),
) -> None:
    """Export datasets as an mjlab motion corpus and print the command that trains mjlab's G1 tracking task on it with UniAct's observation."""
    import shlex
    import subprocess
    import sys

    from uniact_beyondmimic import mjlab_export as mx
    from uniact_core.errors import UniactError, UniactInputError
    from uniact_core.paths import cache_root

    if rootless not in mx.ROOTLESS:
        raise UniactInputError(f"--rootless {rootless!r}: one of {', '.join(mx.ROOTLESS)}")
    if envs < 1 or iterations < 1 or dry_iterations < 0:
        raise UniactInputError("need --envs ≥ 1, --iterations ≥ 1, --dry-iterations ≥ 0")
    if (build or dry_iterations) and not dry_run:
        raise UniactInputError("--build and --dry-iterations go with --dry-run")
    for path in datasets:
        if not (path / "index.json").is_file():
            raise UniactInputError(f"{path}: not a UniAct dataset directory (no index.json)")
    python = mjlab_python or cache_root() / "mjlab-venv" / "bin" / "python"
    if dry_run and not python.is_file():
        raise UniactInputError(
            f"no mjlab environment at {python}: python3 -m venv {python.parent.parent} && "
            f"{python.parent / 'pip'} install torch==2.13.0 torchvision==0.28.0 mjlab=={mx.MJLAB_VERSION} (CPU wheels), "
            "or pass --mjlab-python"
        )
    summary = mx.export_corpus(datasets, out, split=split, rootless=rootless, skip_sources=tuple(skip_source),
                               modalities=tuple(modality), envs=envs, iterations=iterations)  # fmt: skip
    kinds = sorted({c["modality"] for c in summary.clips})
    typer.echo(f"exported {len(summary.clips)} clip(s) ({', '.join(kinds)}), {summary.frames} frames = "
               f"{summary.seconds:.1f} s at 50 fps -> {out}/corpus.npz")  # fmt: skip
    typer.echo("train on a CUDA machine, in mjlab's environment (or run train.sh there):")
    typer.echo("  " + shlex.join(mx.train_command(out, envs=envs, iterations=iterations)))
    typer.echo(f"it writes logs/rsl_rl/{mx.EXPERIMENT}/RUN/RUN.onnx where it runs; then: "
               "uniact track REF.npz --tracker beyondmimic --policy RUN.onnx")
    if dry_run:
        command = mx.dry_run_command(out, python=str(python), build=build, iterations=dry_iterations)
        typer.echo("dry run: " + shlex.join(command))
        sys.stdout.flush()  # before the child's output
        result = subprocess.run(command, check=False)
        if result.returncode:
            raise UniactError(f"mjlab dry run failed (exit {result.returncode})")


def register(app: typer.Typer) -> None:
    from uniact_core.cli import group

    train = group(app, "train")
    train.command("tracker")(train_tracker_command)
    train.command("tracker-ppo")(train_tracker_ppo_command)
    train.command("tracker-mjlab")(train_tracker_mjlab_command)
