"""The core's judge (uniact_core.sim): a tracker plugin provides a controller, the core steps the
G1 and applies the one fall rule. The test plugin tests/plugins/uniact_liar goes limp and claims it
never falls; it is still judged fallen, through the registry, `uniact track` and `uniact bench trackers`."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import plugin_distribution, run_cli

from uniact_core.errors import PluginError
from uniact_core.motion import MotionClip
from uniact_core.plugins import new_registry
from uniact_core.robot import g1
from uniact_core.sim import Judge, RobotView
from uniact_core.tracker import Observation, Tracker

PLUGINS = Path(__file__).resolve().parent / "plugins"
sys.path.insert(0, str(PLUGINS))

import uniact_liar


def standing(seconds: float = 3.0) -> MotionClip:
    return MotionClip(np.tile(np.asarray(g1().default_pos, dtype=np.float64), (int(seconds * 50), 1)), 50.0)


@pytest.fixture
def registry():
    import uniact_beyondmimic

    reg = new_registry()
    reg.add_plugin(uniact_beyondmimic, "beyondmimic")
    reg.add_plugin(uniact_liar, "liar")
    return reg


def test_a_tracker_that_claims_never_to_fall_is_judged_fallen(registry):
    judge = registry.tracker("liar")
    assert isinstance(judge, Judge) and judge.name == "liar"
    result = judge.run(standing(), seed=0)
    assert judge.tracker.fell() is False  # what it claims ...
    assert result.fell and result.fall_step is not None  # ... is not what the judge sees
    assert result.root_pos[-1, 2] < 0.4, "the robot is on the floor"
    assert "floor contact" in result.info["fall_reason"] or "tilt" in result.info["fall_reason"]
    assert judge.tracker.steps == result.fall_step + 1  # the judge stopped the episode there


def needs_student():
    from uniact_beyondmimic.trackers import default_student_path

    if not default_student_path().is_file():
        pytest.skip(f"no shipped tracker at {default_student_path()}")


def test_the_same_judge_keeps_a_tracked_robot_up(registry):
    needs_student()
    result = registry.tracker("beyondmimic").run(standing(), seed=0)
    assert not result.fell, result.info
    assert result.root_pos[:, 2].min() > 0.6


def test_a_controller_sees_only_a_read_only_view():
    seen: list[Observation] = []

    class Spy(Tracker):
        name = "spy"

        def act(self, obs):
            seen.append(obs)
            return obs.ref_dof_pos

    judge = Judge(Spy())
    judge.run(standing(0.1), seed=0)
    obs = seen[0]
    assert isinstance(obs.robot, RobotView) and not hasattr(obs.robot, "data")
    assert [o.step for o in seen] == list(range(5))
    q = obs.robot.dof_pos()
    q[:] = 99.0  # a copy: the controller cannot move the robot by writing to what it reads
    assert np.abs(judge.sim.dof_pos()).max() < 5.0


def test_gains_and_bad_actions_are_checked():
    class Stiff(Tracker):
        name = "stiff"

        def gains(self):
            return np.full(29, 10.0), np.full(29, 1.0)

        def act(self, obs):
            return np.zeros(3)

    judge = Judge(Stiff())
    judge.reset()
    assert (judge.sim.kp == 10.0).all() and (judge.sim.kd == 1.0).all()
    with pytest.raises(PluginError, match="29"):
        judge.step(np.asarray(g1().default_pos))
    with pytest.raises(PluginError, match="not a uniact_core.tracker.Tracker"):
        Judge(object())  # type: ignore[arg-type]


def test_a_factory_returning_no_tracker_is_a_plugin_error():
    from uniact_core.hookspecs import hookimpl

    class Old:
        @hookimpl
        def register_trackers(self, register):
            register("old", lambda **options: object())

    reg = new_registry()
    reg.add_plugin(Old(), "old")
    with pytest.raises(PluginError, match="not a uniact_core.tracker.Tracker"):
        reg.tracker("old")


def test_track_cli_judges_a_third_party_tracker(tmp_path):
    env = plugin_distribution(tmp_path, "uniact_liar")
    ref = tmp_path / "stand.npz"
    standing(2.0).save(ref)
    out = tmp_path / "result.npz"
    proc = run_cli("track", str(ref), "--tracker", "liar", "--out", str(out), env=env)
    assert proc.returncode == 0, proc.stderr
    assert "fell=True" in proc.stdout and "floor contact" in proc.stdout
    with np.load(out) as data:
        assert bool(data["fell"]) and float(data["fall_time_s"]) < 2.0


def test_bench_trackers_cli_judges_a_third_party_tracker(tmp_path):
    needs_student()
    from conftest import wave

    from uniact_core.dataset.format import Sample, write_dataset

    rng = np.random.default_rng(0)
    samples = [Sample("text", f"{side}{i}", wave(side, 2.5, rng), texts=[f"wave the {side} hand"])
               for i in range(3) for side in ("left", "right")]  # fmt: skip
    data = write_dataset(tmp_path / "data", samples, {"name": "judge", "scale": "test"}, seed=0)
    env = plugin_distribution(tmp_path, "uniact_liar")
    out = tmp_path / "bench.json"
    proc = run_cli("bench", "trackers", "--data", str(data), "--trackers", "liar,beyondmimic", "--settings", "reconstruction",
                   "--clips", "2", "--seconds", "2", "--workers", "1", "--no-resume", "--json-out", str(out), env=env)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    rows = {row["tracker"]: row["reconstruction"] for row in json.loads(out.read_text())["table"]}
    assert rows["liar"]["n"] == 2 and rows["liar"]["falls"] == 2 and rows["liar"]["success_rate"] == 0.0
    assert rows["beyondmimic"]["falls"] == 0


def test_tutorial_tracker_installed_beside_ours_is_judged_like_ours(tmp_path):
    """examples/uniact-tracker-onnx (written from docs/plugins/tracker-tutorial.md, core imports
    only), installed for real: `uniact track` runs it through the same judge as `beyondmimic`;
    on the shipped policy both give the same robot motion."""
    import os
    import subprocess

    needs_student()
    root = Path(__file__).resolve().parent.parent
    target = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
         "--target", str(target), str(root / "examples" / "uniact-tracker-onnx")],
        check=True, capture_output=True, timeout=300,
    )  # fmt: skip
    env = {"PYTHONPATH": os.pathsep.join([str(target), os.environ.get("PYTHONPATH", "")])}
    listed = json.loads(run_cli("plugins", "--json", env=env).stdout)
    assert {p["name"]: p for p in listed["plugins"]}["onnx_tracker"]["trackers"][0]["name"] == "my-policy"
    ref = tmp_path / "stand.npz"
    standing(2.0).save(ref)
    outputs = {}
    for name in ("my-policy", "beyondmimic"):
        outputs[name] = tmp_path / f"{name}.npz"
        proc = run_cli("track", str(ref), "--tracker", name, "--out", str(outputs[name]), env=env)
        assert proc.returncode == 0, proc.stderr
        assert "fell=False" in proc.stdout
    with np.load(outputs["my-policy"]) as mine, np.load(outputs["beyondmimic"]) as ours:
        np.testing.assert_array_equal(mine["dof_pos"], ours["dof_pos"])


def test_an_option_a_tracker_does_not_take_is_one_input_error(registry, tmp_path):
    from uniact_core.errors import UniactInputError

    with pytest.raises(UniactInputError, match="'liar' does not take policy"):
        registry.tracker("liar", policy="x.onnx")
    ref = tmp_path / "stand.npz"
    standing(0.5).save(ref)
    proc = run_cli("track", str(ref), "--tracker", "liar", "--policy", "x.onnx", env=plugin_distribution(tmp_path, "uniact_liar"))
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def test_the_reset_stands_the_robot_in_the_references_tilt_when_its_feet_are_on_its_floor():
    """A reference leaning 20° at its first frame starts leaning 20° (its heading dropped), lowest
    sole on the floor; one whose first frame floats 1 m above its floor (a capture glitch) starts
    upright. Without a root: upright, as before."""
    from uniact_core.kinematics import G1Kinematics
    from uniact_core.rotations import quat_mul, yaw_quat

    class Hold(Tracker):
        name = "hold"

        def act(self, obs):
            return obs.ref_dof_pos

    q = np.tile(np.asarray(g1().default_pos, dtype=np.float64), (10, 1))
    pitch = np.array([np.cos(0.175), 0.0, np.sin(0.175), 0.0])  # 20° about y
    lean = quat_mul(yaw_quat(1.2), pitch)
    kin = G1Kinematics()
    z = -float(kin.feet_heights(q[0], np.zeros(3), lean).min())
    on_floor = MotionClip(q, 50.0, root_pos=np.tile([3.0, 1.0, z], (10, 1)), root_quat=np.tile(lean, (10, 1)))
    judge = Judge(Hold())
    assert judge.start_tilt(on_floor) is not None
    judge.reset(q[0], root_quat=judge.start_tilt(on_floor))
    np.testing.assert_allclose(judge.sim.root_quat(), pitch, atol=1e-6)
    assert abs(float(kin.feet_heights(q[0], judge.sim.root_pos(), judge.sim.root_quat()).min())) < 1e-6
    floating = MotionClip(q, 50.0, root_pos=np.tile([3.0, 1.0, z + 1.0], (10, 1)), root_quat=np.tile(lean, (10, 1)))
    assert judge.start_tilt(floating) is None
    assert judge.start_tilt(MotionClip(q, 50.0)) is None
    result = judge.run(floating)
    np.testing.assert_allclose(result.root_quat[0][[1, 2]], 0.0, atol=0.05)  # started upright
