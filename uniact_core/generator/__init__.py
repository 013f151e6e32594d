"""The motion generator: a causal LM (transformers' Qwen2) over the unified vocabulary, modality-agnostic.
Imports the core (vocabulary, registry, tokenizer interface) and transformers/peft, never a plugin.

``sequences`` builds training examples, ``model`` owns the network and its checkpoints (the
vocabulary layout is saved with each and checked on load), ``training`` runs the Hugging Face
Trainer, ``sampling`` does constrained streaming generation.
"""
