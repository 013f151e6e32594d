"""``holosoma-loco``: holosoma's walking policy as a tracker (real ONNX, real MuJoCo, the core's judge)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import run_cli
from conftest import wheel_available as _wheel_available

from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.rotations import yaw_of, yaw_quat
from uniact_core.sim import Judge

needs_holosoma = pytest.mark.skipif(
    not _wheel_available(), reason="holosoma-inference 0.1.3 wheel is in no cache (pip download --no-deps it)"
)


def straight_walk(seconds: float, speed: float, heading: float, fps: float = 50.0) -> MotionClip:
    """Default-pose joints with the root walking straight along ``heading`` at ``speed``: what the
    tracker reads is the root velocity, so the joints need not step."""
    n = int(seconds * fps)
    t = np.arange(n) / fps
    direction = np.array([np.cos(heading), np.sin(heading), 0.0])
    root_pos = np.array([3.0, -2.0, 0.79]) + speed * t[:, None] * direction  # its own world frame, off the origin
    root_quat = np.tile(yaw_quat(heading), (n, 1))
    return MotionClip(np.tile(np.asarray(g1().default_pos), (n, 1)), fps, root_pos=root_pos, root_quat=root_quat)


def test_registered_and_listed():
    result = run_cli("plugins", "--json")
    assert result.returncode == 0, result.stderr
    plugins = {p["name"]: p for p in json.loads(result.stdout)["plugins"]}
    assert "holosoma-loco" in [t["name"] for t in plugins["beyondmimic"]["trackers"]]


@needs_holosoma
def test_walks_the_reference_root_velocity_forward():
    from uniact_core.plugins import get_registry

    judge = get_registry().tracker("holosoma-loco")
    # the reference walks along its own heading 0.7 rad; the robot starts facing +x, so walking the
    # reference's *body-frame* velocity means going forward along +x
    result = judge.run(straight_walk(6.0, 0.5, heading=0.7), seed=0)
    assert not result.fell, result.info
    start, end = result.root_pos[0, :2], result.root_pos[-1, :2]
    forward, lateral = end - start
    assert forward > 2.0, f"walked only {forward:.2f} m forward (reference: 3.0 m)"
    assert abs(lateral) < 0.4, f"drifted {lateral:.2f} m sideways"
    assert judge.tracker.command[0] > 0.3  # the command it ended on is a forward walk


@needs_holosoma
def test_standing_reference_stands():
    from uniact_core.plugins import get_registry

    judge = get_registry().tracker("holosoma-loco")
    stand = MotionClip(np.tile(np.asarray(g1().default_pos), (200, 1)), 50.0)  # no root: odometry of still feet
    result = judge.run(stand, seed=0)
    assert not result.fell, result.info
    assert np.linalg.norm(result.root_pos[-1, :2] - result.root_pos[0, :2]) < 0.1
    # the pelvis creeps round by ~0.03 rad/s at a zero command; yaw feedback turns it back past 0.1 rad
    assert abs(yaw_of(result.root_quat[-1]) - yaw_of(result.root_quat[0])) < 0.2


@needs_holosoma
def test_arms_follow_the_reference_while_walking():
    from uniact_beyondmimic.loco import HolosomaLocoTracker

    clip = straight_walk(4.0, 0.4, heading=0.0)
    spec = g1()
    shoulder = spec.index("right_shoulder_roll_joint")
    t = np.arange(clip.num_frames) / 50.0
    clip.dof_pos[:, shoulder] = -0.2 - 0.6 * np.clip(t, 0, 1)  # raise the right arm sideways to -0.8 rad
    result = Judge(HolosomaLocoTracker()).run(clip, seed=0)
    assert not result.fell
    # PD without gravity compensation sags ~0.2 rad under the raised arm; the policy's own arm
    # would sit at the default -0.2 rad, 0.6 rad away
    assert abs(result.dof_pos[-1, shoulder] + 0.8) < 0.3


def test_foot_odometer_matches_kinematic_root():
    """The online odometer gives the whole-clip odometry of uniact_core.odometry frame by frame."""
    from uniact_beyondmimic.loco import FootOdometer
    from uniact_ua_net_mini.trajectory_walks import generate_base_gait

    from uniact_core.odometry import kinematic_root

    dof = generate_base_gait(np.random.default_rng(3), 6.0).dof
    root, yaw = kinematic_root(dof)
    odometer = FootOdometer()
    online = [odometer.update(q) for q in dof]
    np.testing.assert_allclose(np.stack([xy for xy, _ in online]), root[:, :2], atol=1e-9)
    np.testing.assert_allclose([y for _, y in online], yaw, atol=1e-9)
    assert np.linalg.norm(root[-1, :2] - root[0, :2]) > 1.0  # it did walk somewhere


@needs_holosoma
def test_joints_only_walk_follows_its_foot_odometry():
    """A generated walk without a root (what a generator streams): the robot walks the path its
    stance feet imply."""
    from uniact_ua_net_mini.trajectory_walks import generate_base_gait

    from uniact_core.odometry import kinematic_root
    from uniact_core.plugins import get_registry
    from uniact_core.sim.metrics import root_path_error

    clip = MotionClip(generate_base_gait(np.random.default_rng(5), 6.0).dof, 30.0).resample(50.0)
    root, yaw = kinematic_root(clip.dof_pos)
    result = get_registry().tracker("holosoma-loco").run(clip, seed=0)
    assert not result.fell, result.info
    rmse, _ = root_path_error(result.root_pos, result.root_quat, root, yaw_quat(yaw))
    assert rmse < 0.35, f"root path RMSE {rmse:.2f} m against the feet's odometry"
    assert np.linalg.norm(result.root_pos[-1, :2] - result.root_pos[0, :2]) > 0.7


def test_root_path_error_anchors_the_reference_at_the_robot_start():
    from uniact_core.sim.metrics import root_path_error

    t = np.linspace(0, 1, 11)[:, None]
    ref_pos = np.array([5.0, 5.0, 0.8]) + t * np.array([0.0, 2.0, 0.0])  # walks +y, facing +y
    ref_quat = np.tile(yaw_quat(np.pi / 2), (11, 1))
    robot_quat = np.tile(yaw_quat(0.0), (11, 1))
    same = t * np.array([2.0, 0.0, 0.0])  # the same walk from the origin, facing +x
    assert root_path_error(same, robot_quat, ref_pos, ref_quat) == pytest.approx((0.0, 0.0), abs=1e-12)
    behind = t * np.array([1.0, 0.0, 0.0])  # half as far: error grows to 1 m
    rmse, final = root_path_error(behind, robot_quat, ref_pos, ref_quat)
    assert final == pytest.approx(1.0) and rmse == pytest.approx(np.sqrt(np.mean(t[:, 0] ** 2)))
