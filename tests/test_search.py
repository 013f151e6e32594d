"""Verifier-guided decoding (issue 32): N = 1 is plain sampling bit for bit; with N > 1 each chunk is
the candidate the verifiers score best, decoded from the decoder's own state; a test-only modality
gets search by registering its verifier, with no core change."""


import numpy as np
import pytest
from conftest import registry_with_models, run_cli

from uniact_core.errors import UniactInputError
from uniact_core.hookspecs import hookimpl
from uniact_core.tokenizer import ModalityTokenizer
from uniact_core.verifier import Verifier, window_frames

SIDES = ("left", "right")


class Hand(ModalityTokenizer):
    """Which hand (test only): 2 codes, untimed, read from the dataset's texts."""

    name = "hand"
    order = 50

    @property
    def codebook_size(self):
        return 2

    def encode(self, raw):
        return np.full(3, SIDES.index(raw), dtype=np.int64)

    def dataset_inputs(self, dataset, record):
        return [side for side in SIDES if side in record.texts[0]][:1]


class HandVerifier(Verifier):
    """``exp(-|mean of joint 0 over the window - target|)``: a cheap, deterministic score that
    separates continuations. Records every call."""

    modality = "hand"

    def __init__(self):
        self.calls = []

    def score(self, condition, motion, t0, t1):
        a, b = window_frames(motion, t0, t1)
        target = 0.5 if condition == "left" else -0.5
        return float(np.exp(-abs(motion.dof_pos[a:b, 0].mean() - target)))

    def scores(self, condition, motions, t0, t1):
        values = super().scores(condition, motions, t0, t1)
        self.calls.append((condition, [m.dof_pos.copy() for m in motions], t0, t1, values))
        return values


class HandPlugin:
    def __init__(self):
        self.verifier = HandVerifier()

    @hookimpl
    def register_modalities(self, register):
        register(Hand())

    @hookimpl
    def register_verifiers(self, register):
        register(self.verifier)


@pytest.fixture(scope="module")
def hand(tiny_world):
    """A registry with the built-ins and the test-only modality and verifier, and a tiny generator trained with it."""
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    root, data, _ = tiny_world
    registry = registry_with_models(root / "models")
    plugin = HandPlugin()
    registry.add_plugin(plugin, "hand-plugin")
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)
    generator = train_generator(vocab, data, root / "gen-search", spec, GeneratorTraining(steps=30, batch_size=8, lr=2e-3, eval_steps=30, save_steps=30),
                                log=lambda *_: None)  # fmt: skip
    return registry, plugin.verifier, generator


def run_search(generator, conditions, search, seconds=2.0, seed=3):
    """Drive the pipeline's stream loop by hand, keeping the search's own record."""
    from uniact_core.generator.pipeline import Pipeline
    from uniact_core.generator.sampling import Sampling

    pipeline = Pipeline(generator, chunk=2)
    tokens = pipeline.tokens(conditions, seconds=seconds, sampling=Sampling(seed=seed), search=search)
    decoder = pipeline.target.stream_decoder()
    frames, chunks = [], []
    while True:
        chunk, decoded = pipeline.next_chunk(tokens, decoder)
        if not chunk:
            break
        chunks.append(chunk)
        frames.append(decoded)
    return tokens, chunks, frames


def test_one_candidate_is_plain_sampling_bit_for_bit(hand):
    from uniact_core.generator.pipeline import Pipeline, token_stream
    from uniact_core.generator.sampling import Sampling
    from uniact_core.generator.search import Search

    registry, _, generator = hand
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("left")}
    raws = {"hand": "left"}
    for seed in (0, 5):
        plain = list(token_stream(generator, conditions, seconds=2.0, sampling=Sampling(seed=seed)))
        one = list(
            token_stream(
                generator,
                conditions,
                seconds=2.0,
                sampling=Sampling(seed=seed),
                search=Search(1, raws, registry=registry),
            )
        )
        assert one == plain and plain
        # and the same frames through generate()
        a = Pipeline(generator).generate(conditions, seconds=2.0, sampling=Sampling(seed=seed))
        b = Pipeline(generator).generate(
            conditions, seconds=2.0, sampling=Sampling(seed=seed), search=Search(1, raws, registry=registry)
        )
        np.testing.assert_array_equal(a.dof_pos, b.dof_pos)
    # a modality without a verifier is not scored: nothing to search with is plain sampling too
    text = generator.vocab.tokenizer(generator.vocab.text_modality)
    tc = {text.name: text.encode("wave the left hand")}
    unverified = Search(4, {text.name: "wave the left hand"}, registry=registry)
    if registry.verifier(text.name) is None:
        assert not unverified.active()
        assert list(token_stream(generator, tc, seconds=2.0, search=unverified)) == list(
            token_stream(generator, tc, seconds=2.0)
        )
    # weight 0 switches a verifier off
    assert not Search(4, raws, {"hand": 0.0}, registry=registry).active()


def test_each_chunk_is_the_best_scored_candidate_decoded_from_the_decoders_state(hand):
    from uniact_core.generator.search import Search

    registry, verifier, generator = hand
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("left")}
    verifier.calls.clear()
    tokens, chunks, frames = run_search(generator, conditions, Search(4, {"hand": "left"}, registry=registry))
    assert chunks and len(tokens.chosen) >= len(chunks)
    calls = verifier.calls
    assert all(c[0] == "left" for c in calls)  # the raw condition, as encode takes it
    done = np.zeros(
        (0, generator.vocab.tokenizer(generator.spec.target_modality).decode(np.asarray(chunks[0])).dof_pos.shape[1])
    )
    fps = float(generator.vocab.tokenizer(generator.spec.target_modality).feature_fps)
    for k, (chunk_frames, call) in enumerate(zip(frames, calls)):
        _, motions, t0, t1, values = call
        best = tokens.chosen[k]
        assert best == int(np.argmax(values))  # the best score is kept (the first on a tie)
        assert t0 == pytest.approx(len(done) / fps) and t1 == pytest.approx((len(done) + len(chunk_frames)) / fps)
        # every candidate continues the frames chosen so far; the kept one is what the stream decodes
        for m in motions:
            np.testing.assert_array_equal(m[: len(done)], done)
        np.testing.assert_allclose(motions[best][len(done) :], chunk_frames, atol=1e-6)
        done = np.concatenate([done, chunk_frames])
    # the kept chunks, decoded in batches beside their rivals, are one offline decode of the tokens kept
    offline = generator.vocab.tokenizer(generator.spec.target_modality).decode(np.concatenate(chunks)).dof_pos
    np.testing.assert_allclose(done, offline, atol=1e-5)
    # the search is deterministic
    _, again_chunks, _ = run_search(generator, conditions, Search(4, {"hand": "left"}, registry=registry))
    assert again_chunks == chunks


def test_search_raises_the_verifier_score(hand):
    """The kept chunks score better on the verifier than plain sampling's (same seeds, 8 candidates)."""
    from uniact_core.generator.pipeline import Pipeline
    from uniact_core.generator.sampling import Sampling
    from uniact_core.generator.search import Search
    from uniact_core.motion import MotionClip

    registry, verifier, generator = hand
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("left")}
    fps = float(Pipeline(generator).target.feature_fps)

    def mean_score(clip: MotionClip) -> float:
        return verifier.score("left", clip, 0.0, clip.num_frames / fps)

    plain, searched = [], []
    for seed in range(3):
        plain.append(mean_score(Pipeline(generator).generate(conditions, seconds=2.0, sampling=Sampling(seed=seed))))
        clip = Pipeline(generator).generate(
            conditions, seconds=2.0, sampling=Sampling(seed=seed), search=Search(8, {"hand": "left"}, registry=registry)
        )
        searched.append(mean_score(clip))
    assert np.mean(searched) > np.mean(plain)


def test_candidate_zero_does_not_depend_on_how_many_run_beside_it(hand):
    """Candidates sample side by side in one batch: with every score tied the first is kept, and it is
    the same continuation whether 2 or 3 rows run (the forked cache keeps each row its own)."""
    from uniact_core.generator.search import Search

    _, _, generator = hand

    class Tie(HandVerifier):
        def score(self, condition, motion, t0, t1):
            return 0.5

    class TiedRegistry:  # all Search reads of a registry
        def verifier(self, modality):
            return Tie()

    tied = TiedRegistry()
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("right")}
    a = run_search(generator, conditions, Search(2, {"hand": "right"}, registry=tied))[1]
    b = run_search(generator, conditions, Search(3, {"hand": "right"}, registry=tied))[1]
    assert a == b and a


def test_a_horizon_scores_and_keeps_that_much_motion_per_decision(hand):
    """With a horizon each decision samples, scores and keeps horizon seconds of motion (the last one
    what is left): the verifier sees windows that long, and the chunks the pipeline decodes are them."""
    from uniact_core.generator.search import Search

    registry, verifier, generator = hand
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("left")}
    rate = float(generator.vocab.tokenizer(generator.spec.target_modality).token_rate)
    horizon = 8 / rate  # 8 tokens, where the pipeline's chunk is 2
    verifier.calls.clear()
    _, chunks, _ = run_search(generator, conditions, Search(3, {"hand": "left"}, registry=registry, horizon=horizon))
    assert chunks and all(len(c) == 8 for c in chunks[:-1]) and 1 <= len(chunks[-1]) <= 8
    target = generator.vocab.tokenizer(generator.spec.target_modality)
    fps, done = float(target.feature_fps), 0
    windows = {(round(c[2], 6), round(c[3], 6)) for c in verifier.calls}  # candidates of one length share a call
    for chunk in chunks:  # the window scored for each decision is the chunk it kept
        frames = target.downsample * len(chunk)
        assert (round(done / fps, 6), round((done + frames) / fps, 6)) in windows
        done += frames
    assert len({t0 for t0, _ in windows}) == len(chunks)  # one decision per kept chunk
    with pytest.raises(UniactInputError, match="horizon"):
        Search(3, {"hand": "left"}, horizon=-1.0)
    with pytest.raises(UniactInputError, match="horizon"):
        Search(3, {"hand": "left"}, horizon=float("nan"))


def test_search_option_is_checked():
    from uniact_core.generator.search import check_search, weights_of

    assert check_search(4) == 4
    for bad in (0, -1, 2.5, True, 1000):
        with pytest.raises(UniactInputError):
            check_search(bad)
    assert weights_of(["music=2", "text=0"]) == {"music": 2.0, "text": 0.0}
    with pytest.raises(UniactInputError):
        weights_of(["music"])
    result = run_cli("generate", "--text", "wave", "--search", "0", "--out", "/tmp/never.npz")
    assert result.returncode == 2 and "--search must be a whole number" in result.stderr
    for args in (["generate", "--text", "wave", "--search", "4", "--search-horizon", "-1", "--out", "/tmp/never.npz"],
                 ["eval", "latency", "--search", "0"], ["eval", "latency", "--guidance", "nan"],
                 ["eval", "latency", "--search", "2", "--search-horizon", "20"],
                 ["serve", "--search", "4", "--search-horizon", "11", "--port", "0"]):  # fmt: skip
        result = run_cli(*args)
        assert result.returncode == 2 and "Traceback" not in result.stderr, args


def test_server_instruction_field(hand):
    """``search`` in an instruct message: checked before the instruction starts, then the token stream
    the session decodes is the search's (scored through a decoder of its own)."""
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.server import StreamServer

    registry, verifier, generator = hand
    server = StreamServer(generator, ServerConfig())
    with pytest.raises(Exception, match="search must be a whole number"):
        server.conditions.prepare({"text": "wave the left hand", "search": 0})
    assert server.conditions.search({}, {}) is None and server.conditions.search({"search": 1}, {}) is None
    with pytest.raises(Exception, match="search_horizon must be in"):
        server.conditions.prepare({"text": "wave the left hand", "search": 2, "search_horizon": -1})
    assert server.conditions.search({"search": 2, "search_horizon": 1.5}, {}).horizon == 1.5
    assert StreamServer(generator, ServerConfig(search=2, search_horizon=0.5)).conditions.search({}, {}).horizon == 0.5
    search = server.conditions.search({"search": 3}, {"hand": "left"})
    assert search.n == 3 and search.horizon == 0.0
    search.registry = registry  # the test-only verifier lives in this registry, not the loaded plugins
    conditions = {"hand": generator.vocab.tokenizer("hand").encode("left")}
    verifier.calls.clear()
    tokens = list(server.token_stream(conditions, [], 2.0, 0.0, 0, None, search))
    assert tokens and verifier.calls and len(verifier.calls[0][1]) == 3
