"""The generator network and its checkpoints.

Two ways to get one:

* **demo** (``MotionGenerator.new_compact``): a small Qwen2 trained from scratch. It keeps the
  Table A1 global ids but has embedding rows only for ids it can meet — the text ids of its
  corpus (plus all 256 byte tokens, so any instruction still encodes), the special tokens and
  every codebook — through an explicit :class:`IdMap` saved with the checkpoint. A 151k-row
  head is ~9× slower to train on a CPU than a compact one.
* **a real Qwen2.5 checkpoint** (``MotionGenerator.from_base_model``): global ids are model ids
  (substitute layout); the substituted rows are re-initialised from the mean text embedding
  plus noise and fine-tuned with peft LoRA, modality rows trainable.

A checkpoint directory holds ``generator.json`` (spec, vocabulary layout and the trained
tokenizers it was made with: directory and weights digest), ``id_map.npy`` and ``model/``
(``save_pretrained``; adapters in ``adapter/`` for LoRA). Loading uses the recorded tokenizers
wherever the installed ones differ (so an ablation's generator decodes with its own tokenizer) and
checks layout and digests: a mismatch is an error, not silent garbage.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from uniact_core.atomic import atomic_dir
from uniact_core.errors import MissingCheckpointError, UniactInputError, VocabularyError
from uniact_core.generator.condition_vectors import ConditionProjectors
from uniact_core.target import MotionTarget
from uniact_core.vocabulary import EOM, SOM, UnifiedVocabulary

CONDITION_LAYOUTS = ("prefix", "aligned")
LORA_TARGETS = ["q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"]


def recorded_tokenizers(vocab: UnifiedVocabulary, out: Path) -> dict[str, dict[str, str]]:
    """Modality → ``{"checkpoint", "sha256"}`` of every trained tokenizer in ``vocab``; the directory
    relative to the generator's, so a models folder can move as a whole."""
    recorded = {}
    for modality in vocab.modalities:
        if (weights := vocab.tokenizer(modality).weights()) is not None:
            relative = os.path.relpath(weights["checkpoint"], Path(out).resolve())
            recorded[modality] = {**weights, "checkpoint": Path(relative).as_posix()}
    return recorded


def _same_weights(have: dict[str, str] | None, want: dict[str, str]) -> bool:
    return have is not None and have["sha256"] == want["sha256"]


def read_checkpoint_meta(path: Path) -> dict[str, Any]:
    meta_file = Path(path) / "generator.json"
    if not meta_file.is_file():
        raise MissingCheckpointError(f"no generator at {path}; train one with `uniact train generator --data DIR --out {path}`")
    return json.loads(meta_file.read_text())


def checkpoint_vocabulary(path: str | os.PathLike, registry=None, meta: dict[str, Any] | None = None) -> UnifiedVocabulary:
    """The vocabulary the generator at ``path`` was trained with, pinned (its ids never move), on the
    installed plugins. Each recorded trained tokenizer whose weights differ from the installed one
    is read from its recorded directory (relative to ``path``), so an ablation's generator decodes
    with its own tokenizer. Text and the target modality must be there unchanged; any other
    missing or changed modality is an error only when an instruction uses it."""
    from uniact_core.plugins import get_registry
    from uniact_core.vocabulary import pinned_vocabulary

    path = Path(path)
    meta = meta or read_checkpoint_meta(path)
    recorded = meta.get("tokenizers", {})  # absent in checkpoints written before it was recorded
    registry = registry or get_registry()
    swaps = {m: (path / want["checkpoint"]).resolve() for m, want in recorded.items()
             if m in registry.modalities and not _same_weights(registry.modalities[m].tokenizer.weights(), want)
             and (path / want["checkpoint"]).is_dir()}  # fmt: skip
    source = f"generator checkpoint {path}"

    def accept(modality: str, tokenizer) -> str | None:
        return _weights_problem(tokenizer, recorded[modality], modality, source) if modality in recorded else None

    text = next(r["name"] for r in meta["layout"]["ranges"] if r["kind"] == "text")
    required = (text, meta.get("spec", {}).get("target_modality") or registry.target().name)
    return pinned_vocabulary(meta["layout"], registry, swaps, required, source, accept)


def _weights_problem(tokenizer, want: dict[str, str], modality: str, source: str) -> str | None:
    have = tokenizer.weights()
    if _same_weights(have, want):
        return None
    found = f"{have['checkpoint']} (sha256 {have['sha256'][:12]})" if have else "no trained weights"
    return (f"{source}: trained with the {modality} tokenizer at {want['checkpoint']} (sha256 {want['sha256'][:12]}), "
            f"but the vocabulary has {found}; restore that tokenizer directory")  # fmt: skip


def check_tokenizers(vocab: UnifiedVocabulary, recorded: dict[str, dict[str, str]], source: str) -> None:
    """Raise :class:`VocabularyError` unless ``vocab`` decodes with the weights the model was trained on."""
    for modality, want in recorded.items():
        if modality not in vocab.modalities:
            raise VocabularyError(f"{source}: trained with a {modality} tokenizer, but no plugin provides {modality!r}")
        if (problem := _weights_problem(vocab.tokenizer(modality), want, modality, source)) is not None:
            raise VocabularyError(problem)


@dataclass
class GeneratorSpec:
    # The modality it decodes into, a uniact_core.target.MotionTarget; None: the vocabulary's one
    # motion target, fixed when the generator is built (and recorded in generator.json).
    target_modality: str | None = None
    mode: str = "compact"  # "compact" (demo id map) or "full" (global ids are model ids)
    window_seconds: float = 10.0  # training window of music/trajectory conditions
    max_seconds: float = 12.0  # default cap for open-ended (text) generation
    hidden_size: int = 256
    layers: int = 4
    heads: int = 4
    kv_heads: int = 2
    intermediate_size: int = 768
    base_model: str | None = None
    lora: bool = False
    # How timed conditions (music, trajectory) sit in a sequence (generator/sequences.py): "prefix"
    # (the paper's, the shipped model's) or "aligned" (each code just before the motion tokens of its
    # time, ``lookahead_seconds`` early; codes of the ``cumulative`` modalities summed from the
    # window's start; None: every modality whose tokenizer declares an ``increment_cycle``, so the
    # core names none). Recorded in generator.json so generation lays conditions out as training did;
    # checkpoints written before these fields load as "prefix".
    condition_layout: str = "prefix"
    lookahead_seconds: float = 1.0
    cumulative: list[str] | None = None
    # Modalities whose condition vector (e.g. text's sentence embedding) is added, projected, to
    # their closing delimiter's embedding (generator/condition_vectors.py); empty: the paper's model.
    condition_vectors: list[str] = field(default_factory=list)
    # Share of the training windows whose condition was replaced by an empty one, per modality
    # (``--condition-dropout``): a generator trained with it knows the unconditional prompts that
    # classifier-free guidance (``--guidance W``) contrasts with; 0 in checkpoints written before it.
    condition_dropout: float = 0.0
    # Modality → the guidance weight sampling uses for conditions of that modality when a command or
    # instruction gives none: what was measured best for this model (``--default-guidance``;
    # docs/MODELS.md); empty: no guidance unless asked.
    default_guidance: dict[str, float] = field(default_factory=dict)
    trained: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.condition_layout not in CONDITION_LAYOUTS:
            raise UniactInputError(f"condition layout must be one of {', '.join(CONDITION_LAYOUTS)}, got {self.condition_layout!r}")
        # a code further ahead than a window is never placed in it; NaN would place none at all
        if not 0.0 <= self.lookahead_seconds <= self.window_seconds:
            raise UniactInputError(f"lookahead must be in [0, {self.window_seconds:g}] s (the window), got {self.lookahead_seconds}")


class IdMap:
    """Global vocabulary id ↔ model row."""

    def __init__(self, global_ids: np.ndarray, vocab_size: int):
        self.global_ids = np.asarray(global_ids, dtype=np.int64)
        if np.any(np.diff(self.global_ids) <= 0):
            raise VocabularyError("id map must be strictly increasing")
        self.lookup = np.full(vocab_size, -1, dtype=np.int64)
        self.lookup[self.global_ids] = np.arange(len(self.global_ids))

    @classmethod
    def identity(cls, vocab_size: int) -> IdMap:
        return cls(np.arange(vocab_size), vocab_size)

    def __len__(self) -> int:
        return len(self.global_ids)

    def to_rows(self, global_ids: np.ndarray) -> np.ndarray:
        rows = self.lookup[np.asarray(global_ids, dtype=np.int64)]
        if np.any(rows < 0):
            missing = np.asarray(global_ids)[rows < 0][:5].tolist()
            raise VocabularyError(f"ids {missing} have no row in this model")
        return rows

    def to_global(self, rows: np.ndarray) -> np.ndarray:
        return self.global_ids[np.asarray(rows, dtype=np.int64)]


def compact_ids(vocab: UnifiedVocabulary, text_ids: set[int]) -> np.ndarray:
    """Rows of a demo model: seen text ids, byte tokens, specials, delimiters and all codebooks."""
    keep = set(range(256)) | {int(i) for i in text_ids}
    for r in vocab.ranges:
        if r.kind in ("special", "delimiter", "codebook"):
            keep.update(range(r.start, r.stop))
    return np.array(sorted(keep), dtype=np.int64)


def with_lora(model, trainable_rows: list[int], rank: int = 16):
    """``model`` with peft LoRA adapters on every projection, and the embedding rows
    ``trainable_rows`` (ids no trained weight knows: a base model's modality rows, a new modality's
    codes and delimiters) trainable in full."""
    from peft import LoraConfig, get_peft_model

    rows = {"trainable_token_indices": {"embed_tokens": trainable_rows}} if trainable_rows else {}
    config = LoraConfig(r=rank, lora_alpha=2 * rank, lora_dropout=0.0, target_modules=LORA_TARGETS, task_type="CAUSAL_LM", **rows)
    return get_peft_model(model, config)


def _embedding_weights(lm) -> list[torch.Tensor]:
    """The input embedding matrix, and the output one when it is not tied to it."""
    weights = [lm.get_input_embeddings().weight]
    if not lm.config.tie_word_embeddings:
        weights.append(lm.get_output_embeddings().weight)
    return weights


class MotionGenerator:
    """A causal LM over the unified vocabulary, with the id map and the spec it was built with."""

    def __init__(self, vocab: UnifiedVocabulary, model, id_map: IdMap, spec: GeneratorSpec, trained: list[str] | None = None,
                 projectors: ConditionProjectors | None = None):  # fmt: skip
        if spec.mode == "compact":
            # The text ids this model has rows for; BPE over them (plus bytes) never leaves the map.
            name = vocab.text_modality
            text = vocab.range_of(name)
            allowed = frozenset(int(i) for i in id_map.global_ids if text.start <= i < text.stop)
            vocab = vocab.with_tokenizer(name, vocab.tokenizer(name).restricted(len(text), allowed))
        spec.target_modality = spec.target_modality or vocab.target_modality
        if not isinstance(vocab.tokenizer(spec.target_modality), MotionTarget):
            raise VocabularyError(f"the target modality {spec.target_modality!r} is not a motion target "
                                  "(a uniact_core.target.MotionTarget: stream decoder, frame rate, frames per token)")  # fmt: skip
        self.vocab = vocab
        self.model = model
        self.id_map = id_map
        self.spec = spec
        # Modalities of the layout it was trained on; ones installed later have ids but no training.
        self.trained = list(trained) if trained is not None else list(vocab.modalities)
        self.projectors = projectors  # condition vectors' projections, when the spec has any

    # -- construction --------------------------------------------------------------------------
    @classmethod
    def new_compact(cls, vocab: UnifiedVocabulary, text_ids: set[int], spec: GeneratorSpec, seed: int = 0):
        from transformers import Qwen2Config, Qwen2ForCausalLM

        id_map = IdMap(compact_ids(vocab, text_ids), vocab.size)
        config = Qwen2Config(
            vocab_size=len(id_map), hidden_size=spec.hidden_size, num_hidden_layers=spec.layers,
            num_attention_heads=spec.heads, num_key_value_heads=spec.kv_heads,
            intermediate_size=spec.intermediate_size, max_position_embeddings=2048,
            tie_word_embeddings=True, rope_theta=10000.0,
            bos_token_id=None, eos_token_id=int(id_map.to_rows([vocab.special(EOM)])[0]), pad_token_id=0,
        )  # fmt: skip
        torch.manual_seed(seed)
        model = Qwen2ForCausalLM(config)
        projectors = ConditionProjectors.for_vocabulary(vocab, spec.condition_vectors, spec.hidden_size) if spec.condition_vectors else None
        return cls(vocab, model, id_map, spec, projectors=projectors)

    @classmethod
    def from_base_model(cls, path: str | os.PathLike, vocab: UnifiedVocabulary, spec: GeneratorSpec, lora: bool = True,
                        lora_rank: int = 16, seed: int = 0):  # fmt: skip
        """A local Qwen2/2.5 checkpoint with modality rows placed per the vocabulary (substitute mode)."""
        from transformers import AutoModelForCausalLM

        path = Path(path)
        if not (path / "config.json").is_file():
            raise UniactInputError(f"{path}: not a Hugging Face model directory (no config.json)")
        if vocab.mode != "substitute":
            raise VocabularyError("a pretrained text model needs the substitute layout (paper Table A1)")
        if spec.condition_vectors:
            raise UniactInputError("condition vectors are for the demo model; a base model reads text through its own embeddings")
        model = AutoModelForCausalLM.from_pretrained(path, dtype=torch.float32)
        rows = model.get_input_embeddings().weight.shape[0]
        if rows < vocab.size:
            model.resize_token_embeddings(vocab.size)
        new_ids = np.array([i for r in vocab.ranges if r.kind in ("special", "delimiter", "codebook") for i in range(r.start, r.stop)])
        generator = torch.Generator().manual_seed(seed)
        with torch.no_grad():
            text = vocab.range_of(vocab.text_modality)
            for weight in {id(w): w for w in (model.get_input_embeddings().weight, model.get_output_embeddings().weight)}.values():
                mean = weight[: text.stop].mean(0)
                std = weight[: text.stop].std(0)
                noise = torch.randn(len(new_ids), weight.shape[1], generator=generator) * std * 0.1
                weight[torch.from_numpy(new_ids)] = mean + noise
        spec.mode, spec.base_model, spec.lora = "full", str(path), lora
        if lora:
            model = with_lora(model, new_ids.tolist(), lora_rank)
        return cls(vocab, model, IdMap.identity(model.get_input_embeddings().weight.shape[0]), spec)

    def extended(self, vocab: UnifiedVocabulary) -> tuple[MotionGenerator, list[str]]:
        """This (compact) model with rows for every id of ``vocab`` it lacks — a modality installed after
        it was trained, whose pinned ids come after the last trained one — on ``vocab``; and the
        modalities that got rows. Every trained id keeps its row's weights; a new row starts at the
        mean of the trained codebook rows plus a little seeded noise, so a new condition first reads
        as "some condition" rather than as any one trained code.
        """
        if self.spec.mode != "compact":
            raise UniactInputError("extending a generator needs a demo (compact) model; a base-model generator has a row for every id already")
        kept = {(r.name, r.kind, r.start, r.size) for r in vocab.ranges}
        if moved := [r.name for r in self.vocab.ranges if (r.name, r.kind, r.start, r.size) not in kept]:
            raise VocabularyError(f"the extended vocabulary moves the generator's pinned ids of {', '.join(moved)}")
        old = self.id_map.global_ids
        missing = np.setdiff1d(compact_ids(vocab, set()), old)
        grown = [r.name for r in vocab.ranges if r.kind == "codebook" and np.isin(np.arange(r.start, r.stop), missing).any()]
        lm = self.base_lm()
        if len(missing):
            ids = np.union1d(old, missing)
            is_old = torch.from_numpy(np.isin(ids, old))
            old_rows = torch.from_numpy(self.id_map.to_rows(ids[is_old.numpy()]))
            codebooks = np.concatenate([np.arange(r.start, r.stop) for r in self.vocab.ranges if r.kind == "codebook"])
            codebooks = codebooks[np.isin(codebooks, old)]  # the trained ones
            seed = torch.Generator().manual_seed(len(ids))
            with torch.no_grad():
                grown_weights = []
                for weight in _embedding_weights(lm):
                    trained_codes = weight[torch.from_numpy(self.id_map.to_rows(codebooks))]
                    rows = trained_codes.mean(0) + torch.randn(len(ids), weight.shape[1], generator=seed) * trained_codes.std(0) * 0.1
                    rows[is_old] = weight[old_rows]
                    grown_weights.append(rows)
                lm.resize_token_embeddings(len(ids))  # new rows' content is replaced just below
                for weight, rows in zip(_embedding_weights(lm), grown_weights):
                    weight.copy_(rows)
            id_map = IdMap(ids, vocab.size)
            lm.config.eos_token_id = int(id_map.to_rows([vocab.special(EOM)])[0])
            if lm.generation_config is not None:
                lm.generation_config.eos_token_id = lm.config.eos_token_id
        else:
            id_map = IdMap(old, vocab.size)
        trained = list(dict.fromkeys([*self.trained, *grown]))
        return MotionGenerator(vocab, lm, id_map, self.spec, trained, self.projectors), grown

    # -- persistence ---------------------------------------------------------------------------
    def save(self, out: str | os.PathLike) -> Path:
        """Write the checkpoint directory atomically (built aside, then swapped in)."""
        out = Path(out)
        with atomic_dir(out) as tmp:
            meta = {"spec": asdict(self.spec), "layout": self.vocab.layout(), "tokenizers": recorded_tokenizers(self.vocab, out)}
            np.save(tmp / "id_map.npy", self.id_map.global_ids)
            if self.projectors is not None:
                self.projectors.save(tmp)
            if self.spec.lora:
                self.model.save_pretrained(tmp / "adapter")
            else:
                half = self.spec.mode == "compact"  # the shipped demo model stays small
                model = self.model.to(torch.float16) if half else self.model
                model.save_pretrained(tmp / "model", safe_serialization=True)
                self.model.to(torch.float32)
            (tmp / "generator.json").write_text(json.dumps(meta, indent=2))
        return out

    @classmethod
    def load(cls, path: str | os.PathLike, vocab: UnifiedVocabulary | None = None, registry=None) -> MotionGenerator:
        """The generator at ``path``, on ``vocab`` if given, else on the installed plugins' vocabulary
        with the checkpoint's recorded tokenizers swapped in where the installed ones differ."""
        from transformers import AutoModelForCausalLM
        from transformers.utils import logging as hf_logging

        hf_logging.disable_progress_bar()  # a progress bar per load clutters `uniact generate`

        path = Path(path)
        meta = read_checkpoint_meta(path)
        if vocab is None:
            vocab = checkpoint_vocabulary(path, registry, meta)
        else:  # a vocabulary handed in must be exactly the checkpoint's
            check_tokenizers(vocab, meta.get("tokenizers", {}), source=f"generator checkpoint {path}")
            vocab.check_layout(meta["layout"], source=f"generator checkpoint {path}")
        spec = GeneratorSpec(**meta["spec"])
        rows = np.load(path / "id_map.npy")
        id_map = IdMap(rows, max(vocab.size, int(rows.max()) + 1))
        if spec.lora:
            from peft import PeftModel

            base = AutoModelForCausalLM.from_pretrained(spec.base_model, dtype=torch.float32)
            if base.get_input_embeddings().weight.shape[0] < vocab.size:
                base.resize_token_embeddings(vocab.size)
            model = PeftModel.from_pretrained(base, path / "adapter")
        else:
            model = AutoModelForCausalLM.from_pretrained(path / "model", dtype=torch.float32)
        trained = [r["name"] for r in meta["layout"]["ranges"] if r["kind"] in ("text", "codebook")]
        projectors = ConditionProjectors.load(path, spec.hidden_size) if spec.condition_vectors else None
        return cls(vocab, model.eval(), id_map, spec, trained, projectors)

    # -- helpers -------------------------------------------------------------------------------
    def condition_tokenizer(self, modality: str):
        """The tokenizer of a condition this model can take; a one-line error naming why not otherwise."""
        if modality not in self.trained:
            raise UniactInputError(f"this generator was not trained with {modality} conditions (it knows "
                                   f"{', '.join(m for m in self.trained if m in self.vocab.conditions)})")  # fmt: skip
        return self.vocab.tokenizer(modality)

    def base_lm(self):
        """The plain ``Qwen2ForCausalLM`` (LoRA adapters merged for inference)."""
        model = self.model
        if hasattr(model, "merge_and_unload"):
            model = model.merge_and_unload()
            self.model = model
        return model

    def target_rows(self) -> np.ndarray:
        ids = self.vocab.range_of(self.spec.target_modality)
        return self.id_map.to_rows(np.arange(ids.start, ids.stop))

    def special_row(self, name: str) -> int:
        return int(self.id_map.to_rows([self.vocab.special(name)])[0])

    def som_row(self) -> int:
        return self.special_row(SOM)

    def eom_row(self) -> int:
        return self.special_row(EOM)
