"""Root path following of the trackers on UA-Net-mini trajectory walks (the references keep their
root, so ``holosoma-loco`` walks it; the joint trackers ignore it). ``uniact bench trackers``
measures joints only; this measures where the pelvis went. Prints a markdown table.

    .venv/bin/python bench/bench_root_path.py --data data/ua-net-mini-demo [--clips 3] [--seconds 10]
        [--trackers pd,holosoma-wbt,holosoma-loco,beyondmimic] [--modality trajectory] [--split test]
        [--no-root] [--min-path 0]

``--no-root`` feeds the joints only (as ``uniact bench trackers`` and a streamed generator do):
``holosoma-loco`` then walks the odometry of the reference's feet; the path is still measured
against the reference's own root. ``--modality motion --split all`` on a real corpus (data/real-g1)
takes its imported clips (they keep the source's root); ``--min-path 0.5`` keeps only references
whose root travels at least 0.5 m in the measured window (the walks, not the dance in place).

Root path RMSE (m): the reference's planar root path anchored at the robot's start pose (same
start point, its start heading turned onto the robot's), against the robot's pelvis xy, over the
frames tracked before a fall. The clips are the benchmark's (same seeded pick of the test split).
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np


def main() -> None:
    from uniact_core.dataset.format import Dataset
    from uniact_core.evaluation.tracking.references import select_clips
    from uniact_core.motion import MotionClip
    from uniact_core.plugins import get_registry
    from uniact_core.sim.metrics import root_path_error

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/ua-net-mini-demo")
    parser.add_argument("--split", default="test")
    parser.add_argument("--clips", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--trackers", default="pd,holosoma-wbt,holosoma-loco,beyondmimic")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--modality", default="trajectory", help="clip category (modality) of the dataset")
    parser.add_argument("--no-root", action="store_true", help="feed the joints only")
    parser.add_argument("--min-path", type=float, default=0.0, help="skip references whose root travels less (m)")
    args = parser.parse_args()

    dataset = Dataset(args.data)
    split = None if args.split == "all" else args.split
    refs = []
    for record in select_clips(dataset, args.modality, split, len(dataset), args.seed):
        clip = dataset.motion(record).resample(50.0)
        if clip.root_pos is None or clip.root_quat is None:
            continue
        n = min(clip.num_frames, round(args.seconds * 50))
        ref = MotionClip(clip.dof_pos[:n], 50.0, root_pos=clip.root_pos[:n], root_quat=clip.root_quat[:n])
        if np.linalg.norm(np.diff(ref.root_pos[:, :2], axis=0), axis=1).sum() < args.min_path:
            continue
        label = record.id if args.modality == "trajectory" else f"{record.id} ({record.labels.get('source', '?')})"
        refs.append((label, ref))
        if len(refs) == args.clips:
            break
    print("| tracker | clip | path m | no fall | tracked s | root path RMSE m | final error m |")
    print("|---|---|---|---|---|---|---|")
    for name in [t.strip() for t in args.trackers.split(",") if t.strip()]:
        judge = get_registry().tracker(name)
        for clip_id, ref in refs:
            fed = MotionClip(ref.dof_pos, ref.fps) if args.no_root else ref
            result = judge.run(fed, seed=args.seed)
            rmse, final = root_path_error(result.root_pos, result.root_quat, ref.root_pos, ref.root_quat)
            length = float(np.linalg.norm(np.diff(ref.root_pos[:, :2], axis=0), axis=1).sum())
            print(f"| {name} | {clip_id} | {length:.2f} | {'yes' if not result.fell else 'no'} | "
                  f"{len(result.root_pos) / 50:.1f} | {rmse:.2f} | {final:.2f} |", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
