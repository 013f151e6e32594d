"""Coverage of held-out real motion by the motion tokenizer's training frames, before and after
recombination (``uniact train tokenizer motion --recombine P``).

    .venv/bin/python bench/bench_coverage.py --data data/real-g1-native [--extra data/ua-net-mini-demo] [--times 1,4,16]

For every frame of the held-out clips (split ``test`` and ``eval`` of ``--data``, 30 fps), the
distance in joint space (rad, Euclidean over the 29 joints; ÷ √29 = per-joint RMS) to the nearest
frame of a training pool:

* ``train``: the train split's frames of ``--data`` and their mirror images (the augmentation
  mirrors every other window);
* ``+ augmented ×k``: plus k times as many frames of windows the existing augmentation makes
  (mirroring, speed, amplitude): the control, new frames without new combinations;
* ``+ recombined ×k``: plus k times as many frames of recombined windows
  (:class:`uniact_motion.recombine.Recombiner`, then the same augmentation): what training with
  ``--recombine`` adds;
* ``parts bound``: for each body group (legs, torso, each arm) the nearest training frame of that
  group alone, summed in quadrature: what an ideal recombination of the training parts could reach.

``--extra DIR`` adds a dataset's train frames (e.g. UA-Net-mini, the tokenizer's other source) to
every pool. Seeded; prints a markdown table (``--json-out`` for the numbers).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_tokenizers import RetrievalCode
from uniact_motion.augment import MotionAugmentation, mirror
from uniact_motion.recombine import Recombiner, group_columns

from uniact_core.dataset import Dataset

FPS = 30.0
WINDOW = 64


def split_clips(data: Path, splits: tuple[str, ...]):
    dataset = Dataset(data)
    return [dataset.motion(r).resample(FPS) for s in splits for r in dataset.select(modality="motion", split=s)]


def augmented_frames(clips, frames: int, rng: np.random.Generator, recombiner: Recombiner | None = None) -> tuple[np.ndarray, dict]:
    """``frames`` frames of training windows as ``uniact train tokenizer --augment`` makes them,
    recombined first when a recombiner is given (a window it cannot recombine stays plain)."""
    augmentation = MotionAugmentation()
    span = int(np.ceil(WINDOW * augmentation.max_source_frames_per_frame))
    lengths = np.array([c.num_frames for c in clips], dtype=np.float64)
    out, made = [], 0
    while made < frames:
        window = None
        if recombiner is not None:
            window = recombiner(span, rng)
        if window is None:
            clip = clips[int(rng.choice(len(clips), p=lengths / lengths.sum()))]
            start = int(rng.integers(0, max(clip.num_frames - span, 0) + 1))
            window = clip.dof_pos[np.minimum(start + np.arange(span), clip.num_frames - 1)]
        piece = augmentation(window[None].astype(np.float32), WINDOW, rng)[0]
        out.append(piece)
        made += len(piece)
    return np.concatenate(out)[:frames], (dict(recombiner.counts) if recombiner is not None else {})


def distances(pool: np.ndarray, frames: np.ndarray) -> np.ndarray:
    return RetrievalCode(pool).nearest(frames)[1]


def parts_bound(pool: np.ndarray, frames: np.ndarray) -> np.ndarray:
    total = np.zeros(len(frames))
    for columns in group_columns().values():
        total += distances(np.ascontiguousarray(pool[:, columns]), np.ascontiguousarray(frames[:, columns])) ** 2
    return np.sqrt(total)


def summary(d: np.ndarray) -> dict[str, float]:
    return {"mean": float(d.mean()), "median": float(np.median(d)), "p90": float(np.quantile(d, 0.9)),
            "per_joint_rms_mean": float(d.mean() / np.sqrt(29))}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, required=True, help="a real corpus (uniact data real): train split vs held out")
    parser.add_argument("--extra", type=Path, action="append", default=[], help="more training data in every pool")
    parser.add_argument("--times", default="1,4,16", help="sizes of the added pools, in multiples of the train frames")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    train = split_clips(args.data, ("train",))
    held_out = np.concatenate([c.dof_pos for c in split_clips(args.data, ("test", "eval"))]).astype(np.float32)
    base = np.concatenate([c.dof_pos for c in train] + [mirror(c.dof_pos) for c in train]).astype(np.float32)
    extra = [np.concatenate([c.dof_pos for c in split_clips(d, ("train",))]).astype(np.float32) for d in args.extra]
    base_all = np.concatenate([base, *extra])
    n = sum(c.num_frames for c in train)
    rows: list[tuple[str, dict]] = [("train (and mirrored)", summary(distances(base_all, held_out)) | {"pool": len(base_all)}),
                                    ("parts bound (each body group's nearest, in quadrature)", summary(parts_bound(base_all, held_out)))]  # fmt: skip
    counts = {}
    for k in [int(t) for t in args.times.split(",") if t]:
        for name, recombine in (("augmented", False), ("recombined", True)):
            rng = np.random.default_rng(args.seed)
            started = time.perf_counter()
            added, made = augmented_frames(train, k * n, rng, Recombiner(train, fps=FPS) if recombine else None)
            pool = np.concatenate([base_all, added.astype(np.float32)])
            rows.append((f"+ {name} ×{k} ({k * n:,} frames)", summary(distances(pool, held_out)) | {"pool": len(pool)}))
            if made:
                counts[k] = made | {"seconds": round(time.perf_counter() - started, 1)}
    print(f"Held out: {len(held_out):,} frames of {args.data} (test + eval); train: {n:,} frames"
          + "".join(f" + {len(e):,} of {d}" for d, e in zip(args.extra, extra)) + "\n")  # fmt: skip
    print("| training pool | frames | NN distance mean (rad) | median | p90 | mean ÷ √29 (per joint) |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, m in rows:
        print(f"| {name} | {m.get('pool', ''):,} | {m['mean']:.3f} | {m['median']:.3f} | {m['p90']:.3f} | {m['per_joint_rms_mean']:.3f} |"
              if "pool" in m else
              f"| {name} | | {m['mean']:.3f} | {m['median']:.3f} | {m['p90']:.3f} | {m['per_joint_rms_mean']:.3f} |")  # fmt: skip
    for k, c in counts.items():
        tried = c["accepted"] + c["self_intersection"] + c["stance"]
        print(f"\n×{k}: {c['asked']:,} recombined windows asked, {c['accepted']:,} accepted; of {tried:,} candidates "
              f"{c['self_intersection']:,} rejected for self-intersection, {c['stance']:,} for the stance ({c['seconds']} s)")  # fmt: skip
    if args.json_out:
        args.json_out.write_text(json.dumps({"rows": dict(rows), "recombination": counts}, indent=2))


if __name__ == "__main__":
    main()
