"""DAgger distillation of a teacher — the privileged ``holosoma-wbt`` or any registered tracker
(``teacher="twist2"``: TWIST2's general tracker, which sees the reference's root) — into UniAct's
151-D student.

Per iteration ``i``: roll out ``references_per_iter`` episodes of ``seconds`` (domain
randomization and pushes on), each a piece of a library reference (real corpus train sources,
UA-Net-mini train clips, composed upper/lower-body clips; start time drawn by BeyondMimic's
adaptive sampler from the failures seen so far) or a fresh procedural one. Library pieces keep
their root, so the teacher sees the reference's **true** torso orientation; the student never
does. At each step the executed action is the teacher's with probability ``β = 0.5**i``, else the
student's; every visited state is labelled with the teacher action. Episodes run in ``workers``
spawned processes (one teacher each). The data set is aggregated over iterations and the student
is fitted for ``epochs`` epochs (MSE). Checkpoints (with the sampler's state) are written
atomically after every iteration, so a killed run resumes where it stopped.

With ``holosoma-wbt`` the student learns the teacher's raw actions in its action space. Any other
teacher is used through the tracker interface alone: its PD targets are the labels, expressed in
the student's own action space (``G1 default + STUDENT_ACTION_SCALE · a``) and the student is
exported with the teacher's PD gains, so the same target means the same torque.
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
from uniact_beyondmimic.references import random_reference
from uniact_core.robot import g1
from uniact_core.sim import Judge, RandomizationConfig, SimConfig
from uniact_core.sim.observations import ObsContext, build_observation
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
#: The teacher whose raw actions the student copies (its own action space); any other is generic.
PRIVILEGED_TEACHER = "holosoma-wbt"
#: Student action space for a generic teacher: PD target = G1 default + this · a (every joint).
STUDENT_ACTION_SCALE = 0.5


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
    data: str | None = None  # UniAct dataset (train split), e.g. UA-Net-mini
    real: str | None = None  # real corpus (its train sources, whole clips)
    composed: int = 0  # composed upper/lower-body references added to the library
    skip_sources: tuple[str, ...] = ()  # real sources left out by name prefix (LibraryConfig)
    max_dataset_clips: int | None = None
    dataset_fraction: float = 0.5  # share of episodes from the library (--data/--real) when given
    workers: int = 2  # rollout processes (0: in this process)
    teacher: str = PRIVILEGED_TEACHER  # any registered tracker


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


def student_metadata(extra: dict | None = None, gains: tuple[np.ndarray, np.ndarray] | None = None) -> dict:
    """The student's ONNX metadata; ``gains`` (a generic teacher's PD gains) switch to the generic
    action space (:data:`STUDENT_ACTION_SCALE`)."""
    spec = g1()
    effort, kp = np.asarray(spec.effort_limit), np.asarray(spec.kp)
    kd = np.asarray(spec.kd)
    scale = 0.25 * effort / kp
    if gains is not None:
        kp, kd = (np.asarray(g, dtype=np.float64) for g in gains)
        scale = np.full(29, STUDENT_ACTION_SCALE)
    return {
        "uniact_format": "uniact-policy-v1",
        "joint_names": list(spec.joint_names),
        "kp": kp.tolist(),
        "kd": kd.tolist(),
        "default_joint_pos": np.asarray(spec.default_pos).tolist(),
        "action_scale": scale.tolist(),
        "action_clip": 100.0,
        "observation_layout": [list(t) for t in STUDENT_LAYOUT],
        **(extra or {}),
    }


def export_onnx(student: Student, path: str | os.PathLike, extra: dict | None = None,
                gains: tuple[np.ndarray, np.ndarray] | None = None) -> Path:  # fmt: skip
    from uniact_core.atomic import atomic_path

    data = mlp_to_onnx(
        student.linear_layers(), student.obs_mean.numpy(), student.obs_std.numpy(), student_metadata(extra, gains)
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

    def choose(self, o_s: np.ndarray, a_t: np.ndarray) -> np.ndarray:
        """Record (student observation, teacher label); the executed raw action: the teacher's
        with probability ``beta``, else the student's."""
        a = a_t
        if self.student is not None and self.rng.random() >= self.beta:
            with torch.no_grad():
                a = self.student(torch.from_numpy(o_s)[None])[0].numpy().astype(np.float64)
        self.obs_s.append(o_s)
        self.act_t.append(a_t.astype(np.float32))
        return a

    def act(self, obs: Observation) -> np.ndarray:
        ctx = self.teacher.context(obs)
        o_t = build_observation(ctx, self.teacher.policy.spec.layout)
        o_s = build_observation(ctx, STUDENT_LAYOUT).astype(np.float32)
        return self.teacher.action_to_target(self.choose(o_s, self.teacher.policy.act(o_t)))


class GenericDaggerMix(DaggerMix):
    """DAgger with any tracker as the teacher: its PD target is the label, in the student's action
    space; the student's previous-action input is the executed action, as when it acts alone."""

    def __init__(self, teacher: Tracker, student: Student | None, beta: float, rng: np.random.Generator) -> None:
        super().__init__(teacher, student, beta, rng)
        self.default = np.asarray(g1().default_pos, dtype=np.float64)
        self.last_action = np.zeros(29)
        self.perm = np.arange(29)

    def reset(self, seed: int | None = None) -> None:
        self.teacher.reset(seed)
        self.last_action = np.zeros(29)

    def act(self, obs: Observation) -> np.ndarray:
        ctx = ObsContext.of(obs, self.default, self.last_action, self.perm)
        o_s = build_observation(ctx, STUDENT_LAYOUT).astype(np.float32)
        target = np.asarray(self.teacher.act(obs), dtype=np.float64)
        self.last_action = self.choose(o_s, (target - self.default) / STUDENT_ACTION_SCALE)
        return self.default + STUDENT_ACTION_SCALE * self.last_action


def rollout(teacher, student: Student | None, reference, beta: float, rng: np.random.Generator, seed: int,
            sim_config: SimConfig | None = None):  # fmt: skip
    """One DAgger episode, judged by the core's simulation and fall rule. Returns (student obs
    [T,151], teacher actions [T,29], fell, mean joint error)."""
    mix = (DaggerMix if hasattr(teacher, "policy") else GenericDaggerMix)(teacher, student, beta, rng)
    result = Judge(mix, sim_config).run(reference, seed=seed)
    return np.stack(mix.obs_s), np.stack(mix.act_t), result.fell, float(result.joint_error.mean())


# -- rollouts in worker processes (one teacher per process) ----------------------------------------

_WORKER: dict = {}


def make_teacher(name: str) -> Tracker:
    """The teacher controller: holosoma's WBT (privileged path) or any registered tracker."""
    if name == PRIVILEGED_TEACHER:
        from uniact_beyondmimic.trackers import HolosomaWBTTracker

        return HolosomaWBTTracker()
    from uniact_core.plugins import get_registry

    return get_registry().tracker(name).tracker  # the controller; each rollout judges it anew


def _init_worker(hidden: tuple[int, ...], randomize: bool, teacher: str = PRIVILEGED_TEACHER) -> None:
    torch.set_num_threads(1)
    _WORKER["teacher"] = make_teacher(teacher)
    _WORKER["student"] = Student(hidden=hidden)
    _WORKER["sim"] = SimConfig(randomization=RandomizationConfig.paper() if randomize else RandomizationConfig())


def _rollout_task(task: dict) -> dict:
    student = None
    if task["student"] is not None:
        student = _WORKER["student"]
        student.load_state_dict(task["student"])
    rng = np.random.default_rng(task["seed"])
    o, a, fell, err = rollout(_WORKER["teacher"], student, task["clip"], task["beta"], rng, seed=task["seed"],
                              sim_config=_WORKER["sim"])  # fmt: skip
    return {"obs": o, "act": a, "fell": fell, "err": err, "key": task["key"], "frames": len(o)}


def _episodes(config: DistillConfig, library, sampler, rng: np.random.Generator, it: int) -> list[dict]:
    """This iteration's references: library clips at adaptively sampled start times (with their
    root, so the teacher gets the true torso orientation) or fresh procedural ones."""
    n = round(config.seconds * 50)
    out = []
    for e in range(config.references_per_iter):
        if library and rng.random() < config.dataset_fraction:
            r, start = sampler.sample(rng)
            ref = library[r]
            start = min(start, max(0, ref.num_frames - 50))  # at least one second left
            clip, key = ref.clip(start, start + n), (r, start)
        else:
            clip, key = random_reference(rng, config.seconds), None
        out.append({"clip": clip, "key": key, "seed": int(rng.integers(2**31))})
    return out


def _library(config: DistillConfig):
    from uniact_beyondmimic.motions import LibraryConfig, reference_library

    if not (config.real or config.data):
        return []
    return reference_library(LibraryConfig(real=config.real, data=config.data, composed=config.composed,
                                           max_dataset_clips=config.max_dataset_clips,
                                           skip_sources=config.skip_sources, seed=config.seed))  # fmt: skip


def _progress(total: int, desc: str):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="ep", mininterval=5.0, dynamic_ncols=True, leave=False)


def train(out: str | os.PathLike, config: DistillConfig, log=print) -> dict:
    import multiprocessing as mp

    from uniact_beyondmimic.motions import AdaptiveSampler, source_weights

    torch.set_num_threads(1)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    student = Student(hidden=tuple(config.hidden))
    optimizer = torch.optim.Adam(student.parameters(), lr=config.lr)
    library = _library(config)
    sampler = AdaptiveSampler([r.num_frames for r in library], source_weights(library)) if library else None
    if library:
        frames = sum(r.num_frames for r in library)
        log(f"{len(library)} library references ({frames / 3000:.1f} min, {sum(r.has_root for r in library)} with a root)")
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
        if sampler is not None and "sampler" in state:
            sampler.load(state["sampler"])
        log(f"resumed from {ckpt_path} after iteration {state['iteration']}")
    pool = None
    if config.workers > 0 and start_iter < config.iterations:
        pool = mp.get_context("spawn").Pool(config.workers, _init_worker, (tuple(config.hidden), config.randomize, config.teacher))
    else:
        _init_worker(tuple(config.hidden), config.randomize, config.teacher)
    gains = None if config.teacher == PRIVILEGED_TEACHER else (make_teacher(config.teacher).gains() or (g1().kp, g1().kd))
    try:
        for it in range(start_iter, config.iterations):
            t0 = time.time()
            rng = np.random.default_rng([config.seed, it])
            beta = 0.5**it
            weights = {k: v.clone() for k, v in student.state_dict().items()} if it > 0 else None
            tasks = [t | {"beta": beta, "student": weights} for t in _episodes(config, library, sampler, rng, it)]
            results = []
            with _progress(len(tasks), f"DAgger {it + 1}/{config.iterations}") as bar:
                runs = pool.imap(_rollout_task, tasks) if pool else map(_rollout_task, tasks)
                for result in runs:
                    results.append(result)
                    bar.update(1)
            rollout_s = time.time() - t0
            for result in results:
                if result["key"] is not None and sampler is not None:
                    r, start = result["key"]
                    sampler.update(r, start, start + result["frames"] - 1, result["fell"])
            obs = np.concatenate([r["obs"] for r in results])
            act = np.concatenate([r["act"] for r in results])
            falls = sum(r["fell"] for r in results)
            errs = [r["err"] for r in results]
            np.savez(out / f".data_{it:02d}.tmp.npz", obs=obs, act=act)
            os.replace(out / f".data_{it:02d}.tmp.npz", out / f"data_{it:02d}.npz")
            all_obs = np.concatenate([np.load(out / f"data_{i:02d}.npz")["obs"] for i in range(it + 1)])
            all_act = np.concatenate([np.load(out / f"data_{i:02d}.npz")["act"] for i in range(it + 1)])
            if it == 0:
                student.set_normalization(all_obs)
            loss_sum = _fit(student, optimizer, all_obs, all_act, config, it)
            row = {
                "iteration": it, "beta": beta, "samples": len(all_obs), "new_samples": len(obs),
                "rollout_falls": falls, "rollout_joint_error": float(np.mean(errs)), "loss": loss_sum,
                "rollout_seconds": round(rollout_s, 2), "samples_per_s": round(len(obs) / rollout_s, 1),
                "seconds": time.time() - t0,
            }  # fmt: skip
            history.append(row)
            log(json.dumps(row))
            _save_torch(
                {"student": student.state_dict(), "optimizer": optimizer.state_dict(), "iteration": it,
                 "history": history, "config": asdict(config),
                 "sampler": sampler.state() if sampler is not None else None},
                ckpt_path,
            )  # fmt: skip
            export_onnx(student, out / "policy.onnx", {"distill_config": asdict(config), "iteration": it}, gains)
    finally:
        if pool is not None:
            pool.terminate()
    summary = {"config": asdict(config), "history": history}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def _fit(student: Student, optimizer, all_obs: np.ndarray, all_act: np.ndarray, config: DistillConfig, it: int) -> float:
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
    return loss_sum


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
