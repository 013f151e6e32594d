"""PPO fine-tuning of the distilled student with rsl-rl-lib (its PPO, runner and models; none of
it is written here): BeyondMimic's rewards and terminations (:mod:`.mdp`), an asymmetric critic
with privileged root/body state, adaptive start-time sampling, the core's G1 physics
(:mod:`.ppo_env`).

    uniact train tracker-ppo --out runs/tracker_ppo --init models/trackers/beyondmimic/policy.onnx \\
        --real data/real-g1 --data data/ua-net-mini-demo --envs 32 --workers 2 --iterations 2000

The actor starts as the student: the same MLP, its input normalization copied into rsl-rl's
empirical normalizer. ``DIR/checkpoint.pt`` (rsl-rl's save + the sampler) and
``DIR/policy.onnx`` (the actor in UniAct's format, playable with ``--tracker beyondmimic
--policy``) are written atomically every ``save_every`` iterations; the same command resumes.
``--device cuda --envs 1024 --workers 16`` is the same run on a GPU machine.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from uniact_beyondmimic.motions import LibraryConfig, reference_library
from uniact_beyondmimic.ppo_env import EnvConfig, TrackingVecEnv


@dataclass
class PPOConfig:
    iterations: int = 1000
    num_envs: int = 32
    workers: int = 2  # shard processes (0: step in this process)
    device: str = "cpu"
    steps_per_env: int = 24
    save_every: int = 10
    seed: int = 0
    init: str | None = None  # student ONNX (uniact format) to start the actor from
    actor_hidden: tuple[int, ...] = (512, 256, 128)
    critic_hidden: tuple[int, ...] = (512, 256, 128)
    init_std: float = 0.3  # a distilled start: BeyondMimic's 1.0 from scratch would undo it
    learning_rate: float = 1e-3
    desired_kl: float = 0.01
    clip_param: float = 0.2
    entropy_coef: float = 0.005
    learning_epochs: int = 5
    mini_batches: int = 4
    gamma: float = 0.99
    lam: float = 0.95
    library: LibraryConfig = field(default_factory=LibraryConfig)
    env: EnvConfig = field(default_factory=EnvConfig)


def runner_config(config: PPOConfig) -> dict:
    """rsl-rl 5.x's train_cfg (algorithm, actor, critic, obs_groups)."""
    return {
        "num_steps_per_env": config.steps_per_env,
        "save_interval": 10**9,  # checkpoints are ours (atomic, with the sampler)
        "obs_groups": {"actor": ["actor"], "critic": ["critic"]},
        "algorithm": {
            "class_name": "rsl_rl.algorithms:PPO",
            "learning_rate": config.learning_rate, "schedule": "adaptive", "desired_kl": config.desired_kl,
            "clip_param": config.clip_param, "entropy_coef": config.entropy_coef,
            "num_learning_epochs": config.learning_epochs, "num_mini_batches": config.mini_batches,
            "gamma": config.gamma, "lam": config.lam, "value_loss_coef": 1.0, "max_grad_norm": 1.0,
            "use_clipped_value_loss": True,
        },
        "actor": {
            "class_name": "rsl_rl.models:MLPModel", "hidden_dims": list(config.actor_hidden), "activation": "elu",
            "obs_normalization": True,
            "distribution_cfg": {"class_name": "rsl_rl.modules.distribution:GaussianDistribution",
                                 "init_std": config.init_std, "std_type": "scalar"},
        },
        "critic": {
            "class_name": "rsl_rl.models:MLPModel", "hidden_dims": list(config.critic_hidden), "activation": "elu",
            "obs_normalization": True,
        },
    }


def _linears(model) -> list:
    import torch

    return [m for m in model.mlp if isinstance(m, torch.nn.Linear)]


def load_student_into(actor, path: str | os.PathLike) -> None:
    """Copy a student ONNX (:func:`~uniact_beyondmimic.onnx_io.mlp_to_onnx`) into rsl-rl's actor:
    weights, and its fixed normalization as the empirical normalizer's statistics (rsl-rl divides
    by std + eps, the student by std). The normalizer's count is set high so that PPO's updates
    move the statistics the student was trained with only slowly."""
    import torch

    from uniact_beyondmimic.onnx_io import read_mlp

    layers, mean, std = read_mlp(path)
    linears = _linears(actor)
    if [tuple(w.shape) for w, _ in layers] != [tuple(m.weight.shape) for m in linears]:
        raise ValueError(f"{path}: layer shapes {[w.shape for w, _ in layers]} do not match the actor's")
    with torch.no_grad():
        for (w, b), m in zip(layers, linears):
            m.weight.copy_(torch.from_numpy(w))
            m.bias.copy_(torch.from_numpy(b))
        norm = actor.obs_normalizer
        s = torch.from_numpy(np.maximum(std - norm.eps, 1e-6))[None]
        norm._mean.copy_(torch.from_numpy(mean)[None])
        norm._std.copy_(s)
        norm._var.copy_(s**2)
        norm.count.fill_(10**7)


def export_actor(actor, path: str | os.PathLike, extra: dict | None = None) -> Path:
    """rsl-rl's actor (deterministic mean) as a UniAct-format ONNX policy."""
    from uniact_beyondmimic.distill import student_metadata
    from uniact_beyondmimic.onnx_io import mlp_to_onnx
    from uniact_core.atomic import atomic_path

    layers = [(m.weight.detach().cpu().numpy(), m.bias.detach().cpu().numpy()) for m in _linears(actor)]
    norm = actor.obs_normalizer
    mean = norm.mean.cpu().numpy()
    std = norm.std.cpu().numpy() + norm.eps
    data = mlp_to_onnx(layers, mean, std, student_metadata(extra))
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path


def _save(runner, env: TrackingVecEnv, path: Path, history: list[dict]) -> None:
    import torch

    from uniact_core.atomic import atomic_path

    state = runner.alg.save()
    state |= {"iter": runner.current_learning_iteration, "sampler": env.sampler.state(), "history": history,
              "episodes": env.episodes_done, "falls": env.falls}  # fmt: skip
    with atomic_path(path) as tmp:
        torch.save(state, tmp)


def train_ppo(out: str | os.PathLike, config: PPOConfig, log=print) -> dict:
    import torch
    from rsl_rl.runners import OnPolicyRunner

    torch.manual_seed(config.seed)
    if config.device == "cpu":
        torch.set_num_threads(1)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    refs = reference_library(config.library)
    if not refs:
        from uniact_core.errors import UniactInputError

        raise UniactInputError("no training references: give --real, --data or --procedural")
    frames = sum(r.num_frames for r in refs)
    log(f"{len(refs)} references, {frames / 50 / 60:.1f} min ({sum(r.has_root for r in refs)} with a root)")
    env = TrackingVecEnv(refs, config.env, config.num_envs, config.workers, config.seed, config.device)
    try:
        runner = OnPolicyRunner(env, runner_config(config), log_dir=None, device=config.device)
        ckpt = out / "checkpoint.pt"
        history: list[dict] = []
        if ckpt.is_file():
            state = torch.load(ckpt, weights_only=False, map_location=config.device)
            runner.alg.load(state, None, strict=True)
            runner.current_learning_iteration = state["iter"]  # iterations done
            env.sampler.load(state["sampler"])
            history = state["history"]
            env.episodes_done, env.falls = state.get("episodes", 0), state.get("falls", 0)
            log(f"resumed from {ckpt} at iteration {runner.current_learning_iteration}")
        elif config.init:
            load_student_into(runner.alg.actor, config.init)
            log(f"actor initialized from {config.init}")
        (out / "config.json").write_text(json.dumps(asdict(config), indent=2))
        while runner.current_learning_iteration < config.iterations:
            it0 = runner.current_learning_iteration
            chunk = min(config.save_every, config.iterations - it0)
            episodes0, falls0 = env.episodes_done, env.falls
            rewards: list[float] = []
            steps = 0
            t0 = time.time()
            for _ in range(chunk):
                rewards.append(_one_iteration(runner, env))
                steps += config.steps_per_env * config.num_envs
            seconds = time.time() - t0
            runner.current_learning_iteration = it0 + chunk
            eps = env.episodes_done - episodes0
            row = {"iteration": it0 + chunk, "env_steps": steps, "seconds": round(seconds, 2),
                   "env_steps_per_s": round(steps / seconds, 1), "mean_step_reward": float(np.mean(rewards)),
                   "episodes": eps, "fall_rate": (env.falls - falls0) / max(1, eps),
                   "mean_episode_s": steps / max(1, eps) / 50.0,
                   "action_std": float(runner.alg.get_policy().output_std.mean().detach())}  # fmt: skip
            history.append(row)
            log(json.dumps(row))
            _save(runner, env, ckpt, history)
            export_actor(runner.alg.get_policy(), out / "policy.onnx", {"ppo_iteration": it0 + chunk})
        summary = {"config": asdict(config), "history": history}
        (out / "summary.json").write_text(json.dumps(summary, indent=2))
        return summary
    finally:
        env.close()


def _one_iteration(runner, env: TrackingVecEnv) -> float:
    """One PPO iteration (rollout + update) with rsl-rl's algorithm; returns the mean step reward.
    (OnPolicyRunner.learn does the same, plus its own logging and checkpoints, which we replace.)"""
    import torch

    alg, total = runner.alg, 0.0
    obs = env.get_observations().to(runner.device)
    alg.train_mode()
    with torch.inference_mode():
        for _ in range(runner.cfg["num_steps_per_env"]):
            actions = alg.act(obs)
            obs, rewards, dones, extras = env.step(actions.to(env.device))
            obs, rewards, dones = obs.to(runner.device), rewards.to(runner.device), dones.to(runner.device)
            alg.process_env_step(obs, rewards, dones, extras)
            total += float(rewards.mean())
        alg.compute_returns(obs)
    alg.update()
    return total / runner.cfg["num_steps_per_env"]
