"""Where a root-less motion would walk: the root path implied by its stance feet.

Generated references carry joints only. Assuming the stance foot (the lower one) does not slip —
the same assumption the dataset's gait generator is built on — the pelvis yaw follows from the
stance foot's yaw relative to the pelvis, and the root position from keeping that foot fixed.
Used to score trajectory following of a generated motion before any physics.
"""

from __future__ import annotations

import numpy as np

from uniact_core.dataset.trajectory_walks import lower_foot, root_from_stance
from uniact_core.g1_model import FOOT_SITES
from uniact_core.kinematics import G1Kinematics
from uniact_core.rotations import yaw_of


def kinematic_root(dof_pos: np.ndarray, start_xy=(0.0, 0.0), start_yaw: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Root positions ``[N, 3]`` and yaw ``[N]`` implied by the stance feet of ``dof_pos [N, 29]``."""
    dof_pos = np.asarray(dof_pos, dtype=np.float64)
    n = len(dof_pos)
    kin = G1Kinematics(body_names=FOOT_SITES)
    feet, quats = kin.forward(dof_pos, root_pos=np.zeros(3), root_quat=np.array([1.0, 0, 0, 0]))
    rel_yaw = yaw_of(quats)  # [N, 2] foot yaw in the pelvis frame
    stance = lower_foot(feet)
    yaw = np.empty(n)
    foot_yaw = start_yaw + rel_yaw[0, stance[0]]  # world yaw of the planted foot
    for t in range(n):
        if t and stance[t] != stance[t - 1]:
            foot_yaw = yaw[t - 1] + rel_yaw[t, stance[t]]
        yaw[t] = foot_yaw - rel_yaw[t, stance[t]]
    return root_from_stance(feet, yaw, stance, start=start_xy), yaw
