"""CLI glue: ``uniact train generator`` and ``uniact generate``."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import typer

from uniact_core.errors import UniactInputError
from uniact_core.options import name_values
from uniact_core.paths import models_dir

MAX_GENERATE_SECONDS = 600.0  # a 10-minute motion from one instruction is already far beyond the training windows
MAX_TEMPERATURE = 10.0  # sampling at a higher temperature is uniform noise
RENDER_SUFFIXES = (".mp4", ".gif", ".png")


def default_generator_dir() -> Path:
    return models_dir() / "generator"


def boosts(items: list[str], option: str = "--boost") -> dict[str, int]:
    """``NAME=N`` items → ``{NAME: N}``, N a whole number ≥ 1 (how many times the windows)."""
    out = {}
    for name, n in name_values(items, option).items():
        if not n.isdigit() or int(n) < 1:
            raise UniactInputError(f"{option} takes NAME=N with a whole number N >= 1, got {name}={n}")
        out[name] = int(n)
    return out


def train_generator_command(
    data: list[Path] = typer.Option(..., "--data", help="Dataset directory (uniact data synth, uniact data trajectory-pairs); repeat to train on several."),
    out: Path | None = typer.Option(None, "--out", help="Checkpoint directory (default: models/generator)."),
    tokenizer: list[str] = typer.Option([], "--tokenizer", help="MODALITY=DIR: train on this tokenizer directory instead of the installed one (ablations; trajectory=models/tokenizers/trajectory-speed: codes with speed)."),
    base_model: Path | None = typer.Option(None, "--base-model", help="Local Qwen2/2.5 checkpoint to fine-tune."),
    lora: bool = typer.Option(False, "--lora", help="Fine-tune the base model (or the --init generator) with peft LoRA adapters."),
    init: Path | None = typer.Option(None, "--init", help="Go on from this trained generator, grown for the modalities installed since (their pinned ids after its last; docs/plugins/tutorial.md): its size, layout and tokenizers are kept, so --hidden, --layers, --window-seconds, --condition-layout, --lookahead, --condition-vector and --tokenizer are not used; give the new modality's data and replay data for the old ones."),
    steps: int = typer.Option(2000, "--steps"),
    batch_size: int = typer.Option(16, "--batch-size"),
    lr: float = typer.Option(5e-4, "--lr"),
    seed: int = typer.Option(0, "--seed"),
    hidden: int = typer.Option(256, "--hidden", help="Demo model width."),
    layers: int = typer.Option(4, "--layers", help="Demo model depth."),
    window_seconds: float = typer.Option(10.0, "--window-seconds", help="Sliding window over music/trajectory."),
    boost: list[str] = typer.Option([], "--boost", help="MODALITY=N: N times the windows for clips with that condition."),
    data_boost: list[str] = typer.Option([], "--data-boost", help="DIR=N: N times the windows for the train clips of that --data directory (e.g. a few real walks beside many procedural ones)."),
    condition_layout: str = typer.Option("prefix", "--condition-layout", help="Timed conditions (music, trajectory): 'prefix' (the paper's) or 'aligned' (each code before the motion tokens of its time; docs/MODELS.md)."),
    lookahead: float = typer.Option(1.0, "--lookahead", help="Aligned layout: seconds a code comes before the motion of its time."),
    condition_vector: list[str] = typer.Option([], "--condition-vector", help="MODALITY: also condition on its plugin's fixed-size vector (text: a frozen sentence encoder's embedding), projected onto its closing delimiter (repeatable; docs/MODELS.md)."),
    default_guidance: list[str] = typer.Option([], "--default-guidance", help="MODALITY=W: the guidance weight recorded in the checkpoint for conditions of that modality, what generate, serve and eval use when given none (measure it with eval generation --guidance first; repeatable)."),
    condition_dropout: float = typer.Option(0.0, "--condition-dropout", help="Share of the windows whose condition is replaced by an empty one, per modality (e.g. 0.1): what classifier-free guidance (--guidance) needs; recorded in the spec."),
) -> None:
    """Train the motion generator (demo model from scratch, or LoRA on a real Qwen2.5)."""
    from uniact_core.generator.condition_vectors import vector_sizes
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.sampling import check_guidance
    from uniact_core.generator.search import weights_of
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    default_guidance = {m: check_guidance(w, "--default-guidance") for m, w in weights_of(default_guidance, "--default-guidance").items()}
    config = GeneratorTraining(steps=steps, batch_size=batch_size, lr=lr, seed=seed, condition_boost=boosts(boost),
                               data_boost=boosts(data_boost, "--data-boost"), condition_dropout=condition_dropout)  # fmt: skip
    if init is not None:
        if base_model is not None or tokenizer:
            raise UniactInputError("--init goes on from a trained generator with its own tokenizers: drop --base-model and --tokenizer")
        train_generator(None, list(data), out or default_generator_dir(), None, config, lora=lora, log=typer.echo, init=init,
                        default_guidance=default_guidance)  # fmt: skip
        return
    vocab = build_vocabulary("substitute", checkpoints={m: Path(d) for m, d in name_values(tokenizer, "--tokenizer").items()})
    spec = GeneratorSpec(hidden_size=hidden, layers=layers, window_seconds=window_seconds,
                         intermediate_size=3 * hidden, heads=max(1, hidden // 64), kv_heads=max(1, hidden // 128),
                         condition_layout=condition_layout, lookahead_seconds=lookahead,
                         condition_vectors=list(dict.fromkeys(condition_vector)), default_guidance=default_guidance)  # fmt: skip
    vector_sizes(vocab, spec.condition_vectors)  # refused before the dataset is read
    train_generator(vocab, list(data), out or default_generator_dir(), spec, config, str(base_model) if base_model else None, lora, log=typer.echo)


def read_instructions(generator, instructions: dict[str, str]) -> dict[str, Any]:
    """Modality → raw input for each given option, read the way its plugin declares (the text
    itself, or its file loader); a modality the model was not trained with is refused by name."""
    from uniact_core.instructions import option_list
    from uniact_core.plugins import get_registry

    if not instructions:
        raise UniactInputError(f"give at least one instruction: {option_list(get_registry())}")
    return {m: generator.condition_tokenizer(m).read_instruction(v) for m, v in instructions.items()}


def encode_instructions(generator, raws: dict[str, Any]) -> dict[str, np.ndarray]:
    return {m: generator.vocab.tokenizer(m).encode(raw) for m, raw in raws.items()}


def unseen_share(generator, text: str) -> float:
    """Share of an instruction's characters the demo model only knows as raw bytes."""
    ids = generator.vocab.tokenizer(generator.vocab.text_modality).encode(text)
    return float(np.mean(ids < 256))


def generate_command(
    instructions: dict[str, str],
    compose: bool = typer.Option(False, "--compose", help="Upper body from the text instruction, lower body from the others (e.g. --trajectory)."),
    model: Path | None = typer.Option(None, "--model", help="Generator directory (default: the shipped demo model)."),
    seconds: float | None = typer.Option(None, "--seconds", help="Maximum duration."),
    seed: int = typer.Option(0, "--seed"),
    temperature: float = typer.Option(0.8, "--temperature"),
    guidance: float | None = typer.Option(None, "--guidance", help="Classifier-free guidance weight W: logits = uncond + W (cond - uncond); unset: the model's recorded default (none if it records none); 1: none (docs/MODELS.md, \"Generator v7: classifier-free guidance\")."),
    search: int = typer.Option(1, "--search", help="Verifier-guided decoding: N candidate continuations per chunk, the one the instruction's verifiers score best kept (1: plain sampling; docs/MODELS.md, \"Verifier-guided search\")."),
    search_weight: list[str] = typer.Option([], "--search-weight", help="MODALITY=W: that modality's verifier weight in the search (default 1; 0: not scored; repeatable)."),
    search_horizon: float = typer.Option(0.0, "--search-horizon", help="Seconds of motion each search decision samples, scores and keeps (0: one chunk)."),
    out: Path = typer.Option(..., "--out", help="Where to write the MotionClip (.npz, 30 fps)."),
    render: Path | None = typer.Option(None, "--render", help="Also render it (.mp4, .gif or .png)."),
) -> None:
    """Generate a G1 motion from any subset of the instructions the installed modalities offer.

    Every condition modality a plugin registers adds its own option here.
    """
    from uniact_core import limits
    from uniact_core.atomic import check_output
    from uniact_core.dataset.compose import compose_body_parts
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.pipeline import Pipeline
    from uniact_core.generator.sampling import Sampling, Timing, check_guidance
    from uniact_core.motion import MotionClip

    # Every argument is checked before the model loads: a bad --render or --out found after
    # generating wastes the run. 0, negative, NaN or infinite --seconds are refused, not "no limit".
    if seconds is not None:
        seconds = limits.number(seconds, "--seconds", 0.0, MAX_GENERATE_SECONDS, low_open=True)
    temperature = limits.number(temperature, "--temperature", 0.0, MAX_TEMPERATURE)
    guidance = check_guidance(guidance, "--guidance")
    from uniact_core.generator.search import MAX_HORIZON_S, Search, check_search, weights_of

    search = check_search(search, "--search")
    weights = weights_of(search_weight)
    search_horizon = limits.number(search_horizon, "--search-horizon", 0.0, MAX_HORIZON_S)
    check_output(out)
    if render is not None:
        check_output(render, RENDER_SUFFIXES)
    generator = MotionGenerator.load(model or default_generator_dir())
    vocab = generator.vocab
    pipeline = Pipeline(generator, chunk=2)
    sampling = Sampling(temperature=temperature, seed=seed, guidance=guidance)
    raws = read_instructions(generator, instructions)
    text = next((raw for m, raw in raws.items() if vocab.tokenizer(m).is_text), None)
    if text and unseen_share(generator, text) > 0.5:
        typer.echo("warning: most of this instruction is unknown to the model's vocabulary; expect a generic motion", err=True)

    def run(conditions: dict[str, np.ndarray]) -> tuple[MotionClip, Timing, int]:
        timing = Timing()
        guided = Search(search, {m: raws[m] for m in conditions}, weights, horizon=search_horizon) if search > 1 else None
        return pipeline.generate(conditions, seconds=seconds, sampling=sampling, timing=timing, search=guided), timing, timing.tokens

    started = time.perf_counter()
    conditions = encode_instructions(generator, raws)
    if compose:
        upper_part = {m: c for m, c in conditions.items() if vocab.tokenizer(m).is_text}
        lower_part = {m: c for m, c in conditions.items() if m not in upper_part}
        if not (upper_part and lower_part):
            raise UniactInputError("--compose needs a text instruction and another one (e.g. --trajectory) for the lower body")
        upper, t1, n1 = run(upper_part)
        lower, _t2, n2 = run(lower_part)
        clip, timing, n = compose_body_parts(upper, lower), t1, n1 + n2
    else:
        clip, timing, n = run(conditions)
    wall = time.perf_counter() - started
    clip.meta.update({"text": text, "seed": seed})
    # An instruction with a path to follow (a trajectory): the clip carries the root its stance feet
    # imply, started on the path, and the path itself, so render and track see both.
    paths = [p for m, raw in raws.items() if (p := vocab.tokenizer(m).target_path(raw)) is not None]
    if paths:
        from uniact_core.odometry import path_start, thin_path, walked_root

        start, yaw = path_start(paths[0])
        clip.root_pos, clip.root_quat = (a.astype(np.float32) for a in walked_root(clip.dof_pos, start, yaw))
        clip.meta.update({"root": "odometry", "target_path": np.round(thin_path(paths[0], 0.01), 4).tolist()})
    clip.save(out)
    rtf = clip.duration / wall if wall else float("inf")
    typer.echo(
        f"{out}: {n} tokens, {clip.duration:.2f} s of motion; first token {1000 * (timing.first_token_s or 0):.1f} ms, "
        f"{timing.tokens_per_s:.0f} tokens/s, {rtf:.1f}x real time"
    )
    if render:
        from uniact_core.render import render_clip

        render_clip(clip, render)  # a target path the clip records is drawn beside the walk
        typer.echo(f"rendered {render}")
