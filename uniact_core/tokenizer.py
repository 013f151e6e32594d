"""The interface every modality plugin implements.

A tokenizer turns one modality's raw input into *local* codes ``0 .. codebook_size - 1``.
It never sees global ids: the :class:`~uniact_core.vocabulary.UnifiedVocabulary` maps local
codes into the one id space the language model uses.
"""

from __future__ import annotations

import abc
import base64
import binascii
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar, Literal

import numpy as np

from uniact_core.errors import UniactInputError


@dataclass(frozen=True)
class Instruction:
    """How a user gives a condition modality. The core builds ``uniact generate --{option}``,
    ``uniact client --{option}``, the ``{field}`` of a streaming ``instruct`` message and the
    evaluation rows from it; it never names a modality itself."""

    option: str  #: CLI option without the dashes, e.g. ``"music"`` → ``--music``
    help: str  #: one line for ``--help``
    takes: Literal["text", "file"] = "file"  #: the option's value is the input itself, or a path :meth:`ModalityTokenizer.load` reads
    field: str = ""  #: field of the streaming message [default: the option]

    def __post_init__(self):
        if not self.field:
            object.__setattr__(self, "field", self.option)


@dataclass(frozen=True)
class MessageContext:
    """What ``uniact serve`` hands :meth:`ModalityTokenizer.from_message` for one message field."""

    field: str
    #: ``{"path": p}`` → the file under the server's ``--allowed-root`` (raises when paths are off or outside it)
    resolve: Callable[[Any, str], Path]
    #: the server's limits (``max_text_chars``, ``max_audio_seconds``, ``max_trajectory_points``, ``max_file_bytes``)
    limits: Any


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
    #: Width of :meth:`condition_vectors`' output; 0 when this modality gives none.
    condition_vector_size: ClassVar[int] = 0
    #: For codes that are increments modulo this number (``code % increment_cycle``; a path's heading
    #: changes), which a generator's ``aligned`` layout sums from the window's start; ``None``: codes
    #: that are not increments (summed only where a generator's spec lists the modality, the whole
    #: codebook as the cycle). Codes above it carry more (``code // increment_cycle``), kept as they are.
    increment_cycle: ClassVar[int | None] = None
    #: The dataset clip kind (a clip's ``modality`` field) whose clips carry this modality's
    #: condition, under which evaluations report it: the clips ``uniact train evaluator`` learns
    #: from and the categories of ``uniact bench trackers``; ``None``: no evaluation category.
    evaluation_category: ClassVar[str | None] = None
    #: The paper's Table 1 rows for generation from this modality, as printed there, that ``uniact
    #: eval report`` shows beside ours: ``{row: (FID, Diversity, MM-Dist, R@1 %, R@2 %, R@3 %, root
    #: error m, Genre, success %)}`` (``None`` where the paper has no value); empty: none.
    paper_table1: ClassVar[dict[str, tuple[float | None, ...]]] = {}
    #: Where the paper's Table 1 lists this modality among the others (the report keeps its order).
    paper_table1_position: ClassVar[int] = 0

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

    # -- how a user gives it (generate, client, serve, eval build their surfaces from these) ------
    def instruction(self) -> Instruction | None:
        """How a user gives this modality, or ``None`` if it cannot be given (not a condition).
        Default: option and field named after the modality; text takes the string, others a file."""
        if not self.is_condition:
            return None
        if self.is_text:
            return Instruction(self.name, f"A {self.name} instruction.", "text")
        return Instruction(self.name, f"A {self.name} file (read by the {self.name} plugin).", "file")

    def read_instruction(self, value: str) -> Any:
        """The CLI option's value → the raw input :meth:`encode` takes (the text, or :meth:`load`)."""
        instruction = self.instruction()
        return value if instruction is not None and instruction.takes == "text" else self.load(value)

    def to_message(self, value: str) -> Any:
        """``uniact client``: the CLI option's value → the JSON value of its message field. Default:
        the text itself, or the file's bytes as ``{"base64", "name"}`` (a server never reads a
        client's paths)."""
        instruction = self.instruction()
        if instruction is not None and instruction.takes == "text":
            return value
        path = Path(value)
        if not path.is_file():
            raise UniactInputError(f"{path}: {self.name} file not found")
        return {"base64": base64.b64encode(path.read_bytes()).decode("ascii"), "name": path.name}

    def from_message(self, value: Any, context: MessageContext) -> Any:
        """``uniact serve``: a message field's JSON value → the raw input :meth:`encode` takes.
        Default: a non-empty string for text; for files ``{"path"}`` under the allowed root or
        ``{"base64", "name"}`` (written to a private temporary file and read with :meth:`load`).
        Raise :class:`UniactInputError` for anything else: the client gets it as one line."""
        field = context.field
        instruction = self.instruction()
        if instruction is not None and instruction.takes == "text":
            if not isinstance(value, str) or not value.strip():
                raise UniactInputError(f"{field} must be a non-empty string")
            limit = getattr(context.limits, "max_text_chars", None)
            if limit is not None and len(value) > limit:
                raise UniactInputError(f"{field} has {len(value)} characters; the limit is {limit}")
            return value
        if isinstance(value, dict) and "path" in value:
            return self.load(context.resolve(value["path"], field))
        if not isinstance(value, dict) or not isinstance(value.get("base64"), str):
            raise UniactInputError(f'{field} must be {{"path": ...}} or {{"base64": "<file bytes>", "name": "x.ext"}}')
        limit = getattr(context.limits, "max_file_bytes", None)
        if limit is not None and len(value["base64"]) > limit * 4 // 3 + 4:
            raise UniactInputError(f"{field}: the file is larger than {limit:,} bytes")
        try:
            data = base64.b64decode(value["base64"], validate=True)
        except (binascii.Error, ValueError) as exc:
            raise UniactInputError(f"{field}: invalid base64 ({exc})") from None
        suffix = Path(str(value.get("name") or "")).suffix[:16]
        with tempfile.TemporaryDirectory(prefix="uniact-") as tmp:
            path = Path(tmp) / f"{field}{suffix}"
            path.write_bytes(data)
            return self.load(path)

    def target_path(self, raw: Any) -> np.ndarray | None:
        """A root path ``[N, 2]`` (m) this input asks the robot to follow, if it asks for one:
        drawn on the floor by ``generate --render`` and scored by ``eval generation``."""
        return None

    def retrieval_key(self, dataset: Any, record: Any) -> np.ndarray:
        """A vector per dataset clip by which ``eval generation``'s retrieval baseline finds the
        nearest training clip to an instruction. Default: the histogram of the instruction's codes."""
        inputs = self.dataset_inputs(dataset, record)
        if not inputs:
            raise UniactInputError(f"{self.name}: clip {getattr(record, 'id', record)!r} has no {self.name} input")
        codes = self.encode(inputs[0])
        return np.bincount(codes, minlength=self.codebook_size) / max(1, len(codes))

    def clip_scores(self, raw: Any, motion: Any) -> dict[str, float]:
        """Task scores of one motion (a :class:`~uniact_core.motion.MotionClip`) made for this raw
        input: ``eval generation`` rates every row with them (ground truth, retrieval, each
        generator) as the mean over the test clips ± a bootstrap interval. Default: none
        (music scores the Beat Align Score and its half-beat-shifted control)."""
        return {}

    def held_out_sets(self) -> dict[str, list[dict[str, Any]]]:
        """Instruction sets this modality ships for evaluation only — never a training input:
        ``{name: [{"input": raw, "labels": {...}}, ...]}``. ``uniact eval generation --held-out
        NAME`` generates from each input and checks the motion against its labels (``verb``: a
        dataset motion class, ``side``, ``part``). Default: none (text ships hand-written paraphrases)."""
        return {}

    def dataset_inputs(self, dataset: Any, record: Any) -> list[Any]:
        """What this modality contributes for one dataset clip, as raw inputs for :meth:`encode`
        (several for paraphrased text; none if the clip has nothing of this modality)."""
        return []

    def condition_vectors(self, codes: list[np.ndarray]) -> np.ndarray:
        """One fixed-size vector ``[len(codes), condition_vector_size]`` per encoded input, for a
        generator trained with ``--condition-vector NAME``: it adds a learned projection of the
        vector to the input embedding of the condition's closing delimiter, beside its codes
        (text: a pretrained sentence encoder's embedding). Computed from the codes, so training
        and generation see the same vector. Default: none."""
        raise UniactInputError(f"modality {self.name!r} gives no condition vector")

    def describe(self) -> dict[str, Any]:
        """Extra facts for ``uniact plugins`` (checkpoint path, levels, ...)."""
        return {}

    def weights(self) -> dict[str, str] | None:
        """``{"checkpoint": path, "sha256": digest}`` of the trained weights behind the codes, or
        ``None`` when the codes are fixed by code alone. Generators record it, so a model is never
        decoded with a tokenizer other than the one it was trained on."""
        return None

    def at(self, checkpoint: str | os.PathLike) -> ModalityTokenizer:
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
    def restricted(self, num_kept: int, allowed: frozenset[int] | None = None) -> TextTokenizer:
        """A tokenizer that emits only ids ``< num_kept`` (and, if given, only ``allowed`` ones):
        words whose tokens were dropped are re-encoded with what is left. Every byte token must
        stay, so any string still encodes."""

    @abc.abstractmethod
    def decode(self, codes: np.ndarray) -> str:  # text is always decodable
        ...
