"""Preempting in place (``"cut": true``, a cutting ``stop``): what a session keeps to move its stream
back to a cut ahead of the client's playhead, and to undo a cut that sent nothing."""

from __future__ import annotations

from collections import deque
from typing import Any

import numpy as np

from uniact_core.streaming.pacing import MARGIN

# Decoder states (one per chunk boundary) and frames sent are kept this far back: 8 s of stream,
# far more than any lead.
REWIND_SECONDS = 8.0
# A stop's settle needs no model step, so a cutting stop only has to stay ahead of the client's
# cursor and the staleness of the server's estimate of it: the adaptive lead's margin, not the lead.
STOP_AHEAD = MARGIN


class Rewind:
    """One session's rewind state.

    ``skip``: decoded frames of the new instruction that fall before its cut (not sent);
    ``cut_pending``: the next frame sent replaces the client's frames from its seq on;
    ``undo``: the stream before the last cut, until a frame after it goes out.
    """

    def __init__(self, fps: float):
        self.keep = int(REWIND_SECONDS * fps)
        self.snapshots: deque[tuple[int, Any, tuple[int, ...]]] = deque()  # (seq, decoder state, history)
        self.sent: deque[tuple[int, np.ndarray]] = deque()
        self.skip = 0
        self.cut_pending = False
        self.undo: tuple | None = None

    def boundary(self, seq: int, decoder, history) -> None:
        """A chunk fully sent: its decoder state is where a later cut can restart."""
        if not hasattr(decoder, "state"):  # a target whose stream decoder cannot rewind
            return
        self.snapshots.append((seq, decoder.state(), tuple(history)))
        while self.snapshots and self.snapshots[0][0] < seq - self.keep:
            self.snapshots.popleft()
        while self.sent and self.sent[0][0] < seq - self.keep:
            self.sent.popleft()

    def sent_frame(self, seq: int, q: np.ndarray) -> None:
        self.cut_pending, self.undo = False, None
        self.sent.append((seq, q))

    def find(self, earliest: int, seq: int) -> tuple[int, int, Any, tuple[int, ...], tuple[np.ndarray, np.ndarray]] | None:
        """The cut for motion that can start at frame ``earliest`` at the soonest, with the stream
        at ``seq``: ``(cut, boundary, decoder state and history at the boundary, the two frames
        sent before the cut)``, the boundary being the last one at or before the cut. None when
        nothing sent can be replaced there."""
        cut = max(earliest, self.sent[0][0] + 2 if self.sent else 0)
        if cut >= seq:
            return None
        boundaries = [snap for snap in self.snapshots if snap[0] <= cut]
        if not boundaries:
            return None
        boundary, state, history = boundaries[-1]
        sent = {s: q for s, q in self.sent}
        if cut - 2 not in sent or cut - 1 not in sent:
            return None
        return cut, boundary, state, history, (sent[cut - 2], sent[cut - 1])

    def cut(self, cut: int, boundary: int, stream: tuple) -> None:
        """Make a :meth:`find` result the stream's: ``stream`` is the session's own state before
        it, handed back by :meth:`restore`."""
        self.undo = (stream, list(self.snapshots), list(self.sent))
        while self.snapshots and self.snapshots[-1][0] > boundary:
            self.snapshots.pop()
        while self.sent and self.sent[-1][0] >= cut:
            self.sent.pop()
        self.skip, self.cut_pending = cut - boundary, True

    def restore(self) -> tuple | None:
        """Undo the last cut (its instruction sent no frame after it): the session's state from
        before it, or None when there is nothing to undo."""
        if self.undo is None:
            return None
        stream, snapshots, sent = self.undo
        self.skip, self.cut_pending, self.undo = 0, False, None
        self.snapshots, self.sent = deque(snapshots), deque(sent)
        return stream

    def drop_skipped(self, frames: np.ndarray) -> np.ndarray:
        """After a cut the decoder restarted at the chunk boundary before it: its frames up to the
        cut are not sent again."""
        skip, self.skip = min(self.skip, len(frames)), max(0, self.skip - len(frames))
        return frames[skip:]
