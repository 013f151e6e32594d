"""Beat Align Score of generated dances on held-out real songs (issue 15, music).

    OMP_NUM_THREADS=1 .venv/bin/python bench/bench_real_song_bas.py --data data/real-music \
        --model shipped=models/generator [--model NAME=DIR ...] [--clips 40] [--seconds 10] \
        [--guidance W] [--search N] [--search-horizon S] [--json-out F]

``uniact eval generation`` scores dances against UA-Net-mini's synthesized music, which has a
ground-truth dance; real recordings (``uniact data music``: Debian's fretsonfire and singularity
songs, whole songs held out in the ``test`` split) have none. Each generator dances to the first
``--seconds`` of each held-out clip; the music plugin's ``clip_scores`` gives the Beat Align Score
(AIST++ / Bailando: kinematic beats are local minima of joint speed, music beats from librosa) and
the same dance scored against the beats shifted by half a beat, the control: a dance that follows
the beat scores clearly above its control, one that ignores it scores the same. Mean over clips ±
95 % bootstrap interval, and the mean per-clip margin (BAS − control) with its interval.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from uniact_core.dataset import Dataset
from uniact_core.evaluation import metrics
from uniact_core.evaluation.generation import Case, generate_for
from uniact_core.generator.model import MotionGenerator
from uniact_core.options import name_values
from uniact_core.provenance import provenance


def _pm(values: list[float], seed: int) -> list[float]:
    rep = metrics.bootstrap_mean(values, seed=seed)
    return [round(float(rep.mean), 4), round(float(rep.interval), 4)]


def bench(generator: MotionGenerator, dataset: Dataset, records: list, seconds: float, seed: int,
          guidance: float | None = None, search: int = 1, search_horizon: float = 0.0) -> dict:  # fmt: skip
    music = generator.condition_tokenizer("music")
    bas, control = [], []
    for i, record in enumerate(records):
        raw = music.dataset_inputs(dataset, record)[0]
        clip = generate_for(generator, "music", Case(record, None, raw=raw), dataset, seed + i, seconds,
                            guidance=guidance, search=search, search_horizon=search_horizon)  # fmt: skip
        scores = music.clip_scores(raw, clip)
        if not scores:  # librosa found no beat in this clip: nothing to align to
            continue
        bas.append(scores["bas"])
        control.append(scores["bas_half_beat"])
    margin = list(np.subtract(bas, control))
    return {"clips": len(bas), "no_beat": len(records) - len(bas), "bas": _pm(bas, seed), "bas_half_beat": _pm(control, seed), "margin": _pm(margin, seed)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=Path("data/real-music"))
    parser.add_argument("--model", action="append", required=True, help="NAME=DIR, repeatable")
    parser.add_argument("--clips", type=int, default=40, help="held-out clips, spread over the held-out songs")
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--guidance", type=float, default=None, help="classifier-free guidance weight W (unset: the model's recorded default for music; v7 records none)")
    parser.add_argument("--search", type=int, default=1, help="verifier-guided search: candidates per chunk (1: none)")
    parser.add_argument("--search-horizon", type=float, default=0.0, help="seconds each search decision keeps (0: one chunk)")
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    dataset = Dataset(args.data)
    held_out = dataset.select("music", split="test")
    picks = np.linspace(0, len(held_out) - 1, min(args.clips, len(held_out))).round().astype(int)
    records = [held_out[i] for i in sorted(set(picks.tolist()))]
    report = {"data": str(args.data), "seconds": args.seconds, "seed": args.seed, "guidance": args.guidance,
              "search": args.search, "search_horizon": args.search_horizon, "models": {}}  # fmt: skip
    lines = [(f"Beat Align Score on {len(records)} clips of the held-out real songs of `{args.data}` (first "
             f"{args.seconds:g} s; mean ± 95 % bootstrap interval; the control is the same dance against the beats "
             "shifted by half a beat):"), "",
             "| generator | clips | BAS ↑ | half-beat control | BAS − control |", "|---|---:|---:|---:|---:|"]  # fmt: skip
    print("\n".join(lines[2:]))
    for name, path in name_values(args.model, "--model").items():
        row = bench(MotionGenerator.load(path), dataset, records, args.seconds, args.seed, args.guidance, args.search, args.search_horizon)
        report["models"][name] = {"path": path, **row}
        lines.append(f"| {name} | {row['clips']} | {row['bas'][0]:.3f} ± {row['bas'][1]:.3f} | {row['bas_half_beat'][0]:.3f} ± "
                     f"{row['bas_half_beat'][1]:.3f} | {row['margin'][0]:+.3f} ± {row['margin'][1]:.3f} |")  # fmt: skip
        print(lines[-1])
    report["markdown"] = "\n".join(lines)
    report["made"] = provenance()
    if args.json_out:
        args.json_out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
