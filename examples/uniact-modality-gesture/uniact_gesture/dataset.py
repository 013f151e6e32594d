"""``python -m uniact_gesture.dataset SRC OUT``: a gesture dataset made from another dataset's motions.

Each motion of ``SRC`` whose right hand moves becomes a clip whose only condition is where it points
(:func:`uniact_gesture.pointing.clip_pointing`, stored in the record's ``labels["gesture"]``); its
text, music and path are left out, so a generator trained on it can only learn the motion from the
gesture. Clips keep their source's split, so a generator extended on ``OUT``'s train split and
evaluated on its test split never saw those motions.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from uniact_core.dataset.format import Dataset, Sample, write_dataset
from uniact_core.errors import UniactInputError
from uniact_gesture.pointing import clip_pointing

LABEL = "gesture"
SOURCE_MODALITIES = ("text", "music")  # clips whose arms move; walks add little beyond swinging
# mean distance of a clip's points from their mean (grid units) below which the hand barely moves: a
# still hand is a gesture any motion that leaves the arm alone follows, which teaches and tests nothing
MIN_SPREAD = 0.05


def build(source: Path, out: Path, max_clips: int | None = None) -> Path:
    src = Dataset(source)
    records = [r for r in src if r.modality in SOURCE_MODALITIES and r.motion is not None][:max_clips]
    samples, splits = [], {}
    for record in records:
        motion = src.motion(record)
        points = clip_pointing(motion)
        if np.linalg.norm(points - points.mean(axis=0), axis=1).mean() < MIN_SPREAD:
            continue
        group = f"{record.modality}:{record.group}"
        samples.append(Sample(modality=LABEL, group=group, motion=motion, labels={LABEL: points.round(4).tolist()}))
        splits[f"{LABEL}:{group}"] = record.split
    if not samples:
        raise UniactInputError(f"{source}: no text or music clip whose right hand moves")
    info = {"name": "gesture", "scale": src.info.get("scale"), "source": str(source)}
    return write_dataset(out, samples, info, seed=int(src.info.get("seed", 0)), splits=splits)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m uniact_gesture.dataset", description=__doc__.splitlines()[0])
    parser.add_argument("source", type=Path, help="dataset directory whose motions point (uniact data synth)")
    parser.add_argument("out", type=Path)
    parser.add_argument("--max-clips", type=int, default=None)
    args = parser.parse_args(argv)
    try:
        out = build(args.source, args.out, args.max_clips)
    except UniactInputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    data = Dataset(out)
    print(f"{len(data)} gesture clips → {out} ({len(data.select(split='train'))} train, {len(data.select(split='test'))} test)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
