"""Real-time motion streaming (paper §"Real-time motion streaming"): protocol, server, client, cache.
Imports the core (generator, registry, judge) and websockets, never a plugin.

* :mod:`.protocol` — the wire format (JSON control messages, binary motion frames).
* :mod:`.server` — ``uniact serve``: a WebSocket server generating motion per session.
* :mod:`.client` — ``uniact client``: a client with a 50 Hz motion cache feeding a tracker.
* :mod:`.latency` — ``uniact bench latency``: the Table 3 timing breakdown.

See docs/STREAMING.md.
"""

from uniact_core.streaming.protocol import FRAME_HEADER, Frame, pack_frame, unpack_frame

__all__ = ["FRAME_HEADER", "Frame", "pack_frame", "unpack_frame"]
