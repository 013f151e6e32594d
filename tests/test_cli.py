import json
import os
import subprocess
import sys

import pytest
from conftest import ROOT, run_cli


def test_plugins_json_lists_everything():
    result = run_cli("plugins", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    by_name = {p["name"]: p for p in data["plugins"]}
    assert by_name["motion"]["distribution"] == "uniact-modality-motion"
    motion = by_name["motion"]["modalities"][0]
    assert motion["codebook_size"] == 15_360 and motion["global_ids"] == [130_079, 145_438]
    assert by_name["text"]["modalities"][0]["global_ids"] == [0, 130_076]
    assert by_name["trajectory"]["hooks"] == ["register_commands", "register_modalities", "register_verifiers"]  # uniact data trajectory-pairs
    assert data["failures"] == []


def test_plugins_table_for_people():
    result = run_cli("plugins")
    assert result.returncode == 0, result.stderr
    for word in ("uniact-modality-music", "6,144", "145,439–151,582"):
        assert word in result.stdout


def test_vocab_json_and_table():
    layout = json.loads(run_cli("vocab", "--json").stdout)
    assert layout["mode"] == "substitute"
    starts = {r["name"]: r["start"] for r in layout["ranges"]}
    assert starts["<SOM>"] == 130_077 and starts["trajectory"] == 151_583
    table = run_cli("vocab", "--mode", "append").stdout
    assert "0–151,642" in table


def test_errors_are_one_line_with_exit_code_2():
    result = run_cli("vocab", "--mode", "sideways")
    assert result.returncode == 2
    assert result.stderr.strip() == "error: unknown allocation mode 'sideways'; use 'substitute' or 'append'"
    debug = run_cli("--debug", "vocab", "--mode", "sideways")
    assert debug.returncode != 0 and "Traceback" in debug.stderr


def test_no_plugins_is_reported_not_crashed():
    result = run_cli("plugins", env={"UNIACT_LOAD_PLUGINS": ""})
    assert result.returncode == 0
    assert "exactly one text vocabulary is needed" in result.stdout


def test_example_plugin_joins_the_vocabulary_with_no_core_change(tmp_path):
    """Install examples/uniact-modality-gesture for real (into a target dir) and look for it."""
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
         "--target", str(tmp_path), str(ROOT / "examples" / "uniact-modality-gesture")],
        check=True, capture_output=True, timeout=300,
    )  # fmt: skip
    env = {"PYTHONPATH": os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])}
    data = json.loads(run_cli("plugins", "--json", env=env).stdout)
    gesture = {p["name"]: p for p in data["plugins"]}["gesture"]
    assert gesture["distribution"] == "uniact-modality-gesture"
    assert gesture["modalities"][0]["codebook_size"] == 100
    layout = json.loads(run_cli("vocab", "--json", env=env).stdout)
    ranges = {r["name"]: r for r in layout["ranges"]}
    # 100 more codes: the text range shrinks by 100, everything stays contiguous below 151,643.
    assert ranges["text"]["size"] == 130_077 - 100
    assert ranges["gesture"]["start"] == ranges["trajectory"]["start"] + 60
    assert ranges["gesture"]["start"] + 100 == 151_643
    assert "<gesture>" in ranges and "</gesture>" in ranges
    # its declared instruction is an option of generate and client, with no core change
    for command in ("generate", "client"):
        assert "--gesture" in run_cli(command, "--help", env=env).stdout


def test_name_value_options_are_parsed_or_refused_by_name():
    from uniact_core.errors import UniactInputError
    from uniact_core.options import name_values

    assert name_values(["ours=models/generator", "small = runs/x"], "--model") == {"ours": "models/generator", "small": "runs/x"}
    for bad in (["ours"], ["=dir"], ["ours="], ["a=1", "a=2"]):
        with pytest.raises(UniactInputError, match="--model"):
            name_values(bad, "--model")


@pytest.mark.parametrize(
    "args, message",
    [
        (["nosuch"], "error: No such command 'nosuch'. (see 'uniact --help')"),
        (["vocab", "--bogus"], "error: No such option: --bogus (see 'uniact vocab --help')"),
        (["render"], "error: Missing argument 'clip'. (see 'uniact render --help')"),
        (["train", "tokenizer"], "error: Missing argument 'modality'. (see 'uniact train tokenizer --help')"),
        (["generate", "--text"], "error: Option '--text' requires an argument."),
    ],
)
def test_usage_errors_are_one_line_with_exit_code_2(args, message):
    result = run_cli(*args)
    assert (result.returncode, result.stderr.strip()) == (2, message)
    debug = run_cli("--debug", *args)
    assert debug.returncode != 0 and "Traceback" in debug.stderr


def test_ctrl_c_exits_130_with_one_line():
    """KeyboardInterrupt inside a command (typer turns it into a returned 130) reaches the shell as 130."""
    code = """
from uniact_core import plugins
from uniact_core.hookspecs import hookimpl

class Interrupted:
    @hookimpl
    def register_commands(self, app):
        @app.command("wait")
        def wait():
            raise KeyboardInterrupt

registry = plugins.new_registry()
registry.add_plugin(Interrupted(), "interrupted")
plugins._registry = registry
from uniact_core.cli import main
main(["wait"])
"""
    result = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=120)
    assert (result.returncode, result.stderr.strip()) == (130, "interrupted")


def test_bare_uniact_shows_help():
    result = run_cli()
    assert result.returncode == 0 and "Commands" in result.stdout + result.stderr
