"""Joint-space shaping of a session's stream where the motion changes: the cross-fade
(:class:`Seam`) at an instruction's first frames, and the settle to rest of a ``stop``."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import numpy as np

# Cross-fade at an instruction's first frames (the seam): from the previous motion's continuation
# to the new decoded motion over at least SEAM_MIN_FRAMES frames, more when they are far apart,
# so the fade itself adds at most SEAM_STEP rad per frame.
SEAM_MIN_FRAMES = 6
SEAM_MAX_FRAMES = 30
SEAM_STEP = 0.15
SEAM_DAMPING = 0.7  # the previous velocity decays by this per frame in the continuation
# Stop (docs/STREAMING.md, "Stopping"): the motion settles over SETTLE_FRAMES frames, its velocity
# damped by SEAM_DAMPING per frame (to 3 % of it), and rests on the last one.
SETTLE_FRAMES = 10


class Seam:
    """The joint-space seam at an instruction's start.

    The new prompt continues from the last motion tokens through the same decoder, but the model
    may still pick a first token far from where the motion was (measured: 0.8 rad in one frame,
    within 2 frames of a switch). For ``frames`` frames the output is a cross-fade
    ``(1 - w) * continuation + w * new`` with ``w`` rising linearly from 0: the continuation is the
    last frame sent moving on with its (clipped) velocity, damped, so the first frame continues the
    old motion and any early jump of the new one is scaled down by ``w``.
    """

    def __init__(self, last: np.ndarray, velocity: np.ndarray):
        self.last, self.velocity = last.astype(np.float32), velocity.astype(np.float32)
        self.frames = SEAM_MIN_FRAMES
        self.k = 0

    @classmethod
    def following(cls, last_two: tuple[np.ndarray, np.ndarray]) -> Seam:
        """Continuing the two newest frames sent, their velocity clipped to SEAM_STEP."""
        before, last = last_two
        return cls(last, np.clip(last - before, -SEAM_STEP, SEAM_STEP))

    @classmethod
    def into(cls, last_two: tuple[np.ndarray, np.ndarray], frames: np.ndarray) -> Seam:
        """The seam from the motion sent into an instruction's first decoded chunk ``frames``."""
        seam = cls.following(last_two)
        # Long enough that the fade's own contribution per frame, |new - continuation| / n, stays
        # under SEAM_STEP for this chunk's frames.
        gap = max(float(np.abs(frames[k] - seam.continuation(k)).max()) for k in range(len(frames)))
        seam.frames = int(min(SEAM_MAX_FRAMES, max(SEAM_MIN_FRAMES, math.ceil(gap / SEAM_STEP))))
        return seam

    def continuation(self, k: int) -> np.ndarray:
        reach = sum(SEAM_DAMPING**j for j in range(1, k + 2))  # damped velocity, k + 1 frames on
        return self.last + reach * self.velocity

    def apply(self, q: np.ndarray) -> np.ndarray:
        w = self.k / self.frames
        out = (1.0 - w) * self.continuation(self.k) + w * q
        self.k += 1
        return out.astype(np.float32)

    @property
    def done(self) -> bool:
        return self.k >= self.frames


def settle(last_two: tuple[np.ndarray, np.ndarray],
           postprocess: Callable[[np.ndarray], np.ndarray] | None) -> Iterator[tuple[np.ndarray, bool]]:  # fmt: skip
    """A stop's SETTLE_FRAMES frames after the two newest sent, as ``(frame, rest)``: the motion's
    continuation (:meth:`Seam.continuation`, kept in the target's joint limits by ``postprocess``),
    then the last one repeated with ``rest`` true, so the client holds still on it."""
    seam = Seam.following(last_two)
    q = last_two[1]
    for k in range(SETTLE_FRAMES):
        rest = k == SETTLE_FRAMES - 1
        if not rest:
            q = seam.continuation(k)
            q = postprocess(q[None])[0].astype(np.float32) if postprocess is not None else q
        yield q, rest
