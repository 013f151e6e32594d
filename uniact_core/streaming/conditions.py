"""An ``instruct`` message's fields → what generation takes: each modality's conditions (read by
its plugin's ``from_message``), the motion's length, seed, guidance weight and search."""

from __future__ import annotations

import math
import threading
import time
from typing import Any

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.streaming.allowed_root import AllowedRoot
from uniact_core.streaming.config import ServerConfig
from uniact_core.streaming.messages import Violation
from uniact_core.streaming.timing import InstructionTiming
from uniact_core.tokenizer import MessageContext


class ConditionReader:
    """Reads instructions for one server; runs on the session worker threads."""

    def __init__(self, generator, instruction_fields: dict[str, str], config: ServerConfig, model_lock: threading.Lock,
                 root: AllowedRoot):  # fmt: skip
        self.generator = generator
        self.instruction_fields = instruction_fields  # message field -> modality
        self.config = config
        self.model_lock = model_lock
        self.root = root

    def prepare(self, fields: dict[str, Any], timing: InstructionTiming | None = None,
                raws: dict[str, Any] | None = None) -> tuple[dict[str, np.ndarray], float, float, int]:  # fmt: skip
        """An ``instruct`` message → conditions: each field a modality declares is read by that
        modality's plugin (``from_message``), which refuses what it cannot take in one line.
        ``timing`` gets the ``encode_lock`` and ``encode`` stage marks; ``raws``, when given, each
        modality's raw condition (what a search's verifiers score against)."""
        cfg = self.config
        conditions: dict[str, np.ndarray] = {}
        lock_waited = 0.0
        started = time.monotonic()
        for field_name, modality in self.instruction_fields.items():
            value = fields.get(field_name)
            if value is None:
                continue
            tokenizer = self.generator.condition_tokenizer(modality)
            raw = tokenizer.from_message(value, MessageContext(field_name, self.root.path, cfg))
            if raws is not None:
                raws[modality] = raw
            if tokenizer.is_text:  # text encoding shares the model's thread budget (as generation)
                waiting = time.monotonic()
                with self.model_lock:
                    lock_waited += time.monotonic() - waiting
                    conditions[modality] = tokenizer.encode(raw)
            else:
                conditions[modality] = tokenizer.encode(raw)
        if timing is not None:  # the lock wait is one stage, reading and encoding the fields the next
            timing.mark("encode_lock", started + lock_waited)
            timing.mark("encode")
        if not conditions:
            raise Violation(f"instruct needs at least one of {', '.join(self.instruction_fields) or '(no modality loaded)'}")
        seconds = self._seconds(fields.get("seconds", cfg.default_seconds), "seconds")
        min_seconds = min(self._seconds(fields.get("min_seconds", 0.0), "min_seconds", allow_zero=True), seconds)
        seed = fields.get("seed", 0)
        if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
            raise Violation("seed must be a non-negative integer")
        self.guidance(fields)  # refused here, before the instruction starts
        self.search(fields, {})
        return conditions, seconds, min_seconds, seed

    def search(self, fields: dict[str, Any], raws: dict[str, Any]):
        """An instruction's verifier-guided search (its ``search`` and ``search_horizon`` fields, else
        ``--search`` and ``--search-horizon``) over ``raws``; None when it is 1 (plain sampling)."""
        from uniact_core.generator.search import Search, check_horizon, check_search

        n = self.config.search if fields.get("search") is None else fields["search"]
        horizon = self.config.search_horizon if fields.get("search_horizon") is None else fields["search_horizon"]
        try:
            n, horizon = check_search(n), check_horizon(horizon, "search_horizon")
        except UniactInputError as exc:
            raise Violation(str(exc)) from None
        return Search(n, raws, horizon=horizon) if n > 1 else None

    def guidance(self, fields: dict[str, Any]) -> float | None:
        """An instruction's classifier-free guidance weight: its ``guidance`` field, else ``--guidance``."""
        from uniact_core.generator.sampling import check_guidance

        if fields.get("guidance") is None:
            return self.config.guidance
        try:
            return check_guidance(fields["guidance"])
        except UniactInputError as exc:
            raise Violation(str(exc)) from None

    def _seconds(self, value: Any, name: str, allow_zero: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise Violation(f"{name} must be a number")
        if value < 0 or (value == 0 and not allow_zero) or value > self.config.max_seconds:
            raise Violation(f"{name} must be in (0, {self.config.max_seconds:g}] s, got {value}")
        return float(value)
