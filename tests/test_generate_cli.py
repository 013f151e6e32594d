"""`uniact generate` with the shipped demo model, every condition type and the composition."""

import json

import numpy as np
import pytest
import soundfile
from conftest import ROOT, run_cli

from uniact_core.motion import MotionClip
from uniact_core.robot import g1

pytestmark = pytest.mark.skipif(not (ROOT / "models" / "generator" / "generator.json").is_file(), reason="no shipped generator")


def check(path):
    clip = MotionClip.load(path)
    spec = g1()
    assert clip.fps == 30.0 and clip.num_frames >= 2
    assert np.all(clip.dof_pos >= spec.lower - 1e-5) and np.all(clip.dof_pos <= spec.upper + 1e-5)
    return clip


def test_text(tmp_path):
    result = run_cli("generate", "--text", "wave the right hand", "--seconds", "4", "--seed", "3", "--out", str(tmp_path / "a.npz"))
    assert result.returncode == 0, result.stderr
    assert "tokens/s" in result.stdout and "first token" in result.stdout
    assert check(tmp_path / "a.npz").duration <= 4.0 + 1e-6


def test_trajectory_music_and_compose(tmp_path):
    (tmp_path / "path.json").write_text(json.dumps({"waypoints": [[0, 0], [2, 0], [2, 2]], "speed": 0.7}))
    result = run_cli("generate", "--trajectory", str(tmp_path / "path.json"), "--out", str(tmp_path / "walk.npz"))
    assert result.returncode == 0, result.stderr
    walk = check(tmp_path / "walk.npz")
    assert walk.duration == pytest.approx(4 / 0.7, abs=0.5)  # a timed condition fixes the length

    sr = 22_050
    t = np.arange(4 * sr) / sr
    beats = (np.sin(2 * np.pi * 2 * t) > 0.99).astype(float) * np.sin(2 * np.pi * 900 * t)
    soundfile.write(tmp_path / "song.wav", (0.3 * np.sin(2 * np.pi * 220 * t) + beats).astype(np.float32), sr)
    result = run_cli("generate", "--music", str(tmp_path / "song.wav"), "--out", str(tmp_path / "dance.npz"))
    assert result.returncode == 0, result.stderr
    assert check(tmp_path / "dance.npz").duration == pytest.approx(4.0, abs=0.2)

    result = run_cli("generate", "--text", "raise both arms", "--trajectory", str(tmp_path / "path.json"), "--compose",
                     "--out", str(tmp_path / "both.npz"))  # fmt: skip
    assert result.returncode == 0, result.stderr
    both = check(tmp_path / "both.npz")
    lower = g1().lower_body
    np.testing.assert_allclose(both.dof_pos[:, lower], walk.dof_pos[: both.num_frames, lower], atol=1e-5)


def test_bad_instructions(tmp_path):
    result = run_cli("generate", "--out", str(tmp_path / "x.npz"))
    assert result.returncode == 2 and "give at least one instruction" in result.stderr
    result = run_cli("generate", "--text", "   ", "--out", str(tmp_path / "x.npz"))
    assert result.returncode == 2 and "empty" in result.stderr
    (tmp_path / "nan.json").write_text('{"positions": [[0, 0], [NaN, 1]], "fps": 5}')
    result = run_cli("generate", "--trajectory", str(tmp_path / "nan.json"), "--out", str(tmp_path / "x.npz"))
    assert result.returncode == 2 and "NaN" in result.stderr
    assert not (tmp_path / "x.npz").exists()
