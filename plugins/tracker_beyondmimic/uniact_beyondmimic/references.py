"""Random joint-space references for distillation and evaluation (no root: trackers see joints).

Kinds: arm/waist sinusoids, squats, marching in place, waving; each starts at the default pose
and blends into the motion over 1 s. Optionally clips from a dataset folder (``*.npz`` MotionClip
files, e.g. UA-Net-mini), cut to the requested length.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

KINDS = ("arms", "squat", "march", "wave")


def _j(name: str) -> int:
    return g1().index(name)


def random_reference(rng: np.random.Generator, seconds: float = 8.0, fps: float = 50.0, kind: str | None = None) -> MotionClip:
    spec = g1()
    kind = kind or KINDS[rng.integers(len(KINDS))]
    t = np.arange(round(seconds * fps)) / fps
    q = np.tile(np.asarray(spec.default_pos, dtype=np.float64), (len(t), 1))
    s = lambda f, a, ph=0.0: a * np.sin(2 * np.pi * f * t + ph)
    if kind in ("arms", "wave"):
        for side, sign in (("left", 1), ("right", -1)):
            q[:, _j(f"{side}_shoulder_pitch_joint")] += s(rng.uniform(0.2, 0.8), rng.uniform(0.2, 1.2), rng.uniform(0, 6.3))
            q[:, _j(f"{side}_shoulder_roll_joint")] += sign * np.abs(s(rng.uniform(0.2, 0.6), rng.uniform(0.0, 1.0)))
            q[:, _j(f"{side}_elbow_joint")] += s(rng.uniform(0.3, 1.0), rng.uniform(0.1, 0.6))
        if kind == "wave":
            side = ("left", "right")[rng.integers(2)]
            sign = 1 if side == "left" else -1
            q[:, _j(f"{side}_shoulder_pitch_joint")] = -1.5 + s(0.1, 0.2)
            q[:, _j(f"{side}_shoulder_roll_joint")] = sign * 0.3 + s(rng.uniform(0.8, 1.5), 0.3) * sign
            q[:, _j(f"{side}_elbow_joint")] = 0.3 + s(rng.uniform(0.8, 1.5), 0.3)
        q[:, _j("waist_yaw_joint")] += s(rng.uniform(0.1, 0.5), rng.uniform(0.0, 0.6))
        q[:, _j("waist_pitch_joint")] += np.abs(s(rng.uniform(0.1, 0.3), rng.uniform(0.0, 0.3)))
        q[:, _j("waist_roll_joint")] += s(rng.uniform(0.1, 0.4), rng.uniform(0.0, 0.2))
    elif kind == "squat":
        depth = rng.uniform(0.2, 1.0) * 0.5 * (1 - np.cos(2 * np.pi * rng.uniform(0.15, 0.4) * t))
        for side in ("left", "right"):
            q[:, _j(f"{side}_hip_pitch_joint")] -= 0.9 * depth
            q[:, _j(f"{side}_knee_joint")] += 1.6 * depth
            q[:, _j(f"{side}_ankle_pitch_joint")] -= 0.7 * depth
        q[:, _j("waist_pitch_joint")] += 0.2 * depth
        for side in ("left", "right"):
            q[:, _j(f"{side}_shoulder_pitch_joint")] -= rng.uniform(0.0, 1.2) * depth
    elif kind == "march":
        f, lift = rng.uniform(0.5, 1.0), rng.uniform(0.2, 0.6)
        for side, ph in (("left", 0.0), ("right", np.pi)):
            up = np.maximum(0.0, np.sin(2 * np.pi * f * t + ph)) * lift
            q[:, _j(f"{side}_hip_pitch_joint")] -= up
            q[:, _j(f"{side}_knee_joint")] += 1.8 * up
            q[:, _j(f"{side}_ankle_pitch_joint")] -= 0.8 * up
            q[:, _j(f"{side}_shoulder_pitch_joint")] += 0.5 * s(f, lift, ph)
    else:
        raise ValueError(f"unknown reference kind {kind!r}; known: {KINDS}")
    blend = np.clip(t / 1.0, 0, 1)[:, None]
    q = spec.default_pos + blend * (q - spec.default_pos)
    return MotionClip(spec.clip(q), fps, meta={"kind": kind})


def _motion_files(folder: Path) -> list[Path]:
    """A UniAct dataset's *training* motions (never its test split), else every ``*.npz``."""
    if (folder / "index.json").is_file():
        from uniact_core.dataset import Dataset

        dataset = Dataset(folder)
        return [folder / record.motion for record in dataset.select(split="train")]
    return sorted(folder.rglob("*.npz"))


def dataset_clips(folder: str | Path, seconds: float = 8.0, fps: float = 50.0) -> list[MotionClip]:
    """Motions under ``folder`` resampled to ``fps`` and cut into ``seconds`` pieces; for a UniAct
    dataset directory only its train split, so tracker benchmarks on the test split stay unseen."""
    clips = []
    for path in _motion_files(Path(folder)):
        try:
            clip = MotionClip.load(path).resample(fps)
        except (UniactError, OSError, ValueError, KeyError, zipfile.BadZipFile):  # not a MotionClip file: skip it
            continue
        n = int(seconds * fps)
        for start in range(0, max(1, clip.num_frames - n // 2), n):
            piece = clip.dof_pos[start : start + n]
            if len(piece) >= fps:  # at least one second
                clips.append(MotionClip(piece, fps, meta={"source": str(path)}))
    return clips
