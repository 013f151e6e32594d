"""Augmentation real robots need, for training the motion tokenizer on few real sources: left/right
mirroring with the G1's joint sign conventions, speed warping, amplitude scaling, and waists
swapped between windows.

Everything works on joint-position windows ``[B, T, 29]`` in :func:`uniact_core.robot.g1` order."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from uniact_core.robot import g1


@lru_cache(maxsize=1)
def mirror_map() -> tuple[np.ndarray, np.ndarray]:
    """``(source_column, sign)`` per joint: mirrored[:, j] = sign[j] * q[:, source_column[j]].

    Mirroring in the sagittal plane swaps left and right and negates rotations about the x (roll)
    and z (yaw) axes; pitch (about y, normal to that plane) keeps its sign. The G1's limits obey
    exactly this (left hip roll [-0.52, 2.97] ↔ right [-2.97, 0.52]): the tests check it."""
    names = list(g1().joint_names)
    source = np.empty(len(names), dtype=np.int64)
    sign = np.ones(len(names))
    for j, name in enumerate(names):
        twin = name.replace("left_", "\0").replace("right_", "left_").replace("\0", "right_")
        source[j] = names.index(twin)
        if "_roll_" in name or "_yaw_" in name:
            sign[j] = -1.0
    return source, sign


def mirror(dof_pos: np.ndarray) -> np.ndarray:
    source, sign = mirror_map()
    return dof_pos[..., source] * sign


@dataclass(frozen=True)
class MotionAugmentation:
    """Per training window: mirror with probability ``mirror``; play at a speed uniform in
    ``speed`` (the window is cut longer or shorter and resampled); scale the deviation from the
    window's mean pose by a factor uniform in ``amplitude``; with probability ``waist_swap`` take
    the waist joints from another window of the batch. Results stay inside the joint limits.

    Real waists move with the rest of the body; a decoder that learned that predicts a procedural
    twist or lean, which moves the waist alone, back to the still waist the body implies. Swapped
    waists make the waist a motion of its own (docs/BENCHMARKS.md)."""

    mirror: float = 0.5
    speed: tuple[float, float] = (0.8, 1.25)
    amplitude: tuple[float, float] = (0.8, 1.2)
    waist_swap: float = 0.0

    @property
    def max_source_frames_per_frame(self) -> float:
        return self.speed[1]

    def __call__(self, windows: np.ndarray, length: int, rng: np.random.Generator) -> np.ndarray:
        """``windows [B, T_in, 29]`` with ``T_in ≥ length · speed[1]`` → ``[B, length, 29]``."""
        spec = g1()
        out = np.empty((len(windows), length, windows.shape[2]), dtype=np.float32)
        for row, window in enumerate(windows):
            speed = float(rng.uniform(*self.speed))
            span = min(len(window) - 1, (length - 1) * speed)
            start = float(rng.uniform(0.0, len(window) - 1 - span))
            t = start + np.linspace(0.0, span, length)
            base = np.floor(t).astype(np.int64)
            frac = (t - base)[:, None]
            upper = np.minimum(base + 1, len(window) - 1)
            piece = window[base] * (1.0 - frac) + window[upper] * frac
            if rng.random() < self.mirror:
                piece = mirror(piece)
            mean = piece.mean(axis=0, keepdims=True)
            piece = mean + float(rng.uniform(*self.amplitude)) * (piece - mean)
            out[row] = np.clip(piece, spec.lower, spec.upper)
        swapped = np.flatnonzero(rng.random(len(out)) < self.waist_swap) if len(out) > 1 else []
        if len(swapped):
            donors = (swapped + rng.integers(1, len(out), size=len(swapped))) % len(out)  # never itself
            waist = waist_columns()
            out[swapped[:, None], :, waist] = out[donors[:, None], :, waist]  # read in full before written
        return out


@lru_cache(maxsize=1)
def waist_columns() -> np.ndarray:
    return np.array([j for j, name in enumerate(g1().joint_names) if name.startswith("waist_")])
