"""The cost of `--isolate`: one control step's round trip to a controller in its own process
(observation copies out, PD targets back) against the same controller called in-process, on one
core. Prints per-step microseconds (median of 5 repeats) for each tracker named.

    .venv/bin/python bench/bench_isolation.py [--trackers pd,twist2] [--steps 2000]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np


def per_step_us(judge, steps: int) -> float:
    """Seconds per judged control step (sim + fall rule + controller) on a standing reference."""
    from uniact_core.robot import g1

    q = np.asarray(g1().default_pos, dtype=np.float64)
    judge.reset(q, seed=0)
    start = time.perf_counter()
    for _ in range(steps):
        if judge.step(q).fell:
            judge.reset(q, seed=0)
    return 1e6 * (time.perf_counter() - start) / steps


def main() -> None:
    from uniact_core.plugins import get_registry

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trackers", default="pd,twist2")
    parser.add_argument("--steps", type=int, default=2000)
    args = parser.parse_args()
    registry = get_registry()
    print("| tracker | in-process µs/step | isolated µs/step | overhead µs/step | overhead % |")
    print("|---|---|---|---|---|")
    for name in args.trackers.split(","):
        inside, outside = registry.tracker(name), registry.tracker(name, isolate=True)
        a, b = [], []
        for _ in range(5):  # interleaved, so a busy core slows both alike
            a.append(per_step_us(inside, args.steps))
            b.append(per_step_us(outside, args.steps))
        outside.tracker.close()
        ia, ib = statistics.median(a), statistics.median(b)
        print(f"| {name} | {ia:.0f} | {ib:.0f} | {ib - ia:.0f} | {100 * (ib - ia) / ia:.0f} |")


if __name__ == "__main__":
    main()
