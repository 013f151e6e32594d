"""UniAct core: interfaces (tokenizer, vocabulary, tracker), plugin registry, MotionClip/RobotSpec,
rotations, the simulation judge and the runtime. Imports third-party libraries only, never a plugin.

The core knows no modality: every modality and tracker is a plugin (see ``docs/plugins``).
"""

import os

# MuJoCo picks its GL backend when first imported; offscreen rendering on a machine without a GPU
# needs Mesa's EGL (or OSMesa, chosen by setting MUJOCO_GL yourself), so default it before anyone imports mujoco.
os.environ.setdefault("MUJOCO_GL", "egl")

from uniact_core.errors import MissingCheckpointError, PluginError, UniactError, UniactInputError, VocabularyError
from uniact_core.motion import MotionClip
from uniact_core.robot import RobotSpec, g1
from uniact_core.tokenizer import ModalityTokenizer, TextTokenizer
from uniact_core.tracker import Observation, StepResult, Torques, Tracker, TrackResult

__version__ = "0.1.0"

__all__ = [
    "MissingCheckpointError",
    "ModalityTokenizer",
    "MotionClip",
    "Observation",
    "PluginError",
    "RobotSpec",
    "StepResult",
    "TextTokenizer",
    "Torques",
    "TrackResult",
    "Tracker",
    "UniactError",
    "UniactInputError",
    "VocabularyError",
    "g1",
]
