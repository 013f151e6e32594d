"""The generator's forward pass through each KV cache: prompt (prefill) and one decode step.

    .venv/bin/python bench/bench_kv_cache.py [--model models/generator] [--reps 15] [--steps 30] [--compile] [--json-out F]

Side by side in one process, interleaved round by round (so a neighbour's load hits every
variant alike), on the same prompt and tokens, torch 1 thread:

* ``transformers DynamicCache`` — ``lm.model`` as ``model.generate`` calls it (``backend="hf"``);
* ``transformers StaticCache`` — the same forward with its preallocated cache (``backend="hf-static"``);
* ``transformers StaticCache + torch.compile`` (``--compile``) — the decode step through
  ``torch.compile(lm.model)``, the prompt eager, as transformers' own recipe does (a prompt's
  length changes per instruction, so compiling it recompiles per length); the compile time is
  reported beside it;
* ``StaticQwen2`` — ``uniact_core.generator.kv_decode`` (``backend="static"``, what the server runs).

Each variant's last hidden state is checked against the dynamic cache's (max abs difference).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
import torch

from uniact_core.generator.kv_decode import StaticQwen2
from uniact_core.generator.model import MotionGenerator
from uniact_core.generator.sampling import prompt_ids


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=Path("models/generator"))
    parser.add_argument("--reps", type=int, default=15)
    parser.add_argument("--steps", type=int, default=30, help="decode steps per round")
    parser.add_argument("--compile", action="store_true", help="add the torch.compile variant (minutes of compiling on 2 cores)")
    parser.add_argument("--json-out", type=Path)
    args = parser.parse_args()
    from transformers import DynamicCache, StaticCache

    torch.set_num_threads(1)
    generator = MotionGenerator.load(args.model)
    lm = generator.base_lm().eval()
    text = generator.vocab.tokenizer("text").encode("wave the right hand twice")
    # the prompt of a preempting instruction: text, <SOM> and 10 tokens of motion history
    ids = torch.from_numpy(generator.id_map.to_rows(prompt_ids(generator, {"text": text}, np.arange(10))))
    target = generator.spec.target_modality
    steps = torch.from_numpy(generator.id_map.to_rows(generator.vocab.to_global(target, np.arange(args.steps) % 100)))
    capacity = len(ids) + len(steps)
    fast = StaticQwen2(lm)

    def through_transformers(static: bool, decode_model=None):
        cache = StaticCache(config=lm.config, max_cache_len=capacity) if static else DynamicCache(config=lm.config)
        started = time.perf_counter()
        hidden = lm.model(input_ids=ids[None], use_cache=True, cache=cache).last_hidden_state[0, -1]
        prefill = time.perf_counter() - started
        model, times = decode_model if decode_model is not None else lm.model, []
        for token in steps:
            started = time.perf_counter()
            hidden = model(input_ids=token.view(1, 1), use_cache=True, cache=cache).last_hidden_state[0, -1]
            times.append(time.perf_counter() - started)
        return prefill, float(np.median(times)), hidden

    def ours():
        cache = fast.new_cache(capacity)
        started = time.perf_counter()
        hidden = fast.forward(ids, cache)
        prefill, times = time.perf_counter() - started, []
        for token in steps:
            started = time.perf_counter()
            hidden = fast.forward(token.view(1), cache)
            times.append(time.perf_counter() - started)
        return prefill, float(np.median(times)), hidden

    variants = {"transformers DynamicCache": lambda: through_transformers(False),
                "transformers StaticCache": lambda: through_transformers(True),
                "StaticQwen2 (ours)": ours}  # fmt: skip
    report: dict = {"prompt_tokens": len(ids), "decode_steps": len(steps), "threads": torch.get_num_threads(),
                    "loadavg_start": os.getloadavg()[0]}  # fmt: skip
    with torch.inference_mode():
        if args.compile:
            compiled = torch.compile(lm.model, dynamic=False)
            started = time.perf_counter()
            for _ in range(3):  # compile, then the recompiles a second cache object may cause
                through_transformers(True, compiled)
            report["compile_s"] = round(time.perf_counter() - started, 1)
            variants["transformers StaticCache + torch.compile (decode)"] = lambda: through_transformers(True, compiled)
        rounds: dict[str, list] = {name: [] for name in variants}
        for run in variants.values():  # warm-up: first calls allocate and pick kernels
            run()
        for _ in range(args.reps):
            for name, run in variants.items():
                rounds[name].append(run())
    reference = rounds["transformers DynamicCache"][-1][2]
    for name, rows in rounds.items():
        prefill, step = 1000 * np.array([r[0] for r in rows]), 1000 * np.array([r[1] for r in rows])
        report[name] = {"prefill_ms": round(float(np.median(prefill)), 2), "prefill_p90_ms": round(float(np.percentile(prefill, 90)), 2),
                        "decode_step_ms": round(float(np.median(step)), 2), "decode_step_p90_ms": round(float(np.percentile(step, 90)), 2),
                        "max_abs_diff": float((rows[-1][2] - reference).abs().max())}  # fmt: skip
    report["loadavg_end"] = os.getloadavg()[0]
    print(json.dumps(report, indent=2))
    if args.json_out:
        args.json_out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
