"""The interface of a motion target: the modality the generator decodes into.

A generator samples local codes of its target modality (``GeneratorSpec.target_modality``) and
turns them into frames through the target's causal stream decoder, chunk by chunk: ``uniact
generate``, ``uniact eval generation`` and the streaming server call exactly the members below and
nothing else of it. A target is a :class:`~uniact_core.tokenizer.ModalityTokenizer` too (its codes
get a codebook, its reference motions are a condition); what it adds is declared here, so a
tokenizer that lacks a member fails at registration's type check, not with an ``AttributeError``
halfway through ``uniact generate``. The registry finds it by this type (``registry.target()``),
never by name.
"""

from __future__ import annotations

import abc
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np

from uniact_core.tokenizer import ModalityTokenizer


@runtime_checkable
class StreamDecoder(Protocol):
    """A causal decoder of a target's codes: frames chunk by chunk, the same frames one offline
    :meth:`MotionTarget.decode` gives (the server keeps a :meth:`state` per chunk and rewinds to one
    when an instruction preempts the motion).

    Optional: ``push_candidates(chunks) -> (frames, states)``, equal-length alternative next chunks
    decoded in one batch from the current state, each one's frames and the :meth:`state` after it,
    the decoder left where it was. A verifier-guided search uses it to decode its N candidates for
    about the price of one push (:func:`uniact_core.generator.search.decode_candidates`); without
    it they are pushed one after another with :meth:`restore` between them."""

    def push(self, codes: Any) -> np.ndarray:
        """The next local codes (a chunk, in order) → their frames ``[codes · downsample, D]`` at
        ``feature_fps``, already :meth:`MotionTarget.postprocess`-ed."""
        ...

    def state(self) -> Any:
        """An opaque snapshot of the decoder after the last push."""
        ...

    def restore(self, state: Any) -> None:
        """Continue from a snapshot :meth:`state` returned: pushing the same codes again gives the
        same frames as the first time."""
        ...


class MotionTarget(ModalityTokenizer):
    """A modality the generator can decode into (the built-in: ``uniact_motion``'s FSQ tokenizer).

    Its raw input is a :class:`~uniact_core.motion.MotionClip` (``encode``, ``dataset_inputs``, the
    noisy reference of training); :meth:`decode` gives one back. ``token_rate`` is
    ``feature_fps / downsample``.
    """

    #: The directory the target reads its weights from (``None``: none), recorded by evaluations.
    checkpoint: Path | None = None

    @property
    @abc.abstractmethod
    def feature_fps(self) -> float:
        """Frames per second of what :meth:`decode` and the stream decoder give."""

    @property
    @abc.abstractmethod
    def downsample(self) -> int:
        """Frames per token."""

    @property
    def token_rate(self) -> float:  # type: ignore[override]
        return float(self.feature_fps) / self.downsample

    @property
    def loaded(self) -> Any:
        """Whatever decoding needs, loaded now: a missing checkpoint fails here, before any work,
        with :class:`~uniact_core.errors.MissingCheckpointError` naming the command that makes it.
        The value is the target's own (default: nothing to load)."""
        return None

    @abc.abstractmethod
    def decode(self, codes: np.ndarray) -> Any:
        """Local codes → a :class:`~uniact_core.motion.MotionClip` at ``feature_fps``."""

    @abc.abstractmethod
    def stream_decoder(self) -> StreamDecoder:
        """A new causal decoder (:class:`StreamDecoder`), at the start of a motion."""

    def postprocess(self, frames: np.ndarray) -> np.ndarray:
        """Frames ``[n, D]`` → the target's valid range (the G1's joint limits): applied to decoded
        frames and to frames the core makes itself (the server's seam cross-fade). Default: as they are."""
        return frames
