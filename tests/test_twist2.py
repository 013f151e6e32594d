"""The `twist2` tracker (plugins/tracker_twist2): TWIST2's conventions, and its policy in the core's judge."""

from __future__ import annotations

import numpy as np
import pytest

from uniact_core.motion import MotionClip
from uniact_core.plugins import get_registry
from uniact_core.robot import g1
from uniact_core.rotations import yaw_quat
from uniact_core.sim.metrics import metrics, track_clip

twist2 = pytest.importorskip("uniact_twist2.tracker")


def _walk_clip(seconds: float = 2.0, fps: float = 50.0, speed: float = 0.5, yaw_rate: float = 0.3) -> MotionClip:
    n = int(seconds * fps)
    t = np.arange(n) / fps
    yaw = yaw_rate * t
    pos = np.stack([np.cumsum(speed * np.cos(yaw)) / fps, np.cumsum(speed * np.sin(yaw)) / fps, np.full(n, 0.78)], axis=1)
    dof = np.tile(g1().default_pos, (n, 1)).astype(np.float32)
    return MotionClip(dof, fps, root_pos=pos.astype(np.float32), root_quat=yaw_quat(yaw).astype(np.float32))


def test_registered_with_its_gains_and_policy():
    judge = get_registry().tracker("twist2")
    assert judge.control_hz == 50.0
    kp, kd = judge.tracker.gains()
    assert kp.shape == kd.shape == (29,)
    assert kp[3] == 150 and kp[19] == 4.0  # knee, left wrist roll: TWIST2's sim gains
    assert len(judge.weights()["sha256"]) == 64


def test_roll_pitch_of_known_rotations():
    half = np.sin(0.2), np.cos(0.2)
    roll = np.array([half[1], half[0], 0.0, 0.0])  # 0.4 rad about x
    pitch = np.array([half[1], 0.0, half[0], 0.0])
    np.testing.assert_allclose(twist2.roll_pitch(roll), [0.4, 0.0], atol=1e-9)
    np.testing.assert_allclose(twist2.roll_pitch(pitch), [0.0, 0.4], atol=1e-9)


def test_reference_block_reads_velocity_in_the_root_frame():
    """A root walking forward while turning: vx = speed, vy = 0 and the yaw rate in its own frame."""
    clip = _walk_clip()
    root = twist2.ReferenceRoot(50.0)
    from uniact_core.tracker import Observation

    blocks = [root.block(Observation(None, clip.dof_pos[t], np.zeros(29), t, clip.root_pos[t], clip.root_quat[t]))
              for t in range(clip.num_frames)]  # fmt: skip
    later = np.array(blocks[5:])
    np.testing.assert_allclose(later[:, 0], 0.5, atol=0.01)  # forward speed
    np.testing.assert_allclose(later[:, 1], 0.0, atol=0.01)
    np.testing.assert_allclose(later[:, 2], 0.78, atol=1e-6)  # absolute height
    np.testing.assert_allclose(later[:, 5], 0.3, atol=1e-3)  # yaw rate
    np.testing.assert_allclose(later[:, 6:], np.tile(g1().default_pos, (len(later), 1)), atol=1e-6)
    assert np.allclose(blocks[0][:2], 0.0)  # no previous frame: still


def test_observation_layout_and_history():
    """[current 127 | previous 10 frames, oldest first | reference again 35] = 1432."""
    judge = get_registry().tracker("twist2")
    clip = _walk_clip(1.0)
    judge.reset(clip.dof_pos[0])
    tracker = judge.tracker
    seen = []
    original = tracker.observation

    def spy(obs):
        x = original(obs)
        seen.append(x)
        return x

    tracker.observation = spy
    for t in range(12):
        judge.step(clip.dof_pos[t], None, clip.root_pos[t], clip.root_quat[t])
    first, last = seen[0], seen[-1]
    assert first.shape == (twist2.INPUT_DIM,) == (1432,)
    assert not first[twist2.FRAME_DIM:twist2.FRAME_DIM * 11].any()  # zero history at start
    np.testing.assert_array_equal(first[-35:], first[:35])  # the future block is the reference
    history = last[twist2.FRAME_DIM:twist2.FRAME_DIM * 11].reshape(10, twist2.FRAME_DIM)
    np.testing.assert_array_equal(history[-1], seen[-2][:twist2.FRAME_DIM])  # newest last
    np.testing.assert_array_equal(history[0], seen[1][:twist2.FRAME_DIM])  # oldest first
    proprio = last[35:twist2.FRAME_DIM]
    assert not proprio[5 + 29 + np.array(twist2.ANKLES)].any()  # ankle velocities hidden


def test_stands_and_walks_in_the_judge():
    """The policy keeps the robot up on a root-less standing clip and on a root that glides
    forward under standing legs (joints win: it stays about where it is)."""
    reg = get_registry()
    stand = MotionClip(np.tile(g1().default_pos, (150, 1)).astype(np.float32), 50.0)
    result, _ = track_clip(reg.tracker("twist2"), stand, seed=0)
    assert not result.fell
    walk = _walk_clip(4.0, speed=0.4, yaw_rate=0.0)
    result, ref = track_clip(reg.tracker("twist2"), walk, seed=0)
    assert not result.fell
    assert metrics(result, ref)["mpjpe_cm"] < 8.0


def test_convention_check_finds_a_flipped_joint_and_passes_the_real_policy():
    """`uniact track --check-conventions`: TWIST2 at 1 kHz has no finding; the same policy with
    its left shoulder roll flipped (a sign convention gone wrong) is caught on that joint."""
    from uniact_core.sim import Judge
    from uniact_core.sim.conventions import check, report
    from uniact_core.sim.g1 import SimConfig
    from uniact_core.tracker import Tracker

    config = SimConfig(physics_hz=1000.0)
    good = check(get_registry().tracker("twist2", config))
    assert good.ok, report(good)
    joint = g1().index("left_shoulder_roll_joint")

    class Flipped(Tracker):
        name = "flipped"

        def __init__(self):
            self.inner = twist2.Twist2Tracker()

        def reset(self, seed=None):
            self.inner.reset(seed)

        def gains(self):
            return self.inner.gains()

        def act(self, obs):
            target = self.inner.act(obs)
            target[joint] = 2 * twist2.DEFAULT_POS[joint] - target[joint]
            return target

    bad = check(Judge(Flipped(), config))
    assert not bad.ok and "left_shoulder_roll_joint" in bad.wrong_way
    assert "moves the wrong way: left_shoulder_roll_joint" in report(bad)


def test_check_conventions_cli(tmp_path):
    from conftest import run_cli

    proc = run_cli("track", "--check-conventions", "--tracker", "twist2", "--physics-hz", "1000")
    assert proc.returncode == 0, proc.stderr
    assert "no findings" in proc.stdout
    assert run_cli("track", "--tracker", "twist2").returncode == 2  # neither a reference nor the check
