"""How closely a generated window's right hand follows the gesture asked for."""

from __future__ import annotations

from typing import Any

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.verifier import Verifier, window_frames
from uniact_gesture.pointing import RATE, pointing

FAR = 0.5  # mean distance (in units of the [0, 1] grid) that scores 0: half the grid away


def window_pointing(condition: np.ndarray, motion: MotionClip, t0: float, t1: float) -> tuple[np.ndarray, np.ndarray]:
    """Where the hand points ``[K, 2]`` at the condition's samples in ``[t0, t1)``, and those samples'
    indices ``[K]`` into the condition (none once the gesture is over)."""
    points = np.asarray(condition, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or not len(points):
        raise UniactInputError(f"gesture must be [N, 2] points, got shape {list(points.shape)}")
    a, b = window_frames(motion, t0, t1)
    times = np.arange(int(np.ceil(t0 * RATE - 1e-9)), int(np.ceil(t1 * RATE - 1e-9))) / RATE
    times = times[times < len(points) / RATE]
    frames = np.clip(np.round(times * motion.fps).astype(int), a, b - 1)
    hand = pointing(motion.dof_pos[frames]) if len(times) else np.zeros((0, 2))
    return hand, np.round(times * RATE).astype(int)


def distance(hand: np.ndarray, targets: np.ndarray) -> float:
    """Mean distance between the hand's points and the gesture's (0 when there are none to follow)."""
    return float(np.linalg.norm(hand - targets, axis=1).mean()) if len(hand) else 0.0


def pointing_error(condition: np.ndarray, motion: MotionClip, t0: float, t1: float) -> float:
    """Mean distance between the hand's point and the gesture's over the condition's samples in ``[t0, t1)``."""
    hand, index = window_pointing(condition, motion, t0, t1)
    return distance(hand, np.asarray(condition, dtype=np.float64)[index])


class GestureVerifier(Verifier):
    """``1 - d / 0.5``, clipped at 0: ``d`` the mean distance (grid units, the grid 1 wide) between
    where the right hand points and where the gesture says, at the gesture's 10 Hz samples."""

    modality = "gesture"
    description = "right hand's pointing position vs the gesture's (1 - mean distance / 0.5 grid)"

    def score(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> float:
        return max(0.0, 1.0 - pointing_error(condition, motion, t0, t1) / FAR)
