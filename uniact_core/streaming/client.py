"""``uniact client``: stream motion from ``uniact serve`` into a 50 Hz control loop.

* :class:`MotionCache` — thread-safe buffer of the 30 fps frames received from the socket. The
  consumer reads it once per control tick; a stream cursor advances 20 ms per tick and the joint
  positions are linearly interpolated between the two frames around it. When the cursor reaches
  the newest frame (underrun) the last frame is held, the underrun is counted and the cursor does
  not move on: frames that arrive late are played when they come, never skipped.
* :class:`Player` — drift-free ticks against ``time.monotonic`` (``next_tick += period``).
* :class:`StreamClient` — the WebSocket side: a background asyncio thread that sends control
  messages, fills the cache and keeps events; reconnects with exponential backoff.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core import limits
from uniact_core.atomic import check_output
from uniact_core.errors import UniactError, UniactInputError
from uniact_core.streaming.protocol import DEFAULT_URL, FPS, unpack_frame

log = logging.getLogger("uniact.streaming.client")

CONTROL_PERIOD = 0.02  # 50 Hz
MAX_CLIENT_SECONDS = 3600.0
# Server errors after which reconnecting cannot help: stop and report them.
FATAL_ERRORS = ("authentication", "server full")


def check_url(url: str) -> str:
    """A ``ws://`` or ``wss://`` URL with a host and a valid port, else one line (before any thread starts)."""
    from urllib.parse import urlsplit

    try:
        parts = urlsplit(url)
        port = parts.port  # raises ValueError for a port that is not a number in range
    except ValueError as exc:
        raise UniactInputError(f"--url {url!r} is not a valid URL ({exc})") from None
    if parts.scheme not in ("ws", "wss") or not parts.hostname:
        raise UniactInputError(f"--url {url!r} is not a WebSocket URL; expected ws://HOST:PORT (e.g. ws://127.0.0.1:8765)")
    del port
    return url
PLAYHEAD_PERIOD = 0.1  # s between playhead reports: the server paces its lead on them
# A ping after this long with nothing sent: the server closes connections idle for its
# --idle-timeout (30 s by default), and a client waiting for its next instruction is not idle.
KEEPALIVE_PERIOD = 10.0


@dataclass
class TickInfo:
    tick: int
    time: float  # monotonic time of the tick
    cursor: float | None  # stream time executed (s)
    seq: int | None  # newest frame contributing to this tick
    underrun: bool


class MotionCache:
    """Frames by stream time; ``read`` is called once per control tick."""

    def __init__(self, fps: float = FPS, keep_seconds: float = 2.0):
        self.fps = fps
        self._lock = threading.Lock()
        self._t: deque[float] = deque()
        self._q: deque[np.ndarray] = deque()
        self._seq: deque[int] = deque()
        self.cursor: float | None = None
        self.keep = keep_seconds  # already-played frames kept (for interpolation, inspection)
        self.received = 0
        self.underruns = 0
        self.ticks = 0
        self.gaps = 0  # sequence numbers skipped or repeated
        self.last_seq: int | None = None
        self.instruction_starts: deque[int] = deque(maxlen=1024)  # seqs flagged as an instruction's first frame
        self._offset = 0.0  # shifts a new stream (after a reconnect) behind the old one
        self.max_frames = 0
        self.replaced = 0  # frames dropped unplayed by a cut (a new instruction preempting in place)
        self.late_cuts = 0  # cuts that came after the cursor had passed them (those frames were played)
        self._rest_seq: int | None = None  # a stop's rest frame (FLAG_REST): holding it is no underrun
        self.rests = 0  # rest frames received (stops that settled)

    def push(self, seq: int, t: float, q: np.ndarray, starts_instruction: bool = False, cut: bool = False,
             rest: bool = False) -> None:  # fmt: skip
        """One frame; ``cut`` (protocol v2): it replaces every held frame with this ``seq`` or later;
        ``rest``: a stop's last frame, held without counting underruns until the next frame."""
        with self._lock:
            if cut and self.last_seq is not None and seq <= self.last_seq:
                self._truncate(seq)
            if self.last_seq is not None and seq == 0 and self.last_seq > 0:  # new session after reconnect
                self._offset = (self._t[-1] if self._t else 0.0) + 1.0 / self.fps
            elif self.last_seq is not None and seq != self.last_seq + 1:
                self.gaps += 1
            t = t + self._offset
            if self._t and t <= self._t[-1]:  # duplicate/out of order: keep times increasing
                self.gaps += 1
                return
            self.last_seq = seq
            self._t.append(t)
            self._q.append(np.asarray(q, dtype=np.float32))
            self._seq.append(seq)
            self.received += 1
            self.max_frames = max(self.max_frames, len(self._t))
            if starts_instruction:
                self.instruction_starts.append(seq)
            if rest:
                self._rest_seq, self.rests = seq, self.rests + 1

    def _truncate(self, seq: int) -> None:
        """Drop the frames from ``seq`` on (lock held). The server cuts ahead of the playhead it
        estimates, so normally none of them has been played; when one has (a late cut), the cursor
        never goes back: the new frames are played from where it is."""
        while self._seq and self._seq[-1] >= seq:
            if self.cursor is not None and self._t[-1] <= self.cursor:
                self.late_cuts += 1
                break
            self._t.pop(), self._q.pop(), self._seq.pop()
            self.replaced += 1
        if self._rest_seq is not None and self._rest_seq >= seq:
            self._rest_seq = None
        self.last_seq = seq - 1

    def __len__(self) -> int:
        with self._lock:
            return len(self._t)

    @property
    def newest_time(self) -> float | None:
        with self._lock:
            return self._t[-1] if self._t else None

    def pending_seconds(self) -> float:
        """Motion received but not yet played."""
        with self._lock:
            if not self._t:
                return 0.0
            return self._t[-1] - (self.cursor if self.cursor is not None else self._t[0])

    def stream_cursor(self) -> float | None:
        """The played stream time in the current session's clock (None before its first frame is played)."""
        with self._lock:
            if self.cursor is None or self.cursor < self._offset:
                return None
            return self.cursor - self._offset

    def held(self) -> list[tuple[int, np.ndarray]]:
        """``(seq, joints)`` of the frames held: the last ``keep_seconds`` played and those not yet played."""
        with self._lock:
            return [(seq, q.copy()) for seq, q in zip(self._seq, self._q)]

    def resting(self) -> bool:
        """The cursor holds a stop's rest frame (the robot stands still by design)."""
        with self._lock:
            return bool(self._t) and self._seq[-1] == self._rest_seq and self.cursor is not None and self.cursor >= self._t[-1] - 1e-9

    def drained(self) -> bool:
        with self._lock:
            return self.cursor is not None and bool(self._t) and self.cursor >= self._t[-1] - 1e-9

    def read(self, dt: float = CONTROL_PERIOD) -> tuple[np.ndarray | None, int | None, bool]:
        """Advance the cursor by ``dt``: ``(joints or None before the first frame, newest seq used, underrun)``."""
        with self._lock:
            self.ticks += 1
            if not self._t:
                return None, None, False
            if self.cursor is None:
                self.cursor = self._t[0]
            else:
                self.cursor += dt
            underrun = False
            if self.cursor >= self._t[-1]:
                if self.cursor > self._t[-1] + 1e-9 and self._seq[-1] != self._rest_seq:
                    underrun = True
                    self.underruns += 1
                self.cursor = self._t[-1]
                q, seq = self._q[-1].copy(), self._seq[-1]
            else:
                q, seq = self._interpolate(self.cursor)
            while len(self._t) > 2 and self._t[1] < self.cursor - self.keep:
                self._t.popleft(), self._q.popleft(), self._seq.popleft()
            return q, seq, underrun

    def _interpolate(self, c: float) -> tuple[np.ndarray, int]:
        t = self._t
        # the cursor is close to the front after trimming: a short scan from the left
        i = 0
        n = len(t)
        while i + 1 < n and t[i + 1] <= c:
            i += 1
        if i + 1 >= n:
            return self._q[i].copy(), self._seq[i]
        w = (c - t[i]) / (t[i + 1] - t[i])
        q = (1.0 - w) * self._q[i] + w * self._q[i + 1]
        return q.astype(np.float32), (self._seq[i + 1] if w > 1e-9 else self._seq[i])

    def stats(self) -> dict[str, Any]:
        return {"received": self.received, "ticks": self.ticks, "underruns": self.underruns, "gaps": self.gaps,
                "max_frames": self.max_frames, "replaced": self.replaced, "late_cuts": self.late_cuts, "rests": self.rests}  # fmt: skip


class Player:
    """Read a cache every ``period`` seconds, scheduled against ``time.monotonic`` without drift."""

    def __init__(self, cache: MotionCache, on_tick: Callable[[np.ndarray | None, TickInfo], None] | None = None,
                 period: float = CONTROL_PERIOD, keep_tick_times: int = 100_000):  # fmt: skip
        self.cache, self.on_tick, self.period = cache, on_tick, period
        self.tick_times: deque[float] = deque(maxlen=keep_tick_times)
        self.late_ticks = 0  # ticks that started more than one period late
        self.skipped = 0  # ticks dropped after a stall of > 5 periods (schedule re-anchored)
        self._stop = threading.Event()
        self.thread: threading.Thread | None = None

    def stop(self) -> None:
        self._stop.set()

    def run(self, seconds: float | None = None, until: Callable[[], bool] | None = None, max_ticks: int | None = None) -> None:
        start = time.monotonic()
        next_tick = start
        n = 0
        while not self._stop.is_set():
            now = time.monotonic()
            if next_tick > now:
                if self._stop.wait(next_tick - now):
                    break
            elif now - next_tick > self.period:
                self.late_ticks += 1
                if now - next_tick > 5 * self.period:
                    missed = int((now - next_tick) / self.period)
                    self.skipped += missed
                    next_tick += missed * self.period
            tick_time = time.monotonic()
            self.tick_times.append(tick_time)
            q, seq, underrun = self.cache.read(self.period)
            if self.on_tick is not None:
                self.on_tick(q, TickInfo(n, tick_time, self.cache.cursor, seq, underrun))
            n += 1
            next_tick += self.period
            if max_ticks is not None and n >= max_ticks:
                break
            if seconds is not None and next_tick - start > seconds:
                break
            if until is not None and until():
                break

    def start(self, **kwargs: Any) -> threading.Thread:
        self.thread = threading.Thread(target=self.run, kwargs=kwargs, name="uniact-player", daemon=True)
        self.thread.start()
        return self.thread

    def mean_period(self) -> float:
        times = list(self.tick_times)
        return (times[-1] - times[0]) / (len(times) - 1) if len(times) > 1 else float("nan")


class StreamClient:
    """WebSocket client of ``uniact serve``; frames go into ``cache``, events into ``events``.

    Runs its own event loop in a background thread; every public method is thread-safe.
    """

    def __init__(self, url: str = DEFAULT_URL, token: str | None = None, cache: MotionCache | None = None,
                 reconnect: bool = True, max_retries: int = 5, connect_timeout: float = 5.0,
                 on_event: Callable[[dict[str, Any]], None] | None = None, report_playhead: bool = True):  # fmt: skip
        self.url, self.token = url, token
        self.cache = cache or MotionCache()
        self.reconnect, self.max_retries, self.connect_timeout = reconnect, max_retries, connect_timeout
        self.on_event = on_event
        # Tell the server how far the cache has been played, so its lead is counted from the real
        # playhead: without it a client that plays slower than real time (stalls, a slow control
        # loop) accumulates motion, and every new instruction waits behind it.
        self.report_playhead = report_playhead
        self.events: deque[dict[str, Any]] = deque(maxlen=10_000)
        self._cond = threading.Condition()
        self.connected = threading.Event()
        self.finished = threading.Event()  # the loop thread ended (closed or gave up)
        self.error: str | None = None
        self.reconnects = 0
        self._last_instruction: dict[str, Any] | None = None
        self._active_done = True
        self._loop: asyncio.AbstractEventLoop | None = None
        self._ws = None
        self._closing = False
        self._thread: threading.Thread | None = None
        self._sent_at = time.monotonic()  # the last message sent (keepalive)

    # -- lifecycle --------------------------------------------------------------------------------
    def start(self, wait: bool = True) -> StreamClient:
        self._thread = threading.Thread(target=lambda: asyncio.run(self._main()), name="uniact-client", daemon=True)
        self._thread.start()
        if wait:
            deadline = time.monotonic() + self.connect_timeout * (self.max_retries + 1)
            while not self.connected.is_set() and not self.finished.is_set() and time.monotonic() < deadline:
                self.connected.wait(0.05)
            if not self.connected.is_set():
                raise UniactError(f"cannot connect to {self.url}: {self.error or 'timeout'}")
        return self

    def close(self, timeout: float = 3.0) -> None:
        self._closing = True
        loop, ws = self._loop, self._ws
        if loop is not None and ws is not None:
            # Closing an already broken connection fails in many ways; closing is best effort.
            with contextlib.suppress(Exception):
                asyncio.run_coroutine_threadsafe(ws.close(), loop).result(timeout)
        if self._thread is not None:
            self._thread.join(timeout)

    def __enter__(self) -> StreamClient:  # noqa: PYI034 - typing.Self needs Python 3.11
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    async def _main(self) -> None:
        import websockets
        from websockets.asyncio.client import connect

        self._loop = asyncio.get_running_loop()
        attempt, delay = 0, 0.2
        try:
            while not self._closing:
                headers = {"Authorization": f"Bearer {self.token}"} if self.token else None
                try:
                    async with connect(self.url, additional_headers=headers, open_timeout=self.connect_timeout,
                                       max_size=2**26, compression=None, close_timeout=1) as ws:  # fmt: skip
                        self._ws = ws
                        attempt, delay = 0, 0.2
                        if self.connected.is_set():
                            self.reconnects += 1
                            if self._last_instruction is not None and not self._active_done:
                                await ws.send(json.dumps(self._last_instruction))  # resume after a reconnect
                        self.connected.set()
                        reporter = asyncio.create_task(self._report_playhead(ws)) if self.report_playhead else None
                        keepalive = asyncio.create_task(self._keepalive(ws))
                        try:
                            async for message in ws:
                                self._receive(message)
                        finally:
                            keepalive.cancel()
                            if reporter is not None:
                                reporter.cancel()
                    if self._closing or not self.reconnect:
                        return
                except (OSError, asyncio.TimeoutError, websockets.InvalidHandshake, websockets.ConnectionClosed) as exc:
                    self.error = self.error if not self.reconnect else f"{type(exc).__name__}: {exc}"
                    if self._closing or not self.reconnect:
                        return
                except Exception as exc:  # noqa: BLE001 - a bad URL and the like: retrying cannot help
                    self.error = f"{type(exc).__name__}: {exc}"
                    return
                finally:
                    self._ws = None
                attempt += 1
                if attempt > self.max_retries:
                    log.info("giving up on %s after %d attempts (%s)", self.url, attempt, self.error)  # the caller reports it
                    return
                await asyncio.sleep(delay)
                delay = min(delay * 2, 5.0)
        finally:
            self.finished.set()
            with self._cond:
                self._cond.notify_all()

    async def _report_playhead(self, ws) -> None:
        import websockets

        last = None
        while True:
            await asyncio.sleep(PLAYHEAD_PERIOD)
            played = self.cache.stream_cursor()
            if played is None or played == last:  # nothing new played: the server's estimate stands
                continue
            last = played
            try:
                await ws.send(json.dumps({"type": "playhead", "t": played}))
                self._sent_at = time.monotonic()
            except websockets.ConnectionClosed:
                return

    async def _keepalive(self, ws) -> None:
        """A ping (no ``t``: its pong is dropped) whenever nothing was sent for KEEPALIVE_PERIOD."""
        import websockets

        self._sent_at = time.monotonic()
        while True:
            await asyncio.sleep(max(0.1, self._sent_at + KEEPALIVE_PERIOD - time.monotonic()))
            if time.monotonic() - self._sent_at < KEEPALIVE_PERIOD:
                continue
            try:
                await ws.send(json.dumps({"type": "ping"}))
                self._sent_at = time.monotonic()
            except websockets.ConnectionClosed:
                return

    def _receive(self, message: str | bytes) -> None:
        now = time.monotonic()
        if isinstance(message, bytes):
            try:
                frame = unpack_frame(message)
            except ValueError as exc:
                log.warning("bad frame: %s", exc)
                return
            self.cache.push(frame.seq, frame.time, frame.dof_pos, frame.starts_instruction, frame.cut, frame.rest)
            return
        try:
            event = json.loads(message)
        except ValueError:
            return
        if event.get("type") == "pong" and event.get("t") is None:  # the answer to a keepalive ping
            return
        event["_recv"] = now
        if event.get("type") == "done" and self._last_instruction is not None:
            self._active_done = True
        if event.get("type") == "error" and str(event.get("message", "")).startswith(FATAL_ERRORS):
            self.error = event["message"]
            self.reconnect = False
        with self._cond:
            self.events.append(event)
            self._cond.notify_all()
        if self.on_event is not None:
            self.on_event(event)

    # -- control ----------------------------------------------------------------------------------
    def send(self, message: dict[str, Any], timeout: float = 5.0) -> float:
        """Send one control message; returns the monotonic time it was handed to the socket."""
        loop, ws = self._loop, self._ws
        if loop is None or ws is None:
            # The server may have refused us and closed between connecting and this send ("server full").
            raise UniactError(self.error or f"not connected to {self.url}")
        import websockets

        sent = self._sent_at = time.monotonic()
        try:
            asyncio.run_coroutine_threadsafe(ws.send(json.dumps(message)), loop).result(timeout)
        except (websockets.ConnectionClosed, OSError, RuntimeError) as exc:  # closed by the server (wrong token, full)
            raise UniactError(f"connection to {self.url} closed: {self.error or exc}") from None
        return sent

    def instruct(self, seconds: float | None = None, seed: int = 0, cut: bool = True, **fields: Any) -> float:
        """Send an ``instruct`` message; ``fields`` are its instruction fields (``text="..."``, or
        whatever field a modality declares) and options such as ``min_seconds``; ``None`` ones are left out.
        ``cut``: preempt in place (the new motion replaces what the cache holds beyond the server's
        cut); False queues it behind the motion already sent."""
        message: dict[str, Any] = {"type": "instruct", "seed": seed, "cut": cut}
        for key, value in (*fields.items(), ("seconds", seconds)):
            if value is not None:
                message[key] = value
        self._last_instruction, self._active_done = message, False
        return self.send(message)

    def stop_motion(self, cut: bool | None = None) -> float:
        """Send ``stop``: the motion settles to a still pose and rests (a ``stopped`` event follows).
        ``cut``: drop the frames queued ahead of the playhead first (None: the server cuts when the
        last instruction did, as ``instruct`` does by default)."""
        return self.send({"type": "stop"} if cut is None else {"type": "stop", "cut": cut})

    def ping(self, timeout: float = 2.0) -> float:
        """Round-trip time of a ping (s)."""
        t = time.monotonic()
        self.send({"type": "ping", "t": t})
        self.wait_event(lambda e: e.get("type") == "pong" and e.get("t") == t, timeout)
        return time.monotonic() - t

    def wait_event(self, predicate: Callable[[dict[str, Any]], bool], timeout: float = 10.0) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        with self._cond:
            while True:
                for event in list(self.events):
                    if predicate(event):
                        return event
                left = deadline - time.monotonic()
                if left <= 0 or self.finished.is_set():
                    raise UniactError(f"timed out waiting for an event from {self.url}" + (f" ({self.error})" if self.error else ""))
                self._cond.wait(min(left, 0.1))


# -- CLI helpers --------------------------------------------------------------------------------


def instruction_fields(instructions: dict[str, str], registry=None) -> dict[str, Any]:
    """Modality → CLI value, as the message fields each modality's plugin declares (its
    ``to_message``: the text itself, file bytes, points, ...)."""
    from uniact_core.instructions import option_list
    from uniact_core.plugins import get_registry

    registry = registry or get_registry()
    if not instructions:
        raise UniactInputError(f"give at least one instruction: {option_list(registry)}")
    fields = {}
    for modality, value in instructions.items():
        tokenizer = registry.modality(modality)
        fields[tokenizer.instruction().field] = tokenizer.to_message(value)
    return fields


def client_command(
    instructions: dict[str, str],
    record: Path | None = None,
    track: str | None = None,
    seconds: float = 10.0,
    url: str = DEFAULT_URL,
    token: str | None = None,
    seed: int = 0,
) -> None:
    import os

    import typer

    from uniact_core.motion import MotionClip

    seconds = limits.number(seconds, "--seconds", 0.0, MAX_CLIENT_SECONDS, low_open=True)  # NaN, inf, <= 0: refused
    check_url(url)
    if record is not None:
        check_output(record)  # before connecting: a bad --record must not cost a whole run
    token = token or os.environ.get("UNIACT_SERVE_TOKEN") or None
    fields = {**instruction_fields(instructions), "seconds": min(seconds, 60.0), "seed": seed}
    tracker = None
    if track:
        from uniact_core.plugins import get_registry

        tracker = get_registry().tracker(track)
    executed: list[np.ndarray] = []
    robot: list[Any] = []
    state = {"reset": False, "fell": False}

    def on_tick(q: np.ndarray | None, info: TickInfo) -> None:
        if q is None:
            return
        executed.append(q)
        if tracker is not None:
            if not state["reset"]:
                tracker.reset(q)
                state["reset"] = True
            result = tracker.step(q)
            robot.append(result)
            state["fell"] = state["fell"] or result.fell

    client = StreamClient(url, token, max_retries=2)
    client.start()
    player = Player(client.cache, on_tick)
    done = {"flag": False}

    def finished() -> bool:
        if not done["flag"]:
            done["flag"] = any(e.get("type") in ("done", "error") for e in list(client.events))
        idle = len(client.cache) == 0 or client.cache.drained()  # nothing (more) to play
        return (done["flag"] or client.finished.is_set()) and idle

    interrupted = False
    try:
        client.instruct(**fields)
        player.run(seconds=seconds, until=finished)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        player.stop()
        client.close()
    errors = [str(e.get("message")) for e in client.events if e.get("type") == "error"]
    for message in errors[1:]:
        typer.echo(f"server error: {message}", err=True)
    stats = client.cache.stats()
    if errors and not executed:  # nothing ran: the error line below is the whole story
        raise UniactError(f"server error: {errors[0]}")
    typer.echo(f"executed {len(executed)} ticks ({len(executed) * CONTROL_PERIOD:.2f} s), received {stats['received']} frames, "
               f"underruns {stats['underruns']}, gaps {stats['gaps']}, mean tick {1000 * player.mean_period():.2f} ms"
               + (", interrupted" if interrupted else "") + (", robot fell" if state["fell"] else ""))  # fmt: skip
    if record is not None and executed:
        meta = {"source": url, "instructions": dict(instructions), "tracker": track, **stats}
        MotionClip(np.stack(executed), 1.0 / CONTROL_PERIOD, meta=meta).save(record)
        typer.echo(f"recorded {record}")
        if robot:
            robot_path = record.with_name(record.stem + "_robot" + record.suffix)
            MotionClip(np.stack([r.dof_pos for r in robot]), 1.0 / CONTROL_PERIOD,
                       root_pos=np.stack([r.root_pos for r in robot]), root_quat=np.stack([r.root_quat for r in robot]),
                       meta={"tracker": track, "fell": state["fell"]}).save(robot_path)  # fmt: skip
            typer.echo(f"recorded robot joints {robot_path}")
    if interrupted:
        raise KeyboardInterrupt
    # Every failure exits non-zero with one line (the CLI turns UniactError into exit 2): the
    # server refused the instruction or the connection, or the connection broke before the end.
    if errors:
        raise UniactError(f"server error: {errors[0]}")
    if not done["flag"] and client.error and client.finished.is_set():
        raise UniactError(f"connection to {url} lost: {client.error}")
