"""The real corpus build (`uniact data real`) without its hours of retargeting: the build order,
a reproducible prefix of it, splits by source and the per-clip checks, on the holosoma dance (G1
motion already, read from the cached holosoma wheel) and pieces written the way the worker does."""

import numpy as np
import pytest
from conftest import run_cli, wheel_available

from uniact_core.dataset import Dataset
from uniact_core.dataset.real.build import build, build_order, check, next_pending, piece_path, write_dance_pieces
from uniact_core.dataset.real.sources import SOURCES, segments, source
from uniact_core.robot import g1


def test_build_order_is_round_robin_with_held_out_pieces_first():
    order = build_order(SOURCES)
    retargeted = [s for s in SOURCES if s.kind != "g1"]
    assert len(order) == sum(len(segments(s)) for s in retargeted)
    first_round = order[: len(retargeted)]
    assert {j.entry.name for j in first_round} == {s.name for s in retargeted}
    assert first_round[0].entry.split == "eval" and first_round[1].entry.split == "test"
    # A prefix is the same prefix whatever N: `--max-pieces N` names one corpus on every machine.
    assert [(j.entry.name, j.start) for j in build_order(SOURCES, 7)] == [(j.entry.name, j.start) for j in order[:7]]


def test_a_build_skips_pieces_another_build_finished_or_took_after_it_queued_them(tmp_path, monkeypatch):
    import os

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path))  # an empty cache of its own
    queue = build_order(SOURCES, 4)
    finished, taken, free = queue[0], queue[1], queue[2]
    done = piece_path(finished.entry, finished.start, finished.stop)
    done.parent.mkdir(parents=True, exist_ok=True)
    done.write_bytes(b"")
    marker = piece_path(taken.entry, taken.start, taken.stop).with_suffix(".running")
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.write_text(str(os.getpid()))  # a live process: the other build's worker
    assert next_pending(queue) == free and len(queue) == 1
    marker.write_text("999999999")  # a dead worker's marker does not hold its piece
    assert next_pending([taken]) == taken
    assert next_pending([finished]) is None


def test_check_names_the_joint_a_retargeter_left_pinned_at_its_limit():
    from uniact_core.kinematics import G1Kinematics
    from uniact_core.motion import MotionClip

    spec = g1()
    q = np.tile(spec.default_pos, (60, 1))
    pitch = spec.joint_names.index("waist_pitch_joint")
    q[:45, pitch] = spec.upper[pitch]  # the IK asked for more forward bend than the waist allows
    root = np.tile([0.0, 0.0, 0.8], (60, 1))
    clip = MotionClip(q, 30.0, root_pos=root, root_quat=np.tile([1.0, 0.0, 0.0, 0.0], (60, 1)))
    checks = check(clip, G1Kinematics())
    assert checks["joint_most_at_limit"] == "waist_pitch_joint" and checks["frames_at_limit_pct"] == 75.0
    assert checks["frames_beyond_limits"] == 0


@pytest.mark.skipif(not wheel_available(), reason="needs the cached holosoma wheel (make install)")
def test_max_pieces_assembles_only_the_prefix_split_by_source(tmp_path):
    dance = source("holosoma-dance")
    write_dance_pieces(dance)
    first = np.load(piece_path(dance, *segments(dance)[0]))
    qpos = first["qpos"]
    assert qpos.shape == (300, 36) and np.allclose(np.linalg.norm(qpos[:, 3:7], axis=1), 1.0)
    # Stand-ins for two retargeted pieces: real G1 frames in the worker's file layout.
    order = build_order(SOURCES)
    for job in order[1:3]:
        out = piece_path(job.entry, job.start, job.stop)
        out.parent.mkdir(parents=True, exist_ok=True)
        np.savez(out, qpos=qpos[: job.stop - job.start], joint_names=np.array(g1().joint_names))
    corpus = build(tmp_path / "corpus", None, 1, None, False, say=lambda _: None, max_pieces=2)
    dataset = Dataset(corpus)
    groups = {r.group.split("@")[0]: r for r in dataset.select(modality="motion")}
    # Piece 2 of the order exists in the cache but lies outside the prefix.
    assert order[1].entry.name in groups and order[2].entry.name not in groups
    assert {r.split for r in dataset.select(modality="motion") if r.group.startswith("holosoma-dance@")} == {"train"}
    assert groups[order[1].entry.name].split == order[1].entry.split == "test"
    assert dataset.info["max_pieces"] == 2
    checks = groups["holosoma-dance"].labels["checks"]
    assert checks["velocity_spikes"] == 0 and checks["frames_beyond_limits"] == 0
    from uniact_core.cli import dataset_summary

    summed = dataset_summary(corpus)["sources"]["holosoma-dance"]["checks"]
    assert summed["frames_beyond_limits"] == 0 and set(summed["seconds_at_limit"]) <= set(g1().joint_names)


def test_unknown_source_is_one_line_and_exit_2(tmp_path):
    result = run_cli("data", "real", "--out", str(tmp_path / "x"), "--sources", "no-such-source", "--no-retarget")
    assert result.returncode == 2, result.stderr
    assert "unknown real source 'no-such-source'" in result.stderr and "Traceback" not in result.stderr


def test_segments_take_the_g1s_lengths_and_keep_the_humans_directions():
    """A human whose proportions differ from the G1's (a shorter torso, longer forearms) comes out
    with every upper-body segment at the G1's length, each pointing where the human's did, and
    the legs and the hip midpoint untouched."""
    from uniact_core.dataset.real.holosoma_worker import LAFAN_UPPER_BODY, match_segments

    joints = ["Hips", "LeftUpLeg", "RightUpLeg", "LeftLeg", *LAFAN_UPPER_BODY]  # the rest must stay where it was
    rng = np.random.default_rng(0)
    robot = {name: rng.normal(size=3) for name in joints}
    human = rng.normal(size=(5, len(joints), 3))
    scale = 0.7
    out = match_segments(human, joints, robot, scale)
    mid = lambda p: (p[:, joints.index("LeftUpLeg")] + p[:, joints.index("RightUpLeg")]) / 2
    assert np.allclose(out[:, :4], human[:, :4])
    for name, parent in LAFAN_UPPER_BODY.items():
        i = joints.index(name)
        new = out[:, i] - (mid(out) if parent is None else out[:, joints.index(parent)])
        old = human[:, i] - (mid(human) if parent is None else human[:, joints.index(parent)])
        robot_parent = (robot["LeftUpLeg"] + robot["RightUpLeg"]) / 2 if parent is None else robot[parent]
        assert np.allclose(np.linalg.norm(new, axis=1) * scale, np.linalg.norm(robot[name] - robot_parent))
        assert np.allclose(new / np.linalg.norm(new, axis=1, keepdims=True), old / np.linalg.norm(old, axis=1, keepdims=True))
    # the hip midpoint, which carries the root motion, does not move
    assert np.allclose(mid(out), mid(human))


def test_upright_spine_turns_the_lafan_rest_pose_spine_straight_up_and_keeps_its_length():
    from uniact_core.dataset.real.holosoma_worker import LAFAN_SPINE_REST_BACK, upright_spine

    joints = ["LeftUpLeg", "RightUpLeg", "Spine1"]
    back = LAFAN_SPINE_REST_BACK
    assert np.degrees(back) == pytest.approx(13.0, abs=0.1)
    # facing +x, left is +y: the rest pose puts Spine1 behind the vertical through the hips
    rest = np.array([[[0.0, 0.1, 1.0], [0.0, -0.1, 1.0], [-0.2 * np.sin(back), 0.0, 1.0 + 0.2 * np.cos(back)]]])
    out = upright_spine(rest, joints)
    assert np.allclose(out[0, 2], [0.0, 0.0, 1.2]) and np.allclose(out[0, :2], rest[0, :2])


def test_pieces_of_a_new_retargeting_revision_live_apart_from_the_old(tmp_path, monkeypatch):
    """A build after the BVH retargeting changed redoes those pieces instead of reusing the old
    ones, and keeps the other kinds' pieces where they were."""
    from uniact_core.dataset.real.build import RETARGET_REVISION

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path))
    bvh, smplh = source("lafan-test"), source("omomo-sub10-largebox-049")
    assert RETARGET_REVISION["bvh"] >= 2 and "smplh" not in RETARGET_REVISION
    assert piece_path(bvh, 0, 300).parent.name == f"lafan-test.r{RETARGET_REVISION['bvh']}"
    assert piece_path(smplh, 0, 222).parent.name == "omomo-sub10-largebox-049"
    old = tmp_path / "real" / "retarget" / "lafan-test" / "000000-000300.npz"  # a revision-1 piece
    old.parent.mkdir(parents=True)
    old.write_bytes(b"")
    assert old.parent.parent == piece_path(smplh, 0, 222).parent.parent and old != piece_path(bvh, 0, 300)
    assert next_pending(build_order([bvh], 1)) is not None
