"""Sequence format (paper §3.3)::

    [<text> … </text>] [<music> … </music>] [<trajectory> … </trajectory>] [<motion> ref </motion>]
    <SOM> [history] motion … [<EOM>]

Every available condition in its own delimiters, then the target motion. The loss covers the
motion tokens and ``<EOM>`` only; ``history`` (the 10 motion tokens before a window, paper
§3.5) is context, not target. Music and trajectory conditions are cut in sliding windows aligned
with the matching motion window; ``<EOM>`` is a target only where the window reaches the end
of the clip, so long conditions continue seamlessly.

That ``prefix`` layout is the paper's and the shipped generator's. :func:`aligned_example` is an
``aligned`` layout for timed conditions (a token rate), used by a generator whose spec says
``condition_layout="aligned"`` (``uniact train generator --condition-layout aligned``)::

    [<text> … </text>] <SOM> [history] c c m m m c m m m c …

Each timed condition code is placed just before the first target token of its time, ``lookahead``
seconds early, so the code a motion token needs sits at the same short distance behind it in
every window, whatever the window's length or history; codes of ``cumulative`` modalities
(increments modulo the codebook, such as heading changes) are summed from the window's start, so
the code read next to a motion token says how far the path has turned since the window began
(docs/MODELS.md, "Trajectory conditioning").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from uniact_core.vocabulary import EOM, SOM, UnifiedVocabulary

HISTORY_TOKENS = 10
IGNORE = -100


@dataclass
class Example:
    input_ids: np.ndarray
    labels: np.ndarray


@dataclass
class ClipTokens:
    """One dataset clip, already tokenized (local codes per modality)."""

    target: np.ndarray  # local motion codes
    target_rate: float
    conditions: dict[str, np.ndarray] = field(default_factory=dict)  # modality → local codes
    rates: dict[str, float | None] = field(default_factory=dict)  # modality → tokens/s (None: text)
    texts: list[np.ndarray] = field(default_factory=list)  # several descriptions, local text ids


def token_rates(vocab: UnifiedVocabulary) -> dict[str, float | None]:
    """Every modality's tokens per second of its input (None: untimed, such as text): the one
    table training, generation and the server read (a timed condition fixes the motion's length)."""
    return {m: vocab.tokenizer(m).token_rate for m in vocab.modalities}


def build_example(
    vocab: UnifiedVocabulary,
    target_modality: str,
    target: np.ndarray,
    conditions: dict[str, np.ndarray],
    history: np.ndarray | None = None,
    end: bool = True,
) -> Example:
    """Global ids and labels of one example. ``conditions`` and ``target`` hold local codes."""
    parts, labels = [], []
    for modality in sorted(conditions, key=lambda m: vocab.range_of(m).start):
        ids = vocab.wrap(modality, vocab.to_global(modality, conditions[modality]))
        parts.append(ids)
        labels.append(np.full(len(ids), IGNORE))
    som = np.array([vocab.special(SOM)])
    parts.append(som)
    labels.append(np.array([IGNORE]))
    if history is not None and len(history):
        h = vocab.to_global(target_modality, history)
        parts.append(h)
        labels.append(np.full(len(h), IGNORE))
    t = vocab.to_global(target_modality, target)
    parts.append(t)
    labels.append(t)
    return _example(vocab, parts, labels, end)


def _example(vocab: UnifiedVocabulary, parts: list, labels: list, end: bool) -> Example:
    """Concatenate the pieces, with ``<EOM>`` as the last target where the clip ends."""
    if end:
        eom = np.array([vocab.special(EOM)])
        parts.append(eom)
        labels.append(eom)
    return Example(np.concatenate(parts).astype(np.int64), np.concatenate(labels).astype(np.int64))


def _window_starts(n_target: int, window_tokens: float, rng: np.random.Generator) -> tuple[int, list[int]]:
    """The window length in tokens and the sorted random starts (the whole clip when it fits)."""
    window = max(1, round(window_tokens))
    if n_target <= window:
        return window, [0]
    return window, sorted(rng.integers(0, n_target - window + 1, size=max(1, 2 * n_target // window)).tolist())


def drop_conditions(conditions: dict[str, np.ndarray], dropout: float, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Each condition replaced by an empty one (its delimiters, no codes) with probability
    ``dropout``, independently per modality: the unconditional prompts classifier-free guidance
    contrasts with (:func:`~uniact_core.generator.sampling.empty_conditions`). ``dropout`` 0 draws
    nothing from ``rng``, so a run without it is the run before it existed."""
    if not dropout:
        return conditions
    return {m: (np.zeros(0, dtype=np.int64) if rng.random() < dropout else c) for m, c in conditions.items()}


def window_examples(
    vocab: UnifiedVocabulary,
    target_modality: str,
    clip: ClipTokens,
    window_seconds: float,
    rng: np.random.Generator,
    text_dropout: float = 0.0,
    condition_dropout: float = 0.0,
) -> list[Example]:
    """Examples from one clip: whole clip if it fits the window, else random aligned windows
    (``condition_dropout``: :func:`drop_conditions`)."""
    n_target = len(clip.target)
    window, starts = _window_starts(n_target, window_seconds * clip.target_rate, rng)
    texts = clip.texts
    examples = []
    for start in starts:
        stop = min(n_target, start + window)
        t0, t1 = start / clip.target_rate, stop / clip.target_rate
        conditions = {}
        for modality, codes in clip.conditions.items():
            rate = clip.rates[modality]
            if rate is None:
                conditions[modality] = codes
            else:
                a, b = round(t0 * rate), round(t1 * rate)
                if b > a:
                    conditions[modality] = codes[a:b]
        if texts and rng.random() >= text_dropout:
            conditions[vocab.text_modality] = texts[int(rng.integers(len(texts)))]
        if not conditions:
            continue
        conditions = drop_conditions(conditions, condition_dropout, rng)
        history = clip.target[max(0, start - HISTORY_TOKENS) : start] if start > 0 else None
        examples.append(build_example(vocab, target_modality, clip.target[start:stop], conditions, history, end=stop == n_target))
    return examples


# -- the aligned layout (not the shipped generator's) ---------------------------------------------


def cumulative_codes(codes: np.ndarray, size: int) -> np.ndarray:
    """Increments modulo ``size`` (code ``c`` > size/2 means ``c - size``) summed from the first,
    modulo ``size``: heading changes become the heading relative to the start. A code ``c >= size``
    carries more than the increment (``c // size``, e.g. a speed bin), which stays as it is."""
    codes = np.asarray(codes, dtype=np.int64)
    step, rest = codes % size, codes // size
    signed = np.where(step > size // 2, step - size, step)
    return np.cumsum(signed) % size + rest * size


def aligned_placements(n_target: int, target_rate: float, timed: dict[str, tuple[np.ndarray, float]],
                       lookahead: float) -> list[list[tuple[str, int]]]:  # fmt: skip
    """``feeds[j]``: the (modality, code) pairs placed right before target token ``j``.

    Code ``i`` of a condition at ``rate`` covers ``[i / rate, (i + 1) / rate)``; it goes before the
    first target token at or after ``i / rate - lookahead``. Codes that would come after the last
    target token are not placed (they describe time beyond the window)."""
    feeds: list[list[tuple[str, int]]] = [[] for _ in range(n_target)]
    for modality in sorted(timed):
        codes, rate = timed[modality]
        for i, code in enumerate(np.asarray(codes).tolist()):
            j = max(0, math.ceil((i / rate - lookahead) * target_rate - 1e-9))
            if j < n_target:
                feeds[j].append((modality, int(code)))
    return feeds


def cumulative_sizes(vocab: UnifiedVocabulary, modalities: list[str] | None) -> dict[str, int]:
    """``cumulative`` for :func:`aligned_feeds`: each listed modality the vocabulary has → the size of
    its increments' cycle (its ``increment_cycle``; the codebook size by default). ``None`` lists
    every modality whose tokenizer declares an ``increment_cycle``."""
    if modalities is None:
        modalities = [m for m in vocab.modalities if vocab.tokenizer(m).increment_cycle is not None]
    return {m: int(vocab.tokenizer(m).increment_cycle or vocab.tokenizer(m).codebook_size)
            for m in modalities if m in vocab.modalities}  # fmt: skip


def aligned_feeds(vocab: UnifiedVocabulary, n_target: int, target_rate: float, conditions: dict[str, np.ndarray],
                  rates: dict[str, float | None], lookahead: float, cumulative: dict[str, int] | None = None) -> list[np.ndarray]:  # fmt: skip
    """``feeds[j]``: global ids of the timed condition codes that go right before target token ``j``
    (codes of ``cumulative`` modalities summed from the first). Training (:func:`aligned_example`)
    and generation (:func:`~uniact_core.generator.sampling.generate_conditioned`) both place codes
    through this one function, so a model meets them at generation exactly where it learned them."""
    cumulative = cumulative or {}
    timed = {m: (cumulative_codes(c, cumulative[m]) if m in cumulative else np.asarray(c), float(rates[m]))
             for m, c in conditions.items() if rates.get(m) is not None}  # fmt: skip
    placed = aligned_placements(n_target, target_rate, timed, lookahead)
    return [np.array([int(vocab.to_global(m, np.array([c]))[0]) for m, c in f], dtype=np.int64) for f in placed]


def aligned_example(
    vocab: UnifiedVocabulary,
    target_modality: str,
    target: np.ndarray,
    target_rate: float,
    conditions: dict[str, np.ndarray],
    rates: dict[str, float | None],
    history: np.ndarray | None = None,
    end: bool = True,
    lookahead: float = 1.0,
    cumulative: dict[str, int] | None = None,
) -> Example:
    """One example in the aligned layout (module docstring): untimed conditions (no rate) in the
    prefix, timed ones interleaved with the target; ``cumulative`` maps a timed modality to its
    codebook size when its codes are increments."""
    untimed = {m: c for m, c in conditions.items() if rates.get(m) is None}
    prefix = build_example(vocab, target_modality, np.zeros(0, dtype=np.int64), untimed, history, end=False)
    parts, labels = [prefix.input_ids], [prefix.labels]
    feeds = aligned_feeds(vocab, len(target), target_rate, conditions, rates, lookahead, cumulative)
    goal = vocab.to_global(target_modality, np.asarray(target))
    for j, token in enumerate(goal.tolist()):
        parts.append(feeds[j])
        labels.append(np.full(len(feeds[j]), IGNORE))
        parts.append(np.array([token]))
        labels.append(np.array([token]))
    return _example(vocab, parts, labels, end)


def aligned_window_examples(
    vocab: UnifiedVocabulary,
    target_modality: str,
    clip: ClipTokens,
    window_seconds: float,
    rng: np.random.Generator,
    text_dropout: float = 0.0,
    lookahead: float = 1.0,
    cumulative: dict[str, int] | None = None,
    condition_dropout: float = 0.0,
) -> list[Example]:
    """:func:`window_examples` in the aligned layout: the same windows and history; each timed
    condition is cut from the window's start up to ``lookahead`` seconds past its end."""
    n_target = len(clip.target)
    window, starts = _window_starts(n_target, window_seconds * clip.target_rate, rng)
    examples = []
    for start in starts:
        stop = min(n_target, start + window)
        t0, t1 = start / clip.target_rate, stop / clip.target_rate
        conditions = {}
        for modality, codes in clip.conditions.items():
            rate = clip.rates[modality]
            if rate is None:
                conditions[modality] = codes
            else:
                a, b = round(t0 * rate), min(len(codes), round((t1 + lookahead) * rate))
                if b > a:
                    conditions[modality] = codes[a:b]
        if clip.texts and rng.random() >= text_dropout:
            conditions[vocab.text_modality] = clip.texts[int(rng.integers(len(clip.texts)))]
        if not conditions:
            continue
        conditions = drop_conditions(conditions, condition_dropout, rng)
        history = clip.target[max(0, start - HISTORY_TOKENS) : start] if start > 0 else None
        examples.append(aligned_example(vocab, target_modality, clip.target[start:stop], clip.target_rate, conditions,
                                        clip.rates, history, stop == n_target, lookahead, cumulative))  # fmt: skip
    return examples
