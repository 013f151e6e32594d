import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

from uniact_core.dataset.format import Sample, write_dataset
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

ROOT = Path(__file__).resolve().parent.parent

# The suite never downloads anything, and keeps its caches out of the user's home.
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
os.environ.setdefault("UNIACT_CACHE", tempfile.mkdtemp(prefix="uniact-test-cache-"))


@pytest.fixture
def fresh_registry():
    """An empty registry: plugins are added by hand, the way a plugin's own tests do."""
    from uniact_core.plugins import new_registry

    return new_registry()


@pytest.fixture(scope="session")
def loaded_registry():
    """The built-in plugins, loaded through their real entry points."""
    from uniact_core.plugins import load_entry_points, new_registry

    registry = new_registry()
    load_entry_points(registry)
    return registry


def meshes_cached() -> bool:
    """The holosoma-retargeting wheel whose G1 meshes renders and the viewer draw (make install caches it)."""
    from uniact_core.g1_meshes import meshes_wheel
    from uniact_core.holosoma_assets import AssetUnavailableError

    try:
        meshes_wheel(download=False)
        return True
    except AssetUnavailableError:
        return False


def wheel_available() -> bool:
    """Whether the holosoma wheel (pretrained G1 policies) is cached; `make install` caches it."""
    from uniact_core.holosoma_assets import AssetUnavailableError, holosoma_wheel

    try:
        holosoma_wheel(download=False)
        return True
    except AssetUnavailableError:
        return False


def plugin_distribution(root: Path, module: str) -> dict:
    """The test plugin ``tests/plugins/<module>`` installed as a distribution: an entry point in a
    ``.dist-info`` under ``root``; returns the environment that puts it on ``PYTHONPATH``."""
    name = module.removeprefix("uniact_")
    info = root / f"{module}-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {module.replace('_', '-')}\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[uniact]\n{name} = {module}\n")
    plugins = Path(__file__).resolve().parent / "plugins"
    return {"PYTHONPATH": os.pathsep.join([str(root), str(plugins), os.environ.get("PYTHONPATH", "")])}


def run_cli(*args: str, env: dict | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run the installed ``uniact`` console script."""
    exe = Path(sys.executable).parent / "uniact"
    full_env = {**os.environ, "COLUMNS": "160", **(env or {})}
    return subprocess.run([str(exe), *args], check=False, capture_output=True, text=True, env=full_env, cwd=cwd, timeout=300)


# -- a tiny trained world, shared by generator and streaming tests (trained once per session) --


def wave(side: str, seconds: float, rng) -> MotionClip:
    spec = g1()
    t = np.arange(int(seconds * 30)) / 30
    dof = np.tile(spec.default_pos, (len(t), 1))
    env = np.sin(np.pi * t / t[-1])
    joint = spec.index(f"{side}_shoulder_roll_joint")
    sign = 1 if side == "left" else -1
    dof[:, joint] += sign * env * (1.0 + 0.2 * np.sin(2 * np.pi * 1.5 * t + rng.uniform(0, 1)))
    return MotionClip(dof, 30.0)


@pytest.fixture(scope="session")
def tiny_world(tmp_path_factory):
    """A 2-instruction dataset, a tiny motion tokenizer, and a registry that sees it."""

    from uniact_fsq.training import train_tokenizer, training_config


    root = tmp_path_factory.mktemp("world")
    rng = np.random.default_rng(0)
    samples = []
    for i in range(24):
        side = "left" if i % 2 == 0 else "right"
        samples.append(Sample("text", f"{side}{i // 4}", wave(side, rng.uniform(2.0, 3.0), rng),
                              texts=[f"wave the {side} hand", f"raise the {side} arm and wave"], verbs=["wave"]))  # fmt: skip
    data = write_dataset(root / "data", samples, {"name": "tiny", "scale": "test"}, seed=0)
    features = [s.motion.dof_pos for s in samples]
    config = training_config(levels=(4, 4, 3), hidden=32, steps=150, batch_size=8, window=32, seed=0, lr=1e-3)
    train_tokenizer("motion", features, features[:4], 30.0, config, root / "models" / "tokenizers" / "motion")
    return root, data, registry_with_models(root / "models")


def registry_with_models(models: Path):
    """A fresh registry of the installed plugins whose trained tokenizers read ``models``.

    FSQ tokenizers read UNIACT_MODELS when constructed: it is set only while the registry loads,
    so no other test (or subprocess) sees the tiny checkpoint."""
    from uniact_core.plugins import load_entry_points, new_registry

    old = os.environ.get("UNIACT_MODELS")
    os.environ["UNIACT_MODELS"] = str(models)
    try:
        registry = new_registry()
        load_entry_points(registry)
    finally:
        if old is None:
            os.environ.pop("UNIACT_MODELS")
        else:
            os.environ["UNIACT_MODELS"] = old
    return registry


@pytest.fixture(scope="session")
def trained(tiny_world):
    from uniact_core.generator.model import GeneratorSpec
    from uniact_core.generator.training import GeneratorTraining, train_generator
    from uniact_core.vocabulary import build_vocabulary

    root, data, registry = tiny_world
    vocab = build_vocabulary("substitute", registry)
    spec = GeneratorSpec(hidden_size=64, layers=2, heads=2, kv_heads=1, intermediate_size=128, window_seconds=4.0)
    generator = train_generator(vocab, data, root / "gen", spec, GeneratorTraining(steps=120, batch_size=8, lr=2e-3, eval_steps=60, save_steps=60), log=lambda *_: None)
    return root, registry, generator


@pytest.fixture(scope="module")
def generator(trained):
    """The tiny trained generator, on one torch thread: the server serializes inference."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield trained[2]
    torch.set_num_threads(threads)


@pytest.fixture
def make_server(generator):
    """``make(**ServerConfig options)`` starts a real StreamServer on a free loopback port; all are shut down after."""
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.server import StreamServer

    servers: list = []

    def make(**options):
        options.setdefault("port", 0)
        server = StreamServer(generator, ServerConfig(**options))
        server.start_in_thread(timeout=60)
        servers.append(server)
        return server

    yield make
    for server in servers:
        server.shutdown()
