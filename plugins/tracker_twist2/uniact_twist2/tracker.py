"""TWIST2's general G1 motion tracker as a controller for the core's judge.

The policy (``policy/twist2_1017_25k.onnx``, MIT, see ``policy/NOTICE.md``) was trained on GPU at
scale to follow any retargeted human motion. Its conventions, each checked against TWIST2's own
sim2sim controller (``deploy_real/server_low_level_g1_sim.py``) and motion server
(``deploy_real/server_motion_lib.py``):

* one 1432-D input: the current frame (127), the previous 10 frames oldest first (zeros at start,
  as TWIST2 deploys), then the reference block again as the "future" (35);
* a frame is the reference block (35) then proprioception (92);
* reference block: root velocity xy in the reference root's full frame, root height, root roll and
  pitch, yaw rate in the root frame, 29 joint positions; unscaled;
* proprioception: pelvis angular velocity × 0.25, pelvis roll and pitch, ``q − default``,
  ``q̇ × 0.05`` with the ankle joints zeroed, the previous raw action (unclipped);
* PD target ``default + 0.5 · clip(a, ±10)`` with TWIST2's sim gains.

The reference root comes from the clip when it has one (the real corpus, UA-Net-mini walks, the
odometry root ``uniact generate`` writes for walks). A clip without a root gets an idle root, as
TWIST2's deploy code sends when it has no motion (``DEFAULT_MIMIC_OBS``): upright, still, at the
height the clip's *first* frame puts the pelvis (FK, lower sole on the floor), so the policy follows
the joints alone. Following the height every frame implies is worse: on the 131.5 s holosoma
dance without its root the robot fell at 20–30 s that way, and at 86 s with the idle root.
"""

from __future__ import annotations

import hashlib
from collections import deque
from importlib import resources
from pathlib import Path

import numpy as np

from uniact_core.kinematics import G1Kinematics
from uniact_core.rotations import quat_conj, quat_mul, quat_rotvec, quat_to_mat
from uniact_core.tracker import Observation, Tracker

POLICY_FILE = "twist2_1017_25k.onnx"
REFERENCE_DIM = 35
PROPRIO_DIM = 92
FRAME_DIM = REFERENCE_DIM + PROPRIO_DIM
HISTORY = 10
INPUT_DIM = FRAME_DIM * (HISTORY + 1) + REFERENCE_DIM  # 1432

ACTION_SCALE = 0.5
ACTION_CLIP = 10.0
ANG_VEL_SCALE = 0.25
DOF_VEL_SCALE = 0.05
#: ankle pitch/roll of both legs: TWIST2 hides their velocities from the policy
ANKLES = (4, 5, 10, 11)


# G1 29-DoF order (legs, waist, arms), as TWIST2's deploy code writes them.
DEFAULT_POS = np.array(
    [-0.2, 0.0, 0.0, 0.4, -0.2, 0.0] * 2
    + [0.0, 0.0, 0.0]
    + [0.0, 0.4, 0.0, 1.2, 0.0, 0.0, 0.0]
    + [0.0, -0.4, 0.0, 1.2, 0.0, 0.0, 0.0]
)
# TWIST2's sim2sim gains (its training used 40/5 on the wrists; in simulation 4/0.2 stays up where
# 40/5 made a run fall).
KP = np.array([100, 100, 100, 150, 40, 40] * 2 + [150] * 3 + ([40] * 4 + [4.0] * 3) * 2, dtype=np.float64)
KD = np.array([2, 2, 2, 4, 2, 2] * 2 + [4] * 3 + ([5] * 4 + [0.2] * 3) * 2, dtype=np.float64)


def default_policy_path() -> Path:
    return Path(str(resources.files("uniact_twist2") / "policy" / POLICY_FILE))


def roll_pitch(quat: np.ndarray) -> np.ndarray:
    """Roll and pitch (rad) of a wxyz quaternion, ZYX Euler angles as TWIST2 computes them."""
    w, x, y, z = (float(v) for v in quat)
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    return np.array([roll, pitch])


class ReferenceRoot:
    """The reference root one control step at a time: the clip's own when it has one, else
    TWIST2's idle root. Velocities by backward differences at the control rate, as the judge gives
    joint velocities."""

    def __init__(self, control_hz: float) -> None:
        self.dt = 1.0 / control_hz
        self.kinematics = G1Kinematics()
        self._prev: tuple[np.ndarray, np.ndarray] | None = None
        self._idle: np.ndarray | None = None

    def reset(self) -> None:
        self._prev = None
        self._idle = None

    def block(self, obs: Observation) -> np.ndarray:
        """The 35-D reference block of ``obs``."""
        if obs.ref_root_pos is not None and obs.ref_root_quat is not None:
            pos = np.asarray(obs.ref_root_pos, dtype=np.float64)
            quat = np.asarray(obs.ref_root_quat, dtype=np.float64)
            quat = quat / np.linalg.norm(quat)
        else:
            if self._idle is None:
                self._idle = np.asarray(self.kinematics.ground_root(obs.ref_dof_pos)[0], dtype=np.float64)
            pos, quat = self._idle, np.array([1.0, 0.0, 0.0, 0.0])
        if self._prev is None:
            lin_w, ang_local = np.zeros(3), np.zeros(3)
        else:
            prev_pos, prev_quat = self._prev
            lin_w = (pos - prev_pos) / self.dt
            # rotation from the previous frame to this one, in the root's own frame
            ang_local = quat_rotvec(quat_mul(quat_conj(prev_quat), quat)) / self.dt
        self._prev = (pos, quat)
        lin_local = quat_to_mat(quat).T @ lin_w
        return np.concatenate([lin_local[:2], pos[2:3], roll_pitch(quat), ang_local[2:3], obs.ref_dof_pos])


class Twist2Tracker(Tracker):
    """TWIST2's pretrained general tracker (``twist2_1017_25k.onnx``) on any G1 reference."""

    name = "twist2"
    control_hz = 50.0

    def __init__(self, policy: str | None = None, threads: int = 1) -> None:
        import onnxruntime as ort

        path = Path(policy) if policy is not None else default_policy_path()
        if not path.is_file():
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"no TWIST2 policy at {path}")
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        self._session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
        inputs = self._session.get_inputs()
        if len(inputs) != 1 or inputs[0].shape[-1] != INPUT_DIM:
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"{path}: not a TWIST2 policy (needs one input of width {INPUT_DIM})")
        self._input = inputs[0].name
        self._sha256 = hashlib.sha256(path.read_bytes()).hexdigest()
        self.root = ReferenceRoot(self.control_hz)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self.last_action = np.zeros(29)
        self.history: deque[np.ndarray] = deque([np.zeros(FRAME_DIM)] * HISTORY, maxlen=HISTORY)
        self.root.reset()

    def gains(self) -> tuple[np.ndarray, np.ndarray]:
        return KP, KD

    def weights(self) -> dict[str, str]:
        return {"sha256": self._sha256}

    def proprioception(self, obs: Observation) -> np.ndarray:
        robot = obs.robot
        dof_vel = robot.dof_vel() * DOF_VEL_SCALE
        dof_vel[list(ANKLES)] = 0.0
        return np.concatenate([
            robot.ang_vel_b() * ANG_VEL_SCALE,
            roll_pitch(robot.root_quat()),
            robot.dof_pos() - DEFAULT_POS,
            dof_vel,
            self.last_action,
        ])

    def observation(self, obs: Observation) -> np.ndarray:
        reference = self.root.block(obs)
        frame = np.concatenate([reference, self.proprioception(obs)])
        full = np.concatenate([frame, *self.history, reference])
        self.history.append(frame)
        return full

    def act(self, obs: Observation) -> np.ndarray:
        x = self.observation(obs).astype(np.float32)[None]
        action = self._session.run(None, {self._input: x})[0][0].astype(np.float64)
        self.last_action = action
        return DEFAULT_POS + ACTION_SCALE * np.clip(action, -ACTION_CLIP, ACTION_CLIP)
