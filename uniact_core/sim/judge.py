"""The judge: steps one tracker's controller in the core's G1 simulation and decides, by the one
fall rule, whether the robot fell — whatever the tracker believes.

A tracker runs in the judge's process and could reach its simulation (Python hides nothing). The
judge fingerprints the simulation after each of its own steps and checks it before the next and
after every call into the tracker: any change it did not make voids the run (:class:`TamperError`).
``isolate=True`` runs the controller in a process of its own that sees copies only
(:mod:`uniact_core.sim.isolation`).

    judge = Judge(registry_tracker)          # or registry.tracker("beyondmimic"), which wraps it
    result = judge.run(clip, seed=0)         # TrackResult: executed joints, root, errors, fall
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from uniact_core.errors import PluginError, TamperError
from uniact_core.motion import MotionClip
from uniact_core.sim.g1 import G1Sim, RobotView, SimConfig
from uniact_core.tracker import Observation, StepResult, Torques, Tracker, TrackResult

#: A reference's first frame stands on its floor when its lowest sole is this close to z = 0 (m).
START_FLOOR_M = 0.1


def _decimation(tracker: Tracker, physics_hz: float) -> int:
    ratio = float(physics_hz) / float(tracker.control_hz)
    if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
        raise PluginError(f"tracker {tracker.name!r}: control_hz {tracker.control_hz} does not divide {physics_hz:g} Hz")
    return round(ratio)


class Judge:
    """One simulated G1 driven by one :class:`~uniact_core.tracker.Tracker`.

    :meth:`reset` and :meth:`step` are the step-wise API (a streaming client feeds one reference
    frame per 50 Hz tick); :meth:`run` tracks a whole clip and stops at the first fall. The
    fall verdict is :meth:`G1Sim.fallen`, never the tracker's."""

    def __init__(self, tracker: Tracker, sim_config: SimConfig | None = None) -> None:
        if not isinstance(tracker, Tracker):
            raise PluginError(f"{tracker!r} is not a uniact_core.tracker.Tracker")
        config = sim_config or SimConfig()
        decimation = _decimation(tracker, config.physics_hz)
        if config.decimation != decimation:
            config = replace(config, decimation=decimation)
        self.tracker = tracker
        self.sim = G1Sim(config)
        self.robot = RobotView(self.sim)
        self._prev_ref: np.ndarray | None = None
        self._step = 0
        self._fingerprint: dict[str, bytes] | None = None

    # the tracker's identity, so callers can treat a judged tracker as the tracker
    @property
    def name(self) -> str:
        return self.tracker.name

    @property
    def control_hz(self) -> float:
        return float(self.tracker.control_hz)

    def weights(self) -> dict[str, str] | None:
        return self.tracker.weights()

    def _state(self, fell: bool) -> StepResult:
        s = self.sim
        return StepResult(s.dof_pos(), s.root_pos(), s.root_quat(), fell, s.last_fall_reason if fell else None)

    def _seal(self) -> None:
        self._fingerprint = self.sim.fingerprint()

    def _check_untouched(self, when: str) -> None:
        """Raise :class:`TamperError` if the simulation changed since the judge last sealed it."""
        if self._fingerprint is None:
            return
        now = self.sim.fingerprint()
        changed = sorted(k for k, v in now.items() if self._fingerprint.get(k) != v)
        if changed:
            raise TamperError(f"tracker {self.name!r} changed the judge's simulation {when} "
                              f"({', '.join(changed)}): the run is void")  # fmt: skip

    def reset(self, initial_dof_pos: np.ndarray | None = None, seed: int | None = None,
              root_quat: np.ndarray | None = None) -> StepResult:  # fmt: skip
        """Stand the robot on the floor in ``initial_dof_pos`` (default pose) — tilted as the
        reference's pelvis when its ``root_quat`` is given — and reset the tracker."""
        gains = self.tracker.gains()
        self.sim.set_gains(*(gains if gains is not None else (None, None)))
        self.sim.reset(initial_dof_pos, seed=seed, root_quat=root_quat)
        self._seal()
        self.tracker.reset(seed)
        self._check_untouched("in reset()")
        self._prev_ref = None
        self._step = 0
        return self._state(False)

    def _ref_vel(self, ref: np.ndarray, vel: np.ndarray | None) -> np.ndarray:
        if vel is not None:
            out = np.asarray(vel, dtype=np.float64)
        elif self._prev_ref is None:
            out = np.zeros(29)
        else:
            out = (ref - self._prev_ref) * self.control_hz
        self._prev_ref = ref.copy()
        return out

    def step(self, reference_dof_pos: np.ndarray, reference_dof_vel: np.ndarray | None = None,
             reference_root_pos: np.ndarray | None = None, reference_root_quat: np.ndarray | None = None) -> StepResult:
        """One control step towards one reference frame ``[29]`` (velocity by finite
        differences when not given), then the fall rule. The reference root (its own world
        frame), when given, is passed on to the tracker; the fall rule reads only its orientation
        (the reference's lean), never its position."""
        ref = np.asarray(reference_dof_pos, dtype=np.float64)
        vel = self._ref_vel(ref, reference_dof_vel)
        root_pos = None if reference_root_pos is None else np.asarray(reference_root_pos, dtype=np.float64)
        root_quat = None if reference_root_quat is None else np.asarray(reference_root_quat, dtype=np.float64)
        self._check_untouched("between control steps")
        action = self.tracker.act(Observation(self.robot, ref, vel, self._step, root_pos, root_quat))
        self._check_untouched("in act()")
        if isinstance(action, Torques):
            self.sim.step_torques(action.tau)
        else:
            target = np.asarray(action, dtype=np.float64)
            if target.shape != (29,) or not np.isfinite(target).all():
                raise PluginError(f"tracker {self.name!r} returned PD targets of shape {target.shape} (need 29 finite values)")
            self.sim.step(target)
        self._step += 1
        fell = self.sim.fallen(ref, root_quat)
        self._seal()
        return self._state(fell)

    def start_tilt(self, ref: MotionClip) -> np.ndarray | None:
        """The root orientation to stand the robot in: the reference's first one when its feet are
        on its floor there (lowest sole within :data:`START_FLOOR_M` of z = 0), else ``None``
        (upright). Some captures open on a glitch — a pelvis 1.8 m up and rolled 49° — and
        standing the robot in that is no more right than standing a 36° lean upright."""
        if ref.root_pos is None or ref.root_quat is None:
            return None
        sole = float(self.sim.kinematics.feet_heights(ref.dof_pos[0], ref.root_pos[0], ref.root_quat[0]).min())
        return np.asarray(ref.root_quat[0], dtype=np.float64) if abs(sole) <= START_FLOOR_M else None

    def run(self, reference: MotionClip, seed: int | None = None) -> TrackResult:
        """Track a whole clip, resampled to ``control_hz``; stops at the first fall."""
        ref = reference.resample(self.control_hz)
        vel = ref.dof_vel()
        self.reset(ref.dof_pos[0], seed=seed, root_quat=self.start_tilt(ref))
        rows, errors = [], []
        fall_step, reason = None, None
        for t in range(ref.num_frames):
            root = (None, None) if ref.root_pos is None or ref.root_quat is None else (ref.root_pos[t], ref.root_quat[t])
            state = self.step(ref.dof_pos[t], vel[t], *root)
            rows.append(state)
            errors.append(float(np.abs(state.dof_pos - ref.dof_pos[t]).mean()))
            if state.fell:
                fall_step, reason = t, state.reason
                break
        info = {"tracker": self.name} | ({"fall_reason": reason} if reason else {})
        return TrackResult(
            dof_pos=np.stack([r.dof_pos for r in rows]),
            root_pos=np.stack([r.root_pos for r in rows]),
            root_quat=np.stack([r.root_quat for r in rows]),
            joint_error=np.asarray(errors),
            fell=fall_step is not None,
            fall_step=fall_step,
            info=info,
        )


def track(tracker: Tracker, reference: MotionClip, seed: int | None = 0, sim_config: SimConfig | None = None) -> TrackResult:
    """Judge ``tracker`` on one clip (a fresh simulation)."""
    return Judge(tracker, sim_config).run(reference, seed=seed)
