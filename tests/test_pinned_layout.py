"""A generator checkpoint pins its vocabulary layout: plugins installed or removed later never
move its ids (issue 14, deliverable 1). Checked on the shipped demo generator."""

import importlib
import json

import numpy as np
import pytest
from conftest import ROOT, run_cli

from uniact_core.errors import UniactInputError, VocabularyError
from uniact_core.hookspecs import hookimpl
from uniact_core.plugins import load_entry_points, new_registry
from uniact_core.tokenizer import ModalityTokenizer

SHIPPED = ROOT / "models" / "generator"
pytestmark = pytest.mark.skipif(not (SHIPPED / "generator.json").is_file(), reason="no shipped generator")


class Chirp(ModalityTokenizer):
    """A 20-code condition that sorts before every shipped codebook (order 1): in a fresh
    allocation it shrinks the text range and shifts the delimiters."""

    name = "chirp"
    order = 1
    token_rate = 5.0

    @property
    def codebook_size(self):
        return 20

    def encode(self, raw):
        return np.asarray(raw, dtype=np.int64) % 20


class ChirpPlugin:
    @hookimpl
    def register_modalities(self, register):
        register(Chirp())


def registry_with(*plugins, only=None, monkeypatch=None):
    if only is not None:
        monkeypatch.setenv("UNIACT_LOAD_PLUGINS", only)
    registry = new_registry()
    load_entry_points(registry)
    for name, plugin in plugins:
        registry.add_plugin(plugin, name)
    return registry


def tokens(generator, text="wave the right hand"):
    from uniact_core.generator.sampling import Sampling, generate_tokens

    conditions = {"text": generator.vocab.tokenizer("text").encode(text)}
    return list(generate_tokens(generator, conditions, max_tokens=40, sampling=Sampling(temperature=0.8, seed=5)))


def test_a_new_modality_moves_no_id_of_the_shipped_generator(monkeypatch):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import prompt_ids
    from uniact_core.vocabulary import build_vocabulary

    plain = registry_with()
    with_chirp = registry_with(("chirp-plugin", ChirpPlugin()))
    # a fresh allocation does move the shipped codebooks: that is what pinning protects against
    fresh, old = build_vocabulary("substitute", with_chirp), build_vocabulary("substitute", plain)
    assert fresh.range_of("text") != old.range_of("text") and fresh.special("<motion>") != old.special("<motion>")

    before = MotionGenerator.load(SHIPPED, registry=plain)
    after = MotionGenerator.load(SHIPPED, registry=with_chirp)
    recorded = json.loads((SHIPPED / "generator.json").read_text())["layout"]["ranges"]
    for entry in recorded:
        for generator in (before, after):
            r = generator.vocab._by_name[entry["name"]]
            assert (r.start, r.size, r.kind) == (entry["start"], entry["size"], entry["kind"])
    chirp = after.vocab.range_of("chirp")
    assert chirp.start == max(e["start"] + e["size"] for e in recorded) and len(chirp) == 20
    assert after.vocab.special("<chirp>") == chirp.stop

    conditions = {"text": before.vocab.tokenizer("text").encode("wave the right hand")}
    np.testing.assert_array_equal(prompt_ids(before, conditions, None), prompt_ids(after, conditions, None))
    generated = tokens(before)
    assert generated and tokens(after) == generated
    # the new modality has ids but the model was never trained on it: a one-line refusal, not garbage
    with pytest.raises(UniactInputError, match="not trained with chirp conditions"):
        prompt_ids(after, {"chirp": np.array([1, 2, 3])}, None)


def test_removing_a_plugin_the_model_does_not_need_keeps_its_ids(monkeypatch):
    from uniact_core.generator.model import MotionGenerator

    full = MotionGenerator.load(SHIPPED, registry=registry_with())
    no_music = MotionGenerator.load(SHIPPED, registry=registry_with(only="text,motion,trajectory", monkeypatch=monkeypatch))
    assert no_music.vocab.range_of("music") == full.vocab.range_of("music")  # reserved, not reused
    assert "music" not in no_music.vocab.modalities
    assert tokens(no_music) == tokens(full)
    with pytest.raises(VocabularyError, match="needs the 'music' modality .*uniact-modality-music.*no loaded plugin"):
        no_music.condition_tokenizer("music")


def test_a_missing_needed_modality_is_an_error_naming_it(monkeypatch):
    from uniact_core.generator.model import MotionGenerator

    with pytest.raises(VocabularyError, match="needs the 'motion' modality"):
        MotionGenerator.load(SHIPPED, registry=registry_with(only="text,music", monkeypatch=monkeypatch))


def test_a_changed_tokenizer_is_an_error_naming_it(monkeypatch):
    from uniact_core.generator.model import MotionGenerator

    class BigTrajectory(ModalityTokenizer):
        name = "trajectory"

        @property
        def codebook_size(self):
            return 61

        def encode(self, raw):
            return np.zeros(1, dtype=np.int64)

    class Plugin:
        @hookimpl
        def register_modalities(self, register):
            register(BigTrajectory())

    registry = registry_with(("big-trajectory", Plugin()), only="text,motion,music", monkeypatch=monkeypatch)
    generator = MotionGenerator.load(SHIPPED, registry=registry)  # the model does not need trajectory to load
    with pytest.raises(VocabularyError, match="'trajectory' modality of uniact-modality-trajectory, but a hand-registered plugin"):
        generator.condition_tokenizer("trajectory")


def test_vocab_model_shows_the_pinned_layout(tmp_path):
    result = run_cli("vocab", "--model", str(SHIPPED), "--json")
    assert result.returncode == 0, result.stderr
    shown = json.loads(result.stdout)
    recorded = json.loads((SHIPPED / "generator.json").read_text())["layout"]
    assert shown["ranges"] == recorded["ranges"] and shown.get("status", {}) == {}
    table = run_cli("vocab", "--model", str(SHIPPED))
    assert table.returncode == 0 and "pinned" in table.stdout
    missing = run_cli("vocab", "--model", str(tmp_path))
    assert missing.returncode == 2 and missing.stderr.startswith("error: no generator at")


def test_a_changed_codebook_size_is_refused_when_used(fresh_registry):
    from uniact_core.plugins import new_registry
    from uniact_core.vocabulary import build_vocabulary, pinned_vocabulary

    class Chirp21(Chirp):
        @property
        def codebook_size(self):
            return 21

    class Chirp21Plugin:
        @hookimpl
        def register_modalities(self, register):
            register(Chirp21())

    text = importlib.import_module("uniact_text")  # the real text plugin, registered by hand
    fresh_registry.add_plugin(ChirpPlugin(), "chirp-plugin")
    fresh_registry.add_plugin(text, "text")
    layout = build_vocabulary("substitute", fresh_registry).layout()
    upgraded = new_registry()
    upgraded.add_plugin(Chirp21Plugin(), "chirp-plugin")
    upgraded.add_plugin(text, "text")
    vocab = pinned_vocabulary(layout, upgraded)
    assert [(r.name, r.start, r.size) for r in vocab.ranges] == [(r["name"], r["start"], r["size"]) for r in layout["ranges"]]
    with pytest.raises(VocabularyError, match="trained with 20 chirp codes; the installed chirp tokenizer has 21"):
        vocab.tokenizer("chirp")
    with pytest.raises(VocabularyError, match="trained with 20 chirp codes"):
        pinned_vocabulary(layout, upgraded, required=["chirp"])
