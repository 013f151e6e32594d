"""Retarget one piece of human motion to the G1 with holosoma-retargeting's interaction-mesh IK.

Run by ``uniact data real`` with the Python of its own virtual environment (mujoco 3.3.7:
with mujoco 4.x the retargeter silently returns zero joint angles), never imported by the core:

    python holosoma_worker.py --package DIR --kind bvh|smplh|mocap --input FILE \
        --start S --stop E --out OUT.npz

Writes ``qpos`` (frames × 36: root xyz, root quat wxyz, 29 joints in the retargeter's order)
and ``joint_names``; ``start``/``stop`` are frames at 30 fps.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

# BVH joint names of the LAFAN1 skeleton as bvhtools reads them → holosoma's LAFAN names.
BVH_NAMES = {"LeftToe": "LeftToeBase", "RightToe": "RightToeBase"}
CM = 0.01
MOCAP_DOWNSAMPLE = 4  # the climbing captures are 120 Hz; holosoma reads every 4th frame


def bvh_positions(path: Path, joints: list[str], start: int, stop: int) -> np.ndarray:
    """World joint positions (frames, joints, 3) in metres, Z up, right-handed."""
    from bvhTools.bvhIO import readBvh

    bvh = readBvh(str(path))
    stop = min(stop, bvh.motion.numFrames)
    out = np.empty((stop - start, len(joints), 3))
    for row, frame in enumerate(range(start, stop)):
        fk = {BVH_NAMES.get(name, name): pose[1] for name, pose in bvh.getFKAtFrame(frame).items()}
        out[row] = [fk[name] for name in joints]
    out *= CM
    # BVH is Y up and right-handed: a rotation of +90° about x makes it Z up. holosoma's own
    # LAFAN loader swaps y and z instead, which is a mirror (the left foot would come out right).
    return np.stack([out[..., 0], -out[..., 2], out[..., 1]], axis=-1)


def leg_length(points: dict[str, np.ndarray], hip: str, knee: str, ankle: str) -> float:
    return float(np.linalg.norm(points[knee] - points[hip]) + np.linalg.norm(points[ankle] - points[knee]))


def robot_leg_length(xml: str) -> float:
    """Hip → knee → ankle of the retargeter's own G1 model at the zero pose (the bodies LAFAN maps to)."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    names = ("left_hip_pitch_link", "left_knee_link", "left_ankle_intermediate_1_link")
    points = {name: data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)].copy() for name in names}
    return leg_length(points, *names)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--package", required=True, type=Path, help="the installed holosoma_retargeting directory")
    parser.add_argument("--kind", required=True, choices=("bvh", "smplh", "mocap"))
    parser.add_argument("--input", required=True, type=Path)
    parser.add_argument("--start", type=int, default=0)
    parser.add_argument("--stop", type=int, default=10**9)
    parser.add_argument("--warmup", type=int, default=15, help="frames retargeted before start, then dropped")
    parser.add_argument("--out", required=True, type=Path)
    args = parser.parse_args()
    # The IK starts from the zero pose and needs a few frames to converge: begin earlier, keep [start, stop).
    first = max(0, args.start - args.warmup)
    source = args.input.resolve()
    out = args.out.resolve()

    # The retargeter opens its models by paths relative to its package directory.
    os.chdir(args.package)
    sys.path.insert(0, str(args.package.parent))
    from holosoma_retargeting.config_types.data_type import MotionDataConfig
    from holosoma_retargeting.config_types.retargeting import RetargetingConfig
    from holosoma_retargeting.examples import robot_retarget as rr

    fmt = {"bvh": "lafan", "smplh": "smplh", "mocap": "mocap"}[args.kind]
    original_loader = rr.load_motion_data

    def load_piece(task_type, data_format, data_path, task_name, constants, motion_data_config):
        if args.kind == "bvh":
            joints = list(constants.DEMO_JOINTS)
            human = bvh_positions(source, joints, first, args.stop)
            frame0 = {name: human[0, i] for i, name in enumerate(joints)}
            # Scale by leg length: end sites of the head vary between skeletons, legs do not.
            scale = robot_leg_length(constants.ROBOT_URDF_FILE.replace(".urdf", ".xml")) / leg_length(
                frame0, "LeftUpLeg", "LeftLeg", "LeftFoot"
            )
            human[:, joints.index("Spine1"), 2] -= 0.06  # holosoma's LAFAN spine offset
            object_poses = np.tile(np.array([[1.0, 0, 0, 0, 0, 0, 0]]), (len(human), 1))
            return human, object_poses, scale
        human, object_poses, scale = original_loader(
            task_type, data_format, data_path, task_name, constants, motion_data_config
        )
        return human[first : args.stop], object_poses[first : args.stop], scale

    rr.load_motion_data = load_piece
    with tempfile.TemporaryDirectory() as tmp:
        data_path, task_name = source.parent, source.stem
        cfg = RetargetingConfig(
            task_type="robot_only",
            data_format=fmt,
            task_name=task_name,
            data_path=data_path,
            save_dir=Path(tmp),
            motion_data_config=MotionDataConfig(data_format=fmt, robot_type="g1"),
        )
        rr.main(cfg)
        result = np.load(Path(tmp) / f"{task_name}.npz", allow_pickle=False)
        import mujoco

        model = mujoco.MjModel.from_xml_path(cfg.robot_config.ROBOT_URDF_FILE.replace(".urdf", ".xml"))
        names = [model.joint(i).name for i in range(model.njnt) if model.jnt_type[i] != mujoco.mjtJoint.mjJNT_FREE]
        partial = out.with_suffix(".partial.npz")
        np.savez(partial, qpos=result["qpos"][args.start - first :], joint_names=np.array(names))
        os.replace(partial, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
