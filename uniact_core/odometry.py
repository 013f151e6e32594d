"""Where a root-less motion would walk: the root path implied by its stance feet.

Generated references carry joints only. Assuming the stance foot (the lower one) does not slip —
the same assumption the dataset's gait generator is built on — the pelvis yaw follows from the
stance foot's yaw relative to the pelvis, and the root position from keeping that foot fixed.
Used to score trajectory following of a generated motion before any physics.
"""

from __future__ import annotations

import numpy as np

from uniact_core.g1_model import FOOT_SITES
from uniact_core.kinematics import G1Kinematics
from uniact_core.rotations import rotate_xy, yaw_of


def lower_foot(feet_rel: np.ndarray, hysteresis: float = 1e-3) -> np.ndarray:
    """Stance foot per frame (0 left, 1 right) of foot sites ``[N, 2, 3]``: the lower one, with
    ``hysteresis`` (m) so that feet at equal height do not flicker."""
    z = feet_rel[:, :, 2]
    stance = np.empty(len(z), dtype=np.int64)
    cur = int(np.argmin(z[0]))
    for i, (zl, zr) in enumerate(z.tolist()):
        if cur == 0 and zr < zl - hysteresis:
            cur = 1
        elif cur == 1 and zl < zr - hysteresis:
            cur = 0
        stance[i] = cur
    return stance


def root_from_stance(feet_rel: np.ndarray, yaw: np.ndarray, stance: np.ndarray, start=(0.0, 0.0),
                     soles: np.ndarray | None = None) -> np.ndarray:
    """Root positions ``[N, 3]`` that keep the stance foot fixed in the world and on the floor.

    ``feet_rel`` are the foot sites in the (upright, yaw-only) pelvis frame; at each stance
    change the new stance foot is anchored where it is at that frame. With ``soles`` (lowest sole points, pelvis
    frame, ``[N, 2]``) the root is raised where a tilted foot would otherwise dip below the floor.
    """
    world = np.concatenate([rotate_xy(yaw[:, None], feet_rel[..., :2]), feet_rel[..., 2:]], axis=-1)
    n = len(yaw)
    root = np.empty((n, 3))
    change = np.flatnonzero(np.diff(stance)) + 1
    starts = np.concatenate([[0], change])
    ends = np.concatenate([change, [n]])
    anchor = np.asarray(start, dtype=np.float64) + world[0, stance[0], :2]
    prev = stance[0]
    for a, b in zip(starts.tolist(), ends.tolist()):
        leg = stance[a]
        if a > 0:
            root_a = anchor - world[a, prev, :2]
            anchor = root_a + world[a, leg, :2]
        root[a:b, :2] = anchor - world[a:b, leg, :2]
        root[a:b, 2] = -world[a:b, leg, 2]
        prev = leg
    if soles is not None:
        root[:, 2] = np.maximum(root[:, 2], -soles.min(axis=1))
    return root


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
