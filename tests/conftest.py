import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# The suite never downloads anything.
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")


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


def run_cli(*args: str, env: dict | None = None, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run the installed ``uniact`` console script."""
    exe = Path(sys.executable).parent / "uniact"
    full_env = {**os.environ, "COLUMNS": "160", **(env or {})}
    return subprocess.run([str(exe), *args], capture_output=True, text=True, env=full_env, cwd=cwd, timeout=300)
