"""The one generation pipeline (uniact_core.generator.pipeline) and its logits processors.

The processor chain of the default sampling must be the fused sampler it replaced, draw for
draw; a constraint is added as a processor without touching the loop; the pipeline's clip is
the token loop decoded through the streaming decoder; its chunk step is the place a search over
continuations plugs in.
"""

from __future__ import annotations

import numpy as np
import pytest
import torch


def fused_sample(logits: torch.Tensor, temperature: float, top_k: int, top_p: float, rng: torch.Generator) -> int:
    """The sampler before the processors (generator/sampling.py until the pipeline), verbatim."""
    if temperature <= 0:
        return int(torch.argmax(logits))
    logits = logits / temperature
    if top_k and top_k < logits.numel():
        values, index = torch.topk(logits, top_k)
    else:
        values, index = torch.sort(logits, descending=True)
    probs = torch.softmax(values, dim=-1)
    if top_p < 1.0:
        cut = torch.cumsum(probs, 0) - probs > top_p
        probs[cut] = 0.0
    return int(index[torch.multinomial(probs / probs.sum(), 1, generator=rng)])


@pytest.mark.parametrize("temperature,top_k,top_p", [(0.8, 50, 0.95), (0.0, 50, 0.95), (1.3, 0, 0.9), (0.8, 50, 1.0),
                                                     (0.5, 1, 0.95), (1.0, 0, 1.0), (0.8, 5000, 0.5)])  # fmt: skip
def test_processors_draw_what_the_fused_sampler_drew(temperature, top_k, top_p):
    from uniact_core.generator.sampling import Candidates, Sampling, Step, draw

    sampling = Sampling(temperature=temperature, top_k=top_k, top_p=top_p)
    chain = sampling.processors()
    ours, theirs = torch.Generator().manual_seed(7), torch.Generator().manual_seed(7)
    gen = torch.Generator().manual_seed(0)
    for step in range(300):
        logits = torch.randn(1200, generator=gen) * 3
        min_tokens = 150
        here = Step(step, min_tokens, 1199)
        reference = logits.clone()
        if step < min_tokens:
            reference[1199] = -torch.inf
        candidates = Candidates(logits.clone())
        for process in chain:
            candidates = process(here, candidates)
        assert draw(candidates, ours) == fused_sample(reference, temperature, top_k, top_p, theirs)


def test_a_constraint_is_a_processor(trained):
    """A caller's constraint (here: codes below 24 only) rides in Sampling; the loop is unchanged."""
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.pipeline import token_stream
    from uniact_core.generator.sampling import Candidates, Sampling
    from uniact_core.vocabulary import build_vocabulary

    class LowCodes:
        def __call__(self, step, c: Candidates) -> Candidates:
            c.scores[24:-1] = -torch.inf  # the last allowed row is <EOM>
            return c

    root, registry, _ = trained
    generator = MotionGenerator.load(root / "gen", build_vocabulary("substitute", registry))
    text = generator.vocab.tokenizer("text").encode("wave the right hand")
    for seed in range(3):
        codes = list(token_stream(generator, {"text": text}, seconds=3.0, min_seconds=3.0,
                                  sampling=Sampling(seed=seed, constraints=(LowCodes(),))))  # fmt: skip
        assert len(codes) == 45 and max(codes) < 24


def test_generate_is_the_token_loop_decoded(trained):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.pipeline import Pipeline, generate, stream, token_rates
    from uniact_core.generator.sampling import Sampling, generate_tokens, stream_frames
    from uniact_core.vocabulary import build_vocabulary

    root, registry, _ = trained
    vocab = build_vocabulary("substitute", registry)
    generator = MotionGenerator.load(root / "gen", vocab)
    assert token_rates(vocab)["text"] is None and token_rates(vocab)["motion"] == 15.0
    text = vocab.tokenizer("text").encode("wave the left hand")
    target = vocab.tokenizer("motion")
    for seed in range(3):
        tokens = list(generate_tokens(generator, {"text": text}, None, 45, 0, Sampling(seed=seed)))
        frames = np.concatenate(list(stream_frames(iter(tokens), target.stream_decoder(), chunk=2)))
        clip = generate(generator, {"text": text}, seconds=3.0, sampling=Sampling(seed=seed))
        np.testing.assert_array_equal(clip.dof_pos, frames)
        assert clip.fps == target.feature_fps and clip.meta["conditions"] == ["text"]
        chunks = list(stream(generator, {"text": text}, chunk=3, seconds=3.0, sampling=Sampling(seed=seed)))
        assert all(len(c) == 3 * target.downsample for c in chunks[:-1])

    class Recording(Pipeline):  # the extension point: every chunk passes through next_chunk
        calls = 0

        def next_chunk(self, tokens, decoder):
            Recording.calls += 1
            return super().next_chunk(tokens, decoder)

    again = Recording(generator, chunk=4).generate({"text": text}, seconds=3.0, sampling=Sampling(seed=2))
    np.testing.assert_allclose(again.dof_pos, clip.dof_pos, atol=1e-5)  # other chunk sizes, the same frames
    assert Recording.calls == -(-len(tokens) // 4) + 1  # each chunk, then the empty one that ends it


def test_an_immediate_end_is_an_empty_motion_error(trained):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.pipeline import EmptyMotionError, generate
    from uniact_core.generator.sampling import Candidates, Sampling
    from uniact_core.vocabulary import build_vocabulary

    def end_now(step, c: Candidates) -> Candidates:
        c.scores[:-1] = -torch.inf
        return c

    root, registry, _ = trained
    generator = MotionGenerator.load(root / "gen", build_vocabulary("substitute", registry))
    text = generator.vocab.tokenizer("text").encode("wave")
    with pytest.raises(EmptyMotionError, match="before producing any frame"):
        generate(generator, {"text": text}, sampling=Sampling(constraints=(end_now,)))
