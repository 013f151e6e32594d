"""Every distribution declares what it imports and packages all its code (issue 14, deliverable 6).

Static checks, fast enough for every `make test`; `.ci/wheel_smoke.sh` builds the wheels and runs
them from a fresh virtual environment."""

import ast
import re
import sys
from importlib import metadata
from pathlib import Path

import pytest
import tomllib
from conftest import ROOT

# Scripts that run in their own environment, never imported by the distribution that ships them.
OWN_ENVIRONMENT = {"uniact_core/dataset/real/holosoma_worker.py"}
# Optional imports guarded by a fallback (holosoma_assets reads ONNX metadata with onnx if present, else onnxruntime).
OPTIONAL = {"onnx"}


def distributions() -> list[Path]:
    return [ROOT, *sorted(p.parent for p in ROOT.glob("plugins/*/pyproject.toml"))]


def normal(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def declared(folder: Path) -> tuple[str, set[str]]:
    project = tomllib.loads((folder / "pyproject.toml").read_text())["project"]
    return project["name"], {normal(re.split(r"[<>=!~\[; ]", d, maxsplit=1)[0]) for d in project.get("dependencies", [])}


def packages(folder: Path) -> list[Path]:
    return [p for p in folder.iterdir() if (p / "__init__.py").is_file() and p.name != "tests"]


def imports(folder: Path) -> dict[str, set[str]]:
    """Top-level module → files of ``folder``'s packages that import it (absolute imports)."""
    found: dict[str, set[str]] = {}
    for package in packages(folder):
        for file in package.rglob("*.py"):
            relative = file.relative_to(ROOT).as_posix()
            if "node_modules" in relative or relative in OWN_ENVIRONMENT:
                continue
            for node in ast.walk(ast.parse(file.read_text())):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                    [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module else [])  # fmt: skip
                for name in names:
                    found.setdefault(name.split(".")[0], set()).add(relative)
    return found


@pytest.mark.parametrize("folder", distributions(), ids=lambda p: p.name if p != ROOT else "uniact")
def test_every_import_is_declared(folder):
    name, deps = declared(folder)
    own = {p.name for p in packages(folder)}
    providers = metadata.packages_distributions()
    missing = {}
    for module, files in imports(folder).items():
        if module in sys.stdlib_module_names or module in own or module in OPTIONAL:
            continue
        dists = {normal(d) for d in providers.get(module, [module])}
        if not dists & deps:
            missing[module] = sorted(files)[:2]
    assert not missing, f"{name} imports modules it does not declare: {missing}"


@pytest.mark.parametrize("folder", distributions()[1:], ids=lambda p: p.name)
def test_plugins_import_no_other_plugin_they_do_not_declare(folder):
    """A plugin imports the core and declared libraries only (e.g. never uniact_motion from a tracker)."""
    name, deps = declared(folder)
    plugin_modules = {}
    for other in distributions()[1:]:
        for package in packages(other):
            plugin_modules[package.name] = declared(other)[0]
    used = {plugin_modules[m] for m in imports(folder) if m in plugin_modules} - {name}
    assert used <= deps, f"{name} imports {sorted(used - deps)} without declaring it"


def test_the_core_imports_no_plugin():
    plugin_modules = {p.name for other in distributions()[1:] for p in packages(other)}
    used = {m: sorted(files) for m, files in imports(ROOT).items() if m in plugin_modules}
    assert not used, f"the core imports plugins: {used}"


def test_the_core_wheel_finds_every_subpackage():
    """packages.find, not a list: every folder of uniact_core with code is a package in the wheel."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "find" in project["tool"]["setuptools"]["packages"], "find packages with [tool.setuptools.packages.find]"
    for folder in (ROOT / "uniact_core").rglob("*.py"):
        if "node_modules" in folder.parts or folder.parent.name == "__pycache__":
            continue
        assert (folder.parent / "__init__.py").is_file(), f"{folder.parent} has code but no __init__.py: not in the wheel"
