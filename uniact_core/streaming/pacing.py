"""Adaptive lead: how much motion the server keeps ahead of the client's playhead.

The client underruns when producing the next chunk (its tokens, the decoder push, for a new
instruction also its prompt) takes longer than the motion still ahead of the playhead. So the
lead only has to cover the slowest production time, not a fixed 0.15 s: the server measures
every chunk's production time (wall clock, so model-lock waits behind other sessions and a busy
machine count) and sizes the lead as ``SAFETY x`` its high quantile plus ``MARGIN``, between
``FLOOR`` and the configured ``--lead`` (the ceiling). Every new instruction waits behind the
lead, so a smaller one is a shorter delay (docs/STREAMING.md, "Pacing").
"""

from __future__ import annotations

import math
import threading
from collections import deque

import numpy as np

#: Samples kept (chunks; 256 chunks of 2 tokens are ~34 s of motion): old enough to include the
#: last load spike, recent enough to shrink again after it.
WINDOW = 256
#: Until this many chunks are measured the ceiling applies (a cold start is the slowest part).
MIN_SAMPLES = 16
QUANTILE = 99.0
SAFETY = 1.5  # one chunk 1.5x slower than the 99th percentile seen is still covered
#: Two 50 Hz control ticks: the client's cursor moves in 20 ms steps and the server's estimate of
#: it is one report period stale, advanced in real time; plus the socket's own jitter.
MARGIN = 0.04
FLOOR = 0.06


class AdaptiveLead:
    """Chunk production times of one server (all sessions: they share the model lock) → the lead."""

    def __init__(self, ceiling: float, floor: float = FLOOR, window: int = WINDOW):
        self.ceiling = ceiling
        self.floor = min(floor, ceiling)
        self._samples: deque[float] = deque(maxlen=window)
        self._lock = threading.Lock()
        self._value = ceiling
        self.peak = 0.0  # largest production time seen (s)

    def add(self, seconds: float) -> None:
        """One chunk's production time: from the previous chunk's last frame sent to this one's
        frames ready (instruction switches included)."""
        if not math.isfinite(seconds) or seconds < 0:
            return
        with self._lock:
            self._samples.append(seconds)
            self.peak = max(self.peak, seconds)
            if len(self._samples) >= MIN_SAMPLES and math.isfinite(self.ceiling):
                need = SAFETY * float(np.percentile(self._samples, QUANTILE)) + MARGIN
                self._value = min(self.ceiling, max(self.floor, need))

    def __len__(self) -> int:
        return len(self._samples)

    @property
    def value(self) -> float:
        """The lead in seconds (the ceiling until MIN_SAMPLES chunks are measured; inf stays inf)."""
        return self._value

    def as_dict(self) -> dict[str, float | int]:
        with self._lock:
            samples = list(self._samples)
        q = lambda p: round(1000 * float(np.percentile(samples, p)), 2) if samples else None
        return {"lead_s": round(self._value, 4), "ceiling_s": self.ceiling, "chunks": len(samples),
                "production_ms_median": q(50), "production_ms_p99": q(QUANTILE), "production_ms_max": round(1000 * self.peak, 2)}  # fmt: skip
