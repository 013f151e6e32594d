"""Constrained, streaming generation: the token loop and the logits processors it applies.

After ``<SOM>`` only target-modality ids and ``<EOM>`` can be produced: the head is evaluated
for those rows only (one matrix slice, computed once), which both enforces the grammar and
saves work. Tokens are yielded as they are sampled; ``stream_frames`` decodes them through the
causal :class:`~uniact_fsq.autoencoder.ChunkedDecoder` every ``chunk`` tokens. The pipeline a
caller uses (a clip, frames, a token stream, whatever the condition) is
:mod:`uniact_core.generator.pipeline`.

Each step's logits go through a chain of small **logits processors**
(:meth:`Sampling.processors`), in order: classifier-free guidance (when ``guidance`` is set and
not 1), the minimum length, any ``constraints`` a caller adds, then temperature, top-k and top-p;
:func:`draw` samples the token. A processor is a callable ``(step, candidates) -> candidates``
(:class:`Step`, :class:`Candidates`): a new constraint is a new processor in
``Sampling(constraints=...)``, not an edit of the loop. The chain of the defaults is the fused
sampler it replaced, draw for draw (tests/test_pipeline.py).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import torch

from uniact_core.generator.condition_vectors import prompt_additions
from uniact_core.generator.model import MotionGenerator
from uniact_core.generator.sequences import HISTORY_TOKENS, aligned_feeds, cumulative_sizes
from uniact_core.vocabulary import SOM

MAX_GUIDANCE = 10.0  # a guidance weight beyond this only amplifies noise between the two rows


@dataclass
class Step:
    """Where the loop is when a processor runs."""

    index: int  # tokens sampled before this one from the current prompt
    min_tokens: int  # ``<EOM>`` is not allowed before this many
    eom: int  # position of ``<EOM>`` among the allowed rows (after the target codebook)


@dataclass
class Candidates:
    """The rows still in the draw.

    ``scores``: their logits; ``index``: their positions among the allowed rows (None: every
    allowed row, in order); ``ordered``: ``scores`` sorted descending; ``probs``: the draw's weights
    once a processor has computed them (zeros excluded), None otherwise — a processor that changes
    ``scores`` returns None there; ``unconditional``: the allowed rows' logits for the prompt with
    every condition emptied, while guidance has not used them yet."""

    scores: torch.Tensor
    index: torch.Tensor | None = None
    ordered: bool = False
    probs: torch.Tensor | None = None
    unconditional: torch.Tensor | None = None


class LogitsProcessor(Protocol):
    """One constraint on a step's logits. ``unconditional = True`` on the class asks the loop for
    the unconditional row as well (:class:`ClassifierFreeGuidance`)."""

    def __call__(self, step: Step, candidates: Candidates) -> Candidates: ...


@dataclass(frozen=True)
class ClassifierFreeGuidance:
    """``l_uncond + w * (l_cond - l_uncond)`` (Ho & Salimans): ``w > 1`` leans on the condition,
    ``w = 0`` ignores it. Runs first, on every allowed row."""

    weight: float
    unconditional = True  # the loop runs the prompt with its conditions emptied beside it

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        u = c.unconditional
        return Candidates(u + self.weight * (c.scores - u))


@dataclass(frozen=True)
class MinLength:
    """``<EOM>`` is impossible before ``step.min_tokens`` tokens (a timed condition fixes the length)."""

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        if step.index < step.min_tokens:
            if c.index is None:
                c.scores[step.eom] = -torch.inf
            else:
                c.scores[c.index == step.eom] = -torch.inf
            c.probs = None
        return c


@dataclass(frozen=True)
class Temperature:
    value: float

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        return Candidates(c.scores / self.value, c.index, c.ordered)


@dataclass(frozen=True)
class Greedy:
    """Only the highest score stays (temperature 0)."""

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        best = torch.argmax(c.scores).view(1)
        return Candidates(c.scores[best], best if c.index is None else c.index[best], True)


@dataclass(frozen=True)
class TopK:
    """The ``k`` highest scores, sorted (``k`` 0 or beyond the rows: all of them, sorted).

    Sorting only the top-k is what keeps the draw cheap: sorting all 15k motion rows per token
    cost 0.8 ms, a quarter of a decode step on the 2-core machine (issue 16)."""

    k: int

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        if self.k and self.k < c.scores.numel():
            values, order = torch.topk(c.scores, self.k)
        else:
            values, order = torch.sort(c.scores, descending=True)
        return Candidates(values, order if c.index is None else c.index[order], True)


@dataclass(frozen=True)
class TopP:
    """Nucleus: the smallest set of the best rows whose probability reaches ``p`` (as
    ``transformers`` does; after :class:`TopK`, among the top-k only)."""

    p: float

    def __call__(self, step: Step, c: Candidates) -> Candidates:
        if self.p >= 1.0:
            return c
        if not c.ordered:
            c = TopK(0)(step, c)
        probs = torch.softmax(c.scores, dim=-1)
        probs[torch.cumsum(probs, 0) - probs > self.p] = 0.0
        c.probs = probs
        return c


def draw(c: Candidates, rng: torch.Generator) -> int:
    """The sampled row (its position among the allowed rows): one candidate is taken as it is,
    otherwise one draw from ``c.probs`` (or the softmax of the scores)."""
    if c.scores.numel() == 1:
        return int(c.index[0]) if c.index is not None else 0
    probs = c.probs if c.probs is not None else torch.softmax(c.scores, dim=-1)
    pick = torch.multinomial(probs / probs.sum(), 1, generator=rng)
    return int(pick) if c.index is None else int(c.index[pick])


def guided(weight: float | None) -> bool:
    """Whether a guidance weight changes anything: None and 1 are the unguided loop, bit for bit."""
    return weight is not None and float(weight) != 1.0


def check_guidance(weight, what: str = "guidance") -> float | None:
    """A guidance weight as given by a user: None, or a finite number in [0, MAX_GUIDANCE]."""
    if weight is None:
        return None
    if isinstance(weight, bool) or not isinstance(weight, (int, float)) or not math.isfinite(weight) or not 0 <= weight <= MAX_GUIDANCE:
        from uniact_core.errors import UniactInputError

        raise UniactInputError(f"{what} must be a number in [0, {MAX_GUIDANCE:g}] (1: no guidance), got {weight!r}")
    return float(weight)


@dataclass
class Sampling:
    temperature: float = 0.8
    top_k: int = 50
    top_p: float = 0.95
    seed: int = 0
    #: classifier-free guidance weight; None or 1: none (the conditional row alone)
    guidance: float | None = None
    #: extra processors, applied after the minimum length and before the temperature
    constraints: tuple[LogitsProcessor, ...] = field(default_factory=tuple)

    def processors(self) -> list[LogitsProcessor]:
        """The chain one step's logits go through, in order."""
        chain: list[LogitsProcessor] = [ClassifierFreeGuidance(float(self.guidance))] if guided(self.guidance) else []
        chain.append(MinLength())
        chain.extend(self.constraints)
        if self.temperature <= 0:
            chain.append(Greedy())
        else:
            chain += [Temperature(self.temperature), TopK(self.top_k), TopP(self.top_p)]
        return chain


@dataclass
class Timing:
    first_token_s: float | None = None
    tokens: int = 0
    seconds: float = 0.0

    @property
    def tokens_per_s(self) -> float:
        return self.tokens / self.seconds if self.seconds else 0.0


def prompt_ids(generator: MotionGenerator, conditions: dict[str, np.ndarray], history: np.ndarray | None) -> np.ndarray:
    """Global ids of the prompt: wrapped conditions, ``<SOM>``, then the motion history."""
    vocab = generator.vocab
    target = generator.spec.target_modality
    for modality in conditions:
        generator.condition_tokenizer(modality)  # refuses modalities the model was never trained with
    parts = [vocab.wrap(m, vocab.to_global(m, conditions[m])) for m in sorted(conditions, key=lambda m: vocab.range_of(m).start)]
    parts.append(np.array([vocab.special(SOM)]))
    if history is not None and len(history):
        parts.append(vocab.to_global(target, np.asarray(history)[-HISTORY_TOKENS:]))
    return np.concatenate(parts).astype(np.int64)


def _cache_argument(lm) -> str:
    """transformers renamed ``past_key_values`` to ``cache`` (5.x); support both."""
    import inspect

    return "cache" if "cache" in inspect.signature(lm.model.forward).parameters else "past_key_values"


def _constrained_head(generator: MotionGenerator, lm) -> tuple[torch.Tensor, torch.Tensor, int]:
    """``(allowed rows, head [n_allowed, hidden], eom index)``, kept on the generator between calls.

    Slicing the 22k-row output matrix cost 5.2 ms per prompt on the 2-core machine, a third of the
    server's first motion token (issue 16). The key includes the weight's version counter, so a
    training step (in-place update) or a swapped model recomputes it.
    """
    weight = lm.get_output_embeddings().weight
    key = (id(lm), weight.data_ptr(), weight._version)
    cached = getattr(generator, "_constrained_head_cache", None)
    if cached is not None and cached[0] == key:
        return cached[1]
    rows = torch.from_numpy(generator.target_rows())
    with torch.inference_mode(False), torch.no_grad():  # plain tensors, usable outside inference_mode too
        allowed = torch.cat([rows, torch.tensor([generator.eom_row()])])
        head = weight.detach()[allowed].contiguous()
    value = (allowed, head, len(rows))
    generator._constrained_head_cache = (key, value)
    return value


def _hf_step(lm, capacity: int | None = None):
    """One forward step through ``transformers``: the last position's hidden state. Its dynamic
    cache by default; with ``capacity``, its ``StaticCache`` preallocated for that many positions."""
    cache_arg = _cache_argument(lm)
    past = None
    if capacity is not None:
        from transformers import StaticCache

        past = StaticCache(config=lm.config, max_cache_len=capacity)

    def step(ids: torch.Tensor, add: torch.Tensor | None = None) -> torch.Tensor:
        nonlocal past
        if add is None:
            out = lm.model(input_ids=ids[None], use_cache=True, **{cache_arg: past})
        else:  # condition vectors on the prompt's embeddings
            out = lm.model(inputs_embeds=(lm.model.embed_tokens(ids) + add)[None], use_cache=True, **{cache_arg: past})
        past = out.cache if hasattr(out, "cache") else out.past_key_values
        return out.last_hidden_state[0, -1]

    return step


BACKENDS = ("static", "hf", "hf-static")


def _guided_forward(generator: MotionGenerator, lm, backend: str, prompts: list[tuple[torch.Tensor, torch.Tensor | None]], extra: int):
    """The forward of several prompts side by side (guidance: the conditional one and the
    unconditional one), as ``step(ids) -> [rows, hidden]``: ``step(None)`` feeds the prompts
    (with their condition-vector additions), then each call one token, the same for every row.

    ``"static"``: one batch through the KV-cached decoder, the shorter prompts left-padded (their
    padding masked, and rotary positions only matter relative to each other, so a padded row
    computes what it would alone); the ``transformers`` backends: one cache per row."""
    from uniact_core.generator.kv_decode import static_model

    fast = static_model(generator, lm) if backend == "static" else None
    if fast is not None:
        width = max(len(ids) for ids, _ in prompts)
        rows = torch.zeros(len(prompts), width, dtype=torch.long)
        valid = torch.zeros(len(prompts), width + extra, dtype=torch.bool)
        adds = None
        for r, (ids, add) in enumerate(prompts):
            offset = width - len(ids)
            rows[r, offset:] = ids
            valid[r, offset:] = True
            if add is not None:
                adds = torch.zeros(len(prompts), width, add.shape[-1]) if adds is None else adds
                adds[r, offset:] = add
        cache = fast.new_cache(width + extra, rows=len(prompts))
        cache.valid = valid

        def step(ids: torch.Tensor | None) -> torch.Tensor:
            if ids is None:
                return fast.forward(rows, cache, adds)
            return fast.forward(ids.expand(len(prompts), -1), cache)

        return step
    capacity = (lambda ids: len(ids) + extra) if backend == "hf-static" else (lambda ids: None)
    steps = [_hf_step(lm, capacity(ids)) for ids, _ in prompts]

    def step_each(ids: torch.Tensor | None) -> torch.Tensor:
        if ids is None:
            return torch.stack([s(p, add) for s, (p, add) in zip(steps, prompts)])
        return torch.stack([s(ids) for s in steps])

    return step_each


def empty_conditions(conditions: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The unconditional prompt's conditions: every modality kept, its codes emptied (the
    condition dropout of training, ``GeneratorTraining.condition_dropout``)."""
    return {m: np.zeros(0, dtype=np.int64) for m in conditions}


@torch.inference_mode()
def generate_tokens(
    generator: MotionGenerator,
    conditions: dict[str, np.ndarray],
    history: np.ndarray | None = None,
    max_tokens: int = 180,
    min_tokens: int = 0,
    sampling: Sampling | None = None,
    timing: Timing | None = None,
    backend: str = "static",
    feeds: list[np.ndarray] | None = None,
) -> Iterator[int]:
    """Yield local target codes until ``<EOM>`` (not before ``min_tokens``) or ``max_tokens``.

    ``backend``: ``"static"`` runs the forward pass with :mod:`~uniact_core.generator.kv_decode`
    (a preallocated KV cache sized for the prompt and ``max_tokens``) where it reproduces the
    model exactly, else through ``transformers``; ``"hf"`` always through ``transformers`` (its
    dynamic cache), ``"hf-static"`` through ``transformers`` with its ``StaticCache``. The server
    uses ``"static"``: on the demo model its prefill and decode step take about half the time of
    either ``transformers`` cache (docs/STREAMING.md, deliverable 4).
    ``feeds`` (the aligned layout, :func:`~uniact_core.generator.sequences.aligned_feeds`): global
    condition ids fed right before target token ``j``; ``feeds[0]`` ends the prompt.

    Each step's logits go through ``sampling.processors()``; with guidance the prompt with its
    conditions emptied (:func:`empty_conditions`, same history) runs beside it, and every sampled
    token is fed to both."""
    from uniact_core.generator.kv_decode import static_model

    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    sampling = sampling or Sampling()
    processors = sampling.processors()
    unconditional = any(getattr(p, "unconditional", False) for p in processors)
    if unconditional and feeds:
        from uniact_core.errors import UniactInputError

        raise UniactInputError("guidance needs a generator with the prefix condition layout (this one interleaves timed codes)")
    lm = generator.base_lm().eval()
    rng = torch.Generator().manual_seed(sampling.seed)
    allowed, head, eom_index = _constrained_head(generator, lm)  # head: [n_allowed, hidden]
    feeds = [generator.id_map.to_rows(np.asarray(f, dtype=np.int64)) for f in feeds or []]
    prompt = prompt_ids(generator, conditions, history)
    ids = torch.from_numpy(np.concatenate([generator.id_map.to_rows(prompt), *feeds[:1]]).astype(np.int64))
    started = time.perf_counter()
    add = prompt_additions(generator, prompt, len(ids))
    extra = max_tokens + sum(len(f) for f in feeds[1 : max_tokens + 1])
    rows = None
    if unconditional:
        empty = prompt_ids(generator, empty_conditions(conditions), history)
        empty_ids = torch.from_numpy(generator.id_map.to_rows(empty).astype(np.int64))
        rows = _guided_forward(generator, lm, backend, [(ids, add), (empty_ids, prompt_additions(generator, empty, len(empty_ids)))], extra)
    else:
        fast = static_model(generator, lm) if backend == "static" else None
        if fast is not None:
            cache = fast.new_cache(len(ids) + extra)
            forward = lambda step_ids, add=None: fast.forward(step_ids, cache, add)
        elif backend == "hf-static":  # transformers' StaticCache, sized as the static backend's cache
            forward = _hf_step(lm, len(ids) + extra)
        else:
            forward = _hf_step(lm)
    here = Step(0, min_tokens, eom_index)
    for step in range(max_tokens):
        if rows is None:
            candidates = Candidates(torch.mv(head, forward(ids, add) if step == 0 else forward(ids)))
        else:  # [allowed, 2]: the conditional and the unconditional column, one matrix product (on the
            # 2-core machine faster than the single row's matrix-vector product, so guidance costs ~nothing here)
            logits = torch.mm(head, rows(None if step == 0 else ids).T)
            candidates = Candidates(logits[:, 0], unconditional=logits[:, 1])
        here.index = step
        for process in processors:
            candidates = process(here, candidates)
        choice = draw(candidates, rng)
        if timing is not None:
            if timing.first_token_s is None:
                timing.first_token_s = time.perf_counter() - started
            timing.tokens = step + 1
            timing.seconds = time.perf_counter() - started
        if choice == eom_index:
            return
        yield choice
        ids = allowed[choice : choice + 1]
        if step + 1 < len(feeds) and len(feeds[step + 1]):  # the codes of the next token's time go after it
            ids = torch.cat([ids, torch.from_numpy(feeds[step + 1].astype(np.int64))])


def generate_conditioned(
    generator: MotionGenerator,
    conditions: dict[str, np.ndarray],
    rates: dict[str, float | None],
    target_rate: float,
    history: np.ndarray | None = None,
    max_seconds: float | None = None,
    sampling: Sampling | None = None,
    timing: Timing | None = None,
) -> Iterator[int]:
    """Generation for any condition set, sliding the window over long music/trajectory conditions.

    Timed conditions (a rate) fix the motion's length: ``<EOM>`` is masked until it is covered.
    Windows after the first keep the last 10 motion tokens as history, so the motion is seamless.
    """
    sampling = sampling or Sampling()
    timed = {m: r for m, r in rates.items() if r is not None and m in conditions}
    window = generator.spec.window_seconds
    if not timed:
        limit = round((max_seconds or generator.spec.max_seconds) * target_rate)
        yield from generate_tokens(generator, conditions, history, limit, 0, sampling, timing)
        return
    duration = min(len(conditions[m]) / r for m, r in timed.items())
    if max_seconds:
        duration = min(duration, max_seconds)
    spec = generator.spec
    aligned = spec.condition_layout == "aligned"
    # aligned: a window's timed codes run lookahead past its end, as in training (sequences.py)
    ahead = spec.lookahead_seconds if aligned else 0.0
    produced: list[int] = list(history) if history is not None else []
    start = 0.0
    while start < duration - 1e-6:
        stop = min(duration, start + window)
        window_conditions = {
            m: (codes[round(start * timed[m]) : round((stop + ahead) * timed[m])] if m in timed else codes)
            for m, codes in conditions.items()
        }
        n = round((stop - start) * target_rate)
        hist = np.asarray(produced[-HISTORY_TOKENS:]) if produced else None
        feeds = None
        if aligned:
            feeds = aligned_feeds(generator.vocab, n, target_rate, window_conditions, rates, spec.lookahead_seconds,
                                  cumulative_sizes(generator.vocab, spec.cumulative))  # fmt: skip
            window_conditions = {m: c for m, c in window_conditions.items() if m not in timed}  # only in the feeds
        for token in generate_tokens(generator, window_conditions, hist, n, n, sampling, timing, feeds=feeds):
            produced.append(token)
            yield token
        start = stop
        sampling = dataclasses.replace(sampling, seed=sampling.seed + 1)


def stream_frames(tokens: Iterator[int], decoder, chunk: int = 2) -> Iterator[np.ndarray]:
    """Decode tokens as they arrive: ``decoder.push`` every ``chunk`` tokens (frames [n, D])."""
    pending: list[int] = []
    for token in tokens:
        pending.append(token)
        if len(pending) >= chunk:
            yield decoder.push(pending)
            pending = []
    if pending:
        yield decoder.push(pending)
