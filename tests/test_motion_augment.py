"""Motion augmentation: mirroring follows the G1's geometry, speed and amplitude stay physical."""

import numpy as np
from uniact_motion.augment import MotionAugmentation, mirror, mirror_map

from uniact_core.kinematics import G1Kinematics
from uniact_core.robot import g1


def test_mirror_maps_the_joint_limits_onto_themselves():
    spec = g1()
    source, sign = mirror_map()
    lower = np.where(sign > 0, spec.lower[source], -spec.upper[source])
    upper = np.where(sign > 0, spec.upper[source], -spec.lower[source])
    assert np.allclose(lower, spec.lower) and np.allclose(upper, spec.upper)
    assert sorted(source) == list(range(spec.num_dof))


def test_mirrored_pose_is_the_reflected_body():
    spec = g1()
    rng = np.random.default_rng(0)
    pose = rng.uniform(spec.lower, spec.upper) * 0.5
    kin = G1Kinematics()
    names = list(kin.body_names)
    positions, _ = kin.forward(pose)
    mirrored, _ = kin.forward(mirror(pose))
    for i, name in enumerate(names):
        twin = name.replace("left_", "\0").replace("right_", "left_").replace("\0", "right_")
        expected = positions[names.index(twin)] * np.array([1.0, -1.0, 1.0])  # reflect y in the pelvis frame
        assert np.allclose(mirrored[i], expected, atol=1e-4), name
    assert np.allclose(mirror(mirror(pose)), pose)


def test_augmentation_keeps_shape_limits_and_motion():
    spec = g1()
    t = np.arange(120)[:, None] / 30.0
    window = 0.4 * np.sin(2 * np.pi * t + np.arange(29)[None] * 0.3)
    window = np.clip(window, spec.lower, spec.upper)[None].repeat(8, axis=0)
    out = MotionAugmentation()(window, 64, np.random.default_rng(1))
    assert out.shape == (8, 64, 29)
    assert (out >= spec.lower - 1e-6).all() and (out <= spec.upper + 1e-6).all()
    assert out.std(axis=1).mean() > 0.1  # still moving
    slow = MotionAugmentation(mirror=0.0, speed=(0.8, 0.8), amplitude=(1.0, 1.0))(window, 64, np.random.default_rng(2))
    fast = MotionAugmentation(mirror=0.0, speed=(1.25, 1.25), amplitude=(1.0, 1.0))(window, 64, np.random.default_rng(2))
    speed = lambda x: np.abs(np.diff(x, axis=1)).mean()
    assert speed(fast) / speed(slow) > 1.4  # 1.25 / 0.8 = 1.56


def test_waist_swap_takes_another_windows_waist_and_leaves_the_rest():
    """With ``waist_swap`` a window's three waist joints come from another window of the batch, so a
    decoder cannot learn to predict the waist from the body; every other joint stays its own."""
    from uniact_motion.augment import waist_columns

    names = g1().joint_names
    assert [names[j] for j in waist_columns()] == ["waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint"]
    windows = np.zeros((6, 40, 29), dtype=np.float32) + (np.arange(6, dtype=np.float32) * 0.01)[:, None, None]
    keep = {"mirror": 0.0, "speed": (1.0, 1.0), "amplitude": (1.0, 1.0)}
    out = MotionAugmentation(waist_swap=1.0, **keep)(windows, 32, np.random.default_rng(0))
    rest = np.setdiff1d(np.arange(29), waist_columns())
    assert np.allclose(out[:, :, rest], windows[:, :32, rest])
    donor = out[:, 0, waist_columns()[0]] / 0.01
    assert np.allclose(out[:, :, waist_columns()], donor.reshape(6, 1, 1) * 0.01)  # one donor per window
    assert (np.rint(donor) != np.arange(6)).all()  # never its own waist
    assert np.allclose(MotionAugmentation(**keep)(windows, 32, np.random.default_rng(0)), windows[:, :32])  # off by default
