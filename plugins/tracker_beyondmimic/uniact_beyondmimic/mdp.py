"""BeyondMimic's tracking MDP as small functions (mjlab style) of a batch of robot and reference
states: rewards, terminations and the critic's privileged observation.

Every function takes a :class:`TrackState` holding ``N`` environments and returns ``[N]`` (or
``[N, D]`` for observations). Bodies are :data:`BODIES` (mjlab's G1 tracking set), the anchor is
``torso_link``. Positions and velocities are in the **world** frame: the robot starts on the
reference's root pose, so the anchor-position and body-position rewards pay for walking the
reference's path (``body_frame="anchor"`` gives BeyondMimic's anchor-relative body terms).
Numbers (weights, σ, thresholds) are TRACKER_FACTS.md's.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from uniact_core.rotations import gravity_in_frame, quat_conj, quat_mul, quat_rotvec, quat_to_mat, yaw_of, yaw_quat

#: mjlab's G1 tracking bodies; the anchor is torso_link.
BODIES = (
    "pelvis", "left_hip_roll_link", "left_knee_link", "left_ankle_roll_link", "right_hip_roll_link",
    "right_knee_link", "right_ankle_roll_link", "torso_link", "left_shoulder_roll_link", "left_elbow_link",
    "left_wrist_yaw_link", "right_shoulder_roll_link", "right_elbow_link", "right_wrist_yaw_link",
)  # fmt: skip
ANCHOR = BODIES.index("torso_link")
END_EFFECTORS = tuple(BODIES.index(n) for n in ("left_ankle_roll_link", "right_ankle_roll_link",
                                                "left_wrist_yaw_link", "right_wrist_yaw_link"))  # fmt: skip


@dataclass
class TrackState:
    """``N`` robots and their reference frames at one control step (world frame, wxyz)."""

    body_pos: np.ndarray  # [N, B, 3] robot
    body_quat: np.ndarray  # [N, B, 4]
    body_lin_vel: np.ndarray  # [N, B, 3]
    body_ang_vel: np.ndarray  # [N, B, 3]
    ref_body_pos: np.ndarray  # [N, B, 3] reference
    ref_body_quat: np.ndarray  # [N, B, 4]
    ref_body_lin_vel: np.ndarray  # [N, B, 3]
    ref_body_ang_vel: np.ndarray  # [N, B, 3]
    dof_pos: np.ndarray  # [N, 29]
    action: np.ndarray  # [N, 29] raw policy action
    prev_action: np.ndarray  # [N, 29]
    undesired_contacts: np.ndarray  # [N] bodies other than feet and hands touching anything
    dof_lower: np.ndarray = field(default_factory=lambda: np.full(29, -np.inf))  # [29] soft limits
    dof_upper: np.ndarray = field(default_factory=lambda: np.full(29, np.inf))
    body_frame: str = "world"  # "world" or "anchor" (BeyondMimic's relative body terms)


def quat_error(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle (rad) of the rotation between orientations ``a`` and ``b`` ``[..., 4]``."""
    return np.linalg.norm(quat_rotvec(quat_mul(quat_conj(a), b)), axis=-1)


def relative_ref_bodies(s: TrackState) -> tuple[np.ndarray, np.ndarray]:
    """Reference bodies moved so that the reference anchor sits on the robot's (xy; heading turned
    onto the robot's; heights kept): mjlab's ``body_pos_relative_w``."""
    yaw = yaw_of(s.body_quat[:, ANCHOR]) - yaw_of(s.ref_body_quat[:, ANCHOR])
    turn = yaw_quat(yaw)  # [N, 4]
    rot = quat_to_mat(turn)  # [N, 3, 3]
    anchor_ref = s.ref_body_pos[:, ANCHOR : ANCHOR + 1]
    offset = np.einsum("nij,nbj->nbi", rot, s.ref_body_pos - anchor_ref)
    base = s.body_pos[:, ANCHOR : ANCHOR + 1].copy()
    base[..., 2] = anchor_ref[..., 2]
    pos = base + offset
    quat = quat_mul(turn[:, None], s.ref_body_quat)
    return pos, quat


def _ref_bodies(s: TrackState) -> tuple[np.ndarray, np.ndarray]:
    return (s.ref_body_pos, s.ref_body_quat) if s.body_frame == "world" else relative_ref_bodies(s)


# -- rewards (each in [0, 1] or a penalty ≥ 0; the weight carries the sign) ----------------------


def anchor_pos(s: TrackState, std: float = 0.3) -> np.ndarray:
    err = np.sum((s.ref_body_pos[:, ANCHOR] - s.body_pos[:, ANCHOR]) ** 2, axis=-1)
    return np.exp(-err / std**2)


def anchor_ori(s: TrackState, std: float = 0.4) -> np.ndarray:
    err = quat_error(s.ref_body_quat[:, ANCHOR], s.body_quat[:, ANCHOR]) ** 2
    return np.exp(-err / std**2)


def body_pos(s: TrackState, std: float = 0.3) -> np.ndarray:
    ref, _ = _ref_bodies(s)
    err = np.sum((ref - s.body_pos) ** 2, axis=-1).mean(axis=-1)
    return np.exp(-err / std**2)


def body_ori(s: TrackState, std: float = 0.4) -> np.ndarray:
    _, ref = _ref_bodies(s)
    err = (quat_error(ref, s.body_quat) ** 2).mean(axis=-1)
    return np.exp(-err / std**2)


def body_lin_vel(s: TrackState, std: float = 1.0) -> np.ndarray:
    err = np.sum((s.ref_body_lin_vel - s.body_lin_vel) ** 2, axis=-1).mean(axis=-1)
    return np.exp(-err / std**2)


def body_ang_vel(s: TrackState, std: float = 3.14) -> np.ndarray:
    err = np.sum((s.ref_body_ang_vel - s.body_ang_vel) ** 2, axis=-1).mean(axis=-1)
    return np.exp(-err / std**2)


def action_rate(s: TrackState) -> np.ndarray:
    return np.sum((s.action - s.prev_action) ** 2, axis=-1)


def joint_limits(s: TrackState) -> np.ndarray:
    below = np.clip(s.dof_lower - s.dof_pos, 0.0, None)
    above = np.clip(s.dof_pos - s.dof_upper, 0.0, None)
    return np.sum(below + above, axis=-1)


def undesired_contacts(s: TrackState) -> np.ndarray:
    return s.undesired_contacts.astype(np.float64)


#: name -> (term, weight): BeyondMimic's tracking reward.
REWARDS: dict[str, tuple[Callable[[TrackState], np.ndarray], float]] = {
    "anchor_pos": (anchor_pos, 0.5),
    "anchor_ori": (anchor_ori, 0.5),
    "body_pos": (body_pos, 1.0),
    "body_ori": (body_ori, 1.0),
    "body_lin_vel": (body_lin_vel, 1.0),
    "body_ang_vel": (body_ang_vel, 1.0),
    "action_rate": (action_rate, -0.1),
    "joint_limits": (joint_limits, -10.0),
    "undesired_contacts": (undesired_contacts, -0.1),
}


def reward(s: TrackState, dt: float, weights: dict[str, float] | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Total reward ``[N]`` (Σ weight·term·dt, as Isaac Lab's reward manager) and each weighted term."""
    total = np.zeros(len(s.body_pos))
    terms = {}
    for name, (fn, weight) in REWARDS.items():
        w = weight if weights is None else weights.get(name, weight)
        if w == 0:
            continue
        terms[name] = w * fn(s) * dt
        total += terms[name]
    return total, terms


# -- terminations ------------------------------------------------------------------------------


def anchor_height(s: TrackState, threshold: float = 0.25) -> np.ndarray:
    return np.abs(s.ref_body_pos[:, ANCHOR, 2] - s.body_pos[:, ANCHOR, 2]) > threshold


def anchor_gravity(s: TrackState, threshold: float = 0.8) -> np.ndarray:
    g_ref = gravity_in_frame(s.ref_body_quat[:, ANCHOR])[..., 2]
    g = gravity_in_frame(s.body_quat[:, ANCHOR])[..., 2]
    return np.abs(g_ref - g) > threshold


def end_effector_height(s: TrackState, threshold: float = 0.25) -> np.ndarray:
    ee = list(END_EFFECTORS)
    return (np.abs(s.ref_body_pos[:, ee, 2] - s.body_pos[:, ee, 2]) > threshold).any(axis=-1)


TERMINATIONS: dict[str, Callable[[TrackState], np.ndarray]] = {
    "anchor_height": anchor_height,
    "anchor_gravity": anchor_gravity,
    "end_effector_height": end_effector_height,
}


def terminated(s: TrackState) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    hits = {name: fn(s) for name, fn in TERMINATIONS.items()}
    return np.logical_or.reduce(list(hits.values())), hits


# -- the critic's privileged observation -------------------------------------------------------


def privileged(s: TrackState, root_lin_vel_b: np.ndarray) -> np.ndarray:
    """What the critic sees beyond the actor: the reference anchor's position and orientation in
    the robot anchor frame (the root's world error), the pelvis linear velocity, and the robot's
    and the reference's bodies in the robot anchor frame. ``[N, 3 + 6 + 3 + 2·3B]``."""
    rot = quat_to_mat(s.body_quat[:, ANCHOR])  # [N, 3, 3] anchor -> world
    origin = s.body_pos[:, ANCHOR : ANCHOR + 1]
    to_b = lambda p: np.einsum("nji,nbj->nbi", rot, p - origin).reshape(len(p), -1)
    rel = quat_mul(quat_conj(s.body_quat[:, ANCHOR]), s.ref_body_quat[:, ANCHOR])
    ori = quat_to_mat(rel)[:, :, :2].reshape(len(rel), -1)
    anchor = to_b(s.ref_body_pos[:, ANCHOR : ANCHOR + 1])
    return np.concatenate([anchor, ori, root_lin_vel_b, to_b(s.body_pos), to_b(s.ref_body_pos)], axis=-1)


PRIVILEGED_DIM = 3 + 6 + 3 + 2 * 3 * len(BODIES)
