"""``uniact train generator``: tokenize one or more datasets, build examples, train with the HF Trainer.

The same command scales to several GPUs unchanged (``accelerate launch`` / ``torchrun``), since
the loop is the Hugging Face ``Trainer``; on this CPU it trains the compact demo model.
Resumable: Trainer checkpoints go to ``OUT/checkpoints`` and a rerun continues from the last.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from uniact_core.dataset import Dataset
from uniact_core.dataset.noise import NoiseModel
from uniact_core.errors import UniactInputError
from uniact_core.generator.condition_vectors import ATTRIBUTE, VectorTable, add_to_embeddings, collate_vectors
from uniact_core.generator.model import GeneratorSpec, MotionGenerator, with_lora
from uniact_core.generator.sequences import IGNORE, ClipTokens, Example, drop_conditions, token_rates, window_examples
from uniact_core.vocabulary import UnifiedVocabulary


@dataclass
class GeneratorTraining:
    steps: int = 2000
    batch_size: int = 16
    lr: float = 5e-4
    warmup_steps: int = 100
    seed: int = 0
    text_dropout: float = 0.3  # share of music/trajectory examples trained without their text
    reference_share: float = 0.15  # share of clips that also give a noisy-reference → motion example
    epochs_of_windows: int = 8  # window draws per clip (fresh random windows each draw)
    # extra draws for clips with a given condition, e.g. {"trajectory": 4} when it has few clips
    condition_boost: dict[str, int] = field(default_factory=dict)
    # extra draws for every train clip of a dataset (its directory as given in ``data``), e.g. the
    # few real walks beside hundreds of procedural ones
    data_boost: dict[str, int] = field(default_factory=dict)
    eval_steps: int = 250
    save_steps: int = 250
    # share of the windows (and reference pairs) whose condition is replaced by an empty one, drawn
    # per modality: the unconditional prompts of classifier-free guidance (recorded in the spec)
    condition_dropout: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 <= self.condition_dropout < 1.0:  # NaN fails too
            raise UniactInputError(f"--condition-dropout must be in [0, 1), got {self.condition_dropout}")


def tokenize_dataset(vocab: UnifiedVocabulary, dataset: Dataset, split: str, target: str, log=print) -> list[ClipTokens]:
    """Every clip of ``split`` as local codes of every modality it has."""
    target_tok = vocab.tokenizer(target)
    rates = token_rates(vocab)
    clips = []
    records = dataset.select(split=split)
    started = time.perf_counter()
    for i, record in enumerate(records):
        motion = target_tok.dataset_inputs(dataset, record)[0]
        tokens = ClipTokens(target=target_tok.encode(motion), target_rate=float(target_tok.token_rate), rates=rates)
        for modality in vocab.modalities:
            if modality == target:
                continue
            inputs = vocab.tokenizer(modality).dataset_inputs(dataset, record)
            if not inputs:
                continue
            if vocab.tokenizer(modality).is_text:
                tokens.texts = [vocab.tokenizer(modality).encode(t) for t in inputs]
            else:
                tokens.conditions[modality] = vocab.tokenizer(modality).encode(inputs[0])
        clips.append(tokens)
        if log and (i + 1) % 200 == 0:
            log(f"tokenized {i + 1}/{len(records)} {split} clips ({time.perf_counter() - started:.0f} s)")
    return clips


def reference_examples(vocab, dataset, split, target, share, rng) -> list[tuple[np.ndarray, np.ndarray]]:
    """(noisy reference codes, clean codes) pairs: the paper's motion → denoised motion task."""
    target_tok = vocab.tokenizer(target)
    noise = NoiseModel()
    pairs = []
    for record in dataset.select(split=split):
        if rng.random() >= share:
            continue
        clip = target_tok.dataset_inputs(dataset, record)[0]
        noisy = noise.apply(clip, rng)
        pairs.append((target_tok.encode(noisy), target_tok.encode(clip)))
    return pairs


def build_examples(vocab, clips, pairs, spec: GeneratorSpec, config: GeneratorTraining, rng) -> list[Example]:
    from uniact_core.generator.sequences import aligned_window_examples, build_example, cumulative_sizes

    cumulative = cumulative_sizes(vocab, spec.cumulative)
    examples = []
    for clip in clips:
        boost = max([config.condition_boost.get(m, 1) for m in clip.conditions] or [1])
        dropout = config.text_dropout if clip.conditions else 0.0
        for _ in range(config.epochs_of_windows * boost):
            if spec.condition_layout == "aligned":  # same windows; timed codes interleaved (sequences.py)
                examples += aligned_window_examples(vocab, spec.target_modality, clip, spec.window_seconds, rng, dropout,
                                                    spec.lookahead_seconds, cumulative, config.condition_dropout)  # fmt: skip
            else:
                examples += window_examples(vocab, spec.target_modality, clip, spec.window_seconds, rng, dropout, config.condition_dropout)
    window = int(spec.window_seconds * 15)
    for noisy, clean in pairs:
        reference = drop_conditions({spec.target_modality: noisy[:window]}, config.condition_dropout, rng)
        examples.append(build_example(vocab, spec.target_modality, clean[:window], reference, end=len(clean) <= window))
    order = rng.permutation(len(examples))
    return [examples[i] for i in order]


class _Examples(torch.utils.data.Dataset):
    def __init__(self, examples: list[Example], generator: MotionGenerator):
        self.rows = [(generator.id_map.to_rows(e.input_ids), e.labels) for e in examples]
        self.id_map = generator.id_map
        projectors = generator.projectors
        self.vectors = VectorTable(generator.vocab, list(projectors.sizes), [e.input_ids for e in examples]) if projectors else None

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, i: int) -> dict[str, Any]:
        ids, labels = self.rows[i]
        label_rows = np.where(labels == IGNORE, IGNORE, self.id_map.lookup[np.maximum(labels, 0)])
        item = {"input_ids": ids, "labels": label_rows}
        if self.vectors is not None:
            item["vectors"] = self.vectors.item(i)
        return item


def collate(batch: list[dict[str, Any]]) -> dict[str, Any]:
    """Padded ids, labels and mask; with condition vectors, each modality's slots and vectors."""
    n = max(len(b["input_ids"]) for b in batch)
    ids = torch.zeros(len(batch), n, dtype=torch.long)
    labels = torch.full((len(batch), n), IGNORE, dtype=torch.long)
    mask = torch.zeros(len(batch), n, dtype=torch.long)
    for i, b in enumerate(batch):
        k = len(b["input_ids"])
        ids[i, :k] = torch.from_numpy(b["input_ids"])
        labels[i, :k] = torch.from_numpy(b["labels"])
        mask[i, :k] = 1
    out: dict[str, Any] = {"input_ids": ids, "labels": labels, "attention_mask": mask}
    if vectors := collate_vectors([b.get("vectors", []) for b in batch]):
        out["vectors"] = vectors
    return out


def make_trainer_class():
    """The HF ``Trainer`` with the loss the generator is used for.

    Only motion tokens and ``<EOM>`` are targets, and generation only ever chooses among them
    (constrained decoding), so the softmax runs over those rows only and only at target
    positions: the same objective for the predicted tokens, at a fraction of a full-vocabulary
    head's cost on a CPU.
    """
    from transformers import Trainer

    class ConstrainedHeadTrainer(Trainer):
        allowed_rows: torch.Tensor  # model rows of the target codebook, then <EOM>
        row_to_class: torch.Tensor  # model row → index in allowed_rows (-1 elsewhere)

        def compute_loss(self, model, inputs, return_outputs=False, num_items_in_batch=None):
            labels = inputs["labels"]
            lm = model.get_base_model() if hasattr(model, "get_base_model") else model
            if "vectors" in inputs:  # condition vectors ride on their delimiters' embeddings
                embeds = add_to_embeddings(lm.model.embed_tokens(inputs["input_ids"]), inputs["vectors"], getattr(lm, ATTRIBUTE))
                hidden = lm.model(inputs_embeds=embeds, attention_mask=inputs["attention_mask"]).last_hidden_state
            else:
                hidden = lm.model(input_ids=inputs["input_ids"], attention_mask=inputs["attention_mask"]).last_hidden_state
            # position t predicts token t + 1
            hidden, targets = hidden[:, :-1], labels[:, 1:]
            keep = targets != IGNORE
            head = lm.get_output_embeddings().weight[self.allowed_rows.to(hidden.device)]
            logits = hidden[keep] @ head.T
            classes = self.row_to_class.to(hidden.device)[targets[keep]]
            loss = torch.nn.functional.cross_entropy(logits.float(), classes, reduction="sum")
            loss = loss / (num_items_in_batch if num_items_in_batch is not None else keep.sum().clamp(min=1))
            return (loss, {"logits": logits}) if return_outputs else loss

    return ConstrainedHeadTrainer


def train_generator(
    vocab: UnifiedVocabulary | None,
    data: str | Path | list[str | Path],
    out: str | Path,
    spec: GeneratorSpec | None,
    config: GeneratorTraining,
    base_model: str | None = None,
    lora: bool = False,
    log=print,
    init: str | Path | None = None,
    registry=None,
    default_guidance: dict[str, float] | None = None,
) -> MotionGenerator:
    """Train a generator on ``data``: from scratch (the demo model), on a base model, or — with
    ``init`` — on from a trained generator, grown first for the modalities installed since
    (:meth:`MotionGenerator.extended`): its spec, layout and tokenizers are kept, ``vocab`` and
    ``spec`` are not used, and ``lora`` trains adapters plus the new rows, merged on save.
    ``registry``: the plugins whose modalities it is grown for (default: the installed ones)."""
    from transformers import TrainingArguments

    out = Path(out)
    extension = None
    if init is not None:
        base = MotionGenerator.load(init, registry=registry)
        generator, grown = base.extended(base.vocab)
        if not grown:
            log(f"{init} already has rows for every installed modality: fine-tuning it as it is")
        vocab, spec = generator.vocab, generator.spec
        if default_guidance:
            spec.default_guidance = dict(default_guidance)
        extension = {"checkpoint": str(init), "grown": grown, "lora": lora, "trained": dict(spec.trained)}
    data = data if isinstance(data, list) else [data]
    data_boost = {str(Path(d)): n for d, n in config.data_boost.items()}  # "dir/" names dir
    unknown = sorted(set(data_boost) - {str(Path(d)) for d in data})
    if unknown:
        raise UniactInputError(f"data boost for {', '.join(unknown)}, which is not among the datasets ({', '.join(map(str, data))})")
    datasets = [Dataset(d) for d in data]
    spec.target_modality = spec.target_modality or vocab.target_modality  # the vocabulary's motion target
    rng = np.random.default_rng(config.seed)
    # several datasets (e.g. UA-Net-mini and the real corpus's walks) train one model: their train
    # splits together, and their test splits for the eval loss
    train_clips, test_clips, pairs = [], [], []
    for given, dataset in zip(data, datasets):
        # a boosted dataset's clips are listed N times: each copy draws its own random windows
        train_clips += tokenize_dataset(vocab, dataset, "train", spec.target_modality, log) * data_boost.get(str(Path(given)), 1)
        test_clips += tokenize_dataset(vocab, dataset, "test", spec.target_modality, log)
        pairs += reference_examples(vocab, dataset, "train", spec.target_modality, config.reference_share, rng)
    spec.condition_dropout = config.condition_dropout
    if extension is not None:
        if lora:
            new_ids = np.setdiff1d(generator.id_map.global_ids, base.id_map.global_ids)
            generator.model = with_lora(generator.model, generator.id_map.to_rows(new_ids).tolist())
    elif base_model:
        generator = MotionGenerator.from_base_model(base_model, vocab, spec, lora=lora, seed=config.seed)
    else:
        text_ids = {int(i) for c in train_clips + test_clips for t in c.texts for i in t}
        generator = MotionGenerator.new_compact(vocab, text_ids, spec, seed=config.seed)
    train_examples = build_examples(vocab, train_clips, pairs, spec, config, rng)
    eval_examples = build_examples(vocab, test_clips, [], spec, GeneratorTraining(epochs_of_windows=1), rng)[:256]
    tokens = sum(len(e.input_ids) for e in train_examples)
    log(f"{len(train_examples)} training examples ({tokens:,} tokens), {len(eval_examples)} eval; "
        f"model {sum(p.numel() for p in generator.model.parameters()) / 1e6:.1f} M parameters, {len(generator.id_map):,} rows")  # fmt: skip
    args = TrainingArguments(
        output_dir=str(out / "checkpoints"), max_steps=config.steps, per_device_train_batch_size=config.batch_size,
        per_device_eval_batch_size=config.batch_size, learning_rate=config.lr, warmup_steps=config.warmup_steps,
        lr_scheduler_type="cosine", weight_decay=0.01, logging_steps=50, eval_strategy="steps",
        eval_steps=config.eval_steps, save_steps=config.save_steps, save_total_limit=2, seed=config.seed,
        data_seed=config.seed, report_to=[], use_cpu=not torch.cuda.is_available(), dataloader_num_workers=0,
        remove_unused_columns=False, disable_tqdm=False, prediction_loss_only=True,
    )  # fmt: skip
    trainer_class = make_trainer_class()
    allowed = torch.cat([torch.from_numpy(generator.target_rows()), torch.tensor([generator.eom_row()])])
    trainer_class.allowed_rows = allowed
    row_to_class = torch.full((len(generator.id_map),), -1, dtype=torch.long)
    row_to_class[allowed] = torch.arange(len(allowed))
    trainer_class.row_to_class = row_to_class
    if generator.projectors is not None:  # on the model, so the optimizer trains them (saved apart)
        generator.model.add_module(ATTRIBUTE, generator.projectors)
    trainer = trainer_class(
        model=generator.model, args=args, train_dataset=_Examples(train_examples, generator),
        eval_dataset=_Examples(eval_examples, generator), data_collator=collate,
    )  # fmt: skip
    resume = any((out / "checkpoints").glob("checkpoint-*")) if (out / "checkpoints").exists() else False
    started = time.perf_counter()
    result = trainer.train(resume_from_checkpoint=True if resume else None)
    seconds = time.perf_counter() - started
    metrics = trainer.evaluate()
    if generator.projectors is not None:  # saved beside the model, not inside its weights
        delattr(generator.model, ATTRIBUTE)
    if extension is not None and lora:  # a compact model is saved whole: the adapters merged into it
        generator.model = generator.model.merge_and_unload()
    tokens_seen = config.steps * config.batch_size * (tokens / max(1, len(train_examples)))
    spec.trained = {
        "steps": config.steps, "seed": config.seed, "data": [str(d.root) for d in datasets],
        "datasets": [d.provenance() for d in datasets],
        "condition_boost": config.condition_boost, "data_boost": config.data_boost,
        "train_examples": len(train_examples), "train_loss": round(float(result.training_loss), 4),
        "eval_loss": round(float(metrics["eval_loss"]), 4), "seconds": round(seconds, 1),
        "train_tokens_per_s": round(tokens_seen / seconds, 1) if not resume else None,
    }  # fmt: skip
    if extension is not None:
        spec.trained["extended_from"] = extension
    generator.save(out)
    log(f"generator → {out}: eval loss {metrics['eval_loss']:.3f}, {spec.trained['train_tokens_per_s']} train tokens/s")
    return generator
