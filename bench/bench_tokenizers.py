"""Motion tokenizer benchmark: reconstruction, robustness to noisy references, speed.

    .venv/bin/python bench/bench_tokenizers.py --data data/ua-net-mini-demo \
        --checkpoints models/tokenizers/motion runs/tok_motion_c3840 runs/tok_motion_ds4 [--json-out F]

Reconstruction on the test split: joint RMSE (rad), MPJPE (cm, root-relative, FK of the core
model), joint-velocity error (rad/s), codebook usage and perplexity. Robustness (the kinematic
half of the paper's Table 2): the noise model at ×1, ×2, ×4, ×8; error of the noisy input vs the
clean reference, and of FSQ(noisy) vs the clean reference. Speed: encode/decode real-time
factor, and per-chunk latency of the causal decoder for 1- and 4-token chunks.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

from uniact_core.dataset import Dataset
from uniact_core.dataset.noise import NoiseModel
from uniact_core.kinematics import G1Kinematics, mpjpe
from uniact_core.motion import MotionClip
from uniact_motion import MotionTokenizer


def errors(kin: G1Kinematics, ref: np.ndarray, out: np.ndarray) -> dict[str, float]:
    n = min(len(ref), len(out))
    ref, out = ref[:n], out[:n]
    pos_ref, _ = kin.forward(ref, on_floor=True)
    pos_out, _ = kin.forward(out, on_floor=True)
    vel = np.abs(np.gradient(ref, 1 / 30, axis=0) - np.gradient(out, 1 / 30, axis=0)).mean()
    return {
        "joint_rmse_rad": float(np.sqrt(((ref - out) ** 2).mean())),
        "mpjpe_cm": 100 * mpjpe(pos_ref, pos_out),
        "vel_err_rad_s": float(vel),
    }


def mean_dicts(rows: list[dict[str, float]]) -> dict[str, float]:
    return {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}


def bench(checkpoint: Path, clips: list[MotionClip], noise_scales: list[float], seed: int) -> dict:
    tok = MotionTokenizer(checkpoint=checkpoint)
    kin = G1Kinematics()
    recon, codes_all = [], []
    for clip in clips:
        codes = tok.encode(clip)
        codes_all.append(codes)
        recon.append(errors(kin, clip.dof_pos, tok.decode(codes).dof_pos))
    counts = np.bincount(np.concatenate(codes_all), minlength=tok.codebook_size)
    p = counts[counts > 0] / counts.sum()
    result = {
        "checkpoint": str(checkpoint), "levels": list(tok.levels), "codes": tok.codebook_size, "downsample": tok.downsample,
        "reconstruction": mean_dicts(recon) | {"codes_used_pct": 100 * float((counts > 0).mean()),
                                               "perplexity": float(np.exp(-(p * np.log(p)).sum()))},
        "robustness": {},
    }  # fmt: skip
    for scale in noise_scales:
        rng = np.random.default_rng(seed)
        noisy_rows, fsq_rows = [], []
        for clip in clips:
            noisy = NoiseModel(scale=scale).apply(clip, rng)
            noisy_rows.append(errors(kin, clip.dof_pos, noisy.dof_pos))
            fsq_rows.append(errors(kin, clip.dof_pos, tok.decode(tok.encode(noisy)).dof_pos))
        result["robustness"][str(scale)] = {"noisy": mean_dicts(noisy_rows), "fsq": mean_dicts(fsq_rows)}
    # speed, on one thread
    torch.set_num_threads(1)
    long = MotionClip(np.concatenate([c.dof_pos for c in clips])[: 30 * 60], 30.0)
    started = time.perf_counter()
    codes = tok.encode(long)
    encode_s = time.perf_counter() - started
    started = time.perf_counter()
    tok.decode(codes)
    decode_s = time.perf_counter() - started
    latency = {}
    for chunk in (1, 4):
        stream = tok.stream_decoder()
        times = []
        for i in range(0, min(len(codes), 400), chunk):
            started = time.perf_counter()
            stream.push(codes[i : i + chunk])
            times.append(time.perf_counter() - started)
        latency[f"chunk{chunk}_ms_median"] = 1000 * float(np.median(times))
        latency[f"chunk{chunk}_ms_p95"] = 1000 * float(np.percentile(times, 95))
    result["speed"] = {"encode_rtf": long.duration / encode_s, "decode_rtf": long.duration / decode_s, **latency}
    return result


def markdown(results: list[dict]) -> str:
    lines = ["### Reconstruction (test split)", "",
             "| tokenizer | codes | ds | joint RMSE (rad) | MPJPE (cm) | vel. err (rad/s) | codes used | perplexity |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for r in results:
        m = r["reconstruction"]
        lines.append(f"| {Path(r['checkpoint']).name} {r['levels']} | {r['codes']} | {r['downsample']} | {m['joint_rmse_rad']:.4f} | {m['mpjpe_cm']:.2f} | "
                     f"{m['vel_err_rad_s']:.3f} | {m['codes_used_pct']:.1f}% | {m['perplexity']:.0f} |")  # fmt: skip
    lines += ["", "### Robustness: MPJPE (cm) vs the clean reference", "",
              "| tokenizer | noise | noisy input | FSQ(noisy) | joint RMSE noisy → FSQ (rad) |", "|---|---:|---:|---:|---:|"]  # fmt: skip
    for r in results:
        for scale, row in r["robustness"].items():
            lines.append(f"| {Path(r['checkpoint']).name} | ×{float(scale):g} | {row['noisy']['mpjpe_cm']:.2f} | "
                         f"{row['fsq']['mpjpe_cm']:.2f} | {row['noisy']['joint_rmse_rad']:.4f} → {row['fsq']['joint_rmse_rad']:.4f} |")  # fmt: skip
    lines += ["", "### Speed (one CPU thread)", "",
              "| tokenizer | encode (× real time) | decode (× real time) | 1-token chunk median / p95 (ms) | 4-token chunk median / p95 (ms) |",
              "|---|---:|---:|---:|---:|"]  # fmt: skip
    for r in results:
        s = r["speed"]
        lines.append(f"| {Path(r['checkpoint']).name} | {s['encode_rtf']:.0f} | {s['decode_rtf']:.0f} | "
                     f"{s['chunk1_ms_median']:.3f} / {s['chunk1_ms_p95']:.3f} | {s['chunk4_ms_median']:.3f} / {s['chunk4_ms_p95']:.3f} |")  # fmt: skip
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, required=True)
    parser.add_argument("--checkpoints", type=Path, nargs="+", required=True)
    parser.add_argument("--clips", type=int, default=120, help="test clips used (all modalities)")
    parser.add_argument("--noise", default="1,2,4,8")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    dataset = Dataset(args.data)
    records = dataset.select(split="test")
    picks = np.random.default_rng(args.seed).permutation(len(records))[: args.clips]
    clips = [dataset.motion(records[i]).resample(30.0) for i in sorted(picks)]
    results = [bench(c, clips, [float(s) for s in args.noise.split(",")], args.seed) for c in args.checkpoints]
    print(markdown(results))
    if args.json_out:
        args.json_out.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
