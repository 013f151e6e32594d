"""Walking data for the trajectory modality: a procedural G1 gait, expanded by motion matching.

The paper (supplement, "Trajectory expansion with motion-matching") expands 20 minutes of
captured walking into hours of walks along arbitrary paths. We have no capture, so:

1. :func:`generate_base_gait` synthesizes the "captured" walking in joint space: per step a
   stance foot that moves linearly under the hip, a swing foot on a Hermite curve whose end
   velocities make it still in the world at lift-off and touch-down, knee lift from the swing
   height, ankles that keep the soles flat, a hip-roll weight shift, arms swinging against the
   legs. Legs are solved by inverse kinematics on the robot's own kinematic table. **The root
   follows from the stance foot**: each frame the pelvis is placed so the stance foot stays
   where it touched down (turning is pelvis yaw about that foot), and at the height that keeps
   it on the floor. Speeds 0.3-1.0 m/s forward, back steps, side steps, turns, in-place turns.
2. :func:`motion_matching_expand` cuts the base gait into 2-4 s clips at heel strikes,
   describes every frame by a feature vector (root-relative feet, root and foot velocities,
   root trajectory +20/+40/+60 frames ahead in the current root frame, gait phase, stance
   foot) and walks a random target path: near the end of each clip it searches every clip's
   frames for the best transition (pose, velocity, trajectory-to-target, contact, and a
   penalty for recently used clips), picks among the 5 best, blends 10 frames (smoothstep on
   joints, root deltas and yaw), then re-derives the whole root from the stance foot and
   rejects clips that slide or jerk.
3. :func:`generate_trajectory_samples` returns 10-20 s :class:`Sample` clips (modality
   ``trajectory``) with ``root_pos``/``root_quat``; clips cut from one target path share a group.

All arrays are numpy and vectorized over frames; the forward kinematics here is a numpy
re-implementation of the leg chains of :func:`uniact_core.robot.g1` (checked against MuJoCo's
in ``tests/test_trajectory_walks.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from uniact_core.dataset.format import FPS, Sample
from uniact_core.motion import MotionClip
from uniact_core.odometry import lower_foot, root_from_stance, yaw_from_stance
from uniact_core.robot import g1
from uniact_core.rotations import quat_to_mat, rotate_xy, yaw_quat

FOOT_SITE = np.array([0.04, 0.0, -0.035])  # sole centre in the ankle-roll frame (the foot sites)
FUTURE = (20, 40, 60)
BLEND = 10
MAX_SLIDE = 0.01  # m per contact phase
MAX_ACCEL = 400.0  # rad/s^2, joint acceleration spike threshold
REJECTS: list = []  # quality figures of the clips the last generate call dropped (diagnostics)
CONTACT_HEIGHT = 0.01  # m: a foot this close to the floor is in contact
DOUBLE = 0.15  # fraction of a step at each end of the swing where the foot only lifts/lands
LEG = ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")


# -- kinematics ---------------------------------------------------------------------------------


def _axis_rot(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    c, s = np.cos(angle)[:, None, None], np.sin(angle)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


class LegKinematics:
    """Forward/inverse kinematics of the two leg chains, pelvis frame, vectorized over frames."""

    def __init__(self) -> None:
        spec = g1()
        self.spec = spec
        self.chains = []
        self.joints = []
        for side in ("left", "right"):
            links = []
            for name in LEG:
                body = spec.body(f"{side}_{name}_link")
                links.append((np.array(body.pos), quat_to_mat(body.quat), np.array(body.axis)))
            self.chains.append(links)
            self.joints.append(np.array([spec.index(f"{side}_{name}_joint") for name in LEG]))
        self.sole_geoms = [
            [(np.array(g.fromto).reshape(2, 3), g.radius) for g in spec.body(f"{side}_ankle_roll_link").geoms]
            for side in ("left", "right")
        ]
        default = spec.default_pos
        self.nominal = [self.chain(s, default[self.joints[s]][None], 5)[0][0] for s in (0, 1)]

    def chain(self, side: int, q: np.ndarray, upto: int = 6) -> tuple[np.ndarray, np.ndarray]:
        """Origin and orientation of link ``upto - 1`` (after its joint), pelvis frame."""
        n = q.shape[0]
        p = np.zeros((n, 3))
        r = np.broadcast_to(np.eye(3), (n, 3, 3))
        for k, (pos, r0, axis) in enumerate(self.chains[side][:upto]):
            p = p + r @ pos
            r = (r @ r0) @ _axis_rot(axis, q[:, k])
        return p, r

    def foot(self, side: int, q: np.ndarray) -> np.ndarray:
        p, r = self.chain(side, q, 6)
        return p + r @ FOOT_SITE

    def feet(self, dof: np.ndarray) -> np.ndarray:
        """Foot sites (sole centres) of both feet in the pelvis frame, ``[N, 2, 3]``."""
        return np.stack([self.foot(s, dof[:, self.joints[s]]) for s in (0, 1)], axis=1)

    def feet_yaw(self, dof: np.ndarray) -> np.ndarray:
        """Yaw of both feet in the pelvis frame, ``[N, 2]`` (rad). Hip pitch and roll tilt the hip-yaw
        axis, so this is not the hip-yaw angle: the pelvis yaw is derived from it (no foot twist)."""
        out = []
        for side in (0, 1):
            _, r = self.chain(side, dof[:, self.joints[side]], 6)
            out.append(np.arctan2(r[:, 1, 0], r[:, 0, 0]))
        return np.stack(out, axis=1)

    def ik_yaw(self, side: int, target: np.ndarray, foot_yaw: np.ndarray, rounds: int = 3,
               start: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
        """:meth:`ik` with the foot's yaw in the pelvis frame equal to ``foot_yaw``. Hip pitch and roll
        tilt the hip-yaw axis, so the hip-yaw angle alone left the planted foot twisting by ~2 degrees a
        step against the planned pelvis turn, which foot odometry then read as a different turn."""
        hip_yaw = np.array(foot_yaw, dtype=np.float64) if start is None else np.asarray(start, dtype=np.float64)[:, 2].copy()
        q = self.ik(side, target, hip_yaw, 8 if start is None else 3, start)
        for _ in range(rounds):
            _, r = self.chain(side, q, 6)
            hip_yaw = hip_yaw + _wrap(foot_yaw - np.arctan2(r[:, 1, 0], r[:, 0, 0]))
            q = self.ik(side, target, hip_yaw, 3, q)  # warm: the hip-yaw step is small
        return q

    def soles(self, dof: np.ndarray) -> np.ndarray:
        """Height of the lowest sole point of each foot in the (upright) pelvis frame, ``[N, 2]``."""
        out = []
        for side in (0, 1):
            p, r = self.chain(side, dof[:, self.joints[side]], 6)
            lows = [(p[:, None] + np.einsum("nij,kj->nki", r, ends))[..., 2].min(axis=1) - radius
                    for ends, radius in self.sole_geoms[side]]
            out.append(np.min(lows, axis=0))
        return np.stack(out, axis=1)

    def ik(self, side: int, target: np.ndarray, hip_yaw: np.ndarray, iters: int = 8,
           start: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
        """Leg angles ``[N, 6]`` putting the ankle at ``target`` (pelvis frame), sole level; Newton
        steps from ``start`` (leg angles near the answer: fewer ``iters`` do) or a bent knee."""
        n = len(target)
        x = np.tile([-0.312, 0.0, 0.669], (n, 1)) if start is None else np.asarray(start, dtype=np.float64)[:, [0, 1, 3]].copy()
        q = np.zeros((n, 6))
        q[:, 2] = hip_yaw
        cols = (0, 1, 3)

        def ankle(x_):
            q[:, cols] = x_
            return self.chain(side, q, 5)[0]

        for _ in range(iters):
            f = ankle(x) - target
            jac = np.empty((n, 3, 3))
            for j in range(3):
                dx = x.copy()
                dx[:, j] += 1e-6
                jac[:, :, j] = (ankle(dx) - target - f) / 1e-6
            step = np.linalg.solve(jac, -f[..., None])[..., 0]
            x = x + np.clip(step, -0.3, 0.3)
        self.residual = float(np.abs(ankle(x) - target).max())
        q[:, cols] = x
        _, r = self.chain(side, q, 4)  # after the knee; ankle-pitch frame has no fixed rotation
        u = r[:, 2, :]  # pelvis (= world) z in that frame
        q[:, 5] = -np.arcsin(np.clip(u[:, 1], -1, 1))
        q[:, 4] = np.arctan2(u[:, 0], u[:, 2])
        return q


def _smoothstep(s):
    return s * s * (3 - 2 * s)


# -- base gait ----------------------------------------------------------------------------------


@dataclass
class BaseSequence:
    dof: np.ndarray  # [N, 29]
    root_pos: np.ndarray  # [N, 3]
    yaw: np.ndarray  # [N]
    stance: np.ndarray  # [N] 0 left, 1 right
    feet_rel: np.ndarray  # [N, 2, 3] foot sites, pelvis frame
    kind: str = "walk"
    info: dict = field(default_factory=dict)


def _modes(rng: np.random.Generator, n_steps: int) -> list[tuple[int, float, float, float, str]]:
    """Per-step targets: (forward m/s, lateral m/s, turn rad/s, lift scale, name)."""
    plan = []
    while sum(m[0] for m in plan) < n_steps:
        r = rng.random()
        steps = int(rng.integers(6, 17))
        if r < 0.55:
            v = rng.uniform(0.3, 1.0)
            w = rng.uniform(-0.9, 0.9) if rng.random() < 0.6 else 0.0  # U-turns ask for up to 0.85 rad/s
            plan.append((steps, v, 0.0, w, "forward"))
        elif r < 0.68:
            plan.append((steps, -rng.uniform(0.2, 0.4), 0.0, rng.uniform(-0.3, 0.3), "back"))
        elif r < 0.8:
            plan.append((steps, 0.0, rng.choice([-1, 1]) * rng.uniform(0.12, 0.25), 0.0, "side"))
        elif r < 0.9:
            plan.append((steps, rng.uniform(0.0, 0.15), 0.0, rng.choice([-1, 1]) * rng.uniform(0.4, 0.8), "turn"))
        else:
            plan.append((int(rng.integers(3, 6)), 0.0, 0.0, 0.0, "stand"))
    return plan


def generate_base_gait(rng: np.random.Generator, seconds: float, legs: LegKinematics | None = None) -> BaseSequence:
    """One base walking sequence of about ``seconds`` at 30 fps (see the module docstring)."""
    legs = legs or LegKinematics()
    spec = g1()
    n_est = int(seconds * 2.4) + 8
    plan = _modes(rng, n_est)
    # per-step values, approached smoothly (40 % per step) from the previous step's values
    targets = []
    for steps, v, lat, w, name in plan:
        targets += [(v, lat, w, 0.0 if name == "stand" else 1.0, name)] * steps
    k_steps = len(targets)
    vel = np.zeros((k_steps, 2))
    turn = np.zeros(k_steps)
    lift_on = np.zeros(k_steps)
    cur = np.zeros(4)
    names = []
    for k, (v, lat, w, on, name) in enumerate(targets):
        cur = cur + 0.4 * (np.array([v, lat, w, on]) - cur) if k else np.array([0.0, 0.0, 0.0, 0.0])
        vel[k], turn[k], lift_on[k] = cur[:2], cur[2], cur[3]
        names.append(name)
    speed = np.hypot(vel[:, 0], vel[:, 1])
    freq = 1.8 + 0.6 * np.clip(speed, 0, 1.0)  # steps per second
    step_vec = vel / freq[:, None]  # pelvis displacement per step, pelvis frame
    delta = turn / freq  # pelvis yaw per step
    moves = np.hypot(*step_vec.T)
    need = 10 * (moves + np.roll(moves, 1) + np.roll(moves, -1)) + 5 * np.abs(delta)
    lift = np.clip(np.maximum(lift_on, need), 0, 1) * (0.05 + 0.04 * np.clip(speed, 0, 1))
    sway = lift_on * 0.012
    height = 0.03 + 0.07 * np.clip(speed, 0, 1)  # crouch below the default stance
    t_start = np.concatenate([[0.0], np.cumsum(1.0 / freq)])
    n = int(min(seconds, t_start[-2]) * FPS)
    t = np.arange(n) / FPS
    k = np.searchsorted(t_start, t, side="right") - 1
    s = (t - t_start[k]) * freq[k]
    stance = k % 2  # step 0: left foot stance
    kp, kn = np.maximum(k - 1, 0), np.minimum(k + 1, k_steps - 1)
    z_off = np.interp(t, t_start[:-1], height)

    nominal = [legs.nominal[0][:2], legs.nominal[1][:2]]
    z_nom = legs.nominal[0][2]
    perp = lambda r: np.stack([-r[..., 1], r[..., 0]], axis=-1)
    targets_xy = np.empty((n, 2, 2))
    yaw_leg = np.empty((n, 2))
    z = np.empty((n, 2))
    rows = np.arange(n)
    st_nom = np.where(stance[:, None] == 0, nominal[0], nominal[1])
    sw_nom = np.where(stance[:, None] == 0, nominal[1], nominal[0])
    p_st = st_nom + (0.5 - s)[:, None] * step_vec[k]
    p0 = sw_nom - 0.5 * step_vec[kp]
    p1 = sw_nom + 0.5 * step_vec[kn]
    m0 = -step_vec[k] + delta[k][:, None] * perp(st_nom + 0.5 * step_vec[k] - p0)
    m1 = -step_vec[k] + delta[k][:, None] * perp(st_nom - 0.5 * step_vec[k] - p1)
    # swing: world-still (moving with the stance foot) while it lifts and lands, a C2
    # transition between the lift-off line and the touch-down line in between
    s_ = s[:, None]
    g = np.clip((s_ - DOUBLE) / (1 - 2 * DOUBLE), 0.0, 1.0)
    g = g**3 * (10 - 15 * g + 6 * g * g)
    p_sw = (1 - g) * (p0 + m0 * s_) + g * (p1 + m1 * (s_ - 1))
    shift = np.where(stance == 0, -1.0, 1.0) * sway[k] * np.sin(math.pi * s)
    targets_xy[rows, stance] = p_st
    targets_xy[rows, 1 - stance] = p_sw
    targets_xy[:, :, 1] += shift[:, None]
    bump = 16 * s**2 * (1 - s) ** 2
    z[rows, stance] = z_nom + z_off
    z[rows, 1 - stance] = z_nom + z_off + lift[k] * bump
    yaw_leg[rows, stance] = delta[k] * (0.5 - s)
    # the swing foot's yaw, like its position, is world-still while it lifts and lands (the pelvis
    # turns by delta[k] over the step): a foot turning on the floor would be read as a turn by odometry
    g1d = g[:, 0]
    yaw_leg[rows, 1 - stance] = (1 - g1d) * (-0.5 * delta[kp] - delta[k] * s) + g1d * (0.5 * delta[kn] + delta[k] * (1 - s))

    dof = np.tile(spec.default_pos.astype(np.float64), (n, 1))
    for side in (0, 1):
        target = np.concatenate([targets_xy[:, side], z[:, side : side + 1]], axis=1)
        dof[:, legs.joints[side]] = legs.ik_yaw(side, target, yaw_leg[:, side])
    # arms against the legs, a little waist counter-rotation and forward lean
    swing_l = targets_xy[:, 0, 0] - nominal[0][0]
    swing_r = targets_xy[:, 1, 0] - nominal[1][0]
    dof[:, spec.index("left_shoulder_pitch_joint")] = 0.2 - 1.1 * swing_r
    dof[:, spec.index("right_shoulder_pitch_joint")] = 0.2 - 1.1 * swing_l
    dof[:, spec.index("left_elbow_joint")] = 0.6 - 0.4 * swing_r
    dof[:, spec.index("right_elbow_joint")] = 0.6 - 0.4 * swing_l
    dof[:, spec.index("waist_yaw_joint")] = 0.25 * (swing_l - swing_r)
    dof[:, spec.index("waist_pitch_joint")] = 0.06 * np.clip(np.interp(t, t_start[:-1], vel[:, 0]), 0, 1)
    dof = np.clip(dof, spec.lower, spec.upper)

    # The planned turn (delta per step about the stance foot) is what the legs were solved for; the
    # yaw itself is read back from the planted (lower) foot, so the root is the one foot odometry finds.
    feet_rel = legs.feet(dof)
    yaw = yaw_from_stance(legs.feet_yaw(dof), lower_foot(feet_rel), float(rng.uniform(-math.pi, math.pi)))
    root = root_from_stance(feet_rel, yaw, stance, soles=legs.soles(dof))
    kinds = sorted({names[i] for i in np.unique(k)})
    return BaseSequence(dof, root, yaw, stance, feet_rel, kind="walk" if kinds == ["forward"] else "mixed",
                        info={"modes": kinds})


def generate_base_set(rng: np.random.Generator, total_seconds: float, legs: LegKinematics | None = None) -> list[BaseSequence]:
    """``total_seconds`` of base gait as sequences of 20-60 s with varied speed, turn and step type."""
    legs = legs or LegKinematics()
    out, left = [], total_seconds
    while left > 5.0:
        seconds = min(left, float(rng.uniform(20.0, 60.0)))
        if left - seconds < 10.0:
            seconds = left
        out.append(generate_base_gait(rng, seconds, legs))
        left -= seconds
    return out


# -- motion matching ----------------------------------------------------------------------------


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def _phase(stance: np.ndarray) -> np.ndarray:
    """Gait phase in [0, 1): 0 at left touch-down, 0.5 at right touch-down, linear in between."""
    n = len(stance)
    strikes = np.flatnonzero(np.diff(stance)) + 1
    if len(strikes) < 2:
        return np.zeros(n)
    value = np.where(stance[strikes] == 0, 0.0, 0.5)
    idx = np.arange(n)
    j = np.clip(np.searchsorted(strikes, idx, side="right") - 1, 0, len(strikes) - 2)
    frac = np.clip((idx - strikes[j]) / (strikes[j + 1] - strikes[j]), 0, 1.5)
    return (value[j] + 0.5 * frac) % 1.0


def _features(seq: BaseSequence) -> dict[str, np.ndarray]:
    n = len(seq.yaw)
    idx = np.arange(n)
    yaw, root = seq.yaw, seq.root_pos
    feet_world = np.concatenate([rotate_xy(yaw[:, None], seq.feet_rel[..., :2]), seq.feet_rel[..., 2:]], axis=-1)
    feet_world = feet_world + root[:, None]
    root_vel = np.gradient(root, axis=0) * FPS
    yaw_rate = np.gradient(np.unwrap(yaw)) * FPS
    foot_vel = np.gradient(feet_world, axis=0) * FPS
    vel = np.concatenate(
        [rotate_xy(-yaw, root_vel[:, :2]), yaw_rate[:, None],
         rotate_xy(-yaw[:, None], foot_vel[..., :2]).reshape(n, 4), foot_vel[..., 2]], axis=1)
    fut = []
    for h in FUTURE:
        j = np.minimum(idx + h, n - 1)
        fut.append(rotate_xy(-yaw, root[j, :2] - root[:, :2]))
    dyaw = np.stack([_wrap(yaw[np.minimum(idx + h, n - 1)] - yaw) for h in FUTURE], axis=1)
    ph = _phase(seq.stance) * 2 * math.pi
    delta = np.zeros((n, 3))
    delta[1:, :2] = rotate_xy(-yaw[:-1], np.diff(root[:, :2], axis=0))
    delta[1:, 2] = _wrap(np.diff(yaw))
    return {
        "pose": seq.feet_rel.reshape(n, 6),
        "vel": vel,
        "traj": np.concatenate([np.concatenate(fut, axis=1), np.cos(dyaw), np.sin(dyaw)], axis=1),
        "phase": np.stack([np.cos(ph), np.sin(ph)], axis=1),
        "delta": delta,
    }


class MotionDatabase:
    """Base gait cut into 2-4 s clips at heel strikes, with per-frame matching features."""

    WEIGHTS: ClassVar[dict[str, float]] = {"pose": 1.0, "vel": 0.4, "traj": 1.5, "phase": 1.0}

    def __init__(self, sequences: list[BaseSequence], rng: np.random.Generator) -> None:
        feats = [_features(s) for s in sequences]
        cat = lambda key: np.concatenate([f[key] for f in feats])
        self.dof = np.concatenate([s.dof for s in sequences])
        self.stance = np.concatenate([s.stance for s in sequences])
        self.delta = cat("delta")
        raw = {key: cat(key) for key in self.WEIGHTS}
        self.scale = {key: np.sqrt(self.WEIGHTS[key] / raw[key].shape[1]) / (raw[key].std(axis=0) + 1e-3)
                      for key in self.WEIGHTS}
        self.table = np.concatenate([raw[key] * self.scale[key] for key in self.WEIGHTS], axis=1)
        widths = [raw[key].shape[1] for key in self.WEIGHTS]
        edges = np.concatenate([[0], np.cumsum(widths)])
        self.slices = {key: slice(edges[i], edges[i + 1]) for i, key in enumerate(self.WEIGHTS)}
        # segments: consecutive 60-120 frame clips starting and ending at heel strikes
        seg_start, seg_end, offset = [], [], 0
        for seq in sequences:
            n = len(seq.yaw)
            strikes = (np.flatnonzero(np.diff(seq.stance)) + 1).tolist()
            a_i = 0
            while a_i < len(strikes):
                a = strikes[a_i]
                want = int(rng.integers(60, 121))
                nxt = [j for j in range(a_i + 1, len(strikes)) if 60 <= strikes[j] - a <= 120 and strikes[j] + 60 < n]
                if not nxt:
                    break
                b_i = min(nxt, key=lambda j: abs(strikes[j] - a - want))
                seg_start.append(offset + a)
                seg_end.append(offset + strikes[b_i])
                a_i = b_i
            offset += n
        self.seg_start = np.array(seg_start)
        self.seg_end = np.array(seg_end)
        self.seg_of = np.full(len(self.dof), -1)
        cand = []
        for i, (a, b) in enumerate(zip(seg_start, seg_end)):
            self.seg_of[a:b] = i
            cand.append(np.arange(a, b - 30))
        self.candidates = np.concatenate(cand)
        self.cand_table = self.table[self.candidates]
        self.cand_seg = self.seg_of[self.candidates]
        self.cand_stance = self.stance[self.candidates]
        self.base_frames = len(self.dof)

    @property
    def num_segments(self) -> int:
        return len(self.seg_start)

    def search(self, query: int | None, desired: np.ndarray, recent: list[int], rng: np.random.Generator,
               top: int = 5) -> int:
        """Best transition target (a global frame index) for the frame ``query`` (``None``: start)."""
        tr = self.slices["traj"]
        d = self.cand_table[:, tr] - desired * self.scale["traj"]
        cost = (d * d).sum(axis=1)
        if query is not None:
            q = self.table[query]
            for key in ("pose", "vel", "phase"):
                sl = self.slices[key]
                e = self.cand_table[:, sl] - q[sl]
                cost = cost + (e * e).sum(axis=1)
            cost = cost + 2.0 * (self.cand_stance != self.stance[query])
        for age, seg in enumerate(reversed(recent)):
            cost = cost + (3.0 / (1 + 0.5 * age)) * (self.cand_seg == seg)
        best = np.argpartition(cost, top)[:top]
        return int(self.candidates[rng.choice(best)])


#: Manoeuvres a target path is made of, with their share: (seconds, forward m/s, turn rad/s) pieces.
MANOEUVRE_SHARES = {"straight": 0.12, "curve": 0.2, "u_turn": 0.13, "s_bend": 0.15, "stop": 0.1,
                    "speed_change": 0.12, "back": 0.08, "turn_in_place": 0.1}  # fmt: skip
#: Manoeuvres after which a clip's description mentions pausing and stepping back.
MIXED = ("stop", "back", "turn_in_place")


def _manoeuvre(rng: np.random.Generator, name: str) -> list[tuple[float, float, float]]:
    side = float(rng.choice([-1.0, 1.0]))
    if name == "curve":
        return [(rng.uniform(3.0, 6.0), rng.uniform(0.4, 0.9), side * rng.uniform(0.25, 0.7))]
    if name == "u_turn":  # half a circle of radius v / w (0.4-1 m): the time follows from the turn rate
        w = rng.uniform(0.6, 0.85)
        return [(math.pi / w, rng.uniform(0.3, 0.6), side * w)]
    if name == "s_bend":
        half, v, w = rng.uniform(1.5, 3.0), rng.uniform(0.4, 0.8), side * rng.uniform(0.4, 0.8)
        return [(half, v, w), (half, v, -w)]
    if name == "stop":
        return [(rng.uniform(1.2, 2.5), 0.0, 0.0)]
    if name == "speed_change":
        slow, fast = rng.uniform(0.3, 0.5), rng.uniform(0.8, 1.0)
        pair = [(rng.uniform(2.0, 4.0), slow, 0.0), (rng.uniform(2.0, 4.0), fast, 0.0)]
        return pair if rng.random() < 0.5 else pair[::-1]
    if name == "back":
        return [(rng.uniform(2.0, 4.0), -rng.uniform(0.2, 0.4), rng.uniform(-0.2, 0.2))]
    if name == "turn_in_place":
        return [(rng.uniform(2.0, 4.0), rng.uniform(0.0, 0.1), side * rng.uniform(0.5, 0.8))]
    return [(rng.uniform(2.0, 5.0), rng.uniform(0.3, 1.0), 0.0)]  # straight


def _target_path(rng: np.random.Generator, n: int) -> np.ndarray:
    """A random path of manoeuvres (:data:`MANOEUVRE_SHARES`): curves, U-turns, S-bends, stops,
    speed changes, back steps and turns in place, low-passed into commands a gait can follow.
    Returns ``[n, 3]``: x, y, heading."""
    names, shares = list(MANOEUVRE_SHARES), np.array(list(MANOEUVRE_SHARES.values()))
    v = np.empty(n)
    w = np.empty(n)
    i = 0
    while i < n:
        for seconds, speed, turn in _manoeuvre(rng, str(rng.choice(names, p=shares / shares.sum()))):
            length = max(1, round(seconds * FPS))
            v[i : i + length], w[i : i + length] = speed, turn
            i += length
    alpha = 1.0 / (0.4 * FPS)  # ~0.4 s to settle: a stop still comes to a stand
    for arr in (v, w):  # first-order low pass, closed form per segment is not worth it
        arr[:] = _lowpass(arr, alpha)
    heading = np.cumsum(w) / FPS
    pos = np.cumsum(v[:, None] * np.stack([np.cos(heading), np.sin(heading)], axis=1), axis=0) / FPS
    return np.concatenate([pos, heading[:, None]], axis=1)


def _windows(x: np.ndarray, width: int) -> np.ndarray:
    """Sums of ``x`` over every window of ``width`` samples (empty if shorter)."""
    c = np.concatenate([[0.0], np.cumsum(x)])
    return c[width:] - c[:-width] if len(x) >= width else np.zeros(0)


def path_manoeuvres(root_xy: np.ndarray, yaw: np.ndarray, fps: float = FPS) -> list[str]:
    """Which manoeuvres a root path ``[N, 2]`` with pelvis yaw ``[N]`` performs, read from the path
    itself, not from the commands it was made for:

    * ``curve``: 3 s turning at >= 0.2 rad/s on average while walking >= 0.3 m/s;
    * ``u_turn``: >= 150 degrees within 6 s while covering >= 1 m;
    * ``s_bend``: >= 25 degrees one way within 2 s, and >= 25 degrees the other way 2-6 s apart, walking;
    * ``stop``: a 1 s stand (< 0.08 m/s) in a clip that also walks (> 0.3 m/s);
    * ``speed_change``: 1 s mean speeds at least 0.5 m/s apart within 4 s, the slower one >= 0.25 m/s;
    * ``back``: 1 s walking backwards (>= 0.12 m/s against the pelvis heading);
    * ``turn_in_place``: >= 60 degrees within 3 s covering < 0.3 m.
    """
    xy = np.asarray(root_xy, dtype=np.float64)[:, :2]
    yaw = np.unwrap(np.asarray(yaw, dtype=np.float64))
    step, dyaw = np.diff(xy, axis=0), np.diff(yaw)
    forward = step[:, 0] * np.cos(yaw[:-1]) + step[:, 1] * np.sin(yaw[:-1])
    dist = np.linalg.norm(step, axis=1)
    sec = round(fps)
    found = []
    if np.any((np.abs(_windows(dyaw, 3 * sec)) >= 0.6) & (_windows(dist, 3 * sec) >= 0.9)):
        found.append("curve")
    if np.any((np.abs(_windows(dyaw, 6 * sec)) >= math.radians(150)) & (_windows(dist, 6 * sec) >= 1.0)):
        found.append("u_turn")
    lobe, walk2 = _windows(dyaw, 2 * sec), _windows(dist, 2 * sec)
    left = np.flatnonzero((lobe >= math.radians(25)) & (walk2 >= 0.5))
    right = np.flatnonzero((lobe <= -math.radians(25)) & (walk2 >= 0.5))
    if len(left) and len(right):
        gaps = np.abs(left[:, None] - right[None, :])
        if np.any((gaps >= 2 * sec) & (gaps <= 6 * sec)):
            found.append("s_bend")
    speed = _windows(dist, sec)  # metres in 1 s = mean speed over it
    if np.any(speed < 0.08) and np.any(speed > 0.3):
        found.append("stop")
    a, b = np.meshgrid(np.arange(len(speed)), np.arange(len(speed)), indexing="ij", sparse=True)
    if len(speed) and np.any((np.abs(a - b) <= 4 * sec) & (speed[a] - speed[b] >= 0.5) & (speed[b] >= 0.25)):
        found.append("speed_change")
    if np.any(_windows(forward, sec) <= -0.12):
        found.append("back")
    if np.any((np.abs(_windows(dyaw, 3 * sec)) >= math.radians(60)) & (_windows(dist, 3 * sec) < 0.3)):
        found.append("turn_in_place")
    return found


def _lowpass(x: np.ndarray, alpha: float) -> np.ndarray:
    from scipy.signal import lfilter

    return lfilter([alpha], [1, alpha - 1], x, zi=[x[0] * (1 - alpha)])[0]


def _desired(target: np.ndarray, t: int, pose: np.ndarray, pull: float = 0.3) -> np.ndarray:
    """Future trajectory features (+20/+40/+60) the target path asks of the current root pose."""
    now = target[t]
    pts, dy = [], []
    for h in FUTURE:
        fut = target[min(t + h, len(target) - 1)]
        own = rotate_xy(np.array(-now[2]), fut[:2] - now[:2])
        toward = rotate_xy(np.array(-pose[2]), fut[:2] - pose[:2])
        pts.append((1 - pull) * own + pull * toward)
        dy.append(_wrap((1 - pull) * _wrap(fut[2] - now[2]) + pull * _wrap(fut[2] - pose[2])))
    dy = np.array(dy)
    return np.concatenate([np.concatenate(pts), np.cos(dy), np.sin(dy)])


def _synthesize(db: MotionDatabase, target: np.ndarray, n: int, rng: np.random.Generator):
    """Follow ``target`` ([n + 60, 3] x, y, heading) for ``n`` frames: (dof, yaw, source segments)."""
    dof = np.empty((n + 200, 29))
    delta = np.empty((n + 200, 3))
    seg_used = np.empty(n + 200, dtype=np.int64)
    pose = np.zeros(3)
    g = db.search(None, _desired(target, 0, target[0]), [], rng)
    pose[:] = target[0]
    count = 0
    dof[0], delta[0], seg_used[0] = db.dof[g], 0.0, db.seg_of[g]
    count = 1
    recent = [int(db.seg_of[g])]

    def emit(rows_dof, rows_delta, seg):
        nonlocal count
        k = len(rows_dof)
        dof[count : count + k] = rows_dof
        delta[count : count + k] = rows_delta
        seg_used[count : count + k] = seg
        for d in rows_delta:  # online root pose from local deltas
            pose[:2] += rotate_xy(np.array(pose[2]), d[:2])
            pose[2] += d[2]
        count += k

    ramp = _smoothstep(np.arange(1, BLEND + 1) / (BLEND + 1))[:, None]
    while count < n:
        seg = int(db.seg_of[g])
        trans = int(db.seg_end[seg]) - BLEND - 1
        if trans > g:
            emit(db.dof[g + 1 : trans + 1], db.delta[g + 1 : trans + 1], seg)
            g = trans
        if count >= n:
            break
        c = db.search(g, _desired(target, min(count, len(target) - 1), pose), recent, rng)
        emit((1 - ramp) * db.dof[g + 1 : g + 1 + BLEND] + ramp * db.dof[c + 1 : c + 1 + BLEND],
             (1 - ramp) * db.delta[g + 1 : g + 1 + BLEND] + ramp * db.delta[c + 1 : c + 1 + BLEND],
             int(db.seg_of[c]))
        g = c + BLEND
        recent = (recent + [int(db.seg_of[c])])[-4:]
    yaw = target[0, 2] + np.cumsum(delta[:count, 2])
    return dof[:count], yaw, seg_used[:count]


def lock_contacts(dof: np.ndarray, root: np.ndarray, yaw: np.ndarray, stance: np.ndarray, legs: LegKinematics,
                  ramp: int = 6) -> np.ndarray:  # fmt: skip
    """Joints with every foot that touches the floor held where it is planted (leg IK).

    The root keeps the lower foot fixed; the other foot, while it lands or lifts off beside it,
    drifts by 1-5 cm after a blend or a sharp turn. Each contact phase is anchored where the foot
    is the stance foot (at its start if it never is); the correction eases out over ``ramp`` frames
    after lift-off and in before touch-down, while the foot is in the air, so no joint jumps."""
    dof = dof.copy()
    feet_rel = legs.feet(dof)
    world = rotate_xy(yaw[:, None], feet_rel[..., :2]) + root[:, None, :2]
    height = feet_rel[..., 2] + root[:, None, 2]
    n = len(dof)
    for side in (0, 1):
        contact = height[:, side] < CONTACT_HEIGHT
        edges = np.flatnonzero(np.diff(np.concatenate([[0], contact.astype(np.int8), [0]])))
        shift = np.zeros((n, 2))
        weight = np.zeros(n)
        for a, b in zip(edges[::2], edges[1::2]):
            planted = np.flatnonzero(stance[a:b] == side)
            anchor = world[a + (int(planted[0]) if len(planted) else 0), side]
            shift[a:b], weight[a:b] = anchor - world[a:b, side], 1.0
            for k in range(1, ramp + 1):
                w = 1.0 - k / (ramp + 1)
                for t, edge in ((b - 1 + k, b - 1), (a - k, a)):
                    if 0 <= t < n and not contact[t] and w > weight[t]:
                        shift[t], weight[t] = w * (anchor - world[edge, side]), w
        frames = np.flatnonzero(np.linalg.norm(shift, axis=1) > 1e-5)
        if not len(frames):
            continue
        q = dof[frames][:, legs.joints[side]]
        ankle, _ = legs.chain(side, q, 5)
        target = ankle + np.concatenate([rotate_xy(-yaw[frames, None], shift[frames, None])[:, 0], np.zeros((len(frames), 1))], axis=1)
        foot_yaw = legs.feet_yaw(dof[frames])[:, side]
        dof[np.ix_(frames, legs.joints[side])] = legs.ik_yaw(side, target, foot_yaw, rounds=1, start=q)
    return dof


def clip_quality(dof: np.ndarray, root: np.ndarray, yaw: np.ndarray, feet_rel: np.ndarray) -> dict[str, float]:
    """Foot slide per contact phase (max, m), lowest sole (m), peak joint acceleration (rad/s^2)."""
    world = np.concatenate([rotate_xy(yaw[:, None], feet_rel[..., :2]), feet_rel[..., 2:]], axis=-1) + root[:, None]
    slide = 0.0
    for side in (0, 1):
        contact = world[:, side, 2] < CONTACT_HEIGHT
        edges = np.flatnonzero(np.diff(np.concatenate([[0], contact.astype(np.int8), [0]])))
        for a, b in zip(edges[::2], edges[1::2]):
            xy = world[a:b, side, :2]
            slide = max(slide, float(np.linalg.norm(xy - xy[0], axis=1).max()))
    accel = np.abs(np.diff(dof, 2, axis=0)).max() * FPS * FPS if len(dof) > 2 else 0.0
    return {"slide": slide, "min_height": float(world[..., 2].min()), "accel": float(accel)}


def motion_matching_expand(db: MotionDatabase, rng: np.random.Generator, clip_seconds: list[float],
                           legs: LegKinematics, index: int = 0) -> list[Sample]:
    """Walk one random target path and cut it into clips of ``clip_seconds`` (one group)."""
    spec = g1()
    lengths = [round(s * FPS) for s in clip_seconds]
    n = sum(lengths)
    target = _target_path(rng, n + int(2 * FPS) + 60)
    dof, yaw, segs = _synthesize(db, target, n, rng)
    dof = np.clip(dof, spec.lower, spec.upper)
    feet_rel = legs.feet(dof)
    stance = lower_foot(feet_rel)
    # Blends mix poses whose feet point differently: the pelvis yaw is re-derived, like the root
    # position, so that the planted foot does not twist (and foot odometry reads the clip's own root).
    yaw = yaw_from_stance(legs.feet_yaw(dof), stance, float(yaw[0]))
    root = root_from_stance(feet_rel, yaw, stance, soles=legs.soles(dof))
    dof = np.clip(lock_contacts(dof, root, yaw, stance, legs), spec.lower, spec.upper)
    feet_rel = legs.feet(dof)
    group = f"trajectory-walk-{index:05d}"
    samples = []
    a = 0
    rejected = REJECTS
    for length in lengths:
        sl = slice(a, a + length)
        a += length
        r, y, d, f = root[sl].copy(), yaw[sl], dof[sl], feet_rel[sl]
        q = clip_quality(d, r, y, f)
        rejected.append(q)
        if q["slide"] > MAX_SLIDE or q["accel"] > MAX_ACCEL or q["min_height"] < -0.01:
            continue
        rejected.pop()
        r[:, :2] -= r[0, :2]
        speed = np.linalg.norm(np.diff(r[:, :2], axis=0), axis=1) * FPS
        rate = np.diff(np.unwrap(y)) * FPS
        manoeuvres = path_manoeuvres(r[:, :2], y)
        is_mixed = any(m in MIXED for m in manoeuvres)
        used = sorted({int(s) for s in segs[sl]})
        motion = MotionClip(d, FPS, root_pos=r, root_quat=yaw_quat(y), meta={"source": "motion-matching"})
        samples.append(Sample(
            modality="trajectory",
            group=group,
            motion=motion,
            texts=["walk along the path"] if not is_mixed else ["walk along the path, pausing and stepping back"],
            labels={
                "speed_mean": float(speed.mean()),
                "turn_rate_mean": float(rate.mean()),
                "turn_rate_abs_mean": float(np.abs(rate).mean()),
                "kind": "mixed" if is_mixed else "walk",
                "manoeuvres": manoeuvres,
                "segments": used,
                "foot_slide_max": q["slide"],
                "min_foot_height": q["min_height"],
                "joint_accel_max": q["accel"],
            },
        ))
    return samples


def generate_trajectory_samples(rng: np.random.Generator, total_seconds: float, base_seconds: float) -> list[Sample]:
    """``total_seconds`` of 10-20 s trajectory clips expanded from ``base_seconds`` of base gait.

    Deterministic given the state of ``rng``. Clips cut from one target path share a group.
    """
    REJECTS.clear()
    legs = LegKinematics()
    base = generate_base_set(rng, base_seconds, legs)
    db = MotionDatabase(base, rng)
    samples: list[Sample] = []
    total, index, tries = 0.0, 0, 0
    while total < total_seconds and tries < 1000:
        tries += 1
        count = int(rng.integers(1, 4))
        secs = [float(rng.uniform(10.0, 20.0)) for _ in range(count)]
        new = motion_matching_expand(db, rng, secs, legs, index)
        index += 1
        for s in new:
            s.labels["base_seconds"] = float(base_seconds)
            samples.append(s)
            total += s.motion.duration
            if total >= total_seconds:
                break
    return samples
