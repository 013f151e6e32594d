"""The interface a modality plugin implements to say how well a motion honours its condition.

A :class:`Verifier` scores one window of a decoded motion against one condition of one modality:
``score(condition, motion, t0, t1) -> float``. Generation can then spend compute where a cheap,
exact check exists: sample several continuations of a chunk, decode them, keep the one the
verifiers of the instruction's modalities score best. The core never names a modality: it looks a
verifier up by the condition's modality (:meth:`uniact_core.plugins.Registry.verifier`), and a
plugin ships one through the ``register_verifiers`` hook (docs/plugins/hooks.md).

The contract, for plugin authors:

* ``condition`` is the raw input of the modality, exactly what its tokenizer's ``encode`` takes
  (what ``read_instruction`` / ``from_message`` return: a string for text, ``(waveform, sr)`` for
  music, a ``Trajectory`` for a path, ...).
* ``motion`` is a :class:`~uniact_core.motion.MotionClip` whose frame 0 is the condition's time 0
  (``frame i`` at ``i / motion.fps`` s) and that reaches at least ``t1``: everything decoded so
  far. Generated motions carry joints only (``root_pos`` is ``None``); a verifier that needs a root
  derives it (:func:`uniact_core.odometry.kinematic_root`).
* ``[t0, t1)`` (s) is the window being judged, usually the chunk just decoded. A verifier may read
  frames before ``t0`` as context (the path walked so far, the pose a beat was reached from, the
  start of a gesture) but scores what the window adds. :func:`window_frames` turns the times into
  frame indices and checks them.
* The score is a finite ``float`` in ``[0, 1]``, **higher is better**: 1 the window honours its
  condition exactly, 0 not at all. Every verifier uses this one scale so that a weighted sum over
  an instruction's modalities compares like with like: spread the range over the errors that
  matter (a verifier that gives every window 0.9–1.0 carries no weight in a sum with one that
  spans 0–1). Say in your class docstring how the score maps your error onto ``[0, 1]``.
* It is deterministic (the same inputs give the same score: no sampling), never modifies its
  inputs and raises :class:`~uniact_core.errors.UniactInputError` on input it cannot score.
* It is called many times per chunk with one condition: keep per-condition work (loading audio,
  finding beats, embedding a sentence) cached, and load weights on first use, never on
  construction (plugins are instantiated whenever the registry loads). Override :meth:`scores`
  when candidates score faster together (one batch through a network).
"""

from __future__ import annotations

import abc
import math
from collections.abc import Sequence
from typing import Any, ClassVar

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip


class Verifier(abc.ABC):
    """How well a decoded motion window honours a condition of one modality (see the module docstring
    for the contract: ``condition`` as ``encode`` takes it, ``motion`` from the condition's time 0,
    a score in ``[0, 1]`` where higher is better)."""

    #: The modality whose conditions this verifier scores: a tokenizer's ``name``, e.g. ``"music"``.
    modality: ClassVar[str]
    #: One line on what the score measures (``uniact plugins``, reports).
    description: ClassVar[str] = ""

    @abc.abstractmethod
    def score(self, condition: Any, motion: MotionClip, t0: float, t1: float) -> float:
        """How well ``motion``'s window ``[t0, t1)`` s honours ``condition``: a float in ``[0, 1]``,
        1 exactly, 0 not at all (higher is better)."""

    def scores(self, condition: Any, motions: Sequence[MotionClip], t0: float, t1: float) -> list[float]:
        """:meth:`score` of several candidate motions for one condition and one window (a search's
        N continuations of a chunk). Default: one call each; override to batch."""
        return [self.score(condition, motion, t0, t1) for motion in motions]

    def describe(self) -> dict[str, Any]:
        """Extra facts for ``uniact plugins`` (a checkpoint, the scales of the score)."""
        return {}


def window_frames(motion: MotionClip, t0: float, t1: float) -> tuple[int, int]:
    """Frames ``[a, b)`` of ``motion`` whose times ``i / fps`` lie in ``[t0, t1)`` s; checks that the
    window is a non-empty interval the motion reaches (``t1`` up to one frame past its last frame).

    Raises :class:`UniactInputError` otherwise."""
    if not isinstance(motion, MotionClip):
        raise UniactInputError(f"a verifier scores a MotionClip, got {type(motion).__name__}")
    try:
        t0, t1 = float(t0), float(t1)
    except (TypeError, ValueError):
        raise UniactInputError(f"window times must be numbers, got {t0!r} and {t1!r}") from None
    if not (math.isfinite(t0) and math.isfinite(t1)) or t0 < 0 or t1 <= t0:
        raise UniactInputError(f"window [{t0:g}, {t1:g}) s is not an interval 0 <= t0 < t1")
    fps, n = motion.fps, motion.num_frames
    if t1 > (n + 1e-6) / fps:
        raise UniactInputError(f"window [{t0:g}, {t1:g}) s ends after the motion ({n} frames at {fps:g} fps = {n / fps:.3f} s)")
    a = max(0, math.ceil(t0 * fps - 1e-6))
    b = min(n, math.ceil(t1 * fps - 1e-6))
    if b <= a:
        raise UniactInputError(f"window [{t0:g}, {t1:g}) s holds no frame of a {fps:g} fps motion")
    return a, b
