"""Declared roles instead of names (issue 33, deliverables 1 and 2): the core names no registered
modality or tracker, finds text, the motion target and its trackers by what the plugins declare,
documents every member it reads from a tokenizer and a motion target, and decodes into a motion
target that is not FSQ — a nearest-codebook vector quantiser defined here — end to end."""

from __future__ import annotations

import abc
import ast
import inspect
import json
import os
import re
import sys
import textwrap
import time

import numpy as np
import pytest
from conftest import ROOT, run_cli, wave

from uniact_core.errors import PluginError, VocabularyError
from uniact_core.hookspecs import hookimpl
from uniact_core.target import MotionTarget, StreamDecoder
from uniact_core.tokenizer import ModalityTokenizer, TextTokenizer

CORE = ROOT / "uniact_core"

# -- the core names no modality and no tracker --------------------------------------------------

#: (module under uniact_core, enclosing class/function or "*" for the whole module, literal) → why a
#: string equal to a registered name is not a name of it there (nothing a role could express).
ALLOWED = {
    ("tokenizer.py", "Instruction", "text"): "Instruction.takes: the option's value is the text itself (or a file), not the text modality",
    ("tokenizer.py", "ModalityTokenizer.instruction", "text"): "Instruction.takes, as above",
    ("tokenizer.py", "ModalityTokenizer.read_instruction", "text"): "Instruction.takes, as above",
    ("tokenizer.py", "ModalityTokenizer.to_message", "text"): "Instruction.takes, as above",
    ("tokenizer.py", "ModalityTokenizer.from_message", "text"): "Instruction.takes, as above",
    ("tokenizer.py", "TextTokenizer", "text"): "the default name a text vocabulary may keep; the core finds text by is_text, never by it",
    ("vocabulary.py", "*", "text"): "Range.kind: the kind of the text range in a stored layout, whatever the text modality is called",
    ("generator/model.py", "checkpoint_vocabulary", "text"): "Range.kind of a stored layout: finds the text range's name",
    ("generator/model.py", "MotionGenerator.load", "text"): "Range.kind of a stored layout (text and codebook ranges are the trained modalities)",
    ("generator/commands.py", "generate_command", "text"): "a MotionClip meta key (the instruction's text), a file format",
    ("dataset/format.py", "*", "text"): "the dataset format's clip kinds (each clip's stored `modality` field), not registered modalities",
    ("dataset/format.py", "*", "music"): "the dataset format's clip kinds, as above",
    ("dataset/format.py", "*", "trajectory"): "the dataset format's clip kinds, as above",
    ("dataset/format.py", "*", "motion"): "the dataset format's clip kinds: motion clips carry no condition",
    ("dataset/formats.py", "import_files", "text"): "the clip kind of an imported clip (its names become its texts)",
    ("dataset/real/build.py", "assemble", "motion"): "the clip kind of the real corpus's clips (no condition)",
    ("dataset/formats.py", "*", "beyondmimic"): "BeyondMimic's motion .npz file format (--format beyondmimic), not the tracker",
    ("limits.py", "resampled_frames", "motion"): "a word of an error message",
}


def enclosing_literals(tree: ast.AST):
    """``(qualname, literal)`` of every string constant, with the class/function it sits in."""
    found = []

    def visit(node, scope):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                visit(child, f"{scope}.{child.name}" if scope else child.name)
                continue
            if isinstance(child, ast.Constant) and isinstance(child.value, str):
                found.append((scope or "<module>", child.value))
            visit(child, scope)

    visit(tree, "")
    return found


def named(value: str, names: set[str]) -> str | None:
    """The registered name a literal is, or one a comma-separated list of names holds."""
    if value in names:
        return value
    parts = [p.strip() for p in value.split(",")]
    return parts[0] if len(parts) > 1 and all(p in names for p in parts) else None


def test_the_core_names_no_registered_modality_or_tracker(loaded_registry):
    names = set(loaded_registry.modalities) | set(loaded_registry.trackers)
    assert {"text", "motion", "beyondmimic", "pd"} <= names, names  # the built-ins loaded
    offenders, used = [], set()
    for file in sorted(CORE.rglob("*.py")):
        if "node_modules" in file.parts:
            continue
        module = file.relative_to(CORE).as_posix()
        for scope, value in enclosing_literals(ast.parse(file.read_text(), str(file))):
            name = named(value, names)
            if name is None:
                continue
            key = next((k for k in ((module, scope, name), (module, "*", name)) if k in ALLOWED), None)
            if key is None:
                offenders.append(f"uniact_core/{module} ({scope}): {value!r}")
            else:
                used.add(key)
    assert not offenders, ("the core names registered modalities or trackers; look them up by role "
                           "(registry.text(), registry.target(), registry.default_tracker(role), ...): " + "; ".join(offenders))
    assert not set(ALLOWED) - used, f"allow-list entries no longer needed: {sorted(set(ALLOWED) - used)}"


# -- the member tables of docs/plugins/hooks.md match the interfaces ------------------------------

HOOKS_MD = (ROOT / "docs" / "plugins" / "hooks.md").read_text()


def table_after(marker: str) -> set[str]:
    """The backticked names in the first column of the table that follows ``marker``."""
    lines = HOOKS_MD.splitlines()
    start = next(i for i, line in enumerate(lines) if marker in line)
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("|"):
            rows.append(line)
        elif rows:
            break
    names = set()
    for row in rows[2:]:  # header and rule
        first = row.strip("|").split("|")[0]
        names |= {re.match(r"[A-Za-z_]\w*", item).group(0) for item in re.findall(r"`([^`]+)`", first)}
    return names


def own_members(cls: type, *bases: type) -> set[str]:
    """Public members of ``cls`` (attributes, annotations, methods, properties), less the bases' ones."""
    names = set()
    for klass in cls.__mro__:
        if klass in (object, abc.ABC) or klass.__module__ == "typing":
            continue
        names |= {n for n in vars(klass) if not n.startswith("_")}
        names |= {n for n in vars(klass).get("__annotations__", {}) if not n.startswith("_")}
    return names - set().union(set(), *(own_members(b) for b in bases))


TABLES = {
    "What the core reads from a tokenizer": ((ModalityTokenizer,), ()),
    "A text vocabulary": ((TextTokenizer,), (ModalityTokenizer,)),
    "What the core reads from the motion target": ((MotionTarget, StreamDecoder), (ModalityTokenizer,)),
}


@pytest.mark.parametrize("marker", TABLES)
def test_every_member_the_core_reads_is_documented(marker):
    interfaces, bases = TABLES[marker]
    documented = table_after(marker)
    members = set().union(*(own_members(i, *bases) for i in interfaces))
    every = set().union(*(own_members(i) for i in interfaces))  # inherited ones may be listed again
    assert not members - documented, f"docs/plugins/hooks.md ({marker}) lacks {sorted(members - documented)}"
    assert not documented - every, f"docs/plugins/hooks.md ({marker}) lists what the interface lacks: {sorted(documented - every)}"


def test_the_motion_target_declares_what_generation_calls():
    assert inspect.isabstract(MotionTarget)
    assert {"feature_fps", "downsample", "decode", "stream_decoder"} <= MotionTarget.__abstractmethods__


# -- lookups by role ------------------------------------------------------------------------------


def test_the_registry_finds_text_target_trackers_and_categories_by_role(loaded_registry):
    registry = loaded_registry
    assert registry.text().is_text and isinstance(registry.text(), TextTokenizer)
    target = registry.target()
    assert isinstance(target, MotionTarget) and target.token_rate == target.feature_fps / target.downsample
    assert registry.default_tracker() in registry.trackers_with("default")
    assert registry.default_tracker("stream") in registry.trackers
    assert set(registry.trackers_with("bench")) <= set(registry.trackers)
    assert registry.categories()[0] == registry.text().evaluation_category
    assert registry.path_modality().target_path is not ModalityTokenizer.target_path
    with pytest.raises(PluginError, match="unknown tracker role"):
        registry.trackers_with("fastest")


def test_tracker_roles_are_declared_at_registration(fresh_registry):
    class Old:  # the hook's first signature still works
        @hookimpl
        def register_trackers(self, register):
            register("old", lambda **options: None, "no roles")
            register("new", lambda **options: None, "a default", roles=("default", "bench"))

    fresh_registry.add_plugin(Old(), "old")
    assert fresh_registry.trackers["old"].roles == () and fresh_registry.default_tracker() == "new"
    assert fresh_registry.trackers_with("bench") == ["new"]
    with pytest.raises(PluginError, match="no loaded tracker has the role 'stream'"):
        fresh_registry.default_tracker("stream")

    class Typo:
        @hookimpl
        def register_trackers(self, register):
            register("typo", lambda **options: None, roles=("defualt",))

    with pytest.raises(PluginError, match="unknown roles"):
        fresh_registry.add_plugin(Typo(), "typo")
    assert "typo" not in fresh_registry.trackers


# -- a motion target that is not FSQ, end to end ----------------------------------------------------

VQ_PLUGIN = '''
    """A nearest-codebook vector quantiser of G1 joint frames: code k is the block of two frames
    ``codebook[k]``; the stream decoder blends each block's first frame with the frame before it."""

    import hashlib
    from functools import cached_property
    from pathlib import Path

    import numpy as np

    from uniact_core.errors import MissingCheckpointError, UniactInputError
    from uniact_core.hookspecs import hookimpl
    from uniact_core.motion import MotionClip
    from uniact_core.robot import g1
    from uniact_core.target import MotionTarget

    SIZE, FRAMES = 32, 2


    class VQMotion(MotionTarget):
        name = "vqmotion"
        order = 10
        feature_fps = 30.0
        downsample = FRAMES

        def __init__(self, checkpoint=None):
            self.checkpoint = Path(checkpoint) if checkpoint else Path(__file__).with_name("vq-codebook")

        @property
        def codebook_size(self):
            return SIZE

        @cached_property
        def loaded(self):
            file = self.checkpoint / "codebook.npy"
            if not file.is_file():
                raise MissingCheckpointError(f"no codebook at {file}")
            return np.load(file).astype(np.float32)  # [SIZE, FRAMES, 29]

        def weights(self):
            file = self.checkpoint / "codebook.npy"
            return {"checkpoint": str(self.checkpoint.resolve()), "sha256": hashlib.sha256(file.read_bytes()).hexdigest()}

        def at(self, checkpoint):
            return type(self)(checkpoint)

        def load(self, path):
            return MotionClip.load(path)

        def dataset_inputs(self, dataset, record):
            return [dataset.motion(record)] if record.motion else []

        def encode(self, raw):
            clip = raw if isinstance(raw, MotionClip) else self.load(raw)
            frames = clip.resample(self.feature_fps).dof_pos
            n = len(frames) // FRAMES
            if n == 0:
                raise UniactInputError("vqmotion: need two frames for one code")
            blocks = frames[: n * FRAMES].reshape(n, 1, -1)
            return ((blocks - self.loaded.reshape(1, SIZE, -1)) ** 2).sum(-1).argmin(1).astype(np.int64)

        def decode(self, codes):
            return MotionClip(self.stream_decoder().push(codes), self.feature_fps, meta={"source": "vq codes"})

        def stream_decoder(self):
            return VQStream(self)

        def postprocess(self, frames):
            return g1().clip(frames).astype(np.float32)


    class VQStream:
        def __init__(self, target):
            self.target, self.last = target, None

        def push(self, codes):
            codes = self.target.check_codes(np.asarray(codes))
            blocks = self.target.loaded[codes].copy()
            for block in blocks:
                if self.last is not None:
                    block[0] = 0.5 * (block[0] + self.last)
                self.last = block[-1].copy()
            return self.target.postprocess(blocks.reshape(-1, blocks.shape[-1]))

        def state(self):
            return None if self.last is None else self.last.copy()

        def restore(self, state):
            self.last = None if state is None else state.copy()


    @hookimpl
    def register_modalities(register):
        register(VQMotion())
'''


def codebook(frames: np.ndarray, size: int = 32, seed: int = 0) -> np.ndarray:
    """``size`` blocks of two frames by a few seeded Lloyd iterations over the training blocks."""
    blocks = frames[: len(frames) // 2 * 2].reshape(-1, 2 * frames.shape[1])
    rng = np.random.default_rng(seed)
    centres = blocks[rng.choice(len(blocks), size, replace=False)]
    for _ in range(10):
        nearest = ((blocks[:, None] - centres[None]) ** 2).sum(-1).argmin(1)
        centres = np.stack([blocks[nearest == k].mean(0) if (nearest == k).any() else centres[k] for k in range(size)])
    return centres.reshape(size, 2, frames.shape[1]).astype(np.float32)


@pytest.fixture(scope="module")
def vq_world(tmp_path_factory):
    """The VQ plugin as an installed distribution, a dataset of waves, and a tiny generator on text + VQ."""
    from uniact_core.dataset.format import Sample, write_dataset
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.plugins import load_entry_points, new_registry
    from uniact_core.vocabulary import build_vocabulary

    root = tmp_path_factory.mktemp("vq")
    rng = np.random.default_rng(0)
    samples = []
    for i in range(16):
        side = "left" if i % 2 == 0 else "right"
        samples.append(Sample("text", f"{side}{i // 4}", wave(side, rng.uniform(2.0, 3.0), rng),
                              texts=[f"wave the {side} hand"], verbs=["wave"]))  # fmt: skip
    data = write_dataset(root / "data", samples, {"name": "vq", "scale": "test"}, seed=0)
    site = root / "site"
    (site / "vq-codebook").mkdir(parents=True)
    np.save(site / "vq-codebook" / "codebook.npy", codebook(np.concatenate([s.motion.dof_pos for s in samples])))
    (site / "uniact_vq.py").write_text(textwrap.dedent(VQ_PLUGIN))
    info = site / "uniact_vq-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: uniact-vq\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[uniact]\nvq = uniact_vq\n")
    saved_path, saved_load = list(sys.path), os.environ.get("UNIACT_LOAD_PLUGINS")
    sys.path.insert(0, str(site))
    os.environ["UNIACT_LOAD_PLUGINS"] = "text,vq"  # text and the VQ target only: nothing of FSQ
    try:
        registry = new_registry()
        load_entry_points(registry)
    finally:
        sys.path[:] = saved_path
        os.environ.pop("UNIACT_LOAD_PLUGINS") if saved_load is None else os.environ.update(UNIACT_LOAD_PLUGINS=saved_load)
    assert sorted(registry.modalities) == ["text", "vqmotion"], registry.failures
    assert registry.target().name == "vqmotion"
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64, window_seconds=4.0)
    assert spec.target_modality is None  # the vocabulary's motion target, found by its type
    config = GeneratorTraining(steps=30, batch_size=8, lr=2e-3, eval_steps=30, save_steps=30)
    generator = train_generator(vocab, data, root / "gen", spec, config, log=lambda *_: None)
    return site, root / "gen", registry, generator


def test_a_vq_target_trains_and_generates_with_no_core_change(vq_world, tmp_path):
    site, model, _, generator = vq_world
    assert generator.spec.target_modality == "vqmotion"
    assert json.loads((model / "generator.json").read_text())["spec"]["target_modality"] == "vqmotion"
    env = {"PYTHONPATH": os.pathsep.join([str(site), os.environ.get("PYTHONPATH", "")]), "UNIACT_LOAD_PLUGINS": "text,vq"}
    out = tmp_path / "wave.npz"
    result = run_cli("generate", "--text", "wave the left hand", "--model", str(model), "--seconds", "2", "--out", str(out), env=env)
    assert result.returncode == 0, result.stderr
    from uniact_core.motion import MotionClip

    clip = MotionClip.load(out)
    assert clip.fps == 30.0 and clip.dof_pos.shape[1] == 29 and len(clip.dof_pos) % 2 == 0
    book = generator.vocab.tokenizer("vqmotion").loaded
    # every second frame of a block is a codebook frame, as only the VQ decoder makes them
    assert all(np.abs(book[:, 1] - q).max(1).min() < 1e-5 for q in clip.dof_pos[1::2])


def test_the_vq_stream_decoder_rewinds_and_streams_through_the_server(vq_world):
    from websockets.sync.client import connect

    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.protocol import unpack_frame
    from uniact_core.streaming.server import StreamServer

    _, _, _, generator = vq_world
    target = generator.vocab.tokenizer(generator.spec.target_modality)
    decoder = target.stream_decoder()
    assert isinstance(decoder, StreamDecoder)
    decoder.push([1, 2])
    state = decoder.state()
    first = decoder.push([3, 4])
    decoder.push([5, 6])
    decoder.restore(state)
    np.testing.assert_array_equal(decoder.push([3, 4]), first)
    np.testing.assert_array_equal(target.decode(np.array([1, 2, 3, 4])).dof_pos[4:], first)

    server = StreamServer(generator, ServerConfig(port=0, lead=float("inf")))
    server.start_in_thread(timeout=60)
    try:
        frames, events = [], []
        with connect(server.url, open_timeout=5) as ws:
            ws.send(json.dumps({"type": "instruct", "text": "wave the right hand", "seconds": 2, "min_seconds": 2}))
            deadline = time.monotonic() + 60
            while not events or events[-1]["type"] not in ("done", "error"):
                message = ws.recv(timeout=max(0.1, deadline - time.monotonic()))
                if isinstance(message, bytes):
                    frames.append(unpack_frame(message))
                else:
                    events.append(json.loads(message))
    finally:
        server.shutdown()
    assert [e["type"] for e in events] == ["started", "done"], events
    assert len(frames) == 60 and [f.seq for f in frames] == list(range(60))
    assert all(np.abs(target.loaded[:, 1] - f.dof_pos).max(1).min() < 1e-5 for f in frames[1::2])


def test_a_generator_refuses_a_target_that_is_not_a_motion_target(vq_world):
    from uniact_core.generator.model import GeneratorSpec, MotionGenerator
    from uniact_core.vocabulary import build_vocabulary

    _, _, registry, _ = vq_world
    vocab = build_vocabulary("substitute", registry)
    assert vocab.target_modality == "vqmotion"
    spec = GeneratorSpec(target_modality=vocab.text_modality, hidden_size=32, layers=1, heads=1, kv_heads=1, intermediate_size=64)
    with pytest.raises(VocabularyError, match="is not a motion target"):
        MotionGenerator.new_compact(vocab, set(), spec)
