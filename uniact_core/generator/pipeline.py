"""The one generation pipeline: conditions → motion tokens → frames → a :class:`MotionClip`.

``uniact generate`` (:func:`generate`), ``uniact eval generation`` (:func:`generate`) and the
streaming server (:func:`token_stream`, decoded by the session with rewinds and seams of its own)
all generate through here, so a condition set is turned into motion one way everywhere:

* :func:`token_stream` — local target codes as they are sampled. Timed conditions (a token rate:
  music, trajectory) fix the motion's length and slide the training window over long conditions
  (:func:`~uniact_core.generator.sampling.generate_conditioned`); untimed ones (text) run for
  ``seconds`` (default: the model's ``max_seconds``), ``<EOM>`` allowed after ``min_seconds``.
* :func:`stream` — decoded frames, ``chunk`` tokens at a time, through the target's causal
  streaming decoder (:meth:`Pipeline.next_chunk`: the extension point below).
* :func:`generate` — the whole motion as one clip; :class:`EmptyMotionError` when the model ends
  it before the first frame.

Sampling (temperature, top-k, top-p, the minimum length, classifier-free guidance, any caller's
constraint) is a chain of logits processors (:class:`~uniact_core.generator.sampling.Sampling`);
nothing here or in a caller edits the token loop to add one.

**Extension point: choosing among continuations.** :meth:`Pipeline.next_chunk` produces each
chunk of tokens the decoder turns into frames; by default it takes the next ``chunk`` tokens of
the one sampled stream. A search over continuations (e.g. verifier-guided decoding, issue 32)
overrides it: sample N candidate chunks from the same state (the token loop's KV cache holds
several rows side by side, :class:`~uniact_core.generator.kv_decode.KVCache`, as guidance uses
it), decode them from the decoder's state, score the frames and return the chosen chunk with
its frames, the decoder left after it. Everything after it (the clip, the server's stream) is
unchanged.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterator
from typing import Any

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.generator.sampling import Sampling, Timing, generate_conditioned, generate_tokens
from uniact_core.generator.sequences import token_rates
from uniact_core.motion import MotionClip

__all__ = ["EmptyMotionError", "Pipeline", "generate", "stream", "token_rates", "token_stream"]


class EmptyMotionError(UniactInputError):
    """The model ended the motion (``<EOM>``) before producing any frame."""


class Pipeline:
    """A generator's pipeline: its target tokenizer, token rates and defaults, read once."""

    def __init__(self, generator, chunk: int = 2):
        self.generator = generator
        self.vocab = generator.vocab
        self.target = self.vocab.tokenizer(generator.spec.target_modality)
        self.rates = token_rates(self.vocab)
        self.token_rate = float(self.target.token_rate)
        self.chunk = int(chunk)

    def timed(self, conditions: dict[str, Any]) -> list[str]:
        """The conditions with a token rate: they fix the motion's length."""
        return [m for m in conditions if self.rates.get(m) is not None]

    def tokens(
        self,
        conditions: dict[str, np.ndarray],
        history: np.ndarray | None = None,
        seconds: float | None = None,
        min_seconds: float = 0.0,
        sampling: Sampling | None = None,
        timing: Timing | None = None,
        search=None,
    ) -> Iterator[int]:
        """Local target codes for ``conditions`` (local codes per modality), after ``history``.
        ``search``: a :class:`~uniact_core.generator.search.Search` (verifier-guided decoding);
        one that changes nothing (one candidate, no verifier) is plain sampling, bit for bit.
        A ``sampling`` without a guidance weight takes the generator's measured default for the
        conditions given (``GeneratorSpec.default_guidance``, per modality, the largest of those
        present; none for a model that records none)."""
        sampling = sampling or Sampling()
        defaults = [w for m, w in self.generator.spec.default_guidance.items() if m in conditions]
        if sampling.guidance is None and defaults:
            sampling = dataclasses.replace(sampling, guidance=max(defaults))
        if search is not None and search.active():
            from uniact_core.generator.search import SearchTokens

            return SearchTokens(self, conditions, search, history, seconds, min_seconds, sampling, timing)
        if self.timed(conditions):
            return generate_conditioned(self.generator, conditions, self.rates, self.token_rate, history, seconds, sampling, timing)
        n = max(1, round((seconds or self.generator.spec.max_seconds) * self.token_rate))
        return generate_tokens(self.generator, conditions, history, n, round(min_seconds * self.token_rate), sampling, timing)

    def next_chunk(self, tokens: Iterator[int], decoder) -> tuple[list[int], np.ndarray | None]:
        """The next chunk of codes and its frames ``[n, D]`` (``[]``, None: the motion ended), with
        ``decoder`` (the stream's, at the state the chunk continues from) left after it. The
        extension point for a search over continuations (module docstring)."""
        if hasattr(tokens, "next_chunk"):  # a search chooses among continuations (search.py)
            return tokens.next_chunk(decoder, self.chunk)
        codes = list(itertools.islice(tokens, self.chunk))
        return codes, decoder.push(codes) if codes else None

    def stream(self, conditions: dict[str, np.ndarray], decoder=None, **options) -> Iterator[np.ndarray]:
        """Frames ``[n, D]`` as each chunk is decoded (``options``: those of :meth:`tokens`)."""
        decoder = decoder if decoder is not None else self.target.stream_decoder()
        tokens = self.tokens(conditions, **options)
        try:
            while True:
                codes, frames = self.next_chunk(tokens, decoder)
                if not codes:
                    break
                yield frames
        finally:
            tokens.close()

    def generate(self, conditions: dict[str, np.ndarray], **options) -> MotionClip:
        """The whole motion, at the target's frame rate."""
        frames = list(self.stream(conditions, **options))
        if not frames:
            raise EmptyMotionError("the model ended the motion before producing any frame; try another --seed")
        return MotionClip(np.concatenate(frames), self.target.feature_fps, meta={"conditions": sorted(conditions)})


def token_stream(generator, conditions: dict[str, np.ndarray], **options) -> Iterator[int]:
    """:meth:`Pipeline.tokens` of ``generator``."""
    return Pipeline(generator).tokens(conditions, **options)


def stream(generator, conditions: dict[str, np.ndarray], chunk: int = 2, **options) -> Iterator[np.ndarray]:
    """:meth:`Pipeline.stream` of ``generator``, ``chunk`` tokens per decoder push."""
    return Pipeline(generator, chunk).stream(conditions, **options)


def generate(generator, conditions: dict[str, np.ndarray], chunk: int = 2, **options) -> MotionClip:
    """:meth:`Pipeline.generate` of ``generator``, ``chunk`` tokens per decoder push."""
    return Pipeline(generator, chunk).generate(conditions, **options)
