"""Where trained artefacts live and where caches go.

Models (the first that applies):

1. ``$UNIACT_MODELS`` — any folder laid out like ``models/`` (``generator/``, ``tokenizers/MODALITY/``,
   ``evaluator/``, ``trackers/NAME/``);
2. the ``models/`` folder of a source checkout, beside ``uniact_core/`` (editable installs, ``make``);
3. ``{sys.prefix}/share/uniact/models`` — where the ``uniact`` wheel installs the shipped models,
   so a non-editable install in any virtual environment finds them.

Caches: ``$UNIACT_CACHE``, else ``~/.cache/uniact``.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

MODELS_ENV = "UNIACT_MODELS"


def checkout_models() -> Path:
    return Path(__file__).resolve().parent.parent / "models"


def installed_models() -> Path:
    return Path(sys.prefix) / "share" / "uniact" / "models"


def models_dir() -> Path:
    env = os.environ.get(MODELS_ENV)
    if env:
        return Path(env)
    checkout = checkout_models()
    if checkout.is_dir() or not installed_models().is_dir():
        return checkout
    return installed_models()


def tokenizer_checkpoint(modality: str) -> Path:
    """Default checkpoint directory of a modality's tokenizer (``uniact train tokenizer`` writes it)."""
    return models_dir() / "tokenizers" / modality


def cache_root() -> Path:
    """Derived data that can be recomputed: music features, unfinished evaluations, downloaded wheels."""
    env = os.environ.get("UNIACT_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "uniact"


#: What Linux allows: one name in a path (``NAME_MAX``) and a whole path (``PATH_MAX``), in bytes.
NAME_MAX = 255
PATH_MAX = 4096


def path_problem(exc: BaseException) -> str | None:
    """What is wrong with the path of an OS call that failed because of the path itself (a name
    over 255 bytes, a path over 4,096, a symlink loop), in words; None for any other failure.
    ``Path.resolve`` reports a loop as a ``RuntimeError``."""
    import errno

    if isinstance(exc, RuntimeError) and str(exc).startswith("Symlink loop"):
        return "symlink loop"
    if not isinstance(exc, OSError):
        return None
    if exc.errno == errno.ENAMETOOLONG:
        return f"name too long (the system takes {NAME_MAX} bytes a name, {PATH_MAX:,} a path)"
    if exc.errno == errno.ELOOP:
        return "symlink loop"
    return None


def shown(path: str | os.PathLike, limit: int = 60) -> str:
    """A path short enough for a one-line message (the middle of a long one elided)."""
    text = os.fspath(path)
    return text if len(text) <= limit else f"{text[: limit // 2]}…{text[-(limit // 2):]}"
