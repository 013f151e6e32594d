"""What ``uniact serve`` is started with: :class:`ServerConfig`, checked before anything loads."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from uniact_core import limits
from uniact_core.errors import UniactInputError
from uniact_core.streaming.capacity import MAX_SESSIONS_CEILING
from uniact_core.streaming.protocol import DEFAULT_HOST, DEFAULT_IDLE_TIMEOUT, DEFAULT_LEAD, DEFAULT_PORT

LOOPBACK = {"127.0.0.1", "localhost", "::1"}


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
    search_horizon: float = 0.0  # seconds each search decision keeps, of an instruction without a "search_horizon" field (0: one chunk)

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
        from uniact_core.generator.search import check_horizon, check_search

        self.search = check_search(self.search, "--search")
        self.search_horizon = check_horizon(self.search_horizon, "--search-horizon")
        if self.max_sessions is not None and (isinstance(self.max_sessions, bool) or not isinstance(self.max_sessions, int)
                                              or not 1 <= self.max_sessions <= MAX_SESSIONS_CEILING):  # fmt: skip
            raise UniactInputError(f"--max-sessions must be an integer in [1, {MAX_SESSIONS_CEILING}], got {self.max_sessions!r}")
        if not 1 <= self.queue_size <= 4096:
            raise UniactInputError(f"queue_size must be in [1, 4096], got {self.queue_size}")
        if self.allowed_root is not None and not Path(self.allowed_root).is_dir():
            raise UniactInputError(f"--allowed-root {self.allowed_root} is not a directory")
