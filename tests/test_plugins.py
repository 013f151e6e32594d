"""The plugin manager: registration by hand, entry points, failures, conflicts, selection."""

import json
import sys
import textwrap
from importlib import metadata

import numpy as np
import pytest
import typer
from conftest import run_cli

from uniact_core.errors import PluginConflictError, PluginError
from uniact_core.hookspecs import hookimpl
from uniact_core.plugins import load_entry_points, new_registry
from uniact_core.tokenizer import ModalityTokenizer


class Beep(ModalityTokenizer):
    name = "beep"
    token_rate = 4.0

    @property
    def codebook_size(self):
        return 16

    def encode(self, raw):
        return np.asarray(raw, dtype=np.int64) % 16


class BeepPlugin:
    @hookimpl
    def register_modalities(self, register):
        register(Beep())

    @hookimpl
    def register_trackers(self, register):
        register("still", lambda **options: None, description="does nothing")

    @hookimpl
    def register_commands(self, app):
        @app.command("beep")
        def beep():
            typer.echo("beep!")


def test_register_plugin_by_hand(fresh_registry):
    fresh_registry.add_plugin(BeepPlugin(), "beep-plugin")
    assert fresh_registry.modality("beep").codebook_size == 16
    assert "still" in fresh_registry.trackers
    assert fresh_registry.hooks_of["beep-plugin"] == ["register_commands", "register_modalities", "register_trackers"]
    assert fresh_registry.modalities["beep"].plugin.name == "beep-plugin"


def test_register_commands_hook(fresh_registry):
    from typer.testing import CliRunner

    from uniact_core.cli import build_app

    fresh_registry.add_plugin(BeepPlugin(), "beep-plugin")
    app = build_app()
    fresh_registry.register_commands(app)
    result = CliRunner().invoke(app, ["beep"])
    assert result.exit_code == 0 and "beep!" in result.output


def test_duplicate_modality_names_both_plugins(fresh_registry):
    fresh_registry.add_plugin(BeepPlugin(), "first")
    with pytest.raises(PluginConflictError, match="modality 'beep' is registered by both plugin 'first' and plugin 'second'"):
        fresh_registry.add_plugin(BeepPlugin(), "second")
    # the failed plugin left nothing behind
    assert set(fresh_registry.plugins) == {"first"}
    assert fresh_registry.modalities["beep"].plugin.name == "first"


def test_unknown_names(fresh_registry):
    with pytest.raises(PluginError, match="unknown modality 'nope'"):
        fresh_registry.modality("nope")
    with pytest.raises(PluginError, match="unknown tracker 'nope'"):
        fresh_registry.tracker("nope")


def test_registering_a_non_tokenizer_is_an_error(fresh_registry):
    class Bad:
        @hookimpl
        def register_modalities(self, register):
            register(object())

    with pytest.raises(PluginError, match="not a ModalityTokenizer"):
        fresh_registry.add_plugin(Bad(), "bad")


@pytest.fixture
def fake_distributions(tmp_path, monkeypatch):
    """Real distributions on sys.path: a working one, a broken one and a conflicting one."""
    def make(dist, module, source, group_name=None):
        (tmp_path / f"{module}.py").write_text(textwrap.dedent(source))
        info = tmp_path / f"{dist.replace('-', '_')}-1.0.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
        (info / "entry_points.txt").write_text(f"[uniact]\n{group_name or module} = {module}\n")

    beep = """
        import numpy as np
        from uniact_core.hookspecs import hookimpl
        from uniact_core.tokenizer import ModalityTokenizer

        class Beep(ModalityTokenizer):
            name = "beep"
            codebook_size = 16
            def encode(self, raw):
                return np.zeros(1, dtype=np.int64)

        @hookimpl
        def register_modalities(register):
            register(Beep())
    """
    make("uniact-beep", "uniact_beep", beep)
    make("uniact-broken", "uniact_broken", "raise RuntimeError('missing GPU driver')\n")
    make("uniact-beep-two", "uniact_beep_two", beep)
    monkeypatch.syspath_prepend(str(tmp_path))
    return tmp_path


def test_broken_plugin_is_reported_without_hiding_others(fake_distributions, monkeypatch):
    monkeypatch.setenv("UNIACT_LOAD_PLUGINS", "uniact-beep,uniact_broken,text")
    registry = new_registry()
    load_entry_points(registry)
    assert "beep" in registry.modalities and "text" in registry.modalities
    assert registry.modalities["beep"].plugin.distribution == "uniact-beep"
    assert [(f.name, f.distribution) for f in registry.failures] == [("uniact_broken", "uniact-broken")]
    assert "missing GPU driver" in registry.failures[0].error


def test_conflicting_distributions_disable_the_later_one(fake_distributions, monkeypatch):
    # Entry points load in name order, so uniact_beep_two is the later one on every machine.
    monkeypatch.setenv("UNIACT_LOAD_PLUGINS", "uniact-beep,uniact-beep-two,text")
    registry = new_registry()
    load_entry_points(registry)
    assert registry.modalities["beep"].plugin.distribution == "uniact-beep"
    assert "uniact_beep_two" not in registry.plugins and "text" in registry.modalities
    [failure] = registry.failures
    assert (failure.name, failure.distribution, failure.conflicts_with) == ("uniact_beep_two", "uniact-beep-two", "uniact-beep")
    assert "uniact-beep (plugin 'uniact_beep') and uniact-beep-two" in failure.error


def test_conflicting_trackers_stay_local_in_the_cli(fake_distributions):
    """Two distributions registering one tracker name: every command still runs, `uniact plugins`
    shows the clash and exits 0."""
    tracker = """
        from uniact_core.hookspecs import hookimpl

        @hookimpl
        def register_trackers(register):
            register("pd", lambda **options: None, description="a second pd")
    """
    (fake_distributions / "uniact_pd_clone.py").write_text(textwrap.dedent(tracker))
    info = fake_distributions / "uniact_pd_clone-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: uniact-pd-clone\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[uniact]\nzz_pd_clone = uniact_pd_clone\n")
    env = {"PYTHONPATH": str(fake_distributions)}
    result = run_cli("plugins", "--json", env=env)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    [failure] = [f for f in report["failures"] if f["name"] == "zz_pd_clone"]
    assert failure["distribution"] == "uniact-pd-clone" and failure["conflicts_with"] == "uniact-tracker-beyondmimic"
    assert any(m["name"] == "text" for p in report["plugins"] for m in p["modalities"])
    result = run_cli("vocab", env=env)
    assert result.returncode == 0, result.stderr


def test_load_plugins_selection(monkeypatch):
    monkeypatch.setenv("UNIACT_LOAD_PLUGINS", "")
    registry = new_registry()
    load_entry_points(registry)
    assert registry.plugins == {}
    monkeypatch.setenv("UNIACT_LOAD_PLUGINS", "uniact-modality-trajectory")
    registry = new_registry()
    load_entry_points(registry)
    assert list(registry.modalities) == ["trajectory"]
    monkeypatch.delenv("UNIACT_LOAD_PLUGINS")
    monkeypatch.setenv("UNIACT_DISABLE_PLUGIN_AUTOLOAD", "1")
    registry = new_registry()
    load_entry_points(registry)
    assert registry.plugins == {}


def test_importing_cli_has_no_side_effects():
    import subprocess

    code = (
        "import sys, uniact_core.cli, uniact_core.plugins as p;"
        "assert p._registry is None;"
        "assert not any(m.startswith('uniact_text') for m in sys.modules)"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_builtin_plugins_are_entry_points():
    names = {ep.name: ep.dist.name for ep in metadata.entry_points(group="uniact")}
    assert {
        "text": "uniact-modality-text",
        "motion": "uniact-modality-motion",
        "music": "uniact-modality-music",
        "trajectory": "uniact-modality-trajectory",
        "beyondmimic": "uniact-tracker-beyondmimic",
    }.items() <= names.items()
