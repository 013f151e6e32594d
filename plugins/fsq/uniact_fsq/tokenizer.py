"""Base class of the modality tokenizers backed by an FSQ autoencoder (motion, music).

A checkpoint is a directory written by ``uniact train tokenizer``::

    config.json    {"modality", "fsq": FSQConfig fields, "feature_fps", "trained": {...}}
    model.pt       state dict of the FSQAutoencoder
    stats.npz      per-feature mean / std of the training data

Nothing is read until the first ``encode``/``decode`` (``codebook_size`` reads only the JSON),
so listing plugins stays cheap and a missing checkpoint is reported where it matters.
"""

from __future__ import annotations

import json
import math
import os
from functools import cached_property
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from uniact_core.errors import MissingCheckpointError, UniactInputError
from uniact_core.paths import tokenizer_checkpoint
from uniact_core.tokenizer import ModalityTokenizer


class FSQTokenizer(ModalityTokenizer):
    #: FSQ levels of the default configuration; the checkpoint's own levels win when present.
    default_levels: ClassVar[tuple[int, ...]]
    #: Frame rate of the features the autoencoder sees.
    feature_fps: ClassVar[float] = 30.0
    feature_dim: ClassVar[int]
    default_downsample: ClassVar[int] = 2
    #: How far features share one normalisation scale: 0 divides each by its own std, 1 all by one
    #: common scale (the RMS of the stds), in between a geometric blend of the two. 1 suits features
    #: that share a unit when the error that matters is in that unit; but then a feature that moves
    #: little weighs little, and its small deliberate moves are the first thing the codes drop.
    scale_sharing: ClassVar[float] = 0.0

    def __init__(self, checkpoint: str | os.PathLike | None = None):
        self.checkpoint = Path(checkpoint) if checkpoint else tokenizer_checkpoint(self.name)

    # -- configuration -------------------------------------------------------------------------
    @cached_property
    def saved_config(self) -> dict[str, Any] | None:
        file = self.checkpoint / "config.json"
        return json.loads(file.read_text()) if file.is_file() else None

    @property
    def levels(self) -> tuple[int, ...]:
        config = self.saved_config
        return tuple(config["fsq"]["levels"]) if config else tuple(self.default_levels)

    @property
    def downsample(self) -> int:
        config = self.saved_config
        return int(config["fsq"]["downsample"]) if config else self.default_downsample

    @property
    def codebook_size(self) -> int:
        return math.prod(self.levels)

    @property
    def token_rate(self) -> float:  # type: ignore[override]
        return self.feature_fps / self.downsample

    def describe(self) -> dict[str, Any]:
        config = self.saved_config
        return {
            "levels": list(self.levels),
            "downsample": self.downsample,
            "checkpoint": str(self.checkpoint) if config else None,
            "trained": (config or {}).get("trained"),
        }

    def weights(self) -> dict[str, str] | None:
        if self.saved_config is None:
            return None
        return {"checkpoint": str(self.checkpoint.resolve()), "sha256": self._weights_digest}

    @cached_property
    def _weights_digest(self) -> str | None:
        from uniact_core.resume import file_digest

        return file_digest(self.checkpoint / "model.pt")

    def at(self, checkpoint: str | os.PathLike) -> FSQTokenizer:
        return type(self)(checkpoint)

    # -- model ---------------------------------------------------------------------------------
    @cached_property
    def loaded(self):
        """``(model, mean, std)`` from the checkpoint; the error names the training command."""
        import torch

        from uniact_fsq.autoencoder import FSQConfig, build_autoencoder

        if self.saved_config is None:
            raise MissingCheckpointError(
                f"no trained {self.name} tokenizer at {self.checkpoint}; train one with "
                f"`uniact train tokenizer {self.name} --data DIR --out {self.checkpoint}` "
                f"(or point UNIACT_MODELS at a folder that has tokenizers/{self.name})"
            )
        model = build_autoencoder(FSQConfig(**self.saved_config["fsq"]))
        model.load_state_dict(torch.load(self.checkpoint / "model.pt", map_location="cpu", weights_only=True))
        with np.load(self.checkpoint / "stats.npz") as data:
            mean, std = data["mean"].astype(np.float32), data["std"].astype(np.float32)
        return model.eval(), mean, std

    # -- subclasses ----------------------------------------------------------------------------
    def features(self, raw: Any) -> np.ndarray:
        """Raw input → ``[T, feature_dim]`` float32 features at ``feature_fps``."""
        raise UniactInputError(f"{self.name}: no feature extractor")

    def training_clips(self, dataset, split: str) -> list:
        """The dataset clips this tokenizer trains on (all of them unless overridden)."""
        return dataset.select(split=split)

    def training_augmentation(self, **options: float) -> tuple[Any, float] | None:
        """``(augment, span)`` used by ``uniact train tokenizer --augment``: ``augment(windows
        [B, ceil(T · span), D], T, rng) -> [B, T, D]`` (see :func:`uniact_fsq.training.train_tokenizer`);
        ``None`` when the modality has no augmentation. ``options`` come from ``--augment-option
        NAME=VALUE``; raise :class:`UniactInputError` for one the modality does not know."""
        return None

    def part_groups(self) -> dict[str, tuple[int, ...]] | None:
        """Feature indices of each part of a part-structured code (``uniact train tokenizer
        --parts``), in part order; ``None`` when the modality has no parts."""
        return None

    #: Levels of each part's sub-code for ``--parts`` (their product: the single code's size).
    default_part_levels: ClassVar[tuple[tuple[int, ...], ...]] = ()

    def training_recombination(self, inputs: list, seed: int = 0, bank: int = 4096) -> Any | None:
        """``recombine(frames, rng) -> [frames, D] | None`` for ``uniact train tokenizer
        --recombine P``: new training windows made from the raw inputs of ``inputs`` (the
        ``dataset_inputs`` of the clips it may use; ``seed`` the training's; ``bank``: how many
        it may make once and draw from, 0 for a new one each time); ``None`` when the modality
        has none."""
        return None

    def error_weights(self, features: list[np.ndarray]) -> np.ndarray | None:
        """How much an error in each feature costs, relative to the others, in the measure this
        modality is judged by, given the training features (``uniact train tokenizer
        --weigh-errors``); ``None``: each feature's error counts as it is."""
        return None

    def clip_features(self, dataset, record) -> np.ndarray:
        """Features of one dataset clip, for training: of the raw input ``dataset_inputs`` gives."""
        inputs = self.dataset_inputs(dataset, record)
        if not inputs:
            raise UniactInputError(f"{self.name}: clip {record.id} has no {self.name} input")
        return self.features(inputs[0])

    # -- encode / decode -----------------------------------------------------------------------
    def encode_features(self, features: np.ndarray) -> np.ndarray:
        import torch

        features = np.asarray(features, dtype=np.float32)
        if features.ndim != 2 or features.shape[1] != self.feature_dim:
            raise UniactInputError(f"{self.name}: features must be [T, {self.feature_dim}], got {list(features.shape)}")
        if len(features) < self.downsample:
            raise UniactInputError(f"{self.name}: need at least {self.downsample} frames for one token, got {len(features)}")
        if not np.isfinite(features).all():
            raise UniactInputError(f"{self.name}: features contain NaN or infinite values")
        model, mean, std = self.loaded
        with torch.no_grad():
            codes = model.encode(torch.from_numpy((features - mean) / std)[None])[0]
        return codes.numpy().astype(np.int64)

    def decode_features(self, codes: np.ndarray) -> np.ndarray:
        import torch

        codes = self.check_codes(codes)
        model, mean, std = self.loaded
        with torch.no_grad():
            x = model.decode(torch.from_numpy(codes)[None])[0].numpy()
        return self.postprocess(x * std + mean)

    def encode(self, raw: Any) -> np.ndarray:
        return self.encode_features(self.features(raw))

    def postprocess(self, features: np.ndarray) -> np.ndarray:
        """Decoded features → the modality's valid range (e.g. joint limits)."""
        return features

    def stream_decoder(self) -> FeatureStream:
        """A causal decoder that turns codes into features chunk by chunk (same as one offline decode)."""
        from uniact_fsq.autoencoder import ChunkedDecoder

        model, mean, std = self.loaded
        return FeatureStream(ChunkedDecoder(model), mean, std, self)


class FeatureStream:
    def __init__(self, chunked, mean: np.ndarray, std: np.ndarray, tokenizer: FSQTokenizer):
        self.chunked, self.mean, self.std, self.tokenizer = chunked, mean, std, tokenizer

    def push(self, codes) -> np.ndarray:
        import torch

        codes = self.tokenizer.check_codes(np.asarray(codes))
        with torch.no_grad():
            frames = self.chunked.push(torch.from_numpy(codes)).numpy()
        return self.tokenizer.postprocess(frames * self.std + self.mean)

    def push_candidates(self, chunks) -> tuple[list[np.ndarray], list]:
        """Equal-length alternative next chunks → each one's frames and the state after it, in one
        batched decode (the optional member of the core's ``StreamDecoder`` a search uses); the
        decoder stays where it was."""
        import torch

        codes = np.stack([self.tokenizer.check_codes(np.asarray(c)) for c in chunks])
        with torch.no_grad():
            frames, states = self.chunked.push_candidates(torch.from_numpy(codes))
        return [self.tokenizer.postprocess(f * self.std + self.mean) for f in frames.numpy()], states

    def reset(self) -> None:
        self.chunked.reset()

    def state(self):
        """Decoder state after the last push (``ChunkedDecoder.state``): the server keeps one per chunk."""
        return self.chunked.state()

    def restore(self, state) -> None:
        self.chunked.restore(state)
