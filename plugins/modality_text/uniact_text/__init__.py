"""UniAct text modality: the Qwen2.5 byte-level BPE vocabulary (151,643 ranks), offline.
Imports the core and tiktoken / transformers' tokenizers, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_text.tokenizer import QWEN25_SPECIAL_TOKENS, QwenTextTokenizer

__all__ = ["QWEN25_SPECIAL_TOKENS", "QwenTextTokenizer"]


@hookimpl
def register_modalities(register):
    register(QwenTextTokenizer.from_environment())


@hookimpl
def register_verifiers(register):
    from uniact_text.verifier import TextVerifier

    register(TextVerifier())
