"""``uniact track``: one reference through one tracker, stepped and judged by the core's sim."""

from __future__ import annotations

from pathlib import Path

import typer


def track_command(
    reference: Path = typer.Argument(None, help="Reference MotionClip .npz (29 joint positions)."),
    tracker: str | None = typer.Option(None, "--tracker", help="Tracker name (see `uniact plugins`) [default: the one registered as the default]."),
    policy: Path | None = typer.Option(None, "--policy", help="ONNX policy file for policy trackers."),
    seed: int = typer.Option(0, "--seed"),
    out: Path = typer.Option(Path("result.npz"), "--out", help="Where to write the result .npz."),
    render: Path | None = typer.Option(None, "--render", help="Reference beside the tracked robot (.mp4, .gif or .png)."),
    size: str = typer.Option("640x480", "--size", help="--render: size of each panel, WIDTHxHEIGHT."),
    camera: str = typer.Option("follow", "--camera", help="--render: follow, side or front."),
    trajectory: Path | None = typer.Option(None, "--trajectory", help="--render: target path drawn on the floor."),
    isolate: bool = typer.Option(False, "--isolate", help="Run the controller in a process of its own that sees copies only."),
    physics_hz: float = typer.Option(200.0, "--physics-hz", min=50.0, max=2000.0,
                                     help="Physics rate of the judge (200: the paper's)."),
    check_conventions: bool = typer.Option(False, "--check-conventions",
        help="Instead of REFERENCE: stand 5 s on the default pose, then a mirrored arm wave; report joints that move the wrong way or saturate."),
) -> None:
    """Track a reference in MuJoCo (the core's G1 judge) and write what the robot did."""
    from uniact_core.atomic import check_output
    from uniact_core.motion import MotionClip
    from uniact_core.plugins import get_registry
    from uniact_core.sim.g1 import SimConfig
    from uniact_core.sim.metrics import save_result, track_clip

    options = {"policy": str(policy)} if policy is not None else {}
    config = SimConfig(physics_hz=physics_hz)
    tracker = tracker or get_registry().default_tracker()
    if check_conventions:
        from uniact_core.sim.conventions import check, report

        judge = get_registry().tracker(tracker, config, isolate=isolate, **options)
        typer.echo(report(check(judge, seed=seed)))
        return
    if reference is None:
        from uniact_core.errors import UniactInputError

        raise UniactInputError("uniact track needs a REFERENCE clip (or --check-conventions)")
    # Outputs first: a read-only or directory --out found after a whole simulation wastes it.
    check_output(out)
    if render is not None:
        check_output(render, (".mp4", ".gif", ".png"))
    clip = MotionClip.load(reference)
    judge = get_registry().tracker(tracker, config, isolate=isolate, **options)
    result, ref = track_clip(judge, clip, seed=seed)
    summary = save_result(out, result, ref)
    fall = f" at {summary['fall_time_s']:.2f} s ({result.info['fall_reason']})" if summary["fell"] else ""
    typer.echo(
        f"{tracker}: {summary['frames']} frames ({summary['frames'] / ref.fps:.1f} s), "
        f"fell={summary['fell']}{fall}, "
        f"joint error {summary['mean_joint_error']:.3f} rad, MPJPE {summary['mpjpe_cm']:.1f} cm -> {out}"
    )
    if render is not None:
        from uniact_core.render import parse_size, render_side_by_side, trajectory_points

        target = trajectory_points(trajectory) if trajectory else None
        render_side_by_side(ref, result.as_clip(ref.fps), render, size=parse_size(size), camera=camera,
                            target_path=target, labels=("reference", f"tracked: {tracker}" + (f", fell{fall}" if summary["fell"] else "")))  # fmt: skip
        typer.echo(f"rendered {render}")
