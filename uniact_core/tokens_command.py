"""``uniact tokenize`` / ``uniact detokenize``: any registered modality's codes, to and from files.

Codes are ``.npy`` int64 arrays: local codes of the modality (``0 .. codebook_size - 1``), or with
``--global`` ids of the unified vocabulary (the installed plugins', or a model's pinned layout with
``--model``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer

from uniact_core.atomic import atomic_path, check_output, write_text_atomic
from uniact_core.errors import UniactInputError


def _lookup(modality: str, model: Path | None, global_ids: bool):
    """``(tokenizer, vocabulary)``. The vocabulary is built only where ids or a model's layout are
    asked for: the installed plugins', or the pinned one a generator was trained with (its recorded
    tokenizers, no weights of the model loaded)."""
    if model is None and not global_ids:
        from uniact_core.plugins import get_registry

        return get_registry().modality(modality), None
    if model is None:
        from uniact_core.vocabulary import build_vocabulary

        vocab = build_vocabulary()
    else:
        from uniact_core.generator.model import checkpoint_vocabulary

        vocab = checkpoint_vocabulary(model)
    return vocab.tokenizer(modality), vocab


def tokenize_command(
    source: Path = typer.Argument(..., help="Input file in the modality's own format (its plugin's loader)."),
    modality: str = typer.Option(..., "--modality", help="A registered modality (see `uniact plugins`)."),
    out: Path = typer.Option(..., "--out", help="Codes as a .npy int64 array."),
    global_ids: bool = typer.Option(False, "--global", help="Write unified-vocabulary ids instead of local codes."),
    model: Path | None = typer.Option(None, "--model", help="Use a generator's pinned layout and tokenizers."),
) -> None:
    """Encode a file into a modality's tokens."""
    check_output(out, (".npy",))
    tokenizer, vocab = _lookup(modality, model, global_ids)
    codes = np.asarray(tokenizer.encode(tokenizer.load(source)), dtype=np.int64)
    if global_ids:
        codes = np.asarray(vocab.to_global(modality, codes), dtype=np.int64)
    with atomic_path(out) as tmp:
        np.save(tmp, codes, allow_pickle=False)
    typer.echo(f"{out}: {codes.size} {modality} {'ids' if global_ids else 'codes'}")


def detokenize_command(
    codes_file: Path = typer.Argument(..., help="A .npy array of codes (from `uniact tokenize` or a generator)."),
    modality: str = typer.Option(..., "--modality", help="A decodable modality, e.g. motion."),
    out: Path = typer.Option(..., "--out", help="Motion: a MotionClip .npz; text: a .txt file."),
    global_ids: bool = typer.Option(False, "--global", help="The codes are unified-vocabulary ids."),
    model: Path | None = typer.Option(None, "--model", help="Use a generator's pinned layout and tokenizers."),
) -> None:
    """Decode a modality's tokens back into its data."""
    from uniact_core.motion import MotionClip

    check_output(out, (".npz", ".txt"))
    if not codes_file.is_file():
        raise UniactInputError(f"{codes_file}: no such file")
    try:
        codes = np.load(codes_file, allow_pickle=False)
    except (ValueError, OSError, EOFError) as error:
        raise UniactInputError(f"{codes_file}: not a .npy array ({error})") from None
    if not isinstance(codes, np.ndarray):
        codes.close()
        raise UniactInputError(f"{codes_file}: not a .npy array (an .npz archive?)")
    if codes.ndim != 1:
        raise UniactInputError(f"{codes_file}: codes must be a 1-D array, got shape {list(codes.shape)}")
    tokenizer, vocab = _lookup(modality, model, global_ids)
    if global_ids:
        ids = vocab.range_of(modality)
        if codes.size and (codes.min() < ids.start or codes.max() >= ids.stop):
            raise UniactInputError(f"{codes_file}: ids outside {modality}'s range {ids.start}..{ids.stop - 1}")
        codes = codes - ids.start
    decoded = tokenizer.decode(tokenizer.check_codes(codes))
    if isinstance(decoded, MotionClip):
        if out.suffix.lower() != ".npz":
            raise UniactInputError(f"{out}: a decoded motion is written as a MotionClip .npz")
        decoded.save(out)
        typer.echo(f"{out}: {decoded.num_frames} frames at {decoded.fps:g} fps")
    elif isinstance(decoded, str):
        write_text_atomic(out, decoded)
        typer.echo(f"{out}: {len(decoded)} characters")
    else:
        raise UniactInputError(f"modality {modality!r} decodes to {type(decoded).__name__}, which has no file format")

