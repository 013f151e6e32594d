"""Admission control's numbers: how many sessions this machine streams in real time (:class:`Capacity`,
measured once per model and chunk size) and which sessions' clients are starving while serving."""

from __future__ import annotations

import math
import time
import weakref
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from uniact_core.streaming.protocol import pack_frame

if TYPE_CHECKING:
    from uniact_core.streaming.server import StreamServer
    from uniact_core.streaming.session import Session

MAX_SESSIONS_CEILING = 64  # never more, whatever the measurement says (threads, sockets, queues)
# Share of the measured generation rate sessions may claim: the rest is the event loop sending
# frames, JSON, the clients' own reports, and jitter (docs/STREAMING.md, "Admission control").
CAPACITY_HEADROOM = 0.6
# While serving: a session whose client (by the server's playhead estimate) had nothing to play
# for more than this share of the last STARVING_WINDOW seconds is falling behind real time, and
# no new session is admitted until it recovers.
STARVING_SHARE = 0.1
STARVING_WINDOW = 3.0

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


def measure(server: StreamServer, seconds: float = 1.0) -> Capacity:
    """Generation rate of this machine for the server's model: one session's work (prompt, tokens,
    decoder pushes, frame packing) run for ``seconds``."""
    from uniact_core.generator.sampling import Sampling

    config, vocab, pipeline, token_rate = server.config, server.vocab, server.pipeline, server.token_rate
    name = vocab.text_modality
    text = vocab.tokenizer(name).encode("walk forward and wave") if name in vocab.modalities else None
    conditions = {name: text} if text is not None else {}
    measured = _CAPACITY_CACHE.setdefault(server.generator, {})
    if config.chunk in measured:  # one measurement per model and process (tests start many servers)
        return measured[config.chunk]
    decoder = server.target.stream_decoder()
    warm = pipeline.tokens(conditions, None, 4 / token_rate, 4 / token_rate,
                           Sampling(config.temperature, guidance=config.guidance))  # fmt: skip
    decoder.push(list(warm))  # first calls are slow (allocations, kernel selection): not the rate
    tokens = 0
    started = time.perf_counter()
    seed = 0
    productions: list[float] = []  # seconds per chunk (a new prompt's included): seeds the adaptive lead
    chunk_start = started
    while time.perf_counter() - started < seconds:
        n = max(config.chunk, int(4 * token_rate))  # ~4 s of motion per prompt
        stream = pipeline.tokens(conditions, None, n / token_rate, n / token_rate,
                                 Sampling(config.temperature, seed=seed, guidance=config.guidance))  # fmt: skip
        pending: list[int] = []
        for token in stream:
            tokens += 1
            pending.append(token)
            if len(pending) >= config.chunk:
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
    measured[config.chunk] = Capacity(tokens / elapsed, token_rate, tuple(productions))
    return measured[config.chunk]


def starving_share(starved: Iterable[tuple[float, float]], now: float) -> float:
    """Share of the last STARVING_WINDOW seconds a client had nothing to play, from its
    ``(when, seconds with nothing)`` records."""
    return sum(s for t, s in list(starved) if t > now - STARVING_WINDOW) / STARVING_WINDOW


def falling_behind(sessions: Iterable[Session]) -> list[int]:
    """Sessions whose clients starved more than STARVING_SHARE of the last few seconds: the
    machine no longer keeps up (a CPU-hungry neighbour, a measurement taken in a quiet moment)."""
    now = time.monotonic()
    return [s.id for s in list(sessions) if starving_share(s.playhead.starved, now) > STARVING_SHARE]
