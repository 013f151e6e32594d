"""UniAct's G1 tracking task for mjlab 1.6.0 (MuJoCo Warp): mjlab's BeyondMimic tracking task
(rewards, terminations, events, PPO settings, privileged critic) on a corpus exported by
``uniact train tracker-mjlab``, with UniAct's 151-D student observation as the actor's.

This file runs in mjlab's own environment (``pip install mjlab==1.6.0``); UniAct never imports it.

    python uniact_mjlab.py dry-run --motion corpus.npz [--build] [--iterations N] [--envs N]
    python uniact_mjlab.py train --motion corpus.npz [mjlab train options, e.g. --env.scene.num-envs 4096]

``dry-run`` builds and prints the environment and PPO configuration and checks the corpus against
mjlab's G1 (joint and body names, 50 fps); ``--build`` also builds the environment (on the CPU
unless CUDA is there) and steps it, ``--iterations N`` then trains N PPO iterations. ``train``
is mjlab's own ``train`` command for task ``Uniact-Tracking-Flat-G1`` (one GPU: the task is
registered in this process, so mjlab's multi-GPU launcher, whose workers import only mjlab's
tasks, does not see it); the ONNX it writes beside each checkpoint (the policy alone, inputs
``obs``, output ``actions``) carries mjlab's metadata (joint names, gains, default pose, action scale,
observation names and scales) and loads back in UniAct with
``uniact track REF --tracker beyondmimic --policy FILE.onnx``.

Actor observation, in this order (docs/TRACKERS.md, "beyondmimic observation"; UniAct's term
names, so UniAct's loader maps them by name): ``ref_dof_pos`` (q_ref − default) 29 ·
``ref_dof_vel`` ×0.1 29 · ``dof_pos`` (q − default) 29 · ``dof_vel`` ×0.1 29 ·
``projected_gravity`` (pelvis frame) 3 · ``base_ang_vel`` (pelvis frame) ×0.25 3 · ``actions``
(previous raw action) 29 — no global orientation and no anchor position.

The corpus: ``corpus.npz`` holds every exported clip back to back; ``clip_starts`` says where each
begins. mjlab's motion command plays one file; :class:`CorpusMotionCommand` resamples an episode
that reaches the last frame of its clip (as mjlab does at the end of its single motion), so no
episode runs across a seam into the next clip.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

TASK_ID = "Uniact-Tracking-Flat-G1"
FPS = 50.0
EXPERIMENT = "uniact_g1_tracking"
#: (term, scale) of UniAct's student observation, in order.
ACTOR_TERMS = (
    ("ref_dof_pos", 1.0),
    ("ref_dof_vel", 0.1),
    ("dof_pos", 1.0),
    ("dof_vel", 0.1),
    ("projected_gravity", 1.0),
    ("base_ang_vel", 0.25),
    ("actions", 1.0),
)


# -- observation terms that mjlab does not have ------------------------------------------------


def ref_dof_pos(env, command_name: str) -> torch.Tensor:
    """Reference joint positions minus the robot's default pose (mjlab's ``command`` is absolute)."""
    command = env.command_manager.get_term(command_name)
    return command.joint_pos - command.robot.data.default_joint_pos


def ref_dof_vel(env, command_name: str) -> torch.Tensor:
    """Reference joint velocities."""
    return env.command_manager.get_term(command_name).joint_vel


# -- the corpus motion command -----------------------------------------------------------------


def _corpus_command_classes():
    from mjlab.tasks.tracking.mdp import MotionCommand, MotionCommandCfg

    class CorpusMotionCommand(MotionCommand):
        """mjlab's motion command over a corpus of clips joined end to end: an episode whose time
        step is on the last frame of its clip is resampled instead of stepping into the next clip."""

        def __init__(self, cfg, env):
            super().__init__(cfg, env)
            with np.load(cfg.motion_file) as data:
                total = self.motion.time_step_total
                starts = data["clip_starts"] if "clip_starts" in data else np.array([0])
            last = np.zeros(total, dtype=bool)
            last[(np.append(starts[1:], total) - 1).astype(np.int64)] = True
            self.clip_last_frame = torch.as_tensor(last, device=self.device)

        def _update_command(self, env_ids=None):
            ids = torch.arange(self.num_envs, device=self.device) if env_ids is None else env_ids
            at_end = ids[self.clip_last_frame[self.time_steps[ids]]]
            if at_end.numel():  # the increment below takes them past the end: mjlab resamples them
                self.time_steps[at_end] = self.motion.time_step_total - 1
            super()._update_command(env_ids)

    @dataclass(kw_only=True)
    class CorpusMotionCommandCfg(MotionCommandCfg):
        def build(self, env):
            return CorpusMotionCommand(self, env)

    return CorpusMotionCommand, CorpusMotionCommandCfg


# -- the task ----------------------------------------------------------------------------------


def env_cfg(motion_file: str = "", play: bool = False):
    """mjlab's G1 flat tracking configuration with UniAct's actor observation and the corpus command."""
    from dataclasses import fields

    from mjlab.managers.observation_manager import ObservationGroupCfg, ObservationTermCfg
    from mjlab.tasks.tracking import mdp
    from mjlab.tasks.tracking.config.g1.env_cfgs import unitree_g1_flat_tracking_env_cfg
    from mjlab.utils.noise import UniformNoiseCfg as Unoise

    cfg = unitree_g1_flat_tracking_env_cfg(has_state_estimation=False, play=play)
    stock = cfg.commands["motion"]
    _, command_cfg = _corpus_command_classes()
    values = {f.name: getattr(stock, f.name) for f in fields(stock)}
    values["motion_file"] = motion_file
    cfg.commands["motion"] = command_cfg(**values)
    motion = {"command_name": "motion"}
    noise = not play
    terms = {
        "ref_dof_pos": ObservationTermCfg(func=ref_dof_pos, params=motion),
        "ref_dof_vel": ObservationTermCfg(func=ref_dof_vel, params=motion, scale=0.1),
        "dof_pos": ObservationTermCfg(func=mdp.joint_pos_rel, params={"biased": True},
                                      noise=Unoise(n_min=-0.01, n_max=0.01) if noise else None),
        "dof_vel": ObservationTermCfg(func=mdp.joint_vel_rel, scale=0.1,
                                      noise=Unoise(n_min=-0.5, n_max=0.5) if noise else None),
        "projected_gravity": ObservationTermCfg(func=mdp.projected_gravity,
                                                noise=Unoise(n_min=-0.05, n_max=0.05) if noise else None),
        "base_ang_vel": ObservationTermCfg(func=mdp.base_ang_vel, scale=0.25,
                                           noise=Unoise(n_min=-0.2, n_max=0.2) if noise else None),
        "actions": ObservationTermCfg(func=mdp.last_action),
    }  # fmt: skip
    assert tuple(terms) == tuple(t for t, _ in ACTOR_TERMS)
    cfg.observations["actor"] = ObservationGroupCfg(terms=terms, concatenate_terms=True, enable_corruption=noise)
    return cfg


def rl_cfg():
    """mjlab's G1 tracking PPO settings (BeyondMimic's), logged to TensorBoard, nothing uploaded."""
    from mjlab.tasks.tracking.config.g1.rl_cfg import unitree_g1_tracking_ppo_runner_cfg

    cfg = unitree_g1_tracking_ppo_runner_cfg()
    cfg.experiment_name = EXPERIMENT
    cfg.logger = "tensorboard"
    cfg.upload_model = False
    return cfg


def runner_class():
    """mjlab's tracking runner, whose ONNX holds the policy alone: mjlab's own tracking export also
    embeds the whole motion (for its deployment code), which for a corpus is hundreds of MB that
    UniAct's loader does not read. The metadata is mjlab's, unchanged."""
    from mjlab.rl.runner import MjlabOnPolicyRunner
    from mjlab.tasks.tracking.rl import MotionTrackingOnPolicyRunner

    class CorpusTrackingRunner(MotionTrackingOnPolicyRunner):
        def export_policy_to_onnx(self, path: str, filename: str = "policy.onnx", verbose: bool = False) -> None:
            MjlabOnPolicyRunner.export_policy_to_onnx(self, path, filename, verbose)

    return CorpusTrackingRunner


def register(motion_file: str) -> None:
    import mjlab.tasks  # noqa: F401  (mjlab's own tasks first, as its train command does)
    from mjlab.tasks.registry import list_tasks, register_mjlab_task

    if TASK_ID not in list_tasks():
        register_mjlab_task(task_id=TASK_ID, env_cfg=env_cfg(motion_file), play_env_cfg=env_cfg(motion_file, play=True),
                            rl_cfg=rl_cfg(), runner_cls=runner_class())  # fmt: skip


# -- corpus checks -----------------------------------------------------------------------------


def check_corpus(path: Path) -> dict:
    """What the corpus holds, after the checks mjlab's loader does not make."""
    from mjlab.asset_zoo.robots.unitree_g1.g1_constants import get_spec

    with np.load(path) as data:
        missing = [k for k in ("joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w")
                   if k not in data]  # fmt: skip
        if missing:
            raise SystemExit(f"{path}: not an mjlab motion file (missing {', '.join(missing)})")
        fps = float(np.asarray(data["fps"]).reshape(-1)[0]) if "fps" in data else FPS
        joints = [str(n) for n in data["joint_names"]] if "joint_names" in data else None
        bodies = [str(n) for n in data["body_names"]] if "body_names" in data else None
        frames, num_joints = data["joint_pos"].shape
        num_bodies = data["body_pos_w"].shape[1]
        starts = data["clip_starts"] if "clip_starts" in data else np.array([0])
        quat_norm = np.abs(np.linalg.norm(data["body_quat_w"], axis=-1) - 1).max()
    spec = get_spec()
    model_joints = [j.name for j in spec.joints if j.type != 0]  # 0: the free joint
    model_bodies = [b.name for b in spec.bodies if b.name != "world"]
    problems = []
    if abs(fps - FPS) > 1e-6:
        problems.append(f"fps {fps:g}, mjlab's motion command steps 50 frames per second")
    if joints is not None and joints != model_joints:
        problems.append("joint_names differ from mjlab's G1 joint order")
    if bodies is not None and bodies != model_bodies:
        problems.append("body_names differ from mjlab's G1 body order")
    if num_joints != len(model_joints) or num_bodies != len(model_bodies):
        problems.append(f"{num_joints} joints / {num_bodies} bodies, mjlab's G1 has {len(model_joints)} / {len(model_bodies)}")
    if quat_norm > 1e-3:
        problems.append(f"body quaternions off unit norm by {quat_norm:.2g}")
    if problems:
        raise SystemExit(f"{path}: " + "; ".join(problems))
    return {"frames": int(frames), "seconds": round(frames / FPS, 2), "clips": len(starts),
            "joints": num_joints, "bodies": num_bodies}  # fmt: skip


# -- commands ----------------------------------------------------------------------------------


def dry_run(motion: Path, build: bool, iterations: int, envs: int) -> None:
    from mjlab.tasks.registry import load_env_cfg, load_rl_cfg

    corpus = check_corpus(motion)
    print(f"corpus {motion}: {corpus['clips']} clips, {corpus['frames']} frames ({corpus['seconds']} s) at 50 fps, "
          f"{corpus['joints']} joints, {corpus['bodies']} bodies in mjlab's G1 order")  # fmt: skip
    cfg, agent = load_env_cfg(TASK_ID), load_rl_cfg(TASK_ID)
    actor = cfg.observations["actor"].terms
    print(f"task {TASK_ID}: actor observation (UniAct's student, in order):")
    for name, term in actor.items():
        scale = term.scale if term.scale is not None else 1.0
        noise = f", noise U({term.noise.n_min:g}, {term.noise.n_max:g})" if term.noise is not None else ""
        print(f"  {name:18s} {term.func.__module__}.{term.func.__name__}, scale {scale:g}{noise}")
    print(f"critic: {', '.join(cfg.observations['critic'].terms)}")
    print(f"rewards: {', '.join(f'{k} ({v.weight:g})' for k, v in cfg.rewards.items())}")
    print(f"terminations: {', '.join(cfg.terminations)}")
    print(f"events: {', '.join(cfg.events)}")
    print(f"control {1 / (cfg.decimation * cfg.sim.mujoco.timestep):g} Hz (physics {1 / cfg.sim.mujoco.timestep:g} Hz), "
          f"episodes {cfg.episode_length_s:g} s")  # fmt: skip
    print(f"PPO: actor {agent.actor.hidden_dims} critic {agent.critic.hidden_dims}, {agent.num_steps_per_env} steps/env, "
          f"lr {agent.algorithm.learning_rate:g}, {agent.max_iterations} iterations, logger {agent.logger}")  # fmt: skip
    if not build:
        return
    import time

    from mjlab.envs import ManagerBasedRlEnv
    from mjlab.rl import RslRlVecEnvWrapper
    from mjlab.tasks.registry import load_runner_cls

    device = "cuda:0" if torch.cuda.is_available() else "cpu"
    cfg.scene.num_envs = envs
    start = time.perf_counter()
    env = ManagerBasedRlEnv(cfg=cfg, device=device)
    print(f"built the environment on {device} with {envs} env(s) in {time.perf_counter() - start:.1f} s")
    manager = env.observation_manager
    dims = manager.group_obs_term_dim["actor"]
    print("actor terms: " + ", ".join(f"{n} {tuple(d)}" for n, d in zip(manager.active_terms["actor"], dims))
          + f" = {sum(int(np.prod(d)) for d in dims)}-D")  # fmt: skip
    robot = env.scene["robot"]
    with np.load(motion) as data:
        same = (list(data["joint_names"]) == list(robot.joint_names), list(data["body_names"]) == list(robot.body_names))
    if not all(same):
        raise SystemExit(f"{motion}: joint or body order differs from the built robot's (joints equal {same[0]}, bodies {same[1]})")
    print(f"corpus joint and body order = the built robot's ({len(robot.joint_names)} joints, {len(robot.body_names)} bodies)")
    vec = RslRlVecEnvWrapper(env)
    vec.get_observations()
    command = env.command_manager.get_term("motion")
    resampled = torch.zeros(envs, dtype=torch.bool, device=device)
    resample = command._resample_command

    def spy(env_ids):  # which episodes mjlab resamples (reset, end of the clip)
        resampled[env_ids] = True
        return resample(env_ids)

    command._resample_command = spy
    steps, ends, crossed = 100, 0, 0
    start = time.perf_counter()
    for _ in range(steps):
        before = command.time_steps.clone()
        resampled[:] = False
        vec.step(torch.zeros(envs, vec.num_actions, device=device))
        at_end = command.clip_last_frame[before]
        ends += int(at_end.sum())
        crossed += int((at_end & ~resampled).sum())
    elapsed = time.perf_counter() - start
    print(f"{steps} control steps x {envs} env(s) with zero actions: {elapsed:.2f} s ({steps * envs / elapsed:.1f} env steps/s); "
          f"{ends} step(s) from the last frame of a clip, {crossed} into the next clip")  # fmt: skip
    # every episode on the last frame of a clip, then one step: all must be resampled
    lasts = torch.nonzero(command.clip_last_frame).flatten()
    command.time_steps[:] = lasts[torch.arange(envs, device=device) % len(lasts)]
    resampled[:] = False
    vec.step(torch.zeros(envs, vec.num_actions, device=device))
    command._resample_command = resample
    crossed += int((~resampled).sum())
    print(f"seam check: {envs} episode(s) put on the last frame of a clip, {int(resampled.sum())} resampled by the next step")
    if crossed:
        raise SystemExit(f"{crossed} step(s) went across a seam into the next clip")
    if iterations:
        import tempfile
        from dataclasses import asdict

        agent.max_iterations = iterations
        agent.save_interval = iterations
        log_dir = tempfile.mkdtemp(prefix="uniact_mjlab_")
        runner = load_runner_cls(TASK_ID)(vec, asdict(agent), log_dir, device)
        start = time.perf_counter()
        runner.learn(num_learning_iterations=iterations, init_at_random_ep_len=True)
        elapsed = time.perf_counter() - start
        samples = iterations * agent.num_steps_per_env * envs
        print(f"{iterations} PPO iteration(s), {samples} env steps in {elapsed:.1f} s ({samples / elapsed:.1f} env steps/s); "
              f"checkpoint and ONNX under {log_dir}")  # fmt: skip
    env.close()


def main(argv: list[str] | None = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = argparse.ArgumentParser(prog="uniact_mjlab.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("command", choices=("dry-run", "train"))
    parser.add_argument("--motion", type=Path, required=True, help="corpus.npz written by `uniact train tracker-mjlab`")
    parser.add_argument("--build", action="store_true", help="dry-run: also build and step the environment")
    parser.add_argument("--iterations", type=int, default=0, help="dry-run with --build: PPO iterations to train")
    parser.add_argument("--envs", type=int, default=4, help="dry-run with --build: number of environments")
    args, rest = parser.parse_known_args(argv)
    motion = args.motion.resolve()
    if not motion.is_file():
        raise SystemExit(f"--motion {motion}: no such file")
    register(str(motion))
    if args.command == "dry-run":
        if rest:
            raise SystemExit(f"dry-run takes no mjlab options: {' '.join(rest)}")
        dry_run(motion, args.build or args.iterations > 0, args.iterations, args.envs)
        return
    check_corpus(motion)
    from mjlab.scripts import train

    sys.argv = [f"{sys.argv[0]} train", TASK_ID, *rest]
    train.main()


if __name__ == "__main__":  # run as the module ``uniact_mjlab`` (its functions then pickle by that name)
    import uniact_mjlab

    uniact_mjlab.main()
