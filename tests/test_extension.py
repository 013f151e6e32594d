"""A shipped generator extended with a modality installed after it was trained (issue: a plugin
author's path): the gesture example plugin registered beside the tiny world's plugins, gesture
data made from the tiny world's motions, ``train_generator(init=...)`` with replay, then the
extended generator generates from a gesture. Pinned ids never move, trained rows keep their
weights, and the LoRA path changes no trained embedding row at all."""

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import registry_with_models

ROOT = Path(__file__).resolve().parent.parent
GESTURE = ROOT / "examples" / "uniact-modality-gesture"


@pytest.fixture(scope="module")
def gesture_world(trained, tmp_path_factory):
    """The tiny world's registry plus the gesture plugin, and a gesture dataset from its motions."""
    import sys

    sys.path.insert(0, str(GESTURE))
    import uniact_gesture
    from uniact_gesture.dataset import build

    root, _, _ = trained
    registry = registry_with_models(root / "models")
    if "gesture" not in registry.modalities:  # not already installed beside the suite
        registry.add_plugin(uniact_gesture, "gesture", distribution="uniact-modality-gesture", version="0.1.0")
    out = tmp_path_factory.mktemp("gesture")
    # the tiny world's clips are text clips: the builder keeps their motions, drops their words
    data = build(root / "data", out / "data")
    yield root, registry, data
    sys.path.remove(str(GESTURE))


def _extend(gesture_world, out, lora=False, steps=4):
    from uniact_core.generator.training import GeneratorTraining, train_generator

    root, registry, data = gesture_world
    config = GeneratorTraining(steps=steps, batch_size=4, lr=1e-3, eval_steps=steps, save_steps=steps)
    return train_generator(None, [data, root / "data"], out, None, config, lora=lora, log=lambda *_: None, init=root / "gen",
                           registry=registry)  # fmt: skip


def test_extension_keeps_every_pinned_id_and_trained_row(gesture_world):
    import torch

    from uniact_core.generator.model import MotionGenerator

    root, registry, _ = gesture_world
    base = MotionGenerator.load(root / "gen", registry=registry)
    grown, modalities = base.extended(base.vocab)
    assert modalities == ["gesture"]
    gesture = grown.vocab.range_of("gesture")
    last_trained = max(r.stop for r in base.vocab.ranges if r.name in base.trained)
    assert gesture.start >= last_trained  # appended after every pinned id
    new = np.setdiff1d(grown.id_map.global_ids, base.id_map.global_ids)
    assert set(range(gesture.start, gesture.stop)) <= set(new.tolist())
    assert len(new) == len(gesture) + 2  # its codes and its two delimiters
    old_ids = base.id_map.global_ids
    w_base = MotionGenerator.load(root / "gen", registry=registry).model.get_input_embeddings().weight
    w_grown = grown.model.get_input_embeddings().weight
    assert torch.equal(w_grown[torch.from_numpy(grown.id_map.to_rows(old_ids))], w_base[torch.from_numpy(base.id_map.to_rows(old_ids))])
    assert grown.model.config.vocab_size == len(grown.id_map)
    assert grown.eom_row() == int(grown.model.config.eos_token_id)


def test_an_extended_generator_generates_from_a_gesture_and_still_from_text(gesture_world, tmp_path):
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.generator.pipeline import generate
    from uniact_core.generator.sampling import Sampling

    root, registry, _ = gesture_world
    _extend(gesture_world, tmp_path / "ext")
    meta = json.loads((tmp_path / "ext" / "generator.json").read_text())
    base_meta = json.loads((root / "gen" / "generator.json").read_text())
    assert meta["layout"]["ranges"][: len(base_meta["layout"]["ranges"])] == base_meta["layout"]["ranges"]
    assert meta["spec"]["trained"]["extended_from"]["grown"] == ["gesture"]
    assert meta["spec"]["hidden_size"] == base_meta["spec"]["hidden_size"]
    extended = MotionGenerator.load(tmp_path / "ext", registry=registry)
    assert "gesture" in extended.trained
    points = np.column_stack([np.linspace(0.2, 0.8, 20), np.full(20, 0.5)])  # 2 s at 10 Hz
    codes = extended.vocab.tokenizer("gesture").encode(points)
    clip = generate(extended, {"gesture": codes}, sampling=Sampling(seed=0))
    assert abs(clip.duration - 2.0) < 0.5  # a timed condition sets the length
    text = extended.vocab.tokenizer("text").encode("wave the left hand")
    assert generate(extended, {"text": text}, seconds=2.0, sampling=Sampling(seed=0)).num_frames > 0


def test_lora_extension_leaves_every_trained_embedding_row_as_it_was(gesture_world, tmp_path):
    import torch

    from uniact_core.generator.model import MotionGenerator

    root, registry, _ = gesture_world
    _extend(gesture_world, tmp_path / "lora", lora=True)
    base = MotionGenerator.load(root / "gen", registry=registry)
    extended = MotionGenerator.load(tmp_path / "lora", registry=registry)
    assert json.loads((tmp_path / "lora" / "generator.json").read_text())["spec"]["trained"]["extended_from"]["lora"]
    old = base.id_map.global_ids
    w_base = base.model.get_input_embeddings().weight[torch.from_numpy(base.id_map.to_rows(old))]
    w_ext = extended.model.get_input_embeddings().weight[torch.from_numpy(extended.id_map.to_rows(old))]
    assert torch.equal(w_base, w_ext)
    new = torch.from_numpy(extended.id_map.to_rows(np.setdiff1d(extended.id_map.global_ids, old)))
    assert not torch.equal(extended.model.get_input_embeddings().weight[new], torch.zeros_like(extended.model.get_input_embeddings().weight[new]))
    # the adapters were merged: attention weights moved, the checkpoint is a plain model
    assert not (tmp_path / "lora" / "adapter").exists()
    q = next(n for n, _ in base.model.named_parameters() if "q_proj.weight" in n)
    assert not torch.equal(dict(base.model.named_parameters())[q], dict(extended.model.named_parameters())[q])


def test_init_refuses_a_tokenizer_swap(tmp_path):
    from conftest import run_cli

    result = run_cli("train", "generator", "--init", str(tmp_path), "--data", str(tmp_path), "--tokenizer", f"motion={tmp_path}")
    assert result.returncode != 0 and "--init" in result.stderr and "Traceback" not in result.stderr
