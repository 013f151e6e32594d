"""Parsing shared by the CLI commands of the core and the plugins."""

from __future__ import annotations

from uniact_core.errors import UniactInputError


def name_values(items: list[str], option: str) -> dict[str, str]:
    """``["a=1", "b=x"]`` → ``{"a": "1", "b": "x"}`` for a repeatable ``NAME=VALUE`` option."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip() or not value.strip():
            raise UniactInputError(f"{option} takes NAME=VALUE, got {item!r}")
        if name.strip() in out:
            raise UniactInputError(f"{option} names {name.strip()!r} twice")
        out[name.strip()] = value.strip()
    return out
