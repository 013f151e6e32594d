"""Demo generator: speed against plain ``model.generate`` and instruction-following checks.

    .venv/bin/python bench/bench_generator.py [--model models/generator] [--runs 10] [--json-out F] [--speed-only] [--guidance W]

Speed (one process, torch threads as given): time to first motion token, tokens/s and real-time
factor (real time = 15 motion tokens/s) of our constrained streaming loop (static KV cache, ``uniact_core.generator.kv_decode``; and the
same loop through transformers' forward with its dynamic cache, ``backend="hf"``, and with its
``StaticCache``, ``backend="hf-static"``), side by side with
transformers' ``model.generate`` (greedy-free sampling, same prompt, same number of new tokens,
KV cache on) as the peer. ``--guidance W`` adds a row: the static loop with classifier-free
guidance (the unconditional prompt beside the conditional one, two rows per step).

Checks (the issue's instruction-following probes), each over several seeds:
* "wave the right/left hand": the named arm's shoulder moves more than the other one;
* a trajectory that turns left / right (0.6 rad/s): the heading integrated from the stance feet turns that way;
* music at a fast vs a slow tempo: the dominant frequency of joint motion is higher for the fast one.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

from uniact_core.generator.model import MotionGenerator
from uniact_core.generator.sampling import Sampling, Timing, generate_conditioned, generate_tokens, prompt_ids
from uniact_core.robot import g1


def speed(generator: MotionGenerator, runs: int, guidance: float | None = None) -> dict:
    vocab = generator.vocab
    text = vocab.tokenizer("text").encode("wave the right hand twice")
    ours, ours_hf, ours_hf_static, ours_guided, peer = [], [], [], [], []
    lm = generator.base_lm().eval()
    for seed in range(runs):
        loops = [("static", ours, None), ("hf", ours_hf, None), ("hf-static", ours_hf_static, None)]
        if guidance is not None:
            loops.append(("static", ours_guided, guidance))
        for backend, rows, weight in loops:
            timing = Timing()
            tokens = list(generate_tokens(generator, {"text": text}, max_tokens=90, min_tokens=90,
                                          sampling=Sampling(seed=seed, guidance=weight), timing=timing, backend=backend))  # fmt: skip
            rows.append((timing.first_token_s, len(tokens) / timing.seconds))
        ids = torch.from_numpy(generator.id_map.to_rows(prompt_ids(generator, {"text": text}, None)))[None]
        torch.manual_seed(seed)
        started = time.perf_counter()
        with torch.inference_mode():
            lm.generate(ids, max_new_tokens=1, min_new_tokens=1, do_sample=True, top_k=50, top_p=0.95, temperature=0.8)
        first = time.perf_counter() - started
        started = time.perf_counter()
        with torch.inference_mode():
            out = lm.generate(ids, max_new_tokens=90, min_new_tokens=90, do_sample=True, top_k=50, top_p=0.95, temperature=0.8)
        peer.append((first, (out.shape[1] - ids.shape[1]) / (time.perf_counter() - started)))
    med = lambda rows, i: float(np.median([r[i] for r in rows]))
    row = lambda rows: {"first_token_ms": 1000 * med(rows, 0), "tokens_per_s": med(rows, 1), "rtf": med(rows, 1) / 15}
    guided = {f"ours, guidance {guidance:g}": row(ours_guided)} if guidance is not None else {}  # both rows, one batch
    return {
        "ours": row(ours),  # static KV cache (uniact_core.generator.kv_decode)
        **guided,
        "ours, transformers forward": row(ours_hf),  # same loop, backend="hf" (DynamicCache)
        "ours, transformers StaticCache": row(ours_hf_static),  # same loop, backend="hf-static"
        "model.generate": row(peer),
        "ratio_vs_generate": med(ours, 1) / med(peer, 1),
        "threads": torch.get_num_threads(),
    }


def decode(vocab, codes) -> np.ndarray:
    return vocab.tokenizer("motion").decode(np.asarray(codes, dtype=np.int64)).dof_pos


def wave_check(generator, seeds) -> dict:
    vocab, spec = generator.vocab, g1()
    joints = {side: [spec.index(f"{side}_shoulder_{j}_joint") for j in ("pitch", "roll", "yaw")] + [spec.index(f"{side}_elbow_joint")]
              for side in ("left", "right")}  # fmt: skip
    wins, total = 0, 0
    for side, other in (("right", "left"), ("left", "right")):
        for seed in seeds:
            codes = list(generate_tokens(generator, {"text": vocab.tokenizer("text").encode(f"wave the {side} hand")},
                                         max_tokens=150, sampling=Sampling(seed=seed)))  # fmt: skip
            if not codes:
                continue
            dof = decode(vocab, codes) - spec.default_pos
            moved = {s: float(np.abs(dof[:, j]).mean()) for s, j in joints.items()}
            wins += moved[side] > moved[other]
            total += 1
    return {"instructed_arm_moves_more": f"{wins}/{total}"}


def turn_check(generator, seeds) -> dict:
    from uniact_trajectory import Trajectory

    from uniact_core.odometry import kinematic_root

    vocab = generator.vocab
    tok = vocab.tokenizer("trajectory")
    rates = {m: vocab.tokenizer(m).token_rate for m in vocab.modalities}
    results = {}
    for name, sign in (("left", 1), ("right", -1)):
        t = np.arange(0, 8.0, 1 / 30)
        # 0.6 rad/s at 0.6 m/s: 6.9 degrees per 5 FPS step, one 6-degree bin (slower turns round to straight)
        heading = sign * 0.6 * t
        path = np.cumsum(0.6 / 30 * np.stack([np.cos(heading), np.sin(heading)], 1), axis=0)
        codes = tok.encode(Trajectory(path, 30.0, heading=0.0))
        correct = 0
        for seed in seeds:
            motion = list(generate_conditioned(generator, {"trajectory": codes}, rates, 15.0, None, 8.0, Sampling(seed=seed)))
            _, yaw = kinematic_root(decode(vocab, motion))
            correct += (yaw[-1] - yaw[0]) * sign > 0
        results[f"turns_{name}"] = f"{correct}/{len(seeds)}"
    return results


def tempo_check(generator, seeds) -> dict:
    from uniact_music.features import SAMPLE_RATE
    from uniact_ua_net_mini.music_dance import GENRES, synthesize_clip

    vocab = generator.vocab
    music = vocab.tokenizer("music")
    rates = {m: vocab.tokenizer(m).token_rate for m in vocab.modalities}
    freqs = {}
    for genre in ("adagio", "house"):
        f = []
        for seed in seeds:
            sample = synthesize_clip(np.random.default_rng(seed), genre, 10.0)
            codes = music.encode((sample.audio, SAMPLE_RATE))
            motion = decode(vocab, list(generate_conditioned(generator, {"music": codes}, rates, 15.0, None, 10.0, Sampling(seed=seed))))
            speed_signal = np.abs(np.diff(motion, axis=0)).sum(axis=1)
            spectrum = np.abs(np.fft.rfft(speed_signal - speed_signal.mean()))
            hz = np.fft.rfftfreq(len(speed_signal), 1 / 30)
            band = (hz > 0.3) & (hz < 6)
            f.append(float(hz[band][np.argmax(spectrum[band])]))
        freqs[genre] = f
        freqs[f"{genre}_tempo_bpm"] = list(GENRES[genre].tempo)
    faster = sum(h > a for h, a in zip(freqs["house"], freqs["adagio"]))
    return {"fast_music_faster_motion": f"{faster}/{len(seeds)}", "dominant_hz": freqs}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=Path("models/generator"))
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--json-out", type=Path)
    parser.add_argument("--speed-only", action="store_true", help="only the speed comparison, no instruction checks")
    parser.add_argument("--guidance", type=float, help="also time the loop with classifier-free guidance at this weight")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    generator = MotionGenerator.load(args.model)
    seeds = list(range(args.seeds))
    report = {"speed": speed(generator, args.runs, args.guidance)}
    if not args.speed_only:
        report.update({**wave_check(generator, seeds), **turn_check(generator, seeds), **tempo_check(generator, seeds)})
    report["trained"] = generator.spec.trained
    print(json.dumps(report, indent=2))
    if args.json_out:
        args.json_out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
