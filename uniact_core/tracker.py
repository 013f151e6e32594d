"""The interface every motion tracker implements: follow a joint-space reference in physics."""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from uniact_core.motion import MotionClip


@dataclass
class TrackResult:
    """What the robot did while tracking a reference, one row per control step."""

    dof_pos: np.ndarray  # [T, 29] executed joint positions
    root_pos: np.ndarray  # [T, 3] world
    root_quat: np.ndarray  # [T, 4] wxyz
    joint_error: np.ndarray  # [T] mean |q - q_ref| (rad)
    fell: bool
    fall_step: int | None = None
    info: dict[str, Any] = field(default_factory=dict)

    def as_clip(self, fps: float) -> MotionClip:
        return MotionClip(self.dof_pos, fps, root_pos=self.root_pos, root_quat=self.root_quat, meta=dict(self.info))


@dataclass
class StepResult:
    dof_pos: np.ndarray  # [29]
    root_pos: np.ndarray  # [3]
    root_quat: np.ndarray  # [4]
    fell: bool


class Tracker(abc.ABC):
    """A physics-based tracker. One instance owns one simulated robot."""

    name: ClassVar[str]
    #: Policy (control) rate; references are resampled to it.
    control_hz: ClassVar[float] = 50.0

    @abc.abstractmethod
    def reset(self, initial_dof_pos: np.ndarray | None = None, seed: int | None = None) -> StepResult:
        """Put the robot on the floor in the given (or default) pose."""

    @abc.abstractmethod
    def step(self, reference_dof_pos: np.ndarray, reference_dof_vel: np.ndarray | None = None) -> StepResult:
        """Advance one control step towards one reference frame ``[29]``."""

    def weights(self) -> dict[str, str] | None:
        """``{"sha256": ...}`` of the trained policy behind this tracker, or ``None`` for a fixed
        controller; evaluations key their resumable results on it."""
        return None

    def run(self, reference: MotionClip, seed: int | None = None) -> TrackResult:
        """Track a whole clip, resampled to ``control_hz``; stops at the first fall."""
        ref = reference.resample(self.control_hz)
        vel = ref.dof_vel()
        state = self.reset(ref.dof_pos[0], seed=seed)
        rows, errors = [], []
        fall_step = None
        for t in range(ref.num_frames):
            state = self.step(ref.dof_pos[t], vel[t])
            rows.append(state)
            errors.append(float(np.abs(state.dof_pos - ref.dof_pos[t]).mean()))
            if state.fell:
                fall_step = t
                break
        return TrackResult(
            dof_pos=np.stack([r.dof_pos for r in rows]),
            root_pos=np.stack([r.root_pos for r in rows]),
            root_quat=np.stack([r.root_quat for r in rows]),
            joint_error=np.asarray(errors),
            fell=fall_step is not None,
            fall_step=fall_step,
            info={"tracker": self.name},
        )
