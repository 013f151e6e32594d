import numpy as np
import pytest

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def test_robot_spec_matches_g1_facts():
    spec = g1()
    assert spec.num_dof == 29
    assert spec.joint_names[0] == "left_hip_pitch_joint" and spec.joint_names[12] == "waist_yaw_joint"
    assert spec.joint_names[-1] == "right_wrist_yaw_joint"
    # kp = I w^2 with w = 2 pi 10 (TRACKER_FACTS: 40.18 / 99.10 / 28.50 / 14.25 / 16.78)
    kp = dict(zip(spec.joint_names, spec.kp))
    assert kp["left_hip_pitch_joint"] == pytest.approx(40.18, abs=0.01)
    assert kp["left_knee_joint"] == pytest.approx(99.10, abs=0.01)
    assert kp["left_ankle_pitch_joint"] == pytest.approx(28.50, abs=0.01)
    assert kp["left_elbow_joint"] == pytest.approx(14.25, abs=0.01)
    assert kp["left_wrist_pitch_joint"] == pytest.approx(16.78, abs=0.01)
    assert spec.lower_body[:12].all() and not spec.lower_body[12:].any()
    assert np.all(spec.lower <= spec.default_pos) and np.all(spec.default_pos <= spec.upper)
    with pytest.raises(ValueError):
        spec.default_pos[0] = 1.0  # read-only


def test_save_load_round_trip(tmp_path):
    rng = np.random.default_rng(0)
    clip = MotionClip(rng.normal(size=(40, 29)), 30.0, root_pos=rng.normal(size=(40, 3)),
                      root_quat=np.tile([1, 0, 0, 0], (40, 1)), meta={"text": "wave"})  # fmt: skip
    clip.save(tmp_path / "a.npz")
    back = MotionClip.load(tmp_path / "a.npz")
    np.testing.assert_array_equal(back.dof_pos, clip.dof_pos)
    np.testing.assert_array_equal(back.root_pos, clip.root_pos)
    assert back.fps == 30.0 and back.meta == {"text": "wave"}
    assert [p.name for p in tmp_path.iterdir()] == ["a.npz"]  # no temporary left behind


def test_failed_save_keeps_the_old_file(tmp_path):
    clip = MotionClip(np.zeros((5, 29)), 30.0)
    clip.save(tmp_path / "a.npz")
    before = (tmp_path / "a.npz").read_bytes()
    clip.meta = {"bad": object()}  # not JSON-serialisable: save fails midway
    with pytest.raises(TypeError):
        clip.save(tmp_path / "a.npz")
    assert (tmp_path / "a.npz").read_bytes() == before
    assert len(list(tmp_path.iterdir())) == 1


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"dof_pos": np.zeros((10, 28)), "fps": 30}, r"shape \[N, 29\]"),
        ({"dof_pos": np.zeros((0, 29)), "fps": 30}, "empty"),
        ({"dof_pos": np.full((3, 29), np.nan), "fps": 30}, "NaN"),
        ({"dof_pos": np.zeros((3, 29)), "fps": 0}, "fps"),
        ({"dof_pos": np.zeros((3, 29)), "fps": 30, "root_pos": np.zeros((2, 3))}, "root_pos"),
    ],
)
def test_bad_clips(kwargs, message):
    with pytest.raises(UniactInputError, match=message):
        MotionClip(**kwargs)


def test_corrupt_file(tmp_path):
    (tmp_path / "x.npz").write_bytes(b"not a zip")
    with pytest.raises(UniactInputError, match="cannot read motion file"):
        MotionClip.load(tmp_path / "x.npz")


def test_resample_keeps_duration():
    t = np.arange(60) / 30.0
    clip = MotionClip(np.tile(np.sin(t)[:, None], (1, 29)), 30.0)
    fifty = clip.resample(50.0)
    assert fifty.num_frames == 100 and fifty.fps == 50.0
    np.testing.assert_allclose(fifty.dof_pos[:, 0], np.sin(np.minimum(np.arange(100) / 50, t[-1])), atol=2e-3)
