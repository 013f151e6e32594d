"""Where a session's client is in the stream, as the server estimates it (:class:`Playhead`):
the client's own reports, advanced in real time, never ahead of real time or of the frames sent."""

from __future__ import annotations

import math
import time
from collections import deque


class Playhead:
    """The estimate, in stream seconds. Reports come in on the event loop thread (:meth:`report`);
    the session's worker advances it (:meth:`advance`) at every pacing step."""

    def __init__(self) -> None:
        self.estimate: float | None = None  # None until the first frame is paced
        self.at = 0.0  # monotonic time of the estimate
        # Where a client playing in real time can be at most (stream seconds, at `at`): the
        # estimate without the client's reports. A report may hold the estimate back, never past it.
        self.ceiling = 0.0
        self.reported: tuple[float, float] | None = None  # (client playhead, monotonic time received)
        self.starved: deque[tuple[float, float]] = deque(maxlen=512)  # (when, seconds the client had nothing)

    def report(self, played: float) -> None:
        """The client's own playhead; adopted at the next :meth:`advance`."""
        self.reported = (played, time.monotonic())

    def start(self, frame_time: float, now: float) -> None:
        """The stream's first frame: the client is taken to be playing it."""
        self.estimate, self.ceiling, self.at = frame_time, frame_time, now

    def advance(self, now: float, last_emitted: float, count_starving: bool = True) -> float:
        """The estimate at ``now``, ``last_emitted`` the newest frame's time; while it would run
        past that frame the client had nothing to play (recorded in ``starved`` when counted)."""
        if self.estimate is None:
            return -math.inf
        ceiling = self.ceiling + (now - self.at)  # played in real time since the last estimate
        reported, self.reported = self.reported, None
        if reported is not None:  # the client's word replaces the real-time estimate ...
            played, at = reported
            advanced = played + (now - at)
        else:
            advanced = self.estimate + (now - self.at)
        # ... but it cannot have played faster than real time: a report beyond that (playhead 1e308
        # every 5 ms got motion at 2.9x real time) is held at what real time allows
        advanced = min(advanced, ceiling)
        if advanced > last_emitted and count_starving:  # the client ran out of motion mid-instruction
            self.starved.append((now, advanced - last_emitted))
        self.estimate = min(advanced, last_emitted)
        self.ceiling = min(ceiling, last_emitted)
        self.at = now
        return self.estimate
