"""The interface every modality plugin implements.

A tokenizer turns one modality's raw input into *local* codes ``0 .. codebook_size - 1``.
It never sees global ids: the :class:`~uniact_core.vocabulary.UnifiedVocabulary` maps local
codes into the one id space the language model uses.
"""

from __future__ import annotations

import abc
import os
from typing import Any, ClassVar

import numpy as np

from uniact_core.errors import UniactInputError


class ModalityTokenizer(abc.ABC):
    """One modality's tokenizer.

    Subclasses set the class attributes and implement :meth:`encode`; decodable modalities
    implement :meth:`decode`. Construction must be cheap (no weights loaded): plugins are
    instantiated whenever the vocabulary is listed.
    """

    #: Unique modality name, e.g. ``"motion"``; used in delimiters (``<motion>``, ``</motion>``).
    name: ClassVar[str]
    #: Tokens per second of input, or ``None`` for text.
    token_rate: ClassVar[float | None] = None
    #: Whether the modality can be a condition of generation (gets a delimiter pair).
    is_condition: ClassVar[bool] = True
    #: Position among codebooks in the unified vocabulary: lower first, ties by name.
    order: ClassVar[int] = 100
    #: Whether this is the text vocabulary the others are merged into (exactly one may be).
    is_text: ClassVar[bool] = False

    @property
    @abc.abstractmethod
    def codebook_size(self) -> int:
        """Number of local codes."""

    @abc.abstractmethod
    def encode(self, raw: Any) -> np.ndarray:
        """Raw input → ``int64`` array of local codes. Raises :class:`UniactInputError` on bad input."""

    def decode(self, codes: np.ndarray) -> Any:
        raise UniactInputError(f"modality {self.name!r} is condition-only and cannot be decoded")

    def load(self, path: str | os.PathLike) -> Any:
        """Read the user's file format into the raw input :meth:`encode` takes."""
        raise UniactInputError(f"modality {self.name!r} has no file loader")

    def dataset_inputs(self, dataset: Any, record: Any) -> list[Any]:
        """What this modality contributes for one dataset clip, as raw inputs for :meth:`encode`
        (several for paraphrased text; none if the clip has nothing of this modality)."""
        return []

    def describe(self) -> dict[str, Any]:
        """Extra facts for ``uniact plugins`` (checkpoint path, levels, ...)."""
        return {}

    def weights(self) -> dict[str, str] | None:
        """``{"checkpoint": path, "sha256": digest}`` of the trained weights behind the codes, or
        ``None`` when the codes are fixed by code alone. Generators record it, so a model is never
        decoded with a tokenizer other than the one it was trained on."""
        return None

    def at(self, checkpoint: str | os.PathLike) -> "ModalityTokenizer":
        """This tokenizer with its weights read from ``checkpoint`` (trained tokenizers only)."""
        raise UniactInputError(f"modality {self.name!r} has no trained weights to load from {checkpoint}")

    def check_codes(self, codes: np.ndarray) -> np.ndarray:
        """Validate local codes before decoding."""
        codes = np.asarray(codes)
        if codes.size == 0:
            raise UniactInputError(f"{self.name}: no codes to decode")
        if not np.issubdtype(codes.dtype, np.integer):
            raise UniactInputError(f"{self.name}: codes must be integers, got {codes.dtype}")
        if codes.min() < 0 or codes.max() >= self.codebook_size:
            raise UniactInputError(
                f"{self.name}: codes must lie in 0..{self.codebook_size - 1}, got {codes.min()}..{codes.max()}"
            )
        return codes.astype(np.int64)


class TextTokenizer(ModalityTokenizer):
    """The text vocabulary. Ids are ordered by frequency, most frequent first (BPE rank order),
    so the ``substitute`` allocation removes the highest ids.
    """

    name: ClassVar[str] = "text"
    is_text: ClassVar[bool] = True
    token_rate: ClassVar[float | None] = None
    order: ClassVar[int] = 0

    @property
    @abc.abstractmethod
    def special_tokens(self) -> dict[str, int]:
        """The text model's own special tokens (ids ≥ ``codebook_size``), kept where they are."""

    @abc.abstractmethod
    def restricted(self, num_kept: int, allowed: frozenset[int] | None = None) -> "TextTokenizer":
        """A tokenizer that emits only ids ``< num_kept`` (and, if given, only ``allowed`` ones):
        words whose tokens were dropped are re-encoded with what is left. Every byte token must
        stay, so any string still encodes."""

    @abc.abstractmethod
    def decode(self, codes: np.ndarray) -> str:  # text is always decodable
        ...
