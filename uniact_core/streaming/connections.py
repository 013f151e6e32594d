"""One WebSocket connection to ``uniact serve``, from admission to close: the admission check, the
token check, the idle timeout, and each protocol message read into a reply or a session's work."""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import json
import logging
import math
import time
from typing import TYPE_CHECKING, Any

from uniact_core import limits
from uniact_core.errors import UniactInputError
from uniact_core.streaming.capacity import falling_behind
from uniact_core.streaming.config import ServerConfig
from uniact_core.streaming.memory import release_memory
from uniact_core.streaming.messages import ClientInstruction, Stop
from uniact_core.streaming.session import Session

if TYPE_CHECKING:
    from uniact_core.streaming.server import StreamServer

log = logging.getLogger("uniact.streaming")


async def handle_connection(server: StreamServer, websocket) -> None:
    """The ``websockets`` handler: admit, authenticate, then run a session until the peer leaves."""
    import websockets

    server.stats["connections"] += 1
    why = admission_refusal(server)
    if why is not None:
        server.stats["refused_full"] = server.stats.get("refused_full", 0) + 1
        await refuse(server.stats, websocket, f"server full: {why}; try again later", 1013)
        return
    try:
        if not await authenticate(server.config, server.stats, websocket):
            return
    except websockets.ConnectionClosed:
        return
    if websocket.request is not None and websocket.request.path.split("?", 1)[0] == "/track":
        from uniact_core.viewer.tracked import handle_tracked  # the viewer's tracked-robot mode

        await handle_tracked(server, websocket)
        return
    session = Session(server, websocket, asyncio.get_running_loop())
    server.sessions[session.id] = session
    session.thread.start()
    sender = asyncio.create_task(session.sender())
    sender.add_done_callback(lambda task: task.cancelled() or task.exception())
    log.info("session %s opened (%s)", session.id, session.peer)
    try:
        # A client that disconnects (cleanly or not) just ends its session.
        with contextlib.suppress(websockets.ConnectionClosed):
            while (message := await receive(server.stats, session, server.config.idle_timeout)) is not None:
                reply = read_message(server, session, message)
                if reply is not None:
                    await session.queue.put(json.dumps(reply))
                if sender.done():
                    break
    finally:
        session.close()
        sender.cancel()
        server.stats["max_queue"] = max(server.stats["max_queue"], session.max_queue)
        server.sessions.pop(session.id, None)
        log.info("session %s closed (%s)", session.id, session.peer)
        if not server.sessions:
            asyncio.get_running_loop().run_in_executor(None, release_memory, session)


def admission_refusal(server: StreamServer) -> str | None:
    """Why a new connection gets no session slot now; None when it gets one."""
    behind = falling_behind(server.sessions.values()) if server.config.max_sessions is None else []
    if len(server.sessions) < server.max_sessions and not behind:
        return None
    if server.config.max_sessions is not None:
        return f"{server.max_sessions} sessions, --max-sessions"
    if behind:
        return f"its {len(server.sessions)} sessions are already falling behind real time"
    return (f"{server.max_sessions} sessions, the most it streams in real time: "
            f"{server.capacity.tokens_per_s:.0f} tokens/s measured, {server.capacity.token_rate:g} per session")  # fmt: skip


async def refuse(stats: dict[str, int], websocket, message: str, code: int = 1008) -> None:
    stats["errors"] += 1
    log.warning("%s: %s", websocket.remote_address, message)
    # The peer may already be gone; the refusal is logged above either way.
    with contextlib.suppress(Exception):
        await websocket.send(json.dumps({"type": "error", "message": message}))
        await websocket.close(code, message[:100])


def _secret(token: str) -> bytes:
    """A token's bytes for comparison. ``surrogatepass``: JSON may carry a lone surrogate
    (``"\\ud800"``), which plain UTF-8 cannot encode (that raised, and the connection closed 1011
    instead of refusing the token)."""
    return token.encode("utf-8", "surrogatepass")


def _authorized_header(websocket, token: str) -> bool | None:
    """True/False for a bearer header that is right/wrong, None when there is none."""
    header = websocket.request.headers.get("Authorization") if websocket.request else None
    if header is None:
        return None
    scheme, _, value = header.partition(" ")
    return scheme.lower() == "bearer" and hmac.compare_digest(_secret(value.strip()), _secret(token))


async def authenticate(config: ServerConfig, stats: dict[str, int], websocket) -> bool:
    """Whether the peer presents the server's token (a bearer header or a first ``auth`` message);
    a peer that does not is refused (1008)."""
    if not config.token:
        return True
    by_header = _authorized_header(websocket, config.token)
    if by_header is True:
        return True
    if by_header is False:
        await refuse(stats, websocket, "authentication failed: wrong token")
        return False
    try:
        first = await asyncio.wait_for(websocket.recv(), config.auth_timeout)
        message = json.loads(first) if isinstance(first, str) and len(first) < 4096 else None
    except asyncio.TimeoutError:
        await refuse(stats, websocket, "authentication required: send {\"type\": \"auth\", \"token\": ...} first")
        return False
    except ValueError:
        message = None
    token = message.get("token") if isinstance(message, dict) and message.get("type") == "auth" else None
    if not isinstance(token, str):
        await refuse(stats, websocket, "authentication required: first message must be {\"type\": \"auth\", \"token\": ...} or an Authorization: Bearer header")
        return False
    if not hmac.compare_digest(_secret(token), _secret(config.token)):
        await refuse(stats, websocket, "authentication failed: wrong token")
        return False
    await websocket.send(json.dumps({"type": "auth", "ok": True}))
    return True


def idle_message(timeout: float) -> str:
    return f"idle timeout: nothing received or sent for {timeout:g} s; send a message (a ping) at least every {timeout:g} s"


async def receive(stats: dict[str, int], session: Session, timeout: float) -> str | bytes | None:
    """The session's next message; None when nothing was received or sent for ``timeout``
    seconds, after an error event and a close (1008) that say so."""
    while True:
        left = session.active_at + timeout - time.monotonic()
        if left <= 0:
            stats["idle_closed"] = stats.get("idle_closed", 0) + 1
            # bounded: a peer that reads nothing must not hold the slot in a send either (on
            # return, websockets closes the connection within its close timeout)
            with contextlib.suppress(asyncio.TimeoutError):
                await asyncio.wait_for(refuse(stats, session.ws, idle_message(timeout)), 2.0)
            return None
        try:  # cancelling recv loses no message (websockets)
            message = await asyncio.wait_for(session.ws.recv(), left if math.isfinite(left) else None)
        except asyncio.TimeoutError:
            continue  # frames may have gone out meanwhile: look again
        session.active_at = time.monotonic()
        return message


def _error(stats: dict[str, int], session: Session, message: str, **extra: Any) -> dict[str, Any]:
    stats["errors"] += 1
    log.warning("session %s (%s): %s", session.id, session.peer, message)
    return {"type": "error", "message": message, **extra}


def read_message(server: StreamServer, session: Session, message: str | bytes) -> dict[str, Any] | None:
    """One protocol message: the reply to send (a pong, an error), or None when it went to the
    session (an instruction, a stop, a playhead report)."""
    cfg, stats = server.config, server.stats
    if isinstance(message, bytes):
        return _error(stats, session, "binary messages are not accepted; send JSON text")
    if len(message) > cfg.max_message_bytes:
        return _error(stats, session, f"message of {len(message)} bytes exceeds the limit of {cfg.max_message_bytes}")
    try:
        data = limits.loads_json(message, "message")  # nesting checked on the raw text first
    except UniactInputError as exc:
        return _error(stats, session, str(exc))
    if not isinstance(data, dict) or not isinstance(data.get("type"), str):
        return _error(stats, session, 'a message must be a JSON object with a "type"')
    kind = data["type"]
    if kind == "ping":
        return {"type": "pong", "t": data.get("t"), "server_time": time.monotonic()}
    if kind == "auth":
        return {"type": "auth", "ok": True}
    if kind == "stop":
        if "cut" in data and not isinstance(data["cut"], bool):
            return _error(stats, session, f'"cut" must be true or false, got {data["cut"]!r}')
        session.submit(Stop(time.monotonic(), data.get("cut")))
        return None
    if kind == "playhead":
        played = data.get("t")
        if isinstance(played, bool) or not isinstance(played, (int, float)) or not math.isfinite(played) or played < 0:
            return _error(stats, session, f'playhead "t" must be a finite number of stream seconds >= 0, got {played!r}')
        session.playhead.report(float(played))
        return None
    if kind == "instruct":
        text_field = server.text_field
        text = data.get(text_field) if text_field else None
        if isinstance(text, str) and len(text) > cfg.max_text_chars:  # cheap checks before queueing
            return _error(stats, session, f"{text_field} has {len(text)} characters; the limit is {cfg.max_text_chars}")
        if "cut" in data and not isinstance(data["cut"], bool):
            return _error(stats, session, f'"cut" must be true or false, got {data["cut"]!r}')
        session.submit(ClientInstruction(next(server.instruction_ids), data, time.monotonic()))
        return None
    return _error(stats, session, f"unknown message type {kind!r} (expected instruct, stop, playhead, ping or auth)")
