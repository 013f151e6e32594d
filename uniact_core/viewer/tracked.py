"""``/track``: the viewer's tracked-robot mode — the server runs the tracker, the page draws the robot.

A browser cannot run MuJoCo, so for this mode the server does what ``uniact client --track`` does
on a robot's computer: a :class:`~uniact_core.streaming.client.StreamClient` connected to this same
server (loopback, same token) fills a 50 Hz :class:`~uniact_core.streaming.client.MotionCache`; a
:class:`~uniact_core.streaming.client.Player` feeds every tick to the tracker in the simulated G1
and each resulting pose goes to the browser. So the motion the page shows went through exactly the
path the Python client uses (cache, pacing reports, tracker), and the server's generation code is
not touched.

Messages to the page: the server's JSON events (``started``, ``done``, ``error``, ...) forwarded,
``{"type": "fell"}`` when the judge calls a fall (the robot restarts from the reference), and
binary poses — the 18-byte frame header of :mod:`uniact_core.streaming.protocol` with magic
``b"UT"`` and 36 float32: pelvis xyz, pelvis quaternion wxyz, 29 joint angles. Flags: bit 0 the
first pose of an instruction, bit 1 a fall.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import threading
from typing import Any
from urllib.parse import parse_qs, urlsplit

import numpy as np

from uniact_core.streaming.protocol import FRAME_HEADER

log = logging.getLogger("uniact.viewer")

POSE_MAGIC = b"UT"
POSE_VERSION = 1
FLAG_FIRST = 1
FLAG_FELL = 2
#: Messages from the page that go on to the motion server; the rest are answered here.
FORWARDED = ("instruct", "stop")


def pack_pose(seq: int, t: float, root_pos, root_quat, dof_pos, flags: int = 0) -> bytes:
    values = np.concatenate([np.asarray(root_pos, "<f4"), np.asarray(root_quat, "<f4"), np.asarray(dof_pos, "<f4")])
    return FRAME_HEADER.pack(POSE_MAGIC, POSE_VERSION, flags, seq & 0xFFFFFFFF, float(t), values.size) + values.tobytes()


def unpack_pose(data: bytes) -> tuple[int, int, float, np.ndarray, np.ndarray, np.ndarray]:
    """``(flags, seq, t, root_pos [3], root_quat [4], dof_pos [n])`` of a pose message."""
    magic, version, flags, seq, t, n = FRAME_HEADER.unpack_from(data)
    if magic != POSE_MAGIC or version != POSE_VERSION or len(data) != FRAME_HEADER.size + 4 * n:
        raise ValueError("not a UniAct pose message")
    values = np.frombuffer(data, dtype="<f4", count=n, offset=FRAME_HEADER.size)
    return flags, seq, t, values[:3], values[3:7], values[7:]


class TrackedSession:
    """One browser in tracked mode: its loopback stream client, player thread and tracker."""

    def __init__(self, server, websocket, tracker_name: str, loop: asyncio.AbstractEventLoop):
        from uniact_core.plugins import get_registry
        from uniact_core.streaming.client import MotionCache, StreamClient

        self.ws, self.loop = websocket, loop
        self.idle_timeout = server.config.idle_timeout
        self.tracker_name = tracker_name
        self.tracker = get_registry().tracker(tracker_name)
        host = server.config.host if server.config.host not in ("0.0.0.0", "::", "") else "127.0.0.1"
        self.client = StreamClient(f"ws://{host}:{server.port}", server.config.token, MotionCache(),
                                   reconnect=False, on_event=self._forward_event)  # fmt: skip
        self.player = None
        self.seq = 0
        self._reset_needed = True
        self._first_pending = False
        self._sending: asyncio.Future | None = None
        self.falls = 0

    # -- player thread ------------------------------------------------------------------------------
    def _send_threadsafe(self, message: str | bytes, drop_if_busy: bool = False) -> None:
        # Poses are dropped while the previous one is still being written (a slow page), never queued.
        if drop_if_busy and self._sending is not None and not self._sending.done():
            return
        with contextlib.suppress(RuntimeError):  # the loop is closing: the session is over
            future = asyncio.run_coroutine_threadsafe(self.ws.send(message), self.loop)
            future.add_done_callback(lambda f: f.cancelled() or f.exception())
            if drop_if_busy:
                self._sending = future

    def _forward_event(self, event: dict[str, Any]) -> None:
        event = {k: v for k, v in event.items() if not k.startswith("_")}
        if event.get("type") == "started":
            self._first_pending = True
        self._send_threadsafe(json.dumps(event))

    def _on_tick(self, q: np.ndarray | None, info) -> None:
        if q is None:
            return
        try:
            if self._reset_needed:
                self.tracker.reset(q)
                self._reset_needed = False
            result = self.tracker.step(q)
        except Exception as exc:  # a failing tracker must not silently end the player thread
            log.warning("tracked viewer: %s failed: %s", self.tracker_name, exc, exc_info=True)
            self._send_threadsafe(json.dumps({"type": "error", "message": f"tracker {self.tracker_name} failed: {exc}"}))
            self._reset_needed = True
            return
        flags = 0
        if self._first_pending:
            flags, self._first_pending = flags | FLAG_FIRST, False
        if result.fell:
            flags |= FLAG_FELL
            self.falls += 1
            self._reset_needed = True  # stand up again on the reference at the next tick
            self._send_threadsafe(json.dumps({"type": "fell", "reason": result.reason}))
        pose = pack_pose(self.seq, info.cursor or 0.0, result.root_pos, result.root_quat, result.dof_pos, flags)
        self.seq += 1
        self._send_threadsafe(pose, drop_if_busy=not flags)

    # -- event loop side ----------------------------------------------------------------------------
    async def run(self) -> None:
        import websockets

        from uniact_core.errors import UniactError
        from uniact_core.streaming.client import Player

        try:
            await asyncio.to_thread(self.client.start)
        except UniactError as exc:  # e.g. the server is full: the page shows why
            await self.ws.send(json.dumps({"type": "error", "message": f"tracked mode: {exc}"}))
            return
        self.player = Player(self.client.cache, self._on_tick)
        thread = threading.Thread(target=self.player.run, name="uniact-viewer-track", daemon=True)
        thread.start()
        log.info("tracked viewer session (%s) on %s", self.tracker_name, self.client.url)
        try:
            with contextlib.suppress(websockets.ConnectionClosed):
                while (message := await self._receive()) is not None:
                    reply = await asyncio.to_thread(self._handle, message)
                    if reply is not None:
                        await self.ws.send(json.dumps(reply))
        finally:
            self.player.stop()
            await asyncio.to_thread(thread.join, 2.0)
            await asyncio.to_thread(self.client.close)

    async def _receive(self) -> str | bytes | None:
        """The page's next message; None when it sent nothing for the server's idle timeout (the
        page pings every 2 s), after an error event and a close (1008): the poses this mode sends
        on every tick do not keep a page that is gone in its slot (its loopback stream's)."""
        import math

        timeout = self.idle_timeout
        try:
            return await asyncio.wait_for(self.ws.recv(), timeout if math.isfinite(timeout) else None)
        except asyncio.TimeoutError:
            message = f"idle timeout: no message for {timeout:g} s; send one (a ping) at least every {timeout:g} s"
            log.warning("tracked viewer: %s", message)
            with contextlib.suppress(Exception):  # the page may be gone, or not reading
                await asyncio.wait_for(self.ws.send(json.dumps({"type": "error", "message": message})), 2.0)
                await asyncio.wait_for(self.ws.close(1008, "idle timeout"), 2.0)
            return None

    def _handle(self, message: str | bytes) -> dict[str, Any] | None:
        from uniact_core import limits
        from uniact_core.errors import UniactInputError

        if isinstance(message, bytes):
            return {"type": "error", "message": "binary messages are not accepted; send JSON text"}
        try:
            data = limits.loads_json(message, "message")  # the main endpoint's nesting bound, on the raw text
        except UniactInputError as exc:  # was RecursionError on deep nesting: close 1011
            return {"type": "error", "message": str(exc)}
        if not isinstance(data, dict) or not isinstance(data.get("type"), str):
            return {"type": "error", "message": 'a message must be a JSON object with a "type"'}
        kind = data["type"]
        if kind == "ping":
            return {"type": "pong", "t": data.get("t")}
        if kind in ("auth", "playhead"):
            return None  # already authenticated; the loopback client reports its own playhead
        if kind in FORWARDED:
            try:
                self.client.send(data)
            except Exception as exc:  # noqa: BLE001 - the loopback connection is gone: tell the page
                return {"type": "error", "message": f"tracked mode lost its stream: {exc}"}
            return None
        return {"type": "error", "message": f"unknown message type {kind!r} (expected instruct, stop, ping or auth)"}


async def handle_tracked(server, websocket) -> None:
    """Serve one ``/track`` connection (call after the server authenticated it)."""
    from uniact_core.errors import UniactError
    from uniact_core.plugins import get_registry

    query = parse_qs(urlsplit(websocket.request.path).query)
    try:
        # unnamed: the tracker registered for streamed motion (role "stream")
        name = query["tracker"][0] if query.get("tracker") else get_registry().default_tracker("stream")
        # Building a tracker may load an ONNX policy: off the event loop, which serves everyone.
        session = await asyncio.to_thread(TrackedSession, server, websocket, name, asyncio.get_running_loop())
    except UniactError as exc:
        with contextlib.suppress(Exception):
            await websocket.send(json.dumps({"type": "error", "message": f"tracked mode: {exc}"}))
            await websocket.close(1008, "unknown tracker")
        return
    await session.run()
