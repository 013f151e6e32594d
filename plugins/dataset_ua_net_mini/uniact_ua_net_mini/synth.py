"""``uniact data synth``: build UA-Net-mini at a given scale, deterministically.

Each modality draws from its own random stream (derived from ``seed`` and the modality name),
so adding clips to one modality never changes another's.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uniact_core.dataset.format import Sample, write_dataset
from uniact_core.errors import UniactInputError


@dataclass(frozen=True)
class Scale:
    text_clips: int
    music_clips: int
    trajectory_seconds: float  # output of the motion-matching expansion
    base_gait_seconds: float  # base walking it expands from


SCALES = {
    "tiny": Scale(text_clips=60, music_clips=8, trajectory_seconds=120.0, base_gait_seconds=60.0),
    "demo": Scale(text_clips=1500, music_clips=200, trajectory_seconds=1200.0, base_gait_seconds=300.0),
    "full": Scale(text_clips=5000, music_clips=600, trajectory_seconds=7200.0, base_gait_seconds=1200.0),
}


def modality_rng(seed: int, modality: str) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, zlib.crc32(modality.encode())]))


PARTS = ("text", "music", "trajectory")


def synthesize(out: str | Path, scale: str = "demo", seed: int = 0, log=print, only: list[str] | None = None) -> Path:
    """UA-Net-mini at ``scale``: each part from its own random stream, so ``only`` leaves the
    parts it keeps byte-identical to the whole dataset's."""
    if scale not in SCALES:
        raise UniactInputError(f"unknown scale {scale!r}; choose one of {', '.join(SCALES)}")
    if unknown := sorted(set(only or ()) - set(PARTS)):
        raise UniactInputError(f"--only takes {', '.join(PARTS)}, got {', '.join(unknown)}")
    from uniact_ua_net_mini.music_dance import generate_music_samples
    from uniact_ua_net_mini.text_motions import generate_text_samples
    from uniact_ua_net_mini.trajectory_walks import generate_trajectory_samples

    spec = SCALES[scale]
    samples: list[Sample] = []
    for name, make in (
        ("text", lambda rng: generate_text_samples(rng, spec.text_clips)),
        ("music", lambda rng: generate_music_samples(rng, spec.music_clips)),
        ("trajectory", lambda rng: generate_trajectory_samples(rng, spec.trajectory_seconds, spec.base_gait_seconds)),
    ):
        if only and name not in only:
            continue
        started = time.perf_counter()
        made = make(modality_rng(seed, name))
        log(f"{name}: {len(made)} clips, {sum(s.motion.duration for s in made) / 3600:.2f} h "
            f"in {time.perf_counter() - started:.1f} s")  # fmt: skip
        samples += made
    info = {"name": "ua-net-mini", "scale": scale, **({"only": sorted(only)} if only else {})}
    return write_dataset(out, samples, info, seed)
