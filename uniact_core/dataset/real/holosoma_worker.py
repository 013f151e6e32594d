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


def robot_points(xml: str, mapping: dict[str, str]) -> dict[str, np.ndarray]:
    """Where the retargeter's own G1 model puts each mapped body at the zero pose, by human joint name."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return {name: data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)].copy() for name, body in mapping.items()}


#: The LAFAN1 upper-body keypoints holosoma maps to the G1, each after its parent (None: the hip
#: midpoint). The legs keep the one leg-length scale: at the G1's own segment lengths the feet land
#: narrower than its stance and the ankles roll to their limits (docs/DATASET.md).
LAFAN_UPPER_BODY = {
    "Spine1": None, "LeftArm": None, "RightArm": None,
    "LeftForeArm": "LeftArm", "RightForeArm": "RightArm", "LeftHand": "LeftForeArm", "RightHand": "RightForeArm",
}  # fmt: skip
#: In the LAFAN1 rest pose Spine1 lies 13.0° behind the line straight up from the hip joints (BVH
#: offsets in the Hips frame, x up and -y back: UpLeg (0.10, 1.86, ±10.55) cm, Spine (6.90, -2.60, 0),
#: Spine1 (12.59, 0, 0)); the G1's pelvis contour is straight above its hip-pitch joints.
LAFAN_SPINE_REST_BACK = float(np.arctan2(1.857840 + 2.603732, 6.901967 + 12.588099 - 0.103456))


def hip_midpoint(points: np.ndarray, joints: list[str]) -> np.ndarray:
    return (points[:, joints.index("LeftUpLeg")] + points[:, joints.index("RightUpLeg")]) / 2


def upright_spine(points: np.ndarray, joints: list[str], rest_back: float = LAFAN_SPINE_REST_BACK) -> np.ndarray:
    """Turn hip midpoint → Spine1 forward about the hip line by the skeleton's rest-pose angle, so a
    pelvis the human holds upright asks the G1 for an upright pelvis (frames × joints × 3, Z up)."""
    from scipy.spatial.transform import Rotation

    out = points.copy()
    mid = hip_midpoint(points, joints)
    left = points[:, joints.index("LeftUpLeg")] - points[:, joints.index("RightUpLeg")]
    # A positive turn about the left-pointing axis takes up towards forward (left × up).
    turn = Rotation.from_rotvec(left / np.linalg.norm(left, axis=1, keepdims=True) * rest_back)
    out[:, joints.index("Spine1")] = mid + turn.apply(points[:, joints.index("Spine1")] - mid)
    return out


def match_segments(points: np.ndarray, joints: list[str], robot: dict[str, np.ndarray], scale: float,
                   parents: dict[str, str | None] = LAFAN_UPPER_BODY) -> np.ndarray:  # fmt: skip
    """Give each segment in ``parents`` the G1's length (divided by ``scale``, which the retargeter
    multiplies in afterwards) and keep the human's directions. One global scale leaves the human's
    proportions, and the interaction-mesh fit absorbs a torso shorter than the G1's by folding the
    pelvis back against the waist: the waist then sits at its limit (docs/DATASET.md)."""
    out = points.copy()
    mid, robot_mid = hip_midpoint(points, joints), (robot["LeftUpLeg"] + robot["RightUpLeg"]) / 2
    for name, parent in parents.items():  # parents come first
        start = mid if parent is None else points[:, joints.index(parent)]
        placed = mid if parent is None else out[:, joints.index(parent)]
        length = np.linalg.norm(robot[name] - (robot_mid if parent is None else robot[parent])) / scale
        v = points[:, joints.index(name)] - start
        out[:, joints.index(name)] = placed + v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-9) * length
    return out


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
            robot = robot_points(constants.ROBOT_URDF_FILE.replace(".urdf", ".xml"), constants.JOINTS_MAPPING)
            # Everything scales by leg length (end sites of the head vary between skeletons, legs do
            # not); the upper body's segments then take the G1's lengths. This replaces holosoma's
            # fixed 6 cm drop of Spine1, which with one scale left the waist pinned at its limit.
            leg = ("LeftUpLeg", "LeftLeg", "LeftFoot")
            scale = leg_length(robot, *leg) / leg_length(frame0, *leg)
            human = match_segments(upright_spine(human, joints), joints, robot, scale)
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
