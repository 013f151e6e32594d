"""Wire format of the motion stream.

Control messages and events are JSON text messages with a ``"type"`` field. Motion frames are
binary messages: an 18-byte little-endian header followed by ``n_dof`` float32 joint positions.

    offset size  field
    0      2     magic  b"UA"
    2      1     version (2)
    3      1     flags: bit 0 = first frame of an instruction,
                        bit 1 = cut: replaces every frame the client holds with this seq or later,
                        bit 2 = rest: a stop's last frame; the motion holds it (no underrun)
    4      4     uint32 sequence number (per session, contiguous from 0; after a cut, from the cut)
    8      8     float64 frame time in s (stream time = seq / 30)
    16     2     uint16 n_dof (29)
    18     4·n   float32 joint positions (rad, G1 joint order)
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

MAGIC = b"UA"
#: 2: instructions may preempt in place (``"cut": true``); a frame flagged FLAG_CUT restarts the
#: sequence at an earlier number, which a version-1 reader would take for duplicates.
VERSION = 2
FRAME_HEADER = struct.Struct("<2sBBIdH")
FLAG_INSTRUCTION_START = 1
FLAG_CUT = 2
#: A stop settled here: the stream holds this pose until the next instruction (a reader that
#: ignores the bit sees a hold at the newest frame, i.e. an underrun).
FLAG_REST = 4
FPS = 30.0
#: Motion the server may have in flight ahead of the client's reported playhead. 0.15 s gave no
#: underrun on the 2-core machine even with a CPU hog beside it (0.1 s did); every new instruction
#: waits behind it, so it is most of the total delay (docs/STREAMING.md).
DEFAULT_LEAD = 0.15
#: Seconds a connection may stay silent (nothing received from it or sent to it) before the server
#: closes it (1008) and frees its admission slot; ``uniact client`` pings while it has nothing to say.
DEFAULT_IDLE_TIMEOUT = 30.0
#: Where `uniact serve` listens and `uniact client` connects by default (loopback: no token needed).
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
DEFAULT_URL = f"ws://{DEFAULT_HOST}:{DEFAULT_PORT}"


@dataclass
class Frame:
    seq: int
    time: float
    dof_pos: np.ndarray  # [n_dof] float32
    flags: int = 0

    @property
    def starts_instruction(self) -> bool:
        return bool(self.flags & FLAG_INSTRUCTION_START)

    @property
    def cut(self) -> bool:
        """This frame replaces the client's frames from its ``seq`` on (docs/STREAMING.md, "Preempting in place")."""
        return bool(self.flags & FLAG_CUT)

    @property
    def rest(self) -> bool:
        """A stop's last frame: the motion rests on it (docs/STREAMING.md, "Stopping")."""
        return bool(self.flags & FLAG_REST)


def pack_frame(seq: int, time: float, dof_pos: np.ndarray, flags: int = 0) -> bytes:
    q = np.ascontiguousarray(dof_pos, dtype="<f4").reshape(-1)
    return FRAME_HEADER.pack(MAGIC, VERSION, flags, seq & 0xFFFFFFFF, float(time), q.size) + q.tobytes()


def unpack_frame(data: bytes) -> Frame:
    if len(data) < FRAME_HEADER.size:
        raise ValueError(f"frame too short ({len(data)} bytes)")
    magic, version, flags, seq, time, n = FRAME_HEADER.unpack_from(data)
    if magic != MAGIC or version != VERSION:
        raise ValueError(f"not a UniAct frame (magic {magic!r}, version {version})")
    if len(data) != FRAME_HEADER.size + 4 * n:
        raise ValueError(f"frame of {n} DoF must be {FRAME_HEADER.size + 4 * n} bytes, got {len(data)}")
    q = np.frombuffer(data, dtype="<f4", count=n, offset=FRAME_HEADER.size).astype(np.float32)
    return Frame(seq, time, q, flags)
