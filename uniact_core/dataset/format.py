"""On-disk format of a UniAct dataset (documented in ``docs/DATASET.md``)::

    DIR/index.json            {"format", "name", "scale", "seed", "fps", "clips": [ClipRecord...]}
    DIR/motions/<id>.npz      MotionClip at 30 fps (root_pos/root_quat for trajectory clips)
    DIR/audio/<id>.wav        music clips only, mono 16-bit

Clip ids are ``<modality>-<number>``; ``group`` is the base motion a clip derives from, so
paraphrases and augmentations of one motion share a split.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from uniact_core.atomic import atomic_dir, write_text_atomic
from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip

FORMAT = 1
FPS = 30.0
#: "motion" clips carry no condition: real motion for tokenizers and trackers (``uniact data real``).
Modality = Literal["text", "music", "trajectory", "motion"]


@dataclass
class Sample:
    """One generated clip before it is written."""

    modality: Modality
    group: str
    motion: MotionClip
    texts: list[str] = field(default_factory=list)
    verbs: list[str] = field(default_factory=list)
    audio: np.ndarray | None = None
    audio_sr: int | None = None
    labels: dict[str, Any] = field(default_factory=dict)


@dataclass
class ClipRecord:
    id: str
    modality: Modality
    group: str
    split: Literal["train", "test", "eval"]  # "eval": never trained on (a held-out evaluation clip)
    motion: str | None  # path relative to the dataset directory; None: audio only (real music, no dance)
    frames: int
    duration: float
    texts: list[str] = field(default_factory=list)
    verbs: list[str] = field(default_factory=list)
    audio: str | None = None
    labels: dict[str, Any] = field(default_factory=dict)


class Dataset:
    """A dataset directory: its index and lazy access to clips."""

    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)
        index = self.root / "index.json"
        if not index.is_file():
            raise UniactInputError(f"{self.root}: not a UniAct dataset (no index.json); build one with `uniact data synth`")
        data = json.loads(index.read_text())
        if data.get("format") != FORMAT:
            raise UniactInputError(f"{index}: unknown dataset format {data.get('format')!r}")
        self.info = {k: v for k, v in data.items() if k != "clips"}
        self.clips = [ClipRecord(**c) for c in data["clips"]]

    def provenance(self) -> dict[str, Any]:
        """What a trained model records about this dataset, beside its path: enough to rebuild it (`uniact data ...`)."""
        keys = ("name", "scale", "seed", "max_pieces", "missing")
        return {k: self.info[k] for k in keys if k in self.info}

    def select(self, modality: str | None = None, split: str | None = None) -> list[ClipRecord]:
        return [c for c in self.clips if (modality is None or c.modality == modality) and (split is None or c.split == split)]

    def motion(self, clip: ClipRecord) -> MotionClip:
        if clip.motion is None:
            raise UniactInputError(f"{self.root}: clip {clip.id} has no motion (audio only: just a tokenizer of its audio can use it)")
        return MotionClip.load(self.root / clip.motion)

    def audio_path(self, clip: ClipRecord) -> Path:
        if clip.audio is None:
            raise UniactInputError(f"clip {clip.id} has no audio")
        return self.root / clip.audio

    def __len__(self) -> int:
        return len(self.clips)

    def __iter__(self) -> Iterator[ClipRecord]:
        return iter(self.clips)


def assign_splits(groups: Iterable[str], seed: int, test_fraction: float = 0.2) -> dict[str, str]:
    """Seeded 80/20 split over groups, so every variant of one base motion lands on one side."""
    unique = sorted(set(groups))
    order = np.random.default_rng(np.random.SeedSequence([seed, 0x5B117])).permutation(len(unique))
    n_test = round(test_fraction * len(unique))
    test = {unique[i] for i in order[:n_test]}
    return {g: ("test" if g in test else "train") for g in unique}


def write_dataset(
    out: str | os.PathLike, samples: Iterable[Sample], info: dict[str, Any], seed: int, splits: dict[str, str] | None = None
) -> Path:
    """Write samples to ``out`` atomically: built in a sibling temp dir, then swapped in.

    ``splits`` (``"modality:group" → split``) replaces the seeded 80/20 split, e.g. to hold out whole sources."""
    import soundfile

    out = Path(out)
    with atomic_dir(out) as tmp:
        (tmp / "motions").mkdir()
        (tmp / "audio").mkdir()
        samples = list(samples)
        if splits is None:
            splits = assign_splits((f"{s.modality}:{s.group}" for s in samples), seed)
        counters: dict[str, int] = {}
        records = []
        for sample in samples:
            number = counters.get(sample.modality, 0)
            counters[sample.modality] = number + 1
            clip_id = f"{sample.modality}-{number:05d}"
            motion = sample.motion.resample(FPS)
            motion.save(tmp / "motions" / f"{clip_id}.npz")
            audio = None
            if sample.audio is not None:
                audio = f"audio/{clip_id}.wav"
                soundfile.write(tmp / audio, np.asarray(sample.audio, dtype=np.float32), int(sample.audio_sr), subtype="PCM_16")
            records.append(
                ClipRecord(
                    id=clip_id,
                    modality=sample.modality,
                    group=sample.group,
                    split=splits[f"{sample.modality}:{sample.group}"],  # type: ignore[arg-type]
                    motion=f"motions/{clip_id}.npz",
                    frames=motion.num_frames,
                    duration=round(motion.duration, 4),
                    texts=sample.texts,
                    verbs=sample.verbs,
                    audio=audio,
                    labels=sample.labels,
                )
            )
        index = {"format": FORMAT, **info, "seed": seed, "fps": FPS, "clips": [asdict(r) for r in records]}
        write_text_atomic(tmp / "index.json", json.dumps(index, indent=1, sort_keys=True))
    return out
