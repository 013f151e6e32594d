import json
import math

import numpy as np
import pytest
from uniact_trajectory import Trajectory, TrajectoryTokenizer

from uniact_core.errors import UniactInputError


@pytest.fixture
def tok():
    return TrajectoryTokenizer()


def line(n, fps=30.0, speed=1.0, heading=0.0):
    s = np.arange(n) / fps * speed
    return np.stack([s * math.cos(heading), s * math.sin(heading)], axis=1)


def test_straight_line_is_all_zero(tok):
    codes = tok.encode((line(301, heading=1.0), 30.0))
    assert len(codes) == 50 and set(codes.tolist()) == {0}
    assert tok.codebook_size == 60 and tok.token_rate == 5.0


def test_turns_are_binned_in_6_degrees(tok):
    # A 5 FPS polyline turning left 12 degrees, then right 30 degrees.
    headings = np.radians([0, 0, 12, 12, -18, -18])
    steps = 0.2 * np.stack([np.cos(headings), np.sin(headings)], axis=1)
    path = np.concatenate([[[0, 0]], np.cumsum(steps, axis=0)])
    assert tok.encode((path, 5.0)).tolist() == [0, 0, 2, 0, 55, 0]


def test_gentle_turns_are_not_lost_in_rounding(tok):
    # A 5 m circle at 1 m/s turns 2.3° per 5 FPS sample, less than half a bin: each change rounded
    # on its own would encode a straight line. The codes' heading must follow the circle.
    t = np.arange(0, 20, 1 / 30)
    path = 5.0 * np.stack([np.sin(t / 5.0), 1 - np.cos(t / 5.0)], axis=1)
    codes = tok.encode((path, 30.0))
    signed = np.where(codes > 30, codes - 60, codes)
    true = np.degrees((np.arange(1, len(codes) + 1) - 0.5) / 5.0 / 5.0)  # chord i spans samples i-1, i
    implied = true[0] + np.cumsum(signed) * 6.0  # no start heading given: the first chord sets it
    assert np.abs(implied - true).max() <= 3.0 + 1e-6
    decoded = tok.decode(codes, step_length=0.2).positions
    assert np.linalg.norm(decoded[-1] - path[-1]) < 0.5  # the walk ends where the circle does


def test_reversal_and_standing_still(tok):
    path = np.concatenate([line(11, fps=5), line(11, fps=5)[::-1][1:], np.zeros((10, 2))])
    codes = tok.encode((path, 5.0)).tolist()
    assert codes[10] == 30  # turn back
    assert set(codes[11:]) == {0}  # walking back, then standing: no spurious turns


def test_nan_and_short_paths_are_errors(tok):
    path = line(30)
    path[7] = np.nan
    with pytest.raises(UniactInputError, match="NaN .* point 7"):
        tok.encode((path, 30.0))
    with pytest.raises(UniactInputError, match="at least 2 points"):
        tok.encode((line(1), 30.0))
    with pytest.raises(UniactInputError, match="0.2 s is needed"):
        tok.encode((line(3), 30.0))
    with pytest.raises(UniactInputError, match="fps"):
        tok.encode((line(30), -1.0))


def test_any_rate_is_resampled_to_5fps(tok):
    for fps in (5.0, 30.0, 120.0):
        n = int(10 * fps) + 1
        assert len(tok.encode((line(n, fps=fps), fps))) == 50


def test_streaming_equals_offline_for_long_paths(tok):
    t = np.arange(0, 600, 1 / 30)  # 10 minutes at 30 Hz
    path = np.stack([np.cos(t / 20) * 8 + 0.01 * t, np.sin(t / 13) * 5], axis=1)
    offline = tok.encode((path, 30.0))
    chunks = [path[i : i + 997] for i in range(0, len(path), 997)]
    streamed = np.concatenate(list(tok.encode_stream(chunks, 30.0)))
    np.testing.assert_array_equal(streamed, offline)


def test_decode_rebuilds_exact_bin_paths(tok):
    rng = np.random.default_rng(1)
    codes = rng.integers(-3, 4, size=40) % 60
    path = tok.decode(codes, step_length=0.2, heading=0.3)
    assert len(path.positions) == 41
    np.testing.assert_array_equal(tok.encode(Trajectory(path.positions, 5.0, heading=0.3)), codes)


def test_file_formats(tok, tmp_path):
    (tmp_path / "a.json").write_text(json.dumps({"waypoints": [[0, 0], [2, 0], [2, 2]], "speed": 1.0}))
    codes = tok.encode(tmp_path / "a.json")
    assert codes.sum() == 15 and len(codes) == 20  # one 90 degree left turn, 4 m at 1 m/s
    (tmp_path / "b.csv").write_text("t,x,y\n0,0,0\n0.5,0.5,0\n1.0,1.0,0\n2.0,2.0,0\n")
    assert tok.encode(tmp_path / "b.csv").tolist() == [0] * 10
    (tmp_path / "c.csv").write_text("x,y,speed\n0,0,0.5\n1,0,0.5\n")
    assert len(tok.encode(tmp_path / "c.csv")) == 10
    (tmp_path / "d.csv").write_text("t,x,y\n0,0,0\n0,1,0\n")
    with pytest.raises(UniactInputError, match="increase strictly"):
        tok.encode(tmp_path / "d.csv")
    (tmp_path / "e.json").write_text("{broken")
    with pytest.raises(UniactInputError, match="cannot read trajectory"):
        tok.encode(tmp_path / "e.json")
    with pytest.raises(UniactInputError, match="not found"):
        tok.encode(tmp_path / "missing.json")


SPEED_CODES = "models/tokenizers/trajectory-speed"


@pytest.fixture
def speed_tok():
    from pathlib import Path

    return TrajectoryTokenizer().at(Path(__file__).resolve().parents[1] / SPEED_CODES)


@pytest.mark.parametrize(("speed", "speed_bin"), [(0.05, 0), (0.2, 1), (0.6, 3), (0.9, 4), (1.05, 5), (1.8, 5)])
def test_speed_codes_carry_the_speed_bin(speed_tok, speed, speed_bin):
    codes = speed_tok.encode((line(301, speed=speed, heading=0.4), 30.0))
    assert speed_tok.codebook_size == 360
    assert set((codes // 60).tolist()) == {speed_bin} and set((codes % 60).tolist()) == {0}


def test_speed_codes_decode_to_paths_that_encode_back(speed_tok):
    rng = np.random.default_rng(3)
    turns = rng.integers(-3, 4, size=40) % 60
    bins = rng.integers(1, 6, size=40)
    codes = bins * 60 + turns
    path = speed_tok.decode(codes, heading=0.3)
    steps = np.linalg.norm(np.diff(path.positions, axis=0), axis=1) * 5.0
    np.testing.assert_allclose(steps, (bins - 0.5) * 0.25)  # each step at its bin's centre speed
    np.testing.assert_array_equal(speed_tok.encode(Trajectory(path.positions, 5.0, heading=0.3)), codes)
    # the paper's codes of the same path are the heading part
    np.testing.assert_array_equal(TrajectoryTokenizer().encode(Trajectory(path.positions, 5.0, heading=0.3)), turns)


def test_speed_codes_are_recorded_by_digest(speed_tok, tmp_path):
    assert TrajectoryTokenizer().weights() is None  # the paper's codes are fixed by code alone
    copy = tmp_path / "codes"
    copy.mkdir()
    (copy / "trajectory.json").write_text(json.dumps({"speed_bins": 6, "speed_bin_width": 0.25}))
    assert TrajectoryTokenizer().at(copy).weights()["sha256"] != speed_tok.weights()["sha256"]  # the text differs


@pytest.mark.parametrize(("text", "message"), [(None, "no trajectory.json"), ("[1]", "expected a JSON object"),
                                               ('{"speed_bins": 2.5}', "whole number"),
                                               ('{"speed_bins": 6, "speed_bin_width": 0}', "speed_bin_width")])  # fmt: skip
def test_bad_speed_code_directories_are_one_line_errors(tmp_path, text, message):
    if text is not None:
        (tmp_path / "trajectory.json").write_text(text)
    with pytest.raises(UniactInputError, match=message):
        TrajectoryTokenizer().at(tmp_path)
