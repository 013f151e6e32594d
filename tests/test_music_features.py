import numpy as np
import pytest
import soundfile
from uniact_music import MusicTokenizer, music_features
from uniact_music.features import SAMPLE_RATE

from uniact_core.errors import MissingCheckpointError, UniactInputError


def click_track(seconds=8.0, bpm=120.0, sr=22_050):
    """A synthetic beat: decaying 1 kHz clicks on every beat over a quiet chord."""
    t = np.arange(int(seconds * sr)) / sr
    audio = 0.05 * (np.sin(2 * np.pi * 220 * t) + np.sin(2 * np.pi * 277 * t))
    for beat in np.arange(0, seconds, 60.0 / bpm):
        i = int(beat * sr)
        n = min(int(0.05 * sr), len(t) - i)
        audio[i : i + n] += 0.8 * np.exp(-np.arange(n) / (0.01 * sr)) * np.sin(2 * np.pi * 1000 * t[:n])
    return audio.astype(np.float32), sr


def test_features_shape_rate_and_beats():
    audio, sr = click_track()
    features = music_features(audio, sr)
    assert features.shape[1] == 35
    assert abs(len(features) - 8.0 * 30) <= 2  # 30 Hz
    beats = features[:, 34]
    peaks = features[:, 33]
    assert set(np.unique(beats)) <= {0.0, 1.0} and set(np.unique(peaks)) <= {0.0, 1.0}
    # 120 BPM for 8 s is 16 beats; the beat tracker finds (almost) all of them, spaced 0.5 s.
    beat_frames = np.flatnonzero(beats)
    assert 13 <= len(beat_frames) <= 17
    assert np.median(np.diff(beat_frames)) == pytest.approx(15, abs=1)


def test_file_formats_and_resampling(tmp_path):
    audio, sr = click_track(seconds=3.0)
    soundfile.write(tmp_path / "a.wav", audio, sr)
    soundfile.write(tmp_path / "a.flac", audio, sr)
    tok = MusicTokenizer(checkpoint=tmp_path / "none")
    wav = tok.features(tmp_path / "a.wav")
    flac = tok.features(tmp_path / "a.flac")
    assert wav.shape == flac.shape and wav.shape[1] == 35
    np.testing.assert_array_equal(wav[:, 33:], flac[:, 33:])  # same beats and onsets
    assert np.corrcoef(wav[:, 1:21].ravel(), flac[:, 1:21].ravel())[0, 1] > 0.999
    direct = tok.features((audio, sr))
    assert direct.shape == wav.shape
    assert tok.load(tmp_path / "a.wav")[1] == SAMPLE_RATE


def test_bad_audio(tmp_path):
    with pytest.raises(UniactInputError, match="silent"):
        music_features(np.zeros(SAMPLE_RATE * 3, dtype=np.float32))
    with pytest.raises(UniactInputError, match="at least 1 s"):
        music_features(np.ones(100, dtype=np.float32))
    with pytest.raises(UniactInputError, match="NaN"):
        music_features(np.full(SAMPLE_RATE * 2, np.nan, dtype=np.float32))
    (tmp_path / "broken.wav").write_bytes(b"RIFF\x00\x00\x00\x00WAVEjunkjunk")
    with pytest.raises(UniactInputError, match="cannot decode audio"):
        MusicTokenizer(checkpoint=tmp_path).features(tmp_path / "broken.wav")


def test_encode_without_checkpoint_names_the_training_command(tmp_path):
    tok = MusicTokenizer(checkpoint=tmp_path / "missing")
    assert tok.codebook_size == 6144 and tok.token_rate == 15.0
    with pytest.raises(MissingCheckpointError, match="uniact train tokenizer music"):
        tok.encode(click_track(seconds=2.0))


def test_feature_cache_is_keyed_by_content(tmp_path, monkeypatch):
    from uniact_music import tokenizer as music_tokenizer

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path / "cache"))
    audio, sr = click_track(seconds=2.0)
    soundfile.write(tmp_path / "a.wav", audio, sr)
    tok = MusicTokenizer(checkpoint=tmp_path / "none")
    first = tok.features(tmp_path / "a.wav")
    entries = list((tmp_path / "cache" / "music_features").iterdir())
    assert len(entries) == 1
    np.testing.assert_array_equal(tok.features(tmp_path / "a.wav"), first)  # served from the cache
    entries[0].write_bytes(b"garbage")  # a damaged entry is recomputed
    np.testing.assert_array_equal(tok.features(tmp_path / "a.wav"), first)
    soundfile.write(tmp_path / "a.wav", audio[::-1].copy(), sr)  # new content, new key
    tok.features(tmp_path / "a.wav")
    assert len(list((tmp_path / "cache" / "music_features").iterdir())) == 2
    assert music_tokenizer.FEATURE_VERSION >= 1
