"""Typer wrappers of ``uniact serve``, ``uniact client`` and ``uniact bench latency`` (imports are lazy)."""

from __future__ import annotations

from pathlib import Path

import typer

from uniact_core.streaming.protocol import DEFAULT_HOST, DEFAULT_IDLE_TIMEOUT, DEFAULT_LEAD, DEFAULT_PORT, DEFAULT_URL


def serve_command(
    host: str = typer.Option(DEFAULT_HOST, "--host", help="Bind address; anything but loopback needs --token."),
    port: int = typer.Option(DEFAULT_PORT, "--port"),
    model: Path | None = typer.Option(None, "--model", help="Generator directory (default: models/generator)."),
    token: str | None = typer.Option(None, "--token", help="Shared secret clients must present (env UNIACT_SERVE_TOKEN)."),
    allowed_root: Path | None = typer.Option(None, "--allowed-root", help="Folder file paths in instructions may point into (default: none allowed)."),
    chunk: int = typer.Option(2, "--chunk", help="Motion tokens per decoder push."),
    lead: float = typer.Option(DEFAULT_LEAD, "--lead", help="Seconds of motion the server may run ahead of the client (inf: no pacing)."),
    max_sessions: int | None = typer.Option(None, "--max-sessions", help="Sessions served at once (default: measured, as many as stream in real time)."),
    idle_timeout: float = typer.Option(DEFAULT_IDLE_TIMEOUT, "--idle-timeout", help="Close a connection after this many seconds with nothing received or sent, freeing its slot (inf: never)."),
    guidance: float | None = typer.Option(None, "--guidance", help="Classifier-free guidance weight W of instructions without a \"guidance\" field (unset: the model's recorded default for the instruction's conditions, none if it records none; 1: none; docs/STREAMING.md)."),
    search: int = typer.Option(1, "--search", help="Verifier-guided decoding: N candidates per chunk for instructions without a \"search\" field (1: none; docs/STREAMING.md)."),
    search_horizon: float = typer.Option(0.0, "--search-horizon", help="Seconds of motion each search decision samples, scores and keeps, for instructions without a \"search_horizon\" field (0: one chunk)."),
) -> None:
    """Serve motion generation over WebSocket: instructions in, 29-DoF frames out (docs/STREAMING.md);
    the same port serves the live viewer page at http://HOST:PORT/ (docs/VIEWER.md)."""
    from uniact_core.streaming.server import run_server

    run_server(model, host=host, port=port, token=token, allowed_root=allowed_root, chunk=chunk, lead=lead,
               max_sessions=max_sessions, idle_timeout=idle_timeout, guidance=guidance, search=search,
               search_horizon=search_horizon)  # fmt: skip


def client_command(
    instructions: dict[str, str],
    record: Path | None = typer.Option(None, "--record", help="Write the executed 50 Hz reference (.npz MotionClip)."),
    track: str | None = typer.Option(None, "--track", help="Feed every tick to this tracker (e.g. pd, beyondmimic)."),
    seconds: float = typer.Option(10.0, "--seconds", help="Motion length to ask for and the longest the client runs."),
    url: str = typer.Option(DEFAULT_URL, "--url"),
    token: str | None = typer.Option(None, "--token", help="Server token (env UNIACT_SERVE_TOKEN)."),
    seed: int = typer.Option(0, "--seed"),
) -> None:
    """Stream an instruction's motion from `uniact serve` through a 50 Hz cache (optionally into a tracker).

    Every condition modality a plugin registers adds its own option here; local files are sent
    as the plugin encodes them (bytes, points), never as paths.
    """
    from uniact_core.streaming.client import client_command as run

    run(instructions, record, track, seconds, url, token, seed)


def bench_latency_command(
    model: Path | None = typer.Option(None, "--model", help="Generator directory (default: models/generator)."),
    instructions: int = typer.Option(50, "--instructions", help="Preempting instructions per chunk size."),
    chunk: str = typer.Option("1,2,4", "--chunk", help="Decoder chunk sizes to compare."),
    json_out: Path | None = typer.Option(None, "--json-out", help="Also write the results as JSON."),
    lead: float = typer.Option(DEFAULT_LEAD, "--lead", help="Most the server runs ahead of the client playhead (s)."),
    cut: bool = typer.Option(True, "--cut/--no-cut", help="Preempt in place (protocol v2) or queue behind the motion sent."),
    adaptive: bool = typer.Option(True, "--adaptive-lead/--fixed-lead", help="Size the lead from measured production times (--lead the ceiling) or keep --lead."),
    guidance: float | None = typer.Option(None, "--guidance", help="The server's classifier-free guidance weight for every instruction (unset: the model's recorded default; 1: none)."),
    search: int = typer.Option(1, "--search", help="The server's verifier-guided search, candidates per chunk, for every instruction (1: none)."),
    search_horizon: float = typer.Option(0.0, "--search-horizon", help="Seconds of motion each search decision samples, scores and keeps (0: one chunk)."),
) -> None:
    """Table 3 latency breakdown: generation, decode, track, transmission, model latency, total delay."""
    from uniact_core.streaming.latency import bench_latency_command as run

    run(model, instructions, chunk, json_out, lead, cut, adaptive, guidance, search, search_horizon)
