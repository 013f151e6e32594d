"""Evaluation metrics on cases with known answers."""

import numpy as np
import pytest

from uniact_core.evaluation import metrics as M
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def gaussian(n, d, seed, shift=0.0):
    return np.random.default_rng(seed).standard_normal((n, d)) + shift


def test_fid_identical_sets_is_zero():
    x = gaussian(500, 8, 0)
    assert M.fid(x, x) == pytest.approx(0.0, abs=1e-6)


def test_fid_of_shifted_gaussians_is_squared_shift():
    mu = np.zeros(4)
    cov = np.diag([1.0, 2.0, 0.5, 3.0])
    shift = np.array([1.0, -2.0, 0.5, 0.0])
    assert M.frechet_distance(mu, cov, mu + shift, cov) == pytest.approx(float(shift @ shift), abs=1e-8)
    # covariance term: Tr(S1 + S2 - 2 sqrt(S1 S2)) for diagonal S = sum (sqrt(a) - sqrt(b))^2
    a, b = np.diag([1.0, 4.0]), np.diag([4.0, 9.0])
    assert M.frechet_distance(np.zeros(2), a, np.zeros(2), b) == pytest.approx(1.0 + 1.0, abs=1e-8)
    # samples: close to the shift squared
    x, y = gaussian(4000, 3, 1), gaussian(4000, 3, 2, shift=2.0)
    assert M.fid(x, y) == pytest.approx(12.0, rel=0.05)


def test_fid_survives_singular_covariances():
    x = np.zeros((50, 6))
    x[:, 0] = np.random.default_rng(0).standard_normal(50)  # rank-1 covariance
    value = M.fid(x, x + 1.0)
    assert np.isfinite(value) and value == pytest.approx(6.0, abs=1e-3)
    with pytest.raises(ValueError):
        M.fid(np.full((3, 2), np.nan), x[:, :2])


def test_diversity():
    assert M.diversity(np.ones((400, 5)), seed=0) == 0.0
    # two clusters at distance 2: half the random pairs straddle them
    x = np.concatenate([np.zeros((500, 2)), np.tile([2.0, 0.0], (500, 1))])
    assert M.diversity(x, seed=0) == pytest.approx(1.0, abs=0.2)
    assert M.diversity(x, seed=3) == M.diversity(x, seed=3)
    assert np.isfinite(M.diversity(np.random.default_rng(0).random((10, 3)), seed=0))  # < 300 samples: with replacement


def test_r_precision_and_mm_dist():
    x = np.random.default_rng(0).standard_normal((96, 16))
    r = M.r_precision(x, x)
    np.testing.assert_allclose(r, [1.0, 1.0, 1.0])
    assert M.mm_dist(x, x) == 0.0
    # random pairing: near chance (k/32)
    y = np.random.default_rng(1).standard_normal((3200, 16))
    z = np.random.default_rng(2).standard_normal((3200, 16))
    np.testing.assert_allclose(M.r_precision(y, z), [1 / 32, 2 / 32, 3 / 32], atol=0.012)
    # each query's motion is its second-nearest: top-1 = 0, top-2 = 1
    q = np.arange(32, dtype=float)[:, None] * 10.0
    shifted = q + 6.0  # true motion of i at +6, the motion of i-1 at distance 4
    r = M.r_precision(q, shifted, seed=None)
    assert r[0] == pytest.approx(1 / 32) and r[1] == 1.0  # query 0 has no i-1: hit at top-1
    assert M.mm_dist(q, shifted) == pytest.approx(6.0)
    with pytest.raises(ValueError):
        M.r_precision(x[:10], x[:10])


def test_multimodality():
    same = np.tile(np.random.default_rng(0).standard_normal((5, 1, 4)), (1, 30, 1))
    assert M.multimodality(same, seed=0) == 0.0
    spread = np.zeros((3, 30, 2))
    spread[:, 15:, 0] = 1.0  # half the repeats one unit away
    assert 0.0 < M.multimodality(spread, seed=0) <= 1.0


def test_replicate_reports_mean_and_95_interval():
    rep = M.replicate(lambda s: float(np.random.default_rng(s).normal()), n=20, seed=0)
    assert rep.values.shape == (20,)
    assert rep.mean == pytest.approx(rep.values.mean())
    assert rep.interval == pytest.approx(1.96 * rep.values.std() / np.sqrt(20))
    assert M.replicate(lambda s: 3.0, n=5).interval == 0.0
    d = M.replicate(lambda s: {"a": s % 2, "r": np.array([1.0, 2.0])}, n=4, seed=1)
    np.testing.assert_allclose(d["r"].mean, [1.0, 2.0])
    again = M.replicate(lambda s: float(np.random.default_rng(s).normal()), n=20, seed=0)
    np.testing.assert_array_equal(again.values, rep.values)
    assert "±" in str(rep)


def test_root_rmse():
    t = np.linspace(0, 1, 50)
    path = np.stack([t, t, np.zeros_like(t)], axis=1)
    assert M.root_rmse(path, path) == 0.0
    assert M.root_rmse(path + [0.3, 0.4, 5.0], path) == pytest.approx(0.5)  # z ignored by default
    assert M.root_rmse(path[:10] + [1.0, 0.0, 0.0], path) == pytest.approx(1.0)  # cut to the shorter


def test_genre_score():
    rng = np.random.default_rng(0)
    centers = {"a": [0.0, 0.0], "b": [10.0, 0.0], "c": [0.0, 10.0]}
    genres = [g for g in centers for _ in range(20)]
    tight = np.array([centers[g] for g in genres]) + 0.1 * rng.standard_normal((60, 2))
    assert M.genre_score(tight, genres) > 20
    shuffled = rng.standard_normal((60, 2))
    assert M.genre_score(shuffled, genres) == pytest.approx(1.0, abs=0.15)
    within, between = M.genre_distances(np.array([[0.0], [1.0], [5.0], [5.0]]), ["a", "a", "b", "b"])
    assert within == pytest.approx(0.5) and between == pytest.approx((5 + 5 + 4 + 4) / 4)
    assert M.genre_accuracy(tight, genres, tight, genres) == 1.0
    with pytest.raises(ValueError):
        M.genre_score(tight[:2], ["a", "b"])


def test_mpjpe_and_velocity_error_of_clips():
    spec = g1()
    n = 20
    base = np.tile(spec.default_pos, (n, 1))
    ref = MotionClip(base, 30.0)
    assert M.mpjpe_clips(ref, ref) == 0.0
    assert M.velocity_error_clips(ref, ref) == 0.0
    # a tracked robot walking and turning, same posture: no error (root-relative, pelvis frame)
    yaw = np.linspace(0, 1.0, n)
    quat = np.stack([np.cos(yaw / 2), 0 * yaw, 0 * yaw, np.sin(yaw / 2)], axis=1)
    robot = MotionClip(base, 30.0, root_pos=np.stack([yaw, yaw, 0.8 + 0 * yaw], 1), root_quat=quat)
    assert M.mpjpe_clips(robot, ref) == pytest.approx(0.0, abs=1e-6)
    bent = base.copy()
    bent[:, spec.index("left_elbow_joint")] += 0.5
    err = M.mpjpe_clips(MotionClip(bent, 30.0), ref)
    assert 0.001 < err < 0.1  # a few cm: one forearm and hand moved
    assert M.velocity_error_clips(MotionClip(bent, 30.0), ref) == pytest.approx(0.0, abs=1e-9)  # constant offset
    # a 60 fps clip is resampled to the reference's rate before comparing
    assert M.mpjpe_clips(MotionClip(np.tile(spec.default_pos, (40, 1)), 60.0), ref) == pytest.approx(0.0, abs=1e-9)


def test_success_rules():
    assert M.is_success("pose", fell=False, mpjpe=0.79)
    assert not M.is_success("pose", fell=False, mpjpe=0.8)
    assert not M.is_success("pose", fell=True, mpjpe=0.1)
    assert M.is_success("path", fell=False, rmse=0.99)
    assert not M.is_success("path", fell=False, rmse=1.0)
    assert M.is_success("upright", fell=False) and not M.is_success("upright", fell=True)
    with pytest.raises(ValueError):
        M.is_success("text", fell=False)
    assert M.success_rate([True, False, True, True]) == 75.0
