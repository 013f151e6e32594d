"""Motion tokens: 29 G1 joint positions per frame at 30 fps, FSQ levels [8,8,8,6,5] = 15,360
codes, downsampled 2× in time → 15 tokens/s (paper §3.2, supplement "Tokenization")."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
from uniact_fsq.tokenizer import FSQTokenizer

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.target import MotionTarget
from uniact_core.tokenizer import Instruction

MOTION_FPS = 30.0


class MotionTokenizer(FSQTokenizer, MotionTarget):
    """The motion target (:class:`~uniact_core.target.MotionTarget`): the FSQ base implements its
    stream decoder, rates, checkpoint and loading; the G1's joint limits are its clamp."""

    name = "motion"
    order = 10
    default_levels = (8, 8, 8, 6, 5)
    feature_fps = MOTION_FPS
    feature_dim = 29
    # Joint angles share a unit and the error that matters is in rad (docs/BENCHMARKS.md: on
    # UA-Net-mini test 0.080 vs 0.104 rad with per-joint scaling, same data and steps).
    scale_sharing = 1.0

    def features(self, raw: Any) -> np.ndarray:
        clip = self.load(raw) if isinstance(raw, (str, os.PathLike)) else raw
        if not isinstance(clip, MotionClip):
            raise UniactInputError(f"motion input must be a MotionClip or a .npz path, got {type(raw).__name__}")
        return clip.resample(MOTION_FPS).dof_pos

    def postprocess(self, features: np.ndarray) -> np.ndarray:
        return g1().clip(features).astype(np.float32)

    def decode(self, codes: np.ndarray) -> MotionClip:
        dof_pos = self.decode_features(codes)
        return MotionClip(dof_pos, MOTION_FPS, meta={"source": "motion tokens"})

    def instruction(self) -> Instruction:
        return Instruction("motion", "Reference motion (.npz MotionClip) to refine.")

    def load(self, path: str | os.PathLike) -> MotionClip:
        path = Path(path)
        if path.suffix.lower() != ".npz":
            raise UniactInputError(f"{path}: motion files are MotionClip .npz archives")
        return MotionClip.load(path)

    def error_weights(self, features: list[np.ndarray]) -> np.ndarray:
        """Half the joint angle, half the body-position error it causes (first order, over 256
        training frames), each relative to its mean: the two errors the motion is judged by
        (joint RMSE and MPJPE). A waist error moves the whole upper body, a wrist's almost nothing."""
        from uniact_core.kinematics import position_sensitivity

        frames = np.concatenate(features)
        picks = np.random.default_rng(0).choice(len(frames), size=min(256, len(frames)), replace=False)
        effect = position_sensitivity(frames[picks])
        return 0.5 * (1.0 + effect / effect.mean())

    def training_augmentation(self, **options: float):
        import dataclasses

        from uniact_motion.augment import MotionAugmentation

        known = {f.name for f in dataclasses.fields(MotionAugmentation) if isinstance(f.default, float)}
        if unknown := sorted(set(options) - known):
            raise UniactInputError(f"motion augmentation has no option {unknown[0]!r} (known: {', '.join(sorted(known))})")
        augmentation = MotionAugmentation(**options)
        return augmentation, augmentation.max_source_frames_per_frame

    #: ``--parts``: legs 8×6, torso 5, each arm 8: 48 · 5 · 8 · 8 = 15,360 codes, as [8,8,8,6,5]
    default_part_levels = ((8, 6), (5,), (8,), (8,))

    def part_groups(self) -> dict[str, tuple[int, ...]]:
        """Legs (and so the pelvis they carry), torso (waist), left arm, right arm: the body groups
        recombination swaps (:data:`uniact_motion.recombine.GROUPS`)."""
        from uniact_motion.recombine import group_columns

        return {name: tuple(int(j) for j in cols) for name, cols in group_columns().items()}

    def training_recombination(self, inputs: list[MotionClip], seed: int = 0, bank: int = 4096):
        """Windows whose legs and pelvis, torso and each arm come from different real clips,
        checked by the G1 kinematics (:class:`uniact_motion.recombine.Recombiner`, a bank of
        ``bank`` windows made once); the clips need their roots (the real corpus has them)."""
        from uniact_motion.recombine import Recombiner

        try:
            return Recombiner(inputs, fps=MOTION_FPS, bank=bank, seed=seed)
        except ValueError as error:
            raise UniactInputError(f"--recombine: {error}") from None

    def dataset_inputs(self, dataset, record) -> list[MotionClip]:
        return [dataset.motion(record)]
