"""The folders tell the architecture: the core imports no plugin, a plugin imports the core, itself
and the libraries it declares (never another plugin), and every package says what it holds and
what it may import in the first two lines of its docstring."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

tomllib = pytest.importorskip("tomllib")  # Python 3.11+; on 3.10 these checks are skipped

ROOT = Path(__file__).resolve().parent.parent
DISTRIBUTIONS = sorted(p.parent for p in (ROOT / "plugins").glob("*/pyproject.toml"))


def imported_top_levels(package: Path) -> dict[str, set[str]]:
    """``{file: {top-level module, ...}}`` of every import under ``package`` (lazy imports included)."""
    found: dict[str, set[str]] = {}
    for file in sorted(package.rglob("*.py")):
        names: set[str] = set()
        for node in ast.walk(ast.parse(file.read_text(), str(file))):
            if isinstance(node, ast.Import):
                names.update(alias.name.split(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
        found[str(file.relative_to(ROOT))] = names
    return found


def uniact_packages() -> dict[str, str]:
    """Top-level package → distribution name, for every distribution under plugins/."""
    out = {}
    for dist in DISTRIBUTIONS:
        project = tomllib.loads((dist / "pyproject.toml").read_text())
        for package in project["tool"]["setuptools"]["packages"]:
            out[package] = project["project"]["name"]
    return out


def test_the_core_imports_no_plugin():
    plugins = uniact_packages()
    offenders = {f: sorted(n & set(plugins)) for f, n in imported_top_levels(ROOT / "uniact_core").items() if n & set(plugins)}
    assert not offenders, f"the core imports plugin packages: {offenders}"


@pytest.mark.parametrize("dist", DISTRIBUTIONS, ids=lambda p: p.name)
def test_a_plugin_imports_only_the_core_and_what_it_declares(dist):
    project = tomllib.loads((dist / "pyproject.toml").read_text())
    own = set(project["tool"]["setuptools"]["packages"])
    declared = {re.split(r"[<>=!~\[ ;]", d)[0].strip().lower() for d in project["project"]["dependencies"]}
    plugins = uniact_packages()
    for file, names in imported_top_levels(dist).items():
        for name in sorted(names & set(plugins) - own):
            assert plugins[name] in declared, f"{file} imports {name} ({plugins[name]}), which {dist.name} does not declare"


def package_inits() -> list[Path]:
    inits = [p for p in (ROOT / "uniact_core").glob("*/__init__.py") if "node_modules" not in p.parts]
    inits.append(ROOT / "uniact_core" / "__init__.py")
    for dist in DISTRIBUTIONS:
        inits += list(dist.glob("*/__init__.py"))
    return sorted(inits)


@pytest.mark.parametrize("init", package_inits(), ids=lambda p: str(p.parent.relative_to(ROOT)))
def test_every_package_says_what_it_holds_and_may_import(init):
    doc = ast.get_docstring(ast.parse(init.read_text())) or ""
    head = " ".join(doc.splitlines()[:2])
    assert len(doc.splitlines()) >= 2 and re.search(r"\bimports?\b", head, re.IGNORECASE), (
        f"{init.relative_to(ROOT)}: the first two docstring lines should say what it holds and what it may import"
    )
