"""Music tokens: 35-D features at 30 Hz, FSQ levels [8,8,8,12] = 6,144 codes, downsampled 2×.

Music is a condition only: the decoder exists to train the autoencoder, not for generation.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from uniact_fsq.tokenizer import FSQTokenizer

from uniact_core.atomic import atomic_path
from uniact_core.errors import UniactInputError
from uniact_core.paths import cache_root
from uniact_core.tokenizer import Instruction, MessageContext
from uniact_music.features import FEATURE_DIM, FPS, SAMPLE_RATE, load_audio, music_features

FEATURE_VERSION = 1  # bump when the feature recipe changes: old cache entries are then ignored


def cache_dir() -> Path:
    return cache_root() / "music_features"


def cached_features(path: Path, compute: Callable[[], np.ndarray]) -> np.ndarray:
    """Features of an audio file, cached by the file's content hash (librosa's beat tracking
    costs ~0.5 s per clip, and training reads every clip several times)."""
    if not path.is_file():
        raise UniactInputError(f"{path}: audio file not found")
    key = hashlib.sha256(path.read_bytes()).hexdigest()[:32]
    entry = cache_dir() / f"v{FEATURE_VERSION}-{key}.npy"
    if entry.is_file():
        try:
            return np.load(entry)
        except (OSError, ValueError):
            entry.unlink(missing_ok=True)  # a damaged entry is recomputed, never trusted
    features = compute()
    with atomic_path(entry) as tmp, open(tmp, "wb") as handle:
        np.save(handle, features)
    return features


class MusicTokenizer(FSQTokenizer):
    name = "music"
    order = 20
    evaluation_category = "music"  # UA-Net-mini's dances
    # the paper's Table 1, music rows: FID, Diversity, MM-Dist, R@1/2/3 %, root error, Genre, success %
    paper_table1: ClassVar[dict[str, tuple[float | None, ...]]] = {
        "Ours": (1.53, 4.34, 2.61, 53.13, 65.05, 69.82, None, 0.97, 87.4),
        "Ours (0.25× codes)": (1.74, 4.42, 2.79, 48.10, 61.92, 66.86, None, 0.88, 75.6),
        "Ours (2× downsamp.)": (1.58, 4.31, 2.84, 45.63, 58.99, 66.91, None, 0.80, 84.4),
        "BeyondMimic+MDM (best baseline)": (1.97, 4.66, 3.37, 17.91, 21.20, 26.59, None, 0.77, 57.1),
    }
    paper_table1_position = 2
    default_levels = (8, 8, 8, 12)
    feature_fps = FPS
    feature_dim = FEATURE_DIM

    def load(self, path: str | os.PathLike) -> tuple[np.ndarray, int]:
        return load_audio(path), SAMPLE_RATE

    def instruction(self) -> Instruction:
        return Instruction("music", "Audio file (WAV/FLAC/OGG/MP3); `uniact client` sends its bytes.")

    def from_message(self, value: Any, context: MessageContext) -> tuple[np.ndarray, int]:
        from uniact_music.instruction import from_message

        return from_message(self, value, context)

    def features(self, raw: Any) -> np.ndarray:
        if isinstance(raw, (str, os.PathLike)):
            return cached_features(Path(raw), lambda: music_features(*self.load(raw)))
        if isinstance(raw, tuple) and len(raw) == 2:
            return music_features(raw[0], int(raw[1]))
        raise UniactInputError(f"music input must be an audio path or a (waveform, sample_rate) pair, got {type(raw).__name__}")

    def training_clips(self, dataset, split: str) -> list:
        return dataset.select(modality="music", split=split)

    def dataset_inputs(self, dataset, record) -> list:
        return [dataset.audio_path(record)] if record.audio else []

    def clip_scores(self, raw: Any, motion: Any) -> dict[str, float]:
        """Beat Align Score of a dance for this music, and its half-beat-shifted control."""
        from uniact_music.beats import beat_scores

        audio, sr = self.load(raw) if isinstance(raw, (str, os.PathLike)) else raw
        return beat_scores(audio, int(sr), motion)

    def retrieval_key(self, dataset, record) -> np.ndarray:
        """Mean librosa features: finer than a histogram of 6,144 codes over a few seconds."""
        return self.features(dataset.audio_path(record)).mean(axis=0)
