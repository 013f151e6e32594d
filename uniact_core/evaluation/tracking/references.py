"""The references of the tracking benchmark and what each route feeds a tracker: seeded clip
selection, crops and pieces at the reference rate, the unseen sets, the paper's noise and the
``tok.decode(tok.encode(clip))`` ("+FSQ") round trip."""

from __future__ import annotations

import os
import re
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.dataset.format import FPS as DATASET_FPS
from uniact_core.motion import MotionClip

SETTINGS = ("low_quality", "unseen", "reconstruction")
REF_FPS = DATASET_FPS  # dataset and tokenizer rate; noise bursts are counted in these frames


def categories_of_plugins() -> tuple[str, ...]:
    """The reference categories: the clip kinds the installed modalities declare as their
    evaluation categories (``ModalityTokenizer.evaluation_category``), text first."""
    from uniact_core.plugins import get_registry

    return get_registry().categories()


def __getattr__(name: str):
    if name == "CATEGORIES":  # the categories of the installed plugins, read when asked for
        return categories_of_plugins()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@dataclass
class Reference:
    """One clean reference: what a run is measured against."""

    setting: str  # "low_quality" | "unseen" | "reconstruction"
    category: str  # text / music / trajectory, or the unseen source ("holosoma-dance", "imported")
    clip_id: str
    clean: MotionClip  # 30 fps, cropped


def seed_sequence(seed: int, *parts: Any) -> np.random.SeedSequence:
    """The seed of one named random choice (selection, noise, a run), so that it depends on what it is
    for and never on how many draws came before it: routes, trackers and workers stay paired."""
    return np.random.SeedSequence([seed, *(zlib.crc32(str(p).encode()) for p in parts)])


def crop(clip: MotionClip, seconds: float, start_s: float = 0.0, keep_root: bool = False) -> MotionClip:
    """``seconds`` of ``clip`` from ``start_s`` at the reference rate. The tables feed joints only
    (as a streamed generator does); ``keep_root`` keeps the root for judging a lean or a path."""
    clip = clip.resample(REF_FPS)
    a = round(start_s * REF_FPS)
    b = a + max(2, round(seconds * REF_FPS))
    root = keep_root and clip.root_pos is not None and clip.root_quat is not None
    return MotionClip(clip.dof_pos[a:b], REF_FPS, root_pos=clip.root_pos[a:b] if root else None,
                      root_quat=clip.root_quat[a:b] if root else None, meta=dict(clip.meta))  # fmt: skip


def pieces(clip: MotionClip, seconds: float, keep_root: bool = False) -> list[MotionClip]:
    """``seconds``-long pieces (a clip shorter than that is one piece; a remainder is dropped)."""
    count = max(1, int(clip.duration // seconds))
    return [crop(clip, seconds, i * seconds, keep_root) for i in range(count)]


def select_clips(dataset, modality: str, split: str, n: int, seed: int = 0) -> list:
    """``n`` seeded clips of one modality and split, one per group (base motion) first."""
    records = sorted(dataset.select(modality, split), key=lambda r: r.id)
    order = np.random.default_rng(seed_sequence(seed, "select", modality, split)).permutation(len(records))
    picked, rest, groups = [], [], set()
    for i in order:
        record = records[i]
        (rest if record.group in groups else picked).append(record)
        groups.add(record.group)
    return (picked + rest)[:n]


def dataset_references(
    data: str | os.PathLike, setting: str, split: str, clips: int, seconds: float, seed: int = 0,
    categories: Sequence[str] | None = None,
) -> list[Reference]:
    """``clips`` references of each category (default: the plugins' evaluation categories)."""
    from uniact_core.dataset.format import Dataset

    dataset = Dataset(data)
    refs = []
    for category in categories_of_plugins() if categories is None else categories:
        for record in select_clips(dataset, category, split, clips, seed):
            refs.append(Reference(setting, category, record.id, crop(dataset.motion(record), seconds)))
    return refs


def source_group(source: str) -> str:
    """A source's family for the tables: ``twist2-walk-004`` → ``twist2-walk`` (numbered takes of
    one kind of motion are one row)."""
    return re.sub(r"-\d+$", "", source)


def unseen_references(
    seconds: float, unseen_dir: str | os.PathLike | None = None, dance: bool = True, limit: int | None = None,
    keep_root: bool = False,
) -> list[Reference]:
    """The holosoma dance cut into pieces (needs the holosoma wheel) + imported clips (with their
    root when ``keep_root`` and they have one)."""
    refs: list[Reference] = []
    if dance:
        from uniact_core.sim.references import holosoma_dance_clip

        dance_pieces = pieces(holosoma_dance_clip(), seconds)[:limit]
        refs += [Reference("unseen", "holosoma-dance", f"dance-{i:02d}", p) for i, p in enumerate(dance_pieces)]
    if unseen_dir is not None and (Path(unseen_dir) / "index.json").is_file():
        # A UniAct dataset (e.g. the real corpus): its held-out clips, i.e. whole sources no model trained on.
        from uniact_core.dataset.format import Dataset

        dataset = Dataset(unseen_dir)
        held_out = []
        for record in dataset.select(split="test") + dataset.select(split="eval"):
            for i, piece in enumerate(pieces(dataset.motion(record), seconds, keep_root)):
                held_out.append(Reference("unseen", source_group(record.labels.get("source", "held-out")),
                                          f"{record.id}-{i:02d}", piece))  # fmt: skip
        if not held_out:
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"{unseen_dir}: the dataset has no held-out (test or eval) clips")
        refs += held_out[:limit]
    elif unseen_dir is not None:
        files = sorted(Path(unseen_dir).rglob("*.npz"))
        if not files:
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"{unseen_dir}: no MotionClip .npz files")
        imported = []
        for file in files:
            for i, piece in enumerate(pieces(MotionClip.load(file), seconds, keep_root)):
                imported.append(Reference("unseen", "imported", f"{file.stem}-{i:02d}", piece))
        refs += imported[:limit]
    return refs


def corrupt(clip: MotionClip, scale: float, seed: int, key: str) -> MotionClip:
    """The paper's noise at ``scale`` (0: the clip itself), seeded by (seed, clip, scale)."""
    if scale == 0:
        return clip
    from uniact_core.dataset.noise import NoiseModel

    rng = np.random.default_rng(seed_sequence(seed, "noise", key, f"{float(scale):g}"))
    return NoiseModel(scale=float(scale)).apply(clip, rng)


def through_fsq(tokenizer, clip: MotionClip) -> MotionClip:
    """``tok.decode(tok.encode(clip))``, cut back to the clip's length (encoding pads to whole tokens)."""
    decoded = tokenizer.decode(tokenizer.encode(clip)).resample(REF_FPS)
    n = min(clip.num_frames, decoded.num_frames)
    return MotionClip(decoded.dof_pos[:n], REF_FPS, meta={"source": "fsq"})
