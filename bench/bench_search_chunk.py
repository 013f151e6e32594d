"""What one streamed chunk costs with and without verifier-guided search, side by side.

Per chunk of ``--chunk`` tokens through the one pipeline (``Pipeline.next_chunk``: sampling,
decoding, and for a search the verifiers' scores): plain sampling, then a search of ``--search``
candidates with its candidates decoded in one batch (the target's ``push_candidates``), then the
same search with the candidates pushed one after another (the decoder without ``push_candidates``:
how every search decoded before). Text instructions, classifier-free guidance at ``--guidance``.
The first chunk (the prompt's prefill included) and the later ones are reported apart: the first
sets an instruction's delay, the later ones whether the stream keeps up with real time. Then the
whole L-shaped walk, plain and searched with a 1 s horizon, in × real time.

    python bench/bench_search_chunk.py [--model models/generator] [--chunk 2] [--search 4] \
        [--guidance 2] [--instructions 8] [--chunks 12] [--path-runs 3] [--json-out F]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from uniact_core.generator.model import MotionGenerator
from uniact_core.generator.pipeline import Pipeline
from uniact_core.generator.sampling import Sampling
from uniact_core.generator.search import Search
from uniact_core.provenance import provenance

TEXTS = ["wave the left hand", "raise the right arm and wave", "wave the right hand", "raise the left arm and wave"]


class OneByOne:
    """The target's stream decoder without ``push_candidates``: a search pushes its candidates in turn."""

    def __init__(self, decoder):
        self.push, self.state, self.restore = decoder.push, decoder.state, decoder.restore


def arm(pipeline: Pipeline, n: int, guidance: float, instructions: int, chunks: int, batched: bool) -> dict:
    tokenizer = pipeline.generator.condition_tokenizer("text")
    first, later = [], []
    for i in range(instructions):
        text = TEXTS[i % len(TEXTS)]
        decoder = pipeline.target.stream_decoder()
        decoder = decoder if batched else OneByOne(decoder)
        started = time.perf_counter()
        tokens = pipeline.tokens({"text": tokenizer.encode(text)}, None, 60.0, 60.0, Sampling(seed=i, guidance=guidance),
                                 search=Search(n, {"text": text}) if n > 1 else None)  # fmt: skip
        try:
            for k in range(chunks):
                codes, _ = pipeline.next_chunk(tokens, decoder)
                if not codes:  # min_seconds forbids an early end: a model that ends anyway stops here
                    break
                now = time.perf_counter()
                (first if k == 0 else later).append(1000 * (now - started))
                started = now
        finally:
            tokens.close()
    return {"first_ms_median": round(float(np.median(first)), 2), "chunk_ms_median": round(float(np.median(later)), 2),
            "chunk_ms_p95": round(float(np.percentile(later, 95)), 2), "chunks": len(later)}  # fmt: skip


def path_speed(pipeline: Pipeline, path_file: Path, n: int, horizon: float, runs: int) -> dict:
    """The whole L-shaped walk through ``Pipeline.generate`` (decoding included) with the model's
    recorded default guidance: seconds of motion per second of compute, median of ``runs``."""
    tokenizer = pipeline.generator.condition_tokenizer("trajectory")
    raw = tokenizer.read_instruction(str(path_file))
    conditions = {"trajectory": tokenizer.encode(raw)}
    factors = []
    for seed in range(runs):
        started = time.perf_counter()
        clip = pipeline.generate(conditions, sampling=Sampling(seed=seed),
                                 search=Search(n, {"trajectory": raw}, horizon=horizon) if n > 1 else None)  # fmt: skip
        factors.append(clip.num_frames / clip.fps / (time.perf_counter() - started))
    return {"real_time_factor": round(float(np.median(factors)), 2), "runs": runs}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=Path("models/generator"))
    parser.add_argument("--chunk", type=int, default=2)
    parser.add_argument("--search", type=int, default=4)
    parser.add_argument("--guidance", type=float, default=2.0)
    parser.add_argument("--instructions", type=int, default=8)
    parser.add_argument("--chunks", type=int, default=12)
    parser.add_argument("--path-runs", type=int, default=3, help="seeds of the whole L-shaped walk per arm")
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    torch.set_num_threads(1)
    pipeline = Pipeline(MotionGenerator.load(args.model), args.chunk)
    arm(pipeline, args.search, args.guidance, 2, 3, True)  # warm-up: the text verifier loads on first use
    rows = {
        "plain": arm(pipeline, 1, args.guidance, args.instructions, args.chunks, True),
        f"search {args.search}, batched decode": arm(pipeline, args.search, args.guidance, args.instructions, args.chunks, True),
        f"search {args.search}, one by one": arm(pipeline, args.search, args.guidance, args.instructions, args.chunks, False),
    }
    # the L-shaped walk (3 m ahead, 2 m left, 0.6 m/s): the path speed rows of docs/MODELS.md
    path_file = Path(tempfile.mkdtemp()) / "L.json"
    path_file.write_text(json.dumps({"waypoints": [[0, 0], [3, 0], [3, 2]], "speed": 0.6}))
    paths = {"plain": path_speed(pipeline, path_file, 1, 0.0, args.path_runs),
             f"search {args.search}, 1 s horizon": path_speed(pipeline, path_file, args.search, 1.0, args.path_runs)}  # fmt: skip
    real_time = 1000 * args.chunk / pipeline.token_rate
    lines = [f"One chunk of {args.chunk} tokens ({real_time:.0f} ms of motion), guidance {args.guidance:g}, one thread, ms:", "",
             "| arm | first chunk (median) | later chunks median / p95 | × plain |", "|---|---:|---:|---:|"]  # fmt: skip
    for name, row in rows.items():
        ratio = row["chunk_ms_median"] / rows["plain"]["chunk_ms_median"]
        lines.append(f"| {name} | {row['first_ms_median']:.1f} | {row['chunk_ms_median']:.1f} / {row['chunk_ms_p95']:.1f} | {ratio:.2f} |")
    lines += ["", "The L-shaped walk (8 s) through `Pipeline.generate`, decoding included, the model's default guidance:", "",
              "| arm | × real time |", "|---|---:|"] + [f"| {name} | {row['real_time_factor']:.1f} |" for name, row in paths.items()]  # fmt: skip
    markdown = "\n".join(lines)
    print(markdown)
    if args.json_out:
        args.json_out.write_text(json.dumps({"config": vars(args) | {"model": str(args.model), "json_out": None},
                                             "rows": rows, "paths": paths, "markdown": markdown, "made": provenance()}, indent=1))  # fmt: skip


if __name__ == "__main__":
    main()
