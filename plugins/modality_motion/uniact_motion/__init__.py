"""UniAct motion modality: G1 joint positions at 30 fps as FSQ tokens (levels [8,8,8,6,5]).
Imports the core and the uniact_fsq library, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_motion.tokenizer import MotionTokenizer

__all__ = ["MotionTokenizer"]


@hookimpl
def register_modalities(register):
    register(MotionTokenizer())
