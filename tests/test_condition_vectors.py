"""Condition vectors (generator/condition_vectors.py): a generator trained with ``--condition-vector
text`` adds a learned projection of the frozen sentence encoder's embedding to ``</text>``'s input
embedding. Real parts: the tiny world's generator, the shipped all-MiniLM-L6-v2, transformers' Qwen2."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from uniact_core.generator.condition_vectors import FILE, prompt_additions, slots
from uniact_core.generator.kv_decode import StaticQwen2
from uniact_core.vocabulary import end_token


@pytest.fixture(scope="module")
def with_vectors(tiny_world):
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    root, data, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=64, layers=2, heads=2, kv_heads=1, intermediate_size=128, window_seconds=4.0,
                         condition_vectors=["text"])  # fmt: skip
    config = GeneratorTraining(steps=40, batch_size=8, lr=2e-3, eval_steps=40, save_steps=40)
    generator = train_generator(vocab, data, root / "gen_vectors", spec, config, log=lambda *_: None)
    return root / "gen_vectors", registry, generator


def _prompt(generator, text: str) -> np.ndarray:
    from uniact_core.generator.sampling import prompt_ids

    return prompt_ids(generator, {"text": generator.vocab.tokenizer("text").encode(text)}, None)


def test_the_vector_sits_on_the_closing_delimiter(with_vectors):
    _, _, generator = with_vectors
    prompt = _prompt(generator, "wave the left hand")
    [(modality, position, codes)] = slots(generator.vocab, ["text"], prompt)
    assert modality == "text" and prompt[position] == generator.vocab.special(end_token("text"))
    assert generator.vocab.tokenizer("text").decode(codes) == "wave the left hand"
    add = prompt_additions(generator, prompt, len(prompt) + 3)
    assert add.shape == (len(prompt) + 3, generator.spec.hidden_size)
    assert torch.count_nonzero(add.abs().sum(1)) == 1 and add[position].abs().sum() > 0  # trained away from zero
    assert prompt_additions(generator, prompt[position + 1 :], 4) is None  # no text, nothing added


def test_training_moves_the_projection_and_a_checkpoint_keeps_it(with_vectors):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import Sampling, generate_tokens

    path, registry, generator = with_vectors
    assert (path / FILE).is_file()
    from safetensors import safe_open

    with safe_open(str(path / "model" / "model.safetensors"), "pt") as f:
        assert not [k for k in f.keys() if "condition_projectors" in k]  # noqa: SIM118 (safe_open is not iterable)
    loaded = MotionGenerator.load(path, registry=registry)
    assert loaded.spec.condition_vectors == ["text"]
    for name, weight in generator.projectors.state_dict().items():
        assert torch.equal(weight, loaded.projectors.state_dict()[name]), name
    conditions = {"text": loaded.vocab.tokenizer("text").encode("raise the right arm and wave")}
    a = list(generate_tokens(generator, conditions, max_tokens=20, sampling=Sampling(temperature=0)))
    b = list(generate_tokens(loaded, conditions, max_tokens=20, sampling=Sampling(temperature=0)))
    # the checkpoint is half precision: the same greedy tokens, not bit-identical logits
    assert len(a) and a[:5] == b[:5]


def test_the_model_reads_the_vector(with_vectors):
    """The first motion token's distribution moves with the vector, and the static KV path and
    transformers' forward add it alike."""
    from uniact_core.generator.kv_decode import static_model
    from uniact_core.generator.sampling import _hf_step

    _, _, generator = with_vectors
    lm = generator.base_lm().eval()
    head = lm.get_output_embeddings().weight[torch.from_numpy(generator.target_rows())]
    prompt = _prompt(generator, "wave the left hand")
    rows = torch.from_numpy(generator.id_map.to_rows(prompt))
    add = prompt_additions(generator, prompt, len(rows))
    fast = static_model(generator, lm)
    with torch.no_grad():
        logits = {name: torch.log_softmax(head @ fast.forward(rows, fast.new_cache(len(rows)), a), 0)
                  for name, a in (("with", add), ("without", None))}  # fmt: skip
        hf = torch.log_softmax(head @ _hf_step(lm)(rows, add), 0)
    assert (logits["with"] - logits["without"]).abs().max() > 1e-3
    torch.testing.assert_close(hf, logits["with"], atol=1e-4, rtol=1e-4)


def test_static_forward_adds_embeddings_as_transformers_does():
    from transformers import Qwen2Config, Qwen2ForCausalLM

    torch.manual_seed(0)
    lm = Qwen2ForCausalLM(Qwen2Config(vocab_size=100, hidden_size=32, num_hidden_layers=2, num_attention_heads=2,
                                      num_key_value_heads=1, intermediate_size=64)).eval()  # fmt: skip
    ids = torch.arange(5, 17)
    add = torch.randn(len(ids), 32)
    fast = StaticQwen2(lm)
    with torch.no_grad():
        want = lm.model(inputs_embeds=(lm.model.embed_tokens(ids) + add)[None]).last_hidden_state[0, -1]
        got = fast.forward(ids, fast.new_cache(len(ids)), add)
    torch.testing.assert_close(got, want, atol=1e-5, rtol=1e-4)
