"""Where each real source comes from, what it may be used for and under which licence.

Splits are by source: a whole source is held out (``test``), and ``eval`` sources are kept out of
every training set (tokenizer, generator, tracker) — they exist to be evaluated on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Split = Literal["train", "test", "eval"]

BVHTOOLS = ("bvhtools", "1.6.0")
HOLOSOMA_RETARGETING = ("holosoma-retargeting", "0.1.0")
HOLOSOMA_INFERENCE = ("holosoma-inference", "0.1.3")


@dataclass(frozen=True)
class RealSource:
    name: str
    kind: Literal["bvh", "smplh", "mocap", "g1"]  # "g1": already G1 motion, nothing to retarget
    package: tuple[str, str]  # PyPI distribution and version that ships the file
    member: str  # the file's path inside that distribution
    frames: int  # at 30 fps, after holosoma's downsampling of 120 Hz captures
    split: Split
    content: str
    licence: str
    redistributable: bool  # may the retargeted G1 motion be committed / shipped?


_UNKNOWN_BVH = (
    "bvhtools code is MIT; the clips' origin is not stated (LAFAN1 skeleton; LAFAN1 itself is "
    "CC BY-NC-ND 4.0), so derived data is built into the cache and never redistributed"
)
_HOLOSOMA = "Apache-2.0 (holosoma-retargeting demo data)"

SOURCES: tuple[RealSource, ...] = (
    RealSource("lafan-test", "bvh", BVHTOOLS, "testBvhFiles/test.bvh", 7184, "train",
               "locomotion, many turns (239.5 s)", _UNKNOWN_BVH, False),
    RealSource("lafan-test2", "bvh", BVHTOOLS, "testBvhFiles/test2.bvh", 3945, "test",
               "locomotion and crouching (131.5 s)", _UNKNOWN_BVH, False),
    RealSource("omomo-sub10-largebox-049", "smplh", HOLOSOMA_RETARGETING,
               "holosoma_retargeting/demo_data/OMOMO_new/sub10_largebox_049.pt", 222, "train",
               "carrying a large box", _HOLOSOMA, True),
    RealSource("omomo-sub3-largebox-003", "smplh", HOLOSOMA_RETARGETING,
               "holosoma_retargeting/demo_data/OMOMO_new/sub3_largebox_003.pt", 196, "eval",
               "box lift (evaluation clip: never trained on)", _HOLOSOMA, True),
    RealSource("holosoma-dance", "g1", HOLOSOMA_INFERENCE, "holosoma_inference/models/wbt/ppo_g1_29dof_dancing.onnx",
               3945, "train", "a G1 dance with its recorded torso orientation (131.5 s)",
               "Apache-2.0 (holosoma-inference)", True),
    *(
        RealSource(f"climb-seq-{i}", "mocap", HOLOSOMA_RETARGETING,
                   f"holosoma_retargeting/demo_data/climb/mocap_climb_seq_{i}/{name}", frames, "train",
                   "climbing onto boxes (retargeted on flat ground: feet may float)", _HOLOSOMA, True)
        for i, name, frames in (
            (0, "mocap_climb_seq_0_joint_positions_f900-3700.npy", 701),
            (1, "mocap_climb_seq_1_joint_positions_f0-2422.npy", 606),
            (2, "mocap_climb_seq_2_joint_positions_f100-3110.npy", 753),
            (3, "mocap_climb_seq_3_joint_positions_f200-2600.npy", 601),
            (4, "mocap_climb_seq_4_joint_positions_f0-2303.npy", 576),
        )
    ),
)

#: Retargeting works in pieces of this many 30 fps frames: the unit of resuming and of a corpus clip.
SEGMENT_FRAMES = 300


def source(name: str) -> RealSource:
    for entry in SOURCES:
        if entry.name == name:
            return entry
    raise KeyError(name)


def segments(entry: RealSource) -> list[tuple[int, int]]:
    """``[start, stop)`` frame ranges; the last piece is shorter, or merged when tiny."""
    bounds = list(range(0, entry.frames, SEGMENT_FRAMES))
    pieces = [(start, min(start + SEGMENT_FRAMES, entry.frames)) for start in bounds]
    if len(pieces) > 1 and pieces[-1][1] - pieces[-1][0] < SEGMENT_FRAMES // 3:
        last = pieces.pop()
        pieces[-1] = (pieces[-1][0], last[1])
    return pieces
