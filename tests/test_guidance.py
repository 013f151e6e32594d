"""Classifier-free guidance: condition dropout in training, the guided logits in sampling.

Training replaces a condition by an empty one (its delimiters, no codes) for a share of the
windows, per modality, and records the share in the spec; sampling runs the prompt with every
condition emptied beside the conditional one (one batch through the KV-cached decoder) and
combines ``l_uncond + w (l_cond - l_uncond)``. W = 1 or unset is the unguided loop bit for bit.
"""

from __future__ import annotations

import numpy as np
import pytest

from uniact_core.errors import UniactInputError


def test_condition_dropout_empties_conditions_per_modality():
    from uniact_core.generator.sequences import drop_conditions

    conditions = {"text": np.array([5, 6]), "trajectory": np.array([1, 2, 3])}
    rng = np.random.default_rng(0)
    state = rng.bit_generator.state
    assert drop_conditions(conditions, 0.0, rng) is conditions
    assert rng.bit_generator.state == state  # no dropout, no draw: older trainings replay exactly
    dropped = {"text": 0, "trajectory": 0, "both": 0}
    for _ in range(2000):
        out = drop_conditions(conditions, 0.3, rng)
        assert set(out) == set(conditions)  # the modality stays, as an empty condition
        empty = [m for m, c in out.items() if len(c) == 0]
        for m in empty:
            dropped[m] += 1
        dropped["both"] += len(empty) == 2
    assert 0.26 < dropped["text"] / 2000 < 0.34 and 0.26 < dropped["trajectory"] / 2000 < 0.34
    assert 0.06 < dropped["both"] / 2000 < 0.12  # independent draws: 0.3 * 0.3


def test_window_examples_carry_empty_delimiters(tiny_world):
    from uniact_core.generator.sequences import ClipTokens, window_examples
    from uniact_core.vocabulary import SOM, begin_token, build_vocabulary, end_token

    _, _, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    clip = ClipTokens(target=np.arange(30) % 48, target_rate=15.0, rates={"text": None, "motion": 15.0},
                      texts=[vocab.tokenizer("text").encode("wave the left hand")])  # fmt: skip
    rng = np.random.default_rng(1)
    examples = [e for _ in range(200) for e in window_examples(vocab, "motion", clip, 4.0, rng, condition_dropout=0.5)]
    empty = np.array([vocab.special(begin_token("text")), vocab.special(end_token("text")), vocab.special(SOM)])
    unconditional = [e for e in examples if np.array_equal(e.input_ids[:3], empty)]
    assert 0.35 < len(unconditional) / len(examples) < 0.65
    # the same motion targets either way: only the condition is gone
    assert all(np.array_equal(e.labels[3:], e.input_ids[3:]) for e in unconditional)


def test_bad_condition_dropout_is_refused():
    from uniact_core.generator.training import GeneratorTraining

    for bad in (1.0, -0.1, float("nan")):
        with pytest.raises(UniactInputError, match="condition-dropout"):
            GeneratorTraining(condition_dropout=bad)


@pytest.fixture(scope="module")
def guided(tiny_world):
    """A tiny generator trained with condition dropout 0.2."""
    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    root, data, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=64, layers=2, heads=2, kv_heads=1, intermediate_size=128, window_seconds=4.0)
    config = GeneratorTraining(steps=40, batch_size=8, lr=2e-3, eval_steps=40, save_steps=40, condition_dropout=0.2)
    train_generator(vocab, data, root / "gen_cfg", spec, config, log=lambda *_: None)
    return MotionGenerator.load(root / "gen_cfg", vocab)


def test_dropout_is_recorded_in_the_spec(guided, trained):
    assert guided.spec.condition_dropout == 0.2
    assert trained[2].spec.condition_dropout == 0.0  # the default: the paper's training


def tokens(generator, guidance, backend="static", temperature=0.8, seed=3, history=None):
    from uniact_core.generator.sampling import Sampling, generate_tokens

    text = generator.vocab.tokenizer("text").encode("wave the left hand")
    sampling = Sampling(temperature=temperature, seed=seed, guidance=guidance)
    return list(generate_tokens(generator, {"text": text}, history, 30, 30, sampling, backend=backend))


def test_guidance_one_is_the_unguided_loop_bit_for_bit(guided):
    from uniact_core.generator.sampling import Sampling

    for seed in range(4):
        plain = tokens(guided, None, seed=seed)
        assert tokens(guided, 1.0, seed=seed) == plain and tokens(guided, 1, seed=seed) == plain
    assert Sampling(guidance=1.0).processors() == Sampling().processors()  # no guidance processor, no second row


def test_guided_logits_through_the_kv_cache_match_two_separate_forwards(guided):
    """One left-padded batch through StaticQwen2 against transformers run once per prompt."""
    for w in (0.0, 2.0, 3.5):
        for history in (None, np.arange(10)):
            static = tokens(guided, w, "static", temperature=0, history=history)
            assert static == tokens(guided, w, "hf", temperature=0, history=history)
    assert tokens(guided, 2.0, seed=1) != tokens(guided, None, seed=1)


def test_guidance_zero_is_the_unconditional_prompt(guided):
    from uniact_core.generator.sampling import Sampling, empty_conditions, generate_tokens

    text = guided.vocab.tokenizer("text").encode("wave the left hand")
    alone = list(generate_tokens(guided, empty_conditions({"text": text}), None, 30, 30, Sampling(temperature=0)))
    assert tokens(guided, 0.0, temperature=0) == alone


def test_guided_combination():
    import torch

    from uniact_core.generator.sampling import Candidates, ClassifierFreeGuidance, Step

    cond, uncond = torch.tensor([1.0, 3.0, -2.0]), torch.tensor([0.5, 4.0, -2.0])
    out = ClassifierFreeGuidance(2.0)(Step(0, 0, 2), Candidates(cond.clone(), unconditional=uncond))
    torch.testing.assert_close(out.scores, uncond + 2.0 * (cond - uncond))
    assert out.unconditional is None


def test_guidance_weights_are_checked():
    from uniact_core.generator.sampling import check_guidance

    assert check_guidance(None) is None and check_guidance(2) == 2.0
    for bad in (float("nan"), float("inf"), -1, 11, True, "2"):
        with pytest.raises(UniactInputError, match="guidance"):
            check_guidance(bad)


def test_aligned_timed_feeds_refuse_guidance(guided):
    from uniact_core.generator.sampling import Sampling, generate_tokens

    with pytest.raises(UniactInputError, match="prefix"):
        list(generate_tokens(guided, {}, None, 4, 0, Sampling(guidance=2.0), feeds=[np.zeros(0, np.int64), np.zeros(1, np.int64)]))


def test_pipeline_and_server_take_a_guidance(guided):
    from uniact_core.generator.pipeline import generate
    from uniact_core.generator.sampling import Sampling
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.messages import Violation
    from uniact_core.streaming.server import StreamServer

    text = guided.vocab.tokenizer("text").encode("wave the left hand")
    clip = generate(guided, {"text": text}, seconds=2.0, sampling=Sampling(seed=0, guidance=2.5))
    assert clip.num_frames >= 2
    server = StreamServer(guided, ServerConfig(port=0, max_sessions=1, guidance=1.5))
    assert server.conditions.guidance({}) == 1.5 and server.conditions.guidance({"guidance": 3}) == 3.0
    with pytest.raises(Violation, match="guidance"):
        server.conditions.prepare({"text": "wave the left hand", "guidance": "strong"})
    with pytest.raises(Violation, match="guidance"):
        server.conditions.prepare({"text": "wave the left hand", "guidance": -1})
    hist = list(range(10))
    assert list(server.token_stream({"text": text}, hist, 1.0, 1.0, 4, 2.5)) == list(
        server.pipeline.tokens({"text": text}, np.array(hist), 1.0, 1.0, Sampling(seed=4, guidance=2.5)))  # fmt: skip
    with pytest.raises(UniactInputError, match="guidance"):
        ServerConfig(port=0, guidance=float("nan")).check()


def test_a_recorded_default_guidance_is_used_when_none_is_given(guided):
    """The checkpoint's default_guidance of the conditions given applies where a command or
    instruction gives no weight; an explicit weight (1: none) wins."""
    import dataclasses

    from uniact_core.generator.pipeline import Pipeline
    from uniact_core.generator.sampling import Sampling

    text = guided.vocab.tokenizer("text").encode("wave the left hand")

    def run(generator, guidance):
        return list(Pipeline(generator).tokens({"text": text}, seconds=2.0, sampling=Sampling(seed=3, guidance=guidance)))

    with_default = dataclasses.replace(guided.spec, default_guidance={"text": 2.0, "music": 3.0})
    defaulted = type(guided)(guided.vocab, guided.model, guided.id_map, with_default, guided.trained, guided.projectors)
    assert run(defaulted, None) == run(guided, 2.0)
    assert run(defaulted, 1.0) == run(guided, None)
    assert run(defaulted, None) != run(guided, None)
    elsewhere = dataclasses.replace(guided.spec, default_guidance={"music": 3.0})  # not a condition given: no guidance
    other = type(guided)(guided.vocab, guided.model, guided.id_map, elsewhere, guided.trained, guided.projectors)
    assert run(other, None) == run(guided, None)
