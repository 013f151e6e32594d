"""Held-out-style check of issue 14 (deliverable 2): a third-party condition modality, installed as
a real distribution (entry point), trained into a tiny generator, then used through
`uniact generate --<its option>`, the client's message fields and the server's parsing — with no
core change. The plugin declares everything the core needs through ``ModalityTokenizer``."""

import base64
import json
import os
import sys
import textwrap

import numpy as np
import pytest
from conftest import run_cli

PLUGIN = '''
    import json
    from pathlib import Path

    import numpy as np

    from uniact_core.errors import UniactInputError
    from uniact_core.hookspecs import hookimpl
    from uniact_core.tokenizer import Instruction, ModalityTokenizer

    SIDES = ("left", "right")


    class HandTokenizer(ModalityTokenizer):
        """Which hand to use, from a JSON file {"hand": "left" | "right"}: 2 codes, untimed."""

        name = "hand"
        order = 50

        @property
        def codebook_size(self):
            return 2

        def instruction(self):
            return Instruction("hand-file", 'JSON file {"hand": "left" | "right"}.')

        def load(self, path):
            hand = json.loads(Path(path).read_text()).get("hand")
            if hand not in SIDES:
                raise UniactInputError(f"{path}: hand must be left or right, got {hand!r}")
            return hand

        def encode(self, raw):
            return np.full(3, SIDES.index(raw), dtype=np.int64)

        def dataset_inputs(self, dataset, record):
            return [side for side in SIDES if side in record.texts[0]][:1]


    @hookimpl
    def register_modalities(register):
        register(HandTokenizer())
'''


@pytest.fixture(scope="module")
def hand_world(tiny_world, tmp_path_factory):
    """The plugin as an installed distribution, and a tiny generator trained with it."""
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.plugins import load_entry_points, new_registry
    from uniact_core.vocabulary import build_vocabulary

    root, data, _ = tiny_world
    site = tmp_path_factory.mktemp("site")
    (site / "uniact_hand.py").write_text(textwrap.dedent(PLUGIN))
    info = site / "uniact_hand-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: uniact-hand\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[uniact]\nhand = uniact_hand\n")
    saved_path, saved_models = list(sys.path), os.environ.get("UNIACT_MODELS")
    sys.path.insert(0, str(site))
    os.environ["UNIACT_MODELS"] = str(root / "models")  # the tiny motion tokenizer
    try:
        registry = new_registry()
        load_entry_points(registry)
    finally:
        sys.path[:] = saved_path
        os.environ.pop("UNIACT_MODELS") if saved_models is None else os.environ.update(UNIACT_MODELS=saved_models)
    assert "hand" in registry.modalities, registry.failures
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)
    out = root / "gen-hand"
    generator = train_generator(vocab, data, out, spec, GeneratorTraining(steps=30, batch_size=8, lr=2e-3, eval_steps=30, save_steps=30),
                                log=lambda *_: None)  # fmt: skip
    return site, out, registry, generator


def test_generate_takes_the_new_option_with_no_core_change(hand_world, tmp_path):
    site, model, _, _ = hand_world
    env = {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")])}
    assert "--hand-file" in run_cli("generate", "--help", env=env).stdout
    (tmp_path / "hand.json").write_text(json.dumps({"hand": "left"}))
    result = run_cli("generate", "--hand-file", str(tmp_path / "hand.json"), "--model", str(model), "--seconds", "2",
                     "--out", str(tmp_path / "left.npz"), env=env)  # fmt: skip
    assert result.returncode == 0, result.stderr
    from uniact_core.motion import MotionClip

    assert MotionClip.load(tmp_path / "left.npz").meta["conditions"] == ["hand"]
    # the plugin's own loader refuses bad files, in one line
    (tmp_path / "bad.json").write_text(json.dumps({"hand": "both"}))
    bad = run_cli("generate", "--hand-file", str(tmp_path / "bad.json"), "--model", str(model), "--out", str(tmp_path / "x.npz"), env=env)
    assert bad.returncode == 2 and bad.stderr.strip().endswith("hand must be left or right, got 'both'")
    # without the plugin the option does not exist, and the model still loads for text
    assert run_cli("generate", "--hand-file", "x", "--out", str(tmp_path / "x.npz")).returncode == 2
    text = run_cli("generate", "--text", "wave the left hand", "--model", str(model), "--seconds", "1", "--out", str(tmp_path / "t.npz"))
    assert text.returncode == 0, text.stderr


def test_client_fields_and_server_parsing_come_from_the_plugin(hand_world, tmp_path):
    from uniact_core.streaming.client import instruction_fields
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.server import StreamServer

    _, _, registry, generator = hand_world
    (tmp_path / "hand.json").write_text(json.dumps({"hand": "right"}))
    fields = instruction_fields({"hand": str(tmp_path / "hand.json")}, registry)
    assert list(fields) == ["hand-file"] and base64.b64decode(fields["hand-file"]["base64"]) == (tmp_path / "hand.json").read_bytes()
    server = StreamServer(generator, ServerConfig())
    assert "hand-file" in server.instruction_fields and "text" in server.instruction_fields
    conditions, *_ = server.conditions.prepare({**fields, "seconds": 2})
    np.testing.assert_array_equal(conditions["hand"], [1, 1, 1])
    with pytest.raises(Exception, match="hand-file: invalid base64"):
        server.conditions.prepare({"hand-file": {"base64": "not base64!"}})
    with pytest.raises(Exception, match="file paths are disabled"):
        server.conditions.prepare({"hand-file": {"path": "hand.json"}})
