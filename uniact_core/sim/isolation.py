"""A tracker in a process of its own: it receives copies of what it observes and returns actions,
so it cannot reach the judge's simulation at all (``uniact track --isolate``).

In the judge's process a tracker is an :class:`IsolatedTracker`, a proxy that sends each
:class:`~uniact_core.tracker.Observation` as plain arrays through a pipe; the child rebuilds it
around a :class:`RobotSnapshot` (the same reads as :class:`~uniact_core.sim.g1.RobotView`, from the
copies) and calls the real controller. The factory travels by reference (its module is imported in
the child), so any registered tracker can be isolated. The child is a fresh interpreter
(``python -m uniact_core.sim.isolation``), so the caller's script is never re-imported.
"""

from __future__ import annotations

import os
import subprocess
import sys
import weakref
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from uniact_core.errors import PluginError
from uniact_core.sim.g1 import ReferenceFK
from uniact_core.tracker import Observation, Torques, Tracker

#: seconds the child may take to import and build its tracker, and to answer one call
START_TIMEOUT_S = 120.0
CALL_TIMEOUT_S = 30.0
_STATE = ("dof_pos", "dof_vel", "root_pos", "root_quat", "ang_vel_b", "lin_vel_b", "torso_quat")


class RobotSnapshot:
    """What a tracker may read of the robot, from copies sent by the judge (no simulation here)."""

    def __init__(self) -> None:
        self._state: dict[str, np.ndarray] = {}
        self._time = 0.0
        self._fk: ReferenceFK | None = None

    def update(self, state: dict[str, Any]) -> None:
        self._state = {k: np.asarray(state[k], dtype=np.float64) for k in _STATE}
        self._time = float(state["time"])

    def dof_pos(self) -> np.ndarray:
        return self._state["dof_pos"].copy()

    def dof_vel(self) -> np.ndarray:
        return self._state["dof_vel"].copy()

    def root_pos(self) -> np.ndarray:
        return self._state["root_pos"].copy()

    def root_quat(self) -> np.ndarray:
        return self._state["root_quat"].copy()

    def ang_vel_b(self) -> np.ndarray:
        return self._state["ang_vel_b"].copy()

    def lin_vel_b(self) -> np.ndarray:
        return self._state["lin_vel_b"].copy()

    def torso_quat(self) -> np.ndarray:
        return self._state["torso_quat"].copy()

    def reference_frame(self, ref_dof_pos: np.ndarray, ref_root_quat: np.ndarray | None = None) -> dict:
        if self._fk is None:
            self._fk = ReferenceFK()
        return {k: v.copy() for k, v in self._fk.frame(ref_dof_pos, ref_root_quat).items()}

    @property
    def time(self) -> float:
        return self._time


def _serve(conn, factory: Callable[..., Tracker], options: dict[str, Any]) -> None:
    """The child: build the tracker, then answer ``reset`` / ``act`` until ``close``."""
    try:
        if factory is None:  # sent first, through the pipe
            factory, options = conn.recv()
        tracker = factory(**options)
        if not isinstance(tracker, Tracker):
            raise PluginError(f"the factory returned {tracker!r}, not a uniact_core.tracker.Tracker")
        conn.send(("ready", {"name": tracker.name, "control_hz": float(tracker.control_hz),
                             "gains": tracker.gains(), "weights": tracker.weights()}))  # fmt: skip
    except Exception as exc:  # noqa: BLE001 - reported to the judge, which raises it there
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
        return
    robot = RobotSnapshot()
    while True:
        try:
            message = conn.recv()
        except EOFError:
            return
        kind = message[0]
        if kind == "close":
            return
        try:
            if kind == "reset":
                tracker.reset(message[1])
                conn.send(("ok", None))
            elif kind == "act":
                robot.update(message[1])
                action = tracker.act(Observation(robot, *message[2]))
                if isinstance(action, Torques):
                    conn.send(("torques", np.asarray(action.tau, dtype=np.float64)))
                else:
                    conn.send(("targets", np.asarray(action, dtype=np.float64)))
        except Exception as exc:  # noqa: BLE001
            conn.send(("error", f"{type(exc).__name__}: {exc}"))


def _stop(process: subprocess.Popen, conn: _Duplex) -> None:
    if process.poll() is None:
        try:
            conn.send(("close",))
            process.wait(2.0)
        except (BrokenPipeError, OSError, subprocess.TimeoutExpired):
            process.kill()
            process.wait()
    conn.close()


class IsolatedTracker(Tracker):
    """A proxy for a tracker running in a child process (a fresh interpreter: nothing inherited)."""

    name = "isolated"

    def __init__(self, factory: Callable[..., Tracker], options: dict[str, Any] | None = None, name: str | None = None) -> None:
        to_child, from_parent = os.pipe()
        to_parent, from_child = os.pipe()
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
        self._process = subprocess.Popen(
            [sys.executable, "-m", "uniact_core.sim.isolation", str(to_child), str(from_child)],
            pass_fds=(to_child, from_child), env=env, stdin=subprocess.DEVNULL,
        )  # fmt: skip
        os.close(to_child)
        os.close(from_child)
        self._conn = _Duplex(Connection(to_parent, writable=False), Connection(from_parent, readable=False))
        # a finalizer, not __del__: it also runs at interpreter exit, before modules are torn down
        self._finalizer = weakref.finalize(self, _stop, self._process, self._conn)
        self._conn.send((factory, dict(options or {})))
        info = self._call(None, START_TIMEOUT_S)
        self.name = name or info["name"]
        self.control_hz = info["control_hz"]
        self._gains = info["gains"]
        self._weights = info["weights"]

    def _call(self, message: tuple | None, timeout: float) -> Any:
        try:
            if message is not None:
                self._conn.send(message)
            if not self._conn.poll(timeout):
                self.close()
                raise PluginError(f"isolated tracker {self.name!r} did not answer within {timeout:g} s")
            kind, value = self._conn.recv()
        except (EOFError, BrokenPipeError, ConnectionResetError):
            self.close()
            raise PluginError(f"isolated tracker {self.name!r}: its process died") from None
        if kind == "error":
            raise PluginError(f"isolated tracker {self.name!r}: {value}")
        return Torques(value) if kind == "torques" else value

    def gains(self):
        return self._gains

    def weights(self):
        return self._weights

    def reset(self, seed: int | None = None) -> None:
        self._call(("reset", seed), CALL_TIMEOUT_S)

    def act(self, obs: Observation):
        robot = obs.robot
        state = {k: getattr(robot, k)() for k in _STATE} | {"time": robot.time}
        reference = (obs.ref_dof_pos, obs.ref_dof_vel, obs.step, obs.ref_root_pos, obs.ref_root_quat)
        return self._call(("act", state, reference), CALL_TIMEOUT_S)

    def close(self) -> None:
        """Stop the child (also done when the proxy is collected, or at exit)."""
        self._finalizer()


class _Duplex:
    """Two one-way pipe connections used as one."""

    def __init__(self, reader: Connection, writer: Connection) -> None:
        self.reader, self.writer = reader, writer

    def send(self, obj: Any) -> None:
        self.writer.send(obj)

    def recv(self) -> Any:
        return self.reader.recv()

    def poll(self, timeout: float) -> bool:
        return self.reader.poll(timeout)

    def close(self) -> None:
        self.reader.close()
        self.writer.close()


if __name__ == "__main__":
    # the child: read end of the parent's pipe, write end of ours
    _serve(_Duplex(Connection(int(sys.argv[1]), writable=False), Connection(int(sys.argv[2]), readable=False)), None, {})
