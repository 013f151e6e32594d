"""Verifiers: the register_verifiers hook, the lookup by modality, a third-party modality's own
verifier, and the three built-ins separating windows that honour their condition from windows that
do not — on real foot kinematics, librosa's real beat tracker and the shipped text matcher."""

import math

import numpy as np
import pytest
from test_task_metrics import beat_dance

from uniact_core.errors import PluginConflictError, PluginError, UniactInputError
from uniact_core.hookspecs import hookimpl
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.tokenizer import ModalityTokenizer
from uniact_core.verifier import Verifier, window_frames

FPS = 30.0


# -- a third-party modality with its own verifier, registered through the hook -----------------------


class Kneel(ModalityTokenizer):
    """Condition: how far (rad) both knees should bend; 8 codes of 0.25 rad."""

    name = "kneel"

    @property
    def codebook_size(self):
        return 8

    def encode(self, raw):
        return np.asarray([min(7, max(0, round(float(raw) / 0.25)))], dtype=np.int64)


class KneelVerifier(Verifier):
    """``exp(-e / 0.3 rad)``, e the mean distance of both knees from the asked bend over the window."""

    modality = "kneel"
    description = "knee bend against the asked one"

    def score(self, condition, motion, t0, t1):
        a, b = window_frames(motion, t0, t1)
        spec = g1()
        knees = motion.dof_pos[a:b, [spec.index("left_knee_joint"), spec.index("right_knee_joint")]]
        return float(math.exp(-np.abs(knees - float(condition)).mean() / 0.3))


class KneelPlugin:
    @hookimpl
    def register_modalities(self, register):
        register(Kneel())

    @hookimpl
    def register_verifiers(self, register):
        register(KneelVerifier())


def knee_motion(bend: float, seconds: float = 2.0) -> MotionClip:
    spec = g1()
    dof = np.tile(spec.default_pos, (round(seconds * FPS), 1))
    dof[:, [spec.index("left_knee_joint"), spec.index("right_knee_joint")]] = bend
    return MotionClip(dof, FPS)


def best_candidate(registry, conditions: dict, candidates: list[MotionClip], t0: float, t1: float) -> int:
    """What a search does, naming no modality: the candidate the instruction's verifiers score best."""
    totals = np.zeros(len(candidates))
    for modality, condition in conditions.items():
        verifier = registry.verifier(modality)
        if verifier is not None:
            totals += verifier.scores(condition, candidates, t0, t1)
    return int(np.argmax(totals))


def test_a_third_party_modality_gets_its_verifier_through_the_hook(fresh_registry):
    fresh_registry.add_plugin(KneelPlugin(), "kneel-plugin")
    verifier = fresh_registry.verifier("kneel")
    assert isinstance(verifier, KneelVerifier)
    assert fresh_registry.verifiers["kneel"].plugin.name == "kneel-plugin"
    assert fresh_registry.hooks_of["kneel-plugin"] == ["register_modalities", "register_verifiers"]
    assert fresh_registry.verifier("text") is None  # nobody registered one here
    candidates = [knee_motion(0.1), knee_motion(1.0), knee_motion(1.8)]
    assert best_candidate(fresh_registry, {"kneel": 1.1, "text": "sit down"}, candidates, 0.5, 1.5) == 1
    assert best_candidate(fresh_registry, {"kneel": 0.0}, candidates, 0.0, 2.0) == 0
    fresh_registry.remove_plugin("kneel-plugin")
    assert fresh_registry.verifier("kneel") is None


def test_one_verifier_per_modality_and_only_verifiers(fresh_registry):
    class Another:
        @hookimpl
        def register_verifiers(self, register):
            register(KneelVerifier())

    class Wrong:
        @hookimpl
        def register_verifiers(self, register):
            register(lambda condition, motion, t0, t1: 1.0)

    class Nameless(KneelVerifier):
        modality = ""

    class NoName:
        @hookimpl
        def register_verifiers(self, register):
            register(Nameless())

    fresh_registry.add_plugin(KneelPlugin(), "first")
    with pytest.raises(PluginConflictError, match="verifier of modality 'kneel' is registered by both plugin 'first' and plugin 'second'"):
        fresh_registry.add_plugin(Another(), "second")
    assert set(fresh_registry.plugins) == {"first"} and fresh_registry.verifiers["kneel"].plugin.name == "first"
    with pytest.raises(PluginError, match="not a uniact_core.verifier.Verifier"):
        fresh_registry.add_plugin(Wrong(), "wrong")
    with pytest.raises(PluginError, match="names no modality"):
        fresh_registry.add_plugin(NoName(), "nameless")
    assert set(fresh_registry.plugins) == {"first"}


def test_the_built_ins_ship_a_verifier_for_each_condition(loaded_registry):
    assert {m: e.plugin.distribution for m, e in loaded_registry.verifiers.items()} == {
        "music": "uniact-modality-music", "text": "uniact-modality-text", "trajectory": "uniact-modality-trajectory",
    }  # fmt: skip
    for modality in ("music", "text", "trajectory"):
        assert loaded_registry.verifier(modality).modality == modality
    assert loaded_registry.verifier("motion") is None  # the target modality is no condition


def test_window_frames():
    clip = knee_motion(0.0, 2.0)  # 60 frames, frame i at i / 30 s
    assert window_frames(clip, 0.0, 2.0) == (0, 60)
    assert window_frames(clip, 0.5, 1.0) == (15, 30)
    assert window_frames(clip, 0.51, 1.01) == (16, 31)
    for t0, t1, message in ((1.0, 1.0, "not an interval"), (-0.1, 1.0, "not an interval"), (0.0, 2.1, "ends after"),
                            (0.501, 0.52, "holds no frame"), (float("nan"), 1.0, "not an interval")):  # fmt: skip
        with pytest.raises(UniactInputError, match=message):
            window_frames(clip, t0, t1)
    with pytest.raises(UniactInputError, match="scores a MotionClip"):
        window_frames(clip.dof_pos, 0.0, 1.0)


# -- trajectory: foot odometry against the target path --------------------------------------------


@pytest.fixture(scope="module")
def walks():
    from uniact_trajectory import Trajectory
    from uniact_ua_net_mini import trajectory_walks as tw

    out = []
    for seed in (3, 4):
        gait = tw.generate_base_gait(np.random.default_rng(seed), 12.0)
        out.append((Trajectory(gait.root_pos[:, :2], FPS, float(gait.yaw[0])), MotionClip(gait.dof, FPS)))
    return out


def test_trajectory_verifier_scores_the_walk_of_its_path_above_others(walks):
    from uniact_trajectory import Trajectory
    from uniact_trajectory.verifier import TrajectoryVerifier

    verifier = TrajectoryVerifier()
    (path, walk), (other_path, other_walk) = walks
    spec = g1()
    late = MotionClip(np.concatenate([np.tile(spec.default_pos, (30, 1)), walk.dof_pos[:-30]]), FPS)  # stands 1 s first
    for t0 in np.arange(0.0, 10.0, 2.0):
        t1 = t0 + 2.0
        own = verifier.score(path, walk, t0, t1)
        d, heading = verifier.errors(path, walk, t0, t1)
        assert own > 0.9 and d < 0.05 and heading < math.radians(5)  # its joints walk its root
        assert verifier.score(other_path, other_walk, t0, t1) > 0.9
        assert verifier.score(path, other_walk, t0, t1) < own - 0.3  # another walk's joints
        if t0 >= 2.0:  # a second late: behind the target, the gap grows with the pace
            assert verifier.score(path, late, t0, t1) < own - 0.1
    assert verifier.errors(path, other_walk, 8.0, 10.0)[0] > 1.0
    # each path mirrored about its initial heading: the same walk now turns the wrong way
    for target, motion in walks:
        start, h = target.positions[0], target.heading
        along, across = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
        rel = target.positions - start
        mirror = Trajectory(start + np.outer(rel @ along, along) - np.outer(rel @ across, across), FPS, h)
        assert verifier.score(mirror, motion, 8.0, 10.0) < 0.2
        assert verifier.score(target, motion, 8.0, 10.0) > 0.9
    # the score's scale: exp(-(d / 0.5 m + θ / 45°)) in [0, 1], one call per candidate or a batch
    scores = verifier.scores(path, [walk, other_walk, late], 6.0, 8.0)
    assert all(0.0 <= s <= 1.0 for s in scores) and int(np.argmax(scores)) == 0
    d, heading = verifier.errors(path, other_walk, 6.0, 8.0)
    assert scores[1] == pytest.approx(math.exp(-(d / 0.5 + heading / math.radians(45))))


# -- music: the Beat Align Score of the window -------------------------------------------------------


@pytest.fixture(scope="module")
def click_track():
    """A 120 bpm click track (10 s) and librosa's beats of it."""
    from uniact_music.beats import music_beats
    from uniact_music.features import SAMPLE_RATE

    rng = np.random.default_rng(0)
    seconds, clicks = 10.0, 0.5 + 0.5 * np.arange(19)
    audio = 0.01 * rng.standard_normal(int(seconds * SAMPLE_RATE)).astype(np.float32)
    burst = (np.exp(-np.arange(600) / 80.0) * rng.standard_normal(600)).astype(np.float32)
    for c in clicks:
        i = int(c * SAMPLE_RATE)
        audio[i : i + 600] += 0.8 * burst
    return (audio, SAMPLE_RATE), music_beats(audio, SAMPLE_RATE)


def test_music_verifier_is_the_beat_align_score_of_the_window(click_track):
    from uniact_music.verifier import MusicVerifier

    from uniact_core.evaluation.metrics import beat_align_score, kinematic_beats

    verifier = MusicVerifier()
    condition, beats = click_track
    on, off = beat_dance(beats, 10.0), beat_dance(beats, 10.0, lag=0.25)  # poses on the beat / half a beat late
    for t0 in np.arange(1.0, 8.0, 1.5):
        t1 = t0 + 1.5
        assert verifier.score(condition, on, t0, t1) > 0.8
        assert verifier.score(condition, off, t0, t1) < 0.2
        # exactly BAS's own definition on the whole dance's kinematic beats inside the window
        k = kinematic_beats(on)
        assert verifier.score(condition, on, t0, t1) == pytest.approx(beat_align_score(k[(k >= t0) & (k < t1)], beats))
    still = MotionClip(np.tile(g1().default_pos, (300, 1)), FPS)
    assert verifier.score(condition, still, 2.0, 4.0) == 0.0  # no kinematic beat: BAS 0
    with pytest.raises(UniactInputError, match="audio path or a"):
        verifier.score(np.zeros(10), on, 1.0, 2.0)


def test_music_verifier_on_a_ua_net_mini_dance_and_its_music():
    """A procedural dance on its own synthesized music against the same dance half a beat late."""
    from uniact_music.beats import music_beats
    from uniact_music.verifier import MusicVerifier
    from uniact_ua_net_mini.music_dance import SAMPLE_RATE, synthesize_clip

    sample = synthesize_clip(np.random.default_rng(7), "hiphop", 16.0)
    condition = (sample.audio, SAMPLE_RATE)
    beats = music_beats(*condition)
    lag = round(0.5 * float(np.median(np.diff(beats))) * FPS)
    dance = sample.motion
    late = MotionClip(np.concatenate([np.repeat(dance.dof_pos[:1], lag, 0), dance.dof_pos[:-lag]]), dance.fps)
    verifier = MusicVerifier()
    windows = [(t0, t0 + 4.0) for t0 in np.arange(1.0, 12.0, 2.0)]
    own = np.array([verifier.score(condition, dance, *w) for w in windows])
    shifted = np.array([verifier.score(condition, late, *w) for w in windows])
    assert own.mean() > shifted.mean() + 0.1, (own, shifted)
    assert (own > shifted).mean() >= 0.6


# -- text: the shipped matcher, not the evaluator -------------------------------------------------------


@pytest.fixture(scope="module")
def text_clips():
    """Fresh UA-Net-mini text clips (a seed no dataset uses), single verbs, one each."""
    from uniact_ua_net_mini.text_motions import generate_text_samples

    samples = [s for s in generate_text_samples(np.random.default_rng(2024), 80) if len(s.verbs) == 1]
    seen, out = set(), []
    for sample in samples:
        if sample.verbs[0] not in seen:
            seen.add(sample.verbs[0])
            out.append(sample)
    return out[:16]


def test_text_verifier_prefers_the_motion_of_its_sentence(text_clips):
    from uniact_text.verifier import TextVerifier, default_checkpoint

    from uniact_core.evaluation.evaluator import Evaluator

    verifier = TextVerifier()
    assert verifier.checkpoint == default_checkpoint() and verifier.checkpoint.parts[-2:] == ("verifiers", "text")
    shipped = Evaluator.load(default_checkpoint().parent.parent / "evaluator")
    assert verifier.matcher.config.seed != shipped.config.seed  # not the evaluator behind R@1
    motions = [s.motion for s in text_clips]
    t1 = min(m.duration for m in motions)
    matrix = np.array([verifier.scores(s.texts[0], motions, t1 / 2, t1) for s in text_clips])
    assert ((matrix >= 0) & (matrix <= 1)).all()
    matched, mismatched = np.diag(matrix), matrix[~np.eye(len(matrix), dtype=bool)]
    assert matched.mean() > mismatched.mean() + 0.2, (matched.mean(), mismatched.mean())
    assert (matrix.argmax(axis=1) == np.arange(len(matrix))).mean() >= 0.5  # top-1 among 16 verbs (chance 6 %)
    # one call and a batch agree; the window reads the motion up to t1
    assert verifier.score(text_clips[0].texts[0], motions[0], t1 / 2, t1) == pytest.approx(matrix[0, 0], abs=1e-5)
    with pytest.raises(UniactInputError, match="non-empty string"):
        verifier.score("  ", motions[0], 0.0, 1.0)


def test_text_verifier_without_its_matcher_names_the_command(tmp_path):
    from uniact_text.verifier import TextVerifier

    from uniact_core.errors import MissingCheckpointError

    verifier = TextVerifier(tmp_path)  # construction loads nothing
    with pytest.raises(MissingCheckpointError, match="uniact train evaluator .* --out models/verifiers/text"):
        verifier.score("wave", knee_motion(0.0), 0.0, 1.0)
