"""The trajectory verifier: does a root-less motion walk the target path at the target's pace?"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from uniact_core.motion import MotionClip
from uniact_core.verifier import Verifier, window_frames
from uniact_trajectory.tokenizer import TrajectoryTokenizer

POSITION_SCALE_M = 0.5  # issue 32's target root error: a window this far off keeps e^-1 of its score
HEADING_SCALE_RAD = math.radians(45.0)
HEADING_SPAN_S = 0.8  # the direction of travel at t: from where it was HEADING_SPAN_S before to where it is
STILL_M = 0.05  # what moves less than this in HEADING_SPAN_S has no direction of travel there


def positions_at(positions: np.ndarray, fps: float, times: np.ndarray) -> np.ndarray:
    """Positions ``[T, 2]`` of a path sampled at ``fps``, at ``times`` (s; held at either end)."""
    src = np.arange(len(positions)) / fps
    return np.stack([np.interp(times, src, positions[:, k]) for k in range(2)], axis=1)


def travel_heading(positions: np.ndarray, fps: float, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Direction of travel (rad) of a path at ``times``, that of its displacement over the last
    :data:`HEADING_SPAN_S` (from its start, earlier), and where it has one (it moved at least :data:`STILL_M`)."""
    d = positions_at(positions, fps, times) - positions_at(positions, fps, np.maximum(times - HEADING_SPAN_S, 0.0))
    return np.arctan2(d[:, 1], d[:, 0]), np.hypot(d[:, 0], d[:, 1]) >= STILL_M


class TrajectoryVerifier(Verifier):
    """The kinematic root of the motion against the target path, over the window's frames.

    The root is the one the stance feet imply (:func:`uniact_core.odometry.kinematic_root`), walked
    from time 0 at the path's start and initial heading, so the drift of every frame before the
    window counts. Over the window's frames: ``d`` the root RMSE (m) against the target position at
    the same time (the path's last point after its end); ``θ`` the mean absolute difference (rad)
    between the root's direction of travel and the path's, each over the last 0.8 s, at the frames
    where the path moves (0 when it never does; the pelvis yaw stands for the direction of a root
    that stands still). Score ``exp(-(d / 0.5 m + θ / 45°))``: 1 on the path and travelling along
    it, 0.37 at 0.5 m (issue 32's target root error) or 45° off, 0.14 at both.

    Any ``root_pos`` of the clip is ignored: a generated motion carries none, and the root a tracker
    follows is the one its joints imply."""

    modality = "trajectory"
    description = "kinematic root vs the target path at the same times: exp(-(RMSE / 0.5 m + travel-direction error / 45 deg))"

    def __init__(self, position_scale: float = POSITION_SCALE_M, heading_scale: float = HEADING_SCALE_RAD) -> None:
        self.position_scale = float(position_scale)
        self.heading_scale = float(heading_scale)
        self._tokenizer = TrajectoryTokenizer()

    def errors(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> tuple[float, float]:
        """``(d, θ)``: the window's root RMSE (m) and mean travel-direction error (rad)."""
        from uniact_core.odometry import kinematic_root, path_start  # mujoco: only when a window is scored

        trajectory = self._tokenizer._coerce(condition)
        a, b = window_frames(motion, t0, t1)
        start_xy, first_move = path_start(trajectory.positions)
        start_yaw = first_move if trajectory.heading is None else trajectory.heading
        root, yaw = kinematic_root(motion.dof_pos[:b], start_xy=start_xy, start_yaw=start_yaw)
        times = np.arange(a, b) / motion.fps
        d = root[a:b, :2] - positions_at(trajectory.positions, trajectory.fps, times)
        rmse = float(np.sqrt((d * d).sum(axis=1).mean()))
        target, moving = travel_heading(trajectory.positions, trajectory.fps, times)
        if not moving.any():
            return rmse, 0.0
        walked, walking = travel_heading(root[:, :2], motion.fps, times)
        walked = np.where(walking, walked, yaw[a:b])
        off = np.abs((walked - target + math.pi) % (2 * math.pi) - math.pi)
        return rmse, float(off[moving].mean())

    def score(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> float:
        rmse, heading = self.errors(condition, motion, t0, t1)
        return float(math.exp(-(rmse / self.position_scale + heading / self.heading_scale)))

    def describe(self) -> dict[str, Any]:
        return {"position_scale_m": self.position_scale, "heading_scale_deg": round(math.degrees(self.heading_scale), 3)}
