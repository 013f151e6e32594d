"""The TMR-style evaluator: learns to retrieve, masks near-duplicate negatives, is reproducible."""

import numpy as np
import pytest
import torch

from uniact_core.dataset import Dataset
from uniact_core.evaluation.evaluator import (
    Evaluator,
    EvaluatorConfig,
    info_nce,
    load_pairs,
    negative_mask,
    retrieval,
    train_evaluator,
)
from uniact_core.sentence_encoder import SentenceEmbedder

SMALL = {"d_model": 64, "layers": 2, "heads": 4, "ff_dim": 128, "latent_dim": 64, "text_hidden": 128, "fps": 10.0,
             "max_frames": 100, "batch_size": 32, "lr": 1e-3, "modalities": ("text",)}  # fmt: skip


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    from uniact_ua_net_mini.synth import synthesize

    return synthesize(tmp_path_factory.mktemp("eval") / "tiny", "tiny", 0, log=lambda *a, **k: None)


@pytest.fixture(scope="session")
def embedder():
    return SentenceEmbedder.shared()


@pytest.fixture(scope="session")
def trained(tiny_dataset, embedder, tmp_path_factory):
    out = tmp_path_factory.mktemp("evaluator")
    cfg = EvaluatorConfig(steps=60, seed=0, **SMALL)
    evaluator, info = train_evaluator(tiny_dataset, out, cfg, log=None, embedder=embedder, eval_every=10**9)
    return evaluator, info, out


def test_sentence_embeddings_see_paraphrases(embedder):
    e = embedder(["wave your left hand", "wave with your left hand", "jump forward twice"])
    assert e.shape == (3, 384)
    np.testing.assert_allclose(np.linalg.norm(e, axis=1), 1.0, atol=1e-5)
    assert e[0] @ e[1] > 0.8 > e[0] @ e[2]


def test_negative_mask_drops_near_duplicates_only():
    e = torch.tensor([[1.0, 0.0], [0.95, 0.05], [0.0, 1.0], [0.62, 0.78]])
    mask = negative_mask(e, 0.8)
    expected = torch.zeros(4, 4, dtype=torch.bool)
    expected[0, 1] = expected[1, 0] = True  # cosine 0.9986; every other pair is below 0.8 (max 0.78)
    assert torch.equal(mask, expected)
    assert not mask.diagonal().any()
    groups = negative_mask(e, 0.99, groups=["a", "b", "c", "a"])
    assert groups[0, 3] and groups[3, 0] and groups[0, 1] and not groups[1, 2]
    # a masked negative does not change the loss; an unmasked one does
    m = torch.nn.functional.normalize(torch.randn(4, 8), dim=-1)
    t = m.clone()
    t[1] = m[0]  # text 1 duplicates text 0: without the mask the pair (0, 1) is a hard negative
    plain = info_nce(m, t, 0.1)
    masked = info_nce(m, t, 0.1, negative_mask(t, 0.8))
    assert masked < plain


def test_training_retrieves_well_above_chance(trained, tiny_dataset):
    evaluator, info, _ = trained
    pairs = load_pairs(Dataset(tiny_dataset), "train", ("text",), evaluator.config.fps)
    assert len(pairs.inputs) >= 32
    result = retrieval(evaluator, pairs)
    assert result["r1"] > 0.3  # chance is 1/32
    assert result["r3"] >= result["r2"] >= result["r1"]
    assert "test" in info and info["train_clips"] == len(pairs.inputs)


def test_features_shapes_and_norms(trained, tiny_dataset):
    evaluator = trained[0]
    ds = Dataset(tiny_dataset)
    clips = [ds.motion(r) for r in ds.select("text", "train")[:5]]
    m = evaluator.motion_features(clips)
    t = evaluator.text_features(["wave your left hand", "walk forward"])
    assert m.shape == (5, 64) and t.shape == (2, 64)
    np.testing.assert_allclose(np.linalg.norm(m, axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-5)
    # long clips: a centred window, any frame rate
    long = ds.motion(ds.select("music")[0])
    assert np.isfinite(evaluator.motion_features([long, long.resample(60.0)])).all()


def test_checkpoint_round_trip(trained, tiny_dataset, embedder):
    evaluator, _, out = trained
    assert (out / "evaluator.pt").stat().st_size < 5 * 2**20
    assert not (out / "training_state.pt").exists()
    loaded = Evaluator.load(out, embedder=embedder)
    ds = Dataset(tiny_dataset)
    clips = [ds.motion(r) for r in ds.select("text", "test")[:4]]
    np.testing.assert_array_equal(loaded.motion_features(clips), evaluator.motion_features(clips))
    texts = ["raise both arms", "turn around"]
    np.testing.assert_array_equal(loaded.text_features(texts), evaluator.text_features(texts))


def test_same_seed_same_features_and_resume(tiny_dataset, embedder, tmp_path):
    ds = Dataset(tiny_dataset)
    clips = [ds.motion(r) for r in ds.select("text", "test")[:4]]
    texts = ["wave your right hand"]

    def run(out, seed, steps=8):
        cfg = EvaluatorConfig(steps=steps, seed=seed, checkpoint_every=4, **SMALL)
        ev, _ = train_evaluator(tiny_dataset, out, cfg, log=None, embedder=embedder, eval_every=10**9)
        return ev.motion_features(clips), ev.text_features(texts)

    a, b, c = run(tmp_path / "a", 0), run(tmp_path / "b", 0), run(tmp_path / "c", 1)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert not np.allclose(a[0], c[0])
    # an interrupted run (state left at step 4) resumes to the same result
    import shutil

    from uniact_core.evaluation import evaluator as E

    cfg = EvaluatorConfig(steps=8, seed=0, checkpoint_every=4, **SMALL)
    real_save = E.Evaluator.save

    def crash(*args, **kwargs):
        raise RuntimeError("interrupted")

    E.Evaluator.save = crash
    try:
        with pytest.raises(RuntimeError):
            train_evaluator(tiny_dataset, tmp_path / "d", cfg, log=None, embedder=embedder, eval_every=10**9)
    finally:
        E.Evaluator.save = real_save
    assert (tmp_path / "d" / "training_state.pt").exists()
    logs = []
    ev, _ = train_evaluator(tiny_dataset, tmp_path / "d", cfg, log=logs.append, embedder=embedder, eval_every=10**9)
    assert any("resuming at step 4" in line for line in logs)
    np.testing.assert_allclose(ev.motion_features(clips), a[0], atol=1e-5)
    shutil.rmtree(tmp_path / "d")


def test_a_joint_that_never_moves_is_not_a_yardstick():
    """Its spread is floored: a few hundredths of a radian of noise on it is not a 20-sigma input."""
    from uniact_core.evaluation.evaluator import STD_FLOOR, input_stats

    rng = np.random.default_rng(0)
    frames = rng.normal(0.0, 0.3, (2000, 58)).astype(np.float32)
    frames[:, 0] = 0.2  # a joint held still
    frames[:, 29] = 0.0  # and its velocity
    mean, std = input_stats(frames)
    assert mean[0] == pytest.approx(0.2, abs=1e-5)
    assert std[0] == pytest.approx(STD_FLOOR[0]) and std[29] == pytest.approx(STD_FLOOR[1])
    assert std[1:29] == pytest.approx(0.3, rel=0.1) and std[30:] == pytest.approx(0.3, rel=0.1)
