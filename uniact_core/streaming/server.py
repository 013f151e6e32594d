"""``uniact serve``: a WebSocket motion server (asyncio + ``websockets``).

One :class:`Session` per connection. Its worker thread tokenizes instructions, generates motion
tokens (the shared model under one lock, token by token, so sessions interleave), decodes them
with the session's own causal :class:`~uniact_core.fsq_autoencoder.ChunkedDecoder` every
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

import contextlib
import asyncio
import base64
import concurrent.futures
import hmac
import io
import itertools
import json
import logging
import math
import os
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.errors import UniactError, UniactInputError
from uniact_core.streaming.protocol import DEFAULT_LEAD, FLAG_INSTRUCTION_START, pack_frame

log = logging.getLogger("uniact.streaming")

LOOPBACK = {"127.0.0.1", "localhost", "::1"}
HISTORY_TOKENS = 10


@dataclass
class ServerConfig:
    host: str = "127.0.0.1"
    port: int = 8765
    token: str | None = None
    allowed_root: Path | None = None  # None: file paths are refused
    chunk: int = 2  # tokens per decoder push
    lead: float = DEFAULT_LEAD  # seconds of motion the server may run ahead of the client playhead
    queue_size: int = 64  # messages per session (frames + events)
    max_sessions: int = 64
    max_message_bytes: int = 16 * 2**20  # application limit -> error event
    max_text_chars: int = 1000
    max_audio_seconds: float = 120.0
    max_trajectory_points: int = 10_000
    max_seconds: float = 60.0  # longest motion one instruction may ask for
    default_seconds: float = 8.0
    auth_timeout: float = 5.0
    temperature: float = 0.8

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
        if self.chunk < 1:
            raise UniactInputError("--chunk must be >= 1")
        if self.allowed_root is not None and not Path(self.allowed_root).is_dir():
            raise UniactInputError(f"--allowed-root {self.allowed_root} is not a directory")


class Violation(UniactInputError):
    """A message the server refuses; answered with an error event."""


@dataclass
class Instruction:
    id: int
    fields: dict[str, Any]
    received: float  # time.monotonic() at receipt


@dataclass
class InstructionTiming:
    received: float
    first_token: float | None = None
    first_frame: float | None = None
    tokens: int = 0
    frames: int = 0
    decode_s: list[float] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        ms = lambda t: None if t is None else round(1000 * (t - self.received), 3)  # noqa: E731
        return {
            "first_token_ms": ms(self.first_token),
            "first_frame_ms": ms(self.first_frame),
            "decode_ms_per_chunk": round(1000 * float(np.mean(self.decode_s)), 4) if self.decode_s else None,
            "tokens": self.tokens,
            "frames": self.frames,
        }


class _Stop:
    id = None


STOP = _Stop()


class Session:
    """One connection: its queue, worker thread, decoder and token history."""

    _ids = itertools.count(1)

    def __init__(self, server: "StreamServer", websocket, loop: asyncio.AbstractEventLoop):
        self.id = next(self._ids)
        self.server, self.ws, self.loop = server, websocket, loop
        self.config = server.config
        self.queue: asyncio.Queue = asyncio.Queue(self.config.queue_size)
        self.max_queue = 0
        self.paused = 0  # times the worker waited on a full queue
        self.closed = threading.Event()
        self._cond = threading.Condition()
        self._pending: Instruction | _Stop | None = None
        self.history: deque[int] = deque(maxlen=HISTORY_TOKENS)
        self.decoder = None
        self.seq = 0
        self._est: float | None = None  # estimated client playhead (stream seconds)
        self._est_at = 0.0
        self._reported: tuple[float, float] | None = None  # (client playhead, monotonic time received)
        self.thread = threading.Thread(target=self._run, name=f"uniact-session-{self.id}", daemon=True)

    # -- event loop side -------------------------------------------------------------------------
    @property
    def peer(self) -> str:
        try:
            host, port = self.ws.remote_address[:2]
            return f"{host}:{port}"
        except Exception:
            return "?"

    def submit(self, item: Instruction | _Stop) -> None:
        with self._cond:
            self._pending = item
            self._cond.notify_all()

    def close(self) -> None:
        self.closed.set()
        with self._cond:
            self._cond.notify_all()

    async def sender(self) -> None:
        while True:
            item = await self.queue.get()
            await self.ws.send(item)

    # -- worker side -------------------------------------------------------------------------------
    def _preempted(self) -> bool:
        return self._pending is not None or self.closed.is_set()

    def _put(self, item: str | bytes) -> bool:
        """Blocking, thread-safe put: generation pauses while the client's queue is full."""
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

    def _playhead(self, now: float) -> float:
        if self._est is None:
            return -math.inf
        last_emitted = (self.seq - 1) / self.server.fps
        reported, self._reported = self._reported, None
        if reported is not None:  # the client's word replaces the real-time estimate
            played, at = reported
            self._est, self._est_at = played, at
        self._est = min(self._est + (now - self._est_at), last_emitted)
        self._est_at = now
        return self._est

    def _pace(self, frame_time: float) -> None:
        lead = self.config.lead
        if not math.isfinite(lead):
            return
        while not self._preempted():
            now = time.monotonic()
            if self._est is None:
                self._est, self._est_at = frame_time, now
                return
            gap = frame_time - (self._playhead(now) + lead)
            if gap <= 0:
                return
            self.closed.wait(min(gap, 0.05))

    def _emit(self, frames: np.ndarray, first: bool, timing: InstructionTiming) -> bool:
        fps = self.server.fps
        for i, q in enumerate(frames):
            t = self.seq / fps
            self._pace(t)  # after a preemption the rest of the chunk goes out at once (continuity)
            flags = FLAG_INSTRUCTION_START if (first and i == 0) else 0
            if not self._put(pack_frame(self.seq, t, q, flags)):
                return False
            if timing.first_frame is None:
                timing.first_frame = time.monotonic()
            self.seq += 1
            timing.frames += 1
        return True

    def _run(self) -> None:
        try:
            while not self.closed.is_set():
                with self._cond:
                    while self._pending is None and not self.closed.is_set():
                        self._cond.wait(0.5)
                    item, self._pending = self._pending, None
                if item is None or self.closed.is_set():
                    break
                if item is STOP:
                    continue
                self._execute(item)
        except Exception:  # never let a worker die silently
            log.exception("session %s: worker failed", self.id)
        finally:
            self.closed.set()

    def _execute(self, instr: Instruction) -> None:
        server = self.server
        try:
            conditions, seconds, min_seconds, seed = server.prepare(instr.fields)
        except (UniactError, ValueError, TypeError, KeyError, OverflowError) as exc:
            log.warning("session %s (%s): instruction %s refused: %s", self.id, self.peer, instr.id, exc)
            self.event("error", id=instr.id, message=str(exc))
            return
        if self.decoder is None:
            self.decoder = server.target.stream_decoder()
        self.event("started", id=instr.id, first_seq=self.seq, history=len(self.history), server_time=time.monotonic())
        timing = InstructionTiming(instr.received)
        tokens = server.token_stream(conditions, list(self.history), seconds, min_seconds, seed)
        pending: list[int] = []
        first, reason = True, "complete"
        try:
            while True:
                if self._preempted():
                    reason = "stopped" if self._pending is STOP else "preempted"
                    break
                with server.model_lock:
                    token = next(tokens, None)
                if token is None:
                    break
                if timing.first_token is None:
                    timing.first_token = time.monotonic()
                timing.tokens += 1
                self.history.append(int(token))
                pending.append(int(token))
                if len(pending) >= self.config.chunk:
                    if not self._decode_emit(pending, first, timing):
                        return
                    pending, first = [], False
            if pending and not self.closed.is_set():  # keep decoder state == history
                self._decode_emit(pending, first, timing)
        except Exception as exc:  # a failed generation ends this instruction, not the session
            log.warning("session %s: instruction %s failed: %s", self.id, instr.id, exc, exc_info=not isinstance(exc, UniactError))
            self.event("error", id=instr.id, message=f"generation failed: {exc}")
            return
        finally:
            tokens.close()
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


class StreamServer:
    """The motion server. ``generator`` is shared by every session (inference under ``model_lock``)."""

    def __init__(self, generator, config: ServerConfig | None = None):
        from uniact_core.generator.sampling import Sampling  # noqa: F401  (fail early if missing)

        self.generator = generator
        self.config = config or ServerConfig()
        self.config.check()
        self.vocab = generator.vocab
        self.target = self.vocab.tokenizer(generator.spec.target_modality)
        self.fps = float(self.target.feature_fps)
        self.token_rate = float(self.target.token_rate)
        self.rates = {m: self.vocab.tokenizer(m).token_rate for m in self.vocab.modalities}
        self.model_lock = threading.Lock()
        self.sessions: dict[int, Session] = {}
        self.port: int | None = None
        self.stats = {"connections": 0, "errors": 0, "max_queue": 0}
        self._instr_ids = itertools.count(1)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._root = Path(self.config.allowed_root).resolve() if self.config.allowed_root else None

    # -- instruction parsing (worker thread) ------------------------------------------------------
    def _path(self, value: Any, what: str) -> Path:
        if not isinstance(value, str) or not value:
            raise Violation(f"{what}.path must be a non-empty string")
        if self._root is None:
            raise Violation(f"{what}: file paths are disabled on this server (start it with --allowed-root DIR)")
        path = (self._root / value).resolve()
        if not path.is_relative_to(self._root):
            raise Violation(f"{what}: path {value!r} is outside the allowed root")
        if not path.is_file():
            raise Violation(f"{what}: no file {value!r} under the allowed root")
        return path

    def _music(self, spec: Any) -> Any:
        import soundfile as sf

        cfg = self.config
        tokenizer = self.vocab.tokenizer("music")
        if isinstance(spec, dict) and "path" in spec:
            path = self._path(spec["path"], "music")
            # Check the length before decoding; a format libsndfile cannot read (e.g. mp3) is left to
            # the loader, which reports a broken file, and its length is checked after decoding.
            duration = None
            with contextlib.suppress(RuntimeError, sf.LibsndfileError):
                duration = sf.info(str(path)).duration
            if duration is not None and duration > cfg.max_audio_seconds:
                raise Violation(f"music lasts {duration:.0f} s; the limit is {cfg.max_audio_seconds:.0f} s")
            audio, sr = tokenizer.load(path)
        else:
            data = spec.get("base64") if isinstance(spec, dict) else spec
            if not isinstance(data, str):
                raise Violation('music must be {"path": ...} or {"base64": "<audio file bytes>"}')
            try:
                raw = base64.b64decode(data, validate=True)
            except (ValueError, TypeError) as exc:
                raise Violation(f"music: invalid base64 ({exc})") from None
            try:
                info = sf.info(io.BytesIO(raw))
                if info.duration > cfg.max_audio_seconds:
                    raise Violation(f"music lasts {info.duration:.0f} s; the limit is {cfg.max_audio_seconds:.0f} s")
                audio, sr = sf.read(io.BytesIO(raw), dtype="float32", always_2d=True)
            except Violation:
                raise
            except Exception as exc:  # libsndfile raises several types for garbage
                raise Violation(f"music: cannot decode the audio bytes (WAV/FLAC/OGG expected): {exc}") from None
            audio = audio.mean(axis=1)
        if len(audio) / sr > cfg.max_audio_seconds:
            raise Violation(f"music lasts {len(audio) / sr:.0f} s; the limit is {cfg.max_audio_seconds:.0f} s")
        return tokenizer.encode((audio, sr))

    def _trajectory(self, spec: Any) -> Any:
        tokenizer = self.vocab.tokenizer("trajectory")
        limit = self.config.max_trajectory_points
        if not isinstance(spec, dict):
            raise Violation('trajectory must be an object: {"positions", "fps"}, {"waypoints", "speed"} or {"path"}')
        if "path" in spec:
            traj = tokenizer.load(self._path(spec["path"], "trajectory"))
        else:
            from uniact_trajectory.tokenizer import Trajectory

            key = "positions" if "positions" in spec else "waypoints" if "waypoints" in spec else None
            if key is None:
                raise Violation("trajectory needs positions+fps, waypoints+speed or path")
            points = spec[key]
            if not isinstance(points, list) or len(points) > limit:
                raise Violation(f"trajectory.{key} must be a list of at most {limit} [x, y] points")
            array = np.asarray(points, dtype=np.float64)
            if key == "positions":
                traj = Trajectory(array, float(spec.get("fps", 0)), spec.get("heading"))
            else:
                traj = Trajectory.from_waypoints(array, float(spec.get("speed", 0)), spec.get("heading"))
        if len(traj.positions) > limit:
            raise Violation(f"trajectory has {len(traj.positions)} points; the limit is {limit}")
        return tokenizer.encode(traj)

    def prepare(self, fields: dict[str, Any]) -> tuple[dict[str, np.ndarray], float, float, int]:
        cfg = self.config
        conditions: dict[str, np.ndarray] = {}
        text = fields.get("text")
        if text is not None:
            if not isinstance(text, str) or not text.strip():
                raise Violation("text must be a non-empty string")
            if len(text) > cfg.max_text_chars:
                raise Violation(f"text has {len(text)} characters; the limit is {cfg.max_text_chars}")
            with self.model_lock:
                conditions["text"] = self.vocab.tokenizer("text").encode(text)
        if fields.get("music") is not None:
            conditions["music"] = self._music(fields["music"])
        if fields.get("trajectory") is not None:
            conditions["trajectory"] = self._trajectory(fields["trajectory"])
        if fields.get("motion") is not None:
            spec = fields["motion"]
            if not isinstance(spec, dict) or "path" not in spec:
                raise Violation('motion must be {"path": ...}')
            tokenizer = self.vocab.tokenizer("motion")
            conditions["motion"] = tokenizer.encode(tokenizer.load(self._path(spec["path"], "motion")))
        if not conditions:
            raise Violation("instruct needs at least one of text, music, trajectory, motion")
        seconds = self._seconds(fields.get("seconds", cfg.default_seconds), "seconds")
        min_seconds = min(self._seconds(fields.get("min_seconds", 0.0), "min_seconds", allow_zero=True), seconds)
        seed = fields.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
            raise Violation("seed must be a non-negative integer")
        return conditions, seconds, min_seconds, seed

    def _seconds(self, value: Any, name: str, allow_zero: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise Violation(f"{name} must be a number")
        if value < 0 or (value == 0 and not allow_zero) or value > self.config.max_seconds:
            raise Violation(f"{name} must be in (0, {self.config.max_seconds:g}] s, got {value}")
        return float(value)

    def token_stream(self, conditions, history: list[int], seconds: float, min_seconds: float, seed: int):
        from uniact_core.generator.sampling import Sampling, generate_conditioned, generate_tokens

        sampling = Sampling(temperature=self.config.temperature, seed=seed)
        hist = np.asarray(history, dtype=np.int64) if history else None
        timed = [m for m, r in self.rates.items() if r is not None and m in conditions]
        if timed:
            return generate_conditioned(self.generator, conditions, self.rates, self.token_rate, hist, seconds, sampling)
        n = max(1, int(round(seconds * self.token_rate)))
        return generate_tokens(self.generator, conditions, hist, n, int(round(min_seconds * self.token_rate)), sampling)

    # -- connections ------------------------------------------------------------------------------
    def _authorized_header(self, websocket) -> bool | None:
        """True/False for a bearer header that is right/wrong, None when there is none."""
        header = websocket.request.headers.get("Authorization") if websocket.request else None
        if header is None:
            return None
        scheme, _, value = header.partition(" ")
        return scheme.lower() == "bearer" and hmac.compare_digest(value.strip().encode(), self.config.token.encode())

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
        if not hmac.compare_digest(token.encode(), self.config.token.encode()):
            await self._refuse(websocket, "authentication failed: wrong token")
            return False
        await websocket.send(json.dumps({"type": "auth", "ok": True}))
        return True

    async def _handler(self, websocket) -> None:
        import websockets

        self.stats["connections"] += 1
        if len(self.sessions) >= self.config.max_sessions:
            await self._refuse(websocket, f"server full ({self.config.max_sessions} sessions)", 1013)
            return
        try:
            if not await self._authenticate(websocket):
                return
        except websockets.ConnectionClosed:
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
                async for message in websocket:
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
            data = json.loads(message)
        except ValueError as exc:
            return self._error(session, f"malformed JSON: {exc}")
        if not isinstance(data, dict) or not isinstance(data.get("type"), str):
            return self._error(session, 'a message must be a JSON object with a "type"')
        kind = data["type"]
        if kind == "ping":
            return {"type": "pong", "t": data.get("t"), "server_time": time.monotonic()}
        if kind == "auth":
            return {"type": "auth", "ok": True}
        if kind == "stop":
            session.submit(STOP)
            return None
        if kind == "playhead":
            played = data.get("t")
            if isinstance(played, bool) or not isinstance(played, (int, float)) or not math.isfinite(played) or played < 0:
                return self._error(session, f'playhead "t" must be a finite number of stream seconds >= 0, got {played!r}')
            session.report_playhead(float(played))
            return None
        if kind == "instruct":
            text = data.get("text")
            if isinstance(text, str) and len(text) > cfg.max_text_chars:  # cheap checks before queueing
                return self._error(session, f"text has {len(text)} characters; the limit is {cfg.max_text_chars}")
            instr = Instruction(next(self._instr_ids), data, time.monotonic())
            session.submit(instr)
            return None
        return self._error(session, f"unknown message type {kind!r} (expected instruct, stop, playhead, ping or auth)")

    async def serve(self, stop: asyncio.Event | None = None) -> None:
        from websockets.asyncio.server import serve

        cfg = self.config
        self._loop = asyncio.get_running_loop()
        self._stop = stop or asyncio.Event()
        async with serve(self._handler, cfg.host, cfg.port, max_size=cfg.transport_max_size, max_queue=16,
                         compression=None, ping_interval=20, ping_timeout=20, close_timeout=1) as server:  # fmt: skip
            self.port = server.sockets[0].getsockname()[1]
            log.info("uniact serve: ws://%s:%s (chunk %s, lead %.2f s)", cfg.host, self.port, cfg.chunk, cfg.lead)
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


def load_server(model: Path | None, config: ServerConfig) -> StreamServer:
    from uniact_core.generator.commands import default_generator_dir
    from uniact_core.generator.model import MotionGenerator

    config.check()
    generator = MotionGenerator.load(model or default_generator_dir())
    return StreamServer(generator, config)


def serve_command(
    host: str = "127.0.0.1",
    port: int = 8765,
    model: Path | None = None,
    token: str | None = None,
    allowed_root: Path | None = None,
    chunk: int = 2,
    lead: float = DEFAULT_LEAD,
) -> None:
    import typer

    import torch

    torch.set_num_threads(1)  # inference is serialized under one lock: one thread avoids oversubscription
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    config = ServerConfig(host=host, port=port, token=token or os.environ.get("UNIACT_SERVE_TOKEN") or None,
                          allowed_root=allowed_root, chunk=chunk, lead=lead)  # fmt: skip
    server = load_server(model, config)
    typer.echo(f"uniact serve on ws://{host}:{port} (Ctrl-C to stop)")
    try:
        asyncio.run(server.serve())
    except KeyboardInterrupt:
        typer.echo("stopped")
