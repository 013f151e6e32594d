"""Music features at 30 Hz, the AIST++ / EDGE recipe (paper §3.2).

Sample rate 15,360 Hz and hop 512 give exactly 30 frames per second. Per frame, 35 values:
onset-strength envelope (1), MFCC (20), chroma CENS (12), onset-peak one-hot (1), beat one-hot (1).
"""

from __future__ import annotations

import os
import re
import warnings
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactInputError

SAMPLE_RATE = 15_360
HOP = 512
FPS = SAMPLE_RATE / HOP  # 30.0
FEATURE_DIM = 35
MIN_SECONDS = 1.0
MAX_SECONDS = 600.0
SILENCE_RMS = 1e-4

# librosa warns on its way from libsndfile to audioread, and that audioread is deprecated: a file
# neither decodes is reported once, in load_audio's error, not after those warnings. Filters, not
# warnings.catch_warnings, which is not thread-safe (server sessions load audio in their threads).
warnings.filterwarnings("ignore", message="PySoundFile failed. Trying audioread instead", category=UserWarning)
warnings.filterwarnings("ignore", message=r"librosa\.core\.audio\.__audioread_load", category=FutureWarning)


def decode_error(exc: BaseException) -> str:
    """Why a decoder refused some audio, in words: libsndfile's own reason without the object it
    was handed (``<_io.BytesIO object at 0x7f...>``, a heap address), or the exception's name."""
    reason = getattr(exc, "error_string", None) or str(exc)
    reason = re.sub(r"<[^<>]* at 0x[0-9a-fA-F]+>", "the audio", reason).strip()
    if type(exc).__name__ == "NoBackendError":  # audioread's: no decoder it knows takes these bytes
        return "no installed decoder reads it (libsndfile takes WAV, FLAC, OGG)"
    return reason or type(exc).__name__


def load_audio(path: str | os.PathLike, max_seconds: float = MAX_SECONDS) -> np.ndarray:
    """Read any format libsndfile or audioread can, as mono float32 at 15,360 Hz."""
    import librosa

    path = Path(path)
    if not path.is_file():
        raise UniactInputError(f"{path}: audio file not found")
    try:
        audio, _ = librosa.load(path, sr=SAMPLE_RATE, mono=True, duration=max_seconds + 1.0)
    except Exception as exc:  # soundfile and audioread raise a zoo of types for broken files
        raise UniactInputError(f"{path}: cannot decode audio: {decode_error(exc)}") from exc
    return audio


def check_audio(audio: np.ndarray, sr: int, max_seconds: float = MAX_SECONDS) -> np.ndarray:
    """Validate a waveform and bring it to mono 15,360 Hz."""
    import librosa

    audio = np.asarray(audio, dtype=np.float32)
    if audio.ndim == 2:
        audio = audio.mean(axis=0 if audio.shape[0] <= 8 else 1)
    if audio.ndim != 1:
        raise UniactInputError(f"audio must be mono [N] or [channels, N], got {list(audio.shape)}")
    if not np.isfinite(audio).all():
        raise UniactInputError("audio contains NaN or infinite samples")
    seconds = len(audio) / sr
    if seconds < MIN_SECONDS:
        raise UniactInputError(f"audio is {seconds:.2f} s long; at least {MIN_SECONDS:.0f} s is needed")
    if seconds > max_seconds:
        raise UniactInputError(f"audio is {seconds:.0f} s long; the limit is {max_seconds:.0f} s")
    if float(np.sqrt(np.mean(audio**2))) < SILENCE_RMS:
        raise UniactInputError("audio is silent")
    if sr != SAMPLE_RATE:
        audio = librosa.resample(audio, orig_sr=sr, target_sr=SAMPLE_RATE)
    return audio


def music_features(audio: np.ndarray, sr: int = SAMPLE_RATE) -> np.ndarray:
    """``[T, 35]`` float32 features at 30 Hz."""
    import librosa

    audio = check_audio(audio, sr)
    envelope = librosa.onset.onset_strength(y=audio, sr=SAMPLE_RATE, hop_length=HOP)
    mfcc = librosa.feature.mfcc(y=audio, sr=SAMPLE_RATE, n_mfcc=20, hop_length=HOP).T
    chroma = librosa.feature.chroma_cens(y=audio, sr=SAMPLE_RATE, hop_length=HOP, n_chroma=12).T
    frames = min(len(envelope), len(mfcc), len(chroma))
    peaks = librosa.onset.onset_detect(onset_envelope=envelope, sr=SAMPLE_RATE, hop_length=HOP)
    start_bpm = float(librosa.feature.tempo(onset_envelope=envelope, sr=SAMPLE_RATE, hop_length=HOP)[0])
    _, beats = librosa.beat.beat_track(
        onset_envelope=envelope, sr=SAMPLE_RATE, hop_length=HOP, start_bpm=start_bpm, tightness=100
    )
    peak_onehot = np.zeros(frames, dtype=np.float32)
    beat_onehot = np.zeros(frames, dtype=np.float32)
    peak_onehot[peaks[peaks < frames]] = 1.0
    beat_onehot[beats[beats < frames]] = 1.0
    features = np.concatenate(
        [envelope[:frames, None], mfcc[:frames], chroma[:frames], peak_onehot[:, None], beat_onehot[:, None]], axis=1
    )
    return features.astype(np.float32)
