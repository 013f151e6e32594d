"""Sequence format (paper §3.3)::

    [<text> … </text>] [<music> … </music>] [<trajectory> … </trajectory>] [<motion> ref </motion>]
    <SOM> [history] motion … [<EOM>]

Every available condition in its own delimiters, then the target motion. The loss covers the
motion tokens and ``<EOM>`` only; ``history`` (the 10 motion tokens before a window, paper
§3.5) is context, not target. Music and trajectory conditions are cut in sliding windows aligned
with the matching motion window; ``<EOM>`` is a target only where the window reaches the end
of the clip, so long conditions continue seamlessly.
"""

from __future__ import annotations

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
    if end:
        eom = np.array([vocab.special(EOM)])
        parts.append(eom)
        labels.append(eom)
    return Example(np.concatenate(parts).astype(np.int64), np.concatenate(labels).astype(np.int64))


def window_examples(
    vocab: UnifiedVocabulary,
    target_modality: str,
    clip: ClipTokens,
    window_seconds: float,
    rng: np.random.Generator,
    text_dropout: float = 0.0,
) -> list[Example]:
    """Examples from one clip: whole clip if it fits the window, else random aligned windows."""
    n_target = len(clip.target)
    window = max(1, round(window_seconds * clip.target_rate))
    texts = clip.texts
    examples = []
    starts = [0] if n_target <= window else sorted(rng.integers(0, n_target - window + 1, size=max(1, 2 * n_target // window)).tolist())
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
            conditions["text"] = texts[int(rng.integers(len(texts)))]
        if not conditions:
            continue
        history = clip.target[max(0, start - HISTORY_TOKENS) : start] if start > 0 else None
        examples.append(build_example(vocab, target_modality, clip.target[start:stop], conditions, history, end=stop == n_target))
    return examples
