"""The static-KV-cache forward (uniact_core.generator.kv_decode) against transformers' own Qwen2.

Real models: small random Qwen2s (grouped-query and plain attention) and the shipped demo
generator. The lean forward must give transformers' hidden states for a prompt, for every
decode step after it and for a chunk fed after a prefix; a weight changed in place (a training
step) must be seen; a model it cannot reproduce must generate through transformers.
"""

from __future__ import annotations

import types
from pathlib import Path

import numpy as np
import pytest
import torch

from uniact_core.generator.kv_decode import StaticQwen2, static_model, supported

SHIPPED = Path(__file__).resolve().parent.parent / "models" / "generator"


def qwen2(heads: int, kv_heads: int, seed: int = 0, **extra):
    from transformers import Qwen2Config, Qwen2ForCausalLM

    torch.manual_seed(seed)
    config = Qwen2Config(vocab_size=300, hidden_size=64, num_hidden_layers=3, num_attention_heads=heads,
                         num_key_value_heads=kv_heads, intermediate_size=96, max_position_embeddings=256,
                         rope_theta=10000.0, **extra)  # fmt: skip
    model = Qwen2ForCausalLM(config).eval()
    with torch.no_grad():  # random biases too (a fresh model has zero biases, which would hide a missing one)
        for layer in model.model.layers:
            for proj in (layer.self_attn.q_proj, layer.self_attn.k_proj, layer.self_attn.v_proj):
                proj.bias.normal_(0, 0.5)
            layer.input_layernorm.weight.uniform_(0.5, 1.5)
    return model


def hf_hidden(lm, ids: torch.Tensor, steps: list[int]) -> list[torch.Tensor]:
    """transformers: the last hidden state after the prompt, then after each step token."""
    from uniact_core.generator.sampling import _cache_argument

    arg = _cache_argument(lm)
    with torch.inference_mode():
        out = lm.model(input_ids=ids[None], use_cache=True)
        hidden, past = [out.last_hidden_state[0, -1]], getattr(out, "cache", None) or out.past_key_values
        for token in steps:
            out = lm.model(input_ids=torch.tensor([[token]]), use_cache=True, **{arg: past})
            hidden.append(out.last_hidden_state[0, -1])
            past = getattr(out, "cache", None) or out.past_key_values
    return hidden


@pytest.mark.parametrize(("heads", "kv_heads"), [(4, 2), (4, 4), (2, 1)])
def test_static_forward_equals_transformers(heads, kv_heads):
    lm = qwen2(heads, kv_heads)
    assert supported(lm) is None
    fast = StaticQwen2(lm)
    rng = np.random.default_rng(heads * 10 + kv_heads)
    ids = torch.from_numpy(rng.integers(0, 300, 23))
    steps = rng.integers(0, 300, 40).tolist()
    want = hf_hidden(lm, ids, steps)
    with torch.inference_mode():
        cache = fast.new_cache(len(ids) + len(steps))
        got = [fast.forward(ids, cache)] + [fast.forward(torch.tensor([t]), cache) for t in steps]
        # a chunk after a prefix: causal inside the chunk, the whole prefix visible
        chunked = fast.new_cache(len(ids))
        fast.forward(ids[:9], chunked)
        tail = fast.forward(ids[9:], chunked)
    for w, g in zip(want, got):
        torch.testing.assert_close(g, w, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(tail, want[0], atol=1e-5, rtol=1e-5)
    assert cache.length == len(ids) + len(steps)
    with pytest.raises(ValueError, match="KV cache holds"), torch.inference_mode():
        fast.forward(torch.tensor([1]), cache)


def test_a_weight_changed_in_place_is_seen():
    lm = qwen2(4, 2, seed=1)

    owner = types.SimpleNamespace()
    ids = torch.arange(5, 17)
    first = static_model(owner, lm)
    assert static_model(owner, lm) is first  # kept between prompts
    with torch.no_grad():
        lm.model.layers[1].self_attn.k_proj.weight.mul_(1.5)  # what an optimizer step does
    second = static_model(owner, lm)
    assert second is not first
    with torch.inference_mode():
        got = second.forward(ids, second.new_cache(len(ids)))
    torch.testing.assert_close(got, hf_hidden(lm, ids, [])[0], atol=1e-5, rtol=1e-5)


def test_an_unsupported_model_generates_through_transformers():
    lm = qwen2(4, 2, use_sliding_window=True, sliding_window=4, max_window_layers=0)
    assert "sliding" in supported(lm)

    assert static_model(types.SimpleNamespace(), lm) is None


def test_shipped_generator_same_logits_on_both_backends():
    """The shipped demo generator: static and transformers forward give the same constrained logits
    for the same tokens, so both backends sample the same distribution; the static one is used."""
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import Sampling, _constrained_head, generate_tokens, prompt_ids

    generator = MotionGenerator.load(SHIPPED)
    lm = generator.base_lm()
    fast = static_model(generator, lm)
    assert fast is not None
    allowed, head, _ = _constrained_head(generator, lm)
    text = generator.vocab.tokenizer("text").encode("wave the right hand twice")
    tokens = list(generate_tokens(generator, {"text": text}, np.arange(10), 30, 30, Sampling(seed=3)))
    assert len(tokens) == 30 and tokens == list(generate_tokens(generator, {"text": text}, np.arange(10), 30, 30, Sampling(seed=3)))
    ids = torch.from_numpy(generator.id_map.to_rows(prompt_ids(generator, {"text": text}, np.arange(10))))
    steps = [int(allowed[t]) for t in tokens]
    want = hf_hidden(lm, ids, steps)
    with torch.inference_mode():
        cache = fast.new_cache(len(ids) + len(steps))
        got = [fast.forward(ids, cache)] + [fast.forward(torch.tensor([t]), cache) for t in steps]
    for w, g in zip(want, got):
        torch.testing.assert_close(torch.mv(head, g), torch.mv(head, w), atol=1e-4, rtol=1e-4)
    hf = list(generate_tokens(generator, {"text": text}, np.arange(10), 30, 30, Sampling(seed=3), backend="hf"))
    assert len(hf) == 30 and all(0 <= t < len(allowed) - 1 for t in hf)


def test_transformers_static_cache_backend_samples_what_the_dynamic_cache_does():
    """``backend="hf-static"`` (transformers' own StaticCache, the library's answer to the same
    problem, kept as the reference StaticQwen2 is measured against): sized for prompt + tokens,
    it generates the dynamic cache's tokens; an unknown backend is refused."""
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.sampling import Sampling, generate_tokens

    generator = MotionGenerator.load(SHIPPED)
    text = generator.vocab.tokenizer("text").encode("raise the left arm and wave")
    run = lambda backend: list(generate_tokens(generator, {"text": text}, np.arange(10), 40, 40, Sampling(seed=5), backend=backend))
    static_cache = run("hf-static")
    assert len(static_cache) == 40 and static_cache == run("hf")
    with pytest.raises(ValueError, match="backend must be one of"):
        run("compiled")
