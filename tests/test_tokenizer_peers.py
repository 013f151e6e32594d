"""bench/bench_tokenizers.py's peers at a tokenizer's bits: the linear code (principal directions,
uniformly quantised, at most 2**bits codes per token) and the retrieval codes."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from uniact_core.robot import g1

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
from bench_tokenizers import LinearCode, RetrievalCode, token_bits


def _low_rank_clips(rng, count: int, rank: int = 2, frames: int = 300) -> list[np.ndarray]:
    directions = rng.normal(size=(rank, 29)) * 0.15
    t = np.arange(frames)[:, None] / 30
    clips = []
    for _ in range(count):
        weights = np.sin(2 * np.pi * rng.uniform(0.3, 1.0, rank) * t + rng.uniform(0, 6, rank))
        clips.append(g1().default_pos + weights @ directions)
    return clips


def test_the_shipped_tokenizers_bits_are_log2_of_its_codes_per_token():
    bits, frames, fps = token_bits(Path(__file__).resolve().parent.parent / "models/tokenizers/motion")
    config = json.loads((Path(__file__).resolve().parent.parent / "models/tokenizers/motion/config.json").read_text())
    assert np.isclose(2**bits, np.prod(config["fsq"]["levels"])) and frames == config["fsq"]["downsample"]
    assert np.isclose(bits * fps / frames, 15 * np.log2(15360))  # 208.6 bits/s


def test_the_linear_code_spends_the_budget_and_reconstructs_a_low_rank_signal():
    rng = np.random.default_rng(0)
    train, held_out = _low_rank_clips(rng, 12), _low_rank_clips(np.random.default_rng(0), 12)[-2:]
    bits = float(np.log2(15360))
    code = LinearCode(train, bits, frames_per_token=2)
    assert np.prod(code.levels) <= 15360 and code.bits_per_token <= bits
    assert code.bits_per_token > bits - 0.5  # the budget is spent, not left over
    assert np.isclose(code.bits_per_second(30.0), code.bits_per_token * 15)
    swing = float(np.sqrt(((held_out[0] - held_out[0].mean(axis=0)) ** 2).mean()))
    rmse = float(np.sqrt(np.mean([((code.reconstruct(c) - c) ** 2).mean() for c in held_out])))
    assert rmse < 0.1 * swing  # two directions, 13.9 bits per two frames: a fine grid on each


def test_retrieval_codes_return_training_poses_within_the_budget():
    rng = np.random.default_rng(1)
    frames = np.concatenate(_low_rank_clips(rng, 4))
    per_frame = RetrievalCode(frames)
    assert np.allclose(per_frame.reconstruct(frames[:50]), frames[:50], atol=1e-6)
    assert np.allclose(per_frame.nearest(frames[:50])[1], 0.0, atol=2e-3)
    budget = RetrievalCode(frames, bits_per_token=8.0, frames_per_token=2)
    assert len(budget.poses) == 256 and np.isclose(budget.bits_per_second(30.0), 8 * 15)
    assert budget.reconstruct(frames[:51]).shape == (51, 29)
