"""Recombination of real motion for training the motion tokenizer: windows whose body parts come
from different real clips (``uniact train tokenizer motion --recombine P``).

A recombined window takes the legs and the pelvis (the root) from one clip, the waist (torso)
from a second and each arm from a third and a fourth, each part from its own random time, all
windows the same length (time-aligned: frame t of every part is frame t of the result), each
donor mirrored with probability ½ by :func:`uniact_motion.augment.mirror` (its root as well). The
pose space of real parts grows combinatorially while each part stays real motion.

A candidate is rejected, and another drawn, when the G1 kinematics (:mod:`uniact_core.kinematics`,
with the leg donor's root) says that

* it **self-intersects**: a forearm or hand capsule of either arm comes closer than the capsules'
  radii (less :data:`PENETRATION_M`) to the torso, the pelvis, a thigh, a shank, or the other
  arm's forearm or hand (capsules between body origins, :data:`CAPSULES`); or
* a **stance foot leaves the floor**: the lower foot is more than :data:`STANCE_M` above the floor
  for longer than :data:`FLIGHT_S` (a run's flight phase), or more than :data:`STANCE_M` below it.

The legs keep their own pelvis, so the feet are the leg donor's: the stance rule keeps leg donors
whose feet do not stand on the floor (a capture retargeted on flat ground from a box) out, and
holds any future recombination that moves the root. Checked on every :data:`CHECK_EVERY`-th frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_motion.augment import mirror

#: Joint groups, by name prefix, of a recombined window: each from its own donor clip.
GROUPS: dict[str, tuple[str, ...]] = {
    "legs": ("left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"),
    "torso": ("waist",),
    "left_arm": ("left_shoulder", "left_elbow", "left_wrist"),
    "right_arm": ("right_shoulder", "right_elbow", "right_wrist"),
}

#: Capsules between two points of the G1 (bodies, or the hand sites), radius in m. The torso runs
#: from the waist up to the neck in the torso's frame (its cylinders are 0.065–0.073 m).
CAPSULES: dict[str, tuple[str, str, float]] = {
    "pelvis": ("left_hip_pitch_link", "right_hip_pitch_link", 0.06),
    "left_thigh": ("left_hip_roll_link", "left_knee_link", 0.05),
    "right_thigh": ("right_hip_roll_link", "right_knee_link", 0.05),
    "left_shank": ("left_knee_link", "left_ankle_pitch_link", 0.04),
    "right_shank": ("right_knee_link", "right_ankle_pitch_link", 0.04),
    "left_forearm": ("left_elbow_link", "left_wrist_roll_link", 0.035),
    "right_forearm": ("right_elbow_link", "right_wrist_roll_link", 0.035),
    "left_hand": ("left_wrist_roll_link", "left_hand", 0.04),
    "right_hand": ("right_wrist_roll_link", "right_hand", 0.04),
}
#: the torso capsule's end points in the torso_link frame
TORSO_SEGMENT = ((0.005, 0.0, 0.06), (0.01, 0.0, 0.36))
TORSO_RADIUS = 0.07
#: capsule pairs checked: each forearm and hand against the body and the other arm
_BODY = ("torso", "pelvis", "left_thigh", "right_thigh", "left_shank", "right_shank")
PAIRS: tuple[tuple[str, str], ...] = tuple(
    (f"{side}_{part}", other) for side in ("left", "right") for part in ("forearm", "hand") for other in _BODY
) + tuple((f"left_{a}", f"right_{b}") for a in ("forearm", "hand") for b in ("forearm", "hand"))
#: surfaces may overlap this much before it counts: the capsules are rough, and real hands brush
#: the thighs. At 0.05 m, 95 % of the real training corpus's 80-frame windows pass, 80 % of
#: recombined candidates (data/real-g1-native, docs/BENCHMARKS.md)
PENETRATION_M = 0.05
STANCE_M = 0.05
FLIGHT_S = 0.3
CHECK_EVERY = 2


@lru_cache(maxsize=1)
def group_columns() -> dict[str, np.ndarray]:
    names = g1().joint_names
    columns = {g: np.array([j for j, n in enumerate(names) if n.startswith(prefixes)]) for g, prefixes in GROUPS.items()}
    assert sorted(np.concatenate(list(columns.values())).tolist()) == list(range(len(names)))
    return columns


def mirror_root(root_pos: np.ndarray, root_quat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The root mirrored in the sagittal (x-z) plane, as :func:`mirror` mirrors the joints: y
    negated, and a rotation's x and z components (wxyz) negated."""
    return root_pos * np.array([1.0, -1.0, 1.0]), root_quat * np.array([1.0, -1.0, 1.0, -1.0])


def segment_distance(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Distance between segments ``p1q1`` and ``p2q2`` (``[..., 3]`` each), vectorised
    (closest points of two segments, clamped; Ericson, *Real-Time Collision Detection* 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = (d1 * d1).sum(-1), (d2 * d2).sum(-1), (d2 * r).sum(-1)
    b, c = (d1 * d2).sum(-1), (d1 * r).sum(-1)
    eps = 1e-12
    denom = a * e - b * b
    s = np.where(denom > eps, np.clip((b * f - c * e) / np.maximum(denom, eps), 0.0, 1.0), 0.0)
    t = (b * s + f) / np.maximum(e, eps)
    s = np.where(t < 0.0, np.clip(-c / np.maximum(a, eps), 0.0, 1.0), np.where(t > 1.0, np.clip((b - c) / np.maximum(a, eps), 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm((p1 + d1 * s[..., None]) - (p2 + d2 * t[..., None]), axis=-1)


class BodyChecks:
    """The two rejection rules on the G1's kinematics (one instance per thread)."""

    def __init__(self) -> None:
        from uniact_core.kinematics import G1Kinematics
        from uniact_core.rotations import quat_to_mat

        points = sorted({p for a, b, _ in CAPSULES.values() for p in (a, b)} | {"torso_link"})
        self._kinematics = G1Kinematics(points)
        self._row = {name: k for k, name in enumerate(points)}
        self._quat_to_mat = quat_to_mat

    def capsules(self, dof_pos: np.ndarray, root_pos: np.ndarray, root_quat: np.ndarray) -> dict[str, tuple]:
        pos, quat = self._kinematics.forward(dof_pos, root_pos, root_quat)
        out = {name: (pos[:, self._row[a]], pos[:, self._row[b]], r) for name, (a, b, r) in CAPSULES.items()}
        torso = self._row["torso_link"]
        rotation = self._quat_to_mat(quat[:, torso])
        ends = [pos[:, torso] + rotation @ np.asarray(p) for p in TORSO_SEGMENT]
        out["torso"] = (ends[0], ends[1], TORSO_RADIUS)
        return out

    def penetration(self, dof_pos: np.ndarray, root_pos: np.ndarray, root_quat: np.ndarray) -> np.ndarray:
        """Per frame, the deepest overlap (m) of the :data:`PAIRS` capsules (negative: apart)."""
        caps = self.capsules(dof_pos, root_pos, root_quat)
        first, second = ([caps[pair[k]] for pair in PAIRS] for k in (0, 1))
        stack = lambda caps, k: np.stack([c[k] for c in caps])  # [pairs, frames, 3]: one vectorised call
        radii = np.array([a[2] + b[2] for a, b in zip(first, second)])[:, None]
        distance = segment_distance(stack(first, 0), stack(first, 1), stack(second, 0), stack(second, 1))
        return (radii - distance).max(axis=0)

    def stance_ok(self, dof_pos: np.ndarray, root_pos: np.ndarray, root_quat: np.ndarray, fps: float) -> bool:
        lower = self._kinematics.feet_heights(dof_pos, root_pos, root_quat).min(axis=1)
        if (lower < -STANCE_M).any():
            return False
        run, longest = 0, 0
        for up in lower > STANCE_M:
            run = run + 1 if up else 0
            longest = max(longest, run)
        return longest / fps <= FLIGHT_S


@dataclass
class Recombiner:
    """Draws recombined windows from real clips (each with its root, at the training frame rate).

    ``counts`` records what happened: windows asked for, accepted, and candidates rejected by each
    rule (a window whose ``tries`` candidates are all rejected is not recombined).

    With ``bank`` > 0, the first call for a window length makes that many checked windows (with
    its own generator, seeded by ``seed``: the same bank on every run and after a resume) and
    every call draws one of them: the kinematic checks cost ≈ 10–40 ms a window, too much for
    every training step, and the training's own augmentation (speed, amplitude, mirroring) makes
    each draw a different window."""

    clips: Sequence[MotionClip]
    fps: float = 30.0
    tries: int = 8
    mirror_probability: float = 0.5
    bank: int = 0
    seed: int = 0
    counts: dict[str, int] = field(default_factory=lambda: {"asked": 0, "accepted": 0, "self_intersection": 0, "stance": 0})
    _banks: dict[int, np.ndarray] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self.clips = [c.resample(self.fps) for c in self.clips]
        if len(self.clips) < 2:
            raise ValueError("recombination needs at least two real clips")
        if any(c.root_pos is None or c.root_quat is None for c in self.clips):
            raise ValueError("recombination needs each clip's root (the leg donor's pelvis)")
        self._checks = BodyChecks()
        lengths = np.array([c.num_frames for c in self.clips], dtype=np.float64)
        self._p = lengths / lengths.sum()

    def _donor(self, index: int, length: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        clip = self.clips[index]
        rows = np.minimum(int(rng.integers(0, max(clip.num_frames - length, 0) + 1)) + np.arange(length), clip.num_frames - 1)
        joints, root_pos, root_quat = clip.dof_pos[rows], clip.root_pos[rows], clip.root_quat[rows]
        if rng.random() < self.mirror_probability:
            joints = mirror(joints)
            root_pos, root_quat = mirror_root(root_pos, root_quat)
        return joints, root_pos, root_quat

    def candidate(self, length: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One unchecked recombination: ``(dof_pos [length, 29], root_pos, root_quat)``; the four
        donors are distinct clips when there are four (else as distinct as the clips allow)."""
        donors = rng.choice(len(self.clips), size=len(GROUPS), replace=len(self.clips) < len(GROUPS), p=self._p)
        columns = group_columns()
        legs, root_pos, root_quat = self._donor(int(donors[0]), length, rng)
        joints = legs.copy()
        for group, index in zip(list(GROUPS)[1:], donors[1:]):
            part, _, _ = self._donor(int(index), length, rng)
            joints[:, columns[group]] = part[:, columns[group]]
        return joints, root_pos, root_quat

    def check(self, joints: np.ndarray, root_pos: np.ndarray, root_quat: np.ndarray) -> str | None:
        """``None`` when acceptable, else the rule it breaks."""
        rows = slice(None, None, CHECK_EVERY)
        if (self._checks.penetration(joints[rows], root_pos[rows], root_quat[rows]) > PENETRATION_M).any():
            return "self_intersection"
        if not self._checks.stance_ok(joints[rows], root_pos[rows], root_quat[rows], self.fps / CHECK_EVERY):
            return "stance"
        return None

    def __call__(self, length: int, rng: np.random.Generator) -> np.ndarray | None:
        """A checked recombined window ``[length, 29]`` (float32), or None after ``tries`` rejections."""
        if self.bank:
            if length not in self._banks:
                own = np.random.default_rng([self.seed, length])
                made = [w for w in (self.make(length, own) for _ in range(self.bank)) if w is not None]
                self._banks[length] = np.stack(made) if made else np.zeros((0, length, g1().num_dof), np.float32)
            windows = self._banks[length]
            self.counts["drawn"] = self.counts.get("drawn", 0) + 1
            return windows[int(rng.integers(len(windows)))] if len(windows) else None
        return self.make(length, rng)

    def make(self, length: int, rng: np.random.Generator) -> np.ndarray | None:
        """A new checked window (see :meth:`__call__`)."""
        self.counts["asked"] += 1
        for _ in range(self.tries):
            joints, root_pos, root_quat = self.candidate(length, rng)
            broken = self.check(joints, root_pos, root_quat)
            if broken is None:
                self.counts["accepted"] += 1
                return g1().clip(joints).astype(np.float32)
            self.counts[broken] += 1
        return None
