"""UniAct music modality: the 35-D AIST++ librosa feature extractor, its FSQ tokens (6,144 codes) and
``uniact data music`` (real recordings). Imports the core, the uniact_fsq library and librosa, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_music.features import music_features
from uniact_music.tokenizer import MusicTokenizer

__all__ = ["MusicTokenizer", "music_features"]


@hookimpl
def register_modalities(register):
    register(MusicTokenizer())


@hookimpl
def register_verifiers(register):
    from uniact_music.verifier import MusicVerifier

    register(MusicVerifier())


@hookimpl
def register_commands(app):
    from uniact_core.cli import group
    from uniact_music.commands import data_music_command

    group(app, "data").command("music")(data_music_command)
