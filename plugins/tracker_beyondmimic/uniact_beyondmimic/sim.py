"""The G1 in MuJoCo for tracking: PD control at 200 Hz, a 50 Hz control step, domain
randomization, and the fall rule.

Fall rule (see docs/TRACKERS.md), checked after every control step:

1. **Floor contact**: a body touches the floor that the reference does not put near it. The
   feet are always allowed; any other body is allowed only while the reference (FK with an
   upright pelvis, lowest sole on the floor) has that body's origin below
   ``allowed_contact_height`` (0.15 m) — e.g. hands on the floor, kneeling.
2. **Torso tilt**: ``|g_z(robot torso) − g_z(reference torso)| > 0.8``, where ``g_z`` is the z
   component of world gravity in the ``torso_link`` frame (BeyondMimic's anchor-orientation
   termination). The reference torso comes from the same FK, so a deep squat (torso 0.45 m, pelvis
   pitched by the waist) is compared with itself, not with "standing", and is no fall.

There is deliberately no "pelvis below X m" rule: the holosoma dance squats to a 0.454 m torso.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from uniact_core.g1_model import (
    FOOT_BODIES,
    JOINT_QPOS,
    JOINT_QVEL,
    TORSO_BODY,
    actuator_ids,
    build_model,
)
from uniact_core.kinematics import G1Kinematics
from uniact_core.robot import g1

from uniact_core.rotations import gravity_in_frame, quat_to_mat

DECIMATION = 4


@dataclass
class RandomizationConfig:
    """Domain randomization (all off by default). Ranges are uniform."""

    friction: tuple[float, float] | None = None  # floor friction, e.g. (0.5, 1.5)
    joint_offset: float = 0.0  # PD-target calibration offset per joint, U(-x, x) rad, e.g. 0.05
    com_offset: float = 0.0  # torso CoM shift per axis, U(-x, x) m, e.g. 0.02
    push_interval_s: tuple[float, float] | None = None  # e.g. (1.0, 3.0)
    push_velocity: float = 0.5  # added pelvis xy velocity, U(-x, x) m/s

    @classmethod
    def paper(cls) -> "RandomizationConfig":
        """The paper's randomization (friction, joint offsets, CoM) plus BeyondMimic pushes."""
        return cls(friction=(0.5, 1.5), joint_offset=0.05, com_offset=0.02, push_interval_s=(1.0, 3.0))


@dataclass
class SimConfig:
    decimation: int = DECIMATION
    randomization: RandomizationConfig = field(default_factory=RandomizationConfig)
    gravity_z_threshold: float = 0.8  # BeyondMimic anchor orientation termination
    allowed_contact_height: float = 0.15  # m, reference body origin height that allows contact
    check_contacts: bool = True


class G1Sim:
    """One simulated G1 (UniAct joint order everywhere)."""

    def __init__(self, config: SimConfig | None = None) -> None:
        self.config = config or SimConfig()
        self.spec = g1()
        self.model = build_model(scene=True)
        self.data = mujoco.MjData(self.model)
        if not np.array_equal(actuator_ids(self.model), np.arange(29)):
            raise ValueError("actuators are not in joint order")
        self.kp = np.asarray(self.spec.kp, dtype=np.float64)
        self.kd = np.asarray(self.spec.kd, dtype=np.float64)
        self.effort = np.asarray(self.spec.effort_limit, dtype=np.float64)
        self.kinematics = G1Kinematics(model=build_model(scene=False))
        self._torso = self.model.body(TORSO_BODY).id
        self._torso_k = self.kinematics.index(TORSO_BODY)
        self._floor = self.model.geom("floor").id
        # kinematics body list == model bodies without the world body
        names = self.kinematics.body_names
        self._body_of_k = np.array([self.model.body(n).id for n in names])
        self._feet = {self.model.body(n).id for n in FOOT_BODIES}
        self._base_friction = self.model.geom_friction[self._floor].copy()
        self._base_ipos = self.model.body_ipos[self._torso].copy()
        self.rng = np.random.default_rng(0)
        self.joint_offset = np.zeros(29)
        self._next_push = np.inf
        self.time = 0.0
        self._ref_cache: tuple[bytes, dict] | None = None
        self.last_fall_reason: str | None = None

    # -- state -----------------------------------------------------------------------------
    def dof_pos(self) -> np.ndarray:
        return self.data.qpos[JOINT_QPOS].copy()

    def dof_vel(self) -> np.ndarray:
        return self.data.qvel[JOINT_QVEL].copy()

    def root_pos(self) -> np.ndarray:
        return self.data.qpos[0:3].copy()

    def root_quat(self) -> np.ndarray:
        return self.data.qpos[3:7].copy()

    def ang_vel_b(self) -> np.ndarray:
        return self.data.qvel[3:6].copy()  # free-joint angular velocity is in the pelvis frame

    def lin_vel_b(self) -> np.ndarray:
        return quat_to_mat(self.root_quat()).T @ self.data.qvel[0:3]

    def torso_quat(self) -> np.ndarray:
        return self.data.xquat[self._torso].copy()

    # -- reset / step -----------------------------------------------------------------------
    def reset(self, dof_pos: np.ndarray | None = None, seed: int | None = None) -> None:
        """Stand the robot on the floor in ``dof_pos`` (default pose), pelvis upright, at rest."""
        self.rng = np.random.default_rng(seed)
        q = np.asarray(self.spec.default_pos if dof_pos is None else dof_pos, dtype=np.float64)
        q = self.spec.clip(q)
        root_pos, root_quat = self.kinematics.ground_root(q)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[0:3] = root_pos
        self.data.qpos[3:7] = root_quat
        self.data.qpos[JOINT_QPOS] = q
        self._randomize()
        mujoco.mj_forward(self.model, self.data)
        self.time = 0.0
        self.last_fall_reason = None

    def _randomize(self) -> None:
        r, rng = self.config.randomization, self.rng
        friction = self._base_friction.copy()
        if r.friction is not None:
            friction[0] = rng.uniform(*r.friction)
        self.model.geom_friction[self._floor] = friction
        self.joint_offset = rng.uniform(-r.joint_offset, r.joint_offset, 29) if r.joint_offset > 0 else np.zeros(29)
        ipos = self._base_ipos.copy()
        if r.com_offset > 0:
            ipos += rng.uniform(-r.com_offset, r.com_offset, 3)
        self.model.body_ipos[self._torso] = ipos
        self._next_push = rng.uniform(*r.push_interval_s) if r.push_interval_s else np.inf

    def push(self, velocity_xy: np.ndarray) -> None:
        """Add a pelvis velocity (world xy, m/s): a push."""
        self.data.qvel[0:2] += velocity_xy

    def step(self, target_dof_pos: np.ndarray) -> None:
        """One control step: ``decimation`` physics steps of PD towards ``target_dof_pos``."""
        target = np.asarray(target_dof_pos, dtype=np.float64) + self.joint_offset
        d, m = self.data, self.model
        for _ in range(self.config.decimation):
            tau = self.kp * (target - d.qpos[JOINT_QPOS]) - self.kd * d.qvel[JOINT_QVEL]
            d.ctrl[:] = np.clip(tau, -self.effort, self.effort)
            mujoco.mj_step(m, d)
        self.time += self.config.decimation * m.opt.timestep
        if self.time >= self._next_push:
            r = self.config.randomization
            self.push(self.rng.uniform(-r.push_velocity, r.push_velocity, 2))
            self._next_push = self.time + self.rng.uniform(*r.push_interval_s)

    # -- reference and fall rule ------------------------------------------------------------
    def reference_frame(self, ref_dof_pos: np.ndarray) -> dict:
        """FK of a reference frame on the floor (pelvis upright at the origin): torso
        orientation and body-origin heights. Cached for the last frame asked."""
        key = np.asarray(ref_dof_pos, dtype=np.float64).tobytes()
        if self._ref_cache is not None and self._ref_cache[0] == key:
            return self._ref_cache[1]
        pos, quat = self.kinematics.forward(np.frombuffer(key), on_floor=True)
        frame = {"torso_quat": quat[self._torso_k], "body_z": pos[:, 2]}
        self._ref_cache = (key, frame)
        return frame

    def fallen(self, ref_dof_pos: np.ndarray) -> bool:
        """The fall rule of the module docstring; sets :attr:`last_fall_reason`."""
        frame = self.reference_frame(ref_dof_pos)
        g_robot = gravity_in_frame(self.torso_quat())[2]
        g_ref = gravity_in_frame(frame["torso_quat"])[2]
        if abs(g_robot - g_ref) > self.config.gravity_z_threshold:
            self.last_fall_reason = f"torso tilt: gravity z {g_robot:+.2f} vs reference {g_ref:+.2f}"
            return True
        if self.config.check_contacts:
            d = self.data
            allowed = set(self._feet)
            allowed.update(self._body_of_k[frame["body_z"] < self.config.allowed_contact_height].tolist())
            geoms = d.contact.geom[: d.ncon]
            for g1_, g2_ in geoms:
                other = g2_ if g1_ == self._floor else g1_ if g2_ == self._floor else -1
                if other < 0:
                    continue
                body = int(self.model.geom_bodyid[other])
                if body not in allowed:
                    self.last_fall_reason = f"floor contact: {self.model.body(body).name}"
                    return True
        return False
