"""``uniact track``: one reference through one tracker, stepped and judged by the core's sim."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def track_command(
    reference: Path = typer.Argument(..., help="Reference MotionClip .npz (29 joint positions)."),
    tracker: str = typer.Option("holosoma-wbt", "--tracker", help="Tracker name (see `uniact plugins`)."),
    policy: Optional[Path] = typer.Option(None, "--policy", help="ONNX policy file for policy trackers."),
    seed: int = typer.Option(0, "--seed"),
    out: Path = typer.Option(Path("result.npz"), "--out", help="Where to write the result .npz."),
) -> None:
    """Track a reference in MuJoCo (the core's G1 judge) and write what the robot did."""
    from uniact_core.motion import MotionClip
    from uniact_core.plugins import get_registry
    from uniact_core.sim.metrics import save_result, track_clip

    clip = MotionClip.load(reference)
    options = {"policy": str(policy)} if policy is not None else {}
    judge = get_registry().tracker(tracker, **options)
    result, ref = track_clip(judge, clip, seed=seed)
    summary = save_result(out, result, ref)
    fall = f" at {summary['fall_time_s']:.2f} s ({result.info['fall_reason']})" if summary["fell"] else ""
    typer.echo(
        f"{tracker}: {summary['frames']} frames ({summary['frames'] / ref.fps:.1f} s), "
        f"fell={summary['fell']}{fall}, "
        f"joint error {summary['mean_joint_error']:.3f} rad, MPJPE {summary['mpjpe_cm']:.1f} cm -> {out}"
    )
