"""How close can a walk that obeys the trajectory codes come to its target path? The codes carry
heading changes only (paper §3.2: 5 FPS, 6° bins); the speed is not coded. This decodes each test
walk's own codes back into a path and scores it as ``uniact eval generation`` scores a generated
walk (root RMSE over the first ``--seconds`` s, 2-D):

* ``codes, mean speed``: the codes walked at the training walks' mean speed, what a generator that
  follows every code perfectly can do at best without knowing the speed;
* ``codes, true speed``: the same codes with each step's true length (the 6° bins' own error);
* ``speed codes``: the codes of the tokenizer in ``--speed-codes`` (heading and a speed bin per
  step), walked at each bin's speed: what a generator trained on those codes can do at best;
* ``straight at mean speed``: no turn at all, for scale.

    .venv/bin/python bench/bench_trajectory_codes.py --data data/ua-net-mini-demo --data data/ua-net-mini-walks-full-s9 \
        [--speed-codes models/tokenizers/trajectory-speed]

Prints one markdown row per dataset (mean ± 95 % bootstrap interval over its test walks).
"""

from __future__ import annotations

import argparse

import numpy as np

from uniact_core.dataset import Dataset
from uniact_core.evaluation import metrics


def step_lengths(path: np.ndarray) -> np.ndarray:
    return np.linalg.norm(np.diff(path, axis=0), axis=1)


def main() -> None:
    from uniact_trajectory.tokenizer import TOKEN_FPS, Trajectory

    from uniact_core.plugins import get_registry

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", action="append", required=True)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--speed-codes", default="models/tokenizers/trajectory-speed", help="a speed-coding tokenizer directory")
    args = parser.parse_args()
    tokenizer = get_registry().modalities["trajectory"].tokenizer
    speed = tokenizer.at(args.speed_codes)

    print(f"| walks | n | codes, mean speed | codes, true speed | speed codes ({speed.speed_bins} bins) | straight at mean speed |")
    print("|---|---:|---:|---:|---:|---:|")
    for data in args.data:
        dataset = Dataset(data)
        train = [tokenizer.dataset_inputs(dataset, r) for r in dataset.select("trajectory", "train")]
        mean_step = float(np.mean(np.concatenate([step_lengths(t[0].positions) for t in train if t]))) * train[0][0].fps / TOKEN_FPS
        rows: dict[str, list[float]] = {k: [] for k in ("mean", "true", "bins", "straight")}
        for record in dataset.select("trajectory", "test"):
            (trajectory,) = tokenizer.dataset_inputs(dataset, record)
            n = int(args.seconds * trajectory.fps)
            cut = Trajectory(trajectory.positions[:n], trajectory.fps, trajectory.heading)
            codes = tokenizer.encode(cut)
            target = cut.positions[:: max(1, round(cut.fps / TOKEN_FPS))][: len(codes) + 1]
            true = step_lengths(target)[: len(codes)]
            heading = cut.heading if cut.heading is not None else 0.0
            start = tuple(target[0])
            paths = {"mean": tokenizer.decode(codes, mean_step, start, heading).positions,
                     "true": tokenizer.decode(codes, true, start, heading).positions,
                     "bins": speed.decode(speed.encode(cut), mean_step, start, heading).positions,
                     "straight": tokenizer.decode(0 * codes, mean_step, start, heading).positions}  # fmt: skip
            for key, path in paths.items():
                k = min(len(path), len(target))
                rows[key].append(metrics.root_rmse(path[:k], target[:k]))
        cells = []
        for key in ("mean", "true", "bins", "straight"):
            rep = metrics.bootstrap_mean(rows[key], seed=0)
            cells.append(f"{rep.mean:.2f} ± {rep.interval:.2f} m")
        print(f"| {data} | {len(rows['mean'])} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
