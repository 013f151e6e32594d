"""Instruction options built from the registry: every condition modality a plugin registers gets
``--{option}`` on ``uniact generate`` and ``uniact client`` and a field in the streaming message,
as its tokenizer's :meth:`~uniact_core.tokenizer.ModalityTokenizer.instruction` declares. The core
names no modality here.

Typer reads a command's options from its function signature, so :func:`with_instruction_options`
gives the command function a signature with one ``typer.Option`` per registered modality (typer
honours ``__signature__``) and hands the values to it as one ``instructions`` dict.
"""

from __future__ import annotations

import functools
import inspect
import typing
from collections.abc import Callable
from typing import Any

import typer

from uniact_core.tokenizer import Instruction, ModalityTokenizer


def instruction_modalities(registry) -> list[tuple[ModalityTokenizer, Instruction]]:
    """Registered modalities a user can give, in vocabulary order (text first), each with its
    instruction; a plugin whose ``instruction()`` raises simply offers none."""
    found = []
    for entry in sorted(registry.modalities.values(), key=lambda e: (not e.tokenizer.is_text, e.tokenizer.order, e.tokenizer.name)):
        try:
            instruction = entry.tokenizer.instruction()
        except Exception:  # noqa: BLE001, S112 - a broken plugin must not take the whole command line down
            continue
        if instruction is not None:
            found.append((entry.tokenizer, instruction))
    return found


def with_instruction_options(command: Callable[..., Any], registry) -> Callable[..., None]:
    """``command(instructions, **rest)`` as a typer command with one ``--{option}`` per modality.

    ``instructions`` maps modality name → the option's value (a string: the text, or a path) for
    the options given. An option that would shadow one of the command's own (``--out``, ...)
    is left out, so a plugin cannot break a core command.
    """
    # Real types, not the strings `from __future__ import annotations` leaves: typer resolves hints
    # in the wrapper's module, which does not import the command's types.
    hints = typing.get_type_hints(command)
    own = [p.replace(annotation=hints.get(name, p.annotation)) for name, p in inspect.signature(command).parameters.items()
           if name != "instructions"]  # fmt: skip
    own_options = {p.name for p in own} | {
        flag.lstrip("-") for p in own if isinstance(p.default, typer.models.OptionInfo)
        for flag in (p.default.param_decls or ())
    }  # fmt: skip
    options: dict[str, str] = {}  # python parameter name → modality
    params = []
    for tokenizer, instruction in instruction_modalities(registry):
        key = "instruction_" + instruction.option.replace("-", "_")
        if instruction.option in own_options or key in options or not instruction.option.replace("-", "").isalnum():
            continue
        options[key] = tokenizer.name
        default = typer.Option(None, f"--{instruction.option}", help=instruction.help, show_default=False)
        params.append(inspect.Parameter(key, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=str | None))

    @functools.wraps(command)
    def wrapper(**kwargs: Any) -> None:
        given = {options[k]: kwargs.pop(k) for k in list(kwargs) if k in options}
        return command(instructions={m: v for m, v in given.items() if v is not None}, **kwargs)

    own_keyword = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own]
    wrapper.__signature__ = inspect.Signature(params + own_keyword)  # type: ignore[attr-defined]
    wrapper.__annotations__ = {p.name: p.annotation for p in params + own_keyword}
    del wrapper.__wrapped__  # typer must see the new signature, not the wrapped one
    return wrapper


def option_list(registry) -> str:
    """``--text, --music or --trajectory``: the options that give an instruction, for messages."""
    flags = [f"--{i.option}" for _, i in instruction_modalities(registry)]
    return ", ".join(flags[:-1]) + f" or {flags[-1]}" if len(flags) > 1 else (flags[0] if flags else "(no modality loaded)")
