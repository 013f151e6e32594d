"""`uniact eval generation` on the tiny trained world: every row and metric is produced and sane."""

import numpy as np
import pytest


@pytest.fixture(scope="module")
def tiny_evaluator(trained, tmp_path_factory):
    from uniact_core.evaluation.evaluator import EvaluatorConfig, train_evaluator

    root, _, _ = trained
    out = tmp_path_factory.mktemp("evaluator")
    config = EvaluatorConfig(steps=40, batch_size=8, d_model=32, ff_dim=64, latent_dim=16, text_hidden=32, modalities=("text",))
    train_evaluator(root / "data", out, config, log=None)
    return out


def test_table1_rows_and_metrics(trained, tiny_evaluator, tmp_path):
    from uniact_core.evaluation.generation import evaluate_generation, markdown, write_outputs

    root, registry, _ = trained
    result = evaluate_generation(root / "data", {"ours": root / "gen"}, tiny_evaluator, clips=8, seconds=3.0,
                                 replications=3, modalities=("text",), progress=lambda *_: None, registry=registry)  # fmt: skip
    table = result["tables"]["text"]
    assert list(table) == ["ground truth", "retrieval", "ours"]
    assert table["ground truth"]["fid"] == pytest.approx(0.0, abs=1e-6)
    for row in table.values():
        assert 0.0 <= row["r1"][0] <= row["r2"][0] <= row["r3"][0] <= 1.0
        assert np.isfinite(row["fid"]) and row["mm_dist"] >= 0
    # Multimodality: only generators have it, and sampling gives different motions per seed
    assert "multimodality" not in table["retrieval"] and table["ours"]["multimodality"][0] > 0
    write_outputs(result, tmp_path / "t.json", tmp_path / "t.md")
    text = (tmp_path / "t.md").read_text()
    assert "| text | retrieval |" in text and text == markdown(result) + "\n"


def test_an_interrupted_evaluation_resumes_with_the_same_numbers(trained, tiny_evaluator, monkeypatch, tmp_path):
    from uniact_core.evaluation.generation import evaluate_generation

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path / "cache"))
    root, registry, _ = trained
    args = (root / "data", {"ours": root / "gen"}, tiny_evaluator)
    kwargs = {"clips": 6, "seconds": 2.0, "replications": 2, "tracker": "pd", "modalities": ("text",), "registry": registry}

    def stop_after_generation(message: str) -> None:
        if "generated" in message:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        evaluate_generation(*args, **kwargs, progress=stop_after_generation)
    assert any((tmp_path / "cache" / "resume").iterdir())
    said: list[str] = []
    resumed = evaluate_generation(*args, **kwargs, progress=said.append)
    # the interruption came after the generations, before the repeats and the tracker rollouts
    assert f"resumed {resumed['cases']['text']} finished pieces of an interrupted run" in said
    assert not any((tmp_path / "cache" / "resume").iterdir())  # removed once complete
    fresh = evaluate_generation(*args, **kwargs, progress=lambda *_: None, resume=False)
    assert resumed["tables"] == fresh["tables"]
    assert 0.0 <= fresh["tables"]["text"]["ours"]["success_pct"] <= 100.0


def test_kinematic_root_follows_the_dataset_walks(tmp_path):
    """The stance-foot odometry used for root error stays within a metre (RMS) of the synthesized
    root paths: its error on ground truth is the floor of the root-error column."""
    from uniact_ua_net_mini.synth import synthesize

    from uniact_core.dataset import Dataset
    from uniact_core.evaluation.generation import Case, root_error
    from uniact_core.rotations import yaw_of

    data = Dataset(synthesize(tmp_path / "d", "tiny", seed=0, log=lambda *_: None))
    errors = []
    for record in data.select("trajectory"):
        clip = data.motion(record)
        case = Case(record, clip, target_path=clip.root_pos[:, :2], start_yaw=float(yaw_of(clip.root_quat[0])))
        errors.append(root_error(clip, case))
    assert np.median(errors) < 1.0, errors
