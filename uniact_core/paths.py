"""Where trained artefacts live (``$UNIACT_MODELS``, else the ``models/`` folder shipped beside the core)
and caches (``$UNIACT_CACHE``, else ``~/.cache/uniact``)."""

from __future__ import annotations

import os
from pathlib import Path


def models_dir() -> Path:
    env = os.environ.get("UNIACT_MODELS")
    return Path(env) if env else Path(__file__).resolve().parent.parent / "models"


def tokenizer_checkpoint(modality: str) -> Path:
    """Default checkpoint directory of a modality's tokenizer (``uniact train tokenizer`` writes it)."""
    return models_dir() / "tokenizers" / modality


def cache_root() -> Path:
    """Derived data that can be recomputed: music features, unfinished evaluations, downloaded wheels."""
    env = os.environ.get("UNIACT_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "uniact"
