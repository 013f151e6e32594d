"""Every hook is documented, in its docstring and in docs/plugins, and has a test (as datasette does)."""

import inspect
from pathlib import Path

import pytest

from uniact_core import hookspecs

ROOT = Path(__file__).resolve().parent.parent
HOOKS = sorted(
    name for name, fn in inspect.getmembers(hookspecs, inspect.isfunction) if hasattr(fn, "uniact_spec")
)


def test_there_are_hooks():
    assert HOOKS == ["register_commands", "register_modalities", "register_trackers", "register_verifiers"]


@pytest.mark.parametrize("hook", HOOKS)
def test_hook_is_documented(hook):
    fn = getattr(hookspecs, hook)
    assert fn.__doc__ and len(fn.__doc__.strip()) > 80
    reference = (ROOT / "docs" / "plugins" / "hooks.md").read_text()
    signature = f"{hook}({', '.join(inspect.signature(fn).parameters)})"
    assert f"## {signature}" in reference, f"docs/plugins/hooks.md lacks a '## {signature}' section"


@pytest.mark.parametrize("hook", HOOKS)
def test_hook_has_a_test(hook):
    tests = "".join(p.read_text() for p in (ROOT / "tests").glob("test_*.py") if p.name != Path(__file__).name)
    assert f"def {hook}(" in tests, f"no test plugin implements {hook}"
