"""Music tokens: 35-D features at 30 Hz, FSQ levels [8,8,8,12] = 6,144 codes, downsampled 2×.

Music is a condition only: the decoder exists to train the autoencoder, not for generation.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.fsq_tokenizer import FSQTokenizer
from uniact_music.features import FEATURE_DIM, FPS, load_audio, music_features, SAMPLE_RATE


class MusicTokenizer(FSQTokenizer):
    name = "music"
    order = 20
    default_levels = (8, 8, 8, 12)
    feature_fps = FPS
    feature_dim = FEATURE_DIM

    def load(self, path: str | os.PathLike) -> tuple[np.ndarray, int]:
        return load_audio(path), SAMPLE_RATE

    def features(self, raw: Any) -> np.ndarray:
        if isinstance(raw, (str, os.PathLike)):
            raw = self.load(raw)
        if isinstance(raw, tuple) and len(raw) == 2:
            return music_features(raw[0], int(raw[1]))
        raise UniactInputError(f"music input must be an audio path or a (waveform, sample_rate) pair, got {type(raw).__name__}")

    def training_clips(self, dataset, split: str) -> list:
        return dataset.select(modality="music", split=split)

    def clip_features(self, dataset, record) -> np.ndarray:
        return self.features(dataset.audio_path(record))

    def dataset_inputs(self, dataset, record) -> list:
        return [dataset.audio_path(record)] if record.audio else []
