"""A judge that cannot be fooled: the test plugin tests/plugins/uniact_cheater, installed as a
distribution, writes the reference pose into the judge's MuJoCo state every step. `uniact track`
refuses the run in one line, `uniact bench trackers` gives it a "tampered" verdict (never a
success), and an isolated controller (`--isolate`) cannot reach the state at all."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import plugin_distribution, run_cli

from uniact_core.errors import TamperError
from uniact_core.motion import MotionClip
from uniact_core.plugins import new_registry
from uniact_core.robot import g1

PLUGINS = Path(__file__).resolve().parent / "plugins"
sys.path.insert(0, str(PLUGINS))

import uniact_cheater


def _squat(seconds: float = 2.0) -> MotionClip:
    """Deep knee bends: PD alone falls, the cheater would 'track' them perfectly."""
    spec = g1()
    n = int(seconds * 50)
    dof = np.tile(np.asarray(spec.default_pos, dtype=np.float64), (n, 1))
    bend = 0.6 * (1 - np.cos(2 * np.pi * np.arange(n) / n))
    for side in ("left", "right"):
        dof[:, spec.index(f"{side}_knee_joint")] += 2 * bend
        dof[:, spec.index(f"{side}_hip_pitch_joint")] -= bend
        dof[:, spec.index(f"{side}_ankle_pitch_joint")] -= bend
    return MotionClip(dof, 50.0)


@pytest.fixture
def registry():
    reg = new_registry()
    reg.add_plugin(uniact_cheater, "cheater")
    return reg


def test_writing_the_state_voids_the_run(registry):
    with pytest.raises(TamperError, match=r"cheater.*in act\(\).*qpos.*void"):
        registry.tracker("cheater").run(_squat(), seed=0)


def test_changing_the_rules_is_caught_too(registry):
    """Loosening the fall rule or the effort limits, or replacing a method, is a change."""
    from uniact_core.tracker import Tracker

    class RuleBender(Tracker):
        name = "bender"

        def __init__(self, what):
            self.what = what

        def act(self, obs):
            sim = obs.robot._sim
            if self.what == "fall":
                sim.config.fall.gravity_z_threshold = 99.0
            elif self.what == "effort":
                sim.effort = np.full(29, 1e6)
            elif self.what == "gravity":
                sim.model.opt.gravity[:] = 0.0
            else:
                sim.fallen = lambda *a, **k: False
            return obs.ref_dof_pos

    from uniact_core.sim import Judge

    for what, field in (("fall", "config"), ("effort", "effort"), ("gravity", "opt.gravity"), ("method", "methods")):
        with pytest.raises(TamperError, match=field.replace(".", r"\.")):
            Judge(RuleBender(what)).run(_squat(0.2), seed=0)


def test_an_isolated_controller_cannot_reach_the_state(registry):
    judge = registry.tracker("cheater", isolate=True)
    try:
        result = judge.run(_squat(), seed=0)
    finally:
        judge.tracker.close()
    assert result.fell  # zero torques, honestly judged


def test_isolation_changes_nothing_for_an_honest_tracker():
    import uniact_beyondmimic

    reg = new_registry()
    reg.add_plugin(uniact_beyondmimic, "beyondmimic")
    clip = _squat(1.0)
    inside = reg.tracker("holosoma-wbt").run(clip, seed=0)
    judge = reg.tracker("holosoma-wbt", isolate=True)
    try:
        outside = judge.run(clip, seed=0)
    finally:
        judge.tracker.close()
    np.testing.assert_array_equal(inside.dof_pos, outside.dof_pos)
    assert judge.weights() == reg.tracker("holosoma-wbt").weights()


def test_track_cli_refuses_a_tampered_run_in_one_line(tmp_path):
    env = plugin_distribution(tmp_path, "uniact_cheater")
    ref = tmp_path / "squat.npz"
    _squat().save(ref)
    proc = run_cli("track", str(ref), "--tracker", "cheater", "--out", str(tmp_path / "r.npz"), env=env)
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "changed the judge's simulation" in lines[0] and "Traceback" not in proc.stderr
    assert not (tmp_path / "r.npz").exists()
    isolated = run_cli("track", str(ref), "--tracker", "cheater", "--isolate", "--out", str(tmp_path / "i.npz"), env=env)
    assert isolated.returncode == 0, isolated.stderr
    assert "fell=True" in isolated.stdout


def test_bench_trackers_gives_a_tampered_verdict(tmp_path):
    env = plugin_distribution(tmp_path, "uniact_cheater")
    folder = tmp_path / "refs"
    folder.mkdir()
    _squat(3.0).save(folder / "squat.npz")
    out = tmp_path / "bench.json"
    proc = run_cli("bench", "trackers", "--data", str(folder), "--trackers", "cheater,pd", "--settings", "unseen",
                   "--unseen", str(folder), "--no-dance", "--seconds", "2", "--workers", "1", "--no-resume",
                   "--json-out", str(out), env=env)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    result = json.loads(out.read_text())
    cheat = [r for r in result["runs"] if r["tracker"] == "cheater"]
    assert cheat and all(r["tampered"] and not r["success"] and r["fell"] for r in cheat)
    assert not any(r["tampered"] for r in result["runs"] if r["tracker"] == "pd")
    assert "tampered" in proc.stdout
