"""Real trajectory → motion pairs: walking clips of the real corpus (root motion) as trajectory clips.

The corpus here is written in the real corpus's format (``motion`` clips with ``source``/``content``
labels and a root), with walks from the procedural gait standing in for retargeted capture: the
pairing only reads the root and the labels."""

import math

import numpy as np
import pytest
from conftest import run_cli
from uniact_trajectory import TrajectoryTokenizer
from uniact_trajectory.real_pairs import trajectory_samples, write_trajectory_pairs
from uniact_ua_net_mini.trajectory_walks import generate_base_gait

from uniact_core.dataset.format import Dataset, Sample, write_dataset
from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.rotations import yaw_of, yaw_quat

LOCOMOTION = "locomotion, many turns (239.5 s)"


def _piece(source, start, content, clip, split_of):
    labels = {"source": source, "start_frame": start, "content": content, "licence": "test", "checks": {}}
    return Sample("motion", f"{source}@{start:06d}", clip, labels=labels), (f"motion:{source}@{start:06d}", split_of)


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    rng = np.random.default_rng(5)
    walks = [generate_base_gait(rng, 10.0) for _ in range(3)]
    clips = [MotionClip(w.dof, 30.0, root_pos=w.root_pos + [3.0, -2.0, 0.0], root_quat=yaw_quat(w.yaw)) for w in walks]
    still = np.tile(g1().default_pos, (300, 1))
    standing = MotionClip(still, 30.0, root_pos=np.tile([0.0, 0.0, 0.75], (300, 1)), root_quat=yaw_quat(np.zeros(300)))
    items = [
        _piece("lafan-test", 0, LOCOMOTION, clips[0], "train"),
        _piece("lafan-test", 300, LOCOMOTION, clips[1], "train"),
        _piece("lafan-test", 600, LOCOMOTION, standing, "train"),  # standing: not a walk
        _piece("lafan-test2", 0, "locomotion and crouching (131.5 s)", clips[2], "test"),
        _piece("climb-seq-0", 0, "climbing onto boxes", clips[0], "train"),  # moves, but is no locomotion source
    ]
    out = tmp_path_factory.mktemp("real") / "corpus"
    write_dataset(out, [s for s, _ in items], {"name": "real-g1"}, seed=0, splits=dict(split for _, split in items))
    return out, clips


def test_walking_pieces_become_trajectory_clips(corpus, tmp_path):
    path, clips = corpus
    samples = trajectory_samples(Dataset(path))
    assert [(s.labels["source"], s.labels["start_frame"]) for s in samples] == [("lafan-test", 0), ("lafan-test", 300), ("lafan-test2", 0)]
    for sample, clip in zip(samples, [clips[0], clips[1], clips[2]]):
        assert sample.modality == "trajectory" and sample.labels["path_m"] > 1.5
        np.testing.assert_allclose(sample.motion.root_pos[0, :2], 0.0, atol=1e-6)  # paths start at the origin
        np.testing.assert_allclose(sample.motion.root_pos[:, :2] - clip.root_pos[:, :2] + clip.root_pos[0, :2], 0.0, atol=1e-5)
        np.testing.assert_array_equal(sample.motion.dof_pos, clip.dof_pos)
        assert sample.labels["odometry_rmse_m"] < 0.02  # the gait's root is the one its feet imply
    written = Dataset(write_trajectory_pairs(path, tmp_path / "pairs", say=lambda _: None))
    assert [c.split for c in written.clips] == ["train", "train", "test"]  # the corpus's split, by source
    assert {c.modality for c in written.clips} == {"trajectory"}


def test_the_tokenizer_reads_their_turns(corpus, tmp_path):
    """Trajectory tokens of a pair come from its real root at 5 FPS: the heading they imply (start
    heading plus every turn so far, in 6 degree bins) stays within half a bin of the direction of
    travel at every moving step."""
    path, _ = corpus
    pairs = Dataset(write_trajectory_pairs(path, tmp_path / "pairs", say=lambda _: None))
    tok = TrajectoryTokenizer()
    for record in pairs.clips:
        (trajectory,) = tok.dataset_inputs(pairs, record)
        codes = tok.encode(trajectory)
        assert len(codes) == math.floor(trajectory.duration * 5 + 1e-9)  # 300 frames: 9.97 s, 49 tokens
        step = np.diff(trajectory.positions[::6], axis=0)  # 30 fps -> 5 FPS samples
        implied = trajectory.heading + np.radians(np.cumsum(np.where(codes > 30, codes - 60, codes) * 6.0))
        moving = np.hypot(step[:, 0], step[:, 1]) >= tok.still_threshold
        assert moving.any()
        error = np.remainder(np.arctan2(step[:, 1], step[:, 0]) - implied + np.pi, 2 * np.pi) - np.pi
        assert np.degrees(np.abs(error[moving])).max() <= 3.0 + 1e-6


def test_odometry_paths_and_bad_requests(corpus, tmp_path):
    path, clips = corpus
    corpus_set = Dataset(path)
    odometry = trajectory_samples(corpus_set, ["lafan-test2"], path="odometry")
    assert len(odometry) == 1 and odometry[0].labels["path"] == "odometry"
    yaw0 = float(yaw_of(clips[2].root_quat[0]))
    assert abs(math.remainder(float(yaw_of(odometry[0].motion.root_quat[0])) - yaw0, 2 * math.pi)) < 1e-6
    assert len(trajectory_samples(corpus_set, ["lafan-test"], min_path=0.0)) == 3  # standing kept when asked
    with pytest.raises(UniactInputError, match="no clips of source"):
        trajectory_samples(corpus_set, ["nowhere"])
    with pytest.raises(UniactInputError, match="'root' or 'odometry'"):
        trajectory_samples(corpus_set, path="sideways")
    with pytest.raises(UniactInputError, match="no locomotion clip travels"):
        write_trajectory_pairs(path, tmp_path / "none", min_path=100.0, say=lambda _: None)
    with pytest.raises(UniactInputError, match="not over it"):
        write_trajectory_pairs(path, path, say=lambda _: None)


def test_cli(corpus, tmp_path):
    path, _ = corpus
    done = run_cli("data", "trajectory-pairs", str(path), "--out", str(tmp_path / "pairs"))
    assert done.returncode == 0, done.stderr
    assert "train: 2 clips" in done.stdout and "test: 1 clips" in done.stdout
    bad = run_cli("data", "trajectory-pairs", str(path), "--out", str(tmp_path / "x"), "--min-path", "100")
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "no locomotion clip" in bad.stderr
