"""`uniact generate --trajectory`: the waypoint file a server accepts, bad files as one line, and the
root path the generated walk implies saved with the clip (foot odometry) beside its target."""

import json
import math

import numpy as np
import pytest
from conftest import ROOT, run_cli
from uniact_trajectory import TrajectoryTokenizer

from uniact_core.errors import UniactInputError
from uniact_core.kinematics import G1Kinematics
from uniact_core.motion import MotionClip
from uniact_core.odometry import path_start, walked_root
from uniact_core.rotations import yaw_of
from uniact_core.tokenizer import MessageContext

shipped = pytest.mark.skipif(not (ROOT / "models" / "generator" / "generator.json").is_file(), reason="no shipped generator")
WALK = {"waypoints": [[1.0, -0.5], [1.0, 1.5], [-0.5, 1.5]], "speed": 0.6}


class _Limits:
    max_trajectory_points = 10_000


def _message(spec):
    context = MessageContext("trajectory", resolve=lambda value, field: value, limits=_Limits())
    return TrajectoryTokenizer().from_message(spec, context)


def test_a_file_reads_like_the_message_a_server_accepts(tmp_path):
    tok = TrajectoryTokenizer()
    (tmp_path / "walk.json").write_text(json.dumps(WALK))
    from_file = tok.read_instruction(str(tmp_path / "walk.json"))
    from_server = _message(WALK)
    np.testing.assert_array_equal(from_file.positions, from_server.positions)
    assert from_file.fps == from_server.fps == 5.0
    np.testing.assert_array_equal(tok.encode(from_file), tok.encode(from_server))
    # 2 m north then 1.5 m west at 0.6 m/s: one left quarter turn (15 bins of 6 degrees)
    codes = tok.encode(from_file)
    assert len(codes) == math.ceil(3.5 / 0.6 * 5) and int(np.where(codes > 30, codes - 60, codes).sum()) == 15


@pytest.mark.parametrize(
    ("content", "name", "words"),
    [
        ('{"waypoints": [[0, 0], [1, 0]]}', "a.json", "speed"),
        ('{"waypoints": [[0, 0], [0, 0]], "speed": 1}', "b.json", "zero length"),
        ('{"waypoints": [[0, 0]], "speed": 1}', "c.json", "N>=2"),
        ("[[0, 0], [1, 0]]", "d.json", "JSON object"),
        ('{"waypoints": [[0, 0], [1, 0]], "speed": 1}', "e.yaml", "unknown trajectory format"),
        ('{"waypoints": [[0, 0], [1e9, 0]], "speed": 1}', "f.json", "from the origin"),
    ],
)
def test_bad_waypoint_files_are_input_errors(tmp_path, content, name, words):
    (tmp_path / name).write_text(content)
    with pytest.raises(UniactInputError, match=words):
        TrajectoryTokenizer().read_instruction(str(tmp_path / name))


@shipped
def test_generate_refuses_bad_files_in_one_line(tmp_path):
    for content, words in (('{"waypoints": [[0, 0], [1, 0]], "speed": "fast"}', "speed"), ("{not json", "cannot read")):
        (tmp_path / "bad.json").write_text(content)
        result = run_cli("generate", "--trajectory", str(tmp_path / "bad.json"), "--out", str(tmp_path / "x.npz"))
        lines = result.stderr.strip().splitlines()
        assert result.returncode == 2 and len(lines) == 1 and words in lines[0], result.stderr
        assert not (tmp_path / "x.npz").exists()


@shipped
def test_generated_walk_carries_its_odometry_root_and_target(tmp_path):
    (tmp_path / "walk.json").write_text(json.dumps(WALK))
    result = run_cli("generate", "--trajectory", str(tmp_path / "walk.json"), "--out", str(tmp_path / "walk.npz"), "--seed", "1")
    assert result.returncode == 0, result.stderr
    clip = MotionClip.load(tmp_path / "walk.npz")
    assert clip.root_pos is not None and clip.root_quat is not None and clip.meta["root"] == "odometry"
    target = np.asarray(clip.meta["target_path"])
    assert target[0].tolist() == WALK["waypoints"][0] and target[-1].tolist() == WALK["waypoints"][-1]
    start, yaw = path_start(target)
    # the saved root is the one its stance feet imply, started on the path facing its first leg (north)
    assert start == (1.0, -0.5) and yaw == pytest.approx(math.pi / 2)
    root, _ = walked_root(clip.dof_pos, start, yaw)
    np.testing.assert_allclose(clip.root_pos, root, atol=1e-5)
    assert abs(math.remainder(float(yaw_of(clip.root_quat[0])) - yaw, 2 * math.pi)) < 0.05
    # on the floor: the lower foot touches it in every frame, none goes through it
    lowest = G1Kinematics().feet_heights(clip.dof_pos, clip.root_pos, clip.root_quat).min(axis=1)
    assert np.abs(lowest).max() < 2e-3
