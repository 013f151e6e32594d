"""One id space for every modality (paper §3.3, Table A1).

The allocator merges the text vocabulary, the special tokens and every registered codebook:

``substitute`` (the paper's): ``<SOM>``, ``<EOM>`` and the codebooks replace the least frequent
(highest) text ids, so the id space keeps the text vocabulary's size. With Qwen2.5 (151,643
ranks) and motion 15,360 / music 6,144 / trajectory 60 this is exactly Table A1.

``append``: the same block goes after the text vocabulary and its special tokens (for resizing
a pretrained embedding without giving up any text id).

Both are promises about a *fresh* allocation (``uniact vocab``, training a new model). A trained
checkpoint pins the layout it was trained with (:func:`pinned_vocabulary`): its ids never move
when plugins are installed or removed, modalities installed later get ids after its ranges, and
only a missing or changed tokenizer the model needs is an error.

Delimiters (``<text>``, ``</text>``, ``<music>``, ...) go in the special-token region after the
text model's own special tokens, as Qwen's special tokens do. Codebook order is
``(tokenizer.order, name)``, never plugin call order.
"""

from __future__ import annotations

import bisect
import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any, Literal

import numpy as np

from uniact_core.errors import UniactInputError, VocabularyError
from uniact_core.tokenizer import ModalityTokenizer, TextTokenizer

log = logging.getLogger(__name__)

Mode = Literal["substitute", "append"]
LAYOUT_FORMAT = 1
SOM, EOM = "<SOM>", "<EOM>"


def begin_token(modality: str) -> str:
    return f"<{modality}>"


def end_token(modality: str) -> str:
    return f"</{modality}>"


@dataclass(frozen=True)
class Range:
    name: str
    kind: Literal["text", "text_special", "special", "codebook", "delimiter"]
    start: int
    size: int
    distribution: str | None = None
    version: str | None = None

    @property
    def stop(self) -> int:
        return self.start + self.size


class UnifiedVocabulary:
    """Maps local codes of each modality to global ids and back."""

    def __init__(self, mode: Mode, ranges: Sequence[Range], tokenizers: dict[str, ModalityTokenizer] | None = None,
                 unavailable: dict[str, str] | None = None):  # fmt: skip
        """``unavailable`` maps a modality whose ids are reserved but cannot be used (a pinned layout's
        modality whose plugin is gone or changed) to the reason, given when it is asked for."""
        self.mode = mode
        self.ranges = sorted(ranges, key=lambda r: r.start)
        self.tokenizers = dict(tokenizers or {})
        self.unavailable = dict(unavailable or {})
        for a, b in zip(self.ranges, self.ranges[1:]):
            if b.start < a.stop:
                raise VocabularyError(
                    f"ranges overlap: {a.name} [{a.start}, {a.stop - 1}] and {b.name} [{b.start}, {b.stop - 1}]"
                )
        names = [r.name for r in self.ranges]
        if len(set(names)) != len(names):
            raise VocabularyError(f"duplicate range names in layout: {sorted(n for n in names if names.count(n) > 1)}")
        self._by_name = {r.name: r for r in self.ranges}
        self._starts = [r.start for r in self.ranges]

    # -- lookups -------------------------------------------------------------------------------
    @property
    def size(self) -> int:
        """Number of ids a model's embedding needs (largest id + 1)."""
        return max(r.stop for r in self.ranges)

    def range_of(self, modality: str) -> range:
        entry = self._by_name.get(modality)
        if entry is None or entry.kind not in ("text", "codebook"):
            raise VocabularyError(f"no modality {modality!r} in the vocabulary; have {', '.join(self.modalities)}")
        return range(entry.start, entry.stop)

    @property
    def modalities(self) -> list[str]:
        """Modalities that can be used (their ids and a tokenizer); reserved ones are left out."""
        return [r.name for r in self.ranges if r.kind in ("text", "codebook") and r.name not in self.unavailable]

    @property
    def text_modality(self) -> str:
        """The name of the text vocabulary's range, whatever the text plugin calls it."""
        return next(r.name for r in self.ranges if r.kind == "text")

    @property
    def target_modality(self) -> str:
        """The usable modality that is a :class:`~uniact_core.target.MotionTarget` (what a new
        generator on this vocabulary decodes into); an error unless exactly one is."""
        from uniact_core.target import MotionTarget

        targets = [m for m in self.modalities if isinstance(self.tokenizers.get(m), MotionTarget)]
        if len(targets) != 1:
            raise VocabularyError(f"exactly one motion target (a uniact_core.target.MotionTarget) is needed in the "
                                  f"vocabulary, found {', '.join(targets) or 'none'}")  # fmt: skip
        return targets[0]

    @property
    def conditions(self) -> list[str]:
        """Usable modalities with a delimiter pair, i.e. that can condition generation."""
        delimited = {r.name for r in self.ranges if r.kind == "delimiter"}
        return [m for m in self.modalities if begin_token(m) in delimited]

    def special(self, name: str) -> int:
        entry = self._by_name.get(name)
        if entry is None or entry.kind not in ("special", "delimiter"):
            specials = [r.name for r in self.ranges if r.kind in ("special", "delimiter")]
            raise VocabularyError(f"no special token {name!r}; have {', '.join(specials)}")
        return entry.start

    def to_global(self, modality: str, local: np.ndarray | int) -> np.ndarray:
        ids = self.range_of(modality)
        local = np.asarray(local, dtype=np.int64)
        if local.size and (local.min() < 0 or local.max() >= len(ids)):
            raise UniactInputError(f"{modality} codes must lie in 0..{len(ids) - 1}, got {local.min()}..{local.max()}")
        return local + ids.start

    def to_local(self, global_id: int) -> tuple[str, int]:
        index = bisect.bisect_right(self._starts, int(global_id)) - 1
        if index >= 0:
            entry = self.ranges[index]
            if global_id < entry.stop:
                return entry.name, int(global_id) - entry.start
        raise VocabularyError(f"id {global_id} is not allocated (vocabulary size {self.size})")

    def is_modality(self, modality: str, global_ids: np.ndarray) -> np.ndarray:
        ids = self.range_of(modality)
        global_ids = np.asarray(global_ids)
        return (global_ids >= ids.start) & (global_ids < ids.stop)

    # -- encoding through the registered tokenizers ----------------------------------------------
    def tokenizer(self, modality: str) -> ModalityTokenizer:
        if modality in self.unavailable:
            raise VocabularyError(self.unavailable[modality])
        if modality not in self.tokenizers:
            raise VocabularyError(f"no tokenizer for modality {modality!r} in this vocabulary")
        return self.tokenizers[modality]

    def with_tokenizer(self, modality: str, tokenizer: ModalityTokenizer) -> UnifiedVocabulary:
        """The same id layout with one modality's tokenizer swapped (e.g. a model's restricted text)."""
        self.tokenizer(modality)
        return UnifiedVocabulary(self.mode, self.ranges, {**self.tokenizers, modality: tokenizer}, self.unavailable)

    def encode(self, modality: str, raw: Any) -> np.ndarray:
        """Raw input → global ids (without delimiters)."""
        return self.to_global(modality, self.tokenizer(modality).encode(raw))

    def wrap(self, modality: str, global_ids: np.ndarray) -> np.ndarray:
        """Surround a condition's ids with its delimiter pair."""
        begin, end = self.special(begin_token(modality)), self.special(end_token(modality))
        return np.concatenate([[begin], np.asarray(global_ids, dtype=np.int64), [end]]).astype(np.int64)

    # -- layout (saved with every checkpoint) ------------------------------------------------------
    def layout(self) -> dict[str, Any]:
        return {"format": LAYOUT_FORMAT, "mode": self.mode, "size": self.size, "ranges": [asdict(r) for r in self.ranges]}

    def layout_json(self) -> str:
        return json.dumps(self.layout(), indent=2)

    def check_layout(self, saved: dict[str, Any], source: str = "checkpoint") -> None:
        """Raise :class:`VocabularyError` if ``saved`` differs from this vocabulary in any id."""
        if saved.get("format") != LAYOUT_FORMAT:
            raise VocabularyError(f"{source}: unknown vocabulary layout format {saved.get('format')!r}")
        problems = []
        if saved.get("mode") != self.mode:
            problems.append(f"mode {saved.get('mode')!r} here {self.mode!r}")
        saved_ranges = {r["name"]: r for r in saved.get("ranges", [])}
        for name in sorted(set(saved_ranges) | set(self._by_name)):
            old, new = saved_ranges.get(name), self._by_name.get(name)
            if old is None:
                problems.append(f"{name} is new (not in the {source})")
            elif new is None:
                problems.append(f"{name} is missing (the {source} has it at {old['start']}..{old['start'] + old['size'] - 1})")
            elif (old["start"], old["size"], old["kind"]) != (new.start, new.size, new.kind):
                problems.append(
                    f"{name} at {old['start']}+{old['size']} in the {source}, at {new.start}+{new.size} now"
                )
            elif old.get("distribution") != new.distribution:
                problems.append(f"{name} came from {old.get('distribution')} in the {source}, from {new.distribution} now")
            elif old.get("version") != new.version:
                log.warning("%s: %s was %s %s, now %s", source, name, new.distribution, old.get("version"), new.version)
        if problems:
            raise VocabularyError(f"vocabulary layout does not match the {source}: " + "; ".join(problems))


class VocabularyAllocator:
    """Builds a :class:`UnifiedVocabulary` from registered tokenizers."""

    def __init__(self, mode: Mode = "substitute"):
        if mode not in ("substitute", "append"):
            raise VocabularyError(f"unknown allocation mode {mode!r}; use 'substitute' or 'append'")
        self.mode = mode

    def allocate(
        self,
        tokenizers: Sequence[ModalityTokenizer],
        provenance: dict[str, tuple[str | None, str | None]] | None = None,
    ) -> UnifiedVocabulary:
        """``provenance`` maps modality name → (distribution, version) for the layout."""
        provenance = provenance or {}
        texts = [t for t in tokenizers if t.is_text]
        if len(texts) != 1:
            raise VocabularyError(f"exactly one text vocabulary is needed, found {len(texts)}: {[t.name for t in texts]}")
        text = texts[0]
        if not isinstance(text, TextTokenizer):
            raise VocabularyError(f"text modality {text.name!r} must implement TextTokenizer")
        codebooks = sorted((t for t in tokenizers if not t.is_text), key=lambda t: (t.order, t.name))
        names = [t.name for t in tokenizers]
        if len(set(names)) != len(names):
            raise VocabularyError(f"duplicate modality names: {sorted({n for n in names if names.count(n) > 1})}")
        conditions = sorted((t for t in tokenizers if t.is_condition), key=lambda t: (t.order, t.name))

        def origin(name: str) -> dict[str, str | None]:
            dist, version = provenance.get(name, (None, None))
            return {"distribution": dist, "version": version}

        text_size = text.codebook_size
        specials = sorted(text.special_tokens.items(), key=lambda kv: kv[1])
        n_specials = len(specials)
        if specials and [i for _, i in specials] != list(range(text_size, text_size + n_specials)):
            raise VocabularyError("the text vocabulary's special tokens must follow its ranks contiguously")
        block = 2 + sum(t.codebook_size for t in codebooks)

        if self.mode == "substitute":
            kept = text_size - block
            if kept < 256 + 1:
                raise VocabularyError(
                    f"codebooks need {block} ids but the text vocabulary has only {text_size}; use --mode append"
                )
            block_start, delimiter_start = kept, text_size + n_specials
        else:
            kept = text_size
            block_start = text_size + n_specials
            delimiter_start = block_start + block

        ranges = [Range(text.name, "text", 0, kept, **origin(text.name))]
        ranges += [Range(name, "text_special", i, 1, **origin(text.name)) for name, i in specials]
        ranges += [Range(SOM, "special", block_start, 1), Range(EOM, "special", block_start + 1, 1)]
        cursor = block_start + 2
        for tokenizer in codebooks:
            ranges.append(Range(tokenizer.name, "codebook", cursor, tokenizer.codebook_size, **origin(tokenizer.name)))
            cursor += tokenizer.codebook_size
        cursor = delimiter_start
        for tokenizer in conditions:
            for token in (begin_token(tokenizer.name), end_token(tokenizer.name)):
                ranges.append(Range(token, "delimiter", cursor, 1))
                cursor += 1

        text_in_use = text.restricted(kept) if kept < text_size else text
        tokenizers_by_name = {t.name: t for t in codebooks} | {text.name: text_in_use}
        return UnifiedVocabulary(self.mode, ranges, tokenizers_by_name)


def build_vocabulary(mode: Mode = "substitute", registry=None, checkpoints: dict[str, Any] | None = None) -> UnifiedVocabulary:
    """The unified vocabulary of every loaded plugin; ``checkpoints`` (modality → directory) swaps
    in other trained weights, e.g. a tokenizer ablation's."""
    from uniact_core.plugins import get_registry

    registry = registry or get_registry()
    entries = list(registry.modalities.values())
    unknown = sorted(set(checkpoints or {}) - {e.tokenizer.name for e in entries})
    if unknown:
        raise VocabularyError(f"no loaded modality named {', '.join(map(repr, unknown))} to take a checkpoint")
    tokenizers = [e.tokenizer.at(checkpoints[e.tokenizer.name]) if e.tokenizer.name in (checkpoints or {}) else e.tokenizer
                  for e in entries]  # fmt: skip
    provenance = {e.tokenizer.name: (e.plugin.distribution, e.plugin.version) for e in entries}
    return VocabularyAllocator(mode).allocate(tokenizers, provenance)


def pinned_vocabulary(
    layout: dict[str, Any],
    registry=None,
    checkpoints: dict[str, Any] | None = None,
    required: Sequence[str] = (),
    source: str = "checkpoint",
    accept: Callable[[str, ModalityTokenizer], str | None] | None = None,
) -> UnifiedVocabulary:
    """The vocabulary a checkpoint was trained with, on the installed plugins.

    Every recorded range keeps its ids. Each recorded modality takes the installed tokenizer of
    that name (from ``checkpoints[name]`` when given) if it is the same one: same distribution,
    same codebook size (for text: same ranks and special tokens) and whatever ``accept`` checks
    (the generator's weight digests). A modality that is missing or changed keeps its ids reserved;
    it is an error now if it is in ``required``, else when it is used. Installed modalities the
    layout lacks get ids after its last one, in ``(order, name)`` order, with their delimiters.
    """
    from uniact_core.plugins import get_registry

    if layout.get("format") != LAYOUT_FORMAT:
        raise VocabularyError(f"{source}: unknown vocabulary layout format {layout.get('format')!r}")
    mode = layout.get("mode")
    if mode not in ("substitute", "append"):
        raise VocabularyError(f"{source}: unknown allocation mode {mode!r}")
    registry = registry or get_registry()
    checkpoints = checkpoints or {}
    ranges = [Range(**r) for r in layout["ranges"]]
    tokenizers: dict[str, ModalityTokenizer] = {}
    unavailable: dict[str, str] = {}
    for pinned in (r for r in ranges if r.kind in ("text", "codebook")):
        entry = registry.modalities.get(pinned.name)
        tokenizer = None
        if entry is None:
            reason = f"the {source} needs the {pinned.name!r} modality ({_origin(pinned)}), but no loaded plugin provides it"
            failed = [f for f in registry.failures if pinned.distribution in (f.distribution, f.name)]
            if failed:
                reason += f" ({failed[0].distribution or failed[0].name} did not load: {failed[0].error})"
        else:
            tokenizer, reason = entry.tokenizer, None
            # another distribution's tokenizer is not asked to read this one's checkpoint: _changed names it
            if pinned.name in checkpoints and entry.plugin.distribution == pinned.distribution:
                try:
                    tokenizer = entry.tokenizer.at(checkpoints[pinned.name])
                except UniactInputError as exc:
                    reason = f"the {source}'s {pinned.name} tokenizer cannot be read: {exc}"
            reason = reason or _changed(pinned, entry.plugin.distribution, tokenizer, ranges, source)
            if reason is None and accept is not None:
                reason = accept(pinned.name, tokenizer)
            if reason is None and entry.plugin.version != pinned.version:
                log.warning("%s: %s was %s %s, now %s", source, pinned.name, pinned.distribution, pinned.version,
                            entry.plugin.version)  # fmt: skip
        if reason is not None:
            if pinned.name in required:
                raise VocabularyError(reason)
            unavailable[pinned.name] = reason
        elif pinned.kind == "text":
            assert isinstance(tokenizer, TextTokenizer)
            tokenizers[pinned.name] = tokenizer.restricted(pinned.size) if pinned.size < tokenizer.codebook_size else tokenizer
        else:
            tokenizers[pinned.name] = tokenizer  # type: ignore[assignment]

    # Modalities installed after the checkpoint was made: after its last id, never between its ranges.
    known = {r.name for r in ranges}
    cursor = max(r.stop for r in ranges)
    new = sorted((e for e in registry.modalities.values() if e.tokenizer.name not in known and not e.tokenizer.is_text),
                 key=lambda e: (e.tokenizer.order, e.tokenizer.name))  # fmt: skip
    for entry in new:
        tokenizer = entry.tokenizer
        origin = {"distribution": entry.plugin.distribution, "version": entry.plugin.version}
        ranges.append(Range(tokenizer.name, "codebook", cursor, tokenizer.codebook_size, **origin))
        cursor += tokenizer.codebook_size
        tokenizers[tokenizer.name] = tokenizer
    for entry in new:
        if entry.tokenizer.is_condition:
            for token in (begin_token(entry.tokenizer.name), end_token(entry.tokenizer.name)):
                ranges.append(Range(token, "delimiter", cursor, 1))
                cursor += 1
    return UnifiedVocabulary(mode, ranges, tokenizers, unavailable)


def _origin(r: Range) -> str:
    return f"{r.distribution} {r.version}" if r.distribution else "registered by hand"


def _changed(pinned: Range, distribution: str | None, tokenizer: ModalityTokenizer, ranges: list[Range], source: str) -> str | None:
    """Why the installed ``tokenizer`` is not the one behind ``pinned``, or ``None``."""
    name = pinned.name
    if distribution != pinned.distribution:
        return (f"the {source} was trained with the {name!r} modality of {pinned.distribution or 'a hand-registered plugin'}, "
                f"but {distribution or 'a hand-registered plugin'} provides it now")  # fmt: skip
    if pinned.kind == "text":
        if not isinstance(tokenizer, TextTokenizer):
            return f"the {source}'s text modality {name!r} is not a text vocabulary now"
        recorded = [(r.name, r.start) for r in ranges if r.kind == "text_special"]
        specials = sorted(tokenizer.special_tokens.items(), key=lambda kv: kv[1])
        ranks = recorded[0][1] if recorded else pinned.size
        if specials != recorded or tokenizer.codebook_size < pinned.size or (recorded and tokenizer.codebook_size != ranks):
            return (f"the {source} was trained with a text vocabulary of {ranks:,} ranks and {len(recorded)} special "
                    f"tokens; {name!r} has {tokenizer.codebook_size:,} and {len(specials)} now")  # fmt: skip
        return None
    if tokenizer.codebook_size != pinned.size:
        return f"the {source} was trained with {pinned.size:,} {name} codes; the installed {name} tokenizer has {tokenizer.codebook_size:,}"
    return None
