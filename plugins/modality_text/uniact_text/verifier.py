"""The text verifier: a text–motion matcher of its own, apart from the evaluator behind R@1.

The matcher (``models/verifiers/text``) has the evaluator's architecture — frozen all-MiniLM-L6-v2
sentence embedding → projection, small transformer over joint positions and velocities at 10 fps,
contrastive — but its own weights: another seed, trained on the text clips of UA-Net-mini's train
split only (``models/verifiers/text/README.md`` has the command). A search that keeps the
continuation this matcher likes best therefore does not optimise the features R@1 is read from.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.errors import MissingCheckpointError, UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.verifier import Verifier, window_frames

TRAIN_COMMAND = ("uniact train evaluator --data data/ua-net-mini-demo --out models/verifiers/text "
                 "--steps 1200 --seed 1 --modalities text")  # fmt: skip
TEXT_CACHE = 1024  # sentences whose features are kept


def default_checkpoint() -> Path:
    from uniact_core.paths import models_dir

    return models_dir() / "verifiers" / "text"


class TextVerifier(Verifier):
    """How well the motion up to the window's end matches the sentence, by the text matcher.

    A sentence describes a whole motion, so the window is judged with what led up to it: the
    matcher reads the motion from ``max(0, t1 − 10 s)`` to ``t1`` (10 s: the longest window it was
    trained on), so a continuation scores by what it makes of the motion as a whole. Score
    ``(1 + cos) / 2`` of the cosine between the matcher's unit-norm text and motion features: in
    ``[0, 1]``, 0.5 for features at right angles. On UA-Net-mini's test split the matched pairs
    score well above the mismatched ones (``models/verifiers/text/README.md``).

    Construction is free; the matcher loads on the first score (``MissingCheckpointError``, naming
    the command that trains it, when its directory is empty)."""

    modality = "text"
    description = "(1 + cos) / 2 of a text-motion matcher's features (models/verifiers/text), not the R@1 evaluator"

    def __init__(self, checkpoint: str | Path | None = None) -> None:
        self._checkpoint = None if checkpoint is None else Path(checkpoint)
        self._matcher = None
        self._texts: dict[str, np.ndarray] = {}
        self._lock = threading.Lock()

    @property
    def checkpoint(self) -> Path:
        return self._checkpoint or default_checkpoint()

    @property
    def matcher(self):
        """The trained matcher (a :class:`uniact_core.evaluation.evaluator.Evaluator`), loaded once."""
        with self._lock:
            if self._matcher is None:
                from uniact_core.evaluation.evaluator import CHECKPOINT, Evaluator

                if not (self.checkpoint / CHECKPOINT).is_file():
                    raise MissingCheckpointError(f"{self.checkpoint}: no text matcher ({CHECKPOINT}); train it with `{TRAIN_COMMAND}`")
                self._matcher = Evaluator.load(self.checkpoint)
            return self._matcher

    def horizon_s(self) -> float:
        """Seconds of motion the matcher reads, ending at the window's end."""
        cfg = self.matcher.config
        return cfg.max_frames / cfg.fps

    def text_feature(self, text: Any) -> np.ndarray:
        if not isinstance(text, str) or not text.strip():
            raise UniactInputError(f"a text condition must be a non-empty string, got {text!r}")
        feature = self._texts.get(text)
        if feature is None:
            feature = self.matcher.text_features([text])[0]
            if len(self._texts) >= TEXT_CACHE:  # a server sees sentences without end: forget the oldest
                self._texts.pop(next(iter(self._texts)), None)
            self._texts[text] = feature
        return feature

    def scores(self, condition: Any, motions: Sequence[MotionClip], t0: float, t1: float) -> list[float]:
        feature = self.text_feature(condition)
        horizon = self.horizon_s()
        parts = []
        for motion in motions:
            _, b = window_frames(motion, t0, t1)
            start = max(0, b - math.ceil(horizon * motion.fps - 1e-6))
            parts.append(MotionClip(motion.dof_pos[start:b], motion.fps))
        cos = self.matcher.motion_features(parts) @ feature
        return [float(np.clip((1.0 + c) / 2.0, 0.0, 1.0)) for c in cos]

    def score(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> float:
        return self.scores(condition, [motion], t0, t1)[0]

    def describe(self) -> dict[str, Any]:
        return {"checkpoint": str(self.checkpoint)}
