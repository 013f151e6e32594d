"""Procedural walking + motion-matching expansion for the trajectory modality."""

import numpy as np
import pytest
from uniact_ua_net_mini import trajectory_walks as tw

from uniact_core.kinematics import G1Kinematics
from uniact_core.robot import g1
from uniact_core.rotations import rotate_xy, yaw_quat

BASE_SECONDS, TOTAL_SECONDS = 60.0, 200.0


@pytest.fixture(scope="module")
def samples():
    return tw.generate_trajectory_samples(np.random.default_rng(7), TOTAL_SECONDS, BASE_SECONDS)


@pytest.fixture(scope="module")
def feet():
    return G1Kinematics(body_names=["left_foot", "right_foot"])


def _contact_slides(world: np.ndarray, threshold: float = tw.CONTACT_HEIGHT) -> list[float]:
    slides = []
    for side in (0, 1):
        contact = world[:, side, 2] < threshold
        edges = np.flatnonzero(np.diff(np.concatenate([[0], contact.astype(np.int8), [0]])))
        for a, b in zip(edges[::2], edges[1::2]):
            xy = world[a:b, side, :2]
            slides.append(float(np.linalg.norm(xy - xy[0], axis=1).max()))
    return slides


def test_numpy_leg_kinematics_match_mujoco(feet):
    seq = tw.generate_base_gait(np.random.default_rng(0), 8.0)
    pos, _ = feet.forward(seq.dof, seq.root_pos, yaw_quat(seq.yaw))
    world = np.concatenate([rotate_xy(seq.yaw[:, None], seq.feet_rel[..., :2]), seq.feet_rel[..., 2:]], axis=-1)
    assert np.abs(pos - (world + seq.root_pos[:, None])).max() < 1e-6


def test_base_gait_stance_foot_is_fixed(feet):
    seq = tw.generate_base_gait(np.random.default_rng(1), 40.0)
    pos, _ = feet.forward(seq.dof, seq.root_pos, yaw_quat(seq.yaw))
    assert max(_contact_slides(pos)) < 0.01
    assert feet.feet_heights(seq.dof, seq.root_pos, yaw_quat(seq.yaw)).min() > -0.01
    # the planned stance foot never moves at all
    for side in (0, 1):
        run = seq.stance == side
        idx = np.flatnonzero(run)
        breaks = np.flatnonzero(np.diff(idx) > 1)
        for part in np.split(idx, breaks + 1):
            xy = pos[part, side, :2]
            assert np.abs(xy - xy[0]).max() < 1e-6


def test_deterministic(samples):
    again = tw.generate_trajectory_samples(np.random.default_rng(7), TOTAL_SECONDS, BASE_SECONDS)
    assert len(again) == len(samples)
    for a, b in zip(samples, again):
        assert a.group == b.group and a.labels == b.labels
        np.testing.assert_array_equal(a.motion.dof_pos, b.motion.dof_pos)
        np.testing.assert_array_equal(a.motion.root_pos, b.motion.root_pos)


def test_clips_shape_and_labels(samples):
    total = sum(s.motion.duration for s in samples)
    assert total >= TOTAL_SECONDS
    assert total / BASE_SECONDS > 1.0  # expansion factor
    for s in samples:
        assert s.modality == "trajectory"
        assert 10.0 - 1e-6 <= s.motion.duration <= 20.0 + 1e-6
        assert s.motion.fps == 30.0
        assert s.motion.root_pos.shape == (s.motion.num_frames, 3)
        assert np.allclose(np.linalg.norm(s.motion.root_quat, axis=1), 1.0, atol=1e-5)
        assert s.labels["kind"] in ("walk", "mixed")
        assert set(s.labels["manoeuvres"]) <= set(tw.MANOEUVRE_SHARES)
        assert (s.labels["kind"] == "mixed") == any(m in tw.MIXED for m in s.labels["manoeuvres"])
        assert 0.2 <= s.labels["speed_mean"] <= 1.2
        assert len(s.labels["segments"]) >= 2  # motion matching stitched several base clips
        assert s.group.startswith("trajectory-walk-")
    assert np.mean([len(s.labels["segments"]) for s in samples]) >= 3
    groups = [s.group for s in samples]
    assert len(set(groups)) < len(groups)  # some paths gave several clips


def test_root_speed(samples):
    for s in samples:
        speed = np.linalg.norm(np.diff(s.motion.root_pos[:, :2], axis=0), axis=1) * 30.0
        assert 0.2 <= speed.mean() <= 1.2
        assert speed.max() < 2.5


def test_feet_do_not_slide_or_sink(samples, feet):
    slides, lowest = [], []
    for s in samples:
        m = s.motion
        pos, _ = feet.forward(m.dof_pos, m.root_pos, m.root_quat)
        slides += _contact_slides(pos)
        lowest.append(feet.feet_heights(m.dof_pos, m.root_pos, m.root_quat).min())
    assert max(slides) < 0.01
    assert min(lowest) > -0.01


def test_joint_limits_and_smoothness(samples):
    spec = g1()
    for s in samples:
        d = s.motion.dof_pos.astype(np.float64)
        assert (d >= spec.lower - 1e-5).all() and (d <= spec.upper + 1e-5).all()
        assert np.abs(np.diff(d, 2, axis=0)).max() * 900 <= tw.MAX_ACCEL


def test_trajectory_tokens_see_the_turns(samples):
    from uniact_trajectory import TrajectoryTokenizer

    tok = TrajectoryTokenizer()
    curvy = [s for s in samples if s.labels["turn_rate_abs_mean"] > 0.15]
    assert curvy
    for s in curvy:
        codes = np.asarray(tok.encode((s.motion.root_pos[:, :2].astype(np.float64), 30.0)))
        assert len(codes) >= 45
        assert (codes != 0).mean() > 0.1
        assert len(set(codes.tolist())) >= 3


def test_stance_foot_does_not_twist(samples, feet):
    """A planted foot keeps its yaw too: hip pitch and roll tilt the hip-yaw axis, and before the
    legs were solved for the foot's yaw (and the pelvis yaw read back from the planted foot) the
    stance foot turned ~2 degrees a step on the floor."""
    from uniact_core.odometry import lower_foot
    from uniact_core.rotations import yaw_of

    twists = []
    for s in samples:
        m = s.motion
        _, quat = feet.forward(m.dof_pos, m.root_pos, m.root_quat)
        rel, _ = feet.forward(m.dof_pos, np.zeros(3), np.array([1.0, 0, 0, 0]))
        stance = lower_foot(rel)
        foot_yaw = np.unwrap(yaw_of(quat), axis=0)
        for side in (0, 1):
            idx = np.flatnonzero(stance == side)
            for part in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1):
                if len(part) > 1:
                    twists.append(np.ptp(foot_yaw[part, side]))
    assert np.degrees(max(twists)) < 0.5


def test_foot_odometry_reads_the_clip_root(samples):
    """The root of every clip is the one its stance feet imply: scoring a generated walk by foot
    odometry scores ground truth at ~0 m (it was 0.35 m while the feet twisted)."""
    from uniact_core.odometry import kinematic_root
    from uniact_core.rotations import yaw_of

    for s in samples:
        m = s.motion
        root, yaw = kinematic_root(m.dof_pos, start_xy=m.root_pos[0, :2], start_yaw=float(yaw_of(m.root_quat[0])))
        assert np.linalg.norm(root[:, :2] - m.root_pos[:, :2], axis=1).max() < 0.01
        assert np.abs(np.unwrap(yaw) - np.unwrap(yaw_of(m.root_quat))).max() < np.radians(1.0)


def test_walks_are_varied(samples):
    found = {m for s in samples for m in s.labels["manoeuvres"]}
    assert {"curve", "u_turn", "s_bend", "stop"} <= found
    turns = [abs(s.labels["turn_rate_mean"]) * s.motion.duration for s in samples]
    assert max(turns) > np.radians(150)  # some clip turns around


def _walk(v, w, fps=30.0):
    """Root xy and yaw of a unicycle driven by per-frame forward speed ``v`` and turn rate ``w``."""
    yaw = np.cumsum(w) / fps
    xy = np.cumsum(np.asarray(v)[:, None] * np.stack([np.cos(yaw), np.sin(yaw)], axis=1), axis=0) / fps
    return xy, yaw


@pytest.mark.parametrize(
    ("v", "w", "expected"),
    [
        (np.full(300, 0.7), np.zeros(300), set()),
        (np.full(300, 0.5), np.r_[np.zeros(60), np.full(150, np.pi / 5), np.zeros(90)], {"curve", "u_turn"}),
        (np.full(300, 0.6), np.r_[np.full(75, 0.6), np.full(75, -0.6), np.zeros(150)], {"curve", "s_bend"}),
        (np.r_[np.full(120, 0.6), np.zeros(60), np.full(120, 0.6)], np.zeros(300), {"stop"}),
        (np.r_[np.full(150, 0.3), np.full(150, 0.9)], np.zeros(300), {"speed_change"}),
        (np.full(300, -0.3), np.zeros(300), {"back"}),
        (np.full(300, 0.02), np.full(300, 0.6), {"turn_in_place"}),
    ],
    ids=["straight", "u-turn", "s-bend", "stop", "speed-change", "back", "turn-in-place"],
)
def test_manoeuvres_read_from_the_path(v, w, expected):
    xy, yaw = _walk(v, w)
    assert set(tw.path_manoeuvres(xy, yaw)) == expected
