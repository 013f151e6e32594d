"""Real motion formats: BeyondMimic/mjlab, holosoma, Unitree LAFAN CSV, generic; export to BeyondMimic."""

import json
from pathlib import Path

import numpy as np
import pytest

from uniact_core.dataset.format import Dataset
from uniact_core.dataset.formats import (
    beyondmimic_arrays,
    export_beyondmimic,
    import_motion,
    read_beyondmimic,
    resample,
)
from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.rotations import yaw_quat

SPEC = g1()
NAMES = SPEC.joint_names


def knotted_clip(fps: float, seconds: float, seed: int = 0, knot: float = 0.1) -> MotionClip:
    """Random joint configs within limits and a turning root path, piecewise linear in time with
    knots every ``knot`` s (a multiple of both 1/30 and 1/50 s): linear resampling 30 ↔ 50 fps is
    then exact, so round trips can be compared to float tolerance."""
    rng = np.random.default_rng(seed)
    n_knots = round(seconds / knot) + 1
    lo, hi = SPEC.lower + 0.1, SPEC.upper - 0.1
    mid = (lo + hi) / 2
    knots_q = mid + (rng.uniform(lo, hi, (n_knots, 29)) - mid) * 0.5
    knot_t = np.arange(n_knots) * knot
    t = np.arange(round(seconds * fps) + 1) / fps
    dof = np.stack([np.interp(t, knot_t, knots_q[:, j]) for j in range(29)], axis=1)
    knot_root = np.cumsum(rng.uniform(-0.05, 0.1, (n_knots, 3)), axis=0) * [1, 1, 0.1] + [0, 0, 0.78]
    root = np.stack([np.interp(t, knot_t, knot_root[:, k]) for k in range(3)], axis=1)
    knot_yaw = np.cumsum(rng.uniform(-0.3, 0.3, n_knots))
    return MotionClip(dof, fps, root_pos=root, root_quat=yaw_quat(np.interp(t, knot_t, knot_yaw)))


def random_clip(fps: float, frames: int, seed: int = 1) -> MotionClip:
    rng = np.random.default_rng(seed)
    dof = rng.uniform(SPEC.lower, SPEC.upper, (frames, 29))
    t = np.arange(frames) / fps
    root = np.stack([0.3 * t, 0.1 * np.sin(t), 0.75 + 0.02 * np.cos(3 * t)], axis=1)
    quat = rng.normal(size=(frames, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return MotionClip(dof, fps, root_pos=root, root_quat=quat)


def same_rotation(a, b, atol=1e-5):
    return np.allclose(np.abs(np.sum(np.asarray(a) * np.asarray(b), axis=-1)), 1.0, atol=atol)


# -- BeyondMimic ---------------------------------------------------------------------------------


def test_beyondmimic_import_export_import_round_trip(tmp_path):
    source = knotted_clip(50.0, 2.0)  # 101 frames
    original = tmp_path / "orig.npz"
    export_beyondmimic(source, original, fps=50.0)  # no resampling: a BeyondMimic file from FK

    first = import_motion(original, "beyondmimic")
    assert first.fps == 30.0 and first.num_frames == 61
    assert first.meta["source_fps"] == 50.0 and first.meta["format"] == "beyondmimic"
    # 30 fps frames at t = k/30 equal the source at those times (exact for a knotted clip).
    t = np.arange(first.num_frames) / 30.0
    expected = np.stack([np.interp(t, np.arange(101) / 50, source.dof_pos[:, j]) for j in range(29)], axis=1)
    np.testing.assert_allclose(first.dof_pos, expected, atol=1e-5)

    exported = tmp_path / "out.npz"
    export_beyondmimic(first, exported)
    second = read_beyondmimic(exported)
    np.testing.assert_allclose(second.dof_pos, first.dof_pos, atol=1e-5)
    np.testing.assert_allclose(second.root_pos, first.root_pos, atol=1e-5)
    assert same_rotation(second.root_quat, first.root_quat)
    assert second.num_frames == first.num_frames and second.fps == 30.0

    # The exported file matches the original one frame by frame (body state included).
    with np.load(original) as a, np.load(exported) as b:
        n = min(len(a["joint_pos"]), len(b["joint_pos"]))
        assert int(b["fps"][0]) == 50 and b["fps"].shape == (1,)
        for key in ("joint_pos", "body_pos_w"):
            np.testing.assert_allclose(b[key][:n], a[key][:n], atol=1e-4, err_msg=key)
        assert same_rotation(b["body_quat_w"][:n], a["body_quat_w"][:n], atol=1e-4)
        assert list(b["joint_names"]) == list(NAMES) and b["body_names"][0] == "pelvis"


def test_beyondmimic_file_has_full_body_state_and_consistent_velocities(tmp_path):
    t = np.arange(100) / 50.0
    dof = np.tile(SPEC.default_pos, (100, 1))
    knee = SPEC.index("left_knee_joint")
    dof[:, knee] += 0.3 * np.sin(2 * np.pi * t)
    clip = MotionClip(dof, 50.0, root_pos=np.stack([0.5 * t, 0 * t, 0.78 + 0 * t], 1), root_quat=yaw_quat(0.8 * t))
    arrays = beyondmimic_arrays(clip)
    n, b = 100, len(SPEC.body_names)
    assert arrays["joint_pos"].shape == arrays["joint_vel"].shape == (n, 29)
    for key in ("body_pos_w", "body_lin_vel_w", "body_ang_vel_w"):
        assert arrays[key].shape == (n, b, 3), key
    assert arrays["body_quat_w"].shape == (n, b, 4)
    np.testing.assert_allclose(arrays["body_ang_vel_w"][:, 0], np.tile([0, 0, 0.8], (n, 1)), atol=1e-4)
    np.testing.assert_allclose(arrays["body_lin_vel_w"][:, 0], np.tile([0.5, 0, 0], (n, 1)), atol=1e-4)
    np.testing.assert_allclose(arrays["joint_vel"][1:-1, knee], (0.6 * np.pi * np.cos(2 * np.pi * t))[1:-1], atol=0.02)


def test_rootless_clip_exports_on_the_floor():
    from uniact_core.kinematics import G1Kinematics

    clip = MotionClip(np.tile(SPEC.default_pos, (30, 1)), 30.0)
    arrays = beyondmimic_arrays(clip)
    assert arrays["joint_pos"].shape[0] == 50
    height = G1Kinematics().ground_root(SPEC.default_pos[None])[0][0, 2]
    np.testing.assert_allclose(arrays["body_pos_w"][:, 0, 2], height, atol=1e-5)
    np.testing.assert_allclose(arrays["body_quat_w"][:, 0], np.tile([1, 0, 0, 0], (50, 1)), atol=1e-6)


def test_beyondmimic_joint_names_reorder_and_pelvis_by_name(tmp_path):
    clip = random_clip(50.0, 20)
    arrays = beyondmimic_arrays(clip, fps=50.0)
    perm = np.random.default_rng(3).permutation(29)
    arrays["joint_pos"] = arrays["joint_pos"][:, perm]
    arrays["joint_names"] = np.array([NAMES[i].removesuffix("_joint") for i in perm])
    bodies = np.roll(np.arange(arrays["body_pos_w"].shape[1]), 1)
    for key in ("body_pos_w", "body_quat_w"):
        arrays[key] = arrays[key][:, bodies]
    arrays["body_names"] = arrays["body_names"][bodies]
    np.savez(tmp_path / "isaac.npz", **arrays)
    back = read_beyondmimic(tmp_path / "isaac.npz")
    ref = resample(clip, 30.0)
    np.testing.assert_allclose(back.dof_pos, ref.dof_pos, atol=1e-5)
    np.testing.assert_allclose(back.root_pos, ref.root_pos, atol=1e-5)


ISAACLAB_JOINTS = (  # Isaac Lab's G1 articulation order, as published with BeyondMimic-style policies
    "left_hip_pitch_joint", "right_hip_pitch_joint", "waist_yaw_joint", "left_hip_roll_joint", "right_hip_roll_joint",
    "waist_roll_joint", "left_hip_yaw_joint", "right_hip_yaw_joint", "waist_pitch_joint", "left_knee_joint",
    "right_knee_joint", "left_shoulder_pitch_joint", "right_shoulder_pitch_joint", "left_ankle_pitch_joint",
    "right_ankle_pitch_joint", "left_shoulder_roll_joint", "right_shoulder_roll_joint", "left_ankle_roll_joint",
    "right_ankle_roll_joint", "left_shoulder_yaw_joint", "right_shoulder_yaw_joint", "left_elbow_joint",
    "right_elbow_joint", "left_wrist_roll_joint", "right_wrist_roll_joint", "left_wrist_pitch_joint",
    "right_wrist_pitch_joint", "left_wrist_yaw_joint", "right_wrist_yaw_joint",
)  # fmt: skip


def test_breadth_first_order_is_isaac_labs():
    assert SPEC.breadth_first_joints == ISAACLAB_JOINTS
    bodies = SPEC.breadth_first_bodies
    assert bodies[:4] == ("pelvis", "left_hip_pitch_link", "right_hip_pitch_link", "waist_yaw_link")
    assert bodies[9] == "torso_link" and sorted(bodies) == sorted(SPEC.body_names)


def test_isaaclab_ordered_files_without_names(tmp_path):
    """Isaac Lab tools write joint_pos in the articulation order and no joint_names: read with
    joint_order="isaaclab"; read as G1 order the limits check refuses it and names the option."""
    clip = knotted_clip(50.0, 2.0)
    arrays = beyondmimic_arrays(clip, fps=50.0, joint_order="isaaclab")
    assert tuple(arrays["joint_names"]) == ISAACLAB_JOINTS and arrays["body_names"][9] == "torso_link"
    k = list(ISAACLAB_JOINTS).index("left_knee_joint")
    np.testing.assert_allclose(arrays["joint_pos"][:, k], resample(clip, 50.0).dof_pos[:, SPEC.index("left_knee_joint")], atol=1e-6)
    np.savez(tmp_path / "named.npz", **arrays)  # with names: read right whatever the option
    np.testing.assert_allclose(read_beyondmimic(tmp_path / "named.npz").dof_pos, resample(clip, 30.0).dof_pos, atol=1e-5)
    del arrays["joint_names"], arrays["body_names"]
    np.savez(tmp_path / "bare.npz", **arrays)
    back = import_motion(tmp_path / "bare.npz", "beyondmimic", joint_order="isaaclab")
    np.testing.assert_allclose(back.dof_pos, resample(clip, 30.0).dof_pos, atol=1e-5)
    np.testing.assert_allclose(back.root_pos, resample(clip, 30.0).root_pos, atol=1e-5)
    with pytest.raises(UniactInputError, match="try --joint-order isaaclab"):
        import_motion(tmp_path / "bare.npz", "beyondmimic")  # columns land on joints with other limits
    with pytest.raises(UniactInputError, match="applies to --format beyondmimic"):
        import_motion(tmp_path / "bare.npz", "holosoma", joint_order="isaaclab")
    with pytest.raises(UniactInputError, match="unknown joint order 'mujoco'"):
        import_motion(tmp_path / "bare.npz", "beyondmimic", joint_order="mujoco")


# -- holosoma and LAFAN --------------------------------------------------------------------------


def test_holosoma_importer(tmp_path):
    clip = random_clip(30.0, 40)
    perm = np.random.default_rng(5).permutation(29)
    qpos = np.concatenate([clip.root_pos, clip.root_quat, clip.dof_pos[:, perm]], axis=1)
    np.savez(tmp_path / "h.npz", joint_pos=qpos, joint_names=np.array([NAMES[i] for i in perm]), fps=np.array(30))
    back = import_motion(tmp_path / "h.npz", "holosoma")
    np.testing.assert_allclose(back.dof_pos, clip.dof_pos, atol=1e-6)
    np.testing.assert_allclose(back.root_pos, clip.root_pos, atol=1e-6)
    np.testing.assert_allclose(back.root_quat, clip.root_quat, atol=1e-6)


def write_lafan(path, clip: MotionClip) -> None:
    xyzw = clip.root_quat[:, [1, 2, 3, 0]]
    np.savetxt(path, np.concatenate([clip.root_pos, xyzw, clip.dof_pos], axis=1), delimiter=",", fmt="%.7f")


def test_lafan_csv_converts_xyzw_to_wxyz(tmp_path):
    clip = random_clip(30.0, 45)
    write_lafan(tmp_path / "walk1_subject1.csv", clip)
    back = import_motion(tmp_path / "walk1_subject1.csv", "lafan-csv")
    assert back.fps == 30.0 and back.num_frames == 45
    np.testing.assert_allclose(back.dof_pos, clip.dof_pos, atol=1e-6)
    np.testing.assert_allclose(back.root_pos, clip.root_pos, atol=1e-6)
    np.testing.assert_allclose(back.root_quat, clip.root_quat, atol=1e-6)  # wxyz again
    # a 90° yaw written as xyzw (0, 0, s, c) reads as wxyz (c, 0, 0, s)
    turned = MotionClip(clip.dof_pos[:2], 30.0, clip.root_pos[:2], yaw_quat([np.pi / 2] * 2))
    write_lafan(tmp_path / "turn.csv", turned)
    row = np.loadtxt(tmp_path / "turn.csv", delimiter=",")[0]
    np.testing.assert_allclose(row[3:7], [0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-6)
    np.testing.assert_allclose(import_motion(tmp_path / "turn.csv", "lafan-csv").root_quat[0],
                               [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-6)  # fmt: skip


@pytest.mark.parametrize("fps", [50.0, 120.0])
def test_resampling_to_30_fps_keeps_duration(tmp_path, fps):
    clip = random_clip(fps, int(fps * 2.4))
    write_lafan(tmp_path / "fast.csv", clip)
    back = import_motion(tmp_path / "fast.csv", "lafan-csv", fps=fps)
    assert back.fps == 30.0 and back.meta["source_fps"] == fps
    assert back.duration == pytest.approx(clip.duration, abs=1 / 30)
    assert back.num_frames == 72
    np.testing.assert_allclose(np.linalg.norm(back.root_quat, axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(back.root_pos[-1], clip.root_pos[-1], atol=1e-2)


# -- generic -------------------------------------------------------------------------------------


def test_generic_csv_with_header_and_fps_flag(tmp_path):
    clip = random_clip(60.0, 60)
    perm = np.random.default_rng(7).permutation(29)
    header = ["frame", *[NAMES[i].removesuffix("_joint") if i % 2 else NAMES[i] for i in perm],
              "root_x", "root_y", "root_z", "root_qw", "root_qx", "root_qy", "root_qz"]  # fmt: skip
    body = np.concatenate([np.arange(60)[:, None], clip.dof_pos[:, perm], clip.root_pos, clip.root_quat], axis=1)
    np.savetxt(tmp_path / "g.csv", body, delimiter=",", header=",".join(header), comments="", fmt="%.7f")
    with pytest.raises(UniactInputError, match="no fps"):
        import_motion(tmp_path / "g.csv", "generic")
    back = import_motion(tmp_path / "g.csv", "generic", fps=60.0)
    ref = resample(clip, 30.0)
    assert back.fps == 30.0 and back.num_frames == 30
    np.testing.assert_allclose(back.dof_pos, ref.dof_pos, atol=1e-5)
    np.testing.assert_allclose(back.root_pos, ref.root_pos, atol=1e-5)


def test_generic_fps_column_and_npz(tmp_path):
    clip = random_clip(30.0, 20)
    header = ["fps", *NAMES]
    body = np.concatenate([np.full((20, 1), 30.0), clip.dof_pos], axis=1)
    np.savetxt(tmp_path / "g.csv", body, delimiter=",", header=",".join(header), comments="", fmt="%.7f")
    back = import_motion(tmp_path / "g.csv", "generic")
    assert back.root_pos is None and back.root_quat is None
    np.testing.assert_allclose(back.dof_pos, clip.dof_pos, atol=1e-6)
    with pytest.raises(UniactInputError, match="--fps 50"):
        import_motion(tmp_path / "g.csv", "generic", fps=50.0)
    np.savez(tmp_path / "g.npz", fps=30.0, root_pos=clip.root_pos, **{n.removesuffix("_joint"): clip.dof_pos[:, i] for i, n in enumerate(NAMES)})
    back = import_motion(tmp_path / "g.npz", "generic")
    np.testing.assert_allclose(back.dof_pos, clip.dof_pos, atol=1e-6)
    np.testing.assert_allclose(back.root_pos, clip.root_pos, atol=1e-6)


# -- errors --------------------------------------------------------------------------------------


def test_missing_joint_is_named(tmp_path):
    clip = random_clip(30.0, 10)
    keep = [i for i, n in enumerate(NAMES) if n not in ("left_elbow_joint", "waist_roll_joint")]
    header = [NAMES[i] for i in keep]
    np.savetxt(tmp_path / "g.csv", clip.dof_pos[:, keep], delimiter=",", header=",".join(header), comments="")
    with pytest.raises(UniactInputError, match="missing G1 joint.*waist_roll_joint, left_elbow_joint"):
        import_motion(tmp_path / "g.csv", "generic", fps=30)
    qpos = np.concatenate([clip.root_pos, clip.root_quat, clip.dof_pos], axis=1)
    names = list(NAMES)
    names[18] = "left_elbow_pitch_joint"
    np.savez(tmp_path / "h.npz", joint_pos=qpos, joint_names=np.array(names), fps=30)
    with pytest.raises(UniactInputError, match="left_elbow_joint; unrecognised names: left_elbow_pitch_joint"):
        import_motion(tmp_path / "h.npz", "holosoma")


def test_nan_reports_frame_index(tmp_path):
    clip = random_clip(30.0, 12)
    write_lafan(tmp_path / "nan.csv", clip)
    lines = (tmp_path / "nan.csv").read_text().splitlines()
    cells = lines[7].split(",")
    cells[7 + 3] = "nan"  # left_knee_joint, frame 7
    lines[7] = ",".join(cells)
    (tmp_path / "nan.csv").write_text("\n".join(lines) + "\n")
    with pytest.raises(UniactInputError, match="frame 7 .left_knee_joint"):
        import_motion(tmp_path / "nan.csv", "lafan-csv")
    arrays = beyondmimic_arrays(clip, fps=30.0)
    arrays["body_pos_w"][4, 0, 1] = np.nan
    np.savez(tmp_path / "nan.npz", **arrays)
    with pytest.raises(UniactInputError, match="root position at frame 4"):
        import_motion(tmp_path / "nan.npz", "beyondmimic")


def test_degrees_are_detected_not_guessed(tmp_path):
    clip = random_clip(30.0, 30)
    qpos = np.concatenate([clip.root_pos, clip.root_quat, np.rad2deg(clip.dof_pos)], axis=1)
    np.savez(tmp_path / "deg.npz", joint_pos=qpos, joint_names=np.array(NAMES), fps=30)
    with pytest.raises(UniactInputError, match="look like degrees"):
        import_motion(tmp_path / "deg.npz", "holosoma")
    # small motions in degrees stay below 2π but far outside the limits: also refused
    small = np.tile(np.rad2deg(SPEC.default_pos) * 0 + 5.0, (10, 1))
    np.savez(tmp_path / "deg2.npz", joint_pos=np.concatenate([clip.root_pos[:10], clip.root_quat[:10], small], 1), fps=30)
    with pytest.raises(UniactInputError, match="far outside its limits"):
        import_motion(tmp_path / "deg2.npz", "holosoma")


def test_non_unit_quaternion_and_missing_fps(tmp_path):
    clip = random_clip(30.0, 15)
    quat = clip.root_quat.copy()
    quat[9] *= 1.5
    qpos = np.concatenate([clip.root_pos, quat, clip.dof_pos], axis=1)
    np.savez(tmp_path / "q.npz", joint_pos=qpos, fps=30)
    with pytest.raises(UniactInputError, match="root quaternion at frame 9 is not unit"):
        import_motion(tmp_path / "q.npz", "holosoma")
    np.savez(tmp_path / "nofps.npz", joint_pos=np.concatenate([clip.root_pos, clip.root_quat, clip.dof_pos], 1))
    with pytest.raises(UniactInputError, match="no fps in the file; pass --fps"):
        import_motion(tmp_path / "nofps.npz", "holosoma")
    assert import_motion(tmp_path / "nofps.npz", "holosoma", fps=30.0).num_frames == 15
    cm = np.concatenate([clip.root_pos * 100, clip.root_quat, clip.dof_pos], 1)
    np.savez(tmp_path / "cm.npz", joint_pos=cm, fps=30)
    with pytest.raises(UniactInputError, match="centimetres"):
        import_motion(tmp_path / "cm.npz", "holosoma")
    with pytest.raises(UniactInputError, match="header"):
        write_lafan(tmp_path / "x.csv", clip)
        import_motion(tmp_path / "x.csv", "generic", fps=30)


# -- CLI -----------------------------------------------------------------------------------------


def run_main(*args):
    from uniact_core.cli import main

    try:
        main(list(args))
    except SystemExit as exc:
        return exc.code
    return 0


def test_cli_import_export_round_trip(tmp_path, capsys):
    src = tmp_path / "src"
    src.mkdir()
    clips = {"walk_forward_01": random_clip(30.0, 40, 1), "turn_left": random_clip(30.0, 25, 2)}
    for name, clip in clips.items():
        write_lafan(src / f"{name}.csv", clip)
    assert run_main("data", "import", "--format", "lafan-csv", str(src), "--out", str(tmp_path / "ds")) == 0
    dataset = Dataset(tmp_path / "ds")
    assert sorted(t for c in dataset for t in c.texts) == ["turn left", "walk forward"]
    by_text = {c.texts[0]: c for c in dataset}
    np.testing.assert_allclose(dataset.motion(by_text["walk forward"]).dof_pos, clips["walk_forward_01"].dof_pos, atol=1e-6)

    assert run_main("data", "export", "--format", "beyondmimic", str(tmp_path / "ds"), "--out", str(tmp_path / "bm")) == 0
    manifest = json.loads((tmp_path / "bm" / "manifest.json").read_text())
    assert len(manifest["files"]) == 2
    assert run_main("data", "import", "--format", "beyondmimic", str(tmp_path / "bm"), "--out", str(tmp_path / "ds2")) == 0
    again = Dataset(tmp_path / "ds2")
    for record in again:
        exported = Path(record.labels["source"]).name
        assert record.texts == manifest["files"][exported]["texts"]  # texts survive via manifest.json
        first = dataset.motion(next(c for c in dataset if f"{c.id}.npz" == exported))
        second = again.motion(record)
        assert second.num_frames == first.num_frames
        # random frames: 30 → 50 → 30 fps interpolates between them, except on the shared 10 Hz grid
        np.testing.assert_allclose(second.dof_pos[::3][:-1], first.dof_pos[::3][:-1], atol=1e-5)
        np.testing.assert_allclose(second.root_pos[::3][:-1], first.root_pos[::3][:-1], atol=1e-5)
    # Isaac Lab order out, names stripped as csv_to_npz.py writes them, and back in
    assert run_main("data", "export", str(tmp_path / "ds"), "--out", str(tmp_path / "isaac"), "--joint-order", "isaaclab") == 0
    assert json.loads((tmp_path / "isaac" / "manifest.json").read_text())["joint_order"] == "isaaclab"
    for file in (tmp_path / "isaac").glob("*.npz"):
        with np.load(file) as data:
            np.savez(file, **{k: data[k] for k in data.files if k != "joint_names"})
    assert run_main("data", "import", "--format", "beyondmimic", str(tmp_path / "isaac"), "--out", str(tmp_path / "ds3"),
                    "--joint-order", "isaaclab") == 0  # fmt: skip
    for a, b in zip(sorted(again, key=lambda r: r.group), sorted(Dataset(tmp_path / "ds3"), key=lambda r: r.group)):
        np.testing.assert_allclose(Dataset(tmp_path / "ds3").motion(b).dof_pos, again.motion(a).dof_pos, atol=1e-6)
    capsys.readouterr()
    assert run_main("data", "import", "--format", "generic", str(src / "turn_left.csv"), "--out", str(tmp_path / "bad")) == 2
    assert "header" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()


def test_cli_exports_single_clip(tmp_path):
    clip = MotionClip(np.tile(SPEC.default_pos, (15, 1)), 30.0)
    clip.save(tmp_path / "ref.npz")
    assert run_main("data", "export", str(tmp_path / "ref.npz"), "--out", str(tmp_path / "bm")) == 0
    with np.load(tmp_path / "bm" / "ref.npz") as data:
        assert data["joint_pos"].shape == (25, 29) and int(data["fps"][0]) == 50
