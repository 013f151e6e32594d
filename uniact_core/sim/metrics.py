"""Measuring a judged run against its reference: joint error, joint velocity error, MPJPE (FK of
all 30 bodies, root-relative, each in its own pelvis frame: BeyondMimic's convention)."""

from __future__ import annotations

import os

import numpy as np

from uniact_core.atomic import save_npz
from uniact_core.evaluation.metrics import body_velocity_error, mpjpe_per_frame, pelvis_frame_positions
from uniact_core.kinematics import mpjpe
from uniact_core.motion import MotionClip
from uniact_core.tracker import TrackResult

#: A run *performed* its reference when it did not fall and its MPJPE against the original (clean)
#: reference stays below this. Tracking clean references meets it (3.5 cm on UA-Net-mini, 5.3 cm on
#: the holosoma dance before a fall); a reference replaced by a smaller motion (the old FSQ route on
#: the dance: 12.9 cm) does not. A robot that stays up doing something else is not a success.
PERFORMED_MPJPE_CM = 8.0


def performed(fell: bool, mpjpe_cm: float) -> bool:
    """The success rule of every tracking table: no fall and MPJPE < :data:`PERFORMED_MPJPE_CM`."""
    return (not fell) and bool(mpjpe_cm < PERFORMED_MPJPE_CM)


def track_clip(judge, clip: MotionClip, seed: int | None = 0) -> tuple[TrackResult, MotionClip]:
    """``(result, reference at the control rate)`` of ``judge`` (a :class:`~uniact_core.sim.Judge`,
    e.g. ``registry.tracker(name)``) on ``clip``."""
    ref = clip.resample(judge.control_hz)
    return judge.run(ref, seed=seed), ref


def metrics(result: TrackResult, ref: MotionClip) -> dict[str, np.ndarray | float]:
    """``result`` against ``ref`` (at the control rate, from its first frame): joint error and joint
    velocity error per frame (rad, rad/s), MPJPE (cm, overall and per frame) and body velocity
    error (cm/s) by :mod:`uniact_core.evaluation.metrics`."""
    n = len(result.dof_pos)
    fps = ref.fps
    q_ref = ref.dof_pos[:n].astype(np.float64)
    v_ref = ref.dof_vel()[:n].astype(np.float64)
    v = np.gradient(result.dof_pos, 1.0 / fps, axis=0) if n > 1 else np.zeros_like(result.dof_pos)
    # Each in its own pelvis frame, so the robot's world heading and tilt drop out (the reference's
    # pelvis is upright): the evaluation's body positions and formulas, the tables' numbers.
    robot = pelvis_frame_positions(result.dof_pos)
    target = pelvis_frame_positions(q_ref)
    return {
        "body_vel_error_cm_s": body_velocity_error(robot, target, fps) * 100,
        "joint_error": np.abs(result.dof_pos - q_ref).mean(axis=1),
        "joint_vel_error": np.abs(v - v_ref).mean(axis=1),
        "mpjpe_per_frame_cm": mpjpe_per_frame(robot, target) * 100,
        "mpjpe_cm": mpjpe(robot, target) * 100,
    }


def save_result(path: str | os.PathLike, result: TrackResult, ref: MotionClip) -> dict:
    m = metrics(result, ref)
    fall_time = (result.fall_step + 1) / ref.fps if result.fell else -1.0
    save_npz(
        path,
        {
            "dof_pos": result.dof_pos.astype(np.float32),
            "root_pos": result.root_pos.astype(np.float32),
            "root_quat": result.root_quat.astype(np.float32),
            "fps": np.float64(ref.fps),
            "fell": np.bool_(result.fell),
            "fall_time_s": np.float64(fall_time),
            "joint_error": m["joint_error"].astype(np.float32),
            "joint_vel_error": m["joint_vel_error"].astype(np.float32),
            "mpjpe_per_frame_cm": m["mpjpe_per_frame_cm"].astype(np.float32),
            "mpjpe_cm": np.float64(m["mpjpe_cm"]),
            "tracker": np.array(result.info.get("tracker", "")),
        },
    )
    return {
        "frames": len(result.dof_pos), "fell": result.fell, "fall_time_s": fall_time,
        "mean_joint_error": float(m["joint_error"].mean()), "mpjpe_cm": float(m["mpjpe_cm"]),
    }


def root_path_error(robot_pos: np.ndarray, robot_quat: np.ndarray, ref_pos: np.ndarray, ref_quat: np.ndarray) -> tuple[float, float]:
    """``(RMSE, final error)`` (m) of the robot's planar pelvis path ``[T, 3]`` against the
    reference's root path anchored at the robot's first pose (same start point, the reference's
    start heading turned onto the robot's): where the robot went, not how its joints moved.
    The reference needs a root (its own, or :func:`uniact_core.odometry.kinematic_root`)."""
    from uniact_core.rotations import rotate_xy, yaw_of

    n = len(robot_pos)
    turn = yaw_of(robot_quat[0]) - yaw_of(ref_quat[0])
    target = robot_pos[0, :2] + rotate_xy(turn, ref_pos[:n, :2] - ref_pos[0, :2])
    err = np.linalg.norm(robot_pos[:, :2] - target, axis=1)
    return float(np.sqrt((err**2).mean())), float(err[-1])
