"""A complete third-party UniAct modality: where a hand points, as one of 100 grid cells.

Input: ``[N, 2]`` pointing positions in [0, 1]^2 at 10 Hz. Each frame becomes the code of the
10x10 cell it falls in. Installing this distribution adds 100 ids to the unified vocabulary
(and a ``<gesture>``/``</gesture>`` delimiter pair) with no change to the core.

``python -m uniact_gesture.dataset SRC OUT`` makes gesture conditions from another dataset's
motions (where the right hand points, ``pointing.py``), and a verifier scores a generated window
against its gesture (``verifier.py``), so verifier-guided search works for gestures too. A shipped
generator learns the modality by extension (docs/plugins/tutorial.md, "Teach a shipped generator"):

    uniact train generator --init models/generator --data GESTURE_DATA --data REPLAY_DATA --out DIR
"""

import json
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.hookspecs import hookimpl
from uniact_core.tokenizer import Instruction, ModalityTokenizer

GRID = 10


class GestureTokenizer(ModalityTokenizer):
    name = "gesture"
    token_rate = 10.0
    order = 50  # after motion/music/trajectory, whatever order plugins load in

    @property
    def codebook_size(self) -> int:
        return GRID * GRID

    def encode(self, raw) -> np.ndarray:
        points = np.asarray(raw, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] != 2 or len(points) == 0:
            raise UniactInputError(f"gesture must be [N, 2] points, got shape {list(points.shape)}")
        if not np.isfinite(points).all():
            raise UniactInputError("gesture contains NaN or infinite values")
        cells = np.clip((points * GRID).astype(int), 0, GRID - 1)
        return cells[:, 1] * GRID + cells[:, 0]

    # `uniact generate --gesture FILE`, `uniact client --gesture FILE` and the message field "gesture".
    def instruction(self) -> Instruction:
        return Instruction("gesture", "JSON file of [x, y] pointing positions in [0, 1] at 10 Hz.")

    def load(self, path) -> np.ndarray:
        try:
            return np.asarray(json.loads(Path(path).read_text()), dtype=np.float64)
        except (OSError, ValueError, TypeError) as exc:
            raise UniactInputError(f"{path}: not a JSON list of [x, y] points ({exc})") from None

    def dataset_inputs(self, dataset, record) -> list[np.ndarray]:
        # a gesture dataset (python -m uniact_gesture.dataset) stores the points beside each motion
        points = record.labels.get("gesture")
        return [np.asarray(points, dtype=np.float64)] if points else []

    def clip_scores(self, raw, motion) -> dict[str, float]:
        """How far the right hand points from the gesture (mean distance, grid units; lower is better),
        and the same against the gesture played backwards: the same places at other times, so a motion
        that follows the gesture scores clearly lower on the first, one that ignores it the same."""
        from uniact_gesture.verifier import distance, window_pointing

        points = np.asarray(raw, dtype=np.float64)
        hand, index = window_pointing(points, motion, 0.0, min(motion.duration, len(points) / self.token_rate))
        return {"pointing_error": distance(hand, points[index]), "pointing_error_reversed": distance(hand, points[::-1][index])}

    def decode(self, codes) -> np.ndarray:
        codes = self.check_codes(codes)
        return np.stack([codes % GRID, codes // GRID], axis=1) / GRID + 0.5 / GRID


@hookimpl
def register_modalities(register):
    register(GestureTokenizer())


@hookimpl
def register_verifiers(register):
    from uniact_gesture.verifier import GestureVerifier

    register(GestureVerifier())
