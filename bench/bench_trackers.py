"""Time per 50 Hz control step (sim + observation + policy) for the trackers, one core, and
steps/s with 2 processes. Prints a markdown table. Beside wall time, the process's CPU time per
step (what a busy machine inflates least) and the policy's share: the step minus `pd`'s, whose
step is the sim and the fall rule alone.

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
    start, cpu = time.perf_counter(), time.process_time()
    for t in range(steps):
        if tracker.step(ref.dof_pos[t], vel[t]).fell:
            tracker.reset(ref.dof_pos[t])
    return (time.perf_counter() - start) / steps, (time.process_time() - cpu) / steps


def _worker(args):
    return _run(*args)[0]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--policy", default=None)
    args = parser.parse_args()
    from uniact_beyondmimic.trackers import default_student_path

    from uniact_core.plugins import get_registry

    names = ["pd", "holosoma-wbt", "holosoma-loco"] + [n for n in ("twist2",) if n in get_registry().trackers]
    policy = args.policy or (str(default_student_path()) if default_student_path().is_file() else None)
    if policy:
        names.append("beyondmimic")
    print("| tracker | ms / control step (1 process) | CPU ms / step | policy share, CPU ms | × real time | steps/s, 2 processes (total) |")
    print("|---|---|---|---|---|---|")
    ctx = mp.get_context("spawn")
    base = None
    for name in names:
        one, cpu = _run(name, policy, args.steps)
        base = cpu if name == "pd" else base
        with ctx.Pool(2) as pool:
            per_step = pool.map(_worker, [(name, policy, args.steps)] * 2)
        total = sum(1.0 / t for t in per_step)  # timed loops only, start-up excluded
        share = "–" if base is None or name == "pd" else f"{(cpu - base) * 1e3:.3f}"
        print(f"| {name} | {one * 1e3:.3f} | {cpu * 1e3:.3f} | {share} | {0.02 / one:.0f}× | {total:.0f} |")


if __name__ == "__main__":
    main()
