"""Beat Align Score, turn correlation and bootstrap intervals: real computations that can fail."""

import numpy as np
import pytest

from uniact_core.evaluation import metrics
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

FPS = 30.0


def beat_dance(beats: np.ndarray, seconds: float, lag: float = 0.0) -> MotionClip:
    """Both arms swing between two poses; they stand still (speed minimum) exactly at ``beats + lag``.

    The swing angle is a cosine of the beat phase, so its speed |sin| vanishes on every beat."""
    spec = g1()
    t = np.arange(round(seconds * FPS)) / FPS
    phase = np.interp(t - lag, beats, np.arange(len(beats)), left=np.nan, right=np.nan)
    period = float(np.median(np.diff(beats)))
    phase = np.where(np.isnan(phase), (t - lag - beats[0]) / period, phase)
    swing = 0.6 * np.cos(np.pi * phase)
    dof = np.tile(spec.default_pos, (len(t), 1))
    for side in ("left", "right"):
        dof[:, spec.index(f"{side}_shoulder_pitch_joint")] += swing
        dof[:, spec.index(f"{side}_elbow_joint")] += 0.5 * swing
    return MotionClip(dof, FPS)


# beats half a frame off the 30 fps grid (7.5 + 18 k frames): a speed sample (the motion between
# two frames) sits exactly on each
BEATS = 0.25 + 0.6 * np.arange(14)


def test_kinematic_beats_are_the_speed_minima():
    found = metrics.kinematic_beats(beat_dance(BEATS, 8.0))
    inside = BEATS[(BEATS > 0.2) & (BEATS < 7.8)]
    assert len(found) == pytest.approx(len(inside), abs=1)
    assert np.abs(found[:, None] - inside[None]).min(axis=1).max() < 1.0 / FPS


def test_bas_is_near_one_on_the_beat_and_drops_when_shifted():
    on = metrics.beat_align_scores(beat_dance(BEATS, 8.0), BEATS)
    assert on["bas"] > 0.9
    assert on["bas_half_beat"] < 0.05  # the same dance delayed by half a beat (0.3 s, 6 σ)
    late = metrics.beat_align_scores(beat_dance(BEATS, 8.0, lag=0.1), BEATS)
    assert 0.05 < late["bas"] < 0.3  # 100 ms late: exp(-0.1² / 2·0.05²) = 0.135
    assert metrics.beat_align_score([], BEATS) == 0.0  # no kinematic beat: nothing aligned
    with pytest.raises(ValueError):
        metrics.beat_align_score([1.0], [])


def test_music_plugin_scores_a_dance_against_librosa_beats_of_real_audio():
    """A 120 bpm click track through the music tokenizer's clip_scores hook (librosa's beat tracker)."""
    from uniact_music.features import SAMPLE_RATE
    from uniact_music.tokenizer import MusicTokenizer

    rng = np.random.default_rng(0)
    seconds, clicks = 10.0, 0.5 + 0.5 * np.arange(19)
    audio = 0.01 * rng.standard_normal(int(seconds * SAMPLE_RATE)).astype(np.float32)
    burst = np.exp(-np.arange(600) / 80.0) * rng.standard_normal(600)
    for c in clicks:
        i = int(c * SAMPLE_RATE)
        audio[i : i + 600] += 0.8 * burst.astype(np.float32)
    tokenizer = MusicTokenizer()
    from uniact_music.beats import music_beats

    beats = music_beats(audio, SAMPLE_RATE)
    assert len(beats) >= 12 and np.median(np.diff(beats)) == pytest.approx(0.5, abs=0.03)
    on = tokenizer.clip_scores((audio, SAMPLE_RATE), beat_dance(beats, seconds))
    off = tokenizer.clip_scores((audio, SAMPLE_RATE), beat_dance(beats, seconds, lag=0.25))
    assert on["bas"] > 0.8 and off["bas"] < 0.2
    assert on["bas_half_beat"] < 0.2 < off["bas_half_beat"]  # shifting the off-beat dance brings it back


def test_net_heading_change_of_arcs_and_turn_correlation():
    def arc(turn: float, radius: float = 2.0, n: int = 300) -> np.ndarray:
        """A 10 s walk turning steadily by ``turn`` (rad, + = left) along a circle."""
        a = np.linspace(0.0, abs(turn), n)
        return np.stack([radius * np.sin(a), np.sign(turn) * radius * (1 - np.cos(a))], axis=1)

    # the direction of a 1 s window is the tangent at its middle: the turn from 0.5 s to 9.5 s = 90 %
    assert np.degrees(metrics.net_heading_change(arc(np.pi / 2), FPS)) == pytest.approx(81, abs=1)
    assert np.degrees(metrics.net_heading_change(arc(-np.pi), FPS)) == pytest.approx(-162, abs=1)
    # turns beyond ±180° are unwrapped, not folded back
    assert np.degrees(metrics.net_heading_change(arc(1.5 * np.pi, radius=1.0), FPS)) == pytest.approx(243, abs=1)
    # standing still has no direction of travel
    assert metrics.net_heading_change(np.zeros((100, 2)), FPS) == 0.0
    turns = np.radians([-150, -60, 0, 30, 120])
    assert metrics.pearson(turns, turns) == pytest.approx(1.0)
    assert metrics.pearson(turns, -turns) == pytest.approx(-1.0)
    assert abs(metrics.pearson(turns, np.array([1.0, -1.0, 1.0, -1.0, 1.0]))) < 0.5
    assert np.isnan(metrics.pearson(turns, np.ones(5)))


def test_bootstrap_interval_covers_the_mean_and_shrinks_with_more_clips():
    rng = np.random.default_rng(1)
    small = metrics.bootstrap_mean(rng.normal(1.0, 1.0, 20), seed=0)
    large = metrics.bootstrap_mean(rng.normal(1.0, 1.0, 500), seed=0)
    assert abs(small.mean - 1.0) < 2.5 * small.interval
    assert large.interval < small.interval / 3  # ~1/sqrt(25) of it
    assert large.interval == pytest.approx(1.96 / np.sqrt(500), rel=0.25)  # the normal-theory width
    same = metrics.bootstrap_mean([0.5] * 10, seed=0)
    assert same.mean == 0.5 and same.interval == 0.0


def test_path_scores_on_ground_truth_walks_and_mismatched_ones(tmp_path):
    """Ground-truth walks measured by foot odometry turn with their targets; the same walks paired
    with other targets do not."""
    from uniact_ua_net_mini.synth import synthesize

    from uniact_core.dataset import Dataset
    from uniact_core.evaluation.generation import Case, path_scores
    from uniact_core.rotations import yaw_of

    data = Dataset(synthesize(tmp_path / "d", "tiny", seed=0, log=lambda *_: None))
    cases, motions = [], []
    for record in data.select("trajectory"):
        clip = data.motion(record)
        cases.append(Case(record, clip, target_path=clip.root_pos[:, :2], start_yaw=float(yaw_of(clip.root_quat[0]))))
        motions.append(clip)
    assert len(cases) >= 5
    turns = [metrics.net_heading_change(c.target_path, FPS) for c in cases]
    assert np.ptp(np.degrees(turns)) > 60  # the walks turn by different amounts
    gt = path_scores(cases, motions, seed=0)
    assert gt["turn_r"][0] > 0.8, gt
    assert gt["root_error_m"][1] >= 0
    order = np.argsort(turns)
    reversed_pairs = [motions[j] for j in order[::-1][np.argsort(order)]]  # most-left walk for the most-right target
    swapped = path_scores(cases, reversed_pairs, seed=0)
    assert swapped["turn_r"][0] < 0.3, swapped
    assert swapped["root_error_m"][0] > gt["root_error_m"][0]


def test_local_minima_counts_a_flat_bottom_once_and_a_constant_never():
    assert metrics.local_minima([3, 1, 3, 2, 2, 5, 0]).tolist() == [1.0, 3.5]
    assert metrics.local_minima([1, 1, 1, 1]).tolist() == []
    assert metrics.local_minima([2, 1, 1, 1, 2]).tolist() == [2.0]
