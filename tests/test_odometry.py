"""Foot odometry: the root a root-less motion implies, checked against walks whose root is known."""

import math

import numpy as np
import pytest
from uniact_ua_net_mini import trajectory_walks as tw

from uniact_core.kinematics import G1Kinematics
from uniact_core.odometry import kinematic_root, path_start, thin_path, walked_root
from uniact_core.rotations import yaw_of, yaw_quat


@pytest.fixture(scope="module")
def gait():
    return tw.generate_base_gait(np.random.default_rng(3), 12.0)


def test_walked_root_recovers_a_known_root(gait):
    """The base gait places its root so the stance foot never slips: odometry must find that root
    again from the joints alone (started at the same pose)."""
    start, yaw0 = (float(gait.root_pos[0, 0]), float(gait.root_pos[0, 1])), float(gait.yaw[0])
    root, quat = walked_root(gait.dof, start, yaw0)
    travelled = np.linalg.norm(gait.root_pos[-1, :2] - gait.root_pos[0, :2])
    assert travelled > 1.0  # a real walk, not standing
    # Odometry re-anchors at the lower foot, the gait at its planned stance foot: they differ by the
    # few millimetres a landing foot moves (< 1 % of the distance). Before the gait derived its yaw
    # from the planted foot (the foot twisted ~2 degrees a step) this was 0.68 m over 6 m.
    assert np.linalg.norm(root[:, :2] - gait.root_pos[:, :2], axis=1).max() < 0.01 * travelled
    turn = np.abs(np.vectorize(math.remainder)(yaw_of(quat) - gait.yaw, 2 * math.pi))
    assert turn.max() < math.radians(0.5)
    lowest = G1Kinematics().feet_heights(gait.dof, root, quat).min(axis=1)
    assert np.abs(lowest).max() < 1e-3  # the height puts the lower sole on the floor
    # the same path as kinematic_root: only the height and the quaternion form are added
    xy, yaw = kinematic_root(gait.dof, start, yaw0)
    np.testing.assert_allclose(root[:, :2], xy[:, :2])
    np.testing.assert_allclose(quat, yaw_quat(yaw))


def test_path_start_and_thin():
    path = np.array([[1.0, 1.0], [1.0, 1.0], [1.0, 2.0], [1.0, 2.004], [0.0, 2.004]])
    assert path_start(path) == ((1.0, 1.0), pytest.approx(math.pi / 2))
    assert path_start(np.zeros((3, 2)))[1] == 0.0
    thin = thin_path(path, 0.05)
    assert thin.tolist() == [[1.0, 1.0], [1.0, 2.0], [0.0, 2.004]]


def test_yaw_from_stance_is_the_frame_by_frame_rule():
    """Vectorized over stance runs; the rule, frame by frame: while a foot is planted its world yaw
    is fixed; at a change frame the pelvis yaw still follows the old foot, and the new foot's world
    yaw is taken at that same frame."""
    from uniact_core.odometry import yaw_from_stance

    rng = np.random.default_rng(0)
    rel = rng.normal(size=(400, 2))
    stance = (rng.random(400) < 0.1).cumsum() % 2
    yaw, foot = np.empty(400), 0.3 + rel[0, stance[0]]
    for t in range(400):
        if t and stance[t] != stance[t - 1]:
            foot = (foot - rel[t, stance[t - 1]]) + rel[t, stance[t]]
        yaw[t] = foot - rel[t, stance[t]]
    np.testing.assert_allclose(yaw_from_stance(rel, stance, 0.3), yaw, atol=1e-12)
