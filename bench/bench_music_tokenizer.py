"""Music tokenizer benchmark: reconstruction of held-out real songs and of UA-Net-mini's test music,
and whether real audio lands on codes the generator has seen.

    nice -n 10 .venv/bin/python bench/bench_music_tokenizer.py --real data/real-music \
        --mini data/ua-net-mini-demo --checkpoints shipped=models/tokenizers/music v2=runs/tok_music_v2 \
        [--json-out F]

Sets: the real dataset's ``test`` songs (``uniact data music``: whole songs no tokenizer trained
on) and UA-Net-mini's ``test`` music. Reconstruction error is ``relative MSE``: per feature, the
squared error over the variance of that feature in the set itself, averaged over features (and
per feature group), so tokenizers with different normalisation statistics are compared in the
same units; 1.0 is what predicting the set's mean scores. Beside it, the clip-mean baseline (every
frame replaced by its clip's mean) and the beat F1 of the decoded beat channel (peaks > 0.5 within
±2 frames = 67 ms of an input beat). Codebook: distinct codes, perplexity, and ``known`` — the
share of a set's tokens whose code occurs in the tokens of UA-Net-mini's *training* music under
the same tokenizer, i.e. codes a generator trained on UA-Net-mini has seen as conditions.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from uniact_music import MusicTokenizer

from uniact_core.dataset import Dataset

GROUPS = {"envelope": slice(0, 1), "mfcc": slice(1, 21), "chroma": slice(21, 33), "onset": slice(33, 34), "beat": slice(34, 35)}


def clip_features(tokenizer: MusicTokenizer, dataset: Dataset, split: str) -> list[np.ndarray]:
    return [tokenizer.features(dataset.audio_path(r)) for r in dataset.select(modality="music", split=split)]


def relative_mse(inputs: list[np.ndarray], outputs: list[np.ndarray]) -> dict[str, float]:
    x = np.concatenate(inputs).astype(np.float64)
    y = np.concatenate(outputs).astype(np.float64)
    per_feature = ((x - y) ** 2).mean(axis=0) / np.maximum(x.var(axis=0), 1e-8)
    return {"all": float(per_feature.mean())} | {k: float(per_feature[s].mean()) for k, s in GROUPS.items()}


def beat_f1(inputs: list[np.ndarray], outputs: list[np.ndarray], tolerance: int = 2) -> float:
    hits = found = truth = 0
    for x, y in zip(inputs, outputs):
        ref = np.flatnonzero(x[:, 34] > 0.5)
        b = y[:, 34]
        peaks = np.flatnonzero((b > 0.5) & (b >= np.roll(b, 1)) & (b >= np.roll(b, -1)))
        truth, found = truth + len(ref), found + len(peaks)
        hits += sum(bool(len(ref)) and np.abs(ref - p).min() <= tolerance for p in peaks)
    precision, recall = hits / max(found, 1), min(hits, truth) / max(truth, 1)
    return 0.0 if precision + recall == 0 else float(2 * precision * recall / (precision + recall))


def codebook(codes: list[np.ndarray], size: int, known: set[int] | None) -> dict[str, float]:
    flat = np.concatenate(codes)
    counts = np.bincount(flat, minlength=size)
    p = counts[counts > 0] / counts.sum()
    out = {"tokens": len(flat), "distinct": int((counts > 0).sum()), "perplexity": float(np.exp(-(p * np.log(p)).sum()))}
    if known is not None:
        out["known"] = float(np.isin(flat, list(known)).mean())
    return out


def evaluate(tokenizer: MusicTokenizer, sets: dict[str, list[np.ndarray]], known: set[int]) -> dict:
    report = {}
    for name, inputs in sets.items():
        codes = [tokenizer.encode_features(x) for x in inputs]
        outputs = [tokenizer.decode_features(c) for c in codes]
        n = [min(len(x), len(y)) for x, y in zip(inputs, outputs)]
        inputs = [x[:k] for x, k in zip(inputs, n)]
        outputs = [y[:k] for y, k in zip(outputs, n)]
        report[name] = {"rel_mse": relative_mse(inputs, outputs), "beat_f1": beat_f1(inputs, outputs),
                        "codebook": codebook(codes, tokenizer.codebook_size, known)}  # fmt: skip
    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--real", type=Path, required=True, help="dataset of `uniact data music`")
    parser.add_argument("--mini", type=Path, required=True, help="UA-Net-mini (uniact data synth)")
    parser.add_argument("--checkpoints", nargs="+", required=True, help="NAME=DIR of music tokenizers")
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    real, mini = Dataset(args.real), Dataset(args.mini)
    reader = MusicTokenizer()  # features only: the same librosa recipe (and cache) for every tokenizer
    sets = {"real_test": clip_features(reader, real, "test"), "mini_test": clip_features(reader, mini, "test"),
            "real_train": clip_features(reader, real, "train")}  # fmt: skip
    mini_train = clip_features(reader, mini, "train")
    baseline = {name: relative_mse(xs, [np.repeat(x.mean(axis=0, keepdims=True), len(x), axis=0) for x in xs])
                for name, xs in sets.items()}  # fmt: skip
    results = {"sets": {k: {"clips": len(v), "seconds": round(sum(len(x) for x in v) / 30, 1)} for k, v in sets.items()},
               "clip_mean_baseline": baseline, "tokenizers": {}}  # fmt: skip
    for spec in args.checkpoints:
        name, _, path = spec.partition("=")
        tokenizer = MusicTokenizer(Path(path))
        known = {int(c) for x in mini_train for c in np.unique(tokenizer.encode_features(x))}
        results["tokenizers"][name] = {"checkpoint": path, "trained": tokenizer.describe()["trained"],
                                       **evaluate(tokenizer, sets, known)}  # fmt: skip
    print(f"{'set':11s} {'tokenizer':10s} {'relMSE':>7s} {'mfcc':>6s} {'chroma':>6s} {'env':>6s} {'beat':>6s} "
          f"{'beatF1':>6s} {'codes':>6s} {'perp':>7s} {'known':>6s}")  # fmt: skip
    for set_name in sets:
        b = baseline[set_name]
        print(f"{set_name:11s} {'clip mean':10s} {b['all']:7.3f} {b['mfcc']:6.3f} {b['chroma']:6.3f} {b['envelope']:6.3f} {b['beat']:6.3f}")
        for name, row in results["tokenizers"].items():
            r, c = row[set_name]["rel_mse"], row[set_name]["codebook"]
            print(f"{'':11s} {name:10s} {r['all']:7.3f} {r['mfcc']:6.3f} {r['chroma']:6.3f} {r['envelope']:6.3f} {r['beat']:6.3f} "
                  f"{row[set_name]['beat_f1']:6.3f} {c['distinct']:6d} {c['perplexity']:7.1f} {c['known']:6.1%}")  # fmt: skip
    if args.json_out:
        args.json_out.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
