"""UniAct music modality: 35-D AIST++ librosa features at 30 Hz as FSQ tokens (6,144 codes)."""

from uniact_core.hookspecs import hookimpl

from uniact_music.features import music_features
from uniact_music.tokenizer import MusicTokenizer

__all__ = ["MusicTokenizer", "music_features"]


@hookimpl
def register_modalities(register):
    register(MusicTokenizer())
