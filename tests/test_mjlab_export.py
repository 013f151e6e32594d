"""The mjlab scale-out path (issue 31, deliverable 5): a UniAct dataset exported as mjlab motion
files, and the ONNX mjlab exports loaded back. mjlab itself is not needed: the export writes plain
npz, and the ONNX is built here with mjlab's inputs, outputs and metadata layout."""

from __future__ import annotations

import importlib.util
import json

import numpy as np
import pytest

from uniact_core.dataset.format import Sample, write_dataset
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def _walk(seconds: float = 2.0, fps: float = 30.0, yaw_rate: float = 0.4, speed: float = 0.3) -> MotionClip:
    """A clip with a root: default pose, walking forward while turning."""
    t = np.arange(round(seconds * fps)) / fps
    q = np.tile(g1().default_pos, (len(t), 1))
    q[:, g1().index("left_elbow_joint")] += 0.3 * np.sin(2 * np.pi * t)
    root = np.stack([speed * t, 0.1 * t, np.full_like(t, 0.78)], axis=1)
    yaw = yaw_rate * t
    quat = np.stack([np.cos(yaw / 2), 0 * t, 0 * t, np.sin(yaw / 2)], axis=1)
    return MotionClip(q.astype(np.float32), fps, root_pos=root, root_quat=quat)


def _moved(joint: str, angle: float = 0.6, frames: int = 30) -> MotionClip:
    """Default pose with ``joint`` alone moved by ``angle``; no root."""
    q = np.tile(g1().default_pos, (frames, 1))
    q[:, g1().index(joint)] += angle
    return MotionClip(q.astype(np.float32), 30.0)


@pytest.fixture
def tiny(tmp_path):
    samples = [Sample("trajectory", "walk", _walk()), Sample("text", "elbow", _moved("left_elbow_joint"), texts=["bend"]),
               Sample("text", "held", _moved("right_knee_joint", 0.4), texts=["knee"])]  # fmt: skip
    splits = {"trajectory:walk": "train", "text:elbow": "train", "text:held": "test"}
    return write_dataset(tmp_path / "tiny", samples, {"name": "tiny"}, seed=0, splits=splits)


def test_mjlab_orders_are_the_g1s_by_name():
    from uniact_beyondmimic import mjlab_export as mx

    spec = g1()
    assert mx.MJLAB_G1_JOINTS == spec.joint_names  # MuJoCo's depth-first order of the same tree
    assert mx.MJLAB_G1_BODIES == spec.body_names and mx.MJLAB_G1_BODIES[0] == "pelvis"


def test_export_round_trip_body_poses_are_the_cores_fk(tiny, tmp_path):
    from uniact_beyondmimic import mjlab_export as mx

    from uniact_core.kinematics import G1Kinematics

    summary = mx.export_corpus([tiny], tmp_path / "out")
    assert [c["id"] for c in summary.clips] == ["trajectory-00000", "text-00000"]  # the train split only
    data = np.load(tmp_path / "out" / "motions" / "tiny" / "trajectory-00000.npz")
    assert float(data["fps"][0]) == 50.0 and data["joint_pos"].shape == (100, 29)  # 2 s at 50 fps
    assert data["body_pos_w"].shape == (100, 30, 3) and data["body_quat_w"].shape == (100, 30, 4)
    assert list(data["joint_names"]) == list(mx.MJLAB_G1_JOINTS) and list(data["body_names"]) == list(mx.MJLAB_G1_BODIES)
    # body poses: the core's FK of the exported joints on the exported pelvis
    q = data["joint_pos"][:, [list(mx.MJLAB_G1_JOINTS).index(n) for n in g1().joint_names]]
    pos, quat = G1Kinematics(mx.MJLAB_G1_BODIES).forward(q, data["body_pos_w"][:, 0], data["body_quat_w"][:, 0])
    np.testing.assert_allclose(data["body_pos_w"], pos, atol=1e-5)
    np.testing.assert_allclose(np.abs(np.sum(data["body_quat_w"] * quat, axis=-1)), 1.0, atol=1e-5)
    # the pelvis is the clip's own root (frame 30 at 50 fps = frame 18 at 30 fps)
    walk = _walk()
    np.testing.assert_allclose(data["body_pos_w"][[0, 30], 0], walk.root_pos[[0, 18]], atol=1e-5)
    # velocities by finite differences, world frame: the pelvis turns at 0.4 rad/s about z
    np.testing.assert_allclose(data["body_lin_vel_w"][1:-1], np.gradient(data["body_pos_w"], 0.02, axis=0)[1:-1], atol=1e-3)
    np.testing.assert_allclose(data["body_ang_vel_w"][5:-5, 0], np.tile([0, 0, 0.4], (90, 1)), atol=1e-3)
    np.testing.assert_allclose(data["body_lin_vel_w"][5:-5, 0], np.tile([0.3, 0.1, 0.0], (90, 1)), atol=1e-3)
    np.testing.assert_allclose(data["joint_vel"][1:-1], np.gradient(data["joint_pos"], 0.02, axis=0)[1:-1], atol=1e-3)
    # a clip without a root stands upright on the floor (lowest sole at z = 0) at the origin
    still = np.load(tmp_path / "out" / "motions" / "tiny" / "text-00000.npz")
    feet = G1Kinematics().feet_heights(still["joint_pos"][:1].astype(np.float64), still["body_pos_w"][:1, 0],
                                       still["body_quat_w"][:1, 0])  # fmt: skip
    assert abs(feet.min()) < 1e-5
    np.testing.assert_allclose(still["body_quat_w"][:, 0], np.tile([1.0, 0, 0, 0], (len(still["body_quat_w"]), 1)), atol=1e-6)


def test_corpus_joins_the_clips_and_ships_the_task(tiny, tmp_path):
    from uniact_beyondmimic import mjlab_export as mx

    out = tmp_path / "out"
    mx.export_corpus([tiny], out, split="all")
    corpus = np.load(out / "corpus.npz")
    manifest = json.loads((out / "manifest.json").read_text())
    assert [c["split"] for c in manifest["clips"]] == ["train", "train", "test"]
    assert list(corpus["clip_starts"]) == [0, 100, 150] and list(corpus["clip_lengths"]) == [100, 50, 50]
    for clip in manifest["clips"]:
        piece = np.load(out / clip["file"])
        for key in mx.MOTION_KEYS:
            np.testing.assert_array_equal(corpus[key][clip["start"]:clip["start"] + clip["frames"]], piece[key])
    assert (out / mx.TASK_FILE).read_text() == mx.task_source().read_text()
    script = (out / "train.sh").read_text()
    assert "uniact_mjlab.py train --motion corpus.npz" in script and "--gpu-ids 0" in script


def test_a_joint_moved_alone_lands_in_its_mjlab_column(tiny, tmp_path, monkeypatch):
    """The mapping goes by name: with joints and bodies in another order (Isaac Lab's breadth-first
    one stands in for a different engine's) the moved joint is in its own column there, and only the
    bodies below it move."""
    from uniact_beyondmimic import mjlab_export as mx

    spec = g1()
    for joints, bodies in ((spec.joint_names, spec.body_names), (spec.breadth_first_joints, spec.breadth_first_bodies)):
        monkeypatch.setattr(mx, "MJLAB_G1_JOINTS", tuple(joints))
        monkeypatch.setattr(mx, "MJLAB_G1_BODIES", tuple(bodies))
        arrays = mx.mjlab_arrays(_moved("left_elbow_joint", 0.6))
        rest = mx.mjlab_arrays(_moved("left_elbow_joint", 0.0))
        moved = np.flatnonzero(np.abs(arrays["joint_pos"][0] - rest["joint_pos"][0]) > 1e-6)
        assert moved.tolist() == [list(joints).index("left_elbow_joint")]
        assert list(arrays["joint_names"]) == list(joints) and list(arrays["body_names"]) == list(bodies)
        np.testing.assert_allclose(arrays["joint_pos"][0], spec.default_pos[[spec.index(n) for n in joints]]
                                   + 0.6 * (np.array(joints) == "left_elbow_joint"), atol=1e-6)  # fmt: skip
        shifted = {bodies[b] for b in np.flatnonzero(np.abs(arrays["body_pos_w"][0] - rest["body_pos_w"][0]).max(axis=1) > 1e-6)}
        assert shifted == {"left_wrist_roll_link", "left_wrist_pitch_link", "left_wrist_yaw_link"}


def test_odometry_gives_a_rootless_clip_the_root_its_feet_imply():
    from uniact_beyondmimic import mjlab_export as mx

    from uniact_core.odometry import kinematic_root

    clip = _moved("left_hip_pitch_joint", 0.3)
    arrays = mx.mjlab_arrays(clip, rootless="odometry")
    root, _ = kinematic_root(clip.dof_pos)
    np.testing.assert_allclose(arrays["body_pos_w"][0, 0], root[0], atol=1e-5)
    with pytest.raises(Exception, match="rootless"):
        mx.mjlab_arrays(clip, rootless="nope")


def test_task_module_declares_the_students_observation():
    """The mjlab task module (run in mjlab's environment) names UniAct's 151-D layout, term by term."""
    from uniact_beyondmimic import mjlab_export as mx
    from uniact_beyondmimic.distill import STUDENT_LAYOUT

    spec = importlib.util.spec_from_file_location("uniact_mjlab_under_test", mx.task_source())
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # mjlab is imported inside its functions only
    assert module.ACTOR_TERMS == tuple((n, s) for n, _, s in STUDENT_LAYOUT)
    assert (module.TASK_ID, module.EXPERIMENT, module.FPS) == (mx.TASK_ID, mx.EXPERIMENT, mx.FPS)


def test_cli_exports_and_prints_the_training_command(tiny, tmp_path):
    from conftest import run_cli

    out = tmp_path / "corpus"
    result = run_cli("train", "tracker-mjlab", str(tiny), "--out", str(out), "--envs", "8192")
    assert result.returncode == 0, result.stderr
    assert "exported 2 clip(s)" in result.stdout and "--env.scene.num-envs 8192" in result.stdout
    assert "--env.scene.num-envs 8192" in (out / "train.sh").read_text()
    missing = run_cli("train", "tracker-mjlab", str(tiny), "--out", str(out), "--dry-run", "--mjlab-python", str(tmp_path / "none"))
    assert missing.returncode == 2 and "no mjlab environment" in missing.stderr + missing.stdout


# -- the ONNX mjlab exports ----------------------------------------------------------------------


def _list_to_csv_str(arr, *, decimals: int = 3, delimiter: str = ",", sub_delimiter: str = ";") -> str:
    """mjlab 1.6.0's ``mjlab.rl.exporter_utils.list_to_csv_str`` (how it writes list metadata)."""
    fmt = f"{{:.{decimals}f}}"

    def format_scalar(x) -> str:
        return fmt.format(x) if isinstance(x, (int, float)) else str(x)

    def format_entry(x) -> str:
        if isinstance(x, (list, tuple)):
            return sub_delimiter.join(format_scalar(v) for v in x)
        return format_scalar(x)

    return delimiter.join(format_entry(x) for x in arr)


def _mjlab_metadata(joints, **override):
    """The metadata mjlab's tracking runner attaches (``get_base_metadata`` + anchor and bodies)."""
    spec = g1()
    idx = [spec.index(n) for n in joints]
    kp, kd = spec.kp[idx], spec.kd[idx]
    scale = 0.25 * spec.effort_limit[idx] / kp  # mjlab's G1_ACTION_SCALE
    names = ["ref_dof_pos", "ref_dof_vel", "dof_pos", "dof_vel", "projected_gravity", "base_ang_vel", "actions"]
    meta = {
        "run_path": "local",
        "joint_names": list(joints),
        "joint_stiffness": kp.tolist(),
        "joint_damping": kd.tolist(),
        "default_joint_pos": spec.default_pos[idx].tolist(),
        "command_names": ["motion"],
        "observation_names": names,
        "observation_terms_scale": [1.0, 0.1, 1.0, 0.1, 1.0, 0.25, 1.0],
        "observation_terms_flatten_history_dim": [True] * 7,
        "observation_terms_history_length": [0] * 7,
        "observation_terms_clip": [[float("-inf"), float("inf")]] * 7,
        "action_scale": scale.tolist(),
        "anchor_body_name": "torso_link",
        "body_names": ["pelvis", "torso_link"],
    }
    meta.update(override)
    return meta


def _mjlab_onnx(path, joints, motion: bool = True, **override):
    """An ONNX as mjlab's ``MotionTrackingOnPolicyRunner`` writes it: inputs ``obs`` [1, 151] and
    ``time_step`` [1, 1]; outputs ``actions`` then the reference motion; metadata via ``onnx``.
    ``motion=False``: the policy alone (``obs`` → ``actions``), as ``uniact_mjlab.py``'s runner writes it."""
    import onnx
    import torch

    torch.manual_seed(0)

    class Model(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.policy = torch.nn.Sequential(torch.nn.Linear(151, 32), torch.nn.ELU(), torch.nn.Linear(32, 29))
            self.register_buffer("joint_pos", torch.randn(10, 29))
            self.register_buffer("body_pos_w", torch.randn(10, 2, 3))

        def forward(self, x, time_step):
            t = torch.clamp(time_step.long().squeeze(-1), max=9)
            return self.policy(x), self.joint_pos[t], self.body_pos_w[t]

    model = Model().eval()
    if motion:
        torch.onnx.export(model, (torch.zeros(1, 151), torch.zeros(1, 1)), str(path), export_params=True, opset_version=18,
                          input_names=["obs", "time_step"], output_names=["actions", "joint_pos", "body_pos_w"],
                          dynamic_axes={}, dynamo=False)  # fmt: skip
    else:
        torch.onnx.export(model.policy, (torch.zeros(1, 151),), str(path), export_params=True, opset_version=18,
                          input_names=["obs"], output_names=["actions"], dynamic_axes={}, dynamo=False)  # fmt: skip
    proto = onnx.load(str(path))
    for key, value in _mjlab_metadata(joints, **override).items():
        entry = onnx.StringStringEntryProto()
        entry.key = key
        entry.value = _list_to_csv_str(value) if isinstance(value, list) else str(value)
        proto.metadata_props.append(entry)
    onnx.save(proto, str(path))
    return model


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.parametrize("motion", [True, False], ids=["mjlab-tracking-export", "policy-only"])
def test_an_mjlab_onnx_loads_through_the_tracker_loader(tmp_path, motion):
    import torch
    from uniact_beyondmimic.distill import STUDENT_LAYOUT
    from uniact_beyondmimic.onnx_policy import OnnxPolicy
    from uniact_beyondmimic.trackers import PolicyTracker

    spec = g1()
    joints = spec.breadth_first_joints  # an order other than UniAct's: the loader maps by name
    model = _mjlab_onnx(tmp_path / "policy.onnx", joints, motion=motion)
    policy = OnnxPolicy(tmp_path / "policy.onnx")
    assert policy.spec.format == "mjlab" and policy.spec.joint_names == tuple(joints)
    assert [(n, d) for n, d, _ in policy.spec.layout] == [(n, d) for n, d, _ in STUDENT_LAYOUT]
    np.testing.assert_allclose([s for *_, s in policy.spec.layout], [s for *_, s in STUDENT_LAYOUT])
    obs = np.random.default_rng(0).normal(size=151)
    with torch.no_grad():
        expected = model.policy(torch.as_tensor(obs, dtype=torch.float32)[None])[0].numpy()
    np.testing.assert_allclose(policy.act(obs), expected, atol=1e-5)
    tracker = PolicyTracker(policy)  # back in UniAct's joint order, to the metadata's 3 decimals
    np.testing.assert_allclose(tracker.default_pos, spec.default_pos, atol=5e-4)
    np.testing.assert_allclose(tracker.kp, spec.kp, atol=5e-4)
    np.testing.assert_allclose(tracker.kd, spec.kd, atol=5e-4)
    np.testing.assert_allclose(tracker.action_scale, 0.25 * spec.effort_limit / spec.kp, atol=5e-4)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_an_mjlab_onnx_runs_in_the_judge(tmp_path):
    from uniact_core.plugins import get_registry

    _mjlab_onnx(tmp_path / "policy.onnx", g1().joint_names)
    judge = get_registry().tracker("beyondmimic", policy=tmp_path / "policy.onnx")
    result = judge.run(_moved("left_elbow_joint", 0.3, frames=9))
    assert len(result.dof_pos) >= 1


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.parametrize("override, message", [
    ({"observation_terms_history_length": [0, 0, 3, 0, 0, 0, 0]}, "history"),
    ({"observation_terms_clip": [[float("-inf"), float("inf")]] * 6 + [[-5.0, 5.0]]}, "clipped"),
    ({"observation_terms_scale": [1.0, [0.1] * 28 + [0.2], 1.0, 0.1, 1.0, 0.25, 1.0]}, "per-element"),
])  # fmt: skip
def test_what_the_layout_cannot_express_is_refused(tmp_path, override, message):
    from uniact_beyondmimic.onnx_policy import OnnxPolicy, PolicyFormatError

    _mjlab_onnx(tmp_path / "policy.onnx", g1().joint_names, **override)
    with pytest.raises(PolicyFormatError, match=message):
        OnnxPolicy(tmp_path / "policy.onnx")


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_a_uniform_per_element_scale_is_one_scale(tmp_path):
    from uniact_beyondmimic.onnx_policy import OnnxPolicy

    scales = [1.0, [0.1] * 29, 1.0, 0.1, 1.0, [0.25] * 3, 1.0]
    _mjlab_onnx(tmp_path / "policy.onnx", g1().joint_names, observation_terms_scale=scales)
    assert [s for *_, s in OnnxPolicy(tmp_path / "policy.onnx").spec.layout] == [1.0, 0.1, 1.0, 0.1, 1.0, 0.25, 1.0]
