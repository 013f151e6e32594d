"""The G1 in MuJoCo for tracking: PD control at 200 Hz (the paper's; ``SimConfig.physics_hz``
sets another rate), a control step of ``decimation`` physics steps (50 Hz), domain randomization,
and the fall rule of :mod:`uniact_core.sim.fall`.

:class:`G1Sim` is the judge's robot; a tracker sees it only through :class:`RobotView`.
"""

from __future__ import annotations

import hashlib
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
from uniact_core.rotations import quat_mul, quat_to_mat, yaw_of, yaw_quat
from uniact_core.sim.fall import FallConfig, fall_reason

PHYSICS_HZ = 200.0  # the paper's rate; the model's timestep is 0.005 s
DECIMATION = 4  # physics steps per control step: 50 Hz
#: What a controller could change in MuJoCo to help itself: the state, applied forces, and the
#: physical parameters of the model. The judge fingerprints them after each of its own steps.
_STATE_FIELDS = ("qpos", "qvel", "act", "qacc_warmstart", "xfrc_applied", "qfrc_applied", "mocap_pos", "mocap_quat",
                 "eq_active", "time")  # fmt: skip
_MODEL_FIELDS = ("body_mass", "body_inertia", "body_ipos", "body_pos", "body_quat", "geom_friction", "geom_size",
                 "geom_pos", "geom_contype", "geom_conaffinity", "dof_damping", "dof_armature", "dof_frictionloss",
                 "jnt_range", "jnt_stiffness", "actuator_gear", "actuator_forcerange", "actuator_ctrlrange",
                 "eq_data", "opt.timestep", "opt.gravity", "opt.wind", "opt.density", "opt.viscosity",
                 "opt.disableflags")  # fmt: skip


@dataclass
class RandomizationConfig:
    """Domain randomization (all off by default). Ranges are uniform."""

    friction: tuple[float, float] | None = None  # floor friction, e.g. (0.5, 1.5)
    joint_offset: float = 0.0  # PD-target calibration offset per joint, U(-x, x) rad, e.g. 0.05
    com_offset: float = 0.0  # torso CoM shift per axis, U(-x, x) m, e.g. 0.02
    push_interval_s: tuple[float, float] | None = None  # e.g. (1.0, 3.0)
    push_velocity: float = 0.5  # added pelvis xy velocity, U(-x, x) m/s

    @classmethod
    def paper(cls) -> RandomizationConfig:
        """The paper's randomization (friction, joint offsets, CoM) plus BeyondMimic pushes."""
        return cls(friction=(0.5, 1.5), joint_offset=0.05, com_offset=0.02, push_interval_s=(1.0, 3.0))


@dataclass
class SimConfig:
    decimation: int = DECIMATION
    #: Physics rate (Hz). 200 is the paper's; 1000 halves a general tracker's joint error on walks
    #: (docs/TRACKERS.md). The judge sets ``decimation`` to ``physics_hz / control_hz``.
    physics_hz: float = PHYSICS_HZ
    randomization: RandomizationConfig = field(default_factory=RandomizationConfig)
    fall: FallConfig = field(default_factory=FallConfig)


class ReferenceFK:
    """FK of reference frames as the fall rule and trackers see them, cached for the last frame."""

    def __init__(self, kinematics: G1Kinematics | None = None) -> None:
        self.kinematics = kinematics or G1Kinematics(model=build_model(scene=False))
        self._torso_k = self.kinematics.index(TORSO_BODY)
        self._cache: tuple[bytes, dict] | None = None

    def frame(self, ref_dof_pos: np.ndarray, ref_root_quat: np.ndarray | None = None) -> dict:
        """FK of a reference frame on the floor (lowest sole at z = 0): torso orientation and
        body-origin heights. The pelvis is upright at the origin, or, when the reference has a
        root, oriented as the reference's root (a box lift pitches the pelvis ~40°: upright FK
        puts its torso and hands where they are not)."""
        q = np.asarray(ref_dof_pos, dtype=np.float64)
        rq = None if ref_root_quat is None else np.asarray(ref_root_quat, dtype=np.float64)
        key = q.tobytes() + (b"" if rq is None else rq.tobytes())
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        if rq is None:
            pos, quat = self.kinematics.forward(q, on_floor=True)
        else:
            pos, quat = self.kinematics.forward(q, np.zeros(3), rq)
            pos = pos.copy()
            pos[:, 2] -= self.kinematics.feet_heights(q, np.zeros(3), rq).min()
        frame = {"torso_quat": quat[self._torso_k], "body_z": pos[:, 2]}
        self._cache = (key, frame)
        return frame


class G1Sim:
    """One simulated G1 (UniAct joint order everywhere)."""

    def __init__(self, config: SimConfig | None = None) -> None:
        self.config = config or SimConfig()
        self.spec = g1()
        self.model = build_model(scene=True)
        self.model.opt.timestep = 1.0 / float(self.config.physics_hz)
        self.data = mujoco.MjData(self.model)
        if not np.array_equal(actuator_ids(self.model), np.arange(29)):
            raise ValueError("actuators are not in joint order")
        self.kp = np.asarray(self.spec.kp, dtype=np.float64)
        self.kd = np.asarray(self.spec.kd, dtype=np.float64)
        self.effort = np.asarray(self.spec.effort_limit, dtype=np.float64)
        self.kinematics = G1Kinematics(model=build_model(scene=False))
        self.reference_fk = ReferenceFK(self.kinematics)
        self._torso = self.model.body(TORSO_BODY).id
        self.floor = self.model.geom("floor").id
        # kinematics body list == model bodies without the world body
        names = self.kinematics.body_names
        self.body_of_k = np.array([self.model.body(n).id for n in names])
        self.feet = {self.model.body(n).id for n in FOOT_BODIES}
        self._base_friction = self.model.geom_friction[self.floor].copy()
        self._base_ipos = self.model.body_ipos[self._torso].copy()
        self.rng = np.random.default_rng(0)
        self.joint_offset = np.zeros(29)
        self._next_push = np.inf
        self.time = 0.0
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
    def set_gains(self, kp: np.ndarray | None = None, kd: np.ndarray | None = None) -> None:
        """PD gains ``[29]`` (UniAct order); ``None``: the G1's own."""
        self.kp = np.asarray(self.spec.kp if kp is None else kp, dtype=np.float64).reshape(29)
        self.kd = np.asarray(self.spec.kd if kd is None else kd, dtype=np.float64).reshape(29)

    def reset(self, dof_pos: np.ndarray | None = None, seed: int | None = None, root_quat: np.ndarray | None = None) -> None:
        """Stand the robot on the floor in ``dof_pos`` (default pose), at rest: pelvis upright, or,
        given the reference's ``root_quat``, tilted as the reference's pelvis (its heading removed)
        with the lowest sole on the floor. A reference pitched 36° at its first frame started
        upright stands on its toe edges and falls at once, whatever the controller."""
        self.rng = np.random.default_rng(seed)
        q = np.asarray(self.spec.default_pos if dof_pos is None else dof_pos, dtype=np.float64)
        q = self.spec.clip(q)
        if root_quat is None:
            root_pos, root_quat = self.kinematics.ground_root(q)
        else:
            root_quat = np.asarray(root_quat, dtype=np.float64)
            root_quat = quat_mul(yaw_quat(-yaw_of(root_quat)), root_quat / np.linalg.norm(root_quat))
            root_pos = np.array([0.0, 0.0, -float(self.kinematics.feet_heights(q, np.zeros(3), root_quat).min())])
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
        self.model.geom_friction[self.floor] = friction
        self.joint_offset = rng.uniform(-r.joint_offset, r.joint_offset, 29) if r.joint_offset > 0 else np.zeros(29)
        ipos = self._base_ipos.copy()
        if r.com_offset > 0:
            ipos += rng.uniform(-r.com_offset, r.com_offset, 3)
        self.model.body_ipos[self._torso] = ipos
        self._next_push = rng.uniform(*r.push_interval_s) if r.push_interval_s else np.inf

    def set_state(self, root_pos: np.ndarray, root_quat: np.ndarray, dof_pos: np.ndarray,
                  root_lin_vel: np.ndarray | None = None, root_ang_vel_b: np.ndarray | None = None,
                  dof_vel: np.ndarray | None = None) -> None:  # fmt: skip
        """Put the robot in a given state (after :meth:`reset`, which drew the randomization):
        training starts episodes on the reference's own pose and velocity (BeyondMimic), not
        standing still. Joints are clipped to their limits; the robot is lifted so that no sole
        is below the floor (a reference root a few mm low would start in penetration)."""
        q = self.spec.clip(np.asarray(dof_pos, dtype=np.float64))
        quat = np.asarray(root_quat, dtype=np.float64)
        quat = quat / np.linalg.norm(quat)
        pos = np.asarray(root_pos, dtype=np.float64).copy()
        lowest = float(self.kinematics.feet_heights(q, pos, quat).min())
        pos[2] += max(0.0, -lowest)
        d = self.data
        d.qpos[0:3], d.qpos[3:7], d.qpos[JOINT_QPOS] = pos, quat, q
        d.qvel[:] = 0.0
        if root_lin_vel is not None:
            d.qvel[0:3] = root_lin_vel
        if root_ang_vel_b is not None:
            d.qvel[3:6] = root_ang_vel_b
        if dof_vel is not None:
            d.qvel[JOINT_QVEL] = dof_vel
        mujoco.mj_forward(self.model, d)

    def fingerprint(self) -> dict[str, bytes]:
        """A digest of everything a controller could change to help itself — MuJoCo's state,
        applied forces, the model's physical parameters, and the judge's own PD gains, effort
        limits, calibration offsets and fall rule — by name, so a change says what changed."""
        out: dict[str, bytes] = {}
        for owner, names in ((self.data, _STATE_FIELDS), (self.model, _MODEL_FIELDS)):
            for name in names:
                value = owner
                for part in name.split("."):
                    value = getattr(value, part)
                out[name] = hashlib.blake2b(np.ascontiguousarray(value).tobytes(), digest_size=16).digest()
        for name in ("kp", "kd", "effort", "joint_offset"):
            out[name] = hashlib.blake2b(getattr(self, name).tobytes(), digest_size=16).digest()
        out["config"] = repr(self.config).encode()
        # a method replaced on the instance (``sim.fallen = lambda *a: False``) is a change too
        out["methods"] = repr(sorted(k for k, v in vars(self).items() if callable(v))).encode()
        return out

    def body_states(self, bodies: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """World position ``[B, 3]``, orientation ``[B, 4]``, linear and angular velocity ``[B, 3]``
        of model bodies ``bodies`` (at their frame origins)."""
        d, m = self.data, self.model
        vel = np.empty((len(bodies), 6))
        for k, b in enumerate(bodies):
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, int(b), vel[k], 0)
        return d.xpos[bodies].copy(), d.xquat[bodies].copy(), vel[:, 3:], vel[:, :3]

    def push(self, velocity_xy: np.ndarray) -> None:
        """Add a pelvis velocity (world xy, m/s): a push."""
        self.data.qvel[0:2] += velocity_xy

    def step(self, target_dof_pos: np.ndarray) -> None:
        """One control step: ``decimation`` physics steps of PD towards ``target_dof_pos``."""
        target = np.asarray(target_dof_pos, dtype=np.float64) + self.joint_offset
        d = self.data
        self._physics(lambda: self.kp * (target - d.qpos[JOINT_QPOS]) - self.kd * d.qvel[JOINT_QVEL])

    def step_torques(self, tau: np.ndarray) -> None:
        """One control step holding joint torques ``tau [29]`` (clipped to the effort limits)."""
        tau = np.asarray(tau, dtype=np.float64).reshape(29)
        self._physics(lambda: tau)

    def _physics(self, torque) -> None:
        d, m = self.data, self.model
        for _ in range(self.config.decimation):
            d.ctrl[:] = np.clip(torque(), -self.effort, self.effort)
            mujoco.mj_step(m, d)
        self.time += self.config.decimation * m.opt.timestep
        if self.time >= self._next_push:
            r = self.config.randomization
            self.push(self.rng.uniform(-r.push_velocity, r.push_velocity, 2))
            self._next_push = self.time + self.rng.uniform(*r.push_interval_s)

    # -- reference and fall rule ------------------------------------------------------------
    def reference_frame(self, ref_dof_pos: np.ndarray, ref_root_quat: np.ndarray | None = None) -> dict:
        """:meth:`ReferenceFK.frame` of a reference frame (cached for the last frame asked)."""
        return self.reference_fk.frame(ref_dof_pos, ref_root_quat)

    def floor_contacts(self) -> list[int]:
        """Bodies (model ids) touching the floor now."""
        d, bodies = self.data, []
        for g1_, g2_ in d.contact.geom[: d.ncon]:
            other = g2_ if g1_ == self.floor else g1_ if g2_ == self.floor else -1
            if other >= 0:
                bodies.append(int(self.model.geom_bodyid[other]))
        return bodies

    def fallen(self, ref_dof_pos: np.ndarray, ref_root_quat: np.ndarray | None = None) -> bool:
        """The fall rule (:mod:`uniact_core.sim.fall`) against ``ref_dof_pos`` (and the
        reference's root orientation when it has one); sets :attr:`last_fall_reason`."""
        self.last_fall_reason = fall_reason(self, ref_dof_pos, self.config.fall, ref_root_quat)
        return self.last_fall_reason is not None


class RobotView:
    """What a tracker may read of a :class:`G1Sim`: copies of its state and the FK of reference
    frames, never the MuJoCo model or data (the judge's)."""

    __slots__ = ("_sim",)

    def __init__(self, sim: G1Sim) -> None:
        self._sim = sim

    def dof_pos(self) -> np.ndarray:
        """Joint positions ``[29]`` (rad)."""
        return self._sim.dof_pos()

    def dof_vel(self) -> np.ndarray:
        """Joint velocities ``[29]`` (rad/s)."""
        return self._sim.dof_vel()

    def root_pos(self) -> np.ndarray:
        """Pelvis position ``[3]`` (world, m)."""
        return self._sim.root_pos()

    def root_quat(self) -> np.ndarray:
        """Pelvis orientation ``[4]`` (world, wxyz)."""
        return self._sim.root_quat()

    def ang_vel_b(self) -> np.ndarray:
        """Pelvis angular velocity ``[3]`` in the pelvis frame (an IMU's gyro)."""
        return self._sim.ang_vel_b()

    def lin_vel_b(self) -> np.ndarray:
        """Pelvis linear velocity ``[3]`` in the pelvis frame."""
        return self._sim.lin_vel_b()

    def torso_quat(self) -> np.ndarray:
        """``torso_link`` orientation ``[4]`` (world, wxyz): BeyondMimic's anchor body."""
        return self._sim.torso_quat()

    def reference_frame(self, ref_dof_pos: np.ndarray, ref_root_quat: np.ndarray | None = None) -> dict:
        """FK of a reference frame with an upright pelvis (or the given root orientation) and the
        lowest sole on the floor: ``{"torso_quat": [4], "body_z": [B]}`` (copies)."""
        frame = self._sim.reference_frame(ref_dof_pos, ref_root_quat)
        return {k: v.copy() for k, v in frame.items()}

    @property
    def time(self) -> float:
        """Simulated seconds since reset."""
        return self._sim.time
