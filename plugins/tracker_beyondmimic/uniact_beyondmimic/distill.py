"""DAgger distillation of the ``holosoma-wbt`` teacher into UniAct's 151-D student.

Per iteration ``i``: roll out ``references_per_iter`` random references (8 s each, domain
randomization on); at each step the executed action is the teacher's with probability
``β = 0.5**i``, else the student's; every visited state is labelled with the teacher action
(teacher sees its own 154-D observation of the same state). The data set is aggregated over
iterations and the student is fitted for ``epochs`` epochs (MSE). Checkpoints are written
atomically after every iteration, so a killed run resumes where it stopped.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from uniact_beyondmimic.onnx_io import mlp_to_onnx
from uniact_beyondmimic.references import dataset_clips, random_reference
from uniact_core.robot import g1
from uniact_core.sim import Judge, RandomizationConfig, SimConfig
from uniact_core.sim.observations import build_observation
from uniact_core.tracker import Observation, Tracker

#: UniAct tracker observation (paper §3.4): no global orientation.
STUDENT_LAYOUT: list[tuple[str, int, float]] = [
    ("ref_dof_pos", 29, 1.0),
    ("ref_dof_vel", 29, 0.1),
    ("dof_pos", 29, 1.0),
    ("dof_vel", 29, 0.1),
    ("projected_gravity", 3, 1.0),
    ("base_ang_vel", 3, 0.25),
    ("actions", 29, 1.0),
]
STUDENT_OBS_DIM = sum(d for _, d, _ in STUDENT_LAYOUT)  # 151
PAPER_HIDDEN = (2048, 1024, 512, 256, 128)


@dataclass
class DistillConfig:
    iterations: int = 6
    references_per_iter: int = 40
    seconds: float = 8.0
    epochs: int = 8
    batch_size: int = 512
    lr: float = 1e-3
    hidden: tuple[int, ...] = (512, 256, 128)
    seed: int = 0
    randomize: bool = True
    data: str | None = None
    dataset_fraction: float = 0.5  # share of references drawn from --data when given


class Student(nn.Module):
    """MLP actor with a fixed input normalization (mean/std of the first iteration's data)."""

    def __init__(self, obs_dim: int = STUDENT_OBS_DIM, act_dim: int = 29, hidden: tuple[int, ...] = (512, 256, 128)):
        super().__init__()
        self.register_buffer("obs_mean", torch.zeros(obs_dim))
        self.register_buffer("obs_std", torch.ones(obs_dim))
        layers: list[nn.Module] = []
        width = obs_dim
        for h in hidden:
            layers += [nn.Linear(width, h), nn.ELU()]
            width = h
        layers.append(nn.Linear(width, act_dim))
        self.net = nn.Sequential(*layers)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net((obs - self.obs_mean) / self.obs_std)

    def set_normalization(self, obs: np.ndarray) -> None:
        self.obs_mean.copy_(torch.as_tensor(obs.mean(0), dtype=torch.float32))
        self.obs_std.copy_(torch.as_tensor(np.maximum(obs.std(0), 1e-2), dtype=torch.float32))

    def linear_layers(self) -> list[tuple[np.ndarray, np.ndarray]]:
        return [(m.weight.detach().numpy(), m.bias.detach().numpy()) for m in self.net if isinstance(m, nn.Linear)]


def student_metadata(extra: dict | None = None) -> dict:
    spec = g1()
    effort, kp = np.asarray(spec.effort_limit), np.asarray(spec.kp)
    return {
        "uniact_format": "uniact-policy-v1",
        "joint_names": list(spec.joint_names),
        "kp": kp.tolist(),
        "kd": np.asarray(spec.kd).tolist(),
        "default_joint_pos": np.asarray(spec.default_pos).tolist(),
        "action_scale": (0.25 * effort / kp).tolist(),
        "action_clip": 100.0,
        "observation_layout": [list(t) for t in STUDENT_LAYOUT],
        **(extra or {}),
    }


def export_onnx(student: Student, path: str | os.PathLike, extra: dict | None = None) -> Path:
    from uniact_core.atomic import atomic_path

    data = mlp_to_onnx(
        student.linear_layers(), student.obs_mean.numpy(), student.obs_std.numpy(), student_metadata(extra)
    )
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path


def _save_torch(obj, path: Path) -> None:
    from uniact_core.atomic import atomic_path

    with atomic_path(path) as tmp:
        torch.save(obj, tmp)


class DaggerMix(Tracker):
    """The DAgger behaviour policy: each step the teacher's action with probability ``beta``, else
    the student's; records the student's observation and the teacher's action of every state."""

    name = "dagger"

    def __init__(self, teacher, student: Student | None, beta: float, rng: np.random.Generator) -> None:
        self.teacher, self.student, self.beta, self.rng = teacher, student, beta, rng
        self.obs_s: list[np.ndarray] = []
        self.act_t: list[np.ndarray] = []

    def gains(self):
        return self.teacher.gains()

    def reset(self, seed: int | None = None) -> None:
        self.teacher.reset(seed)

    def act(self, obs: Observation) -> np.ndarray:
        ctx = self.teacher.context(obs)
        o_t = build_observation(ctx, self.teacher.policy.spec.layout)
        o_s = build_observation(ctx, STUDENT_LAYOUT).astype(np.float32)
        a_t = self.teacher.policy.act(o_t)
        a = a_t
        if self.student is not None and self.rng.random() >= self.beta:
            with torch.no_grad():
                a = self.student(torch.from_numpy(o_s)[None])[0].numpy().astype(np.float64)
        self.obs_s.append(o_s)
        self.act_t.append(a_t.astype(np.float32))
        return self.teacher.action_to_target(a)


def rollout(teacher, student: Student | None, reference, beta: float, rng: np.random.Generator, seed: int,
            sim_config: SimConfig | None = None):  # fmt: skip
    """One DAgger episode, judged by the core's simulation and fall rule. Returns (student obs
    [T,151], teacher actions [T,29], fell, mean joint error)."""
    mix = DaggerMix(teacher, student, beta, rng)
    result = Judge(mix, sim_config).run(reference, seed=seed)
    return np.stack(mix.obs_s), np.stack(mix.act_t), result.fell, float(result.joint_error.mean())


def train(out: str | os.PathLike, config: DistillConfig, log=print) -> dict:
    from uniact_beyondmimic.trackers import HolosomaWBTTracker

    torch.set_num_threads(1)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    sim_config = SimConfig(randomization=RandomizationConfig.paper() if config.randomize else RandomizationConfig())
    teacher = HolosomaWBTTracker()
    student = Student(hidden=tuple(config.hidden))
    optimizer = torch.optim.Adam(student.parameters(), lr=config.lr)
    ckpt_path = out / "checkpoint.pt"
    history: list[dict] = []
    start_iter = 0
    if ckpt_path.is_file():
        state = torch.load(ckpt_path, weights_only=False)
        if state["config"] != asdict(config) | {"iterations": state["config"]["iterations"]}:
            log("warning: resuming with a different config than the checkpoint's")
        student.load_state_dict(state["student"])
        optimizer.load_state_dict(state["optimizer"])
        start_iter, history = state["iteration"] + 1, state["history"]
        log(f"resumed from {ckpt_path} after iteration {state['iteration']}")
    pool = dataset_clips(config.data, config.seconds) if config.data else []
    if config.data:
        log(f"{len(pool)} dataset pieces from {config.data}")
    for it in range(start_iter, config.iterations):
        t0 = time.time()
        rng = np.random.default_rng([config.seed, it])
        beta = 0.5**it
        obs, act, falls, errs = [], [], 0, []
        for e in range(config.references_per_iter):
            if pool and rng.random() < config.dataset_fraction:
                ref = pool[rng.integers(len(pool))]
            else:
                ref = random_reference(rng, config.seconds)
            o, a, fell, err = rollout(teacher, student if it > 0 else None, ref, beta, rng, seed=int(rng.integers(2**31)),
                                      sim_config=sim_config)
            obs.append(o), act.append(a), errs.append(err)
            falls += fell
        obs, act = np.concatenate(obs), np.concatenate(act)
        np.savez(out / f".data_{it:02d}.tmp.npz", obs=obs, act=act)
        os.replace(out / f".data_{it:02d}.tmp.npz", out / f"data_{it:02d}.npz")
        all_obs = np.concatenate([np.load(out / f"data_{i:02d}.npz")["obs"] for i in range(it + 1)])
        all_act = np.concatenate([np.load(out / f"data_{i:02d}.npz")["act"] for i in range(it + 1)])
        if it == 0:
            student.set_normalization(all_obs)
        X, Y = torch.from_numpy(all_obs), torch.from_numpy(all_act)
        g = torch.Generator().manual_seed(config.seed * 1000 + it)
        loss_sum = 0.0
        for _ in range(config.epochs):
            perm = torch.randperm(len(X), generator=g)
            total, n = 0.0, 0
            for b in range(0, len(X), config.batch_size):
                idx = perm[b : b + config.batch_size]
                loss = ((student(X[idx]) - Y[idx]) ** 2).mean()
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                total, n = total + loss.item() * len(idx), n + len(idx)
            loss_sum = total / n
        row = {
            "iteration": it, "beta": beta, "samples": len(X), "rollout_falls": falls,
            "rollout_joint_error": float(np.mean(errs)), "loss": loss_sum, "seconds": time.time() - t0,
        }
        history.append(row)
        log(json.dumps(row))
        _save_torch(
            {"student": student.state_dict(), "optimizer": optimizer.state_dict(), "iteration": it,
             "history": history, "config": asdict(config)},
            ckpt_path,
        )
        export_onnx(student, out / "policy.onnx", {"distill_config": asdict(config), "iteration": it})
    summary = {"config": asdict(config), "history": history}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def evaluate(tracker, n: int = 20, seed: int = 12345, seconds: float = 8.0) -> dict:
    """Fall rate and mean joint error on ``n`` fresh random references (no randomization), as
    the core's judge sees them."""
    rng = np.random.default_rng(seed)
    falls, errors = 0, []
    judge = tracker if isinstance(tracker, Judge) else Judge(tracker)
    for _ in range(n):
        result = judge.run(random_reference(rng, seconds), seed=int(rng.integers(2**31)))
        falls += result.fell
        errors.append(float(result.joint_error.mean()))
    return {"references": n, "falls": falls, "mean_joint_error": float(np.mean(errors))}
