"""Constrained, streaming generation.

After ``<SOM>`` only target-modality ids and ``<EOM>`` can be produced: the head is evaluated
for those rows only (one matrix slice, computed once), which both enforces the grammar and
saves work. Tokens are yielded as they are sampled; ``stream_frames`` decodes them through the
causal :class:`~uniact_fsq.autoencoder.ChunkedDecoder` every ``chunk`` tokens.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import torch

from uniact_core.generator.condition_vectors import prompt_additions
from uniact_core.generator.model import MotionGenerator
from uniact_core.generator.sequences import HISTORY_TOKENS, aligned_feeds, cumulative_sizes
from uniact_core.vocabulary import SOM


@dataclass
class Sampling:
    temperature: float = 0.8
    top_k: int = 50
    top_p: float = 0.95
    seed: int = 0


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


def _sample(logits: torch.Tensor, cfg: Sampling, rng: torch.Generator) -> int:
    """Top-k, then top-p (nucleus) sampling at ``cfg.temperature``, as ``transformers`` does.

    The nucleus is taken among the top-k values only (``topk`` returns them sorted): the rows
    outside them have probability 0 anyway, and sorting all 15k motion rows per token cost
    0.8 ms, a quarter of a decode step on the 2-core machine (issue 16)."""
    if cfg.temperature <= 0:
        return int(torch.argmax(logits))
    logits = logits / cfg.temperature
    if cfg.top_k and cfg.top_k < logits.numel():
        values, index = torch.topk(logits, cfg.top_k)
    else:
        values, index = torch.sort(logits, descending=True)
    probs = torch.softmax(values, dim=-1)
    if cfg.top_p < 1.0:
        cut = torch.cumsum(probs, 0) - probs > cfg.top_p
        probs[cut] = 0.0
    return int(index[torch.multinomial(probs / probs.sum(), 1, generator=rng)])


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
    condition ids fed right before target token ``j``; ``feeds[0]`` ends the prompt."""
    from uniact_core.generator.kv_decode import static_model

    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    sampling = sampling or Sampling()
    lm = generator.base_lm().eval()
    rng = torch.Generator().manual_seed(sampling.seed)
    allowed, head, eom_index = _constrained_head(generator, lm)  # head: [n_allowed, hidden]
    feeds = [generator.id_map.to_rows(np.asarray(f, dtype=np.int64)) for f in feeds or []]
    prompt = prompt_ids(generator, conditions, history)
    ids = torch.from_numpy(np.concatenate([generator.id_map.to_rows(prompt), *feeds[:1]]).astype(np.int64))
    started = time.perf_counter()
    add = prompt_additions(generator, prompt, len(ids))
    fast = static_model(generator, lm) if backend == "static" else None
    if fast is not None:
        cache = fast.new_cache(len(ids) + max_tokens + sum(len(f) for f in feeds[1 : max_tokens + 1]))
        forward = lambda step_ids, add=None: fast.forward(step_ids, cache, add)
    elif backend == "hf-static":  # transformers' StaticCache, sized as the static backend's cache
        forward = _hf_step(lm, len(ids) + max_tokens + sum(len(f) for f in feeds[1 : max_tokens + 1]))
    else:
        forward = _hf_step(lm)
    for step in range(max_tokens):
        logits = torch.mv(head, forward(ids, add) if step == 0 else forward(ids))
        if step < min_tokens:
            logits[eom_index] = -torch.inf
        choice = _sample(logits, sampling, rng)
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
