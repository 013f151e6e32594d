"""Procedural music-to-dance clips: numpy-synthesized tracks and beat-locked G1 dances.

Every clip is one synthesized piece of music (drums, bass, chords, sometimes a melody) in one
of :data:`GENRES`, with a random key, chord progression, tempo (from the genre's range) and
start offset, and a dance built from that genre's move vocabulary. The dance is a sequence of
joint-space keyframes placed on the track's own beat grid (beats and half-beats), joined by
ease-in/ease-out segments, so

* every move starts on a beat and lasts 1, 2 or 4 beats, a bar or two bars;
* the joint speed falls to zero on every beat ("kinematic beats" sit on the music beats);
* keyframes on downbeats are larger (accents);
* the clip starts and ends in the default stance (0.6 s ease in / out);
* joint limits and a 10 rad/s joint-speed cap are enforced on the keyframes;
* knee bends use ``hip_pitch=-a, knee=2a, ankle_pitch=-a`` (feet stay flat and planted), a step
  lifts one such bent leg while the other stays planted, and lateral sways pair hip roll with
  the opposite ankle roll: no foot slides.

Audio is mono float32 at 15,360 Hz (the music plugin's rate), peak-normalised to 0.8; motion is
30 fps with the same duration (audio samples = frames x 512).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from uniact_core.dataset.format import FPS, Sample
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_ua_net_mini.plausibility import LIMIT_MARGIN, MAX_JOINT_SPEED

SAMPLE_RATE = 15_360
HOP = int(SAMPLE_RATE / FPS)  # 512 audio samples per motion frame
PEAK = 0.8
EASE_SECONDS = 0.6
ACCENT = 1.0  # keyframe scale on downbeats
OFFBEAT = 0.75  # keyframe scale elsewhere

Pose = dict[str, float]
Keyframes = list[tuple[float, Pose]]  # (beat offset inside the move, joint offsets from default)
MoveFn = Callable[[int, int, np.random.Generator], Keyframes]


# --------------------------------------------------------------------------------------------
# Joint-space helpers (names without the "_joint" suffix; s = +1 left side, -1 right side)
# --------------------------------------------------------------------------------------------

_SIDE = {1: "left", -1: "right"}
_MIRROR = {"shoulder_pitch": 1, "shoulder_roll": -1, "shoulder_yaw": -1, "elbow": 1,
           "wrist_roll": -1, "wrist_pitch": 1, "wrist_yaw": -1}


def _merge(*poses: Pose) -> Pose:
    out: Pose = {}
    for pose in poses:
        for k, v in pose.items():
            out[k] = out.get(k, 0.0) + v
    return out


def _scale(pose: Pose, factor: float) -> Pose:
    return {k: v * factor for k, v in pose.items()}


def _arm(s: int, pitch: float = 0.0, roll: float = 0.0, yaw: float = 0.0, elbow: float = 0.0,
         wrist_roll: float = 0.0, wrist_pitch: float = 0.0) -> Pose:
    """Arm offsets for side ``s``; ``roll`` > 0 is outward (abduction) on either side,
    ``pitch`` < 0 raises the arm forward/up."""
    side = _SIDE[s]
    values = {"shoulder_pitch": pitch, "shoulder_roll": roll, "shoulder_yaw": yaw, "elbow": elbow,
              "wrist_roll": wrist_roll, "wrist_pitch": wrist_pitch}
    m = 1 if s == 1 else -1
    return {f"{side}_{k}": (v * (_MIRROR[k] if m < 0 else 1)) for k, v in values.items() if v}


def _arms(pitch: float = 0.0, roll: float = 0.0, yaw: float = 0.0, elbow: float = 0.0,
          wrist_roll: float = 0.0, wrist_pitch: float = 0.0) -> Pose:
    kw = {"pitch": pitch, "roll": roll, "yaw": yaw, "elbow": elbow, "wrist_roll": wrist_roll, "wrist_pitch": wrist_pitch}
    return _merge(_arm(1, **kw), _arm(-1, **kw))


def _leg_bend(side: str, a: float) -> Pose:
    """Shorten one leg keeping its foot flat: hip_pitch=-a, knee=2a, ankle_pitch=-a."""
    return {f"{side}_hip_pitch": -a, f"{side}_knee": 2 * a, f"{side}_ankle_pitch": -a}


def _plie(a: float) -> Pose:
    """Both knees bend equally: the pelvis lowers, both feet stay planted."""
    return _merge(_leg_bend("left", a), _leg_bend("right", a))


def _lift(s: int, a: float) -> Pose:
    """Step in place: leg ``s`` bends (its foot leaves the floor), the other stays planted."""
    return _leg_bend(_SIDE[s], a)


def _leg_kick(s: int, a: float) -> Pose:
    """Low forward kick of leg ``s`` (hip flexes, knee slightly bent); the other leg stands."""
    side = _SIDE[s]
    return {f"{side}_hip_pitch": -a, f"{side}_knee": 0.4 * a, f"{side}_ankle_pitch": 0.2 * a}


def _sway(s: int, r: float) -> Pose:
    """Shift the pelvis sideways toward ``s``: both hip rolls tilt, the ankle rolls undo it."""
    r = s * r
    return {"left_hip_roll": r, "right_hip_roll": r, "left_ankle_roll": -r, "right_ankle_roll": -r}


def _waist(yaw: float = 0.0, roll: float = 0.0, pitch: float = 0.0) -> Pose:
    return {k: v for k, v in (("waist_yaw", yaw), ("waist_roll", roll), ("waist_pitch", pitch)) if v}


# --------------------------------------------------------------------------------------------
# Move vocabularies. fn(n_beats, side, rng) -> keyframes at beat offsets in [0, n_beats).
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Move:
    name: str
    lengths: tuple[int, ...]  # allowed durations in beats
    fn: MoveFn


def _per_beat(n: int, s: int, on: Callable[[int, int], Pose], off: Callable[[int, int], Pose] | None = None) -> Keyframes:
    """A pose on every beat (side alternating), optionally another on each off-beat."""
    keys: Keyframes = []
    for b in range(n):
        side = s if b % 2 == 0 else -s
        keys.append((float(b), on(b, side)))
        if off is not None:
            keys.append((b + 0.5, off(b, side)))
    return keys


# Waltz: 3/4, flowing (cosine easing), bar-long moves, down-up-up.
def _waltz_sway(n, s, rng):
    r = rng.uniform(0.08, 0.13)
    keys = []
    for b in range(n):
        side = s if (b // 3) % 2 == 0 else -s
        phase = b % 3
        arms = _merge(_arm(side, pitch=-0.6, roll=1.0, elbow=-0.3), _arm(-side, pitch=-0.3, roll=0.5, elbow=0.3))
        if phase == 0:
            keys.append((b, _merge(_sway(side, r), _plie(0.12), _waist(roll=-0.12 * side), arms)))
        else:
            lift = 0.6 if phase == 1 else 0.3  # rise on 2, settle on 3
            keys.append((b, _merge(_sway(side, r * lift), _waist(roll=-0.1 * lift * side), _scale(arms, 0.6 + 0.4 * lift))))
    return keys


def _waltz_turn_step(n, s, rng):
    yaw = rng.uniform(0.3, 0.5)
    keys = []
    for b in range(n):
        side = s if (b // 3) % 2 == 0 else -s
        phase = b % 3
        frame = _merge(_arm(1, pitch=-0.9, roll=0.9, elbow=0.8), _arm(-1, pitch=-0.9, roll=0.6, elbow=0.9))
        if phase == 0:
            keys.append((b, _merge(_plie(0.15), _waist(yaw=yaw * side), frame)))
        else:
            step = 1 if phase == 1 else -1
            keys.append((b, _merge(_lift(step * side, 0.22), _waist(yaw=yaw * side * 0.7), frame)))
    return keys


def _waltz_arm_arc(n, s, rng):
    keys = []
    for b in range(n):
        side = s if (b // 3) % 2 == 0 else -s
        phase = b % 3
        arc = [{"pitch": -1.2, "roll": 0.3, "elbow": 0.3}, {"pitch": -2.4, "roll": 0.4, "elbow": 0.2}, {"pitch": -1.3, "roll": 1.3, "elbow": 0.0}][phase]
        body = _merge(_plie(0.14 if phase == 0 else 0.03), _waist(roll=-0.15 * side, yaw=0.15 * side))
        keys.append((b, _merge(_arm(side, **arc), _arm(-side, pitch=-0.3, roll=0.6, elbow=0.4), body)))
    return keys


def _waltz_balance(n, s, rng):
    keys = []
    for b in range(n):
        side = s if (b // 3) % 2 == 0 else -s
        phase = b % 3
        arms = _arms(pitch=-0.5, roll=0.9, elbow=0.2)
        if phase == 0:
            keys.append((b, _merge(_sway(side, 0.12), _lift(-side, 0.2), _waist(pitch=0.08, roll=-0.1 * side), arms)))
        else:
            keys.append((b, _merge(_sway(side, 0.05), _plie(0.04 * phase), _scale(arms, 0.7))))
    return keys


# Hip-hop: 4/4 swing, heavy bounce on the beat, quick hits.
def _hh_bounce(n, s, rng):
    a = rng.uniform(0.14, 0.2)
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_plie(a), _waist(pitch=0.15, roll=0.05 * sd), _arms(pitch=-0.5, elbow=0.9), _arm(sd, pitch=-0.4)),
        off=lambda b, sd: _merge(_plie(0.03), _arms(pitch=-0.3, elbow=0.6)),
    )


def _hh_arm_wave(n, s, rng):
    # a wave travelling from one hand, through the shoulders, to the other hand
    stages = [
        _merge(_arm(s, pitch=-1.4, roll=1.2, elbow=-0.4, wrist_pitch=0.6), _arm(-s, pitch=-1.4, roll=1.3, elbow=0.0)),
        _merge(_arm(s, pitch=-1.4, roll=1.3, elbow=0.5, wrist_pitch=-0.5), _waist(roll=0.12 * s), _arm(-s, pitch=-1.4, roll=1.2, elbow=-0.3)),
        _merge(_arm(s, pitch=-1.4, roll=1.3, elbow=0.0), _waist(roll=-0.12 * s), _arm(-s, pitch=-1.4, roll=1.3, elbow=0.6, wrist_pitch=-0.5)),
        _merge(_arm(s, pitch=-1.3, roll=1.2, elbow=0.2), _arm(-s, pitch=-1.4, roll=1.2, elbow=-0.4, wrist_pitch=0.6)),
    ]
    return [(float(b), _merge(stages[b % 4], _plie(0.1 if b % 4 == 0 else 0.05))) for b in range(n)]


def _hh_shoulder_pop(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_arm(sd, pitch=-0.6, roll=0.5, elbow=1.2), _arm(-sd, pitch=0.2, elbow=0.9),
                                _waist(roll=-0.15 * sd, yaw=0.2 * sd), _plie(0.1)),
        off=lambda b, sd: _merge(_arms(pitch=-0.2, elbow=0.9), _plie(0.04)),
    )


def _hh_step_touch(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_lift(sd, 0.25), _sway(-sd, 0.06), _arm(sd, pitch=0.4, elbow=1.0), _arm(-sd, pitch=-0.8, elbow=1.1),
                                _waist(yaw=-0.2 * sd)),
        off=lambda b, sd: _merge(_plie(0.06), _arms(elbow=0.8)),
    )


def _hh_chest_pump(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_waist(pitch=-0.2), _arms(pitch=-0.3, roll=0.5, elbow=1.3), _plie(0.06)),
        off=lambda b, sd: _merge(_waist(pitch=0.15), _arms(pitch=-0.2, roll=0.3, elbow=0.8), _plie(0.12)),
    )


# House: 118-128 BPM, four-on-the-floor, steady jack on every beat.
def _house_jack(n, s, rng):
    a = rng.uniform(0.12, 0.17)
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_plie(a), _waist(pitch=0.22), _arms(pitch=-0.4, elbow=1.0)),
        off=lambda b, sd: _merge(_plie(0.02), _waist(pitch=-0.08), _arms(pitch=-0.2, elbow=0.7)),
    )


def _house_arm_pump(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_arm(sd, pitch=-2.5, roll=0.3, elbow=-0.3), _arm(-sd, pitch=-0.3, elbow=1.0), _plie(0.1),
                                _waist(roll=-0.08 * sd)),
        off=lambda b, sd: _merge(_arm(sd, pitch=-1.2, roll=0.3, elbow=1.4), _arm(-sd, pitch=-0.3, elbow=1.0), _plie(0.03)),
    )


def _house_side_step(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_lift(sd, 0.28), _sway(-sd, 0.08), _arms(pitch=-0.7, roll=0.4, elbow=1.0), _waist(yaw=0.15 * sd)),
        off=lambda b, sd: _merge(_plie(0.08), _arms(pitch=-0.4, roll=0.2, elbow=0.8)),
    )


def _house_overhead_clap(n, s, rng):
    def on(b, sd):
        if b % 2 == 0:
            return _merge(_arms(pitch=-1.0, roll=1.2, elbow=0.2), _plie(0.12))
        return _merge(_arms(pitch=-2.6, roll=0.15, elbow=0.3), _plie(0.04))
    return _per_beat(n, s, on=on)


# Adagio: slow, sustained, cosine easing, ballet-like ports de bras and pliés.
def _adagio_port_de_bras(n, s, rng):
    positions = [  # the widest position lands on the downbeat (the accent)
        _arms(pitch=-2.6, roll=0.3, elbow=0.5),  # fifth
        _arms(pitch=-0.9, roll=1.3, elbow=0.2),  # second
        _arms(pitch=-0.1, roll=-0.05, elbow=0.5),  # bras bas
        _arms(pitch=-1.1, roll=0.2, elbow=0.7),  # first
    ]
    return [(float(b), _merge(positions[b % 4], _waist(pitch=0.05 * (b % 2 == 0), yaw=0.1 * s * (b % 4 == 0)))) for b in range(n)]


def _adagio_deep_plie(n, s, rng):
    depth = rng.uniform(0.3, 0.4)
    shape = [depth, depth * 0.5, 0.05, depth * 0.5]  # deepest on the downbeat
    keys = []
    for b in range(n):
        k = b % 4
        arms = _arms(pitch=-1.4 + 0.3 * min(k, 4 - k), roll=1.2 - 0.2 * min(k, 4 - k), elbow=0.3)
        keys.append((float(b), _merge(_plie(shape[k]), arms, _waist(pitch=0.06 * (k != 2)))))
    return keys


def _adagio_cambre(n, s, rng):
    keys = []
    for b in range(n):
        k = b % 4
        side = s if (b // 4) % 2 == 0 else -s
        arc = [{"pitch": -2.7, "roll": 0.5, "elbow": 0.2}, {"pitch": -1.4, "roll": 1.2, "elbow": 0.2},
               {"pitch": -1.0, "roll": 0.4, "elbow": 0.4}, {"pitch": -2.4, "roll": 0.3, "elbow": 0.3}][k]
        lean = [_waist(roll=-0.3 * side, pitch=-0.15), _waist(roll=-0.1 * side), _waist(pitch=0.1), _waist(roll=-0.2 * side, pitch=-0.1)][k]
        keys.append((float(b), _merge(_arm(side, **arc), _arm(-side, pitch=-0.5, roll=0.9, elbow=0.5), lean, _plie(0.06))))
    return keys


def _adagio_weight_shift(n, s, rng):
    keys = []
    for b in range(n):
        side = s if (b // 2) % 2 == 0 else -s
        if b % 2 == 0:
            pose = _merge(_sway(side, 0.13), _plie(0.18), _arm(side, pitch=-1.6, roll=1.0, elbow=0.3), _arm(-side, pitch=-0.5, roll=0.4, elbow=0.6),
                          _waist(yaw=0.2 * side))
        else:
            pose = _merge(_sway(side, 0.06), _lift(-side, 0.12), _arms(pitch=-0.8, roll=0.9, elbow=0.3), _waist(yaw=0.1 * side))
        keys.append((float(b), pose))
    return keys


# Fast jazz / swing: small, quick, lots of off-beat accents.
def _jazz_kick_ball_change(n, s, rng):
    keys = []
    for b in range(0, n, 2):
        sd = s if (b // 2) % 2 == 0 else -s
        keys.append((float(b), _merge(_leg_kick(sd, 0.45), _arm(-sd, pitch=-0.9, roll=0.6, elbow=0.6), _arm(sd, pitch=0.2, roll=0.3, elbow=0.6))))
        keys.append((b + 0.5, _merge(_lift(sd, 0.12), _arms(pitch=-0.4, elbow=0.7))))
        if b + 1 < n:
            keys.append((b + 1.0, _merge(_lift(-sd, 0.15), _arms(pitch=-0.3, roll=0.3, elbow=0.8))))
            keys.append((b + 1.5, _merge(_plie(0.1), _arms(pitch=-0.3, elbow=0.7))))
    return keys


def _jazz_hands(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_arms(pitch=-1.6, roll=1.0, elbow=0.1, wrist_roll=0.35 * sd), _plie(0.1), _waist(pitch=-0.06)),
        off=lambda b, sd: _merge(_arms(pitch=-1.5, roll=0.9, elbow=0.2, wrist_roll=-0.35 * sd), _plie(0.04)),
    )


def _jazz_shimmy(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_waist(yaw=0.22 * sd, pitch=0.06), _arm(sd, pitch=0.25, roll=0.5, elbow=0.8), _arm(-sd, pitch=-0.45, roll=0.5, elbow=0.8),
                                _plie(0.1)),
        off=lambda b, sd: _merge(_waist(yaw=-0.12 * sd), _arms(pitch=-0.1, roll=0.5, elbow=0.8), _plie(0.06)),
    )


def _jazz_charleston(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_lift(sd, 0.3), _arm(sd, pitch=0.35, elbow=0.4), _arm(-sd, pitch=-0.7, elbow=0.6), _waist(pitch=0.1)),
        off=lambda b, sd: _merge(_plie(0.08), _arms(pitch=-0.2, elbow=0.5)),
    )


def _jazz_swing_arms(n, s, rng):
    return _per_beat(
        n, s,
        on=lambda b, sd: _merge(_plie(0.12), _arm(sd, pitch=-1.0, roll=0.3, elbow=0.7), _arm(-sd, pitch=0.4, roll=0.2, elbow=0.4),
                                _waist(yaw=-0.15 * sd)),
    )


# --------------------------------------------------------------------------------------------
# Genres
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Genre:
    name: str
    display: str  # as in "a {display} dance"
    tempo: tuple[float, float]  # BPM range
    meter: int  # beats per bar
    swing: float  # 0.5 = straight; fraction of a beat-pair (8th or 16th) where the second falls
    ease: str  # "cosine" (flowing) or "quintic" (hit)
    amplitude: float
    moves: tuple[Move, ...]
    description: str


GENRES: dict[str, Genre] = {
    g.name: g
    for g in (
        Genre("waltz", "waltz", (84.0, 100.0), 3, 0.5, "cosine", 1.0,
              (Move("sway", (3, 6), _waltz_sway), Move("turn_step", (3, 6), _waltz_turn_step),
               Move("arm_arc", (3, 6), _waltz_arm_arc), Move("balance", (3, 6), _waltz_balance)),
              "3/4, strong downbeat, oom-pah-pah bass and chords"),
        Genre("hiphop", "hip-hop", (85.0, 100.0), 4, 0.62, "quintic", 1.0,
              (Move("bounce", (1, 2, 4), _hh_bounce), Move("arm_wave", (4,), _hh_arm_wave),
               Move("shoulder_pop", (1, 2, 4), _hh_shoulder_pop), Move("step_touch", (2, 4), _hh_step_touch),
               Move("chest_pump", (2, 4), _hh_chest_pump)),
              "boom-bap drums with swung 16th hi-hats, sub bass, electric piano"),
        Genre("house", "house", (118.0, 128.0), 4, 0.5, "quintic", 1.0,
              (Move("jack", (1, 2, 4), _house_jack), Move("arm_pump", (2, 4), _house_arm_pump),
               Move("side_step", (2, 4), _house_side_step), Move("overhead_clap", (2, 4), _house_overhead_clap)),
              "four-on-the-floor kick, off-beat open hats, claps on 2 and 4, chord stabs"),
        Genre("adagio", "slow adagio", (60.0, 72.0), 4, 0.5, "cosine", 1.0,
              (Move("port_de_bras", (4, 8), _adagio_port_de_bras), Move("deep_plie", (4, 8), _adagio_deep_plie),
               Move("cambre", (4, 8), _adagio_cambre), Move("weight_shift", (2, 4), _adagio_weight_shift)),
              "slow sustained pads, soft harp arpeggio on the beat, no drums"),
        Genre("jazz", "fast jazz", (160.0, 200.0), 4, 0.66, "quintic", 0.8,
              (Move("kick_ball_change", (2, 4), _jazz_kick_ball_change), Move("jazz_hands", (2, 4), _jazz_hands),
               Move("shimmy", (1, 2, 4), _jazz_shimmy), Move("charleston", (2, 4), _jazz_charleston),
               Move("swing_arms", (2, 4), _jazz_swing_arms)),
              "swing: ride cymbal, hi-hat on 2 and 4, walking bass, piano comping"),
    )
}
GENRE_NAMES: tuple[str, ...] = tuple(GENRES)


# --------------------------------------------------------------------------------------------
# Sound sources
# --------------------------------------------------------------------------------------------

_SR = SAMPLE_RATE
_MAJOR = np.array([0, 2, 4, 5, 7, 9, 11])
_MINOR = np.array([0, 2, 3, 5, 7, 8, 10])
_PROGRESSIONS = {
    "major": ([0, 4, 5, 3], [0, 5, 3, 4], [0, 3, 4, 3], [1, 4, 0, 0], [0, 3, 0, 4], [5, 3, 0, 4]),
    "minor": ([0, 5, 2, 6], [0, 3, 4, 0], [0, 6, 5, 4], [0, 3, 6, 2], [0, 5, 3, 4]),
}


def _hz(midi: float) -> float:
    return 440.0 * 2.0 ** ((midi - 69.0) / 12.0)


def _time(seconds: float) -> np.ndarray:
    return np.arange(int(seconds * _SR)) / _SR


def _bandpass_noise(rng: np.random.Generator, seconds: float, lo: float, hi: float) -> np.ndarray:
    n = int(seconds * _SR)
    spec = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n, 1.0 / _SR)
    spec[(f < lo) | (f > hi)] = 0.0
    x = np.fft.irfft(spec, n)
    return x / (np.abs(x).max() + 1e-9)


def _kick(rng, f0=150.0, f1=45.0, decay=0.18) -> np.ndarray:
    t = _time(0.35)
    freq = f1 + (f0 - f1) * np.exp(-t / 0.035)
    phase = 2 * np.pi * np.cumsum(freq) / _SR
    click = np.exp(-t / 0.003) * 0.3
    return (np.sin(phase) * np.exp(-t / decay) + click).astype(np.float32)


def _snare(rng, decay=0.07) -> np.ndarray:
    t = _time(0.25)
    noise = _bandpass_noise(rng, 0.25, 900.0, 6000.0) * np.exp(-t / decay)
    body = np.sin(2 * np.pi * 190.0 * t) * np.exp(-t / 0.04)
    return (0.8 * noise + 0.5 * body).astype(np.float32)


def _clap(rng) -> np.ndarray:
    t = _time(0.22)
    noise = _bandpass_noise(rng, 0.22, 1000.0, 5000.0)
    env = np.exp(-t / 0.06) + sum(np.exp(-np.maximum(t - d, 0) / 0.006) * (t >= d) for d in (0.0, 0.011, 0.022))
    return (0.6 * noise * env / 2.0).astype(np.float32)


def _hat(rng, decay=0.018, seconds=0.08) -> np.ndarray:
    t = _time(seconds)
    return (_bandpass_noise(rng, seconds, 6000.0, 7600.0) * np.exp(-t / decay)).astype(np.float32)


def _ride(rng) -> np.ndarray:
    t = _time(0.5)
    partials = sum(np.sin(2 * np.pi * f * t + p) for f, p in zip((3150.0, 4330.0, 5210.0, 6020.0), rng.uniform(0, 6.28, 4)))
    noise = _bandpass_noise(rng, 0.5, 4000.0, 7600.0)
    return ((0.25 * partials + 0.5 * noise) * np.exp(-t / 0.22) * (1 + 2 * np.exp(-t / 0.01))).astype(np.float32)


class _Voices:
    """Additive-synthesis instruments with a render cache (one clip reuses many notes)."""

    TIMBRES: ClassVar[dict[str, tuple]] = {
        # harmonics (multiple, gain), attack s, decay s (exp), sustain level
        "piano": (((1, 1.0), (2, 0.45), (3, 0.25), (4, 0.12), (5, 0.06)), 0.004, 0.5, 0.0),
        "epiano": (((1, 1.0), (2, 0.2), (3, 0.08), (7, 0.05)), 0.006, 0.8, 0.1),
        "stab": (((1, 1.0), (2, 0.6), (3, 0.45), (4, 0.35), (5, 0.25), (6, 0.18)), 0.003, 0.12, 0.0),
        "pad": (((1, 1.0), (2, 0.35), (3, 0.2), (4, 0.1)), 0.6, 10.0, 1.0),
        "harp": (((1, 1.0), (2, 0.3), (3, 0.1)), 0.003, 0.7, 0.0),
        "bass": (((1, 1.0), (2, 0.35), (3, 0.1)), 0.005, 0.35, 0.3),
        "sub": (((1, 1.0), (2, 0.15)), 0.008, 0.45, 0.2),
        "upright": (((1, 1.0), (2, 0.5), (3, 0.2)), 0.004, 0.25, 0.15),
        "lead": (((1, 1.0), (2, 0.25), (3, 0.3), (5, 0.1)), 0.02, 0.6, 0.4),
    }

    def __init__(self) -> None:
        self._cache: dict[tuple[str, int, int], np.ndarray] = {}

    def note(self, timbre: str, midi: int, seconds: float) -> np.ndarray:
        key = (timbre, int(midi), round(seconds * 100))
        if key not in self._cache:
            harmonics, attack, decay, sustain = self.TIMBRES[timbre]
            t = _time(key[2] / 100.0)
            f0 = _hz(midi)
            x = np.zeros_like(t)
            for h, g in harmonics:
                if f0 * h < _SR / 2 * 0.9:
                    x += g * np.sin(2 * np.pi * f0 * h * t) * np.exp(-t * (h - 1) * 1.5)  # upper partials die first
            env = np.minimum(t / attack, 1.0) * (sustain + (1 - sustain) * np.exp(-t / decay))
            release = min(0.03, t[-1] / 4 if len(t) else 0.0)
            if release > 0:
                env *= np.clip((t[-1] - t) / release, 0.0, 1.0)
            self._cache[key] = (x * env).astype(np.float32)
        return self._cache[key]


class _Track:
    def __init__(self, n: int) -> None:
        self.x = np.zeros(n, dtype=np.float32)

    def add(self, buf: np.ndarray, at: float, gain: float = 1.0) -> None:
        i = round(at * _SR)
        if i >= len(self.x) or i + len(buf) <= 0:
            return
        j0 = max(0, -i)
        i = max(i, 0)
        m = min(len(buf) - j0, len(self.x) - i)
        self.x[i:i + m] += gain * buf[j0:j0 + m]


def _chords(rng: np.random.Generator, n_bars: int, sevenths: bool) -> tuple[list[list[int]], int, str]:
    """Chord (midi pitches around C4) per bar from a random key, mode and progression."""
    mode = "major" if rng.random() < 0.6 else "minor"
    tonic = int(rng.integers(0, 12))
    scale = _MAJOR if mode == "major" else _MINOR
    progression = _PROGRESSIONS[mode][int(rng.integers(len(_PROGRESSIONS[mode])))]
    if sevenths and mode == "major" and rng.random() < 0.6:
        progression = [1, 4, 0, 5]  # ii-V-I-vi
    out = []
    for bar in range(n_bars):
        degree = progression[bar % len(progression)]
        steps = (0, 2, 4, 6) if sevenths else (0, 2, 4)
        notes = [int(scale[(degree + k) % 7] + 12 * ((degree + k) // 7)) for k in steps]
        root = 55 + (tonic - 7) % 12  # G3 .. F#4
        out.append([root + p for p in notes])
    return out, tonic, mode


# --------------------------------------------------------------------------------------------
# Per-genre arrangements. beats: times (s) of every beat; meter: beats per bar.
# --------------------------------------------------------------------------------------------


def _arrange(genre: Genre, rng: np.random.Generator, track: _Track, beats: np.ndarray, beat_s: float) -> dict:
    meter = genre.meter
    n_bars = int(np.ceil(len(beats) / meter)) + 1
    chords, tonic, mode = _chords(rng, n_bars, sevenths=genre.name == "jazz")
    v = _Voices()
    bar_s = beat_s * meter
    downbeat = lambda k: k % meter == 0

    def beat_time(k: float) -> float:
        # beat grid extends past the listed beats for tails
        return float(beats[0] + k * beat_s)

    if genre.name == "waltz":
        kick = _kick(rng, f0=110.0, f1=50.0, decay=0.12)
        hat = _hat(rng, decay=0.03)
        timbre = "piano" if rng.random() < 0.5 else "epiano"
        for k in range(len(beats)):
            chord = chords[k // meter]
            t = beat_time(k)
            if downbeat(k):
                track.add(v.note("bass", chord[0] - 24, bar_s * 0.9), t, 0.9)
                track.add(kick, t, 0.5)
            else:
                for p in chord:
                    track.add(v.note(timbre, p, beat_s * 0.8), t, 0.28)
                track.add(hat, t, 0.15)
            if rng.random() < 0.7:  # a simple melody, a chord tone an octave up
                track.add(v.note("lead", int(rng.choice(chord)) + 12, beat_s * (0.95 if downbeat(k) else 0.7)), t, 0.18)
    elif genre.name == "hiphop":
        kick, snare, hat = _kick(rng, f0=130.0, f1=42.0, decay=0.25), _snare(rng), _hat(rng)
        kick_steps = [(0, 7, 10), (0, 3, 10), (0, 10, 11), (0, 6, 8)][int(rng.integers(4))]
        six = beat_s / 4.0
        for k in range(0, len(beats), 4):
            chord = chords[k // meter]
            t0 = beat_time(k)
            track.add(v.note("epiano", chord[0], bar_s * 0.95), t0, 0.12)
            for p in chord[1:]:
                track.add(v.note("epiano", p, bar_s * 0.95), t0 + 0.01, 0.1)
            for step in range(16):
                pair, second = divmod(step, 2)
                t = t0 + pair * 2 * six + (2 * six * genre.swing if second else 0.0)
                if step in kick_steps:
                    track.add(kick, t, 1.0 if step == 0 else 0.7)
                    track.add(v.note("sub", chord[0] - 24, 0.4), t, 0.5)
                if step in (4, 12):
                    track.add(snare, t, 0.8)
                track.add(hat, t, 0.28 if step % 4 == 0 else (0.18 if step % 2 == 0 else 0.12))
            # a kick on every beat the pattern leaves out keeps the pulse audible
            for b in (1, 3):
                track.add(kick, t0 + b * beat_s, 0.35)
    elif genre.name == "house":
        kick, clap, hat, open_hat = _kick(rng, decay=0.2), _clap(rng), _hat(rng, decay=0.012), _hat(rng, decay=0.07, seconds=0.25)
        stab_steps = [(3, 6), (2, 7), (3, 10, 14), (6, 11)][int(rng.integers(4))]
        for k in range(len(beats)):
            chord = chords[k // meter]
            t = beat_time(k)
            track.add(kick, t, 1.0)
            if k % 4 in (1, 3):
                track.add(clap, t, 0.55)
            track.add(open_hat, t + beat_s / 2, 0.2)
            track.add(hat, t + beat_s / 4, 0.1)
            track.add(hat, t + 3 * beat_s / 4, 0.1)
            track.add(v.note("bass", chord[0] - 24, beat_s * 0.4), t + beat_s / 2, 0.5)
            if k % 4 == 0:
                for step in stab_steps:
                    for p in chord:
                        track.add(v.note("stab", p + 12 * (p < 60), beat_s * 0.4), t + step * beat_s / 4, 0.12)
    elif genre.name == "adagio":
        for k in range(len(beats)):
            chord = chords[k // meter]
            t = beat_time(k)
            if downbeat(k):
                for p in chord:
                    track.add(v.note("pad", p, bar_s + 0.4), t, 0.12)
                track.add(v.note("bass", chord[0] - 12, bar_s), t, 0.35)
            arp = chord[(k % meter) % len(chord)] + 12 * ((k % meter) // len(chord)) + 12
            track.add(v.note("harp", arp, beat_s * 1.5), t, 0.5 if downbeat(k) else 0.35)
            if rng.random() < 0.5:
                track.add(v.note("harp", int(rng.choice(chord)) + 24, beat_s * 1.5), t + beat_s / 2, 0.12)
    elif genre.name == "jazz":
        ride, hat, kick = _ride(rng), _hat(rng, decay=0.02), _kick(rng, f0=100.0, f1=55.0, decay=0.1)
        for k in range(len(beats)):
            bar, pos = divmod(k, meter)
            chord, nxt = chords[bar], chords[bar + 1]
            t = beat_time(k)
            track.add(ride, t, 0.35)
            if pos in (1, 3):
                track.add(hat, t, 0.3)
                track.add(ride, t + beat_s * genre.swing, 0.22)  # the swung "a": ding ding-a ding
            track.add(kick, t, 0.35)
            # walking bass: root, chord tones, chromatic approach to the next root
            root = chord[0] - 24
            if pos == 0:
                pitch = root
            elif pos == meter - 1:
                pitch = nxt[0] - 24 + (1 if rng.random() < 0.5 else -1)
            else:
                pitch = int(rng.choice(chord[1:])) - 24
            track.add(v.note("upright", pitch, beat_s * 0.95), t, 0.7)
            if pos in (0, 2) and rng.random() < 0.6:
                comp_t = t if rng.random() < 0.5 else t + beat_s * genre.swing
                for p in chord:
                    track.add(v.note("piano", p, beat_s * 0.6), comp_t, 0.12)
    return {"key": int(tonic), "mode": mode}


# --------------------------------------------------------------------------------------------
# Dance
# --------------------------------------------------------------------------------------------


def _pose_vector(pose: Pose, index: dict[str, int], dim: int) -> np.ndarray:
    out = np.zeros(dim)
    for name, value in pose.items():
        out[index[name]] += value
    return out


def _ease(u: np.ndarray, kind: str) -> np.ndarray:
    if kind == "cosine":
        return 0.5 - 0.5 * np.cos(np.pi * u)
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


_EASE_PEAK = {"cosine": np.pi / 2, "quintic": 1.875}  # max d(ease)/du


def _dance(genre: Genre, rng: np.random.Generator, beats: np.ndarray, beat_s: float, n_frames: int) -> tuple[np.ndarray, list]:
    robot = g1()
    dim = robot.num_dof
    index = {name.removesuffix("_joint"): i for i, name in enumerate(robot.joint_names)}
    meter = genre.meter
    energy = genre.amplitude * rng.uniform(0.85, 1.1)
    end_t = (n_frames - 1) / FPS

    # schedule moves on the beat grid: a move never crosses a bar line unless it is a whole
    # number of bars starting on a downbeat
    schedule = []  # (name, start beat, n beats, keyframes)
    b, prev = 0, None
    n_beats = len(beats)
    while b < n_beats:
        room = meter - b % meter
        if prev is not None and prev[0].lengths and rng.random() < 0.35 and (prev[1] <= room or (b % meter == 0 and prev[1] % meter == 0)):
            move, length = prev
        else:
            options = [(m, L) for m in genre.moves for L in m.lengths if L <= room or (b % meter == 0 and L % meter == 0)]
            move, length = options[int(rng.integers(len(options)))]
        side = 1 if rng.random() < 0.5 else -1
        keys = move.fn(length, side, rng)
        schedule.append((move.name, b, length, keys))
        prev = (move, length)
        b += length

    times, poses = [0.0], [np.zeros(dim)]
    for name, start, length, keys in schedule:
        for offset, pose in keys:
            k = start + offset
            if k >= n_beats:
                continue
            t = float(beats[0] + k * beat_s)
            if t >= end_t - 0.05:
                continue
            accent = ACCENT if (int(np.floor(k)) % meter == 0 and float(offset).is_integer()) else OFFBEAT
            ramp = np.clip((t - beats[0]) / EASE_SECONDS, 0.0, 1.0) * np.clip((end_t - 0.1 - t) / EASE_SECONDS, 0.0, 1.0)
            ramp = ramp * ramp * (3 - 2 * ramp)
            times.append(t)
            poses.append(_pose_vector(pose, index, dim) * (energy * accent * ramp))
    times.append(end_t)
    poses.append(np.zeros(dim))
    times_arr = np.asarray(times)
    offsets = np.asarray(poses)

    # limits (on absolute angles) and a per-segment speed cap, both by shrinking a whole pose
    # (or a whole step between poses) uniformly: linear couplings such as the flat-foot knee
    # bend survive, and each eased segment (a convex blend of its two ends) stays in the box
    lo = robot.lower - robot.default_pos + LIMIT_MARGIN
    hi = robot.upper - robot.default_pos - LIMIT_MARGIN
    with np.errstate(divide="ignore", invalid="ignore"):
        room = np.where(offsets > 0, hi / offsets, np.where(offsets < 0, lo / offsets, np.inf))
    offsets = offsets * np.minimum(1.0, room.min(axis=1))[:, None]
    peak = _EASE_PEAK[genre.ease]
    for k in range(1, len(offsets)):
        cap = MAX_JOINT_SPEED * (times_arr[k] - times_arr[k - 1]) / peak
        step = offsets[k] - offsets[k - 1]
        biggest = np.abs(step).max()
        if biggest > cap:
            offsets[k] = offsets[k - 1] + step * (cap / biggest)
    offsets[-1] = 0.0  # the ramp already brought it within the cap of zero

    t = np.arange(n_frames) / FPS
    seg = np.clip(np.searchsorted(times_arr, t, side="right") - 1, 0, len(times_arr) - 2)
    u = np.clip((t - times_arr[seg]) / (times_arr[seg + 1] - times_arr[seg]), 0.0, 1.0)
    w = _ease(u, genre.ease)[:, None]
    q = offsets[seg] + w * (offsets[seg + 1] - offsets[seg])
    dof = robot.default_pos[None, :] + q
    moves = [[name, round(float(beats[0] + start * beat_s), 4), int(length)] for name, start, length, _ in schedule]
    return dof.astype(np.float32), moves


# --------------------------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------------------------


def synthesize_clip(rng: np.random.Generator, genre: str, duration: float, group: str = "music-dance") -> Sample:
    """One clip of ``genre`` lasting ``duration`` seconds (rounded to whole 30 fps frames)."""
    spec = GENRES[genre]
    n_frames = max(round(duration * FPS), 2)
    seconds = n_frames / FPS
    tempo = float(rng.uniform(*spec.tempo))
    beat_s = 60.0 / tempo
    first = float(rng.uniform(0.1, 0.4))
    beats = np.arange(first, seconds - 1e-6, beat_s)
    track = _Track(n_frames * HOP)
    extra = _arrange(spec, rng, track, beats, beat_s)
    audio = track.x
    peak = float(np.abs(audio).max())
    audio = (audio * (PEAK / peak)).astype(np.float32) if peak > 0 else audio
    dof, moves = _dance(spec, rng, beats, beat_s, n_frames)
    labels = {
        "genre": genre,
        "tempo": round(tempo, 3),
        "meter": spec.meter,
        "beats": [round(float(b), 4) for b in beats],
        "downbeats": [round(float(b), 4) for b in beats[:: spec.meter]],
        "moves": moves,  # [name, start time (s), beats]
        **extra,
    }
    texts = [f"a {spec.display} dance", f"dancing {spec.display} at {tempo:.0f} bpm"]
    motion = MotionClip(dof_pos=dof, fps=FPS, meta={"source": "music_dance", "genre": genre})
    return Sample(modality="music", group=group, motion=motion, texts=texts, verbs=["dance"],
                  audio=audio, audio_sr=SAMPLE_RATE, labels=labels)


def generate_music_samples(
    rng: np.random.Generator,
    n_clips: int,
    duration_range: tuple[float, float] = (10.0, 30.0),
    genres: tuple[str, ...] | list[str] | None = None,
) -> list[Sample]:
    """``n_clips`` music-dance clips, genres balanced (each block of clips is a shuffled pass over
    the genres), durations uniform in ``duration_range``. Deterministic in the rng state."""
    names = tuple(genres) if genres is not None else GENRE_NAMES
    for name in names:
        if name not in GENRES:
            raise ValueError(f"unknown genre {name!r}; known: {', '.join(GENRE_NAMES)}")
    order: list[str] = []
    while len(order) < n_clips:
        order.extend(names[i] for i in rng.permutation(len(names)))
    samples = []
    for i in range(n_clips):
        duration = float(rng.uniform(*duration_range))
        samples.append(synthesize_clip(rng, order[i], duration, group=f"music-{i:05d}"))
    return samples


__all__ = ["GENRES", "GENRE_NAMES", "SAMPLE_RATE", "Genre", "Move", "generate_music_samples", "synthesize_clip"]
