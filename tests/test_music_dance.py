"""Procedural music-dance clips: synthesized audio in five genres and beat-locked G1 dances."""

import sys
from pathlib import Path

import numpy as np
import pytest
from uniact_ua_net_mini.music_dance import GENRE_NAMES, GENRES, SAMPLE_RATE, generate_music_samples, synthesize_clip

from uniact_core.robot import g1

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "plugins" / "modality_music"))

SHORT = (10.0, 10.5)


@pytest.fixture(scope="module")
def batch():
    return generate_music_samples(np.random.default_rng(0), 30, duration_range=SHORT)


def test_genre_table():
    assert len(GENRES) >= 5
    for genre in GENRES.values():
        assert len(genre.moves) >= 4
        assert genre.tempo[0] < genre.tempo[1]
        assert genre.meter in (3, 4)
    assert GENRES["waltz"].meter == 3


def test_batch_covers_genres_and_labels(batch):
    genres = {s.labels["genre"] for s in batch}
    assert len(genres) >= 5
    assert len({s.group for s in batch}) == len(batch)
    for s in batch:
        spec = GENRES[s.labels["genre"]]
        assert s.modality == "music" and s.audio_sr == SAMPLE_RATE
        assert spec.tempo[0] <= s.labels["tempo"] <= spec.tempo[1]
        assert s.labels["meter"] == spec.meter
        assert SHORT[0] - 0.05 <= s.motion.duration <= SHORT[1] + 0.05
        assert s.motion.fps == 30.0
        assert abs(len(s.audio) / SAMPLE_RATE - s.motion.duration) < 1e-6
        assert s.texts and spec.display in s.texts[0]
        audio = s.audio
        assert audio.dtype == np.float32 and audio.ndim == 1
        assert np.isfinite(audio).all() and np.abs(audio).max() <= 1.0
        assert 0.7 <= np.abs(audio).max() <= 0.85
        assert np.sqrt(np.mean(audio**2)) > 0.02  # not silent
        beats = np.asarray(s.labels["beats"])
        assert np.allclose(np.diff(beats), 60.0 / s.labels["tempo"], atol=1e-3)


def test_deterministic():
    a = generate_music_samples(np.random.default_rng(7), 3, duration_range=SHORT)
    b = generate_music_samples(np.random.default_rng(7), 3, duration_range=SHORT)
    for x, y in zip(a, b):
        assert x.labels == y.labels and x.group == y.group
        assert np.array_equal(x.audio, y.audio)
        assert np.array_equal(x.motion.dof_pos, y.motion.dof_pos)
    c = generate_music_samples(np.random.default_rng(8), 3, duration_range=SHORT)
    assert not np.array_equal(a[0].motion.dof_pos, c[0].motion.dof_pos) or a[0].labels != c[0].labels


def test_default_durations():
    samples = generate_music_samples(np.random.default_rng(1), 5)
    for s in samples:
        assert 10.0 - 0.05 <= s.motion.duration <= 30.0 + 0.05


def test_motion_limits_speed_and_rest_pose(batch):
    robot = g1()
    for s in batch:
        q = s.motion.dof_pos
        assert (q >= robot.lower - 1e-5).all() and (q <= robot.upper + 1e-5).all()
        assert np.abs(s.motion.dof_vel()).max() <= 10.0
        assert np.abs(q[0] - robot.default_pos).max() < 0.05
        assert np.abs(q[-1] - robot.default_pos).max() < 0.05
        assert np.abs(q - robot.default_pos).max() > 0.2  # it does dance


def test_feet_symmetric_plie_keeps_foot_flat(batch):
    # every leg keyframe bends hip_pitch/knee/ankle_pitch as (-a, 2a, -a): foot pitch is unchanged
    robot = g1()
    for side in ("left", "right"):
        idx = [robot.index(f"{side}_{j}_joint") for j in ("hip_pitch", "knee", "ankle_pitch")]
        for s in batch:
            if s.labels["genre"] == "jazz":
                continue  # the jazz kick lifts a leg forward on purpose
            d = s.motion.dof_pos[:, idx] - robot.default_pos[idx]
            assert np.abs(d.sum(axis=1)).max() < 1e-4


def _speed_minima(q: np.ndarray, fps: float) -> np.ndarray:
    speed = np.abs(np.diff(q, axis=0)).sum(axis=1) * fps  # at frame midpoints
    i = np.arange(1, len(speed) - 1)
    is_min = (speed[i] < speed[i - 1]) & (speed[i] <= speed[i + 1])
    return (i[is_min] + 0.5) / fps


def test_dance_is_phase_locked_to_beats(batch):
    frame = 1.0 / 30.0
    hits, total, boundary_hits, boundaries = 0, 0, 0, 0
    down, other = [], []
    robot = g1()
    for s in batch:
        beats = np.asarray(s.labels["beats"])
        duration = s.motion.duration
        # move boundaries fall on beats
        starts = np.asarray([m[1] for m in s.labels["moves"]])
        boundary_hits += int((np.abs(starts[:, None] - beats[None]).min(axis=1) <= frame).sum())
        boundaries += len(starts)
        assert {m[2] for m in s.labels["moves"]} <= {1, 2, 3, 4, 6, 8}
        # kinematic beats (joint-speed minima) sit on the music beats
        minima = _speed_minima(s.motion.dof_pos, s.motion.fps)
        inner = beats[(beats > 0.8) & (beats < duration - 0.8)]
        hits += int((np.abs(inner[:, None] - minima[None]).min(axis=1) <= frame + 1e-6).sum())
        total += len(inner)
        # accents: poses on downbeats are larger than on the other beats
        meter = s.labels["meter"]
        for k, b in enumerate(beats):
            if 1.0 < b < duration - 1.0:
                dev = np.abs(s.motion.dof_pos[round(b * 30)] - robot.default_pos).sum()
                (down if k % meter == 0 else other).append(dev)
    assert boundary_hits / boundaries >= 0.9
    assert hits / total >= 0.9
    assert np.mean(down) > np.mean(other)


@pytest.mark.parametrize("genre", GENRE_NAMES)
def test_librosa_recovers_tempo(genre):
    from uniact_music.features import music_features

    rng = np.random.default_rng(11)
    for _ in range(2):
        s = synthesize_clip(rng, genre, 10.0)
        beats = np.flatnonzero(music_features(s.audio, s.audio_sr)[:, 34]) / 30.0
        spacing = float(np.median(np.diff(beats)))
        period = 60.0 / s.labels["tempo"]
        error = min(abs(spacing / (period * m) - 1.0) for m in (0.5, 1.0, 2.0))
        assert error < 0.1, (genre, s.labels["tempo"], 60.0 / spacing)
