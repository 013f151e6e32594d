"""``uniact train tokenizer MODALITY``: train the FSQ autoencoder of any registered modality whose
tokenizer is an :class:`~uniact_fsq.tokenizer.FSQTokenizer` (motion, music, a third party's)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer
from rich.console import Console

from uniact_core.errors import UniactInputError

console = Console()


def train_tokenizer_command(
    modality: str = typer.Argument(..., help="A registered FSQ modality: motion or music."),
    data: list[Path] = typer.Option(..., "--data", help="Dataset directory (uniact data synth / data real); repeat to train on several."),
    out: Path | None = typer.Option(None, "--out", help="Checkpoint directory (default: models/tokenizers/MODALITY)."),
    steps: int = typer.Option(3000, "--steps"),
    seed: int = typer.Option(0, "--seed"),
    levels: str | None = typer.Option(None, "--levels", help="FSQ levels, e.g. 8,8,8,6,5 (default: the plugin's)."),
    downsample: int | None = typer.Option(None, "--downsample", help="Frames per token: 1, 2 or 4."),
    hidden: int = typer.Option(256, "--hidden"),
    batch_size: int = typer.Option(32, "--batch-size"),
    window: int = typer.Option(64, "--window", help="Training window in frames."),
    lr: float = typer.Option(3e-4, "--lr", min=0.0, help="Peak AdamW learning rate (cosine decay after 100 warm-up steps)."),
    causal_encoder: bool = typer.Option(False, "--causal-encoder", help="Left-padded encoder, for live reference motion."),
    denoise: float = typer.Option(0.0, "--denoise", help="Share of windows corrupted by the paper's noise model (motion)."),
    denoise_scale: float = typer.Option(4.0, "--denoise-scale", min=0.0,
        help="Largest noise scale of a denoising window (uniform in [0, this]; 1 = the paper's model)."),
    augment: bool = typer.Option(False, "--augment", help="The modality's augmentation (motion: mirroring, speed, amplitude)."),
    augment_option: list[str] | None = typer.Option(None, "--augment-option",
        help="NAME=VALUE setting of the modality's augmentation, e.g. waist_swap=0.3 (motion); repeatable."),
    share: list[float] | None = typer.Option(None, "--share", min=0.0,
        help="Share of training windows per --data, in the same order (default: by duration)."),
    eval_every: int = typer.Option(250, "--eval-every", min=1, help="Steps between validation passes."),
    snapshot_every: int = typer.Option(0, "--snapshot-every", min=0,
        help="Also write a usable checkpoint OUT/step_N every this many steps (0: never)."),
    scale_sharing: float | None = typer.Option(None, "--scale-sharing", min=0.0, max=1.0,
        help="0: each feature normalised by its own std, 1: all by one common scale, between: a blend (default: the modality's)."),
    stats_from: int | None = typer.Option(None, "--stats-from", min=1,
        help="Normalise inputs with the statistics of the Nth --data only (default: of all of them)."),
    source_scales: bool = typer.Option(False, "--source-scales",
        help="Measure each window's error in its own --data's feature scale (a source that moves little counts as much)."),
    weigh_errors: bool = typer.Option(False, "--weigh-errors",
        help="Weigh each feature's error by what it costs in the modality's measure (motion: joint angle and body position)."),
    parts: bool = typer.Option(False, "--parts",
        help="A part-structured code: one FSQ sub-code per part (motion: legs, torso, each arm), the same codes per token."),
    part_levels: str | None = typer.Option(None, "--part-levels",
        help="Levels of each part's sub-code with --parts, parts separated by '/', e.g. 8,6/5/8/8 (default: the modality's)."),
    recombine: float = typer.Option(0.0, "--recombine", min=0.0, max=1.0,
        help="Share of the real corpus's training windows replaced by recombined ones (motion: legs and pelvis, "
             "torso and each arm from different real clips, checked by the G1 kinematics)."),
    recombine_bank: int = typer.Option(4096, "--recombine-bank", min=0,
        help="Recombined windows made once (seeded) and drawn from with --recombine; 0: a new one each time (slow)."),
) -> None:
    """Train an FSQ tokenizer on a dataset; resumable (run the same command again)."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    from uniact_core.dataset import Dataset
    from uniact_core.paths import tokenizer_checkpoint
    from uniact_core.plugins import get_registry
    from uniact_fsq.tokenizer import FSQTokenizer
    from uniact_fsq.training import train_tokenizer, training_config

    tokenizer = get_registry().modality(modality)
    if not isinstance(tokenizer, FSQTokenizer):
        raise UniactInputError(f"modality {modality!r} has no FSQ tokenizer to train")
    if share and (len(share) != len(data) or sum(share) <= 0):
        raise UniactInputError(f"--share needs one non-negative value per --data ({len(data)}), not all zero")
    options = {}
    for item in augment_option or []:
        name, _, value = item.partition("=")  # no "=": value "" is not a number either
        try:
            options[name.strip()] = float(value)
        except ValueError:
            raise UniactInputError(f"--augment-option {item!r}: expected NAME=NUMBER") from None
    if options and not augment:
        raise UniactInputError("--augment-option needs --augment")
    augmentation = tokenizer.training_augmentation(**options) if augment else None
    if augment and augmentation is None:
        raise UniactInputError(f"modality {modality!r} has no training augmentation")
    if weigh_errors and type(tokenizer).error_weights is FSQTokenizer.error_weights:
        raise UniactInputError(f"modality {modality!r} has no error weights")
    if stats_from is not None and stats_from > len(data):
        raise UniactInputError(f"--stats-from {stats_from}: there are {len(data)} --data")
    groups, group_dims = (), ()
    if part_levels and not parts:
        raise UniactInputError("--part-levels needs --parts")
    if parts:
        named = tokenizer.part_groups()
        if not named:
            raise UniactInputError(f"modality {modality!r} has no parts for a part-structured code")
        if levels:
            raise UniactInputError("--parts takes its levels from --part-levels (one list per part), not --levels")
        try:
            per_part = ([tuple(int(x) for x in p.split(",")) for p in part_levels.split("/")] if part_levels
                        else [tuple(p) for p in tokenizer.default_part_levels])  # fmt: skip
        except ValueError:
            raise UniactInputError(f"--part-levels {part_levels!r}: expected e.g. 8,6/5/8/8") from None
        if len(per_part) != len(named):
            raise UniactInputError(f"--part-levels gives {len(per_part)} parts; {modality} has {len(named)}: {', '.join(named)}")
        groups, group_dims = tuple(named.values()), tuple(len(p) for p in per_part)
        part_record = {name: list(p) for name, p in zip(named, per_part)}
        levels = ",".join(str(x) for p in per_part for x in p)
    datasets = [Dataset(d) for d in data]
    real = [d.info.get("scale") == "real" for d in datasets]
    if recombine > 0 and not any(real):
        raise UniactInputError("--recombine needs a real corpus (uniact data real) among --data")
    out = out or tokenizer_checkpoint(modality)
    sharing = tokenizer.scale_sharing if scale_sharing is None else scale_sharing
    level_list = tuple(int(x) for x in levels.split(",")) if levels else tuple(tokenizer.default_levels)
    config = training_config(
        levels=level_list, downsample=downsample or tokenizer.default_downsample, hidden=hidden, steps=steps,
        seed=seed, batch_size=batch_size, window=window, lr=lr, causal_encoder=causal_encoder, denoise=denoise,
        denoise_max_scale=denoise_scale,
        eval_every=eval_every, snapshot_every=snapshot_every, scale_sharing=sharing, source_scales=source_scales,
        stats_source=None if stats_from is None else stats_from - 1, recombine=recombine,
        groups=groups, group_dims=group_dims,
        extra={"data": [str(d) for d in data], "datasets": [d.provenance() for d in datasets], "augment": augment, "augment_options": options, "share": share,
               "scale_sharing": sharing, "source_scales": source_scales, "stats_from": stats_from,
               "weigh_errors": weigh_errors, **({"parts": part_record} if parts else {}),
               **({"recombine_bank": recombine_bank} if recombine > 0 else {})},
    )  # fmt: skip
    with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                  TimeRemainingColumn(), console=console) as bar:  # fmt: skip
        # "eval" clips (e.g. the real corpus's evaluation clip) are in neither split: never trained on.
        records = {split: [(d, r) for d in datasets for r in tokenizer.training_clips(d, split)] for split in ("train", "test")}
        task = bar.add_task(f"{modality} features", total=sum(len(r) for r in records.values()))
        features = {}
        for split, recs in records.items():
            features[split] = []
            for dataset, record in recs:
                features[split].append(tokenizer.clip_features(dataset, record))
                bar.advance(task)
        task = bar.add_task(f"training {modality}", total=steps)

        def progress(step: int, metrics: dict) -> None:
            shown = " ".join(f"{k}={v:.4g}" for k, v in metrics.items())
            bar.update(task, completed=step, description=f"training {modality} {shown}")
            if not console.is_terminal and (step % 50 == 0 or step == steps):  # logs of background runs
                print(f"step {step}/{steps} {shown}", flush=True)

        weights = None
        owner = np.array([datasets.index(d) for d, _ in records["train"]])
        if share:  # each dataset's windows get its share, whatever its duration
            frames = np.array([len(f) for f in features["train"]], dtype=np.float64)
            totals = np.bincount(owner, weights=frames, minlength=len(datasets))
            weights = np.array(share)[owner] / np.maximum(totals[owner], 1.0)
        augment_fn, span = augmentation or (None, 1.0)
        error_weights = tokenizer.error_weights(features["train"]) if weigh_errors else None
        recombiner, pool = None, None
        if recombine > 0:  # the real corpus's training clips, raw (motion: with their roots)
            pool = np.array([real[i] for i in owner])
            inputs = [tokenizer.dataset_inputs(d, r)[0] for (d, r), use in zip(records["train"], pool) if use]
            recombiner = tokenizer.training_recombination(inputs, seed=seed, bank=recombine_bank)
            if recombiner is None:
                raise UniactInputError(f"modality {modality!r} has no training recombination")
        final = train_tokenizer(modality, features["train"], features["test"], tokenizer.feature_fps, config, out,
                                progress, augment=augment_fn, augment_span=span, clip_weights=weights,
                                error_weights=error_weights, clip_groups=owner, recombine=recombiner,
                                recombine_clips=pool)  # fmt: skip
    console.print(f"{modality} tokenizer → {out}: " + ", ".join(f"{k} {v:.4g}" for k, v in final.items()))
