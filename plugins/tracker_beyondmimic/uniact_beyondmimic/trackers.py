"""The trackers: ``pd`` (baseline), ``holosoma-wbt`` (pretrained teacher), ``beyondmimic``
(UniAct's student without global orientation). Each is a controller — observation → PD
targets — that the core's judge (:mod:`uniact_core.sim`) steps in its G1 simulation."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from uniact_beyondmimic.holosoma import wbt_policy
from uniact_beyondmimic.onnx_policy import OnnxPolicy
from uniact_core.paths import models_dir
from uniact_core.robot import g1
from uniact_core.rotations import quat_mul, yaw_of, yaw_quat
from uniact_core.sim.observations import ObsContext, build_observation
from uniact_core.sim.references import dance_arrays, holosoma_dance_clip
from uniact_core.tracker import Observation, Tracker

__all__ = ["BeyondMimicTracker", "HolosomaWBTTracker", "PDTracker", "PolicyTracker", "holosoma_dance_clip"]


class PDTracker(Tracker):
    """Reference joints straight to the PD targets (no policy): the baseline."""

    name = "pd"

    def act(self, obs: Observation) -> np.ndarray:
        return obs.ref_dof_pos


class PolicyTracker(Tracker):
    """Any ONNX policy described by a :class:`~uniact_beyondmimic.onnx_policy.PolicySpec`."""

    name = "onnx"

    def __init__(self, policy: OnnxPolicy) -> None:
        self.policy = policy
        spec = policy.spec
        robot = g1()
        #: policy joint k is UniAct joint perm[k]
        self.perm = np.array([robot.index(n) for n in spec.joint_names])
        if sorted(self.perm.tolist()) != list(range(29)):
            raise ValueError("the policy must drive all 29 G1 joints")
        inv = np.argsort(self.perm)
        self._to_uniact = inv
        self.default_pos = np.asarray(spec.default_pos)[inv]
        self.action_scale = np.asarray(spec.action_scale)[inv]
        self.kp = np.asarray(spec.kp, float)[inv]
        self.kd = np.asarray(spec.kd, float)[inv]
        self.last_action = np.zeros(len(spec.joint_names))
        self.last_obs: np.ndarray | None = None

    def gains(self) -> tuple[np.ndarray, np.ndarray]:
        return self.kp, self.kd  # the policy was trained with these

    def weights(self) -> dict[str, str] | None:
        return {"sha256": self.policy.sha256}

    def reset(self, seed: int | None = None) -> None:
        self.last_action = np.zeros(len(self.policy.spec.joint_names))

    def context(self, obs: Observation) -> ObsContext:
        return ObsContext.of(obs, self.default_pos, self.last_action, self.perm)

    def observation(self, obs: Observation, ctx: ObsContext | None = None) -> np.ndarray:
        return build_observation(ctx or self.context(obs), self.policy.spec.layout)

    def action_to_target(self, action: np.ndarray) -> np.ndarray:
        """PD target (UniAct order) of a raw action (policy order); remembers it as the last action."""
        a = np.clip(action, -self.policy.spec.action_clip, self.policy.spec.action_clip)
        self.last_action = a
        return self.default_pos + self.action_scale * a[self._to_uniact]

    def act(self, obs: Observation) -> np.ndarray:
        self.last_obs = self.observation(obs)
        return self.action_to_target(self.policy.act(self.last_obs))


# -- the concrete trackers -------------------------------------------------------------------


def true_torso_quat(ref_root_quat: np.ndarray, local_torso_quat: np.ndarray, heading: float) -> np.ndarray:
    """The reference's torso orientation in the robot's world: its root orientation ⊗ the FK
    torso (upright pelvis), the reference's start heading turned onto ``heading``."""
    return quat_mul(yaw_quat(heading), quat_mul(ref_root_quat, local_torso_quat))


class HolosomaWBTTracker(PolicyTracker):
    """holosoma's pretrained BeyondMimic-style tracker (``ppo_g1_29dof_dancing.onnx``) on any
    reference: 154-D observation, ``time_step`` input held at 0 (the actions depend on ``obs``
    only). Reference torso orientation: the reference's **true** one (root quaternion ⊗ FK torso,
    its start heading turned onto the robot's) when the reference has a root
    (``Observation.ref_root_quat``), else FK with an upright pelvis at the robot's yaw. It is a
    privileged teacher: the student (``beyondmimic``) sees no global orientation."""

    name = "holosoma-wbt"

    def __init__(
        self,
        policy: str | os.PathLike | None = None,
        embedded_orientation: bool = False,
        root_orientation: bool = True,
    ) -> None:
        super().__init__(OnnxPolicy(policy if policy is not None else wbt_policy()))
        #: Use the dance's own recorded torso orientation (frame = step index) instead of FK with
        #: an upright pelvis: only meaningful when the reference *is* the embedded dance.
        self.embedded_orientation = embedded_orientation
        #: Use the reference's root orientation when it has one: with it the teacher stays up on a
        #: real box lift whose pelvis pitches ~40° (FK with an upright pelvis: falls at 0.7 s).
        self.root_orientation = root_orientation
        self._frame = 0
        self._heading: float | None = None

    def reset(self, seed: int | None = None) -> None:
        self._frame = 0
        self._heading = None
        super().reset(seed)

    def context(self, obs: Observation) -> ObsContext:
        ctx = super().context(obs)
        if self.embedded_orientation:
            quats = dance_arrays()[2]
            t = min(self._frame, len(quats) - 1)
            ctx.__dict__["ref_torso_quat"] = quat_mul(yaw_quat(-yaw_of(quats[0])), quats[t])
        elif self.root_orientation and obs.ref_root_quat is not None:
            if self._heading is None:  # the reference's start heading onto the robot's
                self._heading = float(yaw_of(obs.robot.root_quat()) - yaw_of(obs.ref_root_quat))
            local = obs.robot.reference_frame(obs.ref_dof_pos)["torso_quat"]
            ctx.__dict__["ref_torso_quat"] = true_torso_quat(obs.ref_root_quat, local, self._heading)
        self._frame += 1
        return ctx


def default_student_path() -> Path:
    return models_dir() / "trackers" / "beyondmimic" / "policy.onnx"


class BeyondMimicTracker(PolicyTracker):
    """UniAct's tracker: 151-D observation without global orientation (paper §3.4). Loads the
    shipped distilled student unless ``policy`` names another ONNX export."""

    name = "beyondmimic"

    def __init__(self, policy: str | os.PathLike | None = None) -> None:
        path = Path(policy) if policy is not None else default_student_path()
        if not path.is_file():
            from uniact_core.errors import UniactError

            raise UniactError(f"no tracker policy at {path}; train one with `uniact train tracker --out DIR`")
        super().__init__(OnnxPolicy(path))
