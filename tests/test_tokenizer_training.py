"""`uniact train tokenizer`'s loop: checkpoints are atomic and complete, runs resume, denoising works."""

import json

import numpy as np
import pytest
import torch
from uniact_fsq.training import train_tokenizer, training_config
from uniact_motion import MotionTokenizer

from uniact_core.errors import MissingCheckpointError, UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def clips(n=12, seed=0):
    rng = np.random.default_rng(seed)
    spec = g1()
    out = []
    for _ in range(n):
        t = np.arange(90) / 30
        dof = spec.default_pos + 0.3 * np.sin(2 * np.pi * rng.uniform(0.3, 1.5) * t[:, None] + rng.uniform(0, 6, 29))
        out.append(spec.clip(dof).astype(np.float32))
    return out


def config(**kw):
    base = {"levels": (4, 4, 3), "hidden": 16, "batch_size": 4, "window": 32, "lr": 1e-3, "seed": 0, "eval_every": 20, "checkpoint_every": 20}
    return training_config(**{**base, **kw})


def test_checkpoint_loads_into_the_plugin(tmp_path):
    data = clips()
    metrics = train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "tok")
    assert set(metrics) == {"mse", "codes_used", "perplexity"}
    saved = json.loads((tmp_path / "tok" / "config.json").read_text())
    assert saved["trained"]["steps"] == 40 and saved["fsq"]["levels"] == [4, 4, 3]
    tok = MotionTokenizer(checkpoint=tmp_path / "tok")
    assert tok.codebook_size == 48
    codes = tok.encode(MotionClip(data[0], 30.0))
    assert len(codes) == 45 and codes.max() < 48
    assert tok.decode(codes).num_frames == 90
    assert not list((tmp_path / "tok").glob(".ckpt.*"))  # no half-written checkpoint left


def test_rerun_resumes_and_matches_an_uninterrupted_run(tmp_path):
    data = clips()
    train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "a")

    def interrupt(step, _metrics):
        if step == 27:  # killed between two checkpoints (the last one was at step 20)
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "b", progress=interrupt)
    assert not (tmp_path / "b" / "config.json").exists()
    with pytest.raises(UniactInputError, match="another configuration"):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=40, hidden=8), tmp_path / "b")
    resumed = train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "b")
    full = json.loads((tmp_path / "a" / "config.json").read_text())["trained"]["val"]
    assert resumed["mse"] == pytest.approx(full["mse"], rel=1e-4)


def test_denoising_training_runs(tmp_path):
    data = clips()
    metrics = train_tokenizer("motion", data, data[:2], 30.0, config(steps=20, denoise=1.0), tmp_path / "d")
    assert np.isfinite(metrics["mse"])


def test_untrained_plugin_names_the_command(tmp_path):
    with pytest.raises(MissingCheckpointError, match="uniact train tokenizer motion"):
        MotionTokenizer(checkpoint=tmp_path / "nothing").encode(MotionClip(clips(1)[0], 30.0))


def test_cli_trains_on_several_datasets_with_augmentation_and_never_on_eval_clips(tmp_path):
    """`uniact train tokenizer motion --data A --data B --augment`: both datasets' train clips are
    used, test clips validate, and an "eval" clip (the real corpus's evaluation clip) is never read."""
    from conftest import run_cli

    from uniact_core.dataset.format import Sample, write_dataset

    def dataset(name, n, eval_clip=False):
        samples = [Sample("motion", f"{name}{i}", MotionClip(c, 30.0)) for i, c in enumerate(clips(n, seed=len(name)))]
        splits = {f"motion:{name}{i}": ("test" if i == 0 else "train") for i in range(n)}
        if eval_clip:  # a clip whose joints are NaN-free but absurd: training on it would show in the stats
            samples.append(Sample("motion", "held", MotionClip(np.full((90, 29), 0.0) + g1().upper, 30.0)))
            splits["motion:held"] = "eval"
        return write_dataset(tmp_path / name, samples, {"name": name, "scale": "test"}, seed=0, splits=splits)

    a, b = dataset("a", 5), dataset("bb", 4, eval_clip=True)
    out = tmp_path / "tok"
    result = run_cli("train", "tokenizer", "motion", "--data", str(a), "--data", str(b), "--augment", "--out", str(out),
                     "--steps", "6", "--hidden", "16", "--levels", "4,4,3", "--batch-size", "4", "--window", "32",
                     "--denoise", "0.5", "--denoise-scale", "1", "--snapshot-every", "3")
    assert result.returncode == 0, result.stderr
    # the snapshot at step 3 is a checkpoint of its own, and says it is part of a 6-step schedule
    snapshot = json.loads((out / "step_3" / "config.json").read_text())["trained"]
    assert snapshot["steps"] == 3 and snapshot["schedule_steps"] == 6
    assert MotionTokenizer(checkpoint=out / "step_3").encode(MotionClip(clips(1)[0], 30.0)).size > 0
    assert not (out / "step_6").exists() and not (out / "step_0").exists()  # the final checkpoint is OUT itself
    saved = json.loads((out / "config.json").read_text())
    trained = saved["trained"]
    assert trained["train_clips"] == 4 + 3 and trained["val_clips"] == 2 and trained["augment"] is True
    assert trained["data"] == [str(a), str(b)]
    assert trained["denoise"] == 0.5 and trained["denoise_max_scale"] == 1.0
    stats = np.load(out / "stats.npz")
    expected = np.concatenate([c for i, c in enumerate(clips(5, seed=1)) if i] + [c for i, c in enumerate(clips(4, seed=2)) if i])
    assert np.allclose(stats["mean"], expected.mean(axis=0), atol=1e-5)  # the eval clip is not in the statistics
    # motion normalises every joint by one scale (the RMS of the joints' stds), recorded in the checkpoint
    per_joint = expected.std(axis=0)
    assert trained["scale_sharing"] == 1.0
    assert np.allclose(stats["std"], np.sqrt((per_joint**2).mean()), rtol=1e-4)
    assert trained["lr"] == pytest.approx(3e-4)


def test_scale_sharing_runs_from_each_features_own_std_to_one_common_scale():
    from uniact_fsq.training import _shared_scale, _stats

    rng = np.random.default_rng(0)
    x = rng.standard_normal((500, 3)) * np.array([0.01, 0.1, 1.0])
    _, std = _stats([x[:200], x[200:]])
    own, shared, half = (_shared_scale(std, sharing) for sharing in (0.0, 1.0, 0.5))
    common = np.sqrt((x.std(axis=0) ** 2).mean())
    assert np.allclose(own, x.std(axis=0), rtol=1e-4)
    assert np.allclose(shared, common, rtol=1e-4) and np.ptp(shared) == 0
    assert np.allclose(half, np.sqrt(x.std(axis=0) * common), rtol=1e-4)  # the geometric mean of the two


def test_a_run_resumed_at_a_snapshot_step_writes_that_snapshot_first(tmp_path):
    """A run started without --snapshot-every and resumed with it at step 20 of 40 gives step_20 the
    very model the interrupted run had there, so recipes already under way can be compared."""
    data = clips()

    def interrupt(step, _):
        if step == 20:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "run", progress=interrupt)
    state = torch.load(tmp_path / "run" / "train_state.pt", weights_only=False)
    train_tokenizer("motion", data, data[:2], 30.0, config(steps=40, snapshot_every=20), tmp_path / "run")
    snapshot = json.loads((tmp_path / "run" / "step_20" / "config.json").read_text())["trained"]
    assert snapshot["steps"] == 20 and snapshot["schedule_steps"] == 40
    weights = torch.load(tmp_path / "run" / "step_20" / "model.pt")
    assert all(np.allclose(weights[k].float().numpy(), v.half().float().numpy()) for k, v in state["model"].items())


def test_augment_options_reach_the_modality_and_unknown_ones_are_refused(tmp_path):
    tokenizer = MotionTokenizer(checkpoint=tmp_path / "none")
    augment, _ = tokenizer.training_augmentation(waist_swap=0.25)
    assert augment.waist_swap == 0.25
    with pytest.raises(UniactInputError, match="no option 'twist'"):
        tokenizer.training_augmentation(twist=1.0)


def test_motion_error_weights_count_a_waist_error_more_than_a_wrist_error():
    """``--weigh-errors`` for motion: half joint angle, half the body-position change a joint's error
    causes; the waist moves the whole upper body, a wrist roll only its hand."""
    from uniact_core.kinematics import position_sensitivity

    names = list(g1().joint_names)
    effect = position_sensitivity(np.zeros((1, 29)))
    assert effect[names.index("waist_pitch_joint")] > 10 * effect[names.index("left_wrist_roll_joint")]
    assert effect[names.index("left_hip_pitch_joint")] > effect[names.index("left_knee_joint")]
    weights = MotionTokenizer(checkpoint=None).error_weights(clips(3))
    assert weights.shape == (29,) and np.isclose(weights.mean(), 1.0) and (weights >= 0.5).all()


@pytest.mark.parametrize("args, message", [
    (["--augment", "--augment-option", "waist_swap"], "expected NAME=NUMBER"),
    (["--augment-option", "waist_swap=0.3"], "needs --augment"),
    (["--augment", "--augment-option", "twist=1"], "no option 'twist'"),
])  # fmt: skip
def test_bad_augment_options_are_refused_in_one_line(tmp_path, args, message):
    from conftest import run_cli

    result = run_cli("train", "tokenizer", "motion", "--data", str(tmp_path), "--out", str(tmp_path / "t"), *args)
    assert result.returncode == 2 and message in result.stderr and "Traceback" not in result.stderr


def test_error_weights_change_the_loss_and_a_resume_with_other_weights_is_refused(tmp_path):
    data = clips()
    heavy = np.ones(29)
    heavy[0] = 20.0  # one joint's error counts 20x: its reconstruction must get better than unweighted
    plain = train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "plain")
    train_tokenizer("motion", data, data[:2], 30.0, config(steps=40), tmp_path / "heavy", error_weights=heavy)

    def joint_error(out, joint):
        tok = MotionTokenizer(checkpoint=out)
        return np.mean([np.abs(tok.decode_features(tok.encode_features(c))[: len(c), joint] - c[:, joint]).mean() for c in data[:4]])

    assert joint_error(tmp_path / "heavy", 0) < joint_error(tmp_path / "plain", 0)
    assert plain["mse"] > 0
    (tmp_path / "heavy" / "config.json").unlink()  # as if interrupted: only train_state.pt is left
    with pytest.raises(UniactInputError, match="another configuration"):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=60), tmp_path / "heavy")


def test_source_scales_measure_each_windows_error_in_its_own_sources_scale():
    """With ``source_scales`` a source that moves 10x less gets 100x the weight per squared
    normalised error, so its moves count as much as the large source's; one source: weights 1."""
    from uniact_fsq.training import _shared_scale, _stats, source_loss_weights

    rng = np.random.default_rng(0)
    big = [rng.standard_normal((300, 3)) * [1.0, 1.0, 0.5] for _ in range(3)]
    small = [c * 0.1 for c in big]
    _, spread = _stats(big + small)
    scale = _shared_scale(spread, 1.0)
    w = source_loss_weights(big + small, None, np.array([0, 0, 0, 1, 1, 1]), scale, 1.0)
    assert w.shape == (2, 3) and np.allclose(w[1] / w[0], 100.0, rtol=1e-6)
    alone = source_loss_weights(big, None, np.zeros(3, dtype=np.int64), _shared_scale(_stats(big)[1], 0.5), 0.5)
    assert np.allclose(alone, 1.0)


def test_a_run_with_source_scales_trains_and_needs_the_sources(tmp_path):
    data = clips()
    groups = np.array([0] * 6 + [1] * 6)
    train_tokenizer("motion", data, data[:2], 30.0, config(steps=4, source_scales=True), tmp_path / "a", clip_groups=groups)
    assert (tmp_path / "a" / "config.json").is_file()
    with pytest.raises(UniactInputError, match="source of each training clip"):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=4, source_scales=True), tmp_path / "b")


def test_statistics_from_one_source_normalise_every_input(tmp_path):
    data = clips()
    groups = np.array([0] * 6 + [1] * 6)
    train_tokenizer("motion", data, data[:2], 30.0, config(steps=2, stats_source=1), tmp_path / "a", clip_groups=groups)
    stats = np.load(tmp_path / "a" / "stats.npz")
    assert np.allclose(stats["mean"], np.concatenate(data[6:]).mean(axis=0), atol=1e-5)
    with pytest.raises(UniactInputError, match="no training clips in source 2"):
        train_tokenizer("motion", data, data[:2], 30.0, config(steps=2, stats_source=2), tmp_path / "b", clip_groups=groups)


def test_help_shows_the_defaults_that_options_describe_in_words():
    """Square brackets in a help text are rich markup to typer and vanish; the words must not."""
    from conftest import run_cli

    shown = " ".join(run_cli("train", "tokenizer", "--help", env={"COLUMNS": "400"}).stdout.split())
    assert "(default: by duration)" in shown and "(default: the modality's)" in shown
