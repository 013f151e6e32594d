"""Motion tokenizer benchmark: reconstruction, robustness to noisy references, speed.

    .venv/bin/python bench/bench_tokenizers.py --data data/real-g1 --data data/ua-net-mini-demo \
        --checkpoints models/tokenizers/motion runs/tok_motion_c3840 runs/tok_motion_ds4 [--evaluator models/evaluator] [--json-out F]

Each ``--data`` is reported on its own, the first first: held-out clips only (split ``test``, and
``eval`` — the real corpus's evaluation clip). Beside every tokenizer: the mean-pose baseline (each
clip replaced by its own mean pose), linear baselines (``--pca``: k principal directions of the
training frames) and how much the output moves (joint std) against the input. Peers on the same
bits (``--peers``, on by default): the first checkpoint's bits per second (log2 of its codes per
token × tokens per second), spent by a linear code (:class:`LinearCode`: principal directions of
the training blocks, uniformly quantised) and by a retrieval code (:class:`RetrievalCode`:
training poses), and the per-frame nearest training pose, all fitted on the train splits of every
``--data`` with each dataset the same weight (as the tokenizer's ``--share 0.5 --share 0.5``).
Reconstruction: joint RMSE (rad) and the share of its square that is one constant offset per
joint over the clip (a pose the code cannot reach rather than motion it blurs), MPJPE (cm,
root-relative, FK of the core model), joint-velocity error (rad/s), codebook usage and perplexity. Robustness (the kinematic
half of the paper's Table 2): the noise model at ×1, ×2, ×4, ×8; error of the noisy input vs the
clean reference, and of FSQ(noisy) vs the clean reference. Speed: encode/decode real-time
factor, and per-chunk latency of the causal decoder for 1- and 4-token chunks. With
``--evaluator DIR``: what the evaluator's features see of the reconstructions of clips with a text
(FID against the originals, text R@1), since an error spread over joints that barely move can
leave the joint RMSE small and the motion unreadable (docs/MODELS.md, "Tokenizer v2 and text").
Parts kept: of the limbs (arm, leg, torso) that move visibly in a clip (the paraphrase check's
threshold, ``held_out.VISIBLE_M``), the share that still does after encode → decode, and the median
ratio of their movement after to before: a small deliberate move (a lean, a twist) that the
tokenizer erases costs little RMSE but loses the action.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from uniact_motion import MotionTokenizer

from uniact_core.dataset import Dataset
from uniact_core.dataset.noise import NoiseModel
from uniact_core.evaluation.held_out import VISIBLE_M, limb_activity
from uniact_core.kinematics import G1Kinematics, mpjpe
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def errors(kin: G1Kinematics, ref: np.ndarray, out: np.ndarray) -> dict[str, float]:
    n = min(len(ref), len(out))
    ref, out = ref[:n], out[:n]
    pos_ref, _ = kin.forward(ref, on_floor=True)
    pos_out, _ = kin.forward(out, on_floor=True)
    vel = np.abs(np.gradient(ref, 1 / 30, axis=0) - np.gradient(out, 1 / 30, axis=0)).mean()
    error = out - ref
    squared = float((error**2).mean())
    return {
        "joint_rmse_rad": float(np.sqrt(squared)),
        # how much of the squared error is one constant offset per joint over the clip
        "offset_share": float((error.mean(axis=0) ** 2).mean() / squared) if squared > 0 else 0.0,
        "mpjpe_cm": 100 * mpjpe(pos_ref, pos_out),
        "vel_err_rad_s": float(vel),
    }


def mean_dicts(rows: list[dict[str, float]]) -> dict[str, float]:
    return {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}


def motion_std(dof_pos: np.ndarray) -> float:
    return float(dof_pos.std(axis=0).mean())


def mean_pose_baseline(clips: list[MotionClip]) -> dict[str, float]:
    """What a tokenizer that forgets all motion scores: every frame replaced by the clip's mean pose."""
    kin = G1Kinematics()
    rows = [errors(kin, c.dof_pos, np.repeat(c.dof_pos.mean(axis=0, keepdims=True), c.num_frames, axis=0)) for c in clips]
    return mean_dicts(rows) | {"input_std_rad": float(np.mean([motion_std(c.dof_pos) for c in clips]))}


def linear_baselines(data: Path, clips: list[MotionClip], dims: list[int]) -> dict[int, dict[str, float]]:
    """A peer with no learning beyond a basis: each frame projected onto the first k principal
    directions of the dataset's training frames. The k at which it reaches an error says how many
    numbers per frame that error takes on this motion (a token carries len(levels) per downsample frames)."""
    dataset = Dataset(data)
    records = dataset.select(split="train")
    if not dims or not records:  # a held-out-only dataset (e.g. the evaluation clip) has no basis of its own
        return {}
    train = np.concatenate([dataset.motion(r).resample(30.0).dof_pos for r in records])
    mean = train.mean(axis=0)
    _, _, basis = np.linalg.svd(train - mean, full_matrices=False)
    kin = G1Kinematics()
    out = {}
    for k in dims:
        project = basis[:k].T @ basis[:k]
        out[k] = mean_dicts([errors(kin, c.dof_pos, (c.dof_pos - mean) @ project + mean) for c in clips])
    return out


# ----------------------------------------------------------------------------- peers on the same bits


def token_bits(checkpoint: Path) -> tuple[float, int, float]:
    """``(bits per token, frames per token, frames per second)`` of a trained FSQ tokenizer: a token
    is one of prod(levels) codes, sent every ``downsample`` frames (motion v4: log2 15,360 = 13.91
    bits per 2 frames at 30 fps = 208.6 bits/s)."""
    config = json.loads((Path(checkpoint) / "config.json").read_text())
    levels = config["fsq"]["levels"]
    return float(np.log2(np.prod(levels))), int(config["fsq"]["downsample"]), float(config["feature_fps"])


def scalar_quantiser(values: np.ndarray, levels: int, weights: np.ndarray | None = None, iterations: int = 30) -> np.ndarray:
    """The ``levels`` reconstruction values (sorted) of a Lloyd-Max scalar quantiser of ``values``
    (1-D weighted k-means from the quantiles): the best fixed-length scalar code for them."""
    w = np.ones_like(values) if weights is None else weights
    if levels == 1:
        return np.array([np.average(values, weights=w)])
    centres = np.quantile(values, (np.arange(levels) + 0.5) / levels)
    for _ in range(iterations):
        cell = quantise_index(values, centres)
        sums = np.bincount(cell, weights=w * values, minlength=levels)
        mass = np.bincount(cell, weights=w, minlength=levels)
        moved = np.where(mass > 0, sums / np.maximum(mass, 1e-12), centres)
        moved.sort()
        if np.allclose(moved, centres):
            break
        centres = moved
    return centres


def quantise_index(values: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """Index of each value's nearest centre (``centres`` sorted)."""
    return np.searchsorted((centres[1:] + centres[:-1]) / 2, values)


class LinearCode:
    """A linear peer of a tokenizer at its bits: every ``frames_per_token`` frames, the block of
    that many frames (all joints) is projected onto the principal directions of the training
    blocks and each coefficient is quantised by its own Lloyd-Max scalar quantiser; the number of
    levels per direction is allocated greedily (the next step, one or more levels, goes where it
    removes the most squared error per bit), with the product of the levels at most
    ``2 ** bits_per_token``: a fixed-length code of the same size as one token. Decoding is linear
    in the quantised coefficients (then the joint limits)."""

    def __init__(self, train: np.ndarray | list[np.ndarray], bits_per_token: float, frames_per_token: int,
                 weights: np.ndarray | None = None, max_levels: int = 64, fit_blocks: int = 50_000) -> None:  # fmt: skip
        self.frames_per_token = frames_per_token
        blocks, block_weights = self._blocks(train, weights)
        self.mean = np.average(blocks, axis=0, weights=block_weights)
        centred = (blocks - self.mean) * np.sqrt(block_weights / block_weights.mean())[:, None]
        _, _, basis = np.linalg.svd(centred, full_matrices=False)
        picks = np.random.default_rng(0).choice(len(blocks), size=min(fit_blocks, len(blocks)), replace=False)
        coeffs, w = (blocks[picks] - self.mean) @ basis.T, block_weights[picks]
        budget = int(np.floor(2.0**bits_per_token + 1e-6))
        memo: dict[tuple[int, int], tuple[float, np.ndarray]] = {}

        def error(i: int, n: int) -> tuple[float, np.ndarray]:
            if (i, n) not in memo:
                centres = scalar_quantiser(coeffs[:, i], n, w)
                e = float(np.average((centres[quantise_index(coeffs[:, i], centres)] - coeffs[:, i]) ** 2, weights=w))
                memo[i, n] = (e, centres)
            return memo[i, n]

        levels = np.ones(basis.shape[0], dtype=np.int64)
        while True:
            best = None
            for i in range(len(levels)):
                room = budget // (int(np.prod(levels)) // int(levels[i]))
                for n in range(int(levels[i]) + 1, min(max_levels, room) + 1):
                    gain = (error(i, int(levels[i]))[0] - error(i, n)[0]) / np.log2(n / levels[i])
                    if best is None or gain > best[0]:
                        best = (gain, i, n)
                if i > 8 and levels[i - 8 :].max() == 1:  # directions past the first unused ones add nothing
                    break
            if best is None or best[0] <= 0:
                break
            levels[best[1]] = best[2]
        keep = np.flatnonzero(levels > 1)
        self.levels = levels[keep]
        self.basis = basis[keep]
        self.centres = [error(int(i), int(levels[i]))[1] for i in keep]
        self.bits_per_token = float(np.log2(np.prod(self.levels, dtype=np.float64)))

    def _blocks(self, clips: np.ndarray | list[np.ndarray], weights: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        f = self.frames_per_token
        clips = clips if isinstance(clips, list) else [clips]
        rows, w = [], []
        for k, clip in enumerate(clips):
            n = len(clip) // f
            if n:
                rows.append(np.asarray(clip[: n * f]).reshape(n, -1))
                w.append(np.full(n, 1.0 if weights is None else float(weights[k])))
        return np.concatenate(rows).astype(np.float64), np.concatenate(w)

    def bits_per_second(self, fps: float) -> float:
        return self.bits_per_token * fps / self.frames_per_token

    def reconstruct(self, dof_pos: np.ndarray) -> np.ndarray:
        """Encode and decode one clip ``[N, 29]`` (a last partial block repeats its last frame)."""
        f = self.frames_per_token
        n = len(dof_pos)
        padded = np.concatenate([dof_pos, np.repeat(dof_pos[-1:], (-n) % f, axis=0)])
        blocks = padded.reshape(-1, f * dof_pos.shape[1]).astype(np.float64)
        coeffs = (blocks - self.mean) @ self.basis.T
        for i, centres in enumerate(self.centres):
            coeffs[:, i] = centres[quantise_index(coeffs[:, i], centres)]
        out = (coeffs @ self.basis + self.mean).reshape(-1, dof_pos.shape[1])[:n]
        return g1().clip(out)


class RetrievalCode:
    """Retrieval peers. ``per_frame``: each frame replaced by its nearest training pose (joint
    space; log2(training frames) bits per frame, not a budget: also how far held-out motion is from
    anything trained on). Otherwise, at a tokenizer's bits: a codebook of ``2 ** bits_per_token``
    training poses (evenly spaced over the training frames), one pose per token (the nearest to
    the token's middle frame), linearly interpolated between tokens."""

    def __init__(self, train: np.ndarray, bits_per_token: float | None = None, frames_per_token: int = 1) -> None:
        self.frames_per_token = frames_per_token
        if bits_per_token is None:
            self.poses = train.astype(np.float32)
        else:
            size = min(len(train), int(np.floor(2.0**bits_per_token + 1e-6)))
            self.poses = train[np.linspace(0, len(train) - 1, size).round().astype(np.int64)].astype(np.float32)
        self.bits_per_token = float(np.log2(len(self.poses)))

    def bits_per_second(self, fps: float) -> float:
        return self.bits_per_token * fps / self.frames_per_token

    def nearest(self, frames: np.ndarray, chunk: int = 2048) -> tuple[np.ndarray, np.ndarray]:
        """Index of each frame's nearest pose and the joint-space distance to it (rad, Euclidean over 29 joints)."""
        centre = self.poses.mean(axis=0)  # smaller numbers, less float32 cancellation
        poses = torch.from_numpy(self.poses - centre)
        squared = (poses**2).sum(dim=1)
        index, distance = [], []
        for start in range(0, len(frames), chunk):
            x = torch.from_numpy((np.asarray(frames[start : start + chunk]) - centre).astype(np.float32))
            d2 = (x**2).sum(dim=1, keepdim=True) - 2 * x @ poses.T + squared[None]
            best = d2.min(dim=1)
            index.append(best.indices.numpy())
            distance.append(best.values.clamp_min(0).sqrt().numpy())
        return np.concatenate(index), np.concatenate(distance)

    def reconstruct(self, dof_pos: np.ndarray) -> np.ndarray:
        f = self.frames_per_token
        if f == 1:
            return self.poses[self.nearest(dof_pos)[0]].astype(np.float64)
        n = len(dof_pos)
        times = np.minimum(np.arange(0, n, f) + (f - 1) / 2, n - 1)
        keys = self.poses[self.nearest(dof_pos[np.round(times).astype(np.int64)])[0]].astype(np.float64)
        t = np.arange(n)
        return np.stack([np.interp(t, times, keys[:, j]) for j in range(keys.shape[1])], axis=1)


def training_frames(datasets: list[Path], fps: float = 30.0) -> tuple[list[np.ndarray], np.ndarray]:
    """The train split's clips of every dataset (at ``fps``) and a weight per clip that gives each
    dataset the same total weight, as ``--share 0.5 --share 0.5`` gives the tokenizer's windows."""
    clips, owner = [], []
    for k, data in enumerate(datasets):
        dataset = Dataset(data)
        for record in dataset.select(split="train"):
            clips.append(dataset.motion(record).resample(fps).dof_pos)
            owner.append(k)
    owner = np.array(owner)
    frames = np.array([len(c) for c in clips], dtype=np.float64)
    totals = np.bincount(owner, weights=frames)
    return clips, 1.0 / totals[owner] * frames.sum() / len(datasets)


def peers(train_clips: list[np.ndarray], clip_weights: np.ndarray, clips: list[MotionClip], bits_per_token: float,
          frames_per_token: int, fps: float = 30.0, seed: int = 0, max_frames: int = 200_000) -> dict[str, dict]:  # fmt: skip
    """Scores of the linear and the retrieval peers on ``clips`` at the tokenizer's bits, and of
    the per-frame nearest training pose; each with its bits per second. The retrieval codebooks
    are drawn from the training frames with the clips' weights (at most ``max_frames``)."""
    kin = G1Kinematics()
    linear = LinearCode(train_clips, bits_per_token, frames_per_token, clip_weights)
    frames = np.concatenate(train_clips)
    p = np.repeat(clip_weights, [len(c) for c in train_clips])
    rng = np.random.default_rng(seed)
    picks = np.sort(rng.choice(len(frames), size=min(max_frames, len(frames)), replace=False, p=p / p.sum()))
    pool = frames[picks]
    out = {}
    for name, code in (("linear code", linear), ("retrieval code", RetrievalCode(pool, bits_per_token, frames_per_token)),
                       ("nearest training pose", RetrievalCode(pool))):  # fmt: skip
        scores = mean_dicts([errors(kin, c.dof_pos, code.reconstruct(c.dof_pos)) for c in clips])
        out[name] = scores | {"bits_per_second": code.bits_per_second(fps)}
        if name == "linear code":
            out[name]["levels"] = [int(n) for n in code.levels]
    return out


def semantic(evaluator, clips: list[MotionClip], texts: list[str | None], decoded: list[MotionClip]) -> dict[str, float]:
    """What the evaluator's features see of the reconstructions (clips with a text only): FID
    against the originals, and text→motion R@1 of the reconstructions beside the originals'.
    Joint RMSE averages over joints; this asks whether the motion still reads as what it was."""
    from uniact_core.evaluation import metrics

    keep = [i for i, t in enumerate(texts) if t]
    if len(keep) < 32:  # one R-precision batch
        return {}
    text_f = evaluator.text_features([texts[i] for i in keep])
    orig_f = evaluator.motion_features([clips[i] for i in keep])
    recon_f = evaluator.motion_features([decoded[i] for i in keep])
    return {"fid": metrics.fid(recon_f, orig_f), "r1": float(metrics.r_precision(text_f, recon_f)[0]),
            "r1_original": float(metrics.r_precision(text_f, orig_f)[0]), "clips": len(keep)}  # fmt: skip


def parts_kept(clips: list[MotionClip], decoded: list[MotionClip]) -> dict[str, list[float]]:
    """Per part, over the limbs moving visibly in the original: [how many still do in the
    reconstruction, how many there are, the median ratio of their movement after to before] (the
    ratio is the steadier figure on few clips: a limb near the threshold flips the count)."""
    kept: dict[str, list] = {part: [0, 0, []] for part in VISIBLE_M}
    for clip, out in zip(clips, decoded):
        before = limb_activity(clip)
        after = limb_activity(MotionClip(out.dof_pos[: clip.num_frames], out.fps))
        for part, threshold in VISIBLE_M.items():
            for key in ([part] if part == "torso" else [f"{part}_left", f"{part}_right"]):
                if before[key] >= threshold:
                    kept[part][1] += 1
                    kept[part][0] += int(after[key] >= threshold)
                    kept[part][2].append(after[key] / before[key])
    return {part: [k, n, float(np.median(r)) if r else float("nan")] for part, (k, n, r) in kept.items()}


def bench(checkpoint: Path, clips: list[MotionClip], noise_scales: list[float], seed: int,
          texts: list[str | None] | None = None, evaluator=None) -> dict:  # fmt: skip
    tok = MotionTokenizer(checkpoint=checkpoint)
    kin = G1Kinematics()
    recon, codes_all, decoded_clips = [], [], []
    for clip in clips:
        codes = tok.encode(clip)
        codes_all.append(codes)
        decoded_clips.append(tok.decode(codes))
        decoded = decoded_clips[-1].dof_pos
        recon.append(errors(kin, clip.dof_pos, decoded) | {"output_std_rad": motion_std(decoded[: clip.num_frames])})
    counts = np.bincount(np.concatenate(codes_all), minlength=tok.codebook_size)
    p = counts[counts > 0] / counts.sum()
    result = {
        "checkpoint": str(checkpoint), "levels": list(tok.levels), "codes": tok.codebook_size, "downsample": tok.downsample,
        "reconstruction": mean_dicts(recon) | {"codes_used_pct": 100 * float((counts > 0).mean()),
                                               "perplexity": float(np.exp(-(p * np.log(p)).sum()))},
        "parts_kept": parts_kept(clips, decoded_clips),
        "robustness": {},
    }  # fmt: skip
    if evaluator is not None and texts is not None:
        result["semantic"] = semantic(evaluator, clips, texts, decoded_clips)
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


def _label(r: dict) -> str:
    return r.get("label") or Path(r["checkpoint"]).name


def peer_markdown(results: list[dict], baseline: dict, peer_scores: dict, bits_per_second: float) -> str:
    """The tokenizers beside their peers: bits per second, RMSE and MPJPE, each RMSE over the mean pose's."""
    rows = [("mean pose of each clip", 0.0, baseline)]
    for name, m in peer_scores.items():
        extra = f" (levels {m['levels']})" if "levels" in m else ""
        rows.append((f"{name}{extra}", m["bits_per_second"], m))
    rows += [(f"{_label(r)} {r['levels']}", bits_per_second, r["reconstruction"]) for r in results]
    lines = ["| code | bits/s | joint RMSE (rad) | RMSE / mean pose | MPJPE (cm) | vel. err (rad/s) |",
             "|---|---:|---:|---:|---:|---:|"]  # fmt: skip
    for name, bits, m in rows:
        lines.append(f"| {name} | {bits:.1f} | {m['joint_rmse_rad']:.4f} | {m['joint_rmse_rad'] / baseline['joint_rmse_rad']:.2f} | "
                     f"{m['mpjpe_cm']:.2f} | {m['vel_err_rad_s']:.3f} |")  # fmt: skip
    return "\n".join(lines)


def markdown(results: list[dict], title: str = "held-out clips", baseline: dict | None = None,
             linear: dict | None = None, peer_scores: dict | None = None, bits_per_second: float | None = None) -> str:  # fmt: skip
    lines = []
    if peer_scores and baseline:
        lines += [f"### Peers on the same bits ({title})", "", peer_markdown(results, baseline, peer_scores, bits_per_second or 0.0), ""]
    lines += [f"### Reconstruction ({title})", "",
              "| tokenizer | codes | ds | joint RMSE (rad) | offset share | MPJPE (cm) | vel. err (rad/s) | output / input std (rad) | codes used | perplexity |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    if baseline:
        lines.append(f"| mean pose of each clip | – | – | {baseline['joint_rmse_rad']:.4f} | 0 | {baseline['mpjpe_cm']:.2f} | "
                     f"{baseline['vel_err_rad_s']:.3f} | 0 / {baseline['input_std_rad']:.3f} | – | – |")  # fmt: skip
    for k, m in (linear or {}).items():
        lines.append(f"| linear: {k} numbers per frame (PCA of the train split) | – | – | {m['joint_rmse_rad']:.4f} | "
                     f"{m['offset_share']:.2f} | {m['mpjpe_cm']:.2f} | {m['vel_err_rad_s']:.3f} | – | – | – |")  # fmt: skip
    for r in results:
        m = r["reconstruction"]
        std = f"{m['output_std_rad']:.3f} / {baseline['input_std_rad']:.3f}" if baseline else f"{m['output_std_rad']:.3f}"
        lines.append(f"| {_label(r)} {r['levels']} | {r['codes']} | {r['downsample']} | {m['joint_rmse_rad']:.4f} | {m['offset_share']:.2f} | "
                     f"{m['mpjpe_cm']:.2f} | {m['vel_err_rad_s']:.3f} | {std} | {m['codes_used_pct']:.1f}% | {m['perplexity']:.0f} |")  # fmt: skip
    if any(r.get("semantic") for r in results):
        lines += ["", "### What the evaluator sees (clips with a text)", "",
                  "| tokenizer | clips | FID vs originals ↓ | text R@1 of reconstructions ↑ | R@1 of the originals |", "|---|---:|---:|---:|---:|"]  # fmt: skip
        for r in results:
            if m := r.get("semantic"):
                lines.append(f"| {_label(r)} | {m['clips']} | {m['fid']:.3f} | {m['r1']:.3f} | {m['r1_original']:.3f} |")
    lines += ["", "### Parts kept: limbs moving visibly in the original that still do after encode → decode (median movement ratio)", "",
              "| tokenizer | " + " | ".join(VISIBLE_M) + " |", "|---|" + "---:|" * len(VISIBLE_M)]  # fmt: skip
    for r in results:
        cells = [f"{100 * k / n:.0f} % of {n} (×{ratio:.2f})" if n else "–" for k, n, ratio in r["parts_kept"].values()]
        lines.append(f"| {_label(r)} | " + " | ".join(cells) + " |")
    lines += ["", "### Robustness: MPJPE (cm) vs the clean reference", "",
              "| tokenizer | noise | noisy input | FSQ(noisy) | joint RMSE noisy → FSQ (rad) |", "|---|---:|---:|---:|---:|"]  # fmt: skip
    for r in results:
        for scale, row in r["robustness"].items():
            lines.append(f"| {_label(r)} | ×{float(scale):g} | {row['noisy']['mpjpe_cm']:.2f} | "
                         f"{row['fsq']['mpjpe_cm']:.2f} | {row['noisy']['joint_rmse_rad']:.4f} → {row['fsq']['joint_rmse_rad']:.4f} |")  # fmt: skip
    lines += ["", "### Speed (one CPU thread)", "",
              "| tokenizer | encode (× real time) | decode (× real time) | 1-token chunk median / p95 (ms) | 4-token chunk median / p95 (ms) |",
              "|---|---:|---:|---:|---:|"]  # fmt: skip
    for r in results:
        s = r["speed"]
        lines.append(f"| {_label(r)} | {s['encode_rtf']:.0f} | {s['decode_rtf']:.0f} | "
                     f"{s['chunk1_ms_median']:.3f} / {s['chunk1_ms_p95']:.3f} | {s['chunk4_ms_median']:.3f} / {s['chunk4_ms_p95']:.3f} |")  # fmt: skip
    return "\n".join(lines)


def held_out_clips(data: Path, limit: int, seed: int) -> tuple[list[MotionClip], list[str | None]]:
    """Held-out clips at 30 fps and each one's first text (None without one)."""
    dataset = Dataset(data)
    records = dataset.select(split="test") + dataset.select(split="eval")
    picks = sorted(np.random.default_rng(seed).permutation(len(records))[:limit])
    return [dataset.motion(records[i]).resample(30.0) for i in picks], [(records[i].texts or [None])[0] for i in picks]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, action="append", required=True, help="repeatable; reported separately")
    parser.add_argument("--checkpoints", type=Path, nargs="+", required=True)
    parser.add_argument("--labels", nargs="+", help="one name per checkpoint for the tables")
    parser.add_argument("--clips", type=int, default=120, help="held-out clips used per dataset")
    parser.add_argument("--noise", default="1,2,4,8")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--evaluator", type=Path, help="also score reconstructions with this evaluator (FID, text R@1)")
    parser.add_argument("--pca", default="5,10,20", help="linear baselines: numbers per frame, comma-separated ('' for none)")
    parser.add_argument("--peers", action=argparse.BooleanOptionalAction, default=True,
                        help="the linear and retrieval codes at the first checkpoint's bits, fitted on the train "
                             "splits of every --data (each the same weight); --no-peers to skip")  # fmt: skip
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    evaluator = None
    if args.evaluator:
        from uniact_core.evaluation.evaluator import Evaluator

        evaluator = Evaluator.load(args.evaluator)
    report = []
    bits, frames_per_token, fps = token_bits(args.checkpoints[0])
    train_clips, clip_weights = training_frames(args.data) if args.peers else ([], None)
    for data in args.data:
        clips, texts = held_out_clips(data, args.clips, args.seed)
        results = [bench(c, clips, [float(s) for s in args.noise.split(",")], args.seed, texts, evaluator) for c in args.checkpoints]
        for i, r in enumerate(results):
            r["label"] = args.labels[i] if args.labels else None
        baseline = mean_pose_baseline(clips)
        linear = linear_baselines(data, clips, [int(k) for k in args.pca.split(",") if k])
        peer_scores = peers(train_clips, clip_weights, clips, bits, frames_per_token, fps, args.seed) if args.peers else None
        print(f"## {data} ({len(clips)} held-out clips)\n")
        print(markdown(results, f"{Dataset(data).info.get('name')}, held out", baseline, linear, peer_scores,
                       bits * fps / frames_per_token) + "\n")  # fmt: skip
        report.append({"data": str(data), "clips": len(clips), "mean_pose": baseline, "linear": linear, "peers": peer_scores,
                       "bits_per_second": bits * fps / frames_per_token, "results": results})  # fmt: skip
    if args.json_out:
        args.json_out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
