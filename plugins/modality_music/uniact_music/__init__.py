"""UniAct music modality: the 35-D AIST++ librosa feature extractor and its FSQ tokens (6,144 codes).
Imports the core, the uniact_fsq library and librosa, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_music.features import music_features
from uniact_music.tokenizer import MusicTokenizer

__all__ = ["MusicTokenizer", "music_features"]


@hookimpl
def register_modalities(register):
    register(MusicTokenizer())
