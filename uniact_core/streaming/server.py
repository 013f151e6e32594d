"""``uniact serve``: a WebSocket motion server (asyncio + ``websockets``), assembled.

:class:`StreamServer` holds what its sessions share: the generator (inference under one lock),
the adaptive lead, the capacity measurement and the instruction reader; each connection
(:mod:`.connections`) gets its own :class:`~uniact_core.streaming.session.Session`.

Every protocol violation is answered by an ``error`` event and a log line; the session goes on.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import itertools
import logging
import os
import threading
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from uniact_core.errors import UniactError
from uniact_core.streaming.allowed_root import AllowedRoot
from uniact_core.streaming.capacity import MAX_SESSIONS_CEILING, Capacity, measure
from uniact_core.streaming.conditions import ConditionReader
from uniact_core.streaming.config import ServerConfig
from uniact_core.streaming.connections import handle_connection
from uniact_core.streaming.pacing import FLOOR, AdaptiveLead

if TYPE_CHECKING:
    from uniact_core.streaming.session import Session

log = logging.getLogger("uniact.streaming")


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
        self.instruction_ids = itertools.count(1)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._stop: asyncio.Event | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self.root = AllowedRoot(self.config.allowed_root)
        self.conditions = ConditionReader(generator, self.instruction_fields, self.config, self.model_lock, self.root)
        self.capacity: Capacity | None = None  # measured on the first start (or set by a test)

    # -- admission control -----------------------------------------------------------------------
    def measure_capacity(self, seconds: float = 1.0) -> Capacity:
        """Generation rate of this machine for this model (:func:`~uniact_core.streaming.capacity.measure`);
        it also seeds the adaptive lead."""
        self.capacity = measure(self, seconds)
        self._seed_lead(self.capacity)
        return self.capacity

    def _seed_lead(self, capacity: Capacity) -> None:
        """Start the adaptive lead from the measurement's chunk production times, not the ceiling."""
        if self.config.adaptive_lead and not len(self.lead):
            for seconds in capacity.productions:
                self.lead.add(seconds)

    @property
    def max_sessions(self) -> int:
        if self.config.max_sessions is not None:
            return self.config.max_sessions
        return self.capacity.sessions if self.capacity is not None else MAX_SESSIONS_CEILING

    # -- generation (worker threads) ---------------------------------------------------------------
    def token_stream(self, conditions, history: list[int], seconds: float, min_seconds: float, seed: int, guidance: float | None = None,
                     search=None):  # fmt: skip
        from uniact_core.generator.sampling import Sampling

        sampling = Sampling(temperature=self.config.temperature, seed=seed, guidance=guidance)
        hist = np.asarray(history, dtype=np.int64) if history else None
        return self.pipeline.tokens(conditions, hist, seconds, min_seconds, sampling, search=search)

    # -- serving ---------------------------------------------------------------------------------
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
        async with serve(functools.partial(handle_connection, self), cfg.host, cfg.port, max_size=cfg.transport_max_size,
                         max_queue=16, compression=None, ping_interval=20, ping_timeout=20, close_timeout=1,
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


def load_server(model: Path | None, config: ServerConfig) -> StreamServer:
    from uniact_core.generator.commands import default_generator_dir
    from uniact_core.generator.model import MotionGenerator

    config.check()
    generator = MotionGenerator.load(model or default_generator_dir())
    return StreamServer(generator, config)


def run_server(model: Path | None, *, host: str, port: int, token: str | None, allowed_root: Path | None, chunk: int,
               lead: float, max_sessions: int | None, idle_timeout: float, guidance: float | None, search: int,
               search_horizon: float) -> None:  # fmt: skip
    """``uniact serve`` with its options' values (declared once, in :mod:`.commands`): serve until Ctrl-C."""
    import torch
    import typer

    torch.set_num_threads(1)  # inference is serialized under one lock: one thread avoids oversubscription
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    config = ServerConfig(host=host, port=port, token=token or os.environ.get("UNIACT_SERVE_TOKEN") or None,
                          allowed_root=allowed_root, chunk=chunk, lead=lead, max_sessions=max_sessions, guidance=guidance,
                          idle_timeout=idle_timeout, search=search, search_horizon=search_horizon)  # fmt: skip
    server = load_server(model, config)
    if max_sessions is None:
        capacity = server.measure_capacity()
        typer.echo(f"capacity: {capacity.tokens_per_s:.0f} tokens/s = {capacity.realtime_factor:.1f}x real time per "
                   f"session -> at most {capacity.sessions} sessions (--max-sessions to override)")  # fmt: skip
    typer.echo(f"uniact serve on ws://{host}:{port} (Ctrl-C to stop)")
    typer.echo(f"live viewer: http://{host}:{port}/" + ("?token=YOUR_TOKEN" if config.token else ""))
    # Ctrl-C propagates: the CLI prints "interrupted" and exits 130, like every command.
    asyncio.run(server.serve())
