"""TWIST2's own sim2sim, reproduced in our judge: the `twist2` tracker on TWIST2's ten example walks
(the committed asset), each with its root, at each physics rate; plus the whole step and the
policy's share of it on one core. Prints a markdown table (and writes JSON with --json-out).

    .venv/bin/python bench/bench_twist2_examples.py [--physics-hz 200,1000] [--json-out runs/twist2_examples.json]
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np


def run(physics_hz: float) -> list[dict]:
    from uniact_core.dataset.real.g1_clips import twist2_example_clips
    from uniact_core.plugins import get_registry
    from uniact_core.sim.g1 import SimConfig
    from uniact_core.sim.metrics import metrics, track_clip

    rows = []
    for clip in twist2_example_clips():
        judge = get_registry().tracker("twist2", SimConfig(physics_hz=physics_hz))
        policy_s = [0.0]
        act = judge.tracker.act

        def timed(obs, act=act, policy_s=policy_s):
            t = time.perf_counter()
            out = act(obs)
            policy_s[0] += time.perf_counter() - t
            return out

        judge.tracker.act = timed
        start = time.perf_counter()
        result, ref = track_clip(judge, clip, seed=0)
        wall = time.perf_counter() - start
        steps = len(result.dof_pos)
        rows.append({"clip": clip.meta["name"], "physics_hz": physics_hz, "seconds": round(ref.duration, 2),
                     "fell": bool(result.fell),
                     "fall_s": round((result.fall_step + 1) / ref.fps, 2) if result.fell else None,
                     "joint_error_rad": round(float(result.joint_error.mean()), 4),
                     "mpjpe_cm": round(float(metrics(result, ref)["mpjpe_cm"]), 2),
                     "step_ms": round(1000 * wall / steps, 3), "policy_ms": round(1000 * policy_s[0] / steps, 3)})  # fmt: skip
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--physics-hz", default="200,1000")
    parser.add_argument("--json-out")
    args = parser.parse_args()
    rows = [r for hz in args.physics_hz.split(",") for r in run(float(hz))]
    print("| clip | physics Hz | s | up | joint error rad | MPJPE cm | step ms | policy ms |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        up = "up" if not r["fell"] else f"falls {r['fall_s']} s"
        print(f"| {r['clip']} | {r['physics_hz']:g} | {r['seconds']} | {up} | {r['joint_error_rad']:.3f} | "
              f"{r['mpjpe_cm']:.2f} | {r['step_ms']:.2f} | {r['policy_ms']:.2f} |")
    for hz in sorted({r["physics_hz"] for r in rows}):
        mine = [r for r in rows if r["physics_hz"] == hz]
        print(f"\n{hz:g} Hz: up on {sum(not r['fell'] for r in mine)}/{len(mine)}, joint error "
              f"{np.mean([r['joint_error_rad'] for r in mine]):.3f} rad (range {min(r['joint_error_rad'] for r in mine):.3f}–"
              f"{max(r['joint_error_rad'] for r in mine):.3f}), policy {np.median([r['policy_ms'] for r in mine]):.2f} ms "
              f"of {np.median([r['step_ms'] for r in mine]):.2f} ms per step (medians)")
    if args.json_out:
        with open(args.json_out, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
