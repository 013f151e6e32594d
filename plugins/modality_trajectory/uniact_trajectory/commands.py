"""``uniact data trajectory-pairs``: real trajectory → motion pairs from the real G1 corpus."""

from __future__ import annotations

from pathlib import Path

import typer


def data_trajectory_pairs_command(
    corpus: Path = typer.Argument(..., help="Real corpus directory (uniact data real --out DIR)."),
    out: Path = typer.Option(..., "--out", help="Dataset directory to write (replaced atomically)."),
    sources: str | None = typer.Option(None, "--sources", help="Comma-separated sources (default: every locomotion source)."),
    min_path: float = typer.Option(1.5, "--min-path", help="Keep a 10 s piece if its root travels at least this far (m)."),
    path: str = typer.Option("root", "--path", help="root: the captured root path; odometry: the path its feet imply."),
) -> None:
    """Turn the real corpus's walking clips (with root motion) into trajectory clips for generator
    training (--data) and `uniact eval generation`; splits are the corpus's (by source)."""
    from uniact_trajectory.real_pairs import write_trajectory_pairs

    names = [n.strip() for n in sources.split(",") if n.strip()] if sources else None
    written = write_trajectory_pairs(corpus, out, names, min_path, path, say=typer.echo)
    typer.echo(f"wrote {written}")
