"""Tracker v2 training (issue 13): BeyondMimic rewards/terminations on hand-made states, the
adaptive start-time sampler, the privileged teacher's orientation, the judge's fall rule with a
reference root, the tracking VecEnv, and PPO (rsl-rl-lib) / DAgger end to end on tiny configs."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import wheel_available as _wheel_available

from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.rotations import quat_mul, yaw_quat

needs_holosoma = pytest.mark.skipif(not _wheel_available(), reason="holosoma-inference 0.1.3 wheel is in no cache")
pytest.importorskip("rsl_rl")

from uniact_beyondmimic import mdp

B = len(mdp.BODIES)


def _axis_quat(axis, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=np.float64) / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def _state(n: int = 1, **robot) -> mdp.TrackState:
    """Robot == reference (a standing pose, bodies on a line) unless overridden."""
    rng = np.random.default_rng(0)
    pos = np.tile(rng.uniform(-0.3, 0.3, (1, B, 3)) + [0, 0, 0.7], (n, 1, 1))
    quat = np.tile([1.0, 0, 0, 0], (n, B, 1))
    zero = np.zeros((n, B, 3))
    fields = {"body_pos": pos.copy(), "body_quat": quat.copy(), "body_lin_vel": zero.copy(), "body_ang_vel": zero.copy(),
                  "ref_body_pos": pos.copy(), "ref_body_quat": quat.copy(), "ref_body_lin_vel": zero.copy(),
                  "ref_body_ang_vel": zero.copy(), "dof_pos": np.tile(g1().default_pos, (n, 1)), "action": np.zeros((n, 29)),
                  "prev_action": np.zeros((n, 29)), "undesired_contacts": np.zeros(n),
                  "dof_lower": np.asarray(g1().lower), "dof_upper": np.asarray(g1().upper)}  # fmt: skip
    fields.update(robot)
    return mdp.TrackState(**fields)


def test_a_perfect_track_earns_every_tracking_reward_and_no_penalty():
    s = _state()
    total, terms = mdp.reward(s, dt=0.02)
    for name in ("anchor_pos", "anchor_ori", "body_pos", "body_ori", "body_lin_vel", "body_ang_vel"):
        fn, weight = mdp.REWARDS[name]
        assert fn(s)[0] == pytest.approx(1.0)
        assert terms[name][0] == pytest.approx(weight * 0.02)
    for name in ("action_rate", "joint_limits", "undesired_contacts"):
        assert mdp.REWARDS[name][0](s)[0] == 0.0
    assert total[0] == pytest.approx(0.02 * 5.0)  # 0.5 + 0.5 + 1 + 1 + 1 + 1
    assert not mdp.terminated(s)[0][0]


def test_rewards_have_beyondmimic_sigmas():
    # the anchor 0.3 m off (σ 0.3) pays exp(-1); a 0.4 rad anchor rotation (σ 0.4) too
    s = _state()
    s.body_pos[:, mdp.ANCHOR, 0] += 0.3
    assert mdp.anchor_pos(s)[0] == pytest.approx(np.exp(-1.0))
    s = _state()
    s.body_quat[:, mdp.ANCHOR] = _axis_quat([0, 1, 0], 0.4)
    assert mdp.anchor_ori(s)[0] == pytest.approx(np.exp(-1.0))
    # every body 1 m/s off (σ 1.0), every body 3.14 rad/s off (σ 3.14)
    s = _state()
    s.body_lin_vel[..., 2] = 1.0
    s.body_ang_vel[..., 0] = 3.14
    assert mdp.body_lin_vel(s)[0] == pytest.approx(np.exp(-1.0))
    assert mdp.body_ang_vel(s)[0] == pytest.approx(np.exp(-1.0))
    # action rate: Σ (a - a_prev)²; joint limits: Σ distance beyond the soft limits
    s = _state(action=np.full((1, 29), 0.5))
    assert mdp.action_rate(s)[0] == pytest.approx(29 * 0.25)
    q = np.array(g1().default_pos, dtype=np.float64)
    q[0] = g1().upper[0] + 0.1
    assert mdp.joint_limits(_state(dof_pos=q[None]))[0] == pytest.approx(0.1)


def test_world_frame_body_reward_pays_for_walking_the_path_anchor_frame_does_not():
    # the whole robot 0.5 m beside the reference's path, posture perfect
    s = _state()
    s.body_pos[..., 0] += 0.5
    assert mdp.body_pos(s)[0] == pytest.approx(np.exp(-0.25 / 0.09))
    s.body_frame = "anchor"
    assert mdp.body_pos(s)[0] == pytest.approx(1.0)
    # anchor frame still sees a posture error: the reference turned 90° about the anchor
    s = _state(body_frame="anchor")
    turn = yaw_quat(np.pi / 2)
    s.body_quat[:] = quat_mul(turn, s.body_quat)
    rel, _ = mdp.relative_ref_bodies(s)
    assert np.allclose(rel[:, mdp.ANCHOR], s.body_pos[:, mdp.ANCHOR])
    assert mdp.body_pos(s)[0] < 0.9


def test_terminations_fire_at_beyondmimic_thresholds():
    s = _state(n=4)
    s.body_pos[1, mdp.ANCHOR, 2] -= 0.3  # anchor 0.3 m low
    s.body_pos[2, mdp.ANCHOR, 2] -= 0.2  # within 0.25 m
    s.body_quat[3, mdp.ANCHOR] = _axis_quat([0, 1, 0], np.pi / 2)  # torso horizontal: |Δg_z| = 1
    done, hits = mdp.terminated(s)
    assert done.tolist() == [False, True, False, True]
    assert hits["anchor_height"].tolist() == [False, True, False, False]
    assert hits["anchor_gravity"].tolist() == [False, False, False, True]
    s = _state()
    s.body_pos[:, mdp.END_EFFECTORS[2], 2] += 0.3  # a wrist 0.3 m above its reference
    assert mdp.terminated(s)[1]["end_effector_height"][0]


def test_privileged_observation_is_zero_error_on_a_perfect_track():
    s = _state()
    obs = mdp.privileged(s, np.zeros((1, 3)))
    assert obs.shape == (1, mdp.PRIVILEGED_DIM)
    assert np.allclose(obs[0, :3], 0) and np.allclose(obs[0, 3:9], [1, 0, 0, 1, 0, 0])
    body, ref = obs[0, 12 : 12 + 3 * B], obs[0, 12 + 3 * B :]
    assert np.allclose(body, ref)


def test_adaptive_sampler_moves_start_times_to_where_the_robot_falls():
    from uniact_beyondmimic.motions import AdaptiveSampler

    sampler = AdaptiveSampler([500, 500], uniform=0.1)
    assert np.allclose(sampler.probabilities(), 1 / 20)
    for _ in range(50):
        sampler.update(1, 300, 360, failed=True)  # reference 1 always falls in its 8th second
        sampler.update(0, 0, 499, failed=False)
    p = sampler.probabilities()
    assert p.argmax() == sampler.offsets[1] + 7
    assert p[sampler.offsets[1] + 6] > p[sampler.offsets[1] + 8]  # a little before the fall, not after
    assert p.min() >= 0.1 / 20 - 1e-12  # the uniform floor
    rng = np.random.default_rng(0)
    starts = [sampler.sample(rng) for _ in range(200)]
    assert sum(r == 1 and 300 <= f < 400 for r, f in starts) > 100
    assert all(0 <= f < 500 for _, f in starts)


def test_source_weights_give_each_kind_its_share():
    from uniact_beyondmimic.motions import AdaptiveSampler, Reference, source_weights

    def ref(source, n):
        z = np.zeros((n, 29))
        return Reference(source, z, z, np.zeros((n, 3)), np.tile([1.0, 0, 0, 0], (n, 1)), True, source)

    refs = [ref("real", 100), ref("ua:text", 1000), ref("ua:music", 3000)]
    sampler = AdaptiveSampler([r.num_frames for r in refs], source_weights(refs, {"real": 0.5, "dataset": 0.5}))
    p = sampler.probabilities()
    assert p[: sampler.offsets[1]].sum() == pytest.approx(0.5, abs=0.02)


def test_real_corpus_pieces_join_into_whole_clips(tmp_path):
    from uniact_beyondmimic.motions import real_corpus_clips

    from uniact_core.dataset.format import Sample, write_dataset

    t = np.arange(120) / 30
    q = np.tile(g1().default_pos, (120, 1)) + 0.2 * np.sin(t)[:, None]
    root = np.zeros((120, 3)) + [0, 0, 0.78]
    quat = np.tile([1.0, 0, 0, 0], (120, 1))
    samples, splits = [], {}
    for k, (a, b) in enumerate([(0, 60), (60, 120)]):
        clip = MotionClip(q[a:b].astype(np.float32), 30.0, root_pos=root[a:b], root_quat=quat[a:b])
        samples.append(Sample("motion", f"walk@{a:06d}", clip, labels={"source": "walk", "start_frame": a}))
        splits[f"motion:walk@{a:06d}"] = "train"
    write_dataset(tmp_path / "real", samples, {"name": "t"}, seed=0, splits=splits)
    clips = real_corpus_clips(tmp_path / "real")
    assert len(clips) == 1 and clips[0].num_frames == 120 and clips[0].root_quat is not None
    assert real_corpus_clips(tmp_path / "real", skip=("wal",)) == []  # --skip-source: by name prefix
    assert len(real_corpus_clips(tmp_path / "real", skip=("climb-",))) == 1


@needs_holosoma
def test_privileged_teacher_gets_the_true_torso_orientation():
    from uniact_beyondmimic.trackers import HolosomaWBTTracker

    from uniact_core.sim import G1Sim, RobotView
    from uniact_core.tracker import Observation

    sim = G1Sim()
    sim.reset()
    view = RobotView(sim)
    q = np.asarray(g1().default_pos, dtype=np.float64)
    pitch = _axis_quat([0, 1, 0], 0.6)
    local = view.reference_frame(q)["torso_quat"]
    for root_orientation, expected in ((True, quat_mul(pitch, local)), (False, local)):
        teacher = HolosomaWBTTracker(root_orientation=root_orientation)
        teacher.reset()
        # the reference heads 90° left; the robot heads 0°: the start heading is turned onto the robot's
        ref_quat = quat_mul(yaw_quat(np.pi / 2), pitch)
        ctx = teacher.context(Observation(view, q, np.zeros(29), 0, np.zeros(3), ref_quat))
        assert np.allclose(np.abs(ctx.ref_torso_quat @ expected), 1.0, atol=1e-9)
    teacher = HolosomaWBTTracker()
    teacher.reset()
    ctx = teacher.context(Observation(view, q, np.zeros(29), 0))  # no root: FK with an upright pelvis
    assert np.allclose(np.abs(ctx.ref_torso_quat @ local), 1.0)


def test_fall_rule_compares_with_the_references_own_lean():
    from uniact_core.sim import G1Sim

    sim = G1Sim()
    sim.reset()
    q = np.asarray(g1().default_pos, dtype=np.float64)
    sim.step(q)
    assert not sim.fallen(q)
    leaning = _axis_quat([0, 1, 0], 1.5)  # the reference bent over (86°): an upright robot is not doing it
    assert not sim.fallen(q, np.array([1.0, 0, 0, 0]))
    assert sim.fallen(q, leaning) and sim.last_fall_reason.startswith("torso tilt")


def test_set_state_puts_the_robot_on_a_reference_pose_above_the_floor():
    from uniact_core.sim import G1Sim

    sim = G1Sim()
    sim.reset()
    q = np.asarray(g1().default_pos, dtype=np.float64)
    sim.set_state([1.0, 2.0, 0.3], yaw_quat(0.5), q, root_lin_vel=[0.5, 0, 0])  # 0.3 m: feet below the floor
    assert np.allclose(sim.root_pos()[:2], [1.0, 2.0])
    assert sim.root_pos()[2] > 0.7
    assert sim.kinematics.feet_heights(q, sim.root_pos(), sim.root_quat()).min() == pytest.approx(0.0, abs=1e-6)
    pos, _quat, lin, _ang = sim.body_states(np.array([sim.model.body("pelvis").id]))
    assert np.allclose(pos[0], sim.root_pos()) and np.allclose(lin[0], [0.5, 0, 0])


def _tiny_library(n: int = 2):
    from uniact_beyondmimic.motions import LibraryConfig

    return LibraryConfig(procedural=n, procedural_seconds=3.0, seed=0)


def test_student_weights_load_into_the_rsl_rl_actor_exactly(tmp_path):
    import torch
    from rsl_rl.runners import OnPolicyRunner
    from uniact_beyondmimic.distill import STUDENT_OBS_DIM, Student, export_onnx
    from uniact_beyondmimic.motions import reference_library
    from uniact_beyondmimic.onnx_policy import OnnxPolicy
    from uniact_beyondmimic.ppo import PPOConfig, export_actor, load_student_into, runner_config
    from uniact_beyondmimic.ppo_env import EnvConfig, TrackingVecEnv

    torch.manual_seed(0)
    student = Student(hidden=(32, 16))
    student.set_normalization(np.random.default_rng(0).normal(0, 2, (100, STUDENT_OBS_DIM)))
    export_onnx(student, tmp_path / "student.onnx")
    config = PPOConfig(num_envs=2, workers=0, actor_hidden=(32, 16), critic_hidden=(32, 16), steps_per_env=2)
    env = TrackingVecEnv(reference_library(_tiny_library()), EnvConfig(), 2, 0, 0)
    runner = OnPolicyRunner(env, runner_config(config), log_dir=None, device="cpu")
    actor = runner.alg.get_policy()
    load_student_into(actor, tmp_path / "student.onnx")
    obs = env.get_observations()
    with torch.no_grad():
        ours = actor(obs).numpy()
    onnx = OnnxPolicy(tmp_path / "student.onnx")
    theirs = np.stack([onnx.act(o) for o in obs["actor"].numpy().astype(np.float64)])
    assert np.allclose(ours, theirs, atol=1e-4)
    export_actor(actor, tmp_path / "back.onnx")
    again = OnnxPolicy(tmp_path / "back.onnx")
    assert np.allclose(np.stack([again.act(o) for o in obs["actor"].numpy().astype(np.float64)]), theirs, atol=1e-4)
    env.close()


def test_vec_env_steps_resets_and_reports_rsl_rl_shapes():
    import torch
    from uniact_beyondmimic.motions import reference_library
    from uniact_beyondmimic.ppo_env import EnvConfig, TrackingVecEnv

    env = TrackingVecEnv(reference_library(_tiny_library()), EnvConfig(episode_seconds=0.2), 3, 0, 0)
    obs = env.get_observations()
    assert obs["actor"].shape == (3, 151) and obs["critic"].shape == (3, 151 + mdp.PRIVILEGED_DIM)
    dones = []
    for _ in range(12):
        obs, rew, done, extras = env.step(torch.zeros(3, 29))
        assert rew.shape == (3,) and torch.isfinite(rew).all() and extras["time_outs"].shape == (3,)
        dones.append(done)
    assert torch.stack(dones).any(dim=0).all()  # 10-step episodes ended (time-out or fall) and restarted
    assert env.episodes_done >= 3 and (env.episode_length_buf < 12).all()
    env.close()


def test_ppo_runs_end_to_end_writes_and_resumes_a_checkpoint(tmp_path):
    from uniact_beyondmimic.distill import Student, export_onnx
    from uniact_beyondmimic.ppo import PPOConfig, train_ppo
    from uniact_beyondmimic.trackers import BeyondMimicTracker

    from uniact_core.sim import Judge

    export_onnx(Student(hidden=(32, 16)), tmp_path / "init.onnx")
    config = PPOConfig(iterations=2, num_envs=2, workers=0, steps_per_env=8, save_every=1, actor_hidden=(32, 16),
                       critic_hidden=(32, 16), init=str(tmp_path / "init.onnx"), library=_tiny_library())  # fmt: skip
    out = tmp_path / "ppo"
    summary = train_ppo(out, config, log=lambda *_: None)
    assert [row["iteration"] for row in summary["history"]] == [1, 2]
    assert (out / "checkpoint.pt").is_file() and (out / "policy.onnx").is_file()
    assert summary["history"][0]["env_steps"] == 16 and summary["history"][0]["env_steps_per_s"] > 0
    config.iterations = 3
    again = train_ppo(out, config, log=lambda *_: None)
    assert [row["iteration"] for row in again["history"]] == [1, 2, 3]
    result = Judge(BeyondMimicTracker(out / "policy.onnx")).run(MotionClip(np.tile(g1().default_pos, (10, 1)), 50.0))
    assert len(result.dof_pos) >= 1
    assert json.loads((out / "config.json").read_text())["num_envs"] == 2


@needs_holosoma
def test_dagger_with_a_library_runs_and_resumes(tmp_path):
    from uniact_beyondmimic.distill import DistillConfig, train

    from uniact_core.dataset.format import Sample, write_dataset

    t = np.arange(90) / 30
    q = np.tile(g1().default_pos, (90, 1)).astype(np.float32)
    q[:, g1().index("left_shoulder_pitch_joint")] -= 0.5 * np.sin(t)
    clip = MotionClip(q, 30.0, root_pos=np.tile([0, 0, 0.78], (90, 1)), root_quat=np.tile([1.0, 0, 0, 0], (90, 1)))
    write_dataset(tmp_path / "real", [Sample("motion", "arm@000000", clip, labels={"source": "arm", "start_frame": 0})],
                  {"name": "t"}, seed=0, splits={"motion:arm@000000": "train"})  # fmt: skip
    config = DistillConfig(iterations=1, references_per_iter=2, seconds=1.0, epochs=1, hidden=(16,), workers=0,
                           real=str(tmp_path / "real"), dataset_fraction=1.0)  # fmt: skip
    summary = train(tmp_path / "dagger", config, log=lambda *_: None)
    row = summary["history"][0]
    assert row["new_samples"] == 100 and row["samples_per_s"] > 0  # two 1 s episodes at 50 Hz
    config.iterations = 2
    again = train(tmp_path / "dagger", config, log=lambda *_: None)
    assert [r["iteration"] for r in again["history"]] == [0, 1]


@needs_holosoma
def test_evaluation_judges_walks_by_where_the_pelvis_went():
    """Issue 13's walk success: standing still beside a standing reference is walked; standing
    still while the reference walks 3 m away is not, even though nothing fell."""
    from uniact_beyondmimic.evaluate import WALK_SUCCESS_M, _run

    n = 150
    q = np.tile(g1().default_pos, (n, 1))
    quat = np.tile([1.0, 0, 0, 0], (n, 1))
    still = np.tile([0.0, 0.0, 0.79], (n, 1))
    walking = still + np.linspace(0, 3.0, n)[:, None] * [1.0, 0, 0]
    runs = {name: _run(("holosoma-wbt", None, "walk", name, MotionClip(q, 50.0, root_pos=root, root_quat=quat), 0))
            for name, root in (("still", still), ("walking", walking))}  # fmt: skip
    assert not runs["still"]["fell"] and not runs["walking"]["fell"]
    assert runs["still"]["root_path_rmse_m"] < 0.2 and runs["still"]["walked"]
    assert runs["walking"]["root_path_rmse_m"] > WALK_SUCCESS_M and not runs["walking"]["walked"]


def test_dagger_with_a_generic_teacher_labels_its_targets_in_the_students_space(tmp_path):
    """`--teacher twist2`: any registered tracker teaches through its PD targets; the exported
    student carries the teacher's gains and the generic action scale, and its targets for the
    states it saw are the teacher's."""
    pytest.importorskip("uniact_twist2")
    from uniact_beyondmimic.distill import STUDENT_ACTION_SCALE, DistillConfig, train
    from uniact_beyondmimic.onnx_policy import OnnxPolicy

    from uniact_core.plugins import get_registry

    config = DistillConfig(iterations=1, references_per_iter=2, seconds=1.0, epochs=1, hidden=(16,), workers=0,
                           teacher="twist2", randomize=False)  # fmt: skip
    summary = train(tmp_path / "dagger", config, log=lambda *_: None)
    assert summary["history"][0]["new_samples"] == 100
    spec = OnnxPolicy(tmp_path / "dagger" / "policy.onnx").spec
    kp, kd = get_registry().tracker("twist2").tracker.gains()
    np.testing.assert_allclose(spec.kp, kp)
    np.testing.assert_allclose(spec.kd, kd)
    np.testing.assert_allclose(spec.action_scale, STUDENT_ACTION_SCALE)
    data = np.load(tmp_path / "dagger" / "data_00.npz")
    # β = 1 on the first iteration: every executed action is the teacher's, and the student's
    # previous-action input is that label one step later
    np.testing.assert_allclose(data["obs"][1:50, -29:], data["act"][:49], atol=1e-5)
