"""Convention self-check for any tracker: the most common reason a peer's policy falls in someone
else's MuJoCo is a convention that differs (a joint sign or order, a default pose, an action
scale, gains), and it shows on the simplest references.

Two probes, judged by the core as any run:

1. **stand**: the default pose for 5 s. A joint whose executed position drifts from it, or whose
   PD target sits at its limit, is reported.
2. **mirrored arm wave**: both arms wave in mirror image (shoulder roll, shoulder pitch, elbow; the
   left side's motion is the right side's with the roll mirrored). Per joint, the executed motion's
   correlation with the reference's: a negative one means the joint moves the wrong way (a sign or
   a left/right swap); a joint whose target or torque saturates most of the time is reported too.

    report(check(registry.tracker("twist2")))
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.tracker import Torques, Tracker

STAND_S = 5.0
WAVE_S = 6.0
#: a standing joint further than this from its reference is reported (rad)
DRIFT_RAD = 0.15
#: a waved joint whose executed motion correlates below this with the reference moves the wrong way
WRONG_WAY_R = 0.0
#: share of control steps at the limit that counts as saturated
SATURATED_SHARE = 0.5
#: (joint, amplitude rad, frequency Hz) of the left arm; the right arm mirrors it
WAVE = (("shoulder_roll", 0.5, 0.5), ("shoulder_pitch", -0.6, 0.5), ("elbow", 0.5, 1.0))
_MIRRORED = {"shoulder_roll"}  # roll flips sign left to right; pitch and elbow do not


def stand_clip(seconds: float = STAND_S, fps: float = 50.0) -> MotionClip:
    spec = g1()
    return MotionClip(np.tile(np.asarray(spec.default_pos, dtype=np.float64), (int(seconds * fps), 1)), fps)


def wave_clip(seconds: float = WAVE_S, fps: float = 50.0) -> MotionClip:
    """Both arms wave in mirror image, starting and ending on the default pose."""
    spec = g1()
    t = np.arange(int(seconds * fps)) / fps
    envelope = np.sin(np.pi * t / t[-1]) ** 2
    dof = np.tile(np.asarray(spec.default_pos, dtype=np.float64), (len(t), 1))
    for joint, amplitude, hz in WAVE:
        motion = amplitude * envelope * np.sin(2 * np.pi * hz * t)
        dof[:, spec.index(f"left_{joint}_joint")] += motion
        dof[:, spec.index(f"right_{joint}_joint")] += -motion if joint in _MIRRORED else motion
    return MotionClip(spec.clip(dof), fps)


@dataclass
class ConventionReport:
    tracker: str
    stand_fell: bool
    wave_fell: bool
    drift: dict[str, float] = field(default_factory=dict)  # joint → mean |q − q_ref| standing (rad)
    wrong_way: dict[str, float] = field(default_factory=dict)  # joint → correlation on the wave
    saturated: dict[str, float] = field(default_factory=dict)  # joint → share of steps at a limit
    correlation: dict[str, float] = field(default_factory=dict)  # every waved joint

    @property
    def ok(self) -> bool:
        return not (self.stand_fell or self.wave_fell or self.drift or self.wrong_way or self.saturated)


class _Recorder(Tracker):
    """Wraps a controller and records each PD target it returns."""

    def __init__(self, inner: Tracker) -> None:
        self.inner, self.name, self.control_hz = inner, inner.name, inner.control_hz
        self.targets: list[np.ndarray] = []

    def reset(self, seed=None):
        self.targets = []
        self.inner.reset(seed)

    def gains(self):
        return self.inner.gains()

    def act(self, obs):
        action = self.inner.act(obs)
        if not isinstance(action, Torques):  # torques have no joint limit to saturate against
            self.targets.append(np.asarray(action, dtype=np.float64))
        return action


def _saturation(targets: np.ndarray, lower: np.ndarray, upper: np.ndarray, margin: float = 1e-3) -> np.ndarray:
    return ((targets <= lower + margin) | (targets >= upper - margin)).mean(axis=0)


def check(judge, seed: int | None = 0) -> ConventionReport:
    """Run both probes through ``judge`` (a :class:`~uniact_core.sim.Judge`, e.g.
    ``registry.tracker(name)``) and report what looks wrong."""
    from uniact_core.sim.judge import Judge

    spec = g1()
    recorder = _Recorder(judge.tracker)
    probe = Judge(recorder, judge.sim.config)
    lower, upper = np.asarray(spec.lower), np.asarray(spec.upper)
    stand = probe.run(stand_clip(), seed=seed)
    report = ConventionReport(judge.name, stand.fell, False)
    ref = np.asarray(spec.default_pos)
    error = np.abs(stand.dof_pos - ref).mean(axis=0)
    report.drift = {spec.joint_names[j]: round(float(error[j]), 3) for j in np.flatnonzero(error > DRIFT_RAD)}
    targets = list(recorder.targets)
    wave = wave_clip()
    result = probe.run(wave, seed=seed)
    report.wave_fell = result.fell
    n = len(result.dof_pos)
    for joint, _, _ in WAVE:
        for side in ("left", "right"):
            name = f"{side}_{joint}_joint"
            j = spec.index(name)
            a, b = wave.dof_pos[:n, j] - wave.dof_pos[:n, j].mean(), result.dof_pos[:, j] - result.dof_pos[:, j].mean()
            r = float((a * b).sum() / max(np.linalg.norm(a) * np.linalg.norm(b), 1e-12))
            report.correlation[name] = round(r, 3)
            if r < WRONG_WAY_R:
                report.wrong_way[name] = round(r, 3)
    if targets and recorder.targets:
        share = np.maximum(_saturation(np.stack(targets), lower, upper), _saturation(np.stack(recorder.targets), lower, upper))
        report.saturated = {spec.joint_names[j]: round(float(share[j]), 2) for j in np.flatnonzero(share > SATURATED_SHARE)}
    return report


def report(r: ConventionReport) -> str:
    """One line per finding, then a verdict."""
    lines = [f"{r.tracker}: stand 5 s {'FELL' if r.stand_fell else 'up'}, mirrored arm wave {'FELL' if r.wave_fell else 'up'}"]
    lines += [f"  drifts standing: {name} {err:.3f} rad from the default pose" for name, err in r.drift.items()]
    lines += [f"  moves the wrong way: {name} (correlation {c:+.2f} with the reference)" for name, c in r.wrong_way.items()]
    lines += [f"  saturates: {name} at its joint limit {share:.0%} of the steps" for name, share in r.saturated.items()]
    waved = ", ".join(f"{k.removesuffix('_joint')} {v:+.2f}" for k, v in r.correlation.items())
    lines.append(f"  wave correlation per joint: {waved}")
    findings = len(r.drift) + len(r.wrong_way) + len(r.saturated) + r.stand_fell + r.wave_fell
    lines.append("no findings: the conventions look consistent" if r.ok else
                 f"{findings} findings: a convention (joint sign or order, default pose, action scale, gains) "
                 "or the physics rate differs from what the policy was trained with")  # fmt: skip
    return "\n".join(lines)
