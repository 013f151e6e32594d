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
    write_outputs(result, tmp_path / "t.json", tmp_path / "t.md")
    text = (tmp_path / "t.md").read_text()
    assert "| text | retrieval |" in text and text == markdown(result) + "\n"


def test_kinematic_root_follows_the_dataset_walks(tmp_path):
    """The stance-foot odometry used for root error stays within a metre (RMS) of the synthesized
    root paths: its error on ground truth is the floor of the root-error column."""
    from uniact_core.dataset import Dataset
    from uniact_core.dataset.synth import synthesize
    from uniact_core.evaluation.generation import Case, _yaw, root_error

    data = Dataset(synthesize(tmp_path / "d", "tiny", seed=0, log=lambda *_: None))
    errors = []
    for record in data.select("trajectory"):
        clip = data.motion(record)
        case = Case(record, clip, target_path=clip.root_pos[:, :2], start_yaw=_yaw(clip.root_quat[0]))
        errors.append(root_error(clip, case))
    assert np.median(errors) < 1.0, errors
