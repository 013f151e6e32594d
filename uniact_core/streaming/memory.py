"""Heap handed back to the OS once the server has no session left (glibc ``malloc_trim``)."""

from __future__ import annotations

import contextlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from uniact_core.streaming.session import Session


def release_memory(session: Session) -> None:
    """After the last session leaves: wait for its worker, then hand freed heap back to the OS.

    Every session thread gets its own glibc malloc arena; what its KV caches and decoder state
    freed stays mapped in that arena (RSS 595 -> 909 MB after two 20-client runs).
    ``malloc_trim(0)`` returns the free pages of every arena.
    """
    import ctypes
    import ctypes.util

    session.thread.join(2.0)
    name = ctypes.util.find_library("c")
    if name is None:  # not glibc (musl, macOS): nothing to trim
        return
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(name).malloc_trim(0)
