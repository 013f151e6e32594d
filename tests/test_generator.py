"""The generator end to end on a tiny dataset: tokenizer → LM training → constrained generation.

Also the path a user's real Qwen2.5 checkpoint takes: a tiny random Qwen2 saved to disk,
reloaded, fine-tuned with LoRA, adapters saved, loaded and merged.
"""

import json

import numpy as np
import pytest

from uniact_core.errors import VocabularyError
from uniact_core.robot import g1


def test_vocab_reflects_the_checkpoint_levels(tiny_world):
    from uniact_core.vocabulary import build_vocabulary

    _, _, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    assert len(vocab.range_of("motion")) == 48  # levels (4, 4, 3)


def test_generation_is_constrained_and_loads_back(trained):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import Sampling, Timing, generate_tokens, stream_frames
    from uniact_core.vocabulary import build_vocabulary

    root, registry, _ = trained
    vocab = build_vocabulary("substitute", registry)
    generator = MotionGenerator.load(root / "gen", vocab)
    assert generator.spec.trained["steps"] == 120
    text = vocab.tokenizer("text").encode("wave the left hand")
    timing = Timing()
    tokens = list(generate_tokens(generator, {"text": text}, max_tokens=60, sampling=Sampling(seed=1), timing=timing))
    assert tokens and all(0 <= t < 48 for t in tokens)
    assert timing.first_token_s is not None and timing.tokens >= len(tokens)
    # frames streamed through the causal decoder equal one offline decode
    decoder = vocab.tokenizer("motion").stream_decoder()
    streamed = np.concatenate(list(stream_frames(iter(tokens), decoder, chunk=3)))
    offline = vocab.tokenizer("motion").decode(np.array(tokens)).dof_pos
    np.testing.assert_allclose(streamed, offline, atol=1e-4)
    assert np.all(streamed >= g1().lower - 1e-6) and np.all(streamed <= g1().upper + 1e-6)


def test_follows_the_instruction_side(trained):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import Sampling, generate_tokens
    from uniact_core.vocabulary import build_vocabulary

    root, registry, _ = trained
    vocab = build_vocabulary("substitute", registry)
    generator = MotionGenerator.load(root / "gen", vocab)
    spec = g1()
    motion = vocab.tokenizer("motion")
    left, right = spec.index("left_shoulder_roll_joint"), spec.index("right_shoulder_roll_joint")
    wins = 0
    for seed in range(4):
        for side in ("left", "right"):
            codes = list(generate_tokens(generator, {"text": vocab.tokenizer("text").encode(f"wave the {side} hand")},
                                         max_tokens=60, sampling=Sampling(temperature=0.7, seed=seed)))  # fmt: skip
            if not codes:
                continue
            dof = motion.decode(np.array(codes)).dof_pos - spec.default_pos
            moved_left, moved_right = np.abs(dof[:, left]).mean(), np.abs(dof[:, right]).mean()
            wins += (moved_left > moved_right) == (side == "left")
    assert wins >= 6, f"only {wins}/8 generations moved the instructed arm more"


def test_layout_mismatch_refuses_to_load(trained):
    from uniact_motion import MotionTokenizer

    from uniact_core.generator.model import MotionGenerator
    from uniact_core.vocabulary import VocabularyAllocator

    root, registry, _ = trained
    others = [e.tokenizer for e in registry.modalities.values() if e.tokenizer.name != "motion"]
    # an untrained motion tokenizer has the default 15,360 codes, not the checkpoint's 48
    vocab = VocabularyAllocator("substitute").allocate([*others, MotionTokenizer(checkpoint=root / "none")])
    with pytest.raises(VocabularyError, match="trained with the motion tokenizer at .*no trained weights"):
        MotionGenerator.load(root / "gen", vocab)


def test_lora_on_a_saved_qwen2_checkpoint(tiny_world, tmp_path):
    import torch
    from transformers import Qwen2Config, Qwen2ForCausalLM

    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.generator.sampling import Sampling, generate_tokens
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    _root, data, registry = tiny_world
    base = tmp_path / "qwen-tiny"
    torch.manual_seed(0)
    config = Qwen2Config(vocab_size=151_936, hidden_size=32, num_hidden_layers=1, num_attention_heads=2,
                         num_key_value_heads=1, intermediate_size=64, tie_word_embeddings=True)  # fmt: skip
    Qwen2ForCausalLM(config).save_pretrained(base)
    vocab = build_vocabulary("substitute", registry)
    before = Qwen2ForCausalLM.from_pretrained(base).get_input_embeddings().weight.detach().clone()
    spec = GeneratorSpec(window_seconds=4.0)
    train_generator(vocab, data, tmp_path / "lora", spec, GeneratorTraining(steps=4, batch_size=4, eval_steps=4, save_steps=4),
                                base_model=str(base), lora=True, log=lambda *_: None)  # fmt: skip
    assert (tmp_path / "lora" / "adapter" / "adapter_config.json").is_file()
    meta = json.loads((tmp_path / "lora" / "generator.json").read_text())
    assert meta["spec"]["mode"] == "full" and meta["spec"]["lora"]
    loaded = MotionGenerator.load(tmp_path / "lora", build_vocabulary("substitute", registry))
    tokens = list(generate_tokens(loaded, {"text": vocab.tokenizer("text").encode("wave")}, max_tokens=5, sampling=Sampling(seed=0)))
    assert all(0 <= t < 48 for t in tokens)
    merged = loaded.base_lm().get_input_embeddings().weight.detach()
    text_rows = slice(0, vocab.range_of("text").stop)
    # text rows untouched by fine-tuning; modality rows re-initialised and trained
    torch.testing.assert_close(merged[text_rows], before[text_rows])
    motion = vocab.range_of("motion")
    assert not torch.allclose(merged[motion.start : motion.stop], before[motion.start : motion.stop])


def test_a_generator_decodes_with_the_tokenizer_it_was_trained_on(tiny_world, tmp_path):
    """An ablation's generator (trained on another motion tokenizer with the same layout) loads with
    that tokenizer; handed the installed one instead, or with its tokenizer gone, it refuses."""
    import shutil

    import torch

    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    root, data, registry = tiny_world
    other = tmp_path / "tok_other"
    shutil.copytree(root / "models" / "tokenizers" / "motion", other)
    state = torch.load(other / "model.pt", weights_only=True)
    torch.save({k: v + 0.01 if v.is_floating_point() else v for k, v in state.items()}, other / "model.pt")

    vocab = build_vocabulary("substitute", registry, checkpoints={"motion": other})
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)
    train_generator(vocab, data, tmp_path / "gen", spec, GeneratorTraining(steps=2, batch_size=4, eval_steps=2, save_steps=2),
                    log=lambda *_: None)  # fmt: skip
    recorded = json.loads((tmp_path / "gen" / "generator.json").read_text())["tokenizers"]
    assert recorded["motion"]["checkpoint"] == "../tok_other"

    loaded = MotionGenerator.load(tmp_path / "gen", registry=registry)
    assert loaded.vocab.tokenizer("motion").checkpoint == other.resolve()
    with pytest.raises(VocabularyError, match="trained with the motion tokenizer at ../tok_other"):
        MotionGenerator.load(tmp_path / "gen", build_vocabulary("substitute", registry))
    shutil.rmtree(other)
    with pytest.raises(VocabularyError, match="restore that tokenizer directory"):
        MotionGenerator.load(tmp_path / "gen", registry=registry)


def test_a_generator_trained_on_speed_codes_walks_with_them(tiny_world, tmp_path):
    """A condition tokenizer configured by a directory (the trajectory's speed codes) is recorded like
    trained weights: the generator loads with it, and never with the paper's 60 heading codes."""
    import shutil
    from pathlib import Path

    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    _, data, registry = tiny_world
    codes = tmp_path / "speed_codes"
    shutil.copytree(Path(__file__).resolve().parents[1] / "models" / "tokenizers" / "trajectory-speed", codes)
    vocab = build_vocabulary("substitute", registry, checkpoints={"trajectory": codes})
    assert len(vocab.range_of("trajectory")) == 360
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)
    train_generator(vocab, data, tmp_path / "gen", spec, GeneratorTraining(steps=2, batch_size=4, eval_steps=2, save_steps=2),
                    log=lambda *_: None)  # fmt: skip
    loaded = MotionGenerator.load(tmp_path / "gen", registry=registry)
    assert loaded.vocab.tokenizer("trajectory").speed_bins == 6
    assert len(loaded.vocab.range_of("trajectory")) == 360
    with pytest.raises(VocabularyError, match="trained with the trajectory tokenizer at ../speed_codes"):
        MotionGenerator.load(tmp_path / "gen", build_vocabulary("substitute", registry))


def test_a_checkpoint_for_an_unknown_modality_is_refused(tiny_world, tmp_path):
    from uniact_core.vocabulary import build_vocabulary

    _, _, registry = tiny_world
    with pytest.raises(VocabularyError, match="no loaded modality named 'gesture'"):
        build_vocabulary("substitute", registry, checkpoints={"gesture": tmp_path})
    with pytest.raises(Exception, match="no trained weights"):
        build_vocabulary("substitute", registry, checkpoints={"text": tmp_path})


def test_a_data_boost_draws_more_windows_from_that_dataset_and_is_recorded(tiny_world, tmp_path):
    """``--data-boost DIR=N``: the train clips of one dataset give N times the windows (the others
    as many as before), the checkpoint records it, and a directory not trained on is refused."""
    from uniact_core.errors import UniactInputError
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    _, data, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)

    def examples(boost: dict[str, int], out: str) -> dict:
        config = GeneratorTraining(steps=1, batch_size=4, eval_steps=1, save_steps=1, reference_share=0.0, data_boost=boost)
        return train_generator(vocab, data, tmp_path / out, spec, config, log=lambda *_: None).spec.trained

    plain, boosted = examples({}, "plain"), examples({f"{data}/": 3}, "boosted")  # "dir/" names dir
    assert boosted["train_examples"] == 3 * plain["train_examples"] > 0
    assert boosted["data_boost"] == {f"{data}/": 3} and plain["data_boost"] == {}
    with pytest.raises(UniactInputError, match="not among the datasets"):
        examples({str(tmp_path / "elsewhere"): 2}, "refused")
