"""How far foot odometry — the kinematic judge of trajectory following — is from the truth on the
ground-truth walks themselves: the root path their stance feet imply (upright pelvis, as
``uniact eval generation`` scores a generated walk; then with the captured pelvis roll and pitch)
against the captured root path, and how far the lower foot slides while it is the stance foot:

    .venv/bin/python bench/bench_odometry_judge.py --data data/real-traj --data data/ua-net-mini-walks-full-s9

A judge that puts the ground truth 1 m off cannot tell a 0.5 m walk from a 1 m one (docs/MODELS.md).
"""

from __future__ import annotations

import argparse

import numpy as np
from uniact_trajectory.real_pairs import path_length

from uniact_core.dataset import Dataset
from uniact_core.evaluation import metrics
from uniact_core.evaluation.generation import odometry_path, test_cases
from uniact_core.g1_model import FOOT_SITES
from uniact_core.kinematics import G1Kinematics
from uniact_core.odometry import kinematic_root, lower_foot
from uniact_core.plugins import get_registry
from uniact_core.rotations import quat_conj, quat_mul, quat_to_mat, yaw_of, yaw_quat


def walk_row(kin: G1Kinematics, clip, case) -> dict[str, float]:
    n = min(clip.num_frames, len(case.target_path))
    dof, root_pos, root_quat, target = clip.dof_pos[:n], clip.root_pos[:n], clip.root_quat[:n], case.target_path[:n]
    tilt = quat_mul(quat_conj(yaw_quat(yaw_of(root_quat))), root_quat)  # roll and pitch, no yaw
    tilted, _ = kinematic_root(dof, start_xy=target[0], start_yaw=case.start_yaw, tilt=tilt)
    world, _ = kin.forward(dof, root_pos=root_pos, root_quat=root_quat)
    planted = lower_foot(world)
    foot = world[np.arange(n), planted, :2]
    same = np.diff(planted) == 0
    return {
        "walked_m": path_length(root_pos[:, :2]),
        "upright_m": metrics.root_rmse(odometry_path(clip, case)[:n], target),
        "tilted_m": metrics.root_rmse(tilted[:, :2], target),
        "slip_m": float(np.linalg.norm(np.diff(foot, axis=0), axis=1)[same].sum()),
        "tilt_deg": float(np.degrees(np.arccos(np.clip(quat_to_mat(root_quat)[:, 2, 2], -1.0, 1.0))).mean()),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", action="append", required=True, help="a dataset with trajectory test walks (repeatable)")
    parser.add_argument("--clips", type=int, default=64)
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args()
    tokenizer = get_registry().modalities["trajectory"].tokenizer
    kin = G1Kinematics(body_names=FOOT_SITES)
    print("| walks | n | walked | odometry (upright, the evaluator's) | odometry with the captured roll/pitch | stance foot slides | pelvis tilt |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for data in args.data:
        dataset = Dataset(data)
        cases = test_cases(dataset, "trajectory", args.clips, args.seconds, 0, tokenizer)
        rows = [walk_row(kin, dataset.motion(c.record).resample(30.0), c) for c in cases]
        mean = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
        print(f"| `{data}` | {len(rows)} | {mean['walked_m']:.2f} m | {mean['upright_m']:.2f} m | {mean['tilted_m']:.2f} m | "
              f"{mean['slip_m']:.2f} m | {mean['tilt_deg']:.1f}° |")  # fmt: skip


if __name__ == "__main__":
    main()
