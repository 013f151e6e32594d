"""The music verifier: do the window's kinematic beats fall on the music's beats?"""

from __future__ import annotations

import math
import os
from typing import Any

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.verifier import Verifier, window_frames

#: Frames before the window that are read as context: the joint-speed smoothing (σ 83 ms, truncated
#: at 4σ by scipy) then sees the same frames around a beat as it does in the whole dance.
CONTEXT_S = 0.5


class MusicVerifier(Verifier):
    """The Beat Align Score of the window: its kinematic beats against the music's beats.

    Exactly the metric ``eval generation`` reports (:func:`uniact_core.evaluation.metrics.beat_align_score`,
    AIST++'s definition, σ 50 ms): the kinematic beats are the local minima of the smoothed joint
    speed (:func:`~uniact_core.evaluation.metrics.kinematic_beats`, found on the window and the
    0.5 s before it) that fall inside ``[t0, t1)``; the music beats are librosa's beat track of the
    whole piece (:func:`uniact_music.beats.music_beats`, cached per audio). The score is the mean
    over those kinematic beats of ``exp(-d² / 2σ²)``, d the distance to the nearest music beat:
    already in ``[0, 1]``, 1 when every kinematic beat lands on a music beat, about 0 when they all
    fall half a beat off, and 0 for a window in which the motion never slows to a pose (or when
    the tracker finds no beat in the music).

    A condition given as a path is read on every call; pass the ``(waveform, sr)`` pair the music
    tokenizer's ``load`` returns when scoring many windows."""

    modality = "music"
    description = "Beat Align Score of the window's kinematic beats against the music's librosa beats"

    def beats(self, condition: Any):
        """The music's beat times (s)."""
        from uniact_music.beats import music_beats
        from uniact_music.features import load_audio

        if isinstance(condition, (str, os.PathLike)):
            from uniact_music.features import SAMPLE_RATE

            audio, sr = load_audio(condition), SAMPLE_RATE
        elif isinstance(condition, tuple) and len(condition) == 2:
            audio, sr = condition
        else:
            raise UniactInputError(f"music condition must be an audio path or a (waveform, sample_rate) pair, got {type(condition).__name__}")
        return music_beats(audio, int(sr))

    def kinematic_beats(self, motion: MotionClip, t0: float, t1: float):
        """Kinematic beats (s, on the motion's clock) inside ``[t0, t1)``."""
        from uniact_core.evaluation.metrics import kinematic_beats

        a, b = window_frames(motion, t0, t1)
        start = max(0, a - math.ceil(CONTEXT_S * motion.fps))
        part = MotionClip(motion.dof_pos[start:b], motion.fps)
        k = kinematic_beats(part) + start / motion.fps
        return k[(k >= t0) & (k < t1)]

    def score(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> float:
        from uniact_core.evaluation.metrics import beat_align_score

        beats = self.beats(condition)
        if len(beats) == 0:
            return 0.0
        return beat_align_score(self.kinematic_beats(motion, t0, t1), beats)

    def describe(self) -> dict[str, Any]:
        from uniact_core.evaluation.metrics import BAS_SIGMA_S

        return {"sigma_s": BAS_SIGMA_S, "context_s": CONTEXT_S}
