"""`uniact data music`'s pieces on small recordings made here (numpy → soundfile OGG/WAV): stems are
mixed, songs cut and split by song, the dataset is written with the music features and trains the
music tokenizer through `uniact train tokenizer music`. No network, no Debian download."""

import json

import numpy as np
import pytest
import soundfile
from conftest import run_cli
from uniact_music.features import SAMPLE_RATE
from uniact_music.real_music import (
    PACKAGES,
    Package,
    Song,
    cut_clips,
    decode_song,
    fetch,
    song_splits,
    write_music_dataset,
)

from uniact_core.dataset import Dataset
from uniact_core.errors import UniactInputError

SR = 44_100


def band(seconds, bpm, sr=SR, seed=0):
    """Two stems of one song: a drum-like click on every beat over a bass note, and a 'guitar' chord
    that changes every bar, as stereo float32 (frames, 2)."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * sr)) / sr
    drums = 0.05 * np.sin(2 * np.pi * 110 * t)
    for beat in np.arange(0, seconds, 60.0 / bpm):
        i = int(beat * sr)
        n = min(int(0.04 * sr), len(t) - i)
        drums[i : i + n] += 0.6 * np.exp(-np.arange(n) / (0.008 * sr)) * rng.uniform(-1, 1, n)
    bar = (t // (4 * 60.0 / bpm)).astype(int)
    roots = np.array([220.0, 196.0, 247.0, 262.0])[bar % 4]
    guitar = 0.15 * (np.sin(2 * np.pi * roots * t) + np.sin(2 * np.pi * 1.5 * roots * t))
    stereo = lambda x: np.stack([x, 0.9 * x], axis=1).astype(np.float32)
    return stereo(drums), stereo(guitar)


def write_song(folder, seconds, bpm, seed, lead_silence=0.0):
    """``song.ogg`` + ``guitar.ogg`` as Frets on Fire lays them out; silence before the music."""
    folder.mkdir(parents=True)
    drums, guitar = band(seconds, bpm, seed=seed)
    pad = np.zeros((int(lead_silence * SR), 2), dtype=np.float32)
    soundfile.write(folder / "song.ogg", np.concatenate([pad, drums]), SR, format="OGG", subtype="VORBIS")
    soundfile.write(folder / "guitar.ogg", np.concatenate([pad, guitar]), SR, format="OGG", subtype="VORBIS")


def test_stems_are_mixed_at_the_feature_rate(tmp_path):
    write_song(tmp_path / "a", 6.0, 120, seed=0)
    mix = decode_song([tmp_path / "a" / "song.ogg", tmp_path / "a" / "guitar.ogg"])
    assert mix.dtype == np.float32 and abs(len(mix) / SAMPLE_RATE - 6.0) < 0.01
    import librosa

    drums = librosa.load(tmp_path / "a" / "song.ogg", sr=SAMPLE_RATE)[0]
    guitar = librosa.load(tmp_path / "a" / "guitar.ogg", sr=SAMPLE_RATE)[0]
    np.testing.assert_allclose(mix, drums + guitar, atol=1e-5)  # the sum, not one stem
    loud = tmp_path / "loud.wav"
    soundfile.write(loud, np.full((SR, 2), 0.8, dtype=np.float32), SR)
    assert np.abs(decode_song([loud, loud])).max() <= 0.999  # a clipping sum is scaled, not clipped
    (tmp_path / "broken.ogg").write_bytes(b"OggS not really")
    with pytest.raises(UniactInputError, match="cannot decode audio"):
        decode_song([tmp_path / "broken.ogg"])


def test_songs_are_cut_after_their_silence_and_a_short_tail_joins_the_last_clip(tmp_path):
    write_song(tmp_path / "a", 23.0, 100, seed=1, lead_silence=3.0)
    mix = decode_song([tmp_path / "a" / "song.ogg", tmp_path / "a" / "guitar.ogg"])
    clips = cut_clips(mix, SAMPLE_RATE, clip_seconds=10.0, min_seconds=5.0)
    starts = [s for s, _ in clips]
    lengths = [len(c) / SAMPLE_RATE for _, c in clips]
    assert len(clips) == 2  # 23 s of music: 10 s + 13 s (a 3 s tail is no clip of its own)
    assert starts[0] == pytest.approx(3.0, abs=0.1)  # the leading silence is trimmed
    assert lengths[0] == pytest.approx(10.0) and lengths[1] == pytest.approx(13.0, abs=0.1)
    assert starts[1] == pytest.approx(starts[0] + 10.0)
    assert cut_clips(np.zeros(SAMPLE_RATE * 30, dtype=np.float32)) == []  # silence gives nothing
    assert cut_clips(mix[: SAMPLE_RATE * 2]) == []  # shorter than one clip's minimum
    with pytest.raises(UniactInputError, match="below"):
        cut_clips(mix, clip_seconds=2.0)


def test_split_is_by_song_and_holds_out_songs_of_every_package():
    splits = song_splits(PACKAGES, seed=0)
    assert splits == song_splits(PACKAGES, seed=0)  # seeded
    assert set(splits) == {s.key for p in PACKAGES for s in p.songs}  # every song once
    for entry in PACKAGES:
        held = [s.key for s in entry.songs if splits[s.key] == "test"]
        assert 1 <= len(held) < len(entry.songs), entry.name
    assert song_splits(PACKAGES, seed=1) != splits


def test_fetch_without_apt_get_is_a_one_line_error(tmp_path, monkeypatch):
    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    with pytest.raises(UniactInputError, match="apt-get is not available"):
        fetch(PACKAGES[0], say=lambda _: None)


def test_dataset_is_written_split_by_song_and_trains_the_music_tokenizer(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("UNIACT_CACHE", str(cache))
    root = tmp_path / "pkg"
    songs = []
    for i, (seconds, bpm) in enumerate([(12.0, 120), (11.0, 96), (12.0, 140)]):
        write_song(root / f"s{i}", seconds, bpm, seed=i)
        songs.append(Song(f"band/s{i}", f"Song {i}", "Band", (f"s{i}/song.ogg", f"s{i}/guitar.ogg"), seconds))
    entry = Package("band-songs", "1", "band", "CC BY-SA 3.0 (test band)", True, tuple(songs))
    out = write_music_dataset(tmp_path / "real", [entry], {"band-songs": root}, seed=0, clip_seconds=5.0, say=lambda _: None)

    dataset = Dataset(out)
    clips = dataset.select(modality="music")
    assert len(clips) == 2 + 2 + 2  # 12 s → 5 + 7, 11 s → 5 + 6
    by_song = {}
    for record in clips:
        by_song.setdefault(record.group, set()).add(record.split)
        assert record.motion is None and record.labels["licence"] == "CC BY-SA 3.0 (test band)"
        assert record.labels["source"] == "band-songs" and record.frames == pytest.approx(record.duration * 30, abs=1)
        assert info_ok(soundfile.info(dataset.audio_path(record)))
        assert record.labels["beats"] and 80 < record.labels["tempo"] < 160
    assert all(len(s) == 1 for s in by_song.values())  # one song, one side of the split
    assert sorted(s.pop() for s in by_song.values()) == ["test", "train", "train"]
    with pytest.raises(UniactInputError, match="no motion"):
        dataset.motion(clips[0])
    assert len(list((cache / "music_features").iterdir())) == len(clips)  # features computed and cached
    index = json.loads((out / "index.json").read_text())
    assert index["packages"][0]["licence"] == "CC BY-SA 3.0 (test band)" and index["feature_version"] >= 1

    # A second, paired dataset (music + a standing G1, as UA-Net-mini lays it out), mixed by --share.
    from uniact_core.dataset.format import Sample, write_dataset
    from uniact_core.motion import MotionClip
    from uniact_core.robot import g1

    drums, guitar = band(6.0, 110, seed=9)
    stance = MotionClip(np.repeat(g1().default_pos[None], 180, axis=0).astype(np.float32), 30.0)
    paired = [Sample("music", f"g{i}", stance, audio=(drums + guitar).mean(axis=1) * (1 + i), audio_sr=SR) for i in range(2)]
    mini = write_dataset(tmp_path / "mini", paired, {"name": "mini", "scale": "test"}, seed=0,
                         splits={"music:g0": "train", "music:g1": "test"})  # fmt: skip
    tok = tmp_path / "tok"
    result = run_cli("train", "tokenizer", "music", "--data", str(out), "--data", str(mini), "--share", "0.5", "--share", "0.5",
                     "--out", str(tok), "--steps", "4", "--hidden", "16", "--levels", "4,4,3", "--batch-size", "4",
                     "--window", "32", env={"UNIACT_CACHE": str(cache)})  # fmt: skip
    assert result.returncode == 0, result.stderr
    trained = json.loads((tok / "config.json").read_text())["trained"]
    assert trained["train_clips"] == 4 + 1 and trained["val_clips"] == 2 + 1 and trained["share"] == [0.5, 0.5]
    from uniact_music import MusicTokenizer

    codes = MusicTokenizer(tok).encode(dataset.audio_path(clips[0]))
    assert len(codes) == pytest.approx(clips[0].frames / 2, abs=1) and codes.max() < 48


def info_ok(info) -> bool:
    return info.samplerate == SAMPLE_RATE and info.channels == 1 and info.subtype == "PCM_16"


def test_cli_lists_sources_offline_and_refuses_bad_input_in_one_line(tmp_path):
    env = {"UNIACT_CACHE": str(tmp_path / "cache")}
    listed = run_cli("data", "music", "--list", env=env)
    assert listed.returncode == 0, listed.stderr
    for word in ("fretsonfire-songs-muldjord", "fretsonfire-songs-sectoid", "singularity-music", "CC BY-SA 3.0", "MIT", "test"):
        assert word in listed.stdout
    for args, message in ((["--packages", "nope", "--out", str(tmp_path / "x")], "unknown music package"),
                          ([], "--out"), (["--out", str(tmp_path / "x"), "--clip-seconds", "1"], "clip-seconds")):  # fmt: skip
        result = run_cli("data", "music", *args, env=env)
        assert result.returncode == 2 and message in result.stderr and len(result.stderr.strip().splitlines()) == 1, result.stderr
