"""Training an FSQ tokenizer (``uniact train tokenizer MODALITY``).

Features come from the modality's own plugin (``FSQTokenizer.clip_features``), so this loop
knows no modality. Random fixed-length windows, AdamW, MSE reconstruction (paper: L_FSQ =
||X - X_hat||^2), per-feature normalisation from the training split.

Resumable: ``OUT/train_state.pt`` (model, optimiser, step, RNG) is written atomically every
``checkpoint_every`` steps; running the same command again continues from it. The final
checkpoint directory (``config.json``, ``model.pt``, ``stats.npz``) is swapped in atomically.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from uniact_core.atomic import atomic_path
from uniact_core.errors import UniactInputError
from uniact_fsq.autoencoder import FSQAutoencoder, FSQConfig, build_autoencoder


@dataclass
class TokenizerTraining:
    levels: tuple[int, ...]
    downsample: int = 2
    hidden: int = 256
    causal_encoder: bool = False
    steps: int = 3000
    batch_size: int = 32
    window: int = 64  # frames per training window (2.1 s at 30 fps)
    lr: float = 3e-4
    weight_decay: float = 1e-4
    seed: int = 0
    eval_every: int = 250
    checkpoint_every: int = 250
    # Also write a usable checkpoint as OUT/step_N every this many steps (0: never), so recipes
    # can be compared at the same step without finishing either.
    snapshot_every: int = 0
    half_precision_weights: bool = True  # shipped checkpoints stay small; loaded back as float32
    # Denoising: with probability ``denoise``, the encoder sees the window corrupted by the paper's
    # noise model (scale uniform in [0, denoise_max_scale]) and the loss compares with the clean
    # window, so quantization learns to map noisy references back to clean ones.
    denoise: float = 0.0
    denoise_max_scale: float = 4.0
    scale_sharing: float = 0.0  # 0: each feature's own std, 1: one common scale (FSQTokenizer.scale_sharing)
    # Measure each window's error in the scale of its own source (``clip_groups``: e.g. one per
    # --data), blended the same way, so a source that moves little counts as much as one that
    # moves a lot; the inputs keep the one scale of all sources.
    source_scales: bool = False
    # Normalise the inputs with the statistics of this source only (an index into ``clip_groups``;
    # None: of all training clips).
    stats_source: int | None = None
    # Share of the windows drawn from ``recombine_clips`` replaced by a recombined window (the
    # modality's ``training_recombination``: e.g. body parts from different real motion clips).
    recombine: float = 0.0
    # A part-structured code (FSQConfig.groups / group_dims): one sub-code per part of the features.
    groups: tuple[tuple[int, ...], ...] = ()
    group_dims: tuple[int, ...] = ()
    extra: dict = field(default_factory=dict)


def _stats(features: list[np.ndarray], clip_weights: np.ndarray | None = None,
           members: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Per-feature mean and std of the frames training windows are drawn from (weighted like them),
    of the clips ``members`` only when given."""
    if members is not None:
        features = [features[i] for i in members]
        clip_weights = None if clip_weights is None else clip_weights[members]
    stacked = np.concatenate(features, axis=0).astype(np.float64)
    weights = None if clip_weights is None else np.repeat(clip_weights, [len(f) for f in features])
    mean = np.average(stacked, axis=0, weights=weights)
    std = np.sqrt(np.average((stacked - mean) ** 2, axis=0, weights=weights))
    # Constant features (e.g. a joint no clip moves) would divide by ~0.
    return mean, np.maximum(std, 1e-3)


def _shared_scale(std: np.ndarray, sharing: float) -> np.ndarray:
    """Each feature's std to the power ``1 - sharing`` times the stds' root-mean-square to the
    power ``sharing`` (1: one scale for all)."""
    return std ** (1.0 - sharing) * np.sqrt((std**2).mean()) ** sharing


def _windows(features: list[np.ndarray], window: int, batch: int, rng: np.random.Generator,
             clip_weights: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """``[batch, window, D]`` windows and the clip each came from."""
    lengths = np.array([len(f) for f in features])
    weights = np.maximum(lengths - window + 1, 1).astype(np.float64)
    if clip_weights is not None:
        weights = weights * clip_weights
    picks = rng.choice(len(features), size=batch, p=weights / weights.sum())
    out = np.empty((batch, window, features[0].shape[1]), dtype=np.float32)
    for row, i in enumerate(picks):
        clip = features[i]
        if len(clip) >= window:
            start = int(rng.integers(0, len(clip) - window + 1))
            out[row] = clip[start : start + window]
        else:  # short clip: hold the last frame, as the encoder's own padding does
            out[row, : len(clip)] = clip
            out[row, len(clip) :] = clip[-1]
    return out, picks


def source_loss_weights(train: list[np.ndarray], clip_weights: np.ndarray | None, groups: np.ndarray,
                        scale: np.ndarray, sharing: float) -> np.ndarray:  # fmt: skip
    """``[groups, D]`` weights of the squared normalised error that measure a window's error in its
    own group's scale (``_shared_scale`` of the group's stds) instead of the inputs' ``scale``."""
    weights = np.ones((int(groups.max()) + 1, len(scale)))
    for g in np.unique(groups):
        _, std = _stats(train, clip_weights, np.flatnonzero(groups == g))
        weights[g] = (scale / _shared_scale(std, sharing)) ** 2
    return weights


def _loss_weights(train: list[np.ndarray], clip_weights: np.ndarray | None, groups: np.ndarray, std: np.ndarray,
                  config: TokenizerTraining, error_weights: np.ndarray | None) -> np.ndarray:  # fmt: skip
    """``[groups, D]`` weights of each window's squared normalised error, mean 1."""
    weights = np.ones((int(groups.max()) + 1, len(std)))
    if config.source_scales:
        weights = source_loss_weights(train, clip_weights, groups, std.astype(np.float64), config.scale_sharing)
    if error_weights is not None:
        weights = weights * np.asarray(error_weights, dtype=np.float64)
    return weights / weights.mean()


@torch.no_grad()
def evaluate(model: FSQAutoencoder, features: list[np.ndarray]) -> dict[str, float]:
    """Whole-clip reconstruction: MSE in normalised units and codebook usage."""
    model.eval()
    errors, frames, used = 0.0, 0, []
    for clip in features:
        x = torch.from_numpy(clip)[None]
        x_hat, indices = model(x)
        errors += float(((x_hat - x) ** 2).sum())
        frames += x.numel()
        used.append(indices.flatten().numpy())
    model.train()
    codes = np.concatenate(used)
    counts = np.bincount(codes, minlength=model.codebook_size)
    p = counts[counts > 0] / counts.sum()
    return {
        "mse": errors / frames,
        "codes_used": float((counts > 0).mean()),
        "perplexity": float(np.exp(-(p * np.log(p)).sum())),
    }


#: ``augment(windows [B, T_in, D], length, rng) -> [B, length, D]``: a modality's training augmentation.
Augment = Callable[[np.ndarray, int, np.random.Generator], np.ndarray]
#: ``recombine(length, rng) -> [length, D]`` or None (nothing acceptable found): a new training window.
Recombine = Callable[[int, np.random.Generator], "np.ndarray | None"]


def train_tokenizer(
    modality: str,
    train: list[np.ndarray],
    val: list[np.ndarray],
    feature_fps: float,
    config: TokenizerTraining,
    out: str | os.PathLike,
    progress: Callable[[int, dict], None] | None = None,
    augment: Augment | None = None,
    augment_span: float = 1.0,
    clip_weights: np.ndarray | None = None,
    error_weights: np.ndarray | None = None,
    clip_groups: np.ndarray | None = None,
    recombine: Recombine | None = None,
    recombine_clips: np.ndarray | None = None,
) -> dict:
    """Train and write a tokenizer checkpoint directory; returns the final metrics.

    With ``augment``, windows of ``ceil(window · augment_span)`` frames are drawn and ``augment``
    turns them into ``window`` frames (the modality's plugin decides what that means: mirroring,
    speed, amplitude for motion). Augmentation happens before the noise model, so the denoising
    target is the augmented clean window. ``clip_weights`` multiplies each clip's chance of giving
    a window (by default proportional to its length), e.g. to give a small real corpus its share.
    ``error_weights`` multiplies each feature's squared error (normalised features; the loss keeps
    mean weight 1): how much an error in it costs (:meth:`FSQTokenizer.error_weights`).
    ``clip_groups`` (one integer per training clip) are the sources of ``config.source_scales``.
    With ``recombine`` and ``config.recombine`` > 0, each window drawn from a clip marked in
    ``recombine_clips`` (bool per training clip; default all) is, with that probability, replaced
    by ``recombine(frames, rng)`` before augmentation (its loss weights stay its clip's)."""
    if not train:
        raise UniactInputError(f"no training clips for the {modality} tokenizer")
    out = Path(out)
    torch.manual_seed(config.seed)
    rng = np.random.default_rng(config.seed)
    groups = np.zeros(len(train), dtype=np.int64)
    if config.source_scales or config.stats_source is not None:
        if clip_groups is None:
            raise UniactInputError("source scales and statistics need the source of each training clip")
        groups = np.asarray(clip_groups, dtype=np.int64)
    members = None if config.stats_source is None else np.flatnonzero(groups == config.stats_source)
    may_recombine = np.ones(len(train), dtype=bool) if recombine_clips is None else np.asarray(recombine_clips, dtype=bool)
    if members is not None and not len(members):
        raise UniactInputError(f"no training clips in source {config.stats_source} for the statistics")
    mean, spread = _stats(train, clip_weights, members)
    mean, std = mean.astype(np.float32), _shared_scale(spread, config.scale_sharing).astype(np.float32)
    weights = torch.from_numpy(_loss_weights(train, clip_weights, groups, std, config, error_weights).astype(np.float32))
    norm = lambda clips: [((c - mean) / std).astype(np.float32) for c in clips]
    val_n = norm(val or train[:8])
    train_raw = [np.asarray(c, dtype=np.float32) for c in train]
    fsq = FSQConfig(
        input_dim=train[0].shape[1], levels=tuple(config.levels), hidden=config.hidden,
        downsample=config.downsample, causal_encoder=config.causal_encoder,
        groups=config.groups, group_dims=config.group_dims,
    )  # fmt: skip
    model = build_autoencoder(fsq)
    optimiser = torch.optim.AdamW(model.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    schedule = torch.optim.lr_scheduler.LambdaLR(
        optimiser, lambda s: min(1.0, (s + 1) / 100) * 0.5 * (1 + math.cos(math.pi * min(s, config.steps) / config.steps))
    )
    state_file = out / "train_state.pt"
    step = 0
    if state_file.is_file():
        state = torch.load(state_file, map_location="cpu", weights_only=False)
        same_loss = np.allclose(state.get("loss_weights", 1.0), weights.numpy(), rtol=1e-5)
        if state["fsq"] != fsq.to_dict() or state["seed"] != config.seed or not same_loss:
            raise UniactInputError(f"{state_file} was written with another configuration; use a new --out")
        model.load_state_dict(state["model"])
        optimiser.load_state_dict(state["optimiser"])
        schedule.load_state_dict(state["schedule"])
        rng.bit_generator.state = state["rng"]
        torch.set_rng_state(state["torch_rng"])
        step = state["step"]

    def save_state() -> None:
        state = {
            "fsq": fsq.to_dict(), "seed": config.seed, "step": step, "model": model.state_dict(),
            "optimiser": optimiser.state_dict(), "schedule": schedule.state_dict(),
            "rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state(), "loss_weights": weights.numpy(),
        }  # fmt: skip
        with atomic_path(state_file) as tmp:
            torch.save(state, tmp)

    def trained_record(steps_done: int, val: dict) -> dict:
        return {
            "steps": steps_done, "seed": config.seed, "lr": config.lr, "batch_size": config.batch_size,
            "window": config.window, "denoise": config.denoise, "denoise_max_scale": config.denoise_max_scale,
            "train_clips": len(train), "val_clips": len(val_n),
            "seconds": round(time.perf_counter() - started, 1), "val": val, **config.extra,
            **({"recombine": config.recombine, "recombination": dict(getattr(recombine, "counts", {}))}
               if recombine is not None and config.recombine > 0 else {}),
        }  # fmt: skip

    def snapshot() -> None:
        """A usable checkpoint of a run with a longer schedule (its record says so)."""
        folder = out / f"step_{step}"
        if not (config.snapshot_every and step) or step % config.snapshot_every or step >= config.steps or folder.exists():
            return
        record = trained_record(step, evaluate(model, val_n)) | {"schedule_steps": config.steps}
        write_checkpoint(folder, modality, model, mean, std, feature_fps, record, config.half_precision_weights)

    started = time.perf_counter()
    metrics: dict = {}
    snapshot()  # a run resumed at a multiple of snapshot_every, started without the option
    model.train()
    span = config.window if augment is None else math.ceil(config.window * augment_span)
    while step < config.steps:
        windows, picks = _windows(train_raw, span, config.batch_size, rng, clip_weights)
        if recombine is not None and config.recombine > 0:
            for row in np.flatnonzero(may_recombine[picks] & (rng.random(len(picks)) < config.recombine)):
                window = recombine(span, rng)
                if window is not None:
                    windows[row] = window
        clean = windows if augment is None else augment(windows, config.window, rng).astype(np.float32)
        inputs = clean.copy()
        if config.denoise > 0:
            from uniact_core.dataset.noise import NoiseModel

            for row in np.flatnonzero(rng.random(len(inputs)) < config.denoise):
                noise = NoiseModel(scale=float(rng.uniform(0.0, config.denoise_max_scale)))
                inputs[row] += noise.sample(inputs[row].shape, rng).astype(np.float32)
        target = torch.from_numpy((clean - mean) / std)
        x_hat, _ = model(torch.from_numpy((inputs - mean) / std))
        loss = ((x_hat - target) ** 2 * weights[groups[picks]][:, None, :]).mean()
        optimiser.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        optimiser.step()
        schedule.step()
        step += 1
        metrics = {"loss": float(loss.detach())}
        if step % config.eval_every == 0 or step == config.steps:
            metrics |= {f"val_{k}": v for k, v in evaluate(model, val_n).items()}
        if step % config.checkpoint_every == 0 or step == config.steps:
            save_state()
        snapshot()
        if progress:
            progress(step, metrics)

    final = evaluate(model, val_n)
    write_checkpoint(out, modality, model, mean, std, feature_fps, trained_record(config.steps, final),
                     config.half_precision_weights)  # fmt: skip
    return final


def write_checkpoint(
    out: Path, modality: str, model: FSQAutoencoder, mean: np.ndarray, std: np.ndarray,
    feature_fps: float, trained: dict, half: bool,
) -> None:  # fmt: skip
    """Write ``config.json``, ``model.pt`` and ``stats.npz`` next to each other, all or nothing."""
    out.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".ckpt.", dir=out))
    try:
        state = {k: (v.half() if half and v.is_floating_point() else v) for k, v in model.state_dict().items()}
        torch.save(state, tmp / "model.pt")
        np.savez(tmp / "stats.npz", mean=mean, std=std)
        config = {"modality": modality, "fsq": model.config.to_dict(), "feature_fps": feature_fps, "trained": trained}
        (tmp / "config.json").write_text(json.dumps(config, indent=2))
        # config.json last: a reader that sees it finds the other two complete.
        for name in ("model.pt", "stats.npz", "config.json"):
            os.replace(tmp / name, out / name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def training_config(**overrides) -> TokenizerTraining:
    names = {f.name for f in dataclasses.fields(TokenizerTraining)}
    return TokenizerTraining(**{k: v for k, v in overrides.items() if k in names and v is not None})
