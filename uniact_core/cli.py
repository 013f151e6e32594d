"""The ``uniact`` command line.

Importing this module has no side effects: plugins are loaded and their commands attached in
:func:`main`. Errors a user can act on print as one line and exit with code 2 (``--debug``
shows the traceback).
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any, Optional

import typer
from rich.console import Console
from rich.table import Table

from uniact_core.errors import UniactError

console = Console()
_debug = {"on": bool(os.environ.get("UNIACT_DEBUG"))}


def _root_callback(debug: bool = typer.Option(False, "--debug", help="Show tracebacks on errors.")) -> None:
    if debug:
        _debug["on"] = True


def _id_span(start: int, size: int) -> str:
    return f"{start:,}–{start + size - 1:,}" if size > 1 else f"{start:,}"


def _ids_text(first_last: list[int] | None) -> str:
    return "-" if first_last is None else _id_span(first_last[0], first_last[1] - first_last[0] + 1)


def plugins_command(json_output: bool = typer.Option(False, "--json", help="Machine-readable output.")) -> None:
    """List loaded plugins: distribution, version, hooks, what each registered and its global ids."""
    from uniact_core.plugins import get_registry
    from uniact_core.vocabulary import build_vocabulary

    registry = get_registry()
    try:
        vocab, vocab_error = build_vocabulary("substitute", registry), None
    except UniactError as exc:
        vocab, vocab_error = None, str(exc)

    rows: list[dict[str, Any]] = []
    for info in sorted(registry.plugins.values(), key=lambda p: p.name):
        modalities = []
        for entry in registry.modalities.values():
            if entry.plugin.name != info.name:
                continue
            tok = entry.tokenizer
            ids = vocab.range_of(tok.name) if vocab else None
            modalities.append(
                {
                    "name": tok.name,
                    "codebook_size": tok.codebook_size,
                    "token_rate": tok.token_rate,
                    "global_ids": [ids.start, ids.stop - 1] if ids else None,
                    **tok.describe(),
                }
            )
        trackers = [
            {"name": t.name, "description": t.description} for t in registry.trackers.values() if t.plugin.name == info.name
        ]
        rows.append(
            {
                "name": info.name,
                "distribution": info.distribution,
                "version": info.version,
                "hooks": registry.hooks_of.get(info.name, []),
                "modalities": modalities,
                "trackers": trackers,
            }
        )
    failures = [{"name": f.name, "distribution": f.distribution, "error": f.error} for f in registry.failures]
    if json_output:
        typer.echo(json.dumps({"plugins": rows, "failures": failures, "vocabulary_error": vocab_error}, indent=2))
        return

    table = Table(title="UniAct plugins")
    for column in ("plugin", "distribution", "version", "hooks", "registers", "codes", "global ids"):
        table.add_column(column)
    for row in rows:
        registered = [
            (f"modality {m['name']}", f"{m['codebook_size']:,}", _ids_text(m["global_ids"])) for m in row["modalities"]
        ]
        registered += [(f"tracker {t['name']}", "", "") for t in row["trackers"]]
        registered = registered or [("-", "", "")]
        for i, (what, codes, ids) in enumerate(registered):
            hooks = ", ".join(h.removeprefix("register_") for h in row["hooks"])
            head = (row["name"], row["distribution"] or "-", row["version"] or "-", hooks) if i == 0 else ("", "", "", "")
            table.add_row(*head, what, codes, ids)
    console.print(table)
    for failure in failures:
        console.print(f"[red]failed to load[/red] {failure['name']} ({failure['distribution']}): {failure['error']}")
    if vocab_error:
        console.print(f"[yellow]vocabulary:[/yellow] {vocab_error}")


def vocab_command(
    mode: str = typer.Option("substitute", "--mode", help="substitute (paper, Table A1) or append."),
    json_output: bool = typer.Option(False, "--json", help="Print the layout JSON saved with checkpoints."),
) -> None:
    """Show how the unified vocabulary allocates ids to text, special tokens and every codebook."""
    from uniact_core.vocabulary import build_vocabulary

    vocab = build_vocabulary(mode)  # type: ignore[arg-type]
    if json_output:
        typer.echo(vocab.layout_json())
        return
    table = Table(title=f"Unified vocabulary ({mode}): {vocab.size:,} ids")
    for column in ("token / modality", "kind", "ids", "size", "plugin"):
        table.add_column(column)
    ranges = vocab.ranges
    i = 0
    while i < len(ranges):
        r = ranges[i]
        if r.kind == "text_special":  # Qwen's 22 own special tokens: one row, not 22
            j = i
            while j + 1 < len(ranges) and ranges[j + 1].kind == "text_special":
                j += 1
            size = ranges[j].stop - r.start
            table.add_row(f"{r.name} … {ranges[j].name}", "text special", _id_span(r.start, size), f"{size:,}", r.distribution or "")
            i = j + 1
            continue
        plugin = f"{r.distribution} {r.version}" if r.distribution else "core"
        table.add_row(r.name, r.kind, _id_span(r.start, r.size), f"{r.size:,}", plugin)
        i += 1
    console.print(table)


def build_app() -> typer.Typer:
    """The core commands, without plugin commands."""
    app = typer.Typer(
        name="uniact",
        help="UniAct: multimodal instructions to streamed whole-body motion for the Unitree G1.",
        no_args_is_help=True,
        add_completion=False,
        pretty_exceptions_enable=False,
    )
    app.callback()(_root_callback)
    app.command("plugins")(plugins_command)
    app.command("vocab")(vocab_command)
    return app


def main(argv: Optional[list[str]] = None) -> None:
    import click

    from uniact_core.plugins import get_registry

    app = build_app()
    try:
        get_registry().register_commands(app)
        command = typer.main.get_command(app)
        command.main(args=argv if argv is not None else sys.argv[1:], prog_name="uniact", standalone_mode=False)
    except UniactError as exc:
        if _debug["on"]:
            raise
        typer.echo(f"error: {exc}", err=True)
        raise SystemExit(2) from None
    except click.exceptions.Exit as exc:
        raise SystemExit(exc.exit_code) from None
    except click.exceptions.Abort:
        typer.echo("aborted", err=True)
        raise SystemExit(130) from None
    except click.ClickException as exc:
        exc.show()
        raise SystemExit(exc.exit_code) from None
    except KeyboardInterrupt:
        raise SystemExit(130) from None
