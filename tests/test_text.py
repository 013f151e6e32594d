import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uniact_core.errors import UniactInputError
from uniact_core.vocabulary import build_vocabulary


@pytest.fixture(scope="module")
def vocab(loaded_registry):
    return build_vocabulary("substitute", loaded_registry)


@pytest.fixture(scope="module")
def full_text(loaded_registry):
    return loaded_registry.modality("text")


def test_real_qwen_ids(full_text):
    assert full_text.codebook_size == 151_643
    assert full_text.encode("Hello world").tolist() == [9707, 1879]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(min_size=1, max_size=200).filter(lambda s: s.strip()))
def test_round_trip_and_no_substituted_id(vocab, text):
    ids = vocab.encode("text", text)
    assert ids.max() < 130_077
    assert vocab.tokenizer("text").decode(ids) == text


def test_rare_tokens_are_re_encoded(vocab, full_text):
    # Strings that the full vocabulary spells with one substituted (rare) id each.
    rare_ids = [130_077, 135_000, 140_123, 151_642]
    text_tok = vocab.tokenizer("text")
    for rare in rare_ids:
        piece = full_text.decode(np.array([rare]))
        assert full_text.encode(piece).max() >= 130_077
        ids = text_tok.encode(piece)
        assert ids.max() < 130_077 and text_tok.decode(ids) == piece


def test_hf_tokenizer_matches(vocab, tmp_path):
    text_tok = vocab.tokenizer("text")
    hf = text_tok.hf_tokenizer()
    sample = "Wave with the left hand, then bow twice — 你好, Pneumonoultramicroscopic!"
    assert hf.encode(sample) == text_tok.encode(sample).tolist()
    # A local Hugging Face tokenizer directory is a source of its own, as for a real checkpoint.
    hf.save_pretrained(tmp_path)
    from uniact_text import QwenTextTokenizer

    from_dir = QwenTextTokenizer.from_hf_dir(tmp_path)
    assert from_dir.codebook_size == 130_077
    assert from_dir.encode(sample).tolist() == text_tok.encode(sample).tolist()


@pytest.mark.parametrize("bad", ["", "   \n", None, 3])
def test_bad_text(vocab, bad):
    with pytest.raises(UniactInputError):
        vocab.encode("text", bad)


def test_substituted_id_cannot_be_decoded_as_text(vocab):
    with pytest.raises(UniactInputError, match="substituted"):
        vocab.tokenizer("text").decode(np.array([140_000]))
