"""Recombination augmentation of the motion tokenizer (`uniact train tokenizer motion --recombine P`):
each body group of a window comes from one real clip, and the G1 kinematics rejects a result that
self-intersects or whose stance foot leaves the floor."""

import json

import numpy as np
import pytest
from uniact_motion.augment import mirror
from uniact_motion.recombine import GROUPS, BodyChecks, Recombiner, group_columns, mirror_root, segment_distance

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

STANDING = np.array([0.0, 0.0, 0.793])  # the default pose's pelvis height with the soles on the floor


def _clip(offset: float, frames: int = 60, height: float = 0.0, **joints: float) -> MotionClip:
    spec = g1()
    q = np.tile(spec.default_pos, (frames, 1))
    q += offset * np.sin(np.linspace(0, 3, frames))[:, None] * 0.05  # a small motion, distinct per clip
    for name, value in joints.items():
        q[:, spec.joint_names.index(f"{name}_joint")] = value
    root = np.tile(STANDING + [0.0, 0.0, height], (frames, 1))
    return MotionClip(spec.clip(q), 30.0, root_pos=root, root_quat=np.tile([1.0, 0, 0, 0], (frames, 1)))


def test_segment_distance_of_crossing_parallel_and_end_to_end_segments():
    p = np.array([[0.0, 0, 0], [0, 0, 0], [0, 0, 0]])
    q = np.array([[1.0, 0, 0], [1, 0, 0], [1, 0, 0]])
    a = np.array([[0.5, -1, 0.3], [0, 0.2, 0], [2, 0, 0]])
    b = np.array([[0.5, 1, 0.3], [1, 0.2, 0], [3, 0, 0]])
    assert np.allclose(segment_distance(p, q, a, b), [0.3, 0.2, 1.0])


def test_groups_cover_every_joint_once_and_mirroring_the_root_is_an_involution():
    columns = group_columns()
    assert sorted(np.concatenate(list(columns.values())).tolist()) == list(range(29))
    assert [len(columns[g]) for g in GROUPS] == [12, 3, 7, 7]
    pos, quat = np.array([[0.1, 0.2, 0.8]]), np.array([[0.9, 0.1, 0.2, 0.3]])
    twice = mirror_root(*mirror_root(pos, quat))
    assert np.allclose(twice[0], pos) and np.allclose(twice[1], quat)


def test_each_group_comes_whole_from_one_donor_clip():
    clips = [_clip(k) for k in range(6)]
    recombiner = Recombiner(clips, tries=1)
    rng = np.random.default_rng(0)
    donors_seen = set()
    for _ in range(20):
        window = recombiner(40, rng)
        if window is None:
            continue
        for group, cols in group_columns().items():
            matches = [
                k for k, c in enumerate(clips) for frames in (c.dof_pos, mirror(c.dof_pos))
                for start in range(c.num_frames - 40 + 1)
                if np.allclose(window[:, cols], frames[start : start + 40][:, cols], atol=1e-5)
            ]  # fmt: skip
            assert matches, group
            donors_seen.add((group, matches[0]))
    assert len({k for _, k in donors_seen}) > 3  # the parts really come from several clips


def test_an_arm_through_the_torso_and_a_floating_stance_are_rejected():
    checks = BodyChecks()
    crossed = _clip(0, left_shoulder_roll=-1.2, left_elbow=1.0)
    assert checks.penetration(_clip(0).dof_pos, _clip(0).root_pos, _clip(0).root_quat).max() < 0.0
    assert checks.penetration(crossed.dof_pos, crossed.root_pos, crossed.root_quat).max() > 0.05
    floating = _clip(0, height=0.3)
    assert not checks.stance_ok(floating.dof_pos, floating.root_pos, floating.root_quat, 30.0)
    assert checks.stance_ok(_clip(0).dof_pos, _clip(0).root_pos, _clip(0).root_quat, 30.0)
    # every left arm on offer goes through the torso: nothing is accepted, the rule is counted
    recombiner = Recombiner([crossed, crossed], tries=3, mirror_probability=0.0)
    assert recombiner(30, np.random.default_rng(0)) is None
    assert recombiner.counts["self_intersection"] == 3 and recombiner.counts["accepted"] == 0
    lifted = Recombiner([floating, floating], tries=2, mirror_probability=0.0)
    assert lifted(30, np.random.default_rng(0)) is None and lifted.counts["stance"] == 2


def test_train_tokenizer_recombine_replaces_only_real_windows_and_records_it(tmp_path):
    from conftest import run_cli

    from uniact_core.dataset.format import Sample, write_dataset

    real = [Sample("motion", f"r{k}", _clip(k, frames=90), labels={"source": f"s{k}"}) for k in range(5)]
    write_dataset(tmp_path / "real", real, {"name": "real-g1", "scale": "real"}, seed=0,
                  splits={f"motion:r{k}": "train" for k in range(5)})  # fmt: skip
    args = ["train", "tokenizer", "motion", "--data", str(tmp_path / "real"), "--steps", "3", "--hidden", "16",
            "--batch-size", "4", "--window", "32", "--levels", "4,4,3", "--eval-every", "3", "--augment"]  # fmt: skip
    result = run_cli(*args, "--recombine", "0.5", "--recombine-bank", "8", "--out", str(tmp_path / "tok"))
    assert result.returncode == 0, result.stderr
    trained = json.loads((tmp_path / "tok" / "config.json").read_text())["trained"]
    assert trained["recombine"] == 0.5 and trained["recombine_bank"] == 8
    assert trained["recombination"]["asked"] == 8 and trained["recombination"]["drawn"] > 0
    synthetic = [Sample("motion", "m0", _clip(0, frames=90))]
    write_dataset(tmp_path / "mini", synthetic, {"name": "mini", "scale": "demo"}, seed=0, splits={"motion:m0": "train"})
    refused = run_cli(*args[:4], str(tmp_path / "mini"), *args[5:], "--recombine", "0.5", "--out", str(tmp_path / "x"))
    assert refused.returncode == 2 and "needs a real corpus" in refused.stderr


def test_a_bank_is_made_once_with_its_own_seed_and_drawn_from():
    clips = [_clip(k) for k in range(4)]
    first, again = Recombiner(clips, bank=5, seed=3), Recombiner(clips, bank=5, seed=3)
    a = [first(30, np.random.default_rng(0)) for _ in range(4)]
    b = [again(30, np.random.default_rng(0)) for _ in range(4)]
    assert all(np.array_equal(x, y) for x, y in zip(a, b))  # whatever the training's generator did before
    assert first.counts["asked"] == 5 and first.counts["drawn"] == 4


def test_recombination_needs_clips_with_roots():
    with pytest.raises(UniactInputError, match="root"):
        from uniact_motion import MotionTokenizer

        MotionTokenizer(checkpoint=None).training_recombination([MotionClip(np.zeros((30, 29)), 30.0)] * 2)
