"""Observation terms as small functions of an :class:`ObsContext` (mjlab style), for trackers.

A policy declares its observation as an ordered list of ``(term, dim, scale)``; the tracker
builds the vector by calling :data:`TERMS` in that order. All joint vectors are in the
policy's joint order (``ctx.perm`` maps UniAct's :func:`uniact_core.robot.g1` order to it).
Terms read the robot only through the judge's :class:`~uniact_core.sim.g1.RobotView`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from uniact_core.rotations import gravity_in_frame, quat_conj, quat_mul, quat_to_mat, yaw_of, yaw_quat

if TYPE_CHECKING:
    from uniact_core.sim.g1 import RobotView
    from uniact_core.tracker import Observation


@dataclass
class ObsContext:
    """Everything an observation term may read at one control step (UniAct joint order inside)."""

    robot: RobotView
    ref_dof_pos: np.ndarray  # [29]
    ref_dof_vel: np.ndarray  # [29]
    default_pos: np.ndarray  # [29] policy default pose, UniAct order
    last_action: np.ndarray  # [A] raw previous action, policy order
    perm: np.ndarray  # policy joint k = UniAct joint perm[k]
    cache: dict = field(default_factory=dict)

    @classmethod
    def of(cls, obs: Observation, default_pos: np.ndarray, last_action: np.ndarray, perm: np.ndarray) -> ObsContext:
        """The context of one judge :class:`~uniact_core.tracker.Observation`."""
        return cls(obs.robot, obs.ref_dof_pos, obs.ref_dof_vel, default_pos, last_action, perm)

    @cached_property
    def q(self) -> np.ndarray:
        return self.robot.dof_pos()

    @cached_property
    def dq(self) -> np.ndarray:
        return self.robot.dof_vel()

    @cached_property
    def ref_torso_quat(self) -> np.ndarray:
        """Reference torso orientation: FK of the reference with an upright pelvis, turned to the
        robot's current pelvis yaw (references carry no root)."""
        local = self.robot.reference_frame(self.ref_dof_pos)["torso_quat"]
        return quat_mul(yaw_quat(yaw_of(self.robot.root_quat())), local)


def _p(ctx: ObsContext, v: np.ndarray) -> np.ndarray:
    return v[ctx.perm]


def actions(ctx: ObsContext) -> np.ndarray:
    return ctx.last_action


def base_ang_vel(ctx: ObsContext) -> np.ndarray:
    return ctx.robot.ang_vel_b()


def base_lin_vel(ctx: ObsContext) -> np.ndarray:
    return ctx.robot.lin_vel_b()


def projected_gravity(ctx: ObsContext) -> np.ndarray:
    return gravity_in_frame(ctx.robot.root_quat())


def dof_pos(ctx: ObsContext) -> np.ndarray:
    return _p(ctx, ctx.q - ctx.default_pos)


def dof_vel(ctx: ObsContext) -> np.ndarray:
    return _p(ctx, ctx.dq)


def motion_command(ctx: ObsContext) -> np.ndarray:
    """Reference joint positions (absolute) and velocities (BeyondMimic ``command``)."""
    return np.concatenate([_p(ctx, ctx.ref_dof_pos), _p(ctx, ctx.ref_dof_vel)])


def ref_dof_pos(ctx: ObsContext) -> np.ndarray:
    return _p(ctx, ctx.ref_dof_pos - ctx.default_pos)


def ref_dof_vel(ctx: ObsContext) -> np.ndarray:
    return _p(ctx, ctx.ref_dof_vel)


def motion_ref_ori_b(ctx: ObsContext) -> np.ndarray:
    """First two columns (row-major) of R(conj(q_robot_torso) ⊗ q_ref_torso)."""
    rel = quat_mul(quat_conj(ctx.robot.torso_quat()), ctx.ref_torso_quat)
    return quat_to_mat(rel)[:, :2].reshape(-1)


def motion_anchor_pos_b(ctx: ObsContext) -> np.ndarray:
    """Reference anchor position in the robot anchor frame. References have no root, so the
    reference anchor is placed at the robot's: always zero (no position feedback)."""
    return np.zeros(3)


#: term name -> (function, dim or None for "number of policy joints" multiples)
TERMS: dict[str, tuple[Callable[[ObsContext], np.ndarray], int]] = {
    "actions": (actions, 29),
    "base_ang_vel": (base_ang_vel, 3),
    "base_lin_vel": (base_lin_vel, 3),
    "projected_gravity": (projected_gravity, 3),
    "dof_pos": (dof_pos, 29),
    "dof_vel": (dof_vel, 29),
    "motion_command": (motion_command, 58),
    "ref_dof_pos": (ref_dof_pos, 29),
    "ref_dof_vel": (ref_dof_vel, 29),
    "motion_ref_ori_b": (motion_ref_ori_b, 6),
    "motion_anchor_pos_b": (motion_anchor_pos_b, 3),
}
#: mjlab / BeyondMimic names for the same terms.
ALIASES = {
    "joint_pos": "dof_pos",
    "joint_vel": "dof_vel",
    "command": "motion_command",
    "motion_anchor_ori_b": "motion_ref_ori_b",
    "last_action": "actions",
}


def term(name: str) -> tuple[Callable[[ObsContext], np.ndarray], int]:
    key = ALIASES.get(name, name)
    if key not in TERMS:
        raise KeyError(f"unknown observation term {name!r}; known: {', '.join(sorted(TERMS) + sorted(ALIASES))}")
    return TERMS[key]


def build_observation(ctx: ObsContext, layout: list[tuple[str, int, float]]) -> np.ndarray:
    parts = []
    for name, dim, scale in layout:
        value = np.asarray(term(name)[0](ctx), dtype=np.float64)
        if value.shape != (dim,):
            raise ValueError(f"observation term {name!r} gave shape {value.shape}, layout says ({dim},)")
        parts.append(value * scale)
    return np.concatenate(parts)
