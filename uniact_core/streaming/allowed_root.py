"""The server's file-system boundary: instruction file paths resolve inside ``--allowed-root`` or
are refused, and error messages sent to clients never show this machine's absolute paths."""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

from uniact_core.paths import path_problem, shown
from uniact_core.streaming.messages import Violation

_ABSOLUTE_PATH = re.compile(r"(^|[\s'\"(=])(/[^\s'\":()]+/[^\s'\":()]+)")


class AllowedRoot:
    """``--allowed-root`` resolved once (symlinks included), or None: every file path refused."""

    def __init__(self, root: Path | None):
        self.root = Path(root).resolve() if root else None

    def public(self, message: str) -> str:
        """An error message without this machine's absolute paths: the allowed root becomes
        relative, any other absolute path its file name."""
        if self.root is not None:
            message = message.replace(str(self.root) + os.sep, "")
        return _ABSOLUTE_PATH.sub(lambda m: m.group(1) + Path(m.group(2)).name, message)

    def path(self, value: Any, what: str) -> Path:
        """An instruction field's ``path`` → the file under the root (``what``: the field, for messages)."""
        if not isinstance(value, str) or not value:
            raise Violation(f"{what}.path must be a non-empty string")
        if self.root is None:
            raise Violation(f"{what}: file paths are disabled on this server (start it with --allowed-root DIR)")
        try:
            path = (self.root / value).resolve()
            if not path.is_relative_to(self.root):
                raise Violation(f"{what}: path {shown(value)!r} is outside the allowed root")
            if not path.is_file():
                raise Violation(f"{what}: no file {shown(value)!r} under the allowed root")
        except (OSError, RuntimeError) as exc:  # a name too long, a symlink loop (resolve: RuntimeError)
            raise Violation(f"{what}: cannot open {shown(value)!r}: {path_problem(exc) or type(exc).__name__}") from None
        return path
