"""Time per 50 Hz control step (sim + observation + policy) for the trackers, one core, and
steps/s with 2 processes. Prints a markdown table.

    .venv/bin/python bench/bench_trackers.py [--steps 1000] [--policy models/trackers/beyondmimic/policy.onnx]
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np


def _make(name: str, policy: str | None):
    """The tracker inside the core's judge (sim + fall rule): what every command runs."""
    from uniact_core.plugins import get_registry

    return get_registry().tracker(name, **({"policy": policy} if name == "beyondmimic" and policy else {}))


def _run(name: str, policy: str | None, steps: int) -> float:
    """Seconds per control step over ``steps`` steps of an arm-waving reference (resets on falls)."""
    import torch

    torch.set_num_threads(1)
    from uniact_beyondmimic.references import random_reference

    tracker = _make(name, policy)
    ref = random_reference(np.random.default_rng(0), steps / 50 + 1, kind="arms")
    vel = ref.dof_vel()
    tracker.reset(ref.dof_pos[0])
    for t in range(20):  # warm-up
        tracker.step(ref.dof_pos[t], vel[t])
    tracker.reset(ref.dof_pos[0])
    start = time.perf_counter()
    for t in range(steps):
        if tracker.step(ref.dof_pos[t], vel[t]).fell:
            tracker.reset(ref.dof_pos[t])
    return (time.perf_counter() - start) / steps


def _worker(args):
    return _run(*args)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--policy", default=None)
    args = parser.parse_args()
    from uniact_beyondmimic.trackers import default_student_path

    names = ["pd", "holosoma-wbt", "holosoma-loco"]
    policy = args.policy or (str(default_student_path()) if default_student_path().is_file() else None)
    if policy:
        names.append("beyondmimic")
    print("| tracker | ms / control step (1 process) | × real time | steps/s, 2 processes (total) |")
    print("|---|---|---|---|")
    ctx = mp.get_context("spawn")
    for name in names:
        one = _run(name, policy, args.steps)
        with ctx.Pool(2) as pool:
            per_step = pool.map(_worker, [(name, policy, args.steps)] * 2)
        total = sum(1.0 / t for t in per_step)  # timed loops only, start-up excluded
        print(f"| {name} | {one * 1e3:.3f} | {0.02 / one:.0f}× | {total:.0f} |")


if __name__ == "__main__":
    main()
