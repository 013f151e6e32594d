"""FSQ: the quantizer, the conv autoencoder with its chunked causal decoder, the tokenizer base class
and its training loop, shared by the motion and music plugins. Imports the core only (no plugin).

* :mod:`.fsq` — :class:`~uniact_fsq.fsq.FSQ`, finite scalar quantization
* :mod:`.autoencoder` — :class:`~uniact_fsq.autoencoder.FSQAutoencoder`, ``ChunkedDecoder``, ``StreamingEncoder``
* :mod:`.tokenizer` — :class:`~uniact_fsq.tokenizer.FSQTokenizer`, a ``ModalityTokenizer`` over a checkpoint
* :mod:`.training` — ``train_tokenizer``, ``training_config``
* :mod:`.commands` — ``uniact train tokenizer MODALITY`` (this distribution's one hook)

A library first: its entry point registers no modality or tracker, only the command that trains
the tokenizers it implements.
"""

from uniact_core.hookspecs import hookimpl

__all__ = ["register_commands"]


@hookimpl
def register_commands(app):
    from uniact_core.cli import group
    from uniact_fsq.commands import train_tokenizer_command

    group(app, "train").command("tokenizer")(train_tokenizer_command)
