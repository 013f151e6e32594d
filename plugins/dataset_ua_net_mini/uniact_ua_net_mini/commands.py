"""``uniact data synth``: build UA-Net-mini (this distribution's one command)."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console

console = Console()


def data_synth_command(
    out: Path = typer.Option(..., "--out", help="Dataset directory to write (replaced atomically)."),
    scale: str = typer.Option("demo", "--scale", help="tiny, demo or full."),
    seed: int = typer.Option(0, "--seed"),
    only: list[str] = typer.Option([], "--only", help="Only these parts: text, music, trajectory (repeatable), e.g. more walks from another --seed."),
) -> None:
    """Build UA-Net-mini, the embedded procedural benchmark (same seed → byte-identical files)."""
    import time

    from uniact_ua_net_mini.synth import synthesize

    started = time.perf_counter()
    path = synthesize(out, scale, seed, log=console.print, only=only or None)
    console.print(f"wrote {path} in {time.perf_counter() - started:.1f} s")
