import numpy as np
import pytest

from uniact_core.dataset.compose import compose_body_parts
from uniact_core.dataset.noise import NoiseModel
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def test_noise_statistics_match_the_paper():
    rng = np.random.default_rng(0)
    model = NoiseModel(p_burst=0.0, p_jitter=0.0)
    base = model.sample((20_000, 29), rng)
    assert base.std() == pytest.approx(0.01, rel=0.02)
    jitter_only = NoiseModel(sigma_base=0.0, p_burst=0.0).sample((20_000, 29), rng)
    spikes = np.abs(jitter_only) > 0
    assert spikes.mean() == pytest.approx(0.001, rel=0.1)
    assert jitter_only[spikes].std() == pytest.approx(0.3, rel=0.1)
    bursts = NoiseModel(sigma_base=0.0, p_jitter=0.0).sample((20_000, 29), rng)
    active = np.abs(bursts).sum(axis=1) > 0
    # bursts start on 5% of frames and last 8–20 frames: most frames are touched by one,
    # and a burst is smooth (neighbouring frames correlate strongly).
    assert 0.3 < active.mean() < 0.9
    d = bursts[:, 0]
    assert np.corrcoef(d[:-1], d[1:])[0, 1] > 0.8


def test_noise_is_seeded_and_scaled():
    clip = MotionClip(np.zeros((300, 29)), 30.0)
    a = NoiseModel(scale=1.0).apply(clip, np.random.default_rng(3))
    b = NoiseModel(scale=1.0).apply(clip, np.random.default_rng(3))
    c = NoiseModel(scale=8.0).apply(clip, np.random.default_rng(3))
    np.testing.assert_array_equal(a.dof_pos, b.dof_pos)
    np.testing.assert_allclose(c.dof_pos, 8 * a.dof_pos, rtol=1e-4, atol=1e-6)
    assert c.meta["noise_scale"] == 8.0


def test_compose_takes_upper_from_a_and_lower_from_b():
    spec = g1()
    upper = MotionClip(np.full((60, 29), 0.3), 30.0, meta={"id": "wave"})
    lower = MotionClip(np.full((90, 29), -0.1), 30.0, root_pos=np.zeros((90, 3)), root_quat=np.tile([1.0, 0, 0, 0], (90, 1)))
    out = compose_body_parts(upper, lower, blend_seconds=0.5)
    assert out.num_frames == 90 and out.root_pos is not None
    np.testing.assert_allclose(out.dof_pos[:, spec.lower_body], -0.1)
    np.testing.assert_allclose(out.dof_pos[:60, ~spec.lower_body], 0.3)
    # after A ends, the upper body eases back to the default stance, without a jump
    np.testing.assert_allclose(out.dof_pos[-1, ~spec.lower_body], spec.default_pos[~spec.lower_body], atol=1e-6)
    assert np.abs(np.diff(out.dof_pos[:, ~spec.lower_body], axis=0)).max() < 0.1
