"""Real-time motion streaming (paper §"Real-time motion streaming"): protocol, server, client, cache.
Imports the core (generator, registry, judge) and websockets, never a plugin.

* :mod:`.protocol` — the wire format (JSON control messages, binary motion frames).
* :mod:`.server` — ``uniact serve``: :class:`~.server.StreamServer` assembled from the parts below.

  * :mod:`.config` — ``ServerConfig``, checked before the model loads.
  * :mod:`.connections` — one connection: admission, token check, idle timeout, message reading.
  * :mod:`.messages` — a message on its way to a session (``ClientInstruction``, ``Stop``) or refused (``Violation``).
  * :mod:`.conditions` — an ``instruct`` message's fields → the generator's conditions.
  * :mod:`.allowed_root` — file paths confined to ``--allowed-root``, absolute paths kept out of errors.
  * :mod:`.session` — the session worker: instructions → tokens → decoded, paced frames.
  * :mod:`.playhead` — the server's estimate of a client's playhead.
  * :mod:`.pacing` — the adaptive lead over that playhead.
  * :mod:`.seam` — the cross-fade at an instruction's start and a stop's settle.
  * :mod:`.rewind` — preempting in place: decoder states and frames kept for a cut, and its undo.
  * :mod:`.capacity` — admission control's measurement and starving detection.
  * :mod:`.timing` — an instruction's stage timing (``uniact eval latency``).
  * :mod:`.memory` — freed heap handed back to the OS after the last session.
* :mod:`.client` — ``uniact client``: a client with a 50 Hz motion cache feeding a tracker.
* :mod:`.latency` — ``uniact bench latency``: the Table 3 timing breakdown.
* :mod:`.commands` — the typer options of ``uniact serve``, ``client`` and ``bench latency``.

See docs/STREAMING.md.
"""

from uniact_core.streaming.protocol import FRAME_HEADER, Frame, pack_frame, unpack_frame

__all__ = ["FRAME_HEADER", "Frame", "pack_frame", "unpack_frame"]
