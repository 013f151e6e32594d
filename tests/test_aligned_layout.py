"""The aligned layout of timed conditions (generator/sequences.py, docs/MODELS.md "Trajectory
conditioning"): each trajectory code sits right before the motion token of its time (1 s ahead),
heading summed from the window's start; a generator trained on it records the layout and lays the
codes out the same way when it generates."""

import json

import numpy as np
import pytest

from uniact_core.robot import g1

TARGET_RATE, TRAJ_RATE, LOOKAHEAD, BINS = 15.0, 5.0, 1.0, 60


def _vocab(loaded_registry):
    from uniact_core.vocabulary import build_vocabulary

    return build_vocabulary("substitute", loaded_registry)


def _read(vocab, ids):
    """``(kind, local code)`` per id: "motion", "trajectory", "text", or the special's name."""
    out = []
    for i in ids.tolist():
        for modality in ("motion", "trajectory"):
            r = vocab.range_of(modality)
            if r.start <= i < r.stop:
                out.append((modality, i - r.start))
                break
        else:
            out.append(("other", i))
    return out


def test_each_code_goes_before_the_motion_token_of_its_time(loaded_registry):
    from uniact_core.generator.sequences import IGNORE, aligned_example
    from uniact_core.vocabulary import EOM, SOM

    vocab = _vocab(loaded_registry)
    target = np.arange(60) % 7  # 4 s of motion codes
    increments = np.array([0, 2, 2, 58, 0, 1, 59, 59, 3, 0] * 3)  # 6 s of heading changes (58 = -2 bins)
    text = vocab.tokenizer("text").encode("walk along the path")
    example = aligned_example(vocab, "motion", target, TARGET_RATE, {"trajectory": increments, "text": text},
                              {"trajectory": TRAJ_RATE, "text": None, "motion": TARGET_RATE}, lookahead=LOOKAHEAD,
                              cumulative={"trajectory": BINS})  # fmt: skip
    read = _read(vocab, example.input_ids)
    som = example.input_ids.tolist().index(vocab.special(SOM))
    # the text (untimed) stays in the prefix; no <trajectory> delimiters, no code before <SOM>
    assert all(kind != "trajectory" for kind, _ in read[:som])
    assert example.input_ids[-1] == vocab.special(EOM) and example.labels[-1] == vocab.special(EOM)
    heading = np.cumsum(np.where(increments > 30, increments - 60, increments)) % 60
    placed, motion_seen = [], 0
    for k, (kind, code) in enumerate(read[som + 1 :], start=som + 1):
        if kind == "trajectory":
            placed.append((code, motion_seen))
            assert example.labels[k] == IGNORE  # context, not target
        elif kind == "motion":
            assert code == target[motion_seen] and example.labels[k] == example.input_ids[k]
            motion_seen += 1
    assert motion_seen == len(target)
    # code i (time i / 5 s) goes before motion token 3 i - 15 (1 s earlier), the first 6 before token 0;
    # codes whose token would be past the window's end (here i >= 25) are not placed
    want = [(int(heading[i]), max(0, 3 * i - 15)) for i in range(len(increments)) if 3 * i - 15 < len(target)]
    assert placed == want and len(placed) == 25


def test_windows_sum_the_heading_from_their_own_start(loaded_registry):
    from uniact_core.generator.sequences import ClipTokens, aligned_window_examples

    vocab = _vocab(loaded_registry)
    increments = np.tile([1, 0, 0], 40)  # 24 s, one bin of left turn every 0.6 s
    # motion code k at token k: a window's first target code is its start
    clip = ClipTokens(target=np.arange(360), target_rate=TARGET_RATE, conditions={"trajectory": increments},
                      rates={"trajectory": TRAJ_RATE, "motion": TARGET_RATE, "text": None})  # fmt: skip
    examples = aligned_window_examples(vocab, "motion", clip, 8.0, np.random.default_rng(0), cumulative={"trajectory": BINS})
    starts = []
    for example in examples:
        read = _read(vocab, example.input_ids)
        codes = [c for kind, c in read if kind == "trajectory"]
        start = next(c for (kind, c), label in zip(read, example.labels) if kind == "motion" and label >= 0)
        starts.append(start)
        first = round(start / 3)  # the window's first trajectory code (5 codes/s against 15 tokens/s)
        # 8 s of window and the 1 s lookahead: codes up to 9 s past the start, fewer at the clip's end
        assert len(codes) == min(45, len(increments) - first)
        np.testing.assert_array_equal(codes, np.cumsum(increments[first : first + len(codes)]) % BINS)
    assert len(set(starts)) >= 2 and max(starts) > 0  # windows that start later still count from their own start


def _walks(out, n: int = 6, seconds: float = 6.0):
    """Tiny trajectory clips: legs swinging, the root walking arcs that bend left or right."""
    from uniact_core.dataset.format import Sample, write_dataset
    from uniact_core.motion import MotionClip
    from uniact_core.rotations import yaw_quat

    spec = g1()
    t = np.arange(int(seconds * 30)) / 30
    samples = []
    for i in range(n):
        bend = (1 if i % 2 else -1) * (0.2 + 0.05 * i)  # rad/s
        yaw = bend * t
        step = 0.6 / 30 * np.stack([np.cos(yaw), np.sin(yaw)], axis=1)
        xy = np.cumsum(step, axis=0) - step[0]
        dof = np.tile(spec.default_pos, (len(t), 1))
        for side, sign in (("left", 1), ("right", -1)):
            dof[:, spec.index(f"{side}_hip_pitch_joint")] += sign * 0.4 * np.sin(2 * np.pi * 1.0 * t)
        root = np.concatenate([xy, np.full((len(t), 1), 0.78)], axis=1)
        clip = MotionClip(dof, 30.0, root_pos=root, root_quat=yaw_quat(yaw))
        samples.append(Sample("trajectory", f"arc{i}", clip, texts=["walk along the path"], verbs=["walk"]))
    return write_dataset(out, samples, {"name": "tiny-walks", "scale": "test"}, seed=0)


def test_an_aligned_generator_records_its_layout_and_generates_as_it_was_trained(tiny_world, tmp_path):
    """End to end: training on aligned examples, generator.json says "aligned", and generation feeds
    the codes where training put them: greedy tokens streamed with the feeds equal, token by token,
    the model's choice when it reads the training example of those very tokens."""
    import torch

    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.generator.sampling import Sampling, generate_conditioned
    from uniact_core.generator.sequences import aligned_example, cumulative_sizes
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    _, _, registry = tiny_world
    data = _walks(tmp_path / "walks")
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0,
                         condition_layout="aligned")  # fmt: skip
    train_generator(vocab, data, tmp_path / "gen", spec, GeneratorTraining(steps=4, batch_size=4, eval_steps=4, save_steps=4),
                    log=lambda *_: None)  # fmt: skip
    meta = json.loads((tmp_path / "gen" / "generator.json").read_text())["spec"]
    assert meta["condition_layout"] == "aligned" and meta["lookahead_seconds"] == 1.0 and meta["cumulative"] is None
    generator = MotionGenerator.load(tmp_path / "gen", registry=registry)
    assert generator.spec.condition_layout == "aligned"
    # the modalities summed are those whose tokenizer says its codes are increments: the core names none
    assert cumulative_sizes(generator.vocab, None) == {"trajectory": 60}

    vocab = generator.vocab
    target_rate = float(vocab.tokenizer("motion").token_rate)
    rates = {m: vocab.tokenizer(m).token_rate for m in vocab.modalities}
    codes = np.array([0, 1, 1, 0, 59, 0, 2, 0, 0, 58, 1, 0, 0, 0, 1, 1, 0, 59, 0, 0], dtype=np.int64)  # 4 s
    text = vocab.tokenizer("text").encode("walk along the path")
    conditions = {"trajectory": codes, "text": text}
    tokens = list(generate_conditioned(generator, conditions, rates, target_rate, None, None, Sampling(temperature=0.0)))
    assert len(tokens) == round(len(codes) / rates["trajectory"] * target_rate)  # the path fixes the length
    # one window (4 s = window_seconds): the training example of these tokens, read by the model at once
    example = aligned_example(vocab, "motion", np.array(tokens), target_rate, conditions, rates, end=False,
                              lookahead=1.0, cumulative=cumulative_sizes(vocab, ["trajectory"]))  # fmt: skip
    lm = generator.base_lm().eval()
    with torch.no_grad():
        hidden = lm.model(input_ids=torch.from_numpy(generator.id_map.to_rows(example.input_ids))[None]).last_hidden_state[0]
    rows = torch.from_numpy(generator.target_rows())
    head = lm.get_output_embeddings().weight[rows]
    is_target = np.flatnonzero(example.labels >= 0)
    choices = (hidden[torch.from_numpy(is_target - 1)] @ head.T).argmax(dim=1).tolist()
    assert len(set(tokens)) > 3  # a model that varies its choice with the context: the comparison can fail
    assert choices == tokens


def test_an_unknown_condition_layout_is_refused():
    from uniact_core.errors import UniactInputError
    from uniact_core.generator.model import GeneratorSpec

    assert GeneratorSpec().condition_layout == "prefix"  # the shipped layout stays the default
    with pytest.raises(UniactInputError, match="condition layout must be one of prefix, aligned"):
        GeneratorSpec(condition_layout="interleaved")
    with pytest.raises(UniactInputError, match="lookahead must be in"):
        GeneratorSpec(condition_layout="aligned", lookahead_seconds=float("nan"))


def test_speed_bins_ride_above_the_summed_heading():
    from uniact_core.generator.sequences import cumulative_codes

    turns = np.array([1, 1, 59, 2, 0])  # +6°, +6°, −6°, +12°, 0
    bins = np.array([1, 4, 4, 0, 5])
    np.testing.assert_array_equal(cumulative_codes(turns, BINS), [1, 2, 1, 3, 3])
    np.testing.assert_array_equal(cumulative_codes(bins * BINS + turns, BINS), bins * BINS + [1, 2, 1, 3, 3])
