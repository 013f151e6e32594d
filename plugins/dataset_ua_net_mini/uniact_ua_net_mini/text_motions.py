"""Procedural text→motion clips for UA-Net-mini (a stand-in for the paper's UA-Net).

Every action verb is a parametric motion primitive in joint space, written with joint *names*
(never indices). A primitive is a base pose plus either keyframes (cosine-interpolated) or
oscillations, parameterised by side (left/right/both), speed (slow/normal/fast), repetitions
and amplitude (slightly/normal/big). The legs are not animated joint by joint: a primitive
moves the *feet* (ankle position relative to the hip, foot pitch, tip-toe angle) and a planar
two-link inverse kinematics turns that into hip pitch, knee and ankle pitch (hip roll and ankle
roll for sideways foot placement). A foot whose target does not move therefore stays exactly
where it is relative to the (upright, grounded) pelvis and stays flat: squats and lunges do not
slide. (For thigh = shin this IK reduces to the classic hip = -a, knee = 2a, ankle = -a rule; the
G1's thigh is 3.7 cm longer than its shin, so the rule alone would slide the foot.)

Each clip starts and ends exactly in :func:`uniact_core.robot.g1` ``default_pos`` (ease in and
out), stays inside the joint limits and under 10 rad/s joint speed, and gets ≥ 3 paraphrases
whose side / count / speed words match the generated parameters. About 15 % of the clips are
sequential composites ("wave, then bow") joined through the neutral stance.

Public API: :func:`generate_text_samples`, :data:`VERBS`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np

from uniact_core.dataset.format import FPS, Sample
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_ua_net_mini.plausibility import LIMIT_MARGIN, MAX_JOINT_SPEED

MIN_DURATION = 3.0
MAX_DURATION = 10.0
COMPOSITE_FRACTION = 0.15

SPEEDS = {"slow": 0.65, "normal": 1.0, "fast": 1.45}
AMPS = {"slightly": 0.6, "normal": 1.0, "big": 1.25}

_ARM = {"sp": "shoulder_pitch", "sr": "shoulder_roll", "sy": "shoulder_yaw", "el": "elbow",
        "wr": "wrist_roll", "wp": "wrist_pitch", "wy": "wrist_yaw"}
_ARM_FLIP = {"sr", "sy", "wr", "wy"}  # roll/yaw joints mirror with a sign change
_FOOT = ("fx", "fy", "fz", "fp", "toe")  # forward, outward, up (m); foot pitch, tip-toe (rad)
_NJ = 29
_NC = _NJ + 2 * len(_FOOT)  # control vector: 29 joints, then left foot, right foot


# --------------------------------------------------------------------------------------------
# control vector and poses


def _foot_slot(side: str, key: str) -> int:
    return _NJ + (0 if side == "left" else len(_FOOT)) + _FOOT.index(key)


@cache
def _resolve(pose_items: tuple, side: str | None) -> tuple[np.ndarray, np.ndarray]:
    """Pose keys → (control slots, values). ``S.`` = the chosen side, ``O.`` = the other side;
    with ``side == "both"`` the ``S.`` keys go to both sides (mirrored) and ``O.`` keys are
    dropped. ``W.yaw``/``W.roll`` flip sign for the right side."""
    spec = g1()
    slots: list[int] = []
    values: list[float] = []
    for key, value in pose_items:
        if key.startswith("W."):
            sign = -1.0 if (side == "right" and key != "W.pitch") else 1.0
            slots.append(spec.index(f"waist_{key[2:]}_joint"))
            values.append(sign * value)
            continue
        who, short = key.split(".")
        if side in (None, "both"):
            if who == "O" and side == "both":
                continue
            sides = ["left", "right"] if (side == "both" or who == "B") else (["left"] if who == "S" else ["right"])
        else:
            other = "right" if side == "left" else "left"
            sides = [side] if who == "S" else [other] if who == "O" else ["left", "right"]
        for s in sides:
            if short in _FOOT:
                slots.append(_foot_slot(s, short))
                values.append(value)
            else:
                sign = -1.0 if (s == "right" and short in _ARM_FLIP) else 1.0
                slots.append(spec.index(f"{s}_{_ARM[short]}_joint"))
                values.append(sign * value)
    return np.array(slots, dtype=np.int64), np.array(values, dtype=np.float64)


def _base_control() -> np.ndarray:
    c = np.zeros(_NC)
    c[:_NJ] = g1().default_pos
    return c


def _apply(c: np.ndarray, pose: dict, side: str | None, additive: bool = False, scale: float = 1.0) -> np.ndarray:
    slots, values = _resolve(tuple(sorted(pose.items())), side)
    out = c.copy()
    if additive:
        np.add.at(out, slots, scale * values)
    else:
        # absolute targets, amplitude-scaled as a move away from the default stance
        out[slots] = _base_control()[slots] + scale * (values - _base_control()[slots])
    return out


# --------------------------------------------------------------------------------------------
# leg inverse kinematics (sagittal plane of each leg, pelvis upright)


@cache
def _leg_geometry() -> dict[str, Any]:
    from uniact_core.kinematics import G1Kinematics

    names = ["left_hip_pitch_link", "left_knee_link", "left_ankle_pitch_link"]
    kin = G1Kinematics(names)
    p0, _ = kin.forward(np.zeros(_NJ))
    pd, _ = kin.forward(g1().default_pos)
    xz = [0, 2]
    t0 = (p0[1] - p0[0])[xz]
    s0 = (p0[2] - p0[1])[xz]
    a0 = (pd[2] - pd[0])[xz]
    spec = g1()
    d = spec.default_pos
    phi0 = d[spec.index("left_hip_pitch_joint")] + d[spec.index("left_knee_joint")] + d[spec.index("left_ankle_pitch_joint")]
    # toe pivot: front end of the sole strips, in the ankle-pitch frame (foot flat)
    toe = np.array([0.122, -0.0176 - 0.035])
    return {"t0": t0, "s0": s0, "a0": a0, "phi0": phi0, "toe": toe}


def _rot(theta: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotation about +y in the x-z plane (MuJoCo hinge convention), vectorised."""
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], axis=-1)


def _ang(v: np.ndarray) -> np.ndarray:
    return np.arctan2(v[..., 1], v[..., 0])


def _leg_ik(foot: np.ndarray) -> tuple[np.ndarray, ...]:
    """Foot controls ``[T, 5]`` → hip pitch, hip roll, knee, ankle pitch, ankle roll (left-leg signs)."""
    g = _leg_geometry()
    t0, s0 = g["t0"], g["s0"]
    fx, fy, fz, fp, toe = (foot[:, i] for i in range(5))
    tip = toe
    # ankle position that keeps the toe point fixed when the foot pitches by `tip`
    c = np.broadcast_to(g["toe"], (len(foot), 2))
    target = g["a0"] + np.stack([fx, fz], axis=-1) + c - _rot(tip, c)
    # sideways placement: the leg plane rolls about the hip
    height = -target[:, 1]
    roll = np.clip(np.arctan2(fy, np.maximum(height, 1e-3)), -0.25, 0.25)
    target = np.stack([target[:, 0], -np.sqrt(height**2 + fy**2)], axis=-1)
    n_t, n_s = np.linalg.norm(t0), np.linalg.norm(s0)
    dist = np.linalg.norm(target, axis=-1)
    dist = np.clip(dist, abs(n_t - n_s) + 1e-3, (n_t + n_s) * 0.995)
    target = target * (dist / np.maximum(np.linalg.norm(target, axis=-1), 1e-9))[:, None]
    kappa = np.clip((dist**2 - n_t**2 - n_s**2) / (2 * n_t * n_s), -1.0, 1.0)
    psi0 = _ang(t0) - _ang(s0)
    knee = np.arccos(kappa) - psi0
    hip = _ang(t0 + _rot(knee, np.broadcast_to(s0, (len(foot), 2)))) - _ang(target)
    ankle = g["phi0"] + tip + fp - hip - knee
    return hip, roll, knee, ankle, -roll


def _controls_to_dof(ctrl: np.ndarray) -> np.ndarray:
    spec = g1()
    q = ctrl[:, :_NJ].copy()
    for side, sign in (("left", 1.0), ("right", -1.0)):
        k = _NJ + (0 if side == "left" else len(_FOOT))
        hip, roll, knee, ankle, aroll = _leg_ik(ctrl[:, k : k + len(_FOOT)])
        q[:, spec.index(f"{side}_hip_pitch_joint")] = hip
        q[:, spec.index(f"{side}_hip_roll_joint")] = sign * roll
        q[:, spec.index(f"{side}_knee_joint")] = knee
        q[:, spec.index(f"{side}_ankle_pitch_joint")] = ankle
        q[:, spec.index(f"{side}_ankle_roll_joint")] = sign * aroll
    return q


@cache
def _limits() -> tuple[np.ndarray, np.ndarray]:
    spec = g1()
    margin = np.minimum(LIMIT_MARGIN, np.minimum(spec.default_pos - spec.lower, spec.upper - spec.default_pos))
    return spec.lower + margin, spec.upper - margin


# --------------------------------------------------------------------------------------------
# timelines


class _Timeline:
    def __init__(self, time_scale: float) -> None:
        self.ts = time_scale
        self.cur = _base_control()
        self.chunks: list[np.ndarray] = [self.cur[None]]

    def _n(self, seconds: float) -> int:
        return max(2, round(seconds * self.ts * FPS))

    def move(self, target: np.ndarray, seconds: float) -> None:
        n = self._n(seconds)
        w = (1.0 - np.cos(np.pi * np.arange(1, n + 1) / n)) / 2.0
        self.chunks.append(self.cur + w[:, None] * (target - self.cur))
        self.cur = target.copy()

    def hold(self, seconds: float) -> None:
        self.chunks.append(np.repeat(self.cur[None], self._n(seconds), axis=0))

    def osc(self, amp: np.ndarray, cycles: float, freq: float, shape: str) -> None:
        n = self._n(cycles / freq)
        phase = np.arange(1, n + 1) / n * cycles
        if shape == "bump":
            w = (1.0 - np.cos(2 * np.pi * phase)) / 2.0
        else:  # "sine", with a one-cycle amplitude envelope at each end
            env = np.clip(np.minimum(phase, cycles - phase) / min(0.5, cycles / 2), 0, 1)
            w = np.sin(2 * np.pi * phase) * (np.sin(np.pi / 2 * env) ** 2)
        self.chunks.append(self.cur + w[:, None] * amp)

    def frames(self) -> np.ndarray:
        return np.concatenate(self.chunks, axis=0)

    def seconds(self) -> float:
        return sum(len(c) for c in self.chunks) / FPS


# --------------------------------------------------------------------------------------------
# verbs


@dataclass(frozen=True)
class Verb:
    name: str
    category: str
    phrases: tuple[str, ...]  # imperative, with {hand} {arm} {leg} {foot} {dir} {side} slots
    base: dict = field(default_factory=dict)  # absolute pose held during the action
    keys: tuple = ()  # ((pose, seconds), ...): one repetition, from base through the keys to base
    osc: dict = field(default_factory=dict)  # additive amplitudes
    shape: str = "bump"
    freq: float = 1.0  # cycles per second at normal speed
    sides: str | None = None  # None | "lr" | "lrb"
    alt: bool = False  # alternate chosen side / other side every repetition
    reps: tuple[int, int] = (1, 3)
    counted: bool = True  # repetitions are mentioned in the text
    hold: float = 0.0  # seconds held in the base pose before and after
    static: bool = False  # a held pose (used by the balance tests)
    speed: bool = True
    amp: bool = True


def _v(name, category, phrases, **kw) -> Verb:
    if isinstance(phrases, str):
        phrases = (phrases,)
    return Verb(name, category, tuple(phrases), **kw)


ARMS_UP = {"B.sp": -2.8, "B.sr": 0.3, "B.el": 1.4}
GUARD = {"B.sp": -0.5, "B.sr": 0.25, "B.el": -0.6}
HANDS_FRONT = {"B.sp": -1.0, "B.sr": 0.15, "B.el": 0.4}
# both feet up relative to the pelvis = squat down. The feet keep their place under the hips (a
# foot moving relative to the pelvis while planted would slide), so the depth is bounded by the
# ankle dorsiflexion limit (-0.87 rad): about 0.15 m with the big amplitude (x1.25).
SQ = lambda h: {"B.fz": h}


_VERB_LIST: list[Verb] = [
    # ---- locomotion in place / legs
    _v("march", "locomotion", ("march in place", "march on the spot"), osc={"S.fz": 0.14, "S.fx": 0.04},
       alt=True, freq=0.9, reps=(2, 5), counted=False, amp=True),
    _v("jog in place", "locomotion", ("jog in place", "run on the spot"), osc={"S.fz": 0.09, "S.fx": -0.03},
       alt=True, freq=1.4, reps=(3, 7), counted=False),
    _v("high knees", "locomotion", ("do high knees", "lift your knees high in place"),
       osc={"S.fz": 0.24, "S.fx": 0.12}, alt=True, freq=0.8, reps=(2, 4), counted=False),
    _v("step side to side", "locomotion", ("step side to side", "tap your feet out to the sides"),
       keys=(({"S.fz": 0.06}, 0.3), ({"S.fz": 0.06, "S.fy": 0.12}, 0.3), ({"S.fy": 0.12, "S.fz": 0.0}, 0.3),
             ({"S.fz": 0.06, "S.fy": 0.12}, 0.3), ({"S.fz": 0.05}, 0.3)), alt=True, reps=(1, 3), counted=False),
    _v("kick", "locomotion", ("kick with your {leg}", "do a kick with your {leg}", "kick forward with your {leg}"),
       keys=(({"S.fz": 0.22, "S.fx": 0.12}, 0.45), ({"S.fz": 0.26, "S.fx": 0.38, "S.fp": 0.2}, 0.35),
             ({"S.fz": 0.22, "S.fx": 0.12}, 0.35)), sides="lr", reps=(1, 3)),
    _v("knee raise", "locomotion", ("raise your {side} knee", "lift your {side} knee up"),
       keys=(({"S.fz": 0.25, "S.fx": 0.1}, 0.6), ({"S.fz": 0.25, "S.fx": 0.1}, 0.5)), sides="lr", reps=(1, 3)),
    _v("stand on one leg", "pose", ("stand on one leg", "balance on your {leg}"),
       keys=(({"O.fz": 0.15, "O.fx": -0.05}, 0.8), ({"O.fz": 0.15, "O.fx": -0.05}, 1.6)), sides="lr",
       reps=(1, 1), counted=False),
    _v("tap foot", "locomotion", ("tap your {foot}", "tap your {foot} on the floor"),
       keys=(({"S.fz": 0.0, "S.toe": 0.0, "S.fp": -0.35}, 0.35),), shape="bump", sides="lr", reps=(2, 5), hold=0.3),
    _v("stomp", "locomotion", ("stomp your {foot}", "stamp your {foot}"),
       keys=(({"S.fz": 0.12}, 0.45), ({"S.fz": 0.0}, 0.25)), sides="lr", reps=(1, 4)),
    _v("heel raise", "pose", ("do calf raises", "rise onto your toes and back down"),
       keys=(({"B.toe": 0.35}, 0.8), ({"B.toe": 0.35}, 0.4)), reps=(1, 4)),
    _v("tip toe", "pose", ("stand on tiptoe", "rise up on your tiptoes", "stand on your toes"),
       keys=(({"B.toe": 0.4}, 1.0), ({"B.toe": 0.4}, 1.5)), reps=(1, 1),
       counted=False),  # balance on the toes needs the CoM over them: not in the static (flat-foot) set
    _v("leg swing", "locomotion", ("swing your {leg} back and forth", "swing your {leg}"),
       base={"S.fz": 0.06}, osc={"S.fx": 0.18, "S.fz": 0.04}, shape="sine", sides="lr", freq=0.8, reps=(2, 4)),
    _v("side leg raise", "locomotion", ("raise your {leg} out to the side", "lift your {leg} sideways"),
       keys=(({"S.fz": 0.08}, 0.4), ({"S.fz": 0.1, "S.fy": 0.16}, 0.6), ({"S.fz": 0.08}, 0.5)), sides="lr", reps=(1, 3)),
    # ---- arm gestures
    _v("wave", "arm", ("wave your {hand}", "wave with your {hand}", "wave hello with your {hand}"),
       base={"S.sp": -1.5, "S.sr": 0.35, "S.el": 0.05}, osc={"S.sy": 0.5}, shape="sine", sides="lrb",
       freq=1.2, reps=(1, 4)),
    _v("wave goodbye", "arm", ("wave goodbye with your {hand}", "say goodbye by waving your {hand}"),
       base={"S.sp": -2.2, "S.sr": 0.4, "S.el": 0.6}, osc={"S.sr": 0.35}, shape="sine", sides="lr", freq=1.0, reps=(2, 4)),
    _v("clap", "arm", ("clap your hands", "clap", "give a round of applause"),
       base={"B.sp": -1.0, "B.sr": 0.5, "B.el": 0.9}, osc={"B.sr": -0.42}, shape="bump", freq=1.6, reps=(1, 6)),
    _v("clap overhead", "arm", ("clap your hands above your head", "clap overhead"),
       base={"B.sp": -2.7, "B.sr": 0.45, "B.el": 1.2}, osc={"B.sr": -0.35}, shape="bump", freq=1.3, reps=(1, 5)),
    _v("point", "arm", ("point forward with your {hand}", "point ahead using your {arm}", "point with your {hand}"),
       keys=(({"S.sp": -1.45, "S.sr": 0.1, "S.el": 1.45}, 0.7), ({"S.sp": -1.45, "S.sr": 0.1, "S.el": 1.45}, 1.0)),
       sides="lr", reps=(1, 3)),
    _v("point up", "arm", ("point up at the sky with your {hand}", "point upward with your {hand}"),
       keys=(({"S.sp": -2.8, "S.sr": 0.15, "S.el": 1.4}, 0.8), ({"S.sp": -2.8, "S.sr": 0.15, "S.el": 1.4}, 0.8)),
       sides="lr", reps=(1, 3)),
    _v("point sideways", "arm", ("point to the side with your {hand}", "point {dir}"),
       keys=(({"S.sr": 1.45, "S.el": 1.45}, 0.7), ({"S.sr": 1.45, "S.el": 1.45}, 0.9)), sides="lr", reps=(1, 3)),
    _v("salute", "arm", ("salute", "give a salute with your {hand}", "do a military salute"),
       keys=(({"S.sp": -1.3, "S.sr": 0.9, "S.el": -0.9, "S.sy": 0.3}, 0.7), ({"S.sp": -1.3, "S.sr": 0.9, "S.el": -0.9, "S.sy": 0.3}, 1.0)),
       sides="lr", reps=(1, 2)),
    _v("raise arms", "arm", ("raise your {arm}", "lift your {arm} up", "put your {arm} up"),
       keys=((ARMS_UP, 0.9), (ARMS_UP, 0.8)), sides="lrb", reps=(1, 3)),
    _v("raise hand", "arm", ("raise your {hand}", "put your {hand} up like asking a question"),
       keys=(({"S.sp": -2.6, "S.sr": 0.3, "S.el": 0.6}, 0.7), ({"S.sp": -2.6, "S.sr": 0.3, "S.el": 0.6}, 1.0)),
       sides="lr", reps=(1, 3)),
    _v("stretch arms", "arm", ("stretch your {arm} out to the sides", "spread your {arm} wide", "stretch out your {arm}"),
       keys=(({"S.sr": 1.5, "S.el": 1.5}, 0.9), ({"S.sr": 1.5, "S.el": 1.5}, 1.0)), sides="lrb", reps=(1, 2)),
    _v("stretch up", "arm", ("stretch your arms up high", "reach up toward the ceiling"),
       keys=(({"B.sp": -2.9, "B.sr": 0.2, "B.el": 1.5, "B.toe": 0.2}, 1.2),
             ({"B.sp": -2.9, "B.sr": 0.2, "B.el": 1.5, "B.toe": 0.2}, 1.0)), reps=(1, 2)),
    _v("flap arms", "arm", ("flap your arms like a bird", "flap your arms", "flap like wings"),
       base={"B.sr": 1.0, "B.el": 1.4}, osc={"B.sr": 0.45}, shape="sine", freq=1.2, reps=(2, 6)),
    _v("punch", "arm", ("punch forward with your {hand}", "throw a punch with your {hand}", "punch with your {arm}"),
       base=GUARD, keys=(({"S.sp": -1.5, "S.sr": 0.1, "S.el": 1.4, "W.yaw": -0.25}, 0.3),), sides="lr", reps=(1, 4)),
    _v("uppercut", "arm", ("throw an uppercut with your {hand}", "do an uppercut with your {arm}"),
       base=GUARD, keys=(({"S.sp": -1.9, "S.el": -0.3, "W.yaw": -0.2, "B.fz": 0.04}, 0.35),), sides="lr", reps=(1, 3)),
    _v("arm circles", "arm", ("make circles with your {arm}", "do arm circles with your {arm}", "rotate your {arm} in circles"),
       base={"S.sr": 1.4, "S.el": 1.45}, osc={"S.sp": 0.4, "S.sy": 0.3}, shape="sine", sides="lrb", freq=0.9, reps=(2, 5)),
    _v("shake hands", "arm", ("shake hands", "offer a handshake with your {hand}"),
       base={"S.sp": -0.9, "S.sr": 0.1, "S.el": 0.5}, osc={"S.sp": 0.18}, shape="sine", sides="lr", freq=1.5,
       reps=(2, 4), hold=0.3),
    _v("beckon", "arm", ("beckon someone to come closer", "wave someone over with your {hand}"),
       base={"S.sp": -1.2, "S.sr": 0.2, "S.el": 0.6}, osc={"S.el": -0.6}, shape="bump", sides="lr", freq=1.1, reps=(2, 4)),
    _v("thumbs up", "arm", ("give a thumbs up with your {hand}", "show a thumbs up"),
       keys=(({"S.sp": -0.9, "S.sr": 0.2, "S.el": -0.1, "S.wr": 0.6}, 0.7), ({"S.sp": -0.9, "S.sr": 0.2, "S.el": -0.1, "S.wr": 0.6}, 1.2)),
       sides="lr", reps=(1, 2)),
    _v("cross arms", "arm", ("cross your arms", "fold your arms across your chest"),
       keys=(({"B.sp": -0.6, "B.sr": -0.1, "B.sy": 0.5, "B.el": -0.7}, 0.9), ({"B.sp": -0.6, "B.sr": -0.1, "B.sy": 0.5, "B.el": -0.7}, 1.4)),
       reps=(1, 1), counted=False, static=True),
    _v("hands on hips", "arm", ("put your hands on your hips", "place both hands on your hips"),
       keys=(({"B.sp": 0.3, "B.sr": 0.7, "B.el": 0.1, "B.sy": 0.6}, 0.9), ({"B.sp": 0.3, "B.sr": 0.7, "B.el": 0.1, "B.sy": 0.6}, 1.4)),
       reps=(1, 1), counted=False),
    _v("swim", "arm", ("make swimming strokes", "swim the front crawl with your arms"),
       base={"B.el": 1.3}, osc={"S.sp": -2.4}, shape="bump", alt=True, freq=0.7, reps=(1, 4), counted=False),
    _v("push", "arm", ("push forward with both hands", "push something away"),
       base={"B.sp": -0.6, "B.sr": 0.2, "B.el": -0.4},
       keys=(({"B.sp": -1.45, "B.sr": 0.1, "B.el": 1.3}, 0.5),), reps=(1, 3)),
    _v("pull", "arm", ("pull a rope toward you", "pull something toward your body"),
       base={"B.sp": -1.45, "B.sr": 0.1, "B.el": 1.4},
       keys=(({"B.sp": -0.4, "B.sr": 0.2, "B.el": -0.5, "W.pitch": -0.1}, 0.6),), reps=(1, 3)),
    _v("conduct", "arm", ("conduct an orchestra", "wave your arms like a conductor"),
       base={"B.sp": -1.4, "B.sr": 0.4, "B.el": 0.5}, osc={"S.sp": 0.35, "S.sr": 0.3}, shape="sine", alt=True,
       freq=0.9, reps=(2, 4), counted=False),
    # ---- whole-body poses
    _v("squat", "pose", ("squat down", "do a squat", "squat"),
       keys=((SQ(0.11), 1.0), (SQ(0.11), 0.6)), base={"B.sp": -0.6, "B.el": 1.0}, reps=(1, 4)),
    _v("deep squat", "pose", ("do a deep squat", "squat all the way down"),
       keys=((dict(SQ(0.115), **{"B.sp": -1.3, "B.el": 1.2}), 1.3), (dict(SQ(0.115), **{"B.sp": -1.3, "B.el": 1.2}), 1.0)),
       reps=(1, 2), static=True),
    _v("half squat", "pose", ("do a half squat", "bend your knees slightly"),
       keys=((SQ(0.07), 0.8), (SQ(0.07), 0.6)), reps=(1, 4), static=True),
    _v("lunge", "pose", ("lunge forward with your {leg}", "do a lunge with your {leg}", "step into a lunge on your {leg}"),
       keys=(({"B.fz": 0.06}, 0.5), ({"B.fz": 0.06, "S.fz": 0.13}, 0.35), ({"B.fz": 0.06, "S.fz": 0.13, "S.fx": 0.2}, 0.45),
             ({"B.fz": 0.06, "S.fx": 0.2}, 0.35), ({"B.fz": 0.11, "S.fx": 0.2}, 0.7), ({"B.fz": 0.11, "S.fx": 0.2}, 0.6),
             ({"B.fz": 0.06, "S.fx": 0.2}, 0.6), ({"B.fz": 0.06, "S.fz": 0.13, "S.fx": 0.2}, 0.35),
             ({"B.fz": 0.06, "S.fz": 0.13}, 0.45), ({"B.fz": 0.06}, 0.35)),
       base={"B.sr": 0.35}, sides="lr", reps=(1, 2), static=True),
    _v("bow", "pose", ("bow", "take a bow", "bow politely"),
       keys=(({"W.pitch": 0.45}, 0.9), ({"W.pitch": 0.45}, 0.8)), reps=(1, 3), static=True),
    _v("nod", "pose", ("nod", "nod your upper body in agreement"),
       osc={"W.pitch": 0.15}, shape="bump", freq=1.3, reps=(1, 4), hold=0.4),
    _v("lean", "pose", ("lean {dir}", "tilt your body {dir}", "lean your torso {dir}"),
       keys=(({"W.roll": -0.35, "S.sr": 0.4}, 0.9), ({"W.roll": -0.35, "S.sr": 0.4}, 1.2)), sides="lr", reps=(1, 2),
       static=True),
    _v("lean forward", "pose", ("lean forward", "bend forward at the waist"),
       keys=(({"W.pitch": 0.4}, 0.9), ({"W.pitch": 0.4}, 1.0)), reps=(1, 2), static=True),
    _v("lean back", "pose", ("lean back", "arch your back backward"),
       keys=(({"W.pitch": -0.3, "B.sp": 0.5}, 0.9), ({"W.pitch": -0.3, "B.sp": 0.5}, 1.0)), reps=(1, 2), static=True),
    _v("twist torso", "pose", ("twist your torso {dir}", "turn your upper body {dir}", "rotate your waist {dir}"),
       keys=(({"W.yaw": 0.7, "B.sr": 0.3, "B.el": 0.3}, 0.9), ({"W.yaw": 0.7, "B.sr": 0.3, "B.el": 0.3}, 0.8)),
       sides="lr", reps=(1, 3), static=True),
    _v("crouch", "pose", ("crouch down", "get into a crouch", "crouch low"),
       keys=((dict(SQ(0.115), **{"W.pitch": 0.3, "B.sp": -0.8, "B.el": 0.9}), 1.1),
             (dict(SQ(0.115), **{"W.pitch": 0.3, "B.sp": -0.8, "B.el": 0.9}), 1.2)), reps=(1, 2), static=True),
    _v("side bend", "pose", ("bend to the side {dir} with your arm overhead", "do a side stretch {dir}"),
       keys=(({"W.roll": -0.4, "O.sp": -2.7, "O.el": 1.3}, 1.0), ({"W.roll": -0.4, "O.sp": -2.7, "O.el": 1.3}, 1.0)),
       sides="lr", reps=(1, 2), static=True),
    _v("touch toes", "pose", ("reach down toward your toes", "try to touch your toes"),
       keys=((dict(SQ(0.1), **{"W.pitch": 0.5, "B.sp": -1.2, "B.el": 1.5}), 1.2),
             (dict(SQ(0.1), **{"W.pitch": 0.5, "B.sp": -1.2, "B.el": 1.5}), 0.8)), reps=(1, 2)),
    _v("t pose", "pose", ("make a T pose", "stand in a T pose"),
       keys=(({"B.sr": 1.5, "B.el": 1.5}, 1.0), ({"B.sr": 1.5, "B.el": 1.5}, 1.5)), reps=(1, 1), counted=False,
       static=True, speed=False),
    _v("pray", "pose", ("put your palms together in prayer", "pray with your hands together"),
       keys=(({"B.sp": -0.8, "B.sr": -0.15, "B.sy": 0.3, "B.el": -0.3}, 1.0), ({"B.sp": -0.8, "B.sr": -0.15, "B.sy": 0.3, "B.el": -0.3}, 1.5)),
       reps=(1, 1), counted=False, static=True),
    # ---- sports
    _v("box", "sports", ("box", "shadowbox", "throw punches like a boxer"),
       base=dict(GUARD, **{"B.fz": 0.05}), osc={"S.sp": -1.0, "S.el": 1.8, "W.yaw": -0.2}, shape="bump", alt=True,
       freq=1.2, reps=(2, 4), counted=False, amp=False),
    _v("throw", "sports", ("throw a ball with your {hand}", "throw something overhand with your {arm}"),
       keys=(({"S.sp": -2.4, "S.sr": 0.6, "S.el": -0.2, "W.yaw": 0.35}, 0.7), ({"S.sp": -1.0, "S.sr": 0.2, "S.el": 1.3, "W.yaw": -0.35, "W.pitch": 0.15}, 0.4)),
       sides="lr", reps=(1, 3)),
    _v("swing a bat", "sports", ("swing a baseball bat", "swing a bat like a baseball player"),
       base={"B.sp": -0.9, "B.sr": -0.1, "B.el": 0.1, "W.yaw": 0.5, "B.fz": 0.06},
       keys=(({"B.sp": -1.3, "B.el": 1.1, "W.yaw": -0.7, "B.fz": 0.06}, 0.5), ({"B.sp": -1.3, "B.el": 1.1, "W.yaw": -0.7, "B.fz": 0.06}, 0.4)),
       sides="lr", reps=(1, 3)),
    _v("shoot a basketball", "sports", ("shoot a basketball", "take a jump shot", "shoot a hoop"),
       keys=((dict(SQ(0.11), **{"B.sp": -1.3, "B.sr": 0.0, "B.el": -0.3}), 0.7),
             ({"B.sp": -2.7, "B.sr": 0.1, "B.el": 1.2, "B.toe": 0.25}, 0.5)), reps=(1, 3)),
    _v("golf swing", "sports", ("take a golf swing", "swing a golf club", "hit a golf ball"),
       base={"B.sp": -0.5, "B.sr": -0.1, "B.el": 1.2, "W.pitch": 0.3, "B.fz": 0.06},
       keys=(({"B.sp": -1.6, "B.el": 1.2, "W.yaw": 0.8, "W.pitch": 0.3, "B.fz": 0.06}, 0.9),
             ({"B.sp": -1.6, "B.el": 1.2, "W.yaw": -0.8, "W.pitch": 0.25, "B.fz": 0.06}, 0.5)),
       sides="lr", reps=(1, 2)),
    _v("row", "sports", ("row a boat", "make rowing strokes"),
       base=dict(SQ(0.08), **{"B.sp": -1.4, "B.el": 1.4}), osc={"B.sp": 1.0, "B.el": -1.4, "W.pitch": -0.15},
       shape="bump", freq=0.7, reps=(2, 5), counted=False),
    _v("ski", "sports", ("ski in place", "pretend to ski downhill"),
       base=dict(SQ(0.09), **{"B.sp": -0.5, "B.el": 1.0, "W.pitch": 0.2}), osc={"B.sp": 0.5, "W.yaw": 0.2},
       shape="sine", freq=0.7, reps=(2, 4), counted=False),
    _v("serve a tennis ball", "sports", ("serve a tennis ball", "do a tennis serve with your {hand}"),
       keys=(({"S.sp": -2.8, "S.sr": 0.4, "S.el": -0.4, "O.sp": -2.6, "W.pitch": -0.15}, 0.8),
             ({"S.sp": -0.8, "S.el": 1.4, "W.pitch": 0.3}, 0.45)), sides="lr", reps=(1, 2)),
    _v("forehand", "sports", ("hit a tennis forehand", "swing a forehand with your {hand}"),
       keys=(({"S.sp": -0.4, "S.sr": 0.8, "S.el": 1.2, "W.yaw": -0.5}, 0.7), ({"S.sp": -1.4, "S.sr": -0.2, "S.el": 1.2, "W.yaw": 0.5}, 0.45)),
       sides="lr", reps=(1, 3)),
    _v("jumping jacks", "sports", ("do jumping jacks", "do star jumps in place"),
       osc={"B.sr": 1.9, "B.el": 0.8, "B.toe": 0.25}, shape="bump", freq=0.8, reps=(1, 5)),
    _v("dribble", "sports", ("dribble a basketball with your {hand}", "bounce a ball with your {hand}"),
       base=dict(SQ(0.08), **{"S.sp": -0.6, "S.el": 0.4, "W.pitch": 0.15}), osc={"S.el": 0.6, "S.sp": 0.3},
       shape="bump", sides="lr", freq=1.4, reps=(2, 6)),
    _v("lift weights", "sports", ("do bicep curls", "lift dumbbells with your {arm}"),
       base={"S.el": 1.5}, osc={"S.el": -1.7}, shape="bump", sides="lrb", freq=0.7, reps=(1, 5)),
    _v("paddle", "sports", ("paddle a canoe", "paddle on the {side} side"),
       base={"B.sp": -1.0, "B.el": 0.8, "W.pitch": 0.15}, osc={"S.sp": 0.8, "W.yaw": -0.4}, shape="bump",
       sides="lr", freq=0.7, reps=(2, 4)),
    # ---- daily actions
    _v("drink", "daily", ("drink from a cup in your {hand}", "take a sip with your {hand}", "drink something"),
       keys=(({"S.sp": -0.9, "S.sr": 0.3, "S.el": -0.8}, 0.8), ({"S.sp": -1.0, "S.sr": 0.3, "S.el": -0.9, "W.pitch": -0.1}, 0.8)),
       sides="lr", reps=(1, 3)),
    _v("phone call", "daily", ("answer a phone call with your {hand}", "hold a phone to your ear"),
       keys=(({"S.sp": -0.9, "S.sr": 0.8, "S.el": -0.95, "S.sy": 0.2}, 0.8), ({"S.sp": -0.9, "S.sr": 0.8, "S.el": -0.95, "S.sy": 0.2}, 2.0)),
       sides="lr", reps=(1, 1), counted=False),
    _v("brush teeth", "daily", ("brush your teeth with your {hand}", "brush your teeth"),
       base={"S.sp": -0.9, "S.sr": 0.15, "S.el": -0.9}, osc={"S.sy": 0.35}, shape="sine", sides="lr", freq=1.8,
       reps=(3, 8), counted=False),
    _v("comb hair", "daily", ("comb your hair with your {hand}", "brush your hair"),
       base={"S.sp": -1.8, "S.sr": 0.8, "S.el": -0.6}, osc={"S.sp": 0.35}, shape="bump", sides="lr", freq=0.9, reps=(2, 5)),
    _v("knock", "daily", ("knock on a door with your {hand}", "knock on the door"),
       base={"S.sp": -1.0, "S.sr": 0.1, "S.el": 0.0}, osc={"S.el": 0.4}, shape="bump", sides="lr", freq=2.0, reps=(2, 5)),
    _v("sweep", "daily", ("sweep the floor", "sweep with a broom"),
       base=dict(SQ(0.05), **{"B.sp": -0.6, "B.sr": -0.1, "B.el": 1.2, "W.pitch": 0.2}), osc={"W.yaw": 0.4, "B.sp": 0.2},
       shape="sine", freq=0.8, reps=(2, 5), counted=False),
    _v("stir", "daily", ("stir a pot with your {hand}", "stir something in a bowl"),
       base={"S.sp": -0.8, "S.el": 0.2, "W.pitch": 0.1}, osc={"S.sr": 0.25, "S.sy": 0.3}, shape="sine", sides="lr",
       freq=1.0, reps=(2, 6), counted=False),
    _v("wipe table", "daily", ("wipe the table with your {hand}", "wipe a surface"),
       base={"S.sp": -0.8, "S.el": 1.0, "W.pitch": 0.25}, osc={"S.sr": 0.4}, shape="sine", sides="lr",
       freq=1.0, reps=(2, 5), counted=False),
    _v("eat", "daily", ("eat with a spoon in your {hand}", "bring food to your mouth"),
       base={"S.sp": -0.6, "S.el": 0.2}, osc={"S.el": -1.0, "S.sp": -0.3}, shape="bump", sides="lr", freq=0.8, reps=(1, 4)),
    _v("open door", "daily", ("open a door with your {hand}", "pull a door open"),
       keys=(({"S.sp": -1.2, "S.el": 1.2, "S.wr": 0.6}, 0.6), ({"S.sp": -0.5, "S.sr": 0.6, "S.el": 0.4, "W.yaw": 0.3}, 0.8)),
       sides="lr", reps=(1, 2)),
    _v("pick up", "daily", ("pick something up from the floor", "pick something up after bending down"),
       keys=((dict(SQ(0.115), **{"W.pitch": 0.4, "B.sp": -0.9, "B.el": 1.3}), 1.2),
             (dict(SQ(0.115), **{"W.pitch": 0.4, "B.sp": -0.7, "B.el": 0.5}), 0.6)), reps=(1, 2)),
    _v("look at watch", "daily", ("check the watch on your {side} wrist", "look at your watch"),
       keys=(({"S.sp": -0.8, "S.sr": -0.2, "S.el": -0.3, "S.wr": -0.8, "W.pitch": 0.1}, 0.8), ({"S.sp": -0.8, "S.sr": -0.2, "S.el": -0.3, "S.wr": -0.8, "W.pitch": 0.1}, 1.2)),
       sides="lr", reps=(1, 2)),
    _v("scratch head", "daily", ("scratch your head with your {hand}", "scratch your head"),
       base={"S.sp": -1.9, "S.sr": 0.9, "S.el": -0.7}, osc={"S.sy": 0.3}, shape="sine", sides="lr", freq=1.6,
       reps=(2, 5), counted=False),
    _v("hammer", "daily", ("hammer a nail with your {hand}", "pound with a hammer"),
       base={"S.sp": -1.0, "S.el": 0.0, "W.pitch": 0.1}, osc={"S.sp": -0.6, "S.el": -0.5}, shape="bump", sides="lr",
       freq=1.2, reps=(2, 5)),
    _v("carry box", "daily", ("carry a box in both arms", "hold a box in front of you"),
       keys=(({"B.sp": -0.9, "B.sr": 0.25, "B.el": 0.4, "W.pitch": -0.05}, 0.9), ({"B.sp": -0.9, "B.sr": 0.25, "B.el": 0.4, "W.pitch": -0.05}, 1.8)),
       reps=(1, 1), counted=False, static=True),
    _v("type", "daily", ("type on a keyboard", "pretend to type"),
       base={"B.sp": -0.5, "B.el": 0.1, "B.sr": 0.15}, osc={"S.wp": 0.3}, shape="bump", alt=True, freq=2.0, reps=(3, 8),
       counted=False),
    _v("wash hands", "daily", ("wash your hands", "rub your hands together"),
       base={"B.sp": -0.8, "B.sr": -0.05, "B.el": 0.4}, osc={"B.sy": 0.3}, shape="sine", freq=1.6, reps=(3, 7), counted=False),
    # ---- expressive moves
    _v("cheer", "expressive", ("cheer", "cheer with your {arm} in the air", "celebrate with your {arm} up"),
       base={"S.sp": -2.6, "S.sr": 0.4, "S.el": 0.8}, osc={"S.sp": 0.4, "S.el": 0.4}, shape="bump", sides="lrb", freq=1.3,
       reps=(1, 4)),
    _v("shrug", "expressive", ("shrug", "shrug your shoulders", "give a shrug"),
       keys=(({"B.sp": -0.3, "B.sr": 0.5, "B.el": -0.3, "B.sy": -0.4}, 0.6), ({"B.sp": -0.3, "B.sr": 0.5, "B.el": -0.3, "B.sy": -0.4}, 0.6)),
       reps=(1, 3)),
    _v("shiver", "expressive", ("shiver from the cold", "shiver", "tremble with cold"),
       base={"B.sp": -0.6, "B.sr": -0.1, "B.el": -0.3, "B.fz": 0.04}, osc={"W.roll": 0.05, "B.sr": 0.06}, shape="sine",
       freq=3.0, reps=(6, 15), counted=False, speed=False),
    _v("dance", "expressive", ("dance", "dance in place", "bust a move"),
       base={"B.sp": -0.8, "B.el": 0.2}, osc={"S.sp": -0.5, "W.yaw": 0.3, "S.fz": 0.08, "W.roll": -0.1}, shape="bump",
       alt=True, freq=1.0, reps=(2, 4), counted=False),
    _v("celebrate", "expressive", ("celebrate", "celebrate a victory", "do a victory dance"),
       base={"B.sp": -2.4, "B.sr": 0.6, "B.el": 0.7}, osc={"B.sr": 0.4, "S.fz": 0.07}, shape="bump", alt=True, freq=1.2,
       reps=(2, 4), counted=False),
    _v("fist pump", "expressive", ("pump your fist with your {hand}", "do a fist pump with your {arm}"),
       base={"S.sp": -1.2, "S.sr": 0.3, "S.el": -0.4}, osc={"S.sp": -0.9, "S.el": 0.6}, shape="bump", sides="lr",
       freq=1.4, reps=(1, 4)),
    _v("air guitar", "expressive", ("play air guitar", "strum an air guitar"),
       base={"S.sp": -0.4, "S.el": 0.1, "O.sp": -1.0, "O.sr": 0.6, "O.el": 0.2, "O.sy": -0.5}, osc={"S.sp": 0.3},
       shape="bump", sides="lr", freq=2.0, reps=(3, 8), counted=False),
    _v("blow a kiss", "expressive", ("blow a kiss with your {hand}", "blow a kiss"),
       keys=(({"S.sp": -0.9, "S.sr": 0.2, "S.el": -0.9}, 0.6), ({"S.sp": -1.5, "S.sr": 0.4, "S.el": 1.2}, 0.5)),
       sides="lr", reps=(1, 3)),
    _v("facepalm", "expressive", ("facepalm", "cover your face with your {hand}"),
       keys=(({"S.sp": -1.2, "S.sr": -0.1, "S.el": -0.95, "W.pitch": 0.15}, 0.8), ({"S.sp": -1.2, "S.sr": -0.1, "S.el": -0.95, "W.pitch": 0.15}, 1.0)),
       sides="lr", reps=(1, 2)),
    _v("disco", "expressive", ("do a disco move", "point up and down like a disco dancer"),
       base={"S.el": 1.4}, keys=(({"S.sp": -2.7, "S.sr": 0.5, "S.el": 1.4, "W.roll": -0.1}, 0.5), ({"S.sp": -0.3, "S.sr": -0.3, "S.el": 1.4, "W.roll": 0.1}, 0.5)),
       sides="lr", reps=(1, 4)),
    _v("hula", "expressive", ("move your hips like doing the hula", "sway your hips with arms out"),
       base={"B.sr": 1.0, "B.el": 0.8}, osc={"W.roll": 0.2, "W.yaw": 0.15}, shape="sine", freq=0.8, reps=(2, 5), counted=False),
    _v("sway", "expressive", ("sway from side to side", "rock your upper body side to side"),
       osc={"W.roll": 0.25, "B.sr": 0.15}, shape="sine", freq=0.6, reps=(1, 4), counted=False),
    _v("bounce", "expressive", ("bounce to the beat", "bob up and down by bending your knees"),
       osc=dict(SQ(0.07), **{"B.el": 0.3}), shape="bump", freq=1.5, reps=(2, 8), counted=False),
    _v("hug", "expressive", ("give someone a big hug", "hug"),
       keys=(({"B.sp": -1.3, "B.sr": 0.9, "B.el": 0.9}, 0.7), ({"B.sp": -1.3, "B.sr": -0.1, "B.sy": 0.3, "B.el": 0.6}, 0.7),
             ({"B.sp": -1.3, "B.sr": -0.1, "B.sy": 0.3, "B.el": 0.6}, 0.8)), reps=(1, 2)),
    _v("look around", "expressive", ("look around", "turn to look left and right"),
       osc={"W.yaw": 0.55}, shape="sine", freq=0.45, reps=(1, 3), counted=False),
    _v("shadow boxing dodge", "expressive", ("dodge by ducking {dir}", "weave {dir} like a boxer"),
       base=GUARD, osc=dict(SQ(0.09), **{"W.roll": -0.15, "W.pitch": 0.1}), shape="bump", sides="lr", freq=0.9, reps=(1, 3)),
    _v("monkey", "expressive", ("act like a monkey", "scratch like a monkey"),
       base=dict(SQ(0.1), **{"S.sp": -2.3, "S.sr": 0.6, "S.el": -0.5, "O.sp": -0.4, "O.sr": 0.6, "O.el": -0.5}),
       osc={"S.sy": 0.3, "O.sy": -0.3}, shape="sine", sides="lr", freq=1.5, reps=(2, 5), counted=False),
    _v("zombie walk", "expressive", ("walk like a zombie in place", "act like a zombie"),
       base={"B.sp": -1.5, "B.sr": 0.05, "B.el": 1.4}, osc={"S.fz": 0.08, "W.roll": -0.08}, shape="bump", alt=True,
       freq=0.6, reps=(1, 3), counted=False),
]

VERBS: dict[str, Verb] = {v.name: v for v in _VERB_LIST}
assert len(VERBS) == len(_VERB_LIST), "verb names must be unique"


# --------------------------------------------------------------------------------------------
# building one motion


def _build(verb: Verb, params: dict, time_scale: float = 1.0) -> np.ndarray:
    side = params.get("side")
    speed = SPEEDS[params.get("speed", "normal")]
    amp = AMPS[params.get("amplitude", "normal")]
    reps = params["reps"]
    ts = time_scale / speed
    tl = _Timeline(ts)
    tl.hold(0.25)
    base = _apply(_base_control(), verb.base, side, scale=amp) if verb.base else _base_control()
    if verb.base:
        tl.move(base, 0.8)
    tl.hold(verb.hold)
    for r in range(reps):
        sides = [side]
        if verb.alt:
            other = {"left": "right", "right": "left"}[side or "left"]
            sides = [side or "left", other]
        for s in sides:
            if verb.keys:
                for pose, seconds in verb.keys:
                    tl.move(_apply(base, pose, s, scale=amp), seconds)
                tl.move(base, verb.keys[0][1])
            else:
                slots, values = _resolve(tuple(sorted(verb.osc.items())), s)
                vec = np.zeros(_NC)
                np.add.at(vec, slots, amp * values)
                tl.osc(vec, 1, verb.freq, verb.shape)
    tl.hold(verb.hold)
    if verb.base:
        tl.move(_base_control(), 0.8)
    tl.hold(0.25)
    q = _controls_to_dof(tl.frames())
    lo, hi = _limits()
    return np.clip(q, lo, hi)


def _safe_build(verb: Verb, params: dict) -> np.ndarray:
    """Build, slowing the timeline down (deterministically) until no joint exceeds the speed cap."""
    scale = 1.0
    for _ in range(8):
        q = _build(verb, params, scale)
        vmax = np.abs(np.diff(q, axis=0)).max() * FPS
        if vmax <= MAX_JOINT_SPEED:
            return q
        scale *= max(1.1, vmax / MAX_JOINT_SPEED)
    return q


def _pad(q: np.ndarray, seconds: float) -> np.ndarray:
    n = round(seconds * FPS) - len(q)
    if n <= 0:
        return q
    front = n // 2
    return np.concatenate([np.repeat(q[:1], front, axis=0), q, np.repeat(q[-1:], n - front, axis=0)])


# --------------------------------------------------------------------------------------------
# parameters and text

_COUNT = {1: ["once", "one time"], 2: ["twice", "two times"], 3: ["three times", "thrice"],
          4: ["four times", "4 times"], 5: ["five times", "5 times"], 6: ["six times", "6 times"],
          7: ["seven times", "7 times"], 8: ["eight times", "8 times"]}
_SPEED_ADV = {"slow": ["slowly", "at a slow pace", "in slow motion"], "fast": ["quickly", "fast", "rapidly"],
              "normal": ["", "", "at a normal pace"]}
_SPEED_ADJ = {"slow": ["slow", "leisurely"], "fast": ["quick", "fast", "rapid"], "normal": ["", "steady"]}
_AMP_ADV = {"slightly": ["slightly", "with small movements", "a little"],
            "big": ["with big movements", "widely", "with large motions"], "normal": ["", ""]}
_SUBJECTS = ["the robot", "a humanoid robot", "the humanoid", "the G1 robot", "the robot character"]


def _sample_params(rng: np.random.Generator, verb: Verb) -> dict:
    params: dict[str, Any] = {"verb": verb.name}
    if verb.sides:
        choices = ["left", "right"] + (["both"] if verb.sides == "lrb" else [])
        params["side"] = choices[int(rng.integers(len(choices)))]
    params["speed"] = ["slow", "normal", "fast"][int(rng.integers(3))] if verb.speed else "normal"
    lo, hi = verb.reps
    params["reps"] = int(rng.integers(lo, hi + 1))
    params["amplitude"] = ["slightly", "normal", "normal", "big"][int(rng.integers(4))] if verb.amp else "normal"
    return params


def _group_id(params: dict) -> str:
    parts = [params["verb"].replace(" ", "_"), params.get("side", "-"), f"x{params['reps']}", params["speed"], params["amplitude"]]
    return ":".join(parts)


def _third_person(phrase: str) -> str:
    head, _, rest = phrase.partition(" ")
    irregular = {"do": "does", "go": "goes", "try": "tries"}
    if head in irregular:
        head = irregular[head]
    elif head.endswith(("s", "sh", "ch", "x", "z")):
        head += "es"
    elif head.endswith("y") and head[-2:-1] not in "aeiou":
        head = head[:-1] + "ies"
    else:
        head += "s"
    out = f"{head} {rest}".strip()
    return out.replace("yourself", "itself").replace("your ", "its ").replace("you", "it")


def _fill(phrase: str, side: str | None, third: bool) -> str:
    own = "its" if third else "your"
    if side == "both":
        words = {"hand": "both hands", "arm": "both arms", "leg": "both legs", "foot": "both feet", "side": "both",
                 "dir": "to both sides"}
    elif side in ("left", "right"):
        words = {k: f"{own} {side} {k}" for k in ("hand", "arm", "leg", "foot")}
        words.update(side=side, dir=f"to the {side}")
    else:
        words = {"hand": f"{own} hand", "arm": f"{own} arm", "leg": f"{own} leg", "foot": f"{own} foot", "side": "",
                 "dir": "to the side"}
    text = phrase
    # the phrase already says "your {hand}": drop the doubled determiner
    for k, w in words.items():
        if k in ("hand", "arm", "leg", "foot"):
            text = text.replace(f"your {{{k}}}", w)
        text = text.replace(f"{{{k}}}", w)
    if third:
        text = _third_person(text)
    return " ".join(text.split())


def _side_words(verb: Verb, phrase: str, side: str | None) -> str:
    """A side mention for a phrase that carries no side slot."""
    if side is None or any(s in phrase for s in ("{hand}", "{arm}", "{leg}", "{foot}", "{dir}", "{side}")):
        return ""
    limb = "leg" if verb.category == "locomotion" else "hand"
    return f"using both {limb}s" if side == "both" else f"using the {side} {limb}"


def _pick(rng: np.random.Generator, options: list[str]) -> str:
    return options[int(rng.integers(len(options)))]


def _modifiers(rng: np.random.Generator, verb: Verb, params: dict) -> tuple[str, str, str]:
    count = _pick(rng, _COUNT[params["reps"]]) if verb.counted else ""
    speed = _pick(rng, _SPEED_ADV[params["speed"]])
    amp = _pick(rng, _AMP_ADV[params["amplitude"]])
    return count, speed, amp


def _clause(rng: np.random.Generator, verb: Verb, params: dict, third: bool) -> str:
    phrase = _pick(rng, list(verb.phrases))
    text = _fill(phrase, params.get("side"), third)
    count, speed, amp = _modifiers(rng, verb, params)
    extra = _side_words(verb, phrase, params.get("side"))
    return " ".join(f"{text} {extra} {amp} {count} {speed}".split())


def _describe(rng: np.random.Generator, verb: Verb, params: dict) -> list[str]:
    texts: list[str] = []
    side = params.get("side")
    # 1: imperative
    texts.append(_clause(rng, verb, params, third=False))
    # 2: third person with a subject
    texts.append(f"{_pick(rng, _SUBJECTS)} {_clause(rng, verb, params, third=True)}")
    # 3: adverb-first imperative or a noun-ish phrase
    count, _speed, amp = _modifiers(rng, verb, params)
    lead = _pick(rng, [a for a in _SPEED_ADV[params["speed"]] if a]) + "," if params["speed"] != "normal" else _pick(rng, ["please", "now", "go ahead and"])
    raw = _pick(rng, list(verb.phrases))
    phrase = _fill(raw, side, third=False)
    extra = _side_words(verb, raw, side)
    texts.append(" ".join(f"{lead} {phrase} {extra} {amp} {count}".split()))
    # 4: another subject, other synonyms
    texts.append(f"{_pick(rng, _SUBJECTS)} {_clause(rng, verb, params, third=True)}")
    out: list[str] = []
    for t in texts:
        t = t.strip().rstrip(",")
        if t and t not in out:
            out.append(t)
    k = 0
    while len(out) < 3:  # guaranteed distinct fallbacks
        subj = _SUBJECTS[k % len(_SUBJECTS)]
        t = f"{subj} {_clause(rng, verb, params, third=True)}"
        if t not in out:
            out.append(t)
        k += 1
    return out


def _describe_composite(rng: np.random.Generator, parts: list[tuple[Verb, dict]]) -> list[str]:
    (va, pa), (vb, pb) = parts
    a, b = _clause(rng, va, pa, False), _clause(rng, vb, pb, False)
    a3, b3 = _clause(rng, va, pa, True), _clause(rng, vb, pb, True)
    texts = [
        f"{a}, then {b}",
        f"first {_clause(rng, va, pa, False)}, and then {_clause(rng, vb, pb, False)}",
        f"{_pick(rng, _SUBJECTS)} {a3} and then {b3}",
        f"{_pick(rng, _SUBJECTS)} {_clause(rng, va, pa, True)}, then {_clause(rng, vb, pb, True)}",
    ]
    out: list[str] = []
    for t in texts:
        if t not in out:
            out.append(t)
    return out


# --------------------------------------------------------------------------------------------
# public API

BLEND_SECONDS = 0.4  # neutral-stance hold between the parts of a composite (cosine eased on both sides)


class _Deck:
    """Verbs dealt from reshuffled decks, so every verb appears before any repeats."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.names = list(VERBS)
        self.order: list[int] = []

    def draw(self) -> Verb:
        if not self.order:
            self.order = list(self.rng.permutation(len(self.names)))
        return VERBS[self.names[int(self.order.pop())]]


def _single(rng: np.random.Generator, verb: Verb, max_seconds: float, fallback: bool = True):
    for _ in range(12):
        params = _sample_params(rng, verb)
        q = _safe_build(verb, params)
        if len(q) / FPS <= max_seconds:
            return q, params
    if not fallback:
        return None
    params = dict(params, reps=verb.reps[0], speed="fast" if verb.speed else params["speed"])
    return _safe_build(verb, params), params


def generate_text_samples(rng: np.random.Generator, n_clips: int) -> list[Sample]:
    """``n_clips`` text-modality samples (30 fps), deterministic for the state of ``rng``."""
    deck = _Deck(rng)
    samples: list[Sample] = []
    for _ in range(n_clips):
        composite = rng.random() < COMPOSITE_FRACTION
        part_a = part_b = None
        if composite:
            va, vb = deck.draw(), deck.draw()
            while vb.name == va.name:
                vb = deck.draw()
            part_a = _single(rng, va, 5.5, fallback=False)
            if part_a is not None:
                part_b = _single(rng, vb, MAX_DURATION - len(part_a[0]) / FPS - BLEND_SECONDS, fallback=False)
            composite = part_b is not None
        if composite:
            (qa, pa), (qb, pb) = part_a, part_b
            neutral = np.repeat(qa[-1:], round(BLEND_SECONDS * FPS), axis=0)
            q = np.concatenate([qa, neutral, qb])
            texts = _describe_composite(rng, [(va, pa), (vb, pb)])
            verbs = [va.name, vb.name]
            group = f"{_group_id(pa)}+{_group_id(pb)}"
            labels = {"verb_params": [pa, pb], "composite": True, "categories": [va.category, vb.category]}
        else:
            verb = deck.draw()
            q, params = _single(rng, verb, MAX_DURATION)
            texts = _describe(rng, verb, params)
            verbs = [verb.name]
            group = _group_id(params)
            labels = {"verb_params": params, "composite": False, "categories": [verb.category], "static": verb.static}
        q = _pad(q, MIN_DURATION)
        motion = MotionClip(dof_pos=q, fps=FPS, meta={"source": "procedural-text", "group": group})
        samples.append(Sample(modality="text", group=group, motion=motion, texts=texts, verbs=verbs, labels=labels))
    return samples
