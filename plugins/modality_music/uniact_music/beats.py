"""Music beats for the Beat Align Score (AIST++ / Bailando protocol).

Bailando reads the music beats from the beat column of the AIST++ music features, which is
librosa's dynamic-programming beat tracker; here the same tracker runs on the same onset
envelope as :func:`uniact_music.features.music_features` (15,360 Hz, hop 512, tempo prior from
``librosa.feature.tempo``, tightness 100), and the beats come back in seconds rather than as a
30 Hz one-hot, so a motion at any frame rate can be scored against them.
"""

from __future__ import annotations

import hashlib
from typing import Any

import numpy as np

from uniact_music.features import HOP, SAMPLE_RATE, check_audio

_CACHE: dict[str, np.ndarray] = {}  # one beat track per audio content: eval scores every row against it


def music_beats(audio: np.ndarray, sr: int = SAMPLE_RATE) -> np.ndarray:
    """Beat times (s) of a waveform, by librosa's beat tracker."""
    import librosa

    audio = check_audio(audio, sr)
    key = hashlib.sha256(audio.tobytes()).hexdigest()
    if key not in _CACHE:
        envelope = librosa.onset.onset_strength(y=audio, sr=SAMPLE_RATE, hop_length=HOP)
        start_bpm = float(librosa.feature.tempo(onset_envelope=envelope, sr=SAMPLE_RATE, hop_length=HOP)[0])
        _, beats = librosa.beat.beat_track(onset_envelope=envelope, sr=SAMPLE_RATE, hop_length=HOP,
                                           start_bpm=start_bpm, tightness=100, units="time")  # fmt: skip
        _CACHE[key] = np.asarray(beats, dtype=np.float64)
    return _CACHE[key]


def beat_scores(audio: np.ndarray, sr: int, motion: Any) -> dict[str, float]:
    """``bas`` of a dance against its music and ``bas_half_beat`` of the same dance half a beat late
    (:func:`uniact_core.evaluation.metrics.beat_align_scores`); ``{}`` when the tracker finds no beat."""
    from uniact_core.evaluation.metrics import beat_align_scores

    beats = music_beats(audio, sr)
    if len(beats) == 0:
        return {}
    return beat_align_scores(motion, beats)
