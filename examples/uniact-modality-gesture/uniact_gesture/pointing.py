"""Where the right hand points, read off a G1 pose: the one definition the dataset, the verifier
and the evaluation share.

The point is the right-hand site in the pelvis frame (pelvis upright at the origin, so walking and
turning do not move it), projected on the frontal plane: ``x`` runs from the robot's left across to
its right, ``y`` from the hips up past the head. Both are scaled onto ``[0, 1]`` by ranges that hold
the 1st–99th percentiles of UA-Net-mini's motions (measured once, fixed here so the codes never move).
"""

from __future__ import annotations

import numpy as np

from uniact_core.motion import MotionClip

RATE = 10.0  # points per second, the tokenizer's token rate
# pelvis-frame ranges (m) mapped onto [0, 1]: lateral -y (robot's right positive), height z
LATERAL = (0.0, 0.52)
HEIGHT = (-0.12, 0.70)

def pointing(dof_pos: np.ndarray) -> np.ndarray:
    """``[N, 29]`` joint angles → ``[N, 2]`` pointing positions in ``[0, 1]^2``."""
    from uniact_core.kinematics import shared_kinematics  # mujoco: only when a pose is read

    positions, _ = shared_kinematics(["right_hand"]).forward(np.asarray(dof_pos, dtype=np.float64).reshape(-1, 29))
    hand = positions[:, 0]
    x = (-hand[:, 1] - LATERAL[0]) / (LATERAL[1] - LATERAL[0])
    y = (hand[:, 2] - HEIGHT[0]) / (HEIGHT[1] - HEIGHT[0])
    return np.clip(np.stack([x, y], axis=1), 0.0, 1.0)


def clip_pointing(clip: MotionClip) -> np.ndarray:
    """The clip's pointing positions at :data:`RATE` (one per 1/RATE s from frame 0)."""
    n = max(1, int(np.floor(clip.duration * RATE + 1e-9)))
    frames = np.minimum(np.round(np.arange(n) / RATE * clip.fps).astype(int), clip.num_frames - 1)
    return pointing(clip.dof_pos[frames])
