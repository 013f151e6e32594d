"""Resuming long evaluation commands, and the cache folder they share.

An evaluation is hundreds of generations and physics rollouts. :class:`ResumableRun` keeps each
finished piece in a folder named after the command and a hash of its whole configuration (model
and tokenizer files included), so the same command run again after an interruption skips what is
done, and any other configuration starts afresh. Every piece is written atomically; a damaged one
is recomputed, never trusted. The folder is removed when the command completes. With
``keep=False`` (``--no-resume``) nothing is read or written: every piece is computed.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from uniact_core.atomic import write_text_atomic
from uniact_core.errors import UniactInputError
from uniact_core.paths import cache_root


def file_digest(path: str | os.PathLike) -> str | None:
    """sha256 of a file's bytes (None if it does not exist), to tie a configuration to the weights it reads."""
    path = Path(path)
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else None


class ResumableRun:
    def __init__(self, command: str, config: dict[str, Any], keep: bool = True, root: Path | None = None):
        digest = hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()[:16]
        self.folder = (root or cache_root() / "resume") / f"{command}-{digest}"
        self.keep = keep
        if keep:
            self.folder.mkdir(parents=True, exist_ok=True)
        self.resumed = 0  # pieces found done

    def _file(self, key: str, suffix: str) -> Path:
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in key)
        return self.folder / f"{safe}-{hashlib.sha256(key.encode()).hexdigest()[:8]}{suffix}"

    def stored_json(self, key: str) -> Any | None:
        """The stored value of ``key``, or None (not stored, damaged, or not keeping)."""
        file = self._file(key, ".json")
        if not self.keep or not file.is_file():
            return None
        try:
            value = json.loads(file.read_text())
        except (OSError, ValueError):
            file.unlink(missing_ok=True)
            return None
        self.resumed += 1
        return value

    def json(self, key: str, compute: Callable[[], Any]) -> Any:
        """The stored value of ``key``, else ``compute()`` stored (JSON-serialisable, not None)."""
        value = self.stored_json(key)
        if value is None:
            value = compute()
            self.put_json(key, value)
        return value

    def put_json(self, key: str, value: Any) -> None:
        if self.keep:
            write_text_atomic(self._file(key, ".json"), json.dumps(value))

    def motion(self, key: str, compute: Callable[[], Any]):
        """The stored :class:`~uniact_core.motion.MotionClip` of ``key``, else ``compute()`` stored."""
        from uniact_core.motion import MotionClip

        file = self._file(key, ".npz")
        if not self.keep:
            return compute()
        if file.is_file():
            try:
                clip = MotionClip.load(file)
                self.resumed += 1
                return clip
            except UniactInputError:  # a damaged piece (MotionClip.load names every kind of damage so)
                file.unlink(missing_ok=True)
        clip = compute()
        clip.save(file)  # atomic
        return clip

    def finish(self) -> None:
        if self.keep:
            shutil.rmtree(self.folder, ignore_errors=True)
