"""The trackers: ``pd`` (baseline), ``holosoma-wbt`` (pretrained teacher), ``beyondmimic``
(UniAct's student without global orientation). All share :class:`G1Sim`."""

from __future__ import annotations

import abc

import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from uniact_core.motion import MotionClip
from uniact_core.paths import models_dir
from uniact_core.robot import g1
from uniact_core.tracker import StepResult, Tracker

from uniact_beyondmimic.mdp import ObsContext, build_observation
from uniact_beyondmimic.onnx_policy import OnnxPolicy
from uniact_core.rotations import quat_mul, yaw_of, yaw_quat
from uniact_beyondmimic.sim import G1Sim, SimConfig


class SimTracker(Tracker):
    """Common part: one :class:`G1Sim`, reference velocity by finite differences when not given."""

    name = "sim"

    def __init__(self, sim_config: SimConfig | None = None) -> None:
        self.sim = G1Sim(sim_config)
        self._prev_ref: np.ndarray | None = None

    def _state(self, fell: bool) -> StepResult:
        s = self.sim
        return StepResult(s.dof_pos(), s.root_pos(), s.root_quat(), fell)

    def reset(self, initial_dof_pos: np.ndarray | None = None, seed: int | None = None) -> StepResult:
        self.sim.reset(initial_dof_pos, seed=seed)
        self._prev_ref = None
        return self._state(False)

    def _ref_vel(self, ref: np.ndarray, vel: np.ndarray | None) -> np.ndarray:
        if vel is not None:
            out = np.asarray(vel, dtype=np.float64)
        elif self._prev_ref is None:
            out = np.zeros(29)
        else:
            out = (ref - self._prev_ref) * self.control_hz
        self._prev_ref = ref.copy()
        return out

    @abc.abstractmethod
    def target(self, ref: np.ndarray, vel: np.ndarray) -> np.ndarray:
        """PD position targets ``[29]`` for one reference frame (the policy, or the frame itself)."""

    def step(self, reference_dof_pos: np.ndarray, reference_dof_vel: np.ndarray | None = None) -> StepResult:
        ref = np.asarray(reference_dof_pos, dtype=np.float64)
        vel = self._ref_vel(ref, reference_dof_vel)
        self.sim.step(self.target(ref, vel))
        return self._state(self.sim.fallen(ref))


class PDTracker(SimTracker):
    """Reference joints straight to the PD targets (no policy): the baseline."""

    name = "pd"

    def target(self, ref: np.ndarray, vel: np.ndarray) -> np.ndarray:
        return ref


class PolicyTracker(SimTracker):
    """Any ONNX policy described by a :class:`~uniact_beyondmimic.onnx_policy.PolicySpec`."""

    name = "onnx"

    def __init__(self, policy: OnnxPolicy, sim_config: SimConfig | None = None) -> None:
        super().__init__(sim_config)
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
        self.sim.kp = np.asarray(spec.kp, float)[inv]
        self.sim.kd = np.asarray(spec.kd, float)[inv]
        self.last_action = np.zeros(len(spec.joint_names))
        self.last_obs: np.ndarray | None = None

    def weights(self) -> dict[str, str] | None:
        return {"sha256": self.policy.sha256}

    def reset(self, initial_dof_pos: np.ndarray | None = None, seed: int | None = None) -> StepResult:
        self.last_action = np.zeros(len(self.policy.spec.joint_names))
        return super().reset(initial_dof_pos, seed)

    def context(self, ref: np.ndarray, vel: np.ndarray) -> ObsContext:
        return ObsContext(self.sim, ref, vel, self.default_pos, self.last_action, self.perm)

    def observation(self, ref: np.ndarray, vel: np.ndarray, ctx: ObsContext | None = None) -> np.ndarray:
        return build_observation(ctx or self.context(ref, vel), self.policy.spec.layout)

    def action_to_target(self, action: np.ndarray) -> np.ndarray:
        """PD target (UniAct order) of a raw action (policy order); remembers it as the last action."""
        a = np.clip(action, -self.policy.spec.action_clip, self.policy.spec.action_clip)
        self.last_action = a
        return self.default_pos + self.action_scale * a[self._to_uniact]

    def target(self, ref: np.ndarray, vel: np.ndarray) -> np.ndarray:
        self.last_obs = self.observation(ref, vel)
        return self.action_to_target(self.policy.act(self.last_obs))


# -- the concrete trackers -------------------------------------------------------------------


@lru_cache(maxsize=1)
def _wbt_bytes() -> bytes:
    from uniact_core.holosoma_assets import WBT_ONNX, holosoma_wheel, read_member

    return read_member(holosoma_wheel(), WBT_ONNX)


class HolosomaWBTTracker(PolicyTracker):
    """holosoma's pretrained BeyondMimic-style tracker (``ppo_g1_29dof_dancing.onnx``) on any
    reference: 154-D observation, reference torso orientation from FK (upright pelvis at the
    robot's yaw), ``time_step`` input held at 0 (the actions depend on ``obs`` only)."""

    name = "holosoma-wbt"

    def __init__(
        self,
        policy: str | os.PathLike | None = None,
        sim_config: SimConfig | None = None,
        embedded_orientation: bool = False,
    ) -> None:
        super().__init__(OnnxPolicy(policy if policy is not None else _wbt_bytes()), sim_config)
        #: Use the dance's own recorded torso orientation (frame = step index) instead of FK with
        #: an upright pelvis: only meaningful when the reference *is* the embedded dance.
        self.embedded_orientation = embedded_orientation
        self._frame = 0

    def reset(self, initial_dof_pos=None, seed=None):
        self._frame = 0
        return super().reset(initial_dof_pos, seed)

    def context(self, ref, vel):
        ctx = super().context(ref, vel)
        if self.embedded_orientation:
            quats = _dance_arrays()[2]
            t = min(self._frame, len(quats) - 1)
            ctx.__dict__["ref_torso_quat"] = quat_mul(yaw_quat(-yaw_of(quats[0])), quats[t])
        self._frame += 1
        return ctx


def default_student_path() -> Path:
    return models_dir() / "trackers" / "beyondmimic" / "policy.onnx"


class BeyondMimicTracker(PolicyTracker):
    """UniAct's tracker: 151-D observation without global orientation (paper §3.4). Loads the
    shipped distilled student unless ``policy`` names another ONNX export."""

    name = "beyondmimic"

    def __init__(self, policy: str | os.PathLike | None = None, sim_config: SimConfig | None = None) -> None:
        path = Path(policy) if policy is not None else default_student_path()
        if not path.is_file():
            from uniact_core.errors import UniactError

            raise UniactError(f"no tracker policy at {path}; train one with `uniact train tracker --out DIR`")
        super().__init__(OnnxPolicy(path), sim_config)


@lru_cache(maxsize=1)
def _dance_arrays() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint positions, velocities and torso orientations (wxyz, world) of the embedded dance."""
    import onnxruntime as ort

    session = ort.InferenceSession(_wbt_bytes(), providers=["CPUExecutionProvider"])
    obs = np.zeros((1, 154), np.float32)
    names = ["joint_pos", "joint_vel", "ref_quat_xyzw"]
    rows = [session.run(names, {"obs": obs, "time_step": np.array([[t]], np.float32)}) for t in range(DANCE_FRAMES)]
    jp = np.stack([r[0][0] for r in rows]).astype(np.float64)
    jv = np.stack([r[1][0] for r in rows]).astype(np.float64)
    xyzw = np.stack([r[2][0] for r in rows]).astype(np.float64)
    return jp, jv, np.concatenate([xyzw[:, 3:], xyzw[:, :3]], axis=1)


DANCE_FRAMES = 6574  # 131.5 s at 50 Hz


def holosoma_dance_clip() -> MotionClip:
    """The 131.5 s dance embedded in the WBT ONNX (its ``joint_pos`` output per ``time_step``)."""
    return MotionClip(_dance_arrays()[0], 50.0, meta={"source": "holosoma ppo_g1_29dof_dancing.onnx"})
