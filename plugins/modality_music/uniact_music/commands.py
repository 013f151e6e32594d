"""``uniact data music``: real recordings for the music tokenizer (this distribution's one command)."""

from __future__ import annotations

from pathlib import Path

import typer


def data_music_command(
    out: Path | None = typer.Option(None, "--out", help="Dataset directory to write (replaced atomically)."),
    packages: str | None = typer.Option(None, "--packages", help="Comma-separated Debian packages (default: all three)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the by-song split (within each package)."),
    clip_seconds: float = typer.Option(20.0, "--clip-seconds", min=5.0, max=120.0, help="Length of the clips songs are cut into."),
    list_sources: bool = typer.Option(False, "--list", help="List the packages, songs, splits and licences, and exit."),
) -> None:
    """Real music for the music tokenizer: freely licensed songs from Debian packages (apt-get
    download, unpacked under $UNIACT_CACHE/music, never committed), cut into clips, split by song.
    The clips carry no motion: train the tokenizer on them with `uniact train tokenizer music`."""
    from uniact_music.real_music import PACKAGES, build, package, song_splits, unpacked

    names = [n.strip() for n in packages.split(",") if n.strip()] if packages else None
    chosen = [package(n) for n in names] if names else list(PACKAGES)
    if list_sources:
        splits = song_splits(chosen, seed)
        for entry in chosen:
            cached = "unpacked" if (unpacked(entry) / ".complete").is_file() else "not downloaded"
            minutes = sum(s.seconds for s in entry.songs) / 60
            typer.echo(f"{entry.name}={entry.version}  {len(entry.songs)} songs, {minutes:.1f} min, {cached}; {entry.licence}")
            for song in entry.songs:
                typer.echo(f"  {splits[song.key]:5s} {song.seconds:6.1f} s  {song.key}  ({song.title}, {song.artist})")
        return
    if out is None:
        raise typer.BadParameter("--out DIR is required (or --list)", param_hint="--out")
    path = build(out, names, seed, clip_seconds, say=typer.echo)
    typer.echo(f"wrote {path}")
