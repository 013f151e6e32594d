"""`uniact bench trackers` / `tracking_table`: the Table 2 analog on a tiny dataset, raw and +FSQ."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import run_cli, wave
from conftest import wheel_available as _wheel_available

from uniact_core.evaluation.tracking.references import CATEGORIES, SETTINGS, corrupt, through_fsq
from uniact_core.evaluation.tracking.report import markdown
from uniact_core.evaluation.tracking.table import tracking_table
from uniact_core.motion import MotionClip
from uniact_core.sim.metrics import PERFORMED_MPJPE_CM

TRACKERS = ["pd", "beyondmimic"]




DANCE = _wheel_available()


@pytest.fixture(scope="module")
def bench_inputs(tmp_path_factory):
    """A tiny 3-category dataset, one imported unseen clip and a barely trained 48-code tokenizer
    (the route's plumbing is under test, not the tokenizer's quality)."""
    from uniact_fsq.training import train_tokenizer, training_config
    from uniact_ua_net_mini.synth import synthesize

    root = tmp_path_factory.mktemp("bench")
    data = synthesize(root / "tiny", "tiny", seed=0, log=lambda *_: None)
    unseen = root / "unseen"
    unseen.mkdir()
    wave("left", 2.5, np.random.default_rng(1)).save(unseen / "wave.npz")
    rng = np.random.default_rng(0)
    features = [wave(side, 2.5, rng).dof_pos for side in ("left", "right") * 4]
    config = training_config(levels=(4, 4, 3), hidden=16, steps=20, batch_size=4, window=16, seed=0, lr=1e-3)
    tokenizer = root / "tokenizer"
    train_tokenizer("motion", features, features[:2], 30.0, config, tokenizer)
    return data, unseen, tokenizer


@pytest.fixture(scope="module")
def table(bench_inputs):
    from uniact_motion import MotionTokenizer

    data, unseen, tokenizer = bench_inputs
    return tracking_table(
        data, TRACKERS, noise_scales=(0, 8), fsq=True, tokenizer=MotionTokenizer(checkpoint=tokenizer), clips=2,
        seconds=2.0, unseen_dir=unseen, unseen_dance=DANCE, unseen_clips=1, workers=1, seed=0,
    )  # fmt: skip


def _finite(x) -> bool:
    return x is not None and math.isfinite(x)


def test_table_has_every_method_and_setting(table):
    assert set(table) == {"config", "made", "units", "table", "by_scale", "sweep", "by_source", "runs"}
    assert table["units"]["joint_vel_err_rad_s"] == "rad/s"
    methods = [row["method"] for row in table["table"]]
    assert methods == ["pd", "pd + FSQ", "beyondmimic", "beyondmimic + FSQ"]
    for row in table["table"]:
        for setting in SETTINGS:
            cell = row[setting]
            assert cell["n"] > 0, (row["method"], setting)
            assert 0.0 <= cell["success_rate"] <= 100.0
            assert 0 <= cell["falls"] <= cell["n"]
            assert _finite(cell["mpjpe_cm"]) and 0.0 < cell["mpjpe_cm"] < 100.0
            assert _finite(cell["joint_vel_err_rad_s"]) and 0.0 <= cell["joint_vel_err_rad_s"] < 50.0
            assert _finite(cell["body_vel_err_cm_s"]) and cell["body_vel_err_cm_s"] >= 0.0
    # (a) only counts the noisy references: clips=2 test clips of each category (the tiny world has
    # 11 text, 2 music, 2 trajectory test clips), one scale
    assert table["table"][0]["low_quality"]["n"] == 6
    assert table["table"][0]["unseen"]["n"] == (2 if DANCE else 1)
    # sweep: every tracker x route x category x scale
    keys = {(s["tracker"], s["route"], s["category"], s["noise_scale"]) for s in table["sweep"]}
    assert keys == {(t, r, c, s) for t in TRACKERS for r in ("raw", "fsq") for c in CATEGORIES for s in (0.0, 8.0)}
    assert {(s["tracker"], s["route"], s["noise_scale"]) for s in table["by_scale"]} == {
        (t, r, s) for t in TRACKERS for r in ("raw", "fsq") for s in (0.0, 8.0)
    }


def test_numbers_are_sane(table):
    runs = table["runs"]
    assert all(0 < r["frames"] <= 100 for r in runs)  # 2 s at 50 Hz
    assert all((r["fall_time_s"] > 0) == r["fell"] for r in runs)
    # success means the motion was performed: up, and close to the clean reference
    assert all(r["success"] == (not r["fell"] and r["mpjpe_cm"] < PERFORMED_MPJPE_CM) for r in runs)
    assert all(r["no_fall"] == (not r["fell"]) for r in runs)
    # the learned tracker keeps the robot up on clean training clips, the PD baseline does not
    row = {r["method"]: r for r in table["table"]}
    assert row["beyondmimic"]["reconstruction"]["success_rate"] > row["pd"]["reconstruction"]["success_rate"]
    # noise x8 fed raw shakes the learned tracker's joints far more than the clean reference does
    scale = {(s["tracker"], s["route"], s["noise_scale"]): s for s in table["by_scale"]}
    noisy, clean = scale["beyondmimic", "raw", 8.0], scale["beyondmimic", "raw", 0.0]
    assert noisy["joint_vel_err_rad_s"] > 2 * clean["joint_vel_err_rad_s"]
    text = markdown(table)
    for piece in ("Table 2 analog", "beyondmimic + FSQ", "(a) MPJPE cm", "(c) Suc. %", "(c) no fall %", "×8", "rad/s"):
        assert piece in text


def test_noise_is_seeded_per_clip_and_fsq_keeps_length(bench_inputs):
    from uniact_motion import MotionTokenizer

    clip = wave("right", 2.0, np.random.default_rng(0))
    a, b = corrupt(clip, 8, 0, "x"), corrupt(clip, 8, 0, "x")
    assert np.array_equal(a.dof_pos, b.dof_pos) and not np.array_equal(a.dof_pos, clip.dof_pos)
    assert not np.array_equal(a.dof_pos, corrupt(clip, 8, 0, "y").dof_pos)
    assert not np.array_equal(a.dof_pos, corrupt(clip, 8, 1, "x").dof_pos)
    assert corrupt(clip, 0, 0, "x") is clip
    odd = MotionClip(clip.dof_pos[:59], 30.0)
    decoded = through_fsq(MotionTokenizer(checkpoint=bench_inputs[2]), odd)
    assert decoded.num_frames == 59 and decoded.fps == 30.0
    assert not np.allclose(decoded.dof_pos, odd.dof_pos)


def test_cli_end_to_end_matches_api(bench_inputs, table, tmp_path):
    data, unseen, tokenizer = bench_inputs
    json_out, md_out = tmp_path / "bench.json", tmp_path / "bench.md"
    key = lambda r: (r["tracker"], r["route"], r["setting"], r["category"], r["clip"], r["noise_scale"])
    proc = run_cli(
        "bench", "trackers", "--data", str(data), "--trackers", ",".join(TRACKERS), "--noise-scale", "0,8", "--fsq",
        "--tokenizer", str(tokenizer), "--variant", f"again={tokenizer}", "--clips", "1", "--seconds", "2", "--unseen", str(unseen),
        "--unseen-clips", "1", *([] if DANCE else ["--no-dance"]), "--workers", "2",
        "--json-out", str(json_out), "--md-out", str(md_out),
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads(json_out.read_text())
    assert [row["method"] for row in result["table"]] == [
        "pd", "pd + FSQ", "pd + FSQ (again)", "beyondmimic", "beyondmimic + FSQ", "beyondmimic + FSQ (again)"
    ]  # fmt: skip
    assert "beyondmimic + FSQ (again)" in md_out.read_text() and "Table 2 analog" in proc.stdout
    assert result["config"]["variants"]["again"]["codebook_size"] == 48
    # a variant route through the same checkpoint reproduces the fsq route run for run
    variant = {key(r): r for r in result["runs"] if r["route"] == "fsq:again"}
    for r in (r for r in result["runs"] if r["route"] == "fsq"):
        twin = variant[(r["tracker"], "fsq:again", *key(r)[2:])]
        assert (twin["fell"], twin["mpjpe_cm"]) == (r["fell"], r["mpjpe_cm"])
    # deterministic: 2 worker processes give the in-process numbers for the same clips
    api = {key(r): r for r in table["runs"]}
    shared = [r for r in result["runs"] if key(r) in api]
    assert len(shared) >= len(result["runs"]) // 2
    for r in shared:
        for metric in ("frames", "fell", "mpjpe_cm", "joint_vel_err_rad_s"):
            assert r[metric] == pytest.approx(api[key(r)][metric], rel=1e-9, abs=1e-9), (key(r), metric)


def test_an_interrupted_benchmark_resumes_run_for_run(bench_inputs, table, monkeypatch, tmp_path):
    from uniact_motion import MotionTokenizer

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path / "cache"))
    data, unseen, tokenizer = bench_inputs
    kwargs = {"noise_scales": (0, 8), "fsq": True, "tokenizer": MotionTokenizer(checkpoint=tokenizer), "clips": 2, "seconds": 2.0,
                  "unseen_dir": unseen, "unseen_dance": DANCE, "unseen_clips": 1, "workers": 1, "seed": 0}  # fmt: skip
    calls = []

    def stop_at_five(done: int, total: int) -> None:
        calls.append(done)
        if done == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        tracking_table(data, TRACKERS, **kwargs, progress=stop_at_five)
    seen = []
    resumed = tracking_table(data, TRACKERS, **kwargs, progress=lambda done, total: seen.append(done))
    assert seen[0] == 5  # the five finished runs were not run again
    assert resumed["runs"] == table["runs"]
    assert not any((tmp_path / "cache" / "resume").iterdir())


def test_unseen_set_from_a_dataset_is_its_held_out_sources_only(tmp_path):
    from uniact_core.dataset.format import Sample, write_dataset
    from uniact_core.evaluation.tracking.references import unseen_references

    rng = np.random.default_rng(0)
    samples, splits = [], {}
    for name, split in (("train-src", "train"), ("test-src", "test"), ("eval-src", "eval")):
        clip = MotionClip(0.1 * rng.standard_normal((75, 29)), 30.0)  # 2.5 s: two 1 s pieces each
        samples.append(Sample("motion", name, clip, labels={"source": name}))
        splits[f"motion:{name}"] = split
    data = write_dataset(tmp_path / "real", samples, {"name": "real"}, seed=0, splits=splits)
    refs = unseen_references(1.0, data, dance=False)
    assert sorted({r.category for r in refs}) == ["eval-src", "test-src"]
    assert len(refs) == 4 and all(r.clean.num_frames == 30 for r in refs)
