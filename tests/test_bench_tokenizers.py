"""bench/bench_tokenizers.py's linear peer: k principal directions of the training frames."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from uniact_core.dataset.format import Sample, write_dataset
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
from bench_tokenizers import linear_baselines


def test_the_linear_peer_is_exact_with_as_many_directions_as_the_motion_has(tmp_path):
    """Motion built from 3 joint-space directions: 3 numbers per frame reconstruct held-out clips
    exactly, 2 do not; the basis comes from the train split only."""
    rng = np.random.default_rng(0)
    directions = rng.normal(size=(3, 29)) * 0.2
    t = np.arange(120)[:, None] / 30

    def clip():
        weights = np.sin(2 * np.pi * rng.uniform(0.3, 1.2, 3) * t + rng.uniform(0, 6, 3))
        return MotionClip(g1().default_pos + weights @ directions, 30.0)

    samples = [Sample("motion", f"c{i}", clip()) for i in range(8)]
    splits = {f"motion:c{i}": ("test" if i < 2 else "train") for i in range(8)}
    data = write_dataset(tmp_path / "d", samples, {"name": "d", "scale": "test"}, seed=0, splits=splits)
    held_out = [s.motion for s in samples[:2]]
    scores = linear_baselines(data, held_out, [2, 3])
    assert scores[3]["joint_rmse_rad"] < 1e-6 and scores[3]["mpjpe_cm"] < 1e-4
    assert scores[2]["joint_rmse_rad"] > 0.01
