"""``uniact serve``: a WebSocket motion server (asyncio + ``websockets``).

One :class:`Session` per connection. Its worker thread tokenizes instructions, generates motion
tokens (the shared model under one lock, token by token, so sessions interleave), decodes them
with the session's own causal :class:`~uniact_fsq.autoencoder.ChunkedDecoder` every
``chunk`` tokens and hands frames to the event loop through a bounded queue. A new instruction
preempts the current one at the next token and starts from the last 10 generated motion tokens
(``history``), pushed into the *same* decoder, so the joint stream stays continuous.

Pacing: the server keeps at most ``lead`` seconds of motion ahead of its estimate of the client's
playhead (which advances in real time and, like the client's cache, stops while no frame is
available). That bounds the client cache, and so the delay of a new instruction. A slow client
fills the per-session queue; then the worker blocks (generation pauses) until the queue drains.

Every protocol violation is answered by an ``error`` event and a log line; the session goes on.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import hmac
import itertools
import json
import logging
import math
import os
import re
import threading
import time
import weakref
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core import limits
from uniact_core.errors import UniactError, UniactInputError
from uniact_core.generator.sequences import HISTORY_TOKENS
from uniact_core.paths import path_problem, shown
from uniact_core.streaming.pacing import FLOOR, MARGIN, AdaptiveLead
from uniact_core.streaming.protocol import (
    DEFAULT_HOST,
    DEFAULT_IDLE_TIMEOUT,
    DEFAULT_LEAD,
    DEFAULT_PORT,
    FLAG_CUT,
    FLAG_INSTRUCTION_START,
    FLAG_REST,
    pack_frame,
)
from uniact_core.tokenizer import MessageContext

log = logging.getLogger("uniact.streaming")

LOOPBACK = {"127.0.0.1", "localhost", "::1"}
MAX_SESSIONS_CEILING = 64  # never more, whatever the measurement says (threads, sockets, queues)
# Share of the measured generation rate sessions may claim: the rest is the event loop sending
# frames, JSON, the clients' own reports, and jitter (docs/STREAMING.md, "Admission control").
CAPACITY_HEADROOM = 0.6
# While serving: a session whose client (by the server's playhead estimate) had nothing to play
# for more than this share of the last STARVING_WINDOW seconds is falling behind real time, and
# no new session is admitted until it recovers.
STARVING_SHARE = 0.1
STARVING_WINDOW = 3.0
# Cross-fade at an instruction's first frames (the seam): from the previous motion's continuation
# to the new decoded motion over at least SEAM_MIN_FRAMES frames, more when they are far apart,
# so the fade itself adds at most SEAM_STEP rad per frame.
SEAM_MIN_FRAMES = 6
SEAM_MAX_FRAMES = 30
SEAM_STEP = 0.15
SEAM_DAMPING = 0.7  # the previous velocity decays by this per frame in the continuation
# Preempting in place (instruct "cut": true): decoder states kept, one per chunk boundary, and
# frames sent, for rewinding to a cut. 8 s of stream, far more than any lead.
REWIND_SECONDS = 8.0
# Stop (docs/STREAMING.md, "Stopping"): the motion settles over SETTLE_FRAMES frames, its velocity
# damped by SEAM_DAMPING per frame (to 3 % of it), and rests on the last one. The settle needs no
# model step, so a cutting stop only has to stay ahead of the client's cursor and the staleness of
# the server's estimate of it: STOP_AHEAD (the adaptive lead's margin), not the lead.
SETTLE_FRAMES = 10
STOP_AHEAD = MARGIN


@dataclass
class ServerConfig:
    host: str = DEFAULT_HOST
    port: int = DEFAULT_PORT
    token: str | None = None
    allowed_root: Path | None = None  # None: file paths are refused
    chunk: int = 2  # tokens per decoder push
    lead: float = DEFAULT_LEAD  # seconds of motion the server may run ahead of the client playhead
    # True: `lead` is the ceiling, the lead used is sized from measured chunk production times
    # (uniact_core.streaming.pacing); False: always `lead`.
    adaptive_lead: bool = True
    queue_size: int = 64  # messages per session (frames + events)
    max_sessions: int | None = None  # None: as many as the measured generation rate serves in real time
    max_message_bytes: int = 16 * 2**20  # application limit -> error event
    max_text_chars: int = 1000
    max_audio_seconds: float = 120.0
    max_trajectory_points: int = 10_000
    max_seconds: float = 60.0  # longest motion one instruction may ask for
    default_seconds: float = 8.0
    auth_timeout: float = 5.0
    # A connection with nothing received or sent for this long is closed and its admission slot
    # freed: one client that connects and stays silent held its slot forever (inf: never).
    idle_timeout: float = DEFAULT_IDLE_TIMEOUT
    temperature: float = 0.8
    guidance: float | None = None  # classifier-free guidance of an instruction without a "guidance" field (None: none)
    search: int = 1  # verifier-guided decoding, candidates per chunk, of an instruction without a "search" field (1: none)

    @property
    def transport_max_size(self) -> int:
        """``websockets`` max_size: messages beyond this close the connection (1009)."""
        return 2 * self.max_message_bytes + 4096

    def check(self) -> None:
        if self.host not in LOOPBACK and not self.token:
            raise UniactInputError(
                f"binding {self.host} exposes the server beyond this machine: give --token SECRET "
                "(or set UNIACT_SERVE_TOKEN); clients must then present it"
            )
        if isinstance(self.chunk, bool) or not isinstance(self.chunk, int) or not 1 <= self.chunk <= 64:
            raise UniactInputError(f"--chunk must be an integer in [1, 64], got {self.chunk!r}")
        # lead: NaN would silently disable pacing (every comparison false), a negative one stalls
        # the stream after its first frame; inf is the documented "no pacing".
        self.lead = limits.number(self.lead, "--lead", 0.0, None, allow_inf=True)
        self.temperature = limits.number(self.temperature, "--temperature", 0.0, 10.0)
        self.idle_timeout = limits.number(self.idle_timeout, "--idle-timeout", 0.0, None, low_open=True, allow_inf=True)
        from uniact_core.generator.sampling import check_guidance

        self.guidance = check_guidance(self.guidance, "--guidance")
        from uniact_core.generator.search import check_search

        self.search = check_search(self.search, "--search")
        if self.max_sessions is not None and (isinstance(self.max_sessions, bool) or not isinstance(self.max_sessions, int)
                                              or not 1 <= self.max_sessions <= MAX_SESSIONS_CEILING):  # fmt: skip
            raise UniactInputError(f"--max-sessions must be an integer in [1, {MAX_SESSIONS_CEILING}], got {self.max_sessions!r}")
        if not 1 <= self.queue_size <= 4096:
            raise UniactInputError(f"queue_size must be in [1, 4096], got {self.queue_size}")
        if self.allowed_root is not None and not Path(self.allowed_root).is_dir():
            raise UniactInputError(f"--allowed-root {self.allowed_root} is not a directory")


_ABSOLUTE_PATH = re.compile(r"(^|[\s'\"(=])(/[^\s'\":()]+/[^\s'\":()]+)")


class Violation(UniactInputError):
    """A message the server refuses; answered with an error event."""


@dataclass
class Instruction:
    id: int
    fields: dict[str, Any]
    received: float  # time.monotonic() at receipt
    noticed: float | None = None  # when the busy worker first saw it waiting (stage timing)


#: Stages between an ``instruct`` received and its first motion token, in order; each is the time
#: from the previous stage's end (``InstructionTiming.stages``, ``uniact eval latency --json-out``).
STAGES = (
    "notice",  # received -> the worker sees it waiting (it was inside a model step or a pacing sleep)
    "boundary",  # -> the worker picks it up (rest of the chunk in flight, the old instruction's done)
    "encode_lock",  # -> the model lock is free for prompt encoding
    "encode",  # -> conditions encoded (text encoder, audio, trajectory)
    "started_event",  # -> ``started`` handed to the event loop (a thread hop)
    "prefill_lock",  # -> the model lock is free for the first step
    "prefill",  # -> the prompt's forward pass and the first token sampled
)


@dataclass
class InstructionTiming:
    received: float
    first_token: float | None = None
    first_frame: float | None = None
    tokens: int = 0
    frames: int = 0
    decode_s: list[float] = field(default_factory=list)
    marks: dict[str, float] = field(default_factory=dict)  # stage -> monotonic time it ended
    prefill_cpu: float | None = None  # the worker thread's CPU seconds during the prefill

    def mark(self, stage: str, at: float | None = None) -> None:
        self.marks[stage] = time.monotonic() if at is None else at

    def stages(self) -> dict[str, float] | None:
        """Milliseconds per stage (:data:`STAGES`), each from the end of the one before; they add up
        to ``first_token_ms``. None when the instruction never reached its first token."""
        if any(s not in self.marks for s in STAGES):
            return None
        out, before = {}, self.received
        for stage in STAGES:
            out[f"{stage}_ms"] = round(1000 * (self.marks[stage] - before), 3)
            before = self.marks[stage]
        return out

    def as_dict(self) -> dict[str, Any]:
        ms = lambda t: None if t is None else round(1000 * (t - self.received), 3)
        return {
            "first_token_ms": ms(self.first_token),
            "first_frame_ms": ms(self.first_frame),
            "decode_ms_per_chunk": round(1000 * float(np.mean(self.decode_s)), 4) if self.decode_s else None,
            "tokens": self.tokens,
            "frames": self.frames,
            "stages": self.stages(),
            "prefill_cpu_ms": None if self.prefill_cpu is None else round(1000 * self.prefill_cpu, 3),
        }


@dataclass
class Stop:
    """A ``stop`` message. ``cut``: drop the client's frames ahead of the playhead (None: as the
    session's last instruction did, i.e. when the client has shown it handles cut frames)."""

    received: float
    cut: bool | None = None
    id = None


class _Seam:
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




class Session:
    """One connection: its queue, worker thread, decoder and token history."""

    _ids = itertools.count(1)

    def __init__(self, server: StreamServer, websocket, loop: asyncio.AbstractEventLoop):
        self.id = next(self._ids)
        self.server, self.ws, self.loop = server, websocket, loop
        self.config = server.config
        self.queue: asyncio.Queue = asyncio.Queue(self.config.queue_size)
        self.max_queue = 0
        self.paused = 0  # times the worker waited on a full queue
        self.active_at = time.monotonic()  # the last message received or sent (idle timeout)
        self.closed = threading.Event()
        # Set by submit/close: a pacing sleep ends at once when an instruction arrives (it waited up
        # to 50 ms on `closed` alone, most of the 34 ms first-token time measured for issue 16).
        self._wake = threading.Event()
        self._cond = threading.Condition()
        self._pending: Instruction | Stop | None = None
        self._cuts = False  # the last instruction preempted in place: its client handles cut frames
        self._rest = False  # the last frame sent is a stop's rest frame
        self.history: deque[int] = deque(maxlen=HISTORY_TOKENS)
        self.decoder = None
        self.seq = 0
        self._est: float | None = None  # estimated client playhead (stream seconds)
        self._est_at = 0.0
        # Where a client playing in real time can be at most (stream seconds, at _est_at): the
        # estimate without the client's reports. A report may hold the estimate back, never past it.
        self._ceiling = 0.0
        self._reported: tuple[float, float] | None = None  # (client playhead, monotonic time received)
        self._last_two: tuple[np.ndarray, np.ndarray] | None = None  # the two newest frames sent (seam)
        self._seam: _Seam | None = None
        self._ready_at: float | None = None  # when the last chunk's frames were all sent (adaptive lead)
        # For cuts: (seq, decoder state, history) at every chunk boundary, and the frames sent.
        self._snapshots: deque[tuple[int, Any, tuple[int, ...]]] = deque()
        self._sent: deque[tuple[int, np.ndarray]] = deque()
        self._skip = 0  # decoded frames of the new instruction that fall before its cut (not sent)
        self._cut_pending = False  # the next frame sent replaces the client's frames from its seq on
        self._undo: tuple | None = None  # state before a cut, restored if the instruction sends nothing
        self._starved: deque[tuple[float, float]] = deque(maxlen=512)  # (when, seconds the client had nothing)
        self.thread = threading.Thread(target=self._run, name=f"uniact-session-{self.id}", daemon=True)

    # -- event loop side -------------------------------------------------------------------------
    @property
    def peer(self) -> str:
        try:
            host, port = self.ws.remote_address[:2]
            return f"{host}:{port}"
        except (AttributeError, TypeError, ValueError):  # no socket (closed, or a test double)
            return "?"

    def submit(self, item: Instruction | Stop) -> None:
        with self._cond:
            self._pending = item
            self._cond.notify_all()
        self._wake.set()

    def close(self) -> None:
        self.closed.set()
        self._wake.set()
        with self._cond:
            self._cond.notify_all()

    async def sender(self) -> None:
        while True:
            item = await self.queue.get()
            await self.ws.send(item)
            self.active_at = time.monotonic()

    # -- worker side -------------------------------------------------------------------------------
    def _preempted(self) -> bool:
        pending = self._pending
        if isinstance(pending, Instruction) and pending.noticed is None:
            pending.noticed = time.monotonic()
        return pending is not None or self.closed.is_set()

    def _put(self, item: str | bytes) -> bool:
        """Blocking, thread-safe put: generation pauses while the client's queue is full.

        It waits for the event loop to take the item (a thread round trip per frame and event).
        A put that waited only for a free queue slot was measured for issue 16: the ``boundary``
        and ``started_event`` stages shrank, but the loop thread then ran during the next prefill
        and the time reappeared there and in transmission; end to end no better on 2 cores
        (docs/STREAMING.md), so the simpler hand-off stays."""
        if self.closed.is_set():
            return False
        try:
            future = asyncio.run_coroutine_threadsafe(self.queue.put(item), self.loop)
        except RuntimeError:  # loop gone
            self.closed.set()
            return False
        waited = False
        while True:
            try:
                future.result(timeout=0.1)
                self.max_queue = max(self.max_queue, self.queue.qsize())
                return True
            except concurrent.futures.TimeoutError:
                if not waited:
                    self.paused, waited = self.paused + 1, True
                if self.closed.is_set():
                    future.cancel()
                    return False
            except concurrent.futures.CancelledError:
                return False

    def event(self, kind: str, **fields: Any) -> bool:
        return self._put(json.dumps({"type": kind, **fields}))

    def report_playhead(self, played: float) -> None:
        """The client's own playhead (event-loop thread); the worker adopts it at its next pacing step."""
        self._reported = (played, time.monotonic())

    def _playhead(self, now: float, count_starving: bool = True) -> float:
        if self._est is None:
            return -math.inf
        last_emitted = (self.seq - 1) / self.server.fps
        ceiling = self._ceiling + (now - self._est_at)  # played in real time since the last estimate
        reported, self._reported = self._reported, None
        if reported is not None:  # the client's word replaces the real-time estimate ...
            played, at = reported
            advanced = played + (now - at)
        else:
            advanced = self._est + (now - self._est_at)
        # ... but it cannot have played faster than real time: a report beyond that (playhead 1e308
        # every 5 ms got motion at 2.9x real time) is held at what real time allows
        advanced = min(advanced, ceiling)
        if advanced > last_emitted and count_starving:  # the client ran out of motion mid-instruction
            self._starved.append((now, advanced - last_emitted))
        self._est = min(advanced, last_emitted)
        self._ceiling = min(ceiling, last_emitted)
        self._est_at = now
        return self._est

    def starving_share(self, now: float) -> float:
        """Share of the last STARVING_WINDOW seconds this session's client had nothing to play."""
        return sum(s for t, s in list(self._starved) if t > now - STARVING_WINDOW) / STARVING_WINDOW

    def _pace(self, frame_time: float, count_starving: bool = True) -> None:
        """Wait until ``frame_time`` is within the lead of the client's playhead.

        A waiting instruction does not lift the bound, it widens it by one chunk: the rest of a
        decoded chunk must still go out (the decoder state has moved past it), but nothing more. So
        the stream stays within lead + one chunk of real time however often instructions arrive
        (skipping the wait on preemption let 10 instructions/s run 3.5 s ahead).
        """
        lead = self.server.lead.value
        if not math.isfinite(lead):
            return
        while not self.closed.is_set():
            now = time.monotonic()
            if self._est is None:
                self._est, self._ceiling, self._est_at = frame_time, frame_time, now
                return
            allowed = lead + (self.server.chunk_seconds if self._preempted() else 0.0)
            gap = frame_time - (self._playhead(now, count_starving) + allowed)
            if gap <= 0:
                return
            self._wake.clear()
            if self._pending is None:  # re-checked after clear: a submit in between is not lost
                self._wake.wait(min(gap, 0.05))
            else:  # already waiting: only the widened bound is left to wait for
                self.closed.wait(min(gap, 0.05))

    def _start_seam(self, frames: np.ndarray) -> None:
        """An instruction's first chunk: cross-fade from the previous motion (see :class:`_Seam`)."""
        if self._last_two is None:
            return
        before, last = self._last_two
        velocity = np.clip(last - before, -SEAM_STEP, SEAM_STEP)
        seam = _Seam(last, velocity)
        # Long enough that the fade's own contribution per frame, |new - continuation| / n, stays
        # under SEAM_STEP for this chunk's frames.
        gap = max(float(np.abs(frames[k] - seam.continuation(k)).max()) for k in range(len(frames)))
        seam.frames = int(min(SEAM_MAX_FRAMES, max(SEAM_MIN_FRAMES, math.ceil(gap / SEAM_STEP))))
        self._seam = seam

    def _emit(self, frames: np.ndarray, first: bool, timing: InstructionTiming) -> bool:
        fps = self.server.fps
        if self._ready_at is not None:  # the stream went on without a pause: a production time
            self.server.lead.add(time.monotonic() - self._ready_at)
        if self._skip:  # after a cut: the decoder restarted at the chunk boundary before it
            skip, self._skip = min(self._skip, len(frames)), max(0, self._skip - len(frames))
            frames = frames[skip:]
            if not len(frames):
                return True
            first = first or timing.frames == 0
        if first:
            self._start_seam(frames)
        for i, q in enumerate(frames):
            t = self.seq / fps
            # An instruction's first chunk is not counted as starving: after an idle stream the
            # client waits for a new instruction by definition.
            self._pace(t, count_starving=not first)
            if self._seam is not None:
                q = self._seam.apply(q)
                if self._seam.done:
                    self._seam = None
            flags = FLAG_INSTRUCTION_START if (first and i == 0) else 0
            if self._cut_pending:
                flags |= FLAG_CUT
            if not self._put(pack_frame(self.seq, t, q, flags)):
                return False
            self._cut_pending, self._undo, self._rest = False, None, False
            self._last_two = (self._last_two[1] if self._last_two is not None else q, q)
            self._sent.append((self.seq, q))
            if timing.first_frame is None:
                timing.first_frame = time.monotonic()
            self.seq += 1
            timing.frames += 1
        self._ready_at = time.monotonic()
        self._keep_boundary()
        return True

    def _keep_boundary(self) -> None:
        """A chunk fully sent: its decoder state is where a later cut can restart."""
        if not hasattr(self.decoder, "state"):  # a target whose stream decoder cannot rewind
            return
        keep = int(REWIND_SECONDS * self.server.fps)
        self._snapshots.append((self.seq, self.decoder.state(), tuple(self.history)))
        while self._snapshots and self._snapshots[0][0] < self.seq - keep:
            self._snapshots.popleft()
        while self._sent and self._sent[0][0] < self.seq - keep:
            self._sent.popleft()

    def _rewind(self, ahead: float | None = None) -> int:
        """Preempt in place: move the stream back to a cut ahead of the client's playhead.

        The cut is the first frame the new instruction can still reach in time: the playhead plus
        ``ahead`` (default the lead, which covers producing a chunk, a new prompt included; a stop's
        settle needs no model time). Frames from the cut on
        are replaced (the frame at the cut carries FLAG_CUT); the decoder restarts from its state
        at the last chunk boundary at or before the cut, with the history of that moment, and the
        new frames before the cut are dropped. Returns how many frames sent are replaced.
        """
        lead = self.server.lead.value
        if self._est is None or not self._snapshots or not math.isfinite(lead):
            return 0
        ahead = lead if ahead is None else ahead
        fps = self.server.fps
        played = self._playhead(time.monotonic(), count_starving=False)
        cut = max(math.ceil((played + ahead) * fps - 1e-9), self._sent[0][0] + 2 if self._sent else 0)
        if cut >= self.seq:
            return 0
        boundaries = [snap for snap in self._snapshots if snap[0] <= cut]
        if not boundaries:
            return 0
        boundary, state, history = boundaries[-1]
        sent = {seq: q for seq, q in self._sent}
        if cut - 2 not in sent or cut - 1 not in sent:
            return 0
        self._undo = (self.seq, self.decoder.state(), tuple(self.history), self._last_two, self._seam,
                      list(self._snapshots), list(self._sent))  # fmt: skip
        replaced = self.seq - cut
        self.decoder.restore(state)
        self.history.clear()
        self.history.extend(history)
        while self._snapshots and self._snapshots[-1][0] > boundary:
            self._snapshots.pop()
        while self._sent and self._sent[-1][0] >= cut:
            self._sent.pop()
        self.seq, self._skip, self._cut_pending = cut, cut - boundary, True
        self._last_two, self._seam = (sent[cut - 2], sent[cut - 1]), None
        return replaced

    def _undo_cut(self) -> None:
        """An instruction that sent no frame after its cut: the client still plays the old frames,
        so the stream goes on from where it was."""
        if self._undo is None:
            return
        seq, state, history, self._last_two, self._seam, snapshots, sent = self._undo
        self.decoder.restore(state)
        self.history.clear()
        self.history.extend(history)
        self.seq, self._skip, self._cut_pending, self._undo = seq, 0, False, None
        self._snapshots, self._sent = deque(snapshots), deque(sent)

    def _take_stop(self) -> Stop | None:
        with self._cond:
            if isinstance(self._pending, Stop):
                item, self._pending = self._pending, None
                return item
        return None

    def _stop_cuts(self, stop: Stop) -> bool:
        return stop.cut if stop.cut is not None else self._cuts

    def _stop_motion(self, stop: Stop, instr_id: int | None = None) -> None:
        """Stop now: with a cut, void the frames queued beyond ``playhead + STOP_AHEAD``; then
        settle from the last two frames that stay (their velocity, clipped to SEAM_STEP and damped
        by SEAM_DAMPING per frame) and rest: the last settle frame repeats the one before it and
        carries FLAG_REST. Then a ``stopped`` event. A new instruction or stop arriving meanwhile
        ends the settle (a new instruction cuts into its frames like into any others)."""
        if self._last_two is None or self._rest:  # nothing sent yet, or already resting
            self.event("stopped", id=instr_id, first_seq=self.seq, replaced=0, rest_seq=self.seq - 1 if self._rest else None)
            return
        replaced = self._rewind(ahead=STOP_AHEAD) if self._stop_cuts(stop) else 0
        # no decoder frames follow (the settle is computed from the frames sent): nothing to skip,
        # and nothing to undo; a cut of the instruction being stopped still applies (_cut_pending)
        self._skip, self._undo, self._seam = 0, None, None
        first_seq = self.seq
        before, last = self._last_two
        settle = _Seam(last, np.clip(last - before, -SEAM_STEP, SEAM_STEP))
        postprocess = getattr(self.server.target, "postprocess", None)  # the motion's joint limits
        rest_seq, q = None, last
        for k in range(SETTLE_FRAMES):
            if self._pending is not None or self.closed.is_set():
                break
            rest = k == SETTLE_FRAMES - 1
            if not rest:
                q = settle.continuation(k)
                q = postprocess(q[None])[0].astype(np.float32) if postprocess is not None else q
            t = self.seq / self.server.fps
            self._pace(t, count_starving=False)
            flags = (FLAG_CUT if self._cut_pending else 0) | (FLAG_REST if rest else 0)
            if not self._put(pack_frame(self.seq, t, q, flags)):
                return
            self._cut_pending = False
            self._last_two = (self._last_two[1], q)
            self._sent.append((self.seq, q))
            if rest:
                rest_seq, self._rest = self.seq, True
            self.seq += 1
        self._ready_at = None  # not production time: the next chunk after it starts a new stream
        self.event("stopped", id=instr_id, first_seq=first_seq, replaced=replaced, rest_seq=rest_seq)

    def _run(self) -> None:
        try:
            while not self.closed.is_set():
                with self._cond:
                    if self._pending is None:  # the stream pauses until the next instruction: not production time
                        self._ready_at = None
                    while self._pending is None and not self.closed.is_set():
                        self._cond.wait(0.5)
                    item, self._pending = self._pending, None
                if item is None or self.closed.is_set():
                    break
                if isinstance(item, Stop):  # nothing generating: the motion sent still settles
                    self._stop_motion(item)
                    continue
                self._execute(item, picked=time.monotonic())
        except Exception:  # never let a worker die silently
            log.exception("session %s: worker failed", self.id)
            # ... nor leave its client waiting: it is told, and the connection (its admission slot) closes
            with contextlib.suppress(RuntimeError):  # the loop is gone: so is the connection
                asyncio.run_coroutine_threadsafe(self._fail(), self.loop)
        finally:
            self.closed.set()

    async def _fail(self) -> None:
        """The worker died (a bug): an error event, then close the connection (event-loop side)."""
        message = json.dumps({"type": "error", "message": "the session failed on the server; reconnect to go on"})
        with contextlib.suppress(Exception):  # the peer may be gone, or not reading
            await asyncio.wait_for(self.ws.send(message), 1.0)
        with contextlib.suppress(Exception):
            await self.ws.close(1011, "session failed")

    def _execute(self, instr: Instruction, picked: float) -> None:
        server = self.server
        timing = InstructionTiming(instr.received)
        timing.mark("notice", instr.noticed or picked)  # an idle worker sees it when it picks it up
        timing.mark("boundary", picked)
        try:
            raws: dict[str, Any] = {}  # the raw conditions, for a search's verifiers
            conditions, seconds, min_seconds, seed = server.prepare(instr.fields, timing, raws)
        except (UniactError, ValueError, TypeError, KeyError, OverflowError, MemoryError, OSError, RuntimeError) as exc:
            # MemoryError too: an input that slips past the size checks ends its instruction with
            # an error, never the session's worker (which would leave the client unanswered); so
            # does an OS call a field's file fails (OSError) and RuntimeError (RecursionError, a
            # decoder's own errors).
            log.warning("session %s (%s): instruction %s refused: %s", self.id, self.peer, instr.id, exc)
            self.event("error", id=instr.id, message=server.public(str(exc) or type(exc).__name__))
            return
        if self.decoder is None:
            self.decoder = server.target.stream_decoder()
        self._cuts = instr.fields.get("cut") is True
        replaced = self._rewind() if self._cuts else 0
        self.event("started", id=instr.id, first_seq=self.seq, replaced=replaced, history=len(self.history),
                   server_time=time.monotonic())  # fmt: skip
        timing.mark("started_event")
        tokens = server.token_stream(conditions, list(self.history), seconds, min_seconds, seed, server.guidance(instr.fields),
                                     server.search(instr.fields, raws))  # fmt: skip
        pending: list[int] = []
        first, reason = True, "complete"
        try:
            while True:
                if self._preempted():
                    reason = "stopped" if isinstance(self._pending, Stop) else "preempted"
                    break
                with server.model_lock:
                    if timing.first_token is None:
                        timing.mark("prefill_lock")
                        cpu = time.thread_time()
                    token = next(tokens, None)
                if token is None:
                    break
                if timing.first_token is None:
                    timing.first_token = time.monotonic()
                    timing.mark("prefill", timing.first_token)
                    # this thread's CPU time in the prefill: far below its wall time means the
                    # thread waited for a core or the GIL (other threads, other processes)
                    timing.prefill_cpu = time.thread_time() - cpu
                timing.tokens += 1
                self.history.append(int(token))
                pending.append(int(token))
                if len(pending) >= self.config.chunk:
                    if not self._decode_emit(pending, first, timing):
                        return
                    pending, first = [], False
            stop = self._take_stop() if reason == "stopped" else None
            successor = self._pending
            cutting = (stop is not None and self._stop_cuts(stop)) or (
                isinstance(successor, Instruction) and successor.fields.get("cut") is True)  # fmt: skip
            if pending and cutting:
                # Sampled, not decoded, and about to be cut (or, cut or not, superseded): forget them
                # instead of spending a decoder push and its frames on them before the next
                # instruction starts (the "boundary" stage); decoder state == history still holds.
                for _ in pending:
                    self.history.pop()
                pending = []
            if pending and not self.closed.is_set():  # keep decoder state == history
                self._decode_emit(pending, first, timing)
            if stop is not None:
                self._stop_motion(stop, instr.id)
        except Exception as exc:  # a failed generation ends this instruction, not the session
            log.warning("session %s: instruction %s failed: %s", self.id, instr.id, exc, exc_info=not isinstance(exc, UniactError))
            self.event("error", id=instr.id, message=server.public(f"generation failed: {exc}"))
            return
        finally:
            tokens.close()
            if timing.frames == 0:
                self._undo_cut()
        if self.closed.is_set():
            return
        if timing.tokens == 0:
            reason = "empty" if reason == "complete" else reason
        self.event("done", id=instr.id, reason=reason, next_seq=self.seq, timing=timing.as_dict())

    def _decode_emit(self, codes: list[int], first: bool, timing: InstructionTiming) -> bool:
        started = time.perf_counter()
        with self.server.model_lock:
            frames = self.decoder.push(codes)
        timing.decode_s.append(time.perf_counter() - started)
        return self._emit(np.asarray(frames, dtype=np.float32), first, timing)


# Keyed by the generator object itself, weakly: an ``id()`` is reused once a model is freed, and a
# tiny test model's capacity was then handed to the next model loaded at that address.
_CAPACITY_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # generator -> {chunk: Capacity}


@dataclass
class Capacity:
    """How many sessions this server can stream in real time.

    Sessions share one model under one lock, so their demands add up: each needs ``token_rate``
    tokens per second of motion, the machine produces ``tokens_per_s`` in total. Only
    ``CAPACITY_HEADROOM`` of that is handed out; the rest absorbs the event loop, the clients'
    reports and jitter (without it every stream falls behind once the sum exceeds the rate:
    20 clients fell 17-19 s behind over 45 s).
    """

    tokens_per_s: float
    token_rate: float  # tokens per second of motion one session needs
    productions: tuple[float, ...] = ()  # seconds per chunk during the measurement

    @property
    def realtime_factor(self) -> float:
        return self.tokens_per_s / self.token_rate

    @property
    def sessions(self) -> int:
        return int(max(1, min(MAX_SESSIONS_CEILING, math.floor(CAPACITY_HEADROOM * self.realtime_factor))))

    def as_dict(self) -> dict[str, float | int]:
        return {"tokens_per_s": round(self.tokens_per_s, 1), "token_rate": self.token_rate,
                "realtime_factor": round(self.realtime_factor, 2), "sessions": self.sessions}  # fmt: skip


class StreamServer:
    """The motion server. ``generator`` is shared by every session (inference under ``model_lock``)."""

    def __init__(self, generator, config: ServerConfig | None = None):
        from uniact_core.generator.pipeline import Pipeline

        self.generator = generator
        self.config = config or ServerConfig()
        self.config.check()
        self.vocab = generator.vocab
        self.target = self.vocab.tokenizer(generator.spec.target_modality)
        self.fps = float(self.target.feature_fps)
        self.token_rate = float(self.target.token_rate)
        self.chunk_seconds = self.config.chunk / self.token_rate  # motion in one decoder push
        self.pipeline = Pipeline(generator)  # the one generation pipeline (uniact_core/generator/pipeline.py)
        # Message field → modality, as each condition's plugin declares it (the core names none).
        self.instruction_fields = {i.field: m for m in self.vocab.conditions if (i := self.vocab.tokenizer(m).instruction())}
        self.text_field = next((f for f, m in self.instruction_fields.items() if self.vocab.tokenizer(m).is_text), None)
        self.model_lock = threading.Lock()
        # The lead over the client's playhead, shared by the sessions (they share the model lock,
        # so one's production time is the others' wait): measured, or fixed at --lead.
        self.lead = AdaptiveLead(self.config.lead, floor=FLOOR if self.config.adaptive_lead else self.config.lead)
        self.sessions: dict[int, Session] = {}
        self.port: int | None = None
        self.stats = {"connections": 0, "errors": 0, "max_queue": 0}
        self._instr_ids = itertools.count(1)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._root = Path(self.config.allowed_root).resolve() if self.config.allowed_root else None
        self.capacity: Capacity | None = None  # measured on the first start (or set by a test)

    # -- admission control -----------------------------------------------------------------------
    def measure_capacity(self, seconds: float = 1.0) -> Capacity:
        """Generation rate of this machine for this model: one session's work (prompt, tokens,
        decoder pushes, frame packing) run for ``seconds``; see :class:`Capacity`."""
        from uniact_core.generator.sampling import Sampling

        name = self.vocab.text_modality
        text = self.vocab.tokenizer(name).encode("walk forward and wave") if name in self.vocab.modalities else None
        conditions = {name: text} if text is not None else {}
        measured = _CAPACITY_CACHE.setdefault(self.generator, {})
        if self.config.chunk in measured:  # one measurement per model and process (tests start many servers)
            self.capacity = measured[self.config.chunk]
            self._seed_lead(self.capacity)
            return self.capacity
        decoder = self.target.stream_decoder()
        warm = self.pipeline.tokens(conditions, None, 4 / self.token_rate, 4 / self.token_rate,
                                    Sampling(self.config.temperature, guidance=self.config.guidance))  # fmt: skip
        decoder.push(list(warm))  # first calls are slow (allocations, kernel selection): not the rate
        tokens = 0
        started = time.perf_counter()
        seed = 0
        productions: list[float] = []  # seconds per chunk (a new prompt's included): seeds the adaptive lead
        chunk_start = started
        while time.perf_counter() - started < seconds:
            n = max(self.config.chunk, int(4 * self.token_rate))  # ~4 s of motion per prompt
            stream = self.pipeline.tokens(conditions, None, n / self.token_rate, n / self.token_rate,
                                          Sampling(self.config.temperature, seed=seed, guidance=self.config.guidance))  # fmt: skip
            pending: list[int] = []
            for token in stream:
                tokens += 1
                pending.append(token)
                if len(pending) >= self.config.chunk:
                    for q in decoder.push(pending):
                        pack_frame(0, 0.0, q)
                    pending = []
                    now = time.perf_counter()
                    productions.append(now - chunk_start)
                    chunk_start = now
                if time.perf_counter() - started >= seconds:
                    break
            stream.close()
            seed += 1
        elapsed = time.perf_counter() - started
        self.capacity = measured[self.config.chunk] = Capacity(tokens / elapsed, self.token_rate, tuple(productions))
        self._seed_lead(self.capacity)
        return self.capacity

    def _seed_lead(self, capacity: Capacity) -> None:
        """Start the adaptive lead from the measurement's chunk production times, not the ceiling."""
        if self.config.adaptive_lead and not len(self.lead):
            for seconds in capacity.productions:
                self.lead.add(seconds)

    def falling_behind(self) -> list[int]:
        """Sessions whose clients starved more than STARVING_SHARE of the last few seconds: the
        machine no longer keeps up (a CPU-hungry neighbour, a measurement taken in a quiet moment)."""
        now = time.monotonic()
        return [s.id for s in list(self.sessions.values()) if s.starving_share(now) > STARVING_SHARE]

    @property
    def max_sessions(self) -> int:
        if self.config.max_sessions is not None:
            return self.config.max_sessions
        return self.capacity.sessions if self.capacity is not None else MAX_SESSIONS_CEILING

    # -- instruction parsing (worker thread) ------------------------------------------------------
    def public(self, message: str) -> str:
        """An error message without this machine's absolute paths: the allowed root becomes
        relative, any other absolute path its file name."""
        if self._root is not None:
            message = message.replace(str(self._root) + os.sep, "")
        return _ABSOLUTE_PATH.sub(lambda m: m.group(1) + Path(m.group(2)).name, message)

    def _path(self, value: Any, what: str) -> Path:
        if not isinstance(value, str) or not value:
            raise Violation(f"{what}.path must be a non-empty string")
        if self._root is None:
            raise Violation(f"{what}: file paths are disabled on this server (start it with --allowed-root DIR)")
        try:
            path = (self._root / value).resolve()
            if not path.is_relative_to(self._root):
                raise Violation(f"{what}: path {shown(value)!r} is outside the allowed root")
            if not path.is_file():
                raise Violation(f"{what}: no file {shown(value)!r} under the allowed root")
        except (OSError, RuntimeError) as exc:  # a name too long, a symlink loop (resolve: RuntimeError)
            raise Violation(f"{what}: cannot open {shown(value)!r}: {path_problem(exc) or type(exc).__name__}") from None
        return path

    def prepare(self, fields: dict[str, Any], timing: InstructionTiming | None = None,
                raws: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], float, float, int]:  # fmt: skip
        """An ``instruct`` message → conditions: each field a modality declares is read by that
        modality's plugin (``from_message``), which refuses what it cannot take in one line.
        ``timing`` gets the ``encode_lock`` and ``encode`` stage marks; ``raws``, when given, each
        modality's raw condition (what a search's verifiers score against)."""
        cfg = self.config
        conditions: dict[str, np.ndarray] = {}
        lock_waited = 0.0
        started = time.monotonic()
        for field_name, modality in self.instruction_fields.items():
            value = fields.get(field_name)
            if value is None:
                continue
            tokenizer = self.generator.condition_tokenizer(modality)
            raw = tokenizer.from_message(value, MessageContext(field_name, self._path, cfg))
            if raws is not None:
                raws[modality] = raw
            if tokenizer.is_text:  # text encoding shares the model's thread budget (as generation)
                waiting = time.monotonic()
                with self.model_lock:
                    lock_waited += time.monotonic() - waiting
                    conditions[modality] = tokenizer.encode(raw)
            else:
                conditions[modality] = tokenizer.encode(raw)
        if timing is not None:  # the lock wait is one stage, reading and encoding the fields the next
            timing.mark("encode_lock", started + lock_waited)
            timing.mark("encode")
        if not conditions:
            raise Violation(f"instruct needs at least one of {', '.join(self.instruction_fields) or '(no modality loaded)'}")
        seconds = self._seconds(fields.get("seconds", cfg.default_seconds), "seconds")
        min_seconds = min(self._seconds(fields.get("min_seconds", 0.0), "min_seconds", allow_zero=True), seconds)
        seed = fields.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
            raise Violation("seed must be a non-negative integer")
        self.guidance(fields)  # refused here, before the instruction starts
        self.search(fields, {})
        return conditions, seconds, min_seconds, seed

    def search(self, fields: dict[str, Any], raws: dict[str, Any]):
        """An instruction's verifier-guided search (its ``search`` field, else ``--search``) over
        ``raws``; None when it is 1 (plain sampling)."""
        from uniact_core.generator.search import Search, check_search

        n = self.config.search if fields.get("search") is None else fields["search"]
        try:
            n = check_search(n)
        except UniactInputError as exc:
            raise Violation(str(exc)) from None
        return Search(n, raws) if n > 1 else None

    def guidance(self, fields: dict[str, Any]) -> float | None:
        """An instruction's classifier-free guidance weight: its ``guidance`` field, else ``--guidance``."""
        from uniact_core.generator.sampling import check_guidance

        if fields.get("guidance") is None:
            return self.config.guidance
        try:
            return check_guidance(fields["guidance"])
        except UniactInputError as exc:
            raise Violation(str(exc)) from None

    def _seconds(self, value: Any, name: str, allow_zero: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise Violation(f"{name} must be a number")
        if value < 0 or (value == 0 and not allow_zero) or value > self.config.max_seconds:
            raise Violation(f"{name} must be in (0, {self.config.max_seconds:g}] s, got {value}")
        return float(value)

    def token_stream(self, conditions, history: list[int], seconds: float, min_seconds: float, seed: int, guidance: float | None = None,
                     search=None):  # fmt: skip
        from uniact_core.generator.sampling import Sampling

        sampling = Sampling(temperature=self.config.temperature, seed=seed, guidance=guidance)
        hist = np.asarray(history, dtype=np.int64) if history else None
        return self.pipeline.tokens(conditions, hist, seconds, min_seconds, sampling, search=search)

    # -- connections ------------------------------------------------------------------------------
    def _authorized_header(self, websocket) -> bool | None:
        """True/False for a bearer header that is right/wrong, None when there is none."""
        header = websocket.request.headers.get("Authorization") if websocket.request else None
        if header is None:
            return None
        scheme, _, value = header.partition(" ")
        return scheme.lower() == "bearer" and hmac.compare_digest(_secret(value.strip()), _secret(self.config.token))

    async def _refuse(self, websocket, message: str, code: int = 1008) -> None:
        self.stats["errors"] += 1
        log.warning("%s: %s", websocket.remote_address, message)
        # The peer may already be gone; the refusal is logged above either way.
        with contextlib.suppress(Exception):
            await websocket.send(json.dumps({"type": "error", "message": message}))
            await websocket.close(code, message[:100])

    async def _authenticate(self, websocket) -> bool:
        if not self.config.token:
            return True
        by_header = self._authorized_header(websocket)
        if by_header is True:
            return True
        if by_header is False:
            await self._refuse(websocket, "authentication failed: wrong token")
            return False
        try:
            first = await asyncio.wait_for(websocket.recv(), self.config.auth_timeout)
            message = json.loads(first) if isinstance(first, str) and len(first) < 4096 else None
        except asyncio.TimeoutError:
            await self._refuse(websocket, "authentication required: send {\"type\": \"auth\", \"token\": ...} first")
            return False
        except ValueError:
            message = None
        token = message.get("token") if isinstance(message, dict) and message.get("type") == "auth" else None
        if not isinstance(token, str):
            await self._refuse(websocket, "authentication required: first message must be {\"type\": \"auth\", \"token\": ...} or an Authorization: Bearer header")
            return False
        if not hmac.compare_digest(_secret(token), _secret(self.config.token)):
            await self._refuse(websocket, "authentication failed: wrong token")
            return False
        await websocket.send(json.dumps({"type": "auth", "ok": True}))
        return True

    async def _handler(self, websocket) -> None:
        import websockets

        self.stats["connections"] += 1
        behind = self.falling_behind() if self.config.max_sessions is None else []
        if len(self.sessions) >= self.max_sessions or behind:
            self.stats["refused_full"] = self.stats.get("refused_full", 0) + 1
            if self.config.max_sessions is not None:
                why = f"{self.max_sessions} sessions, --max-sessions"
            elif behind:
                why = f"its {len(self.sessions)} sessions are already falling behind real time"
            else:
                why = (f"{self.max_sessions} sessions, the most it streams in real time: "
                       f"{self.capacity.tokens_per_s:.0f} tokens/s measured, {self.capacity.token_rate:g} per session")  # fmt: skip
            await self._refuse(websocket, f"server full: {why}; try again later", 1013)
            return
        try:
            if not await self._authenticate(websocket):
                return
        except websockets.ConnectionClosed:
            return
        if websocket.request is not None and websocket.request.path.split("?", 1)[0] == "/track":
            from uniact_core.viewer.tracked import handle_tracked  # the viewer's tracked-robot mode

            await handle_tracked(self, websocket)
            return
        session = Session(self, websocket, asyncio.get_running_loop())
        self.sessions[session.id] = session
        session.thread.start()
        sender = asyncio.create_task(session.sender())
        sender.add_done_callback(lambda task: task.cancelled() or task.exception())
        log.info("session %s opened (%s)", session.id, session.peer)
        try:
            # A client that disconnects (cleanly or not) just ends its session.
            with contextlib.suppress(websockets.ConnectionClosed):
                while (message := await self._receive(session)) is not None:
                    reply = self._handle(session, message)
                    if reply is not None:
                        await session.queue.put(json.dumps(reply))
                    if sender.done():
                        break
        finally:
            session.close()
            sender.cancel()
            self.stats["max_queue"] = max(self.stats["max_queue"], session.max_queue)
            self.sessions.pop(session.id, None)
            log.info("session %s closed (%s)", session.id, session.peer)
            if not self.sessions:
                asyncio.get_running_loop().run_in_executor(None, _release_memory, session)

    async def _receive(self, session: Session) -> str | bytes | None:
        """The session's next message; None when nothing was received or sent for ``idle_timeout``
        seconds, after an error event and a close (1008) that say so."""
        timeout = self.config.idle_timeout
        while True:
            left = session.active_at + timeout - time.monotonic()
            if left <= 0:
                self.stats["idle_closed"] = self.stats.get("idle_closed", 0) + 1
                # bounded: a peer that reads nothing must not hold the slot in a send either (on
                # return, websockets closes the connection within its close timeout)
                with contextlib.suppress(asyncio.TimeoutError):
                    await asyncio.wait_for(self._refuse(session.ws, idle_message(timeout)), 2.0)
                return None
            try:  # cancelling recv loses no message (websockets)
                message = await asyncio.wait_for(session.ws.recv(), left if math.isfinite(left) else None)
            except asyncio.TimeoutError:
                continue  # frames may have gone out meanwhile: look again
            session.active_at = time.monotonic()
            return message

    def _error(self, session: Session, message: str, **extra: Any) -> dict[str, Any]:
        self.stats["errors"] += 1
        log.warning("session %s (%s): %s", session.id, session.peer, message)
        return {"type": "error", "message": message, **extra}

    def _handle(self, session: Session, message: str | bytes) -> dict[str, Any] | None:
        cfg = self.config
        if isinstance(message, bytes):
            return self._error(session, "binary messages are not accepted; send JSON text")
        if len(message) > cfg.max_message_bytes:
            return self._error(session, f"message of {len(message)} bytes exceeds the limit of {cfg.max_message_bytes}")
        try:
            data = limits.loads_json(message, "message")  # nesting checked on the raw text first
        except UniactInputError as exc:
            return self._error(session, str(exc))
        if not isinstance(data, dict) or not isinstance(data.get("type"), str):
            return self._error(session, 'a message must be a JSON object with a "type"')
        kind = data["type"]
        if kind == "ping":
            return {"type": "pong", "t": data.get("t"), "server_time": time.monotonic()}
        if kind == "auth":
            return {"type": "auth", "ok": True}
        if kind == "stop":
            if "cut" in data and not isinstance(data["cut"], bool):
                return self._error(session, f'"cut" must be true or false, got {data["cut"]!r}')
            session.submit(Stop(time.monotonic(), data.get("cut")))
            return None
        if kind == "playhead":
            played = data.get("t")
            if isinstance(played, bool) or not isinstance(played, (int, float)) or not math.isfinite(played) or played < 0:
                return self._error(session, f'playhead "t" must be a finite number of stream seconds >= 0, got {played!r}')
            session.report_playhead(float(played))
            return None
        if kind == "instruct":
            text = data.get(self.text_field) if self.text_field else None
            if isinstance(text, str) and len(text) > cfg.max_text_chars:  # cheap checks before queueing
                return self._error(session, f"{self.text_field} has {len(text)} characters; the limit is {cfg.max_text_chars}")
            if "cut" in data and not isinstance(data["cut"], bool):
                return self._error(session, f'"cut" must be true or false, got {data["cut"]!r}')
            instr = Instruction(next(self._instr_ids), data, time.monotonic())
            session.submit(instr)
            return None
        return self._error(session, f"unknown message type {kind!r} (expected instruct, stop, playhead, ping or auth)")

    async def _process_request(self, connection, request):
        """Plain HTTP on the WebSocket port: the live viewer page and its files (same token rules)."""
        from uniact_core.viewer.http import process_request

        return await process_request(self.config.token, connection, request)

    async def serve(self, stop: asyncio.Event | None = None) -> None:
        from websockets.asyncio.server import serve

        cfg = self.config
        if cfg.max_sessions is None and self.capacity is None:
            with self.model_lock:
                capacity = self.measure_capacity()
            log.info("capacity: %.0f tokens/s = %.1fx real time -> at most %d sessions", capacity.tokens_per_s,
                     capacity.realtime_factor, capacity.sessions)  # fmt: skip
        self._loop = asyncio.get_running_loop()
        self._stop = stop or asyncio.Event()
        async with serve(self._handler, cfg.host, cfg.port, max_size=cfg.transport_max_size, max_queue=16,
                         compression=None, ping_interval=20, ping_timeout=20, close_timeout=1,
                         process_request=self._process_request) as server:  # fmt: skip
            self.port = server.sockets[0].getsockname()[1]
            log.info("uniact serve: ws://%s:%s (chunk %s, lead %.2f s); viewer http://%s:%s/", cfg.host, self.port,
                     cfg.chunk, cfg.lead, cfg.host, self.port)  # fmt: skip
            self._ready.set()
            await self._stop.wait()
            for session in list(self.sessions.values()):
                session.close()

    # -- in-process use (tests, benchmarks) --------------------------------------------------------
    def start_in_thread(self, timeout: float = 10.0) -> int:
        """Run the server on its own event loop thread; returns the bound port."""

        def main() -> None:
            try:
                asyncio.run(self.serve())
            finally:
                self._ready.set()

        self._thread = threading.Thread(target=main, name="uniact-serve", daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout) or self.port is None:
            raise UniactError("streaming server did not start")
        return self.port

    def shutdown(self, timeout: float = 5.0) -> None:
        if self._loop is not None and self._stop is not None:
            # RuntimeError: the loop has already closed, i.e. the server is already down.
            with contextlib.suppress(RuntimeError):
                self._loop.call_soon_threadsafe(self._stop.set)
        if self._thread is not None:
            self._thread.join(timeout)

    @property
    def url(self) -> str:
        return f"ws://{self.config.host}:{self.port}"


def idle_message(timeout: float) -> str:
    return f"idle timeout: nothing received or sent for {timeout:g} s; send a message (a ping) at least every {timeout:g} s"


def _secret(token: str) -> bytes:
    """A token's bytes for comparison. ``surrogatepass``: JSON may carry a lone surrogate
    (``"\\ud800"``), which plain UTF-8 cannot encode (that raised, and the connection closed 1011
    instead of refusing the token)."""
    return token.encode("utf-8", "surrogatepass")


def _release_memory(session: Session) -> None:
    """After the last session leaves: wait for its worker, then hand freed heap back to the OS.

    Every session thread gets its own glibc malloc arena; what its KV caches and decoder state
    freed stays mapped in that arena (RSS 595 -> 909 MB after two 20-client runs).
    ``malloc_trim(0)`` returns the free pages of every arena.
    """
    import ctypes
    import ctypes.util

    session.thread.join(2.0)
    name = ctypes.util.find_library("c")
    if name is None:  # not glibc (musl, macOS): nothing to trim
        return
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(name).malloc_trim(0)


def load_server(model: Path | None, config: ServerConfig) -> StreamServer:
    from uniact_core.generator.commands import default_generator_dir
    from uniact_core.generator.model import MotionGenerator

    config.check()
    generator = MotionGenerator.load(model or default_generator_dir())
    return StreamServer(generator, config)


def serve_command(
    host: str = DEFAULT_HOST,
    port: int = DEFAULT_PORT,
    model: Path | None = None,
    token: str | None = None,
    allowed_root: Path | None = None,
    chunk: int = 2,
    lead: float = DEFAULT_LEAD,
    max_sessions: int | None = None,
    guidance: float | None = None,
    idle_timeout: float = DEFAULT_IDLE_TIMEOUT,
    search: int = 1,
) -> None:
    import torch
    import typer

    torch.set_num_threads(1)  # inference is serialized under one lock: one thread avoids oversubscription
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    config = ServerConfig(host=host, port=port, token=token or os.environ.get("UNIACT_SERVE_TOKEN") or None,
                          allowed_root=allowed_root, chunk=chunk, lead=lead, max_sessions=max_sessions, guidance=guidance,
                          idle_timeout=idle_timeout, search=search)  # fmt: skip
    server = load_server(model, config)
    if max_sessions is None:
        capacity = server.measure_capacity()
        typer.echo(f"capacity: {capacity.tokens_per_s:.0f} tokens/s = {capacity.realtime_factor:.1f}x real time per "
                   f"session -> at most {capacity.sessions} sessions (--max-sessions to override)")  # fmt: skip
    typer.echo(f"uniact serve on ws://{host}:{port} (Ctrl-C to stop)")
    typer.echo(f"live viewer: http://{host}:{port}/" + ("?token=YOUR_TOKEN" if config.token else ""))
    # Ctrl-C propagates: the CLI prints "interrupted" and exits 130, like every command.
    asyncio.run(server.serve())
