"""One connection's session worker (:class:`Session`): instructions run on its own thread, their
tokens decoded by its own stream decoder into paced frames, handed to the event loop's queue.

The model is shared under the server's lock, token by token (chunk by chunk under a
verifier-guided search), so sessions interleave. A new
instruction preempts the current one at the next token and starts from the last motion tokens
(``history``), pushed into the *same* decoder, so the joint stream stays continuous.

Pacing: the worker keeps at most ``lead`` seconds of motion ahead of its estimate of the client's
playhead (which advances in real time and, like the client's cache, stops while no frame is
available). That bounds the client cache, and so the delay of a new instruction. A slow client
fills the session's queue; then the worker blocks (generation pauses) until the queue drains.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import itertools
import json
import logging
import math
import threading
import time
from collections import deque
from typing import TYPE_CHECKING, Any

import numpy as np

from uniact_core.errors import UniactError
from uniact_core.generator.sequences import HISTORY_TOKENS
from uniact_core.streaming.messages import ClientInstruction, Stop
from uniact_core.streaming.playhead import Playhead
from uniact_core.streaming.protocol import FLAG_CUT, FLAG_INSTRUCTION_START, FLAG_REST, pack_frame
from uniact_core.streaming.rewind import STOP_AHEAD, Rewind
from uniact_core.streaming.seam import Seam, settle
from uniact_core.streaming.timing import InstructionTiming

if TYPE_CHECKING:
    from uniact_core.streaming.server import StreamServer

log = logging.getLogger("uniact.streaming")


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
        self._pending: ClientInstruction | Stop | None = None
        self._cuts = False  # the last instruction preempted in place: its client handles cut frames
        self._rest = False  # the last frame sent is a stop's rest frame
        self.history: deque[int] = deque(maxlen=HISTORY_TOKENS)
        self.decoder = None
        self.seq = 0
        self.playhead = Playhead()
        self._last_two: tuple[np.ndarray, np.ndarray] | None = None  # the two newest frames sent (seam)
        self._seam: Seam | None = None
        self._ready_at: float | None = None  # when the last chunk's frames were all sent (adaptive lead)
        self.rewind = Rewind(server.fps)
        self.thread = threading.Thread(target=self._run, name=f"uniact-session-{self.id}", daemon=True)

    # -- event loop side -------------------------------------------------------------------------
    @property
    def peer(self) -> str:
        try:
            host, port = self.ws.remote_address[:2]
            return f"{host}:{port}"
        except (AttributeError, TypeError, ValueError):  # no socket (closed, or a test double)
            return "?"

    def submit(self, item: ClientInstruction | Stop) -> None:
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
        if isinstance(pending, ClientInstruction) and pending.noticed is None:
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

    def _playhead(self, now: float, count_starving: bool = True) -> float:
        return self.playhead.advance(now, (self.seq - 1) / self.server.fps, count_starving)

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
            if self.playhead.estimate is None:
                self.playhead.start(frame_time, now)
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
        """An instruction's first chunk: cross-fade from the previous motion (see :class:`Seam`)."""
        if self._last_two is not None:
            self._seam = Seam.into(self._last_two, frames)

    def _emit(self, frames: np.ndarray, first: bool, timing: InstructionTiming) -> bool:
        fps = self.server.fps
        if self._ready_at is not None:  # the stream went on without a pause: a production time
            self.server.lead.add(time.monotonic() - self._ready_at)
        if self.rewind.skip:
            frames = self.rewind.drop_skipped(frames)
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
            if self.rewind.cut_pending:
                flags |= FLAG_CUT
            if not self._put(pack_frame(self.seq, t, q, flags)):
                return False
            self._rest = False
            self._last_two = (self._last_two[1] if self._last_two is not None else q, q)
            self.rewind.sent_frame(self.seq, q)
            if timing.first_frame is None:
                timing.first_frame = time.monotonic()
            self.seq += 1
            timing.frames += 1
        self._ready_at = time.monotonic()
        self.rewind.boundary(self.seq, self.decoder, self.history)
        return True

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
        if self.playhead.estimate is None or not self.rewind.snapshots or not math.isfinite(lead):
            return 0
        ahead = lead if ahead is None else ahead
        played = self._playhead(time.monotonic(), count_starving=False)
        found = self.rewind.find(math.ceil((played + ahead) * self.server.fps - 1e-9), self.seq)
        if found is None:
            return 0
        cut, boundary, state, history, last_two = found
        self.rewind.cut(cut, boundary, (self.seq, self.decoder.state(), tuple(self.history), self._last_two, self._seam))
        replaced = self.seq - cut
        self.decoder.restore(state)
        self.history.clear()
        self.history.extend(history)
        self.seq = cut
        self._last_two, self._seam = last_two, None
        return replaced

    def _undo_cut(self) -> None:
        """An instruction that sent no frame after its cut: the client still plays the old frames,
        so the stream goes on from where it was."""
        stream = self.rewind.restore()
        if stream is None:
            return
        self.seq, state, history, self._last_two, self._seam = stream
        self.decoder.restore(state)
        self.history.clear()
        self.history.extend(history)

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
        settle from the last two frames that stay (:func:`~uniact_core.streaming.seam.settle`)
        and rest: the last settle frame repeats the one before it and carries FLAG_REST. Then a
        ``stopped`` event. A new instruction or stop arriving meanwhile ends the settle (a new
        instruction cuts into its frames like into any others)."""
        if self._last_two is None or self._rest:  # nothing sent yet, or already resting
            self.event("stopped", id=instr_id, first_seq=self.seq, replaced=0, rest_seq=self.seq - 1 if self._rest else None)
            return
        replaced = self._rewind(ahead=STOP_AHEAD) if self._stop_cuts(stop) else 0
        # no decoder frames follow (the settle is computed from the frames sent): nothing to skip,
        # and nothing to undo; a cut of the instruction being stopped still applies (cut_pending)
        self.rewind.skip, self.rewind.undo, self._seam = 0, None, None
        first_seq = self.seq
        postprocess = getattr(self.server.target, "postprocess", None)  # the motion's joint limits
        rest_seq = None
        for q, rest in settle(self._last_two, postprocess):
            if self._pending is not None or self.closed.is_set():
                break
            t = self.seq / self.server.fps
            self._pace(t, count_starving=False)
            flags = (FLAG_CUT if self.rewind.cut_pending else 0) | (FLAG_REST if rest else 0)
            if not self._put(pack_frame(self.seq, t, q, flags)):
                return
            self._last_two = (self._last_two[1], q)
            self.rewind.sent_frame(self.seq, q)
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

    def _execute(self, instr: ClientInstruction, picked: float) -> None:
        server = self.server
        timing = InstructionTiming(instr.received)
        timing.mark("notice", instr.noticed or picked)  # an idle worker sees it when it picks it up
        timing.mark("boundary", picked)
        try:
            raws: dict[str, Any] = {}  # the raw conditions, for a search's verifiers
            conditions, seconds, min_seconds, seed = server.conditions.prepare(instr.fields, timing, raws)
        except (UniactError, ValueError, TypeError, KeyError, OverflowError, MemoryError, OSError, RuntimeError) as exc:
            # MemoryError too: an input that slips past the size checks ends its instruction with
            # an error, never the session's worker (which would leave the client unanswered); so
            # does an OS call a field's file fails (OSError) and RuntimeError (RecursionError, a
            # decoder's own errors).
            log.warning("session %s (%s): instruction %s refused: %s", self.id, self.peer, instr.id, exc)
            self.event("error", id=instr.id, message=server.root.public(str(exc) or type(exc).__name__))
            return
        if self.decoder is None:
            self.decoder = server.target.stream_decoder()
        self._cuts = instr.fields.get("cut") is True
        replaced = self._rewind() if self._cuts else 0
        self.event("started", id=instr.id, first_seq=self.seq, replaced=replaced, history=len(self.history),
                   server_time=time.monotonic())  # fmt: skip
        timing.mark("started_event")
        tokens = server.token_stream(conditions, list(self.history), seconds, min_seconds, seed,
                                     server.conditions.guidance(instr.fields), server.conditions.search(instr.fields, raws))  # fmt: skip
        # A search chooses whole chunks among candidates it has decoded already (in this session's
        # decoder, left after the chosen one): they go out as they come, without a second decode.
        searching = hasattr(tokens, "next_chunk")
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
                    if searching:
                        codes, frames = server.pipeline.next_chunk(tokens, self.decoder)
                    else:
                        token = next(tokens, None)
                        codes, frames = ([] if token is None else [int(token)]), None
                if not codes:
                    break
                if timing.first_token is None:
                    # a searched chunk's candidates were decoded before it was chosen: that share is the decode's
                    timing.first_token = time.monotonic() - (tokens.decode_s if searching else 0.0)
                    timing.mark("prefill", timing.first_token)
                    # this thread's CPU time in the prefill: far below its wall time means the
                    # thread waited for a core or the GIL (other threads, other processes)
                    timing.prefill_cpu = time.thread_time() - cpu
                timing.tokens += len(codes)
                self.history.extend(int(c) for c in codes)
                if searching:
                    timing.decode_s.append(tokens.decode_s)
                    if not self._emit(np.asarray(frames, dtype=np.float32), first, timing):
                        return
                    first = False
                    continue
                pending.extend(codes)
                if len(pending) >= self.config.chunk:
                    if not self._decode_emit(pending, first, timing):
                        return
                    pending, first = [], False
            stop = self._take_stop() if reason == "stopped" else None
            successor = self._pending
            cutting = (stop is not None and self._stop_cuts(stop)) or (
                isinstance(successor, ClientInstruction) and successor.fields.get("cut") is True)  # fmt: skip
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
            self.event("error", id=instr.id, message=server.root.public(f"generation failed: {exc}"))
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

