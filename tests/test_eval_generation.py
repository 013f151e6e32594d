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


def test_held_out_paraphrases_are_generated_and_checked(trained, tiny_evaluator, monkeypatch, tmp_path):
    """`--held-out paraphrases --modalities none`: only the shipped paraphrase set, every control row,
    with the kinematic checks separating moving arms from the still stance."""
    from uniact_core.errors import UniactInputError
    from uniact_core.evaluation.generation import evaluate_generation, markdown

    monkeypatch.setenv("UNIACT_CACHE", str(tmp_path / "cache"))
    root, registry, _ = trained
    said: list[str] = []
    result = evaluate_generation(root / "data", {"ours": root / "gen"}, tiny_evaluator, seconds=3.0, replications=2,
                                 modalities=("none",), held_out=("paraphrases",), progress=said.append, registry=registry)  # fmt: skip
    assert result["tables"] == {}  # no test-split rows: the held-out set only
    held = result["held_out"]["paraphrases"]
    waves = [e for e in registry.modality("text").held_out_sets()["paraphrases"] if e["labels"]["verb"] == "wave"]
    assert held["instructions"] == len(waves) >= 5  # the tiny world has one class: the others are skipped, and said so
    assert any("no dataset clips of" in s for s in said)
    rows = held["rows"]
    assert list(rows) == ["ours", "ours, template wording", "ground truth", "retrieval", "still stance"]
    assert rows["ground truth"]["part_pct"][0] == 100.0  # every tiny-world clip swings an arm
    assert rows["still stance"]["part_pct"][0] == 0.0 and rows["still stance"]["pass_pct"][0] == 0.0
    for row in rows.values():
        assert 0.0 <= row["pass_pct"][0] <= row["part_pct"][0] <= 100.0
        assert 0.0 <= row["r1"][0] <= row["r3"][0] <= 1.0
    assert "Held-out set `paraphrases` (text)" in markdown(result)
    assert len(held["entries"]) == len(waves) and all("checks" in e for e in held["entries"])
    # the held-out rows sample as the test split's: a search reaches them too
    searched = evaluate_generation(root / "data", {"ours": root / "gen"}, tiny_evaluator, seconds=3.0, replications=2, modalities=("none",),
                                   held_out=("paraphrases",), progress=said.append, registry=registry, search=3)  # fmt: skip
    assert searched["held_out"]["paraphrases"]["rows"]["ours"] != rows["ours"]
    assert searched["held_out"]["paraphrases"]["rows"]["ground truth"] == rows["ground truth"]
    with pytest.raises(UniactInputError, match="no held-out set 'nope'; the plugins ship: paraphrases"):
        evaluate_generation(root / "data", {"ours": root / "gen"}, tiny_evaluator, modalities=("none",),
                            held_out=("nope",), progress=said.append, registry=registry)  # fmt: skip


def test_unknown_held_out_set_is_one_line_and_exit_2(trained):
    from conftest import run_cli

    root, _, _ = trained
    done = run_cli("eval", "generation", "--data", str(root / "data"), "--held-out", "nope", "--modalities", "none")
    assert done.returncode == 2, done.stderr
    lines = (done.stderr + done.stdout).strip().splitlines()
    assert len(lines) == 1 and "no held-out set 'nope'" in lines[0], lines


def test_a_modality_hook_adds_its_task_scores_to_every_row(tiny_evaluator):
    """score() asks the condition's tokenizer for per-clip scores: the music plugin's Beat Align Score
    on click tracks (real librosa), high for dances on the beat and low for the same dances half a
    beat late, with a bootstrap interval, in a task-score table of its own."""
    from test_task_metrics import beat_dance
    from uniact_music.beats import music_beats
    from uniact_music.features import SAMPLE_RATE
    from uniact_music.tokenizer import MusicTokenizer

    from uniact_core.evaluation.evaluator import Evaluator
    from uniact_core.evaluation.generation import Case, markdown, score

    rng = np.random.default_rng(0)
    evaluator = Evaluator.load(tiny_evaluator)
    cases, on, late = [], [], []
    for bpm in (100, 110, 120, 130):
        audio = 0.01 * rng.standard_normal(8 * SAMPLE_RATE).astype(np.float32)
        for c in np.arange(0.3, 7.8, 60.0 / bpm):
            i = int(c * SAMPLE_RATE)
            audio[i : i + 400] += (0.8 * np.exp(-np.arange(400) / 60.0) * rng.standard_normal(400)).astype(np.float32)
        beats = music_beats(audio, SAMPLE_RATE)
        on.append(beat_dance(beats, 8.0))
        late.append(beat_dance(beats, 8.0, lag=30.0 / bpm))
        cases.append(Case(None, on[-1], raw=(audio, SAMPLE_RATE)))
    gt = evaluator.motion_features(on)
    rows = {name: score(MusicTokenizer(), cases, motions, gt, evaluator, 2, 0, None) for name, motions in (("on", on), ("late", late))}
    assert rows["on"]["bas"][0] > 0.8 and rows["late"]["bas"][0] < 0.2
    assert rows["late"]["bas_half_beat"][0] > 0.8  # the control undoes the half-beat lag
    assert rows["on"]["bas"][1] >= 0.0
    text = markdown({"tables": {"music": rows}})
    assert "Task scores, music" in text and "| on |" in text and "bas_half_beat" in text


def test_a_clip_without_side_labels_gets_the_side_its_texts_name():
    """Ground truth of a sided paraphrase: a dataset that labels no sides (an import, the tiny world)
    falls back to the side the clip's own texts name, and to none when they name both or neither."""
    from uniact_core.dataset.format import ClipRecord
    from uniact_core.evaluation.held_out import _clip_side

    def record(texts, labels=None):
        return ClipRecord("c", "text", "g", "test", "c.npz", 60, 2.0, texts=texts, verbs=["wave"], labels=labels or {})

    assert _clip_side(record(["wave the right hand", "raise the right arm and wave"])) == "right"
    assert _clip_side(record(["Wave the LEFT hand."])) == "left"
    assert _clip_side(record(["wave both hands"])) == "both"
    assert _clip_side(record(["wave the left hand, then the right"])) is None
    assert _clip_side(record(["wave hello"])) is None
    # a label wins over the words (UA-Net-mini records the side it made the clip with)
    assert _clip_side(record(["wave the left hand"], {"verb_params": {"side": "right"}})) == "right"


def test_a_test_only_set_is_scored_without_a_retrieval_row(trained, tiny_evaluator, tmp_path):
    """One held-out source (the real corpus's test walks) has no training clips to retrieve from."""
    from uniact_core.dataset import Dataset
    from uniact_core.dataset.format import Sample, write_dataset
    from uniact_core.evaluation.generation import evaluate_generation

    root, registry, _ = trained
    source = Dataset(root / "data")
    records = source.select("text")
    samples = [Sample("text", r.group, source.motion(r), texts=list(r.texts), verbs=list(r.verbs)) for r in records]
    write_dataset(tmp_path / "test_only", samples, {"name": "tiny", "scale": "test"}, seed=0,
                  splits={f"text:{r.group}": "test" for r in records})  # fmt: skip
    said = []
    result = evaluate_generation(tmp_path / "test_only", {"ours": root / "gen"}, tiny_evaluator, clips=8, seconds=3.0,
                                 replications=2, modalities=("text",), progress=said.append, registry=registry)  # fmt: skip
    assert list(result["tables"]["text"]) == ["ground truth", "ours"]
    assert any("no training clips" in line and "no retrieval row" in line for line in said)


def test_genre_intervals_resample_distinct_clips():
    from uniact_core.evaluation import metrics
    from uniact_core.evaluation.generation import _genre_score_of

    rng = np.random.default_rng(0)
    genres = ["house"] * 6 + ["waltz"] * 6
    features = rng.normal(size=(12, 4)) + np.repeat([[0.0], [3.0]], 6, axis=0)  # two clusters
    labels = np.array(genres)
    full = metrics.genre_score(features, genres)
    assert _genre_score_of(features, labels, np.arange(12)) == pytest.approx(full) and full > 1.5
    drawn = np.array([0, 0, 0, 1, 2, 6, 7, 7, 8])  # duplicates count once
    distinct = [0, 1, 2, 6, 7, 8]
    assert _genre_score_of(features, labels, drawn) == pytest.approx(metrics.genre_score(features[distinct], [genres[i] for i in distinct]))
    assert np.isnan(_genre_score_of(features, labels, np.array([0, 1, 2])))  # one genre: undefined


def test_each_modality_can_be_tracked_by_the_tracker_that_suits_it(trained, tiny_evaluator, tmp_path):
    """`--tracker pd --tracker text=holosoma-wbt`: text is tracked by holosoma-wbt, which stands where
    the PD baseline falls; the report names both."""
    from uniact_core.evaluation.generation import evaluate_generation
    from uniact_core.evaluation.report import generation_setup

    root, registry, _ = trained
    kwargs = {"clips": 4, "seconds": 2.0, "replications": 2, "modalities": ("text",), "registry": registry,
              "progress": lambda *_: None, "resume": False}  # fmt: skip
    args = (root / "data", {"ours": root / "gen"}, tiny_evaluator)
    plain = evaluate_generation(*args, tracker="pd", **kwargs)
    mixed = evaluate_generation(*args, tracker={"": "pd", "text": "holosoma-wbt"}, **kwargs)
    assert plain["tables"]["text"]["ground truth"]["success_pct"] == 0.0  # PD alone does not stand
    assert mixed["tables"]["text"]["ground truth"]["success_pct"] > 0.0
    assert "text: holosoma-wbt, the rest: pd" in generation_setup(mixed)
