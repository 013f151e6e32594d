"""Verifier-guided decoding: at each chunk, N sampled continuations, decoded and scored, the best kept.

The search plugs into the one pipeline at its documented extension point
(:meth:`~uniact_core.generator.pipeline.Pipeline.next_chunk`): ``Pipeline.tokens(..., search=
Search(n, raws))`` returns a :class:`SearchTokens` instead of the plain token stream, and every
chunk is chosen like this:

1. the token loop's KV cache (:class:`~uniact_core.generator.kv_decode.KVCache`) is expanded to N
   rows (N copies of the state after the tokens chosen so far; with classifier-free guidance each
   of the two prompt rows is expanded, 2N rows);
2. the N rows sample the chunk side by side, one batched forward per token, each candidate with a
   random generator of its own (seeded from the sampling seed, the window, the chunk and the
   candidate), through the same logits processors as plain sampling;
3. each candidate is decoded from the stream decoder's state (:func:`decode_candidates`: in one
   batch where the decoder has ``push_candidates``, else ``restore()`` between pushes) and scored
   on the chunk's window ``[t0, t1)`` by the verifier of each condition's modality
   (``registry.verifier(modality)``, given the raw condition the tokenizer encoded), weighted per
   modality (default 1); modalities without a verifier are not scored;
4. the best candidate (the first one on a tie) is kept: the cache keeps its row, the decoder is
   left at the state after it, and its frames, already decoded, are the chunk's (nothing is
   decoded twice).

The core names no modality here: a third-party modality gets search by registering a verifier
(``register_verifiers``, docs/plugins/hooks.md). ``n = 1`` (or an instruction none of whose
modalities has a verifier) is plain sampling, bit for bit: the pipeline does not enter the search.
The search runs on the lean static forward (kv_decode); a model it cannot run exactly is refused.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip

MAX_SEARCH = 64  # candidates per chunk; beyond this a chunk costs more than it can buy
MAX_HORIZON_S = 10.0  # longer than a training window: the look ahead would cross prompts


def check_search(n, what: str = "search") -> int:
    """A number of candidates as a user gives it: a whole number in [1, MAX_SEARCH] (1: no search)."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 1 <= int(n) <= MAX_SEARCH:
        raise UniactInputError(f"{what} must be a whole number in [1, {MAX_SEARCH}] (1: no search), got {n!r}")
    return int(n)


def check_horizon(seconds, what: str = "search horizon") -> float:
    """A search horizon as a user gives it: seconds in [0, MAX_HORIZON_S] (0: one chunk)."""
    if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or not 0.0 <= seconds <= MAX_HORIZON_S:
        raise UniactInputError(f"{what} must be in [0, {MAX_HORIZON_S:g}] s (0: one chunk), got {seconds!r}")
    return float(seconds)


@dataclass
class Search:
    """``n`` candidates per chunk, scored by the verifiers of ``raws``' modalities (modality → the raw
    condition, as its tokenizer's ``encode`` takes it), ``weights`` per modality (default 1);
    ``registry``: where verifiers are looked up (default: the loaded plugins)."""

    n: int
    raws: dict[str, Any]
    weights: dict[str, float] = field(default_factory=dict)
    registry: Any = None
    # seconds of motion each decision samples, scores and keeps (0: one chunk): a longer look ahead
    # judges whole steps of a gait rather than a few frames of one, at the price of a later first chunk
    horizon: float = 0.0

    def __post_init__(self) -> None:
        self.horizon = check_horizon(self.horizon)

    def verifiers(self) -> dict[str, Any]:
        """Modality → its verifier, for the conditions that have one and a non-zero weight."""
        if self.registry is None:
            from uniact_core.plugins import get_registry

            self.registry = get_registry()
        found = {}
        for modality in self.raws:
            verifier = self.registry.verifier(modality)
            if verifier is not None and self.weights.get(modality, 1.0) != 0:
                found[modality] = verifier
        return found

    def active(self) -> bool:
        """Whether it changes anything: more than one candidate, and something to score them with."""
        return self.n > 1 and bool(self.verifiers())


def _candidate_rng(seed: int, window: int, chunk: int, candidate: int) -> torch.Generator:
    state = np.random.SeedSequence([int(seed) % 2**63, window, chunk, candidate]).generate_state(2, dtype=np.uint64)
    return torch.Generator().manual_seed(int(state[0] >> np.uint64(1)))


class _Window:
    """One prompt of the token loop (one training window of a timed condition) with a forkable cache."""

    def __init__(self, generator, conditions, history, max_tokens: int, min_tokens: int, sampling, feeds, n: int):
        from uniact_core.generator.condition_vectors import prompt_additions
        from uniact_core.generator.kv_decode import static_model
        from uniact_core.generator.sampling import Step, _constrained_head, empty_conditions, prompt_ids

        lm = generator.base_lm().eval()
        self.fast = static_model(generator, lm)
        if self.fast is None:
            from uniact_core.generator.kv_decode import supported

            raise UniactInputError(
                f"search needs the static forward, which does not run this model exactly ({supported(lm)})"
            )
        self.processors = sampling.processors()
        self.guided = any(getattr(p, "unconditional", False) for p in self.processors)
        if self.guided and feeds:
            raise UniactInputError(
                "guidance needs a generator with the prefix condition layout (this one interleaves timed codes)"
            )
        self.allowed, self.head, eom = _constrained_head(generator, lm)
        self.feeds = [
            torch.from_numpy(generator.id_map.to_rows(np.asarray(f, dtype=np.int64)).astype(np.int64))
            for f in feeds or []
        ]
        self.max_tokens, self.n = max_tokens, n
        self.step_info = Step(0, min_tokens, eom)
        prompt = prompt_ids(generator, conditions, history)
        ids = torch.from_numpy(
            np.concatenate([generator.id_map.to_rows(prompt), *[f.numpy() for f in self.feeds[:1]]]).astype(np.int64)
        )
        prompts = [(ids, prompt_additions(generator, prompt, len(ids)))]
        if self.guided:
            empty = prompt_ids(generator, empty_conditions(conditions), history)
            empty_ids = torch.from_numpy(generator.id_map.to_rows(empty).astype(np.int64))
            prompts.append((empty_ids, prompt_additions(generator, empty, len(empty_ids))))
        extra = max_tokens + sum(len(f) for f in self.feeds[1 : max_tokens + 1])
        width = max(len(p) for p, _ in prompts)
        rows = torch.zeros(len(prompts), width, dtype=torch.long)
        valid = torch.zeros(len(prompts), width + extra, dtype=torch.bool)
        adds = None
        for r, (p, add) in enumerate(prompts):
            offset = width - len(p)
            rows[r, offset:], valid[r, offset:] = p, True
            if add is not None:
                adds = torch.zeros(len(prompts), width, add.shape[-1]) if adds is None else adds
                adds[r, offset:] = add
        self.cache = self.fast.new_cache(width + extra, rows=len(prompts))
        self.cache.valid = valid if len(prompts) > 1 else None
        self.hidden = self.fast.forward(rows, self.cache, adds)  # [prompts, hidden]
        self.prompts = len(prompts)
        self.step = 0  # tokens chosen in this window
        self.ended = False

    def sample(self, length: int, rngs: list[torch.Generator]) -> list[list[int]]:
        """``len(rngs)`` candidate continuations of up to ``length`` tokens from the current state (a
        candidate that samples ``<EOM>`` stops there); the cache is left holding all of them."""
        from uniact_core.generator.sampling import Candidates, draw

        n, p = len(rngs), self.prompts
        rows = torch.arange(p).repeat_interleave(n)  # [prompt 0 × n, prompt 1 × n]
        cache = self.cache
        cache.k, cache.v = cache.k[:, rows], cache.v[:, rows]
        if cache.valid is not None:
            cache.valid = cache.valid[rows]
        hidden = self.hidden[rows]
        out: list[list[int]] = [[] for _ in range(n)]
        done = [False] * n
        length = min(length, self.max_tokens - self.step)
        for j in range(length):
            logits = hidden @ self.head.T  # [p · n, allowed]
            self.step_info.index = self.step + j
            choices = []
            for c in range(n):
                candidates = Candidates(logits[c], unconditional=logits[n + c] if self.guided else None)
                for process in self.processors:
                    candidates = process(self.step_info, candidates)
                choice = draw(candidates, rngs[c])
                if not done[c]:
                    if choice == self.step_info.eom:
                        done[c] = True
                    else:
                        out[c].append(choice)
                choices.append(choice if not done[c] else 0)  # an ended row is fed a stand-in, never read
            if j + 1 == length or all(done):
                break  # the last token is fed once the chunk is chosen
            hidden = self._feed(torch.tensor(choices), self.step + j + 1, n)
        self._pending = n
        return out

    def _feed(self, choices: torch.Tensor, position: int, n: int) -> torch.Tensor:
        ids = self.allowed[choices][:, None]  # [n, 1]
        if position < len(self.feeds) and len(self.feeds[position]):
            ids = torch.cat([ids, self.feeds[position].expand(n, -1)], dim=1)
        return self.fast.forward(ids.repeat(self.prompts, 1), self.cache)  # rows: [prompt 0 × n, prompt 1 × n]

    def keep(self, best: int, tokens: list[int], ended: bool) -> None:
        """Continue from candidate ``best`` (its ``tokens``; ``ended``: it sampled ``<EOM>``)."""
        n = self._pending
        sel = torch.arange(self.prompts) * n + best
        cache = self.cache
        # every row fed the same number of tokens; the chosen row's history is what stays
        cache.k, cache.v = cache.k[:, sel], cache.v[:, sel]
        if cache.valid is not None:
            cache.valid = cache.valid[sel]
        self.step += len(tokens)
        self.ended = ended or self.step >= self.max_tokens
        if self.ended:
            return
        # the cache holds the chunk but its last token (sampled, not yet fed): feed it to the kept rows
        ids = self.allowed[torch.tensor(tokens[-1:])][:, None].expand(self.prompts, -1)
        if self.step < len(self.feeds) and len(self.feeds[self.step]):
            ids = torch.cat([ids, self.feeds[self.step].expand(self.prompts, -1)], dim=1)
        self.hidden = self.fast.forward(ids, cache)


class SearchTokens(Iterator[int]):
    """The tokens a search chooses: chunk by chunk with their frames through :meth:`next_chunk`
    (the pipeline and the server, with their decoder), or one by one as a plain token iterator
    (candidates are then scored through a decoder of the search's own, from the stream's start)."""

    def __init__(self, pipeline, conditions: dict[str, np.ndarray], search: Search, history=None, seconds=None,
                 min_seconds: float = 0.0, sampling=None, timing=None):  # fmt: skip
        from uniact_core.generator.sampling import Sampling

        self.pipeline, self.search = pipeline, search
        self.verifiers = search.verifiers()
        self.weights = {m: float(search.weights.get(m, 1.0)) for m in self.verifiers}
        self.sampling = sampling or Sampling()
        self.timing = timing
        self.fps = float(pipeline.target.feature_fps)
        self.frames: list[np.ndarray] = []  # the chosen frames since time 0 (this stream's start)
        self.n_frames = 0
        self.windows = self._windows(conditions, history, seconds, min_seconds)
        self.window: _Window | None = None
        self.window_index = -1
        self.chunk_index = 0
        self.produced: list[int] = list(history) if history is not None else []
        self._own_decoder = None
        self._queue: list[int] = []
        self._started = None
        self.chosen: list[int] = []  # the winning candidate of each chunk (reports, tests)
        self.decode_s = 0.0  # seconds the last chunk's candidates took to decode (the server's timing)
        self.closed = False

    # -- the windows of plain sampling (generate_tokens / generate_conditioned), one prompt each ----
    def _windows(self, conditions, history, seconds, min_seconds):
        from uniact_core.generator.sequences import HISTORY_TOKENS, aligned_feeds, cumulative_sizes

        p, generator = self.pipeline, self.pipeline.generator
        rates = p.rates
        timed = {m: r for m, r in rates.items() if r is not None and m in conditions}
        if not timed:
            n = max(1, round((seconds or generator.spec.max_seconds) * p.token_rate))
            yield conditions, history, n, round(min_seconds * p.token_rate), None
            return
        spec = generator.spec
        window = spec.window_seconds
        duration = min(len(conditions[m]) / r for m, r in timed.items())
        if seconds:
            duration = min(duration, seconds)
        aligned = spec.condition_layout == "aligned"
        ahead = spec.lookahead_seconds if aligned else 0.0
        start = 0.0
        while start < duration - 1e-6:
            stop = min(duration, start + window)
            wc = {
                m: (c[round(start * timed[m]) : round((stop + ahead) * timed[m])] if m in timed else c)
                for m, c in conditions.items()
            }
            n = round((stop - start) * p.token_rate)
            hist = np.asarray(self.produced[-HISTORY_TOKENS:]) if self.produced else None
            feeds = None
            if aligned:
                feeds = aligned_feeds(generator.vocab, n, p.token_rate, wc, rates, spec.lookahead_seconds,
                                      cumulative_sizes(generator.vocab, spec.cumulative))  # fmt: skip
                wc = {m: c for m, c in wc.items() if m not in timed}
            yield wc, hist, n, n, feeds
            start = stop

    def _next_window(self) -> bool:
        import time

        if self._started is None:
            self._started = time.perf_counter()
        for wc, hist, n, min_n, feeds in self.windows:
            self.window_index += 1
            self.chunk_index = 0
            self.window = _Window(self.pipeline.generator, wc, hist, n, min_n, self.sampling, feeds, self.search.n)
            return True
        self.window = None
        return False

    def scores(self, candidates: list[np.ndarray], t0: float, t1: float) -> np.ndarray:
        """The weighted verifier score of each candidate's frames ``[n, D]`` (after the chosen ones)."""
        before = np.concatenate(self.frames) if self.frames else None
        motions = [
            MotionClip(frames if before is None else np.concatenate([before, frames]), self.fps)
            for frames in candidates
        ]
        total = np.zeros(len(candidates))
        for modality, verifier in self.verifiers.items():
            total += self.weights[modality] * np.asarray(
                verifier.scores(self.search.raws[modality], motions, t0, t1), dtype=float
            )
        return total

    def next_chunk(self, decoder, size: int) -> tuple[list[int], np.ndarray | None]:
        """The chosen next chunk of up to ``size`` tokens, or of the search's horizon when that is
        longer, and its frames (empty, None: the motion ended); ``decoder`` is left after the chunk."""
        import time

        if self.closed:
            return [], None
        while self.window is None or self.window.ended:
            if not self._next_window():
                return [], None
        w = self.window
        rngs = [
            _candidate_rng(self.sampling.seed + self.window_index, self.window_index, self.chunk_index, c)
            for c in range(self.search.n)
        ]
        size = max(size, round(self.search.horizon * self.pipeline.token_rate))
        full = min(size, w.max_tokens - w.step)
        candidates = w.sample(size, rngs)
        self.chunk_index += 1
        decoded: list[np.ndarray | None] = [None] * len(candidates)
        states: list[Any] = [None] * len(candidates)
        scores = np.full(len(candidates), -np.inf)
        t0 = self.n_frames / self.fps
        lengths = sorted({len(c) for c in candidates if c})
        self.decode_s = 0.0
        for length in lengths:  # an early <EOM> makes a shorter window: one batch and window per length
            group = [i for i, c in enumerate(candidates) if len(c) == length]
            decoding = time.perf_counter()
            frames, after = decode_candidates(decoder, [candidates[i] for i in group])
            self.decode_s += time.perf_counter() - decoding
            for i, f, a in zip(group, frames, after):
                decoded[i], states[i] = f, a
            scores[group] = self.scores(frames, t0, (self.n_frames + len(frames[0])) / self.fps)
        empty = [i for i, f in enumerate(decoded) if f is None]
        if empty and self.n_frames:  # ending the motion here scores what it ends with: its last chunk
            longest = max((len(f) for f in decoded if f is not None), default=self.n_frames)
            span = min(self.n_frames, longest)
            clip = MotionClip(np.concatenate(self.frames), self.fps)
            t0, t1 = (self.n_frames - span) / self.fps, self.n_frames / self.fps
            scores[empty] = sum(
                self.weights[m] * v.score(self.search.raws[m], clip, t0, t1) for m, v in self.verifiers.items()
            )
        best = int(np.argmax(scores)) if np.isfinite(scores).any() else 0
        tokens = candidates[best]
        ended = len(tokens) < full  # it sampled <EOM>
        self.chosen.append(best)
        w.keep(best, tokens, ended)
        if decoded[best] is not None:
            decoder.restore(states[best])
            self.frames.append(decoded[best])
            self.n_frames += len(decoded[best])
        self.produced.extend(tokens)
        if self.timing is not None:
            if self.timing.first_token_s is None:
                self.timing.first_token_s = time.perf_counter() - self._started
            self.timing.tokens += len(tokens) + ended
            self.timing.seconds = time.perf_counter() - self._started
        if ended:
            self.closed = True  # <EOM>: the motion ends after these tokens
        return tokens, decoded[best]

    # -- as a plain token iterator (the server decodes the tokens itself) -------------------------
    def __next__(self) -> int:
        if not self._queue:
            if self._own_decoder is None:
                self._own_decoder = self.pipeline.target.stream_decoder()
            chunk, _ = self.next_chunk(self._own_decoder, self.pipeline.chunk)
            if not chunk:
                raise StopIteration
            self._queue = list(chunk)
        return self._queue.pop(0)

    def close(self) -> None:
        self.closed = True
        self.window = None


def decode_candidates(decoder, chunks: list[list[int]]) -> tuple[list[np.ndarray], list[Any]]:
    """Each of the equal-length ``chunks`` decoded as the next chunk from ``decoder``'s current
    state, and the state after it; the decoder is left as it was. A decoder with the optional
    ``push_candidates`` (:class:`~uniact_core.target.StreamDecoder`) decodes them in one batch, any
    other one after another."""
    batch = getattr(decoder, "push_candidates", None)
    if batch is not None:
        frames, states = batch(chunks)
        return list(frames), list(states)
    start = decoder.state()
    frames, states = [], []
    for chunk in chunks:
        decoder.restore(start)
        frames.append(decoder.push(chunk))
        states.append(decoder.state())
    decoder.restore(start)
    return frames, states


def weights_of(items: list[str] | None, what: str = "a search weight") -> dict[str, float]:
    """``MODALITY=W`` items → weights (a finite number >= 0 each); ``what`` names them in errors."""
    weights: dict[str, float] = {}
    for item in items or []:
        modality, sep, value = item.partition("=")
        try:
            weight = float(value)
        except ValueError:
            weight = math.nan
        if not sep or not modality or not math.isfinite(weight) or weight < 0:
            raise UniactInputError(f"{what} is MODALITY=W with W a number >= 0, got {item!r}")
        weights[modality] = weight
    return weights
