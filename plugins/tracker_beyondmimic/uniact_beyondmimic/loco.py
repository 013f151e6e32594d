"""``holosoma-loco``: holosoma's velocity-command locomotion policy walking a reference's root path.

The policy (``ppo_g1_29dof.onnx`` in the ``holosoma-inference`` wheel) knows nothing of reference
joints: it walks a planar velocity command (vx, vy in the pelvis heading frame, yaw rate) with a
1 s gait clock. This tracker turns a reference into that command and lets the policy drive the
legs and waist; the arms (:data:`REFERENCE_JOINTS`) go to the reference via PD targets.

Command derivation, per 50 Hz control step:

* the reference's planar root pose (x, y, yaw) comes from its ``root_pos`` / ``root_quat`` when
  it has them (corpus clips, UA-Net-mini trajectory walks), otherwise from :class:`FootOdometer`,
  the online form of :func:`uniact_core.odometry.kinematic_root` (the stance foot does not slip);
* its velocity is the finite difference over the last :data:`WINDOW_S` (one gait cycle, so the
  pelvis sway of each step cancels), turned into the reference's heading frame;
* the reference path is anchored at the robot's start pose, and the position and yaw error
  against it feed back (``kp_pos``, ``kp_yaw``): the policy walks ~0.39 m/s when told 0.5
  (TRACKER_FACTS.md), so pure feed-forward would fall behind;
* commands inside a dead band are zero, so a standing reference stands (holosoma holds the gait
  phase at π for a zero command; a command hovering around zero would keep restarting the gait).
"""

from __future__ import annotations

from collections import deque
from pathlib import Path

import numpy as np

from uniact_beyondmimic.onnx_policy import OnnxPolicy, PolicySpec
from uniact_beyondmimic.trackers import PolicyTracker
from uniact_core.robot import g1
from uniact_core.rotations import rotate_xy, yaw_of
from uniact_core.sim import observations as mdp
from uniact_core.sim.observations import ObsContext
from uniact_core.tracker import Observation

#: holosoma's ``loco_g1_29dof`` actor terms, concatenated in alphabetical order of term name (as
#: holosoma does; the config order makes the robot fall), with their scales: 100-D.
LOCO_LAYOUT: list[tuple[str, int, float]] = [
    ("actions", 29, 1.0),
    ("base_ang_vel", 3, 0.25),
    ("command_ang_vel", 1, 1.0),
    ("command_lin_vel", 2, 1.0),
    ("cos_phase", 2, 1.0),
    ("dof_pos", 29, 1.0),
    ("dof_vel", 29, 0.05),
    ("projected_gravity", 3, 1.0),
    ("sin_phase", 2, 1.0),
]
LOCO_ACTION_SCALE = 0.25  # holosoma's locomotion task: q* = default + 0.25·a for every joint
GAIT_PERIOD_S = 1.0
WINDOW_S = 1.0  # reference velocity over one gait cycle (two steps): the pelvis sway cancels
#: Joints whose PD targets come from the reference rather than the policy: the arms. The waist
#: stays the policy's by default (``reference_waist=True`` hands it over): with the reference's
#: waist the root path RMSE on UA-Net-mini walks grew from 0.41 to 0.70 m (docs/TRACKERS.md).
REFERENCE_JOINTS = tuple(n for n in g1().joint_names if n.startswith(("left_shoulder", "left_elbow", "left_wrist",
                                                                         "right_shoulder", "right_elbow", "right_wrist")))
WAIST_JOINTS = ("waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint")
#: Lateral command limit (m/s). The metadata allows ±1, but a lateral command that large (position
#: feedback asks for it after a turn) makes the policy shuffle instead of walk: RMSE 1.04 → 0.70 m.
MAX_LATERAL = 0.4


def _wrap(angle: np.ndarray | float) -> np.ndarray | float:
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


class FootOdometer:
    """Root pose of a joints-only reference, one frame at a time: the online form of
    :func:`uniact_core.odometry.kinematic_root` (same stance rule, same anchoring; the same
    numbers frame by frame, tested), so a streamed reference can be walked too."""

    def __init__(self, hysteresis: float = 1e-3) -> None:
        from uniact_core.g1_model import FOOT_SITES
        from uniact_core.kinematics import G1Kinematics

        self.kin = G1Kinematics(body_names=FOOT_SITES)
        self.hysteresis = hysteresis
        self.stance: int | None = None

    def reset(self) -> None:
        self.stance = None

    def update(self, dof_pos: np.ndarray) -> tuple[np.ndarray, float]:
        """``(root_xy [2], yaw)`` of the next reference frame ``[29]``; the first frame is at the origin, yaw 0."""
        feet, quats = self.kin.forward(np.asarray(dof_pos, float)[None], root_pos=np.zeros(3), root_quat=np.array([1.0, 0, 0, 0]))
        feet, rel_yaw = feet[0], yaw_of(quats[0])  # [2, 3] feet in the pelvis frame, [2] their yaw
        if self.stance is None:
            self.stance = int(np.argmin(feet[:, 2]))
            self.foot_yaw, self.yaw = float(rel_yaw[self.stance]), 0.0
            self.anchor = rotate_xy(0.0, feet[self.stance, :2])
            self.root = np.zeros(2)
            return self.root.copy(), self.yaw
        zl, zr = feet[0, 2], feet[1, 2]
        prev = self.stance
        if (prev == 0 and zr < zl - self.hysteresis) or (prev == 1 and zl < zr - self.hysteresis):
            new = 1 - prev
            # At the switch frame the pelvis still turns about the old foot; the new foot is anchored
            # at that same frame (kinematic_root's rule).
            self.yaw = self.foot_yaw - float(rel_yaw[prev])
            self.foot_yaw = self.yaw + float(rel_yaw[new])  # the new stance foot's world yaw
            root_a = self.anchor - rotate_xy(self.yaw, feet[prev, :2])
            self.anchor = root_a + rotate_xy(self.yaw, feet[new, :2])
            self.stance = new
        self.yaw = self.foot_yaw - float(rel_yaw[self.stance])
        self.root = self.anchor - rotate_xy(self.yaw, feet[self.stance, :2])
        return self.root.copy(), self.yaw


class HolosomaLocoTracker(PolicyTracker):
    """holosoma's velocity-command walking policy following the reference's root velocity; legs
    from the policy, :data:`REFERENCE_JOINTS` (and with ``reference_waist`` the waist) from the reference."""

    name = "holosoma-loco"

    def __init__(self, policy=None, kp_pos: float = 2.0, kp_yaw: float = 1.0, dead_band: float = 0.1,
                 reference_waist: bool = False) -> None:
        from uniact_beyondmimic.holosoma import loco_policy

        data = loco_policy() if policy is None else Path(policy).read_bytes()
        policy = OnnxPolicy(data, spec=loco_spec)
        super().__init__(policy)
        robot = g1()
        ranges = policy.metadata.get("command_ranges") or {}
        self.max_lin = np.array([max(np.abs(ranges.get("lin_vel_x", [-1, 1]))),
                                 min(MAX_LATERAL, max(np.abs(ranges.get("lin_vel_y", [-1, 1]))))])
        self.max_ang = float(max(np.abs(ranges.get("ang_vel_yaw", [-1, 1]))))
        self.kp_pos, self.kp_yaw, self.dead_band = float(kp_pos), float(kp_yaw), float(dead_band)
        joints = REFERENCE_JOINTS + (WAIST_JOINTS if reference_waist else ())
        self.from_reference = np.array([robot.index(n) for n in joints])
        self.odometer = FootOdometer()
        self._window = max(1, round(WINDOW_S * self.control_hz))
        self.reset()

    # -- episode state ----------------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        super().reset(seed)
        self.odometer.reset()
        self._history: deque[tuple[np.ndarray, float]] = deque(maxlen=self._window + 1)
        self._start: tuple[np.ndarray, float, np.ndarray, float] | None = None  # ref xy, yaw, robot xy, yaw
        self._unwrapped_yaw: float | None = None
        self.phase = np.array([0.0, np.pi])  # left foot at 0, right at π (holosoma)
        self.standing = False
        self.command = np.zeros(3)  # vx, vy (heading frame), yaw rate

    # -- the command ------------------------------------------------------------------------------
    def reference_pose(self, obs: Observation) -> tuple[np.ndarray, float]:
        """Planar pose (xy, continuous yaw) of the reference frame: its root when it has one, else odometry."""
        if obs.ref_root_pos is not None and obs.ref_root_quat is not None:
            xy, yaw = np.asarray(obs.ref_root_pos[:2], float), float(yaw_of(obs.ref_root_quat))
        else:
            xy, yaw = self.odometer.update(obs.ref_dof_pos)
        if self._unwrapped_yaw is not None:  # unwrap so that differences over the window are turns, not ±2π jumps
            yaw = self._unwrapped_yaw + float(_wrap(yaw - self._unwrapped_yaw))
        self._unwrapped_yaw = yaw
        return xy, yaw

    def velocity_command(self, obs: Observation) -> np.ndarray:
        """``[vx, vy, yaw rate]``: the reference's velocity in its heading frame plus feedback
        towards its path anchored at the robot's start pose, dead band, then the policy's ranges."""
        ref_xy, ref_yaw = self.reference_pose(obs)
        robot_xy = obs.robot.root_pos()[:2]
        robot_yaw = float(yaw_of(obs.robot.root_quat()))
        if self._start is None:
            self._start = (ref_xy.copy(), ref_yaw, robot_xy.copy(), robot_yaw)
        self._history.append((ref_xy, ref_yaw))
        old_xy, old_yaw = self._history[0]
        span = (len(self._history) - 1) / self.control_hz
        if span > 0:
            lin = rotate_xy(-0.5 * (ref_yaw + old_yaw), (ref_xy - old_xy) / span)  # heading frame, mid-window yaw
            ang = (ref_yaw - old_yaw) / span
        else:
            lin, ang = np.zeros(2), 0.0
        # the reference path and heading in the robot's world, anchored at both start poses
        ref0_xy, ref0_yaw, rob0_xy, rob0_yaw = self._start
        turn = rob0_yaw - ref0_yaw
        target_xy = rob0_xy + rotate_xy(turn, ref_xy - ref0_xy)
        target_yaw = ref_yaw + turn
        lin = lin + self.kp_pos * rotate_xy(-robot_yaw, target_xy - robot_xy)
        ang = ang + self.kp_yaw * float(_wrap(target_yaw - robot_yaw))
        command = np.array([*np.clip(lin, -self.max_lin, self.max_lin), np.clip(ang, -self.max_ang, self.max_ang)])
        if np.linalg.norm(command[:2]) < self.dead_band and abs(command[2]) < self.dead_band:
            command[:] = 0.0
        return command

    def _advance_phase(self) -> None:
        # holosoma's LocomotionPolicy.update_phase_time: before the observation of each step
        self.phase = np.fmod(self.phase + 2 * np.pi / (self.control_hz * GAIT_PERIOD_S) + np.pi, 2 * np.pi) - np.pi
        if np.linalg.norm(self.command[:2]) < 0.01 and abs(self.command[2]) < 0.01:
            self.phase = np.array([np.pi, np.pi])  # standing: both feet in the same phase
            self.standing = True
        elif self.standing:
            self.phase = np.array([0.0, np.pi])  # starting to walk again
            self.standing = False

    # -- observation and action -------------------------------------------------------------------
    def observation(self, obs: Observation, ctx: ObsContext | None = None) -> np.ndarray:
        ctx = ctx or self.context(obs)
        own = {
            "command_lin_vel": self.command[:2],
            "command_ang_vel": self.command[2:],
            "sin_phase": np.sin(self.phase),
            "cos_phase": np.cos(self.phase),
        }
        parts = [(own[n] if n in own else mdp.term(n)[0](ctx)) * s for n, _, s in self.policy.spec.layout]
        return np.concatenate(parts)

    def act(self, obs: Observation) -> np.ndarray:
        self.command = self.velocity_command(obs)
        self._advance_phase()
        self.last_obs = self.observation(obs)
        target = self.action_to_target(self.policy.act(self.last_obs))
        target[self.from_reference] = obs.ref_dof_pos[self.from_reference]
        return target


def loco_spec(meta: dict) -> PolicySpec:
    """The loco policy's layout from its metadata (joint names, gains): it has no experiment config,
    so the 100-D layout is holosoma's own (:data:`LOCO_LAYOUT`) and the default pose the G1's."""
    names = tuple(meta["dof_names"])
    robot = g1()
    default = np.asarray(robot.default_pos)[[robot.index(n) for n in names]]  # same pose as holosoma's config
    return PolicySpec(joint_names=names, kp=np.asarray(meta["kp"], float), kd=np.asarray(meta["kd"], float),
                      default_pos=default, action_scale=np.full(len(names), LOCO_ACTION_SCALE),
                      layout=list(LOCO_LAYOUT), format="holosoma-loco")  # fmt: skip