"""Trackers of plugins/tracker_beyondmimic: registry, teacher, fall rule, ONNX round trip, CLI."""

from __future__ import annotations

import numpy as np
import pytest
import uniact_beyondmimic
from conftest import run_cli
from conftest import wheel_available as _wheel_available

from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.sim import G1Sim, Judge

needs_holosoma = pytest.mark.skipif(
    not _wheel_available(), reason="holosoma-inference 0.1.3 wheel is in no cache (pip download --no-deps it)"
)


def _squat_frame(depth: float) -> np.ndarray:
    spec = g1()
    q = np.array(spec.default_pos, dtype=np.float64)
    for side in ("left", "right"):
        q[spec.index(f"{side}_hip_pitch_joint")] -= 0.9 * depth
        q[spec.index(f"{side}_knee_joint")] += 1.6 * depth
        q[spec.index(f"{side}_ankle_pitch_joint")] -= 0.7 * depth
    q[spec.index("waist_pitch_joint")] += 0.2 * depth
    return spec.clip(q)


def deep_squat_clip(seconds: float = 5.0, depth: float = 1.1) -> MotionClip:
    """Down over 2 s to a 0.45 m torso, back up; 50 Hz."""
    t = np.arange(int(seconds * 50)) / 50
    d = depth * np.clip(np.minimum(t / 2.0, (seconds - t) / 2.0), 0, 1)
    return MotionClip(np.stack([_squat_frame(x) for x in d]), 50.0)


def waving_clip(seconds: float = 5.0) -> MotionClip:
    spec = g1()
    t = np.arange(int(seconds * 50)) / 50
    q = np.tile(np.array(spec.default_pos, dtype=np.float64), (len(t), 1))
    ramp = np.clip(t, 0, 1)
    q[:, spec.index("right_shoulder_pitch_joint")] += ramp * (-1.6 - 0.2)
    q[:, spec.index("right_shoulder_roll_joint")] += ramp * (-0.3 + 0.3 * np.sin(2 * np.pi * 1.2 * t))
    q[:, spec.index("right_elbow_joint")] += ramp * 0.4 * np.sin(2 * np.pi * 1.2 * t)
    return MotionClip(spec.clip(q), 50.0)


@pytest.fixture(scope="module")
def registry():
    from uniact_core.plugins import new_registry

    reg = new_registry()
    reg.add_plugin(uniact_beyondmimic, "beyondmimic")
    return reg


def test_registry_has_three_trackers(registry):
    assert {"pd", "holosoma-wbt", "beyondmimic"} <= set(registry.trackers)
    assert registry.tracker("pd").name == "pd"


@needs_holosoma
def test_teacher_tracks_its_own_clip_for_20_s(registry):
    from uniact_beyondmimic.trackers import holosoma_dance_clip

    clip = holosoma_dance_clip()
    assert clip.num_frames == 6574
    tracker = registry.tracker("holosoma-wbt", embedded_orientation=True)
    result = tracker.run(MotionClip(clip.dof_pos[:1000], 50.0))
    assert not result.fell, tracker.sim.last_fall_reason
    assert result.joint_error.mean() < 0.15


@needs_holosoma
@pytest.mark.slow
def test_teacher_tracks_its_whole_clip(registry):
    from uniact_beyondmimic.trackers import holosoma_dance_clip

    tracker = registry.tracker("holosoma-wbt", embedded_orientation=True)
    result = tracker.run(holosoma_dance_clip())
    assert not result.fell, tracker.sim.last_fall_reason


@needs_holosoma
def test_teacher_on_unseen_waving_does_not_fall(registry):
    tracker = registry.tracker("holosoma-wbt")
    result = tracker.run(waving_clip())
    assert not result.fell, tracker.sim.last_fall_reason
    assert result.joint_error.mean() < 0.2


def test_pd_baseline_fails_the_squat(registry):
    # Measured: the PD baseline drops onto a knee ~1.5 s into the squat.
    tracker = registry.tracker("pd")
    result = tracker.run(deep_squat_clip())
    assert result.fell
    assert "knee" in tracker.sim.last_fall_reason or "tilt" in tracker.sim.last_fall_reason


@needs_holosoma
def test_deep_squat_is_not_a_fall(registry):
    clip = deep_squat_clip()
    from uniact_core.kinematics import G1Kinematics

    assert G1Kinematics().torso_height(clip.dof_pos).min() < 0.46
    tracker = registry.tracker("holosoma-wbt")
    result = tracker.run(clip)
    assert not result.fell, tracker.sim.last_fall_reason
    assert result.root_pos[:, 2].min() < 0.6  # the robot really went down


def test_robot_lying_on_the_floor_is_a_fall():
    sim = G1Sim()
    sim.reset()
    q = np.asarray(g1().default_pos)
    assert not sim.fallen(q)
    sim.push(np.array([4.0, 0.0]))
    fell_at = None
    for step in range(150):
        sim.step(q)
        if sim.fallen(q):
            fell_at = step
            break
    assert fell_at is not None
    for _ in range(100):  # let it come to rest on the floor: still a fall
        sim.step(q)
    assert sim.root_pos()[2] < 0.4 and sim.fallen(q)


def test_stepwise_api_equals_run(registry):
    tracker = registry.tracker("pd")
    clip = waving_clip(1.0)
    result = tracker.run(clip, seed=3)
    vel = clip.dof_vel()
    tracker.reset(clip.dof_pos[0], seed=3)
    rows = [tracker.step(clip.dof_pos[t], vel[t]).dof_pos for t in range(len(result.dof_pos))]
    np.testing.assert_array_equal(np.stack(rows), result.dof_pos)


def test_student_onnx_round_trip(tmp_path):
    import torch
    from uniact_beyondmimic.distill import STUDENT_LAYOUT, Student, export_onnx
    from uniact_beyondmimic.onnx_policy import OnnxPolicy

    torch.manual_seed(0)
    student = Student(hidden=(32, 16))
    student.set_normalization(np.random.default_rng(0).normal(size=(100, 151)).astype(np.float32) * 3 + 1)
    path = export_onnx(student, tmp_path / "student.onnx")
    policy = OnnxPolicy(path)
    assert policy.spec.layout == [tuple(t) for t in STUDENT_LAYOUT]
    assert policy.spec.obs_dim == 151
    np.testing.assert_allclose(policy.spec.kp, g1().kp)
    obs = np.random.default_rng(1).normal(size=(5, 151)).astype(np.float32)
    with torch.no_grad():
        expected = student(torch.from_numpy(obs)).numpy()
    got = np.stack([policy.act(o) for o in obs])
    np.testing.assert_allclose(got, expected, rtol=1e-5, atol=1e-5)
    # ... and it drives the robot through the generic policy tracker
    from uniact_beyondmimic.trackers import BeyondMimicTracker

    result = Judge(BeyondMimicTracker(path)).run(waving_clip(0.2))
    assert len(result.dof_pos) == 10


@needs_holosoma
def test_track_cli_end_to_end(tmp_path):
    ref = tmp_path / "ref.npz"
    clip = waving_clip(3.0)
    MotionClip(clip.dof_pos[::2], 25.0).save(ref)  # 25 fps: the command resamples to 50 Hz
    out = tmp_path / "result.npz"
    proc = run_cli("track", str(ref), "--tracker", "holosoma-wbt", "--seed", "1", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "holosoma-wbt" in proc.stdout and "MPJPE" in proc.stdout
    with np.load(out) as data:
        for key in ("dof_pos", "root_pos", "root_quat", "fps", "fell", "fall_time_s", "joint_error",
                    "mpjpe_cm", "joint_vel_error"):
            assert key in data.files
        assert data["dof_pos"].shape == (150, 29)
        assert float(data["fps"]) == 50.0
        assert not bool(data["fell"])


def test_shipped_student_tracks_waving_and_squat(registry):
    from uniact_beyondmimic.trackers import default_student_path

    if not default_student_path().is_file():
        pytest.skip(f"no shipped student at {default_student_path()}")
    tracker = registry.tracker("beyondmimic")
    for clip in (waving_clip(), deep_squat_clip()):
        result = tracker.run(clip)
        assert not result.fell, tracker.sim.last_fall_reason
        assert result.joint_error.mean() < 0.2
