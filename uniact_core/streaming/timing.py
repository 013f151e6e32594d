"""Where an instruction's time goes: :data:`STAGES` from ``instruct`` received to the first motion
token, and :class:`InstructionTiming`, reported in its ``done`` event (``uniact eval latency``)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: Stages between an ``instruct`` received and its first motion token, in order; each is the time
#: from the previous stage's end (``InstructionTiming.stages``, ``uniact eval latency --json-out``).
STAGES = (
    "notice",  # received -> the worker sees it waiting (it was inside a model step or a pacing sleep)
    "boundary",  # -> the worker picks it up (rest of the chunk in flight, the old instruction's done)
    "encode_lock",  # -> the model lock is free for prompt encoding
    "encode",  # -> conditions encoded (text encoder, audio, trajectory)
    "started_event",  # -> ``started`` handed to the event loop (a thread hop)
    "prefill_lock",  # -> the model lock is free for the first step
    "prefill",  # -> the prompt's forward pass and the first token sampled
)


@dataclass
class InstructionTiming:
    received: float
    first_token: float | None = None
    first_frame: float | None = None
    tokens: int = 0
    frames: int = 0
    decode_s: list[float] = field(default_factory=list)
    marks: dict[str, float] = field(default_factory=dict)  # stage -> monotonic time it ended
    prefill_cpu: float | None = None  # the worker thread's CPU seconds during the prefill

    def mark(self, stage: str, at: float | None = None) -> None:
        self.marks[stage] = time.monotonic() if at is None else at

    def stages(self) -> dict[str, float] | None:
        """Milliseconds per stage (:data:`STAGES`), each from the end of the one before; they add up
        to ``first_token_ms``. None when the instruction never reached its first token."""
        if any(s not in self.marks for s in STAGES):
            return None
        out, before = {}, self.received
        for stage in STAGES:
            out[f"{stage}_ms"] = round(1000 * (self.marks[stage] - before), 3)
            before = self.marks[stage]
        return out

    def as_dict(self) -> dict[str, Any]:
        ms = lambda t: None if t is None else round(1000 * (t - self.received), 3)
        return {
            "first_token_ms": ms(self.first_token),
            "first_frame_ms": ms(self.first_frame),
            "decode_ms_per_chunk": round(1000 * float(np.mean(self.decode_s)), 4) if self.decode_s else None,
            "tokens": self.tokens,
            "frames": self.frames,
            "stages": self.stages(),
            "prefill_cpu_ms": None if self.prefill_cpu is None else round(1000 * self.prefill_cpu, 3),
        }
