"""What a client's messages become on the server: a :class:`ClientInstruction` or :class:`Stop`
waiting for the session worker, or a :class:`Violation` answered with an ``error`` event."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from uniact_core.errors import UniactInputError


class Violation(UniactInputError):
    """A message the server refuses; answered with an error event."""


@dataclass
class ClientInstruction:
    """An ``instruct`` message as received, waiting for (or run by) its session's worker. Not a
    :class:`uniact_core.tokenizer.Instruction`, which says how a modality is given."""

    id: int
    fields: dict[str, Any]
    received: float  # time.monotonic() at receipt
    noticed: float | None = None  # when the busy worker first saw it waiting (stage timing)


@dataclass
class Stop:
    """A ``stop`` message. ``cut``: drop the client's frames ahead of the playhead (None: as the
    session's last instruction did, i.e. when the client has shown it handles cut frames)."""

    received: float
    cut: bool | None = None
    id = None
