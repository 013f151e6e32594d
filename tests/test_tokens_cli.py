"""`uniact tokenize` / `uniact detokenize` through the real CLI and the shipped motion tokenizer."""

import numpy as np
from conftest import run_cli

from uniact_core.motion import MotionClip


def _clip(tmp_path):
    t = np.arange(60)[:, None] / 30.0
    dof = 0.3 * np.sin(2 * np.pi * 0.5 * t + np.arange(29)[None, :] * 0.2)
    path = tmp_path / "clip.npz"
    MotionClip(dof, 30.0).save(path)
    return path, dof


def test_motion_round_trip_local_and_global(tmp_path):
    path, _ = _clip(tmp_path)
    codes, ids = tmp_path / "codes.npy", tmp_path / "ids.npy"
    assert run_cli("tokenize", "--modality", "motion", str(path), "--out", str(codes)).returncode == 0
    assert run_cli("tokenize", "--modality", "motion", str(path), "--out", str(ids), "--global").returncode == 0
    from uniact_core.plugins import get_registry

    tokenizer = get_registry().modality("motion")
    expected_codes = tokenizer.encode(MotionClip.load(path))
    expected = tokenizer.decode(expected_codes).dof_pos
    local, glob = np.load(codes), np.load(ids)
    assert (local == expected_codes).all()
    assert local.dtype == np.int64 and len(local) == 30  # 15 tokens/s
    assert local.max() < 15_360 and (glob - local == glob[0] - local[0]).all() and glob.min() >= 15_360
    for source, flag in ((codes, ()), (ids, ("--global",))):
        out = tmp_path / f"back-{source.stem}.npz"
        result = run_cli("detokenize", "--modality", "motion", str(source), "--out", str(out), *flag)
        assert result.returncode == 0, result.stderr
        back = MotionClip.load(out)
        assert back.num_frames == 60
        assert np.allclose(back.dof_pos, expected, atol=1e-5)  # the CLI decodes exactly what the API does


def test_bad_inputs_are_one_line(tmp_path):
    path, _ = _clip(tmp_path)
    garbage = tmp_path / "x.npy"
    garbage.write_text("not numpy")
    wide = tmp_path / "wide.npy"
    np.save(wide, np.zeros((2, 3), np.int64))
    out_of_range = tmp_path / "big.npy"
    np.save(out_of_range, np.array([10**7]))
    cases = [
        ("tokenize", "--modality", "nope", str(path), "--out", str(tmp_path / "a.npy")),
        ("tokenize", "--modality", "motion", str(path), "--out", str(tmp_path / "a.txt")),
        ("detokenize", "--modality", "motion", str(garbage), "--out", str(tmp_path / "b.npz")),
        ("detokenize", "--modality", "motion", str(path), "--out", str(tmp_path / "b.npz")),
        ("detokenize", "--modality", "motion", str(wide), "--out", str(tmp_path / "b.npz")),
        ("detokenize", "--modality", "motion", str(out_of_range), "--out", str(tmp_path / "b.npz")),
        ("detokenize", "--modality", "motion", str(out_of_range), "--global", "--out", str(tmp_path / "b.npz")),
        ("detokenize", "--modality", "trajectory", str(wide), "--out", str(tmp_path / "b.npz")),
    ]
    for args in cases:
        result = run_cli(*args)
        assert result.returncode == 2, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr, args
    assert not (tmp_path / "b.npz").exists()
