"""The interface a motion tracker implements: a controller that maps what it observes of the
simulated G1 to PD targets (or joint torques). The core steps the simulation and judges it.

A tracker never steps physics and never reports its own falls: :class:`uniact_core.sim.Judge`
owns one :class:`~uniact_core.sim.G1Sim` per tracker, builds an :class:`Observation` at every
control step, applies the tracker's :meth:`Tracker.act`, and applies the one fall rule
(:mod:`uniact_core.sim.fall`) — so every tracker is measured by the same judge.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uniact_core.motion import MotionClip

if TYPE_CHECKING:  # the simulation imports mujoco; the interface does not need it at import time
    from uniact_core.sim.g1 import RobotView


@dataclass
class TrackResult:
    """What the robot did while tracking a reference, one row per control step."""

    dof_pos: np.ndarray  # [T, 29] executed joint positions
    root_pos: np.ndarray  # [T, 3] world
    root_quat: np.ndarray  # [T, 4] wxyz
    joint_error: np.ndarray  # [T] mean |q - q_ref| (rad)
    fell: bool  # the judge's verdict, never the tracker's
    fall_step: int | None = None
    info: dict[str, Any] = field(default_factory=dict)

    def as_clip(self, fps: float) -> MotionClip:
        return MotionClip(self.dof_pos, fps, root_pos=self.root_pos, root_quat=self.root_quat, meta=dict(self.info))


@dataclass
class StepResult:
    """The robot after one judged control step."""

    dof_pos: np.ndarray  # [29]
    root_pos: np.ndarray  # [3]
    root_quat: np.ndarray  # [4]
    fell: bool  # the judge's verdict
    reason: str | None = None  # why the judge called it a fall


@dataclass(frozen=True)
class Observation:
    """What a tracker sees at one control step (UniAct joint order, :func:`uniact_core.robot.g1`).

    ``robot`` is a read-only view of the simulated robot (joint state, pelvis and torso
    orientation, body-frame velocities, FK of a reference frame); the reference frame comes with
    its velocity (given, or finite differences of consecutive frames). ``ref_root_pos`` /
    ``ref_root_quat`` are the reference's root in *its own* world frame when the reference has
    one (imported corpus clips, UA-Net-mini trajectory walks), else ``None``: a tracker that
    walks a path (``holosoma-loco``) reads its velocity from them."""

    robot: RobotView
    ref_dof_pos: np.ndarray  # [29]
    ref_dof_vel: np.ndarray  # [29]
    step: int  # control steps since reset
    ref_root_pos: np.ndarray | None = None  # [3] reference world frame, or None (joints only)
    ref_root_quat: np.ndarray | None = None  # [4] wxyz, or None


@dataclass(frozen=True)
class Torques:
    """Joint torques ``[29]`` (N·m, UniAct order) to hold for one control step; the judge clips
    them to the G1's effort limits, as it does PD torques."""

    tau: np.ndarray


#: What :meth:`Tracker.act` returns: PD position targets ``[29]`` (rad) or :class:`Torques`.
Action = np.ndarray | Torques


class Tracker(abc.ABC):
    """A controller for the simulated G1: observation → PD targets (or torques).

    Subclasses set :attr:`name` and implement :meth:`act`. The judge runs PD at 200 Hz with the
    gains of :meth:`gains` (the G1's own by default) towards the targets, ``200 / control_hz``
    physics steps per control step."""

    name: ClassVar[str]
    #: Policy (control) rate; references are resampled to it. Must divide the 200 Hz physics rate.
    control_hz: ClassVar[float] = 50.0

    def reset(self, seed: int | None = None) -> None:
        """Forget the previous episode (last action, clocks); called by the judge after it stood
        the robot up. ``seed`` is the episode's seed, for stochastic controllers."""

    @abc.abstractmethod
    def act(self, obs: Observation) -> Action:
        """One control step: PD targets ``[29]`` (or :class:`Torques`) for ``obs``."""

    def gains(self) -> tuple[np.ndarray, np.ndarray] | None:
        """PD gains ``(kp [29], kd [29])`` in UniAct order that this controller was trained
        with, or ``None`` for the G1's (:attr:`uniact_core.robot.RobotSpec.kp` / ``kd``)."""
        return None

    def weights(self) -> dict[str, str] | None:
        """``{"sha256": ...}`` of the trained policy behind this tracker, or ``None`` for a fixed
        controller; evaluations key their resumable results on it."""
        return None
