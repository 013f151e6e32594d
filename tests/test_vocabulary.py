import itertools
import json

import numpy as np
import pytest

from uniact_core.errors import UniactInputError, VocabularyError
from uniact_core.tokenizer import ModalityTokenizer
from uniact_core.vocabulary import Range, UnifiedVocabulary, VocabularyAllocator, build_vocabulary


def test_table_a1_exact(loaded_registry):
    vocab = build_vocabulary("substitute", loaded_registry)
    assert vocab.range_of("text") == range(130_077)
    assert vocab.special("<SOM>") == 130_077
    assert vocab.special("<EOM>") == 130_078
    assert vocab.range_of("motion") == range(130_079, 145_439)
    assert vocab.range_of("music") == range(145_439, 151_583)
    assert vocab.range_of("trajectory") == range(151_583, 151_643)
    # Total of Table A1: the text vocabulary's size is kept.
    assert vocab.range_of("trajectory").stop == 151_643
    # Delimiters sit above it, after Qwen's own 22 special tokens, inside Qwen2.5's 151,936 rows.
    delimiters = [r for r in vocab.ranges if r.kind == "delimiter"]
    assert len(delimiters) == 8
    assert min(r.start for r in delimiters) == 151_665
    assert vocab.size <= 151_936


def test_append_mode_keeps_every_text_id(loaded_registry):
    vocab = build_vocabulary("append", loaded_registry)
    assert vocab.range_of("text") == range(151_643)
    assert vocab.special("<SOM>") == 151_643 + 22
    motion = vocab.range_of("motion")
    assert motion.start == vocab.special("<EOM>") + 1 and len(motion) == 15_360


class Toy(ModalityTokenizer):
    def __init__(self, name, size, order=100):
        self.name, self._size, self.order = name, size, order

    @property
    def codebook_size(self):
        return self._size

    def encode(self, raw):
        return np.asarray(raw, dtype=np.int64)


def test_layout_is_independent_of_registration_order(loaded_registry):
    text = loaded_registry.modality("text")
    toys = [Toy("alpha", 7), Toy("beta", 11), Toy("gamma", 3, order=5)]
    layouts = {
        json.dumps(VocabularyAllocator("substitute").allocate([text, *perm]).layout())
        for perm in itertools.permutations(toys)
    }
    assert len(layouts) == 1
    vocab = VocabularyAllocator("substitute").allocate([text, *toys])
    # order first (gamma has order 5), then name
    starts = [vocab.range_of(n).start for n in ("gamma", "alpha", "beta")]
    assert starts == sorted(starts)


def test_global_local_round_trip(loaded_registry):
    vocab = build_vocabulary("substitute", loaded_registry)
    for modality in ("motion", "music", "trajectory"):
        size = len(vocab.range_of(modality))
        local = np.array([0, 1, size // 2, size - 1])
        ids = vocab.to_global(modality, local)
        assert [vocab.to_local(int(i)) for i in ids] == [(modality, int(x)) for x in local]
    assert vocab.to_local(130_077) == ("<SOM>", 0)
    with pytest.raises(UniactInputError, match="trajectory codes must lie in 0..59"):
        vocab.to_global("trajectory", [60])
    with pytest.raises(VocabularyError, match="not allocated"):
        vocab.to_local(10**7)
    wrapped = vocab.wrap("text", np.array([1, 2]))
    assert wrapped.tolist() == [vocab.special("<text>"), 1, 2, vocab.special("</text>")]


def test_overlapping_ranges_are_rejected():
    with pytest.raises(VocabularyError, match="ranges overlap: a .* and b"):
        UnifiedVocabulary("substitute", [Range("a", "codebook", 0, 10), Range("b", "codebook", 5, 10)])


def test_codebooks_too_large_for_substitution(loaded_registry):
    text = loaded_registry.modality("text")
    with pytest.raises(VocabularyError, match="use --mode append"):
        VocabularyAllocator("substitute").allocate([text, Toy("huge", 151_500)])
    # append has room for anything
    vocab = VocabularyAllocator("append").allocate([text, Toy("huge", 151_500)])
    assert len(vocab.range_of("huge")) == 151_500


def test_layout_checked_on_load(loaded_registry):
    vocab = build_vocabulary("substitute", loaded_registry)
    saved = json.loads(vocab.layout_json())
    vocab.check_layout(saved)  # identical: fine

    text = loaded_registry.modality("text")
    others = [e.tokenizer for e in loaded_registry.modalities.values() if not e.tokenizer.is_text]
    grown = VocabularyAllocator("substitute").allocate([text, *others, Toy("gesture", 100)])
    with pytest.raises(VocabularyError, match="gesture is new"):
        grown.check_layout(saved)

    tampered = json.loads(vocab.layout_json())
    for entry in tampered["ranges"]:
        if entry["name"] == "motion":
            entry["start"] += 1
    with pytest.raises(VocabularyError, match="motion at 130080"):
        vocab.check_layout(tampered)
    with pytest.raises(VocabularyError, match="mode 'append'"):
        vocab.check_layout({**saved, "mode": "append"})


def test_exactly_one_text_vocabulary():
    with pytest.raises(VocabularyError, match="exactly one text vocabulary"):
        VocabularyAllocator().allocate([Toy("a", 3)])
