"""Where a generator's walks go wrong: pace or shape? For each test walk (first 10 s), one
generated walk (seed 0) scored by foot odometry as ``uniact eval generation`` does, then the same
path re-timed along the target's arc length (the pace made right, the shape kept):

    .venv/bin/python bench/bench_trajectory_shape.py --model models/generator --data data/ua-net-mini-walks-full-s9 [--temperature 0.3]

Prints one line per walk and the means: root error, re-timed root error, path lengths (generated /
target), net turns (generated / target) and the turn correlation (docs/MODELS.md, "Generator v5").
"""

from __future__ import annotations

import argparse

import numpy as np

from uniact_core.dataset import Dataset
from uniact_core.evaluation import metrics
from uniact_core.evaluation.generation import generate_for, odometry_path, test_cases
from uniact_core.generator.model import MotionGenerator


def arc_length(path: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="models/generator")
    parser.add_argument("--data", default="data/ua-net-mini-walks-full-s9")
    parser.add_argument("--clips", type=int, default=64)
    parser.add_argument("--temperature", type=float, help="sampling temperature (default: the evaluator's, 0.8); 0 is greedy")
    args = parser.parse_args()
    generator = MotionGenerator.load(args.model)
    dataset = Dataset(args.data)
    cases = test_cases(dataset, "trajectory", args.clips, 10.0, 0, generator.vocab.tokenizer("trajectory"))
    rows = []
    for case in cases:
        made = odometry_path(generate_for(generator, "trajectory", case, dataset, 0, 10.0, args.temperature), case)
        n = min(len(made), len(case.target_path))
        made, target = made[:n], case.target_path[:n]
        made_arc, target_arc = arc_length(made), arc_length(target)
        at = np.minimum(target_arc, made_arc[-1])
        retimed = np.stack([np.interp(at, made_arc, made[:, k]) for k in range(2)], axis=1)
        turns = [np.degrees(metrics.net_heading_change(p, 30.0)) for p in (made, target)]
        rows.append((metrics.root_rmse(made, target), metrics.root_rmse(retimed, target), made_arc[-1], target_arc[-1], *turns))
        error, retimed_error, made_length, target_length, made_turn, target_turn = rows[-1]
        print(f"root error {error:.2f} m, re-timed {retimed_error:.2f} m, length {made_length:.1f} / {target_length:.1f} m, "
              f"turn {made_turn:4.0f} / {target_turn:4.0f}°", flush=True)  # fmt: skip
    r = np.array(rows)
    print(f"mean: root error {r[:, 0].mean():.2f} m, re-timed {r[:, 1].mean():.2f} m, "
          f"length {r[:, 2].mean():.1f} / {r[:, 3].mean():.1f} m; turn r {np.corrcoef(r[:, 4], r[:, 5])[0, 1]:.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
