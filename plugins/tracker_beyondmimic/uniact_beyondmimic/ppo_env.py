"""A vectorized tracking environment around the core's G1 simulation, with rsl-rl's
:class:`~rsl_rl.env.VecEnv` interface.

Each environment is one :class:`uniact_core.sim.G1Sim` (the judge's physics: PD at 200 Hz,
50 Hz control, domain randomization and pushes). :class:`TrackingShard` steps ``n`` of them in one
process with numpy; :class:`TrackingVecEnv` holds the shards — in this process
(``workers=0``) or one per worker process — and speaks torch to rsl-rl. Episodes start at a
reference frame chosen by the :class:`~uniact_beyondmimic.motions.AdaptiveSampler` (kept in the
main process, so all shards share one failure estimate), on the reference's own pose and
velocity with BeyondMimic's reset noise.

Observations (TensorDict): ``actor`` = the student's 151-D observation (no global orientation,
the same terms :class:`~uniact_beyondmimic.trackers.PolicyTracker` builds at deployment),
``critic`` = ``actor`` + :func:`~uniact_beyondmimic.mdp.privileged`.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
from dataclasses import dataclass, field

import numpy as np

from uniact_beyondmimic import mdp
from uniact_beyondmimic.motions import FPS, AdaptiveSampler, Reference, source_weights
from uniact_core.robot import g1
from uniact_core.rotations import quat_conj, quat_mul, quat_rotvec, quat_to_mat
from uniact_core.sim import G1Sim, RandomizationConfig, RobotView, SimConfig
from uniact_core.sim.observations import ObsContext, build_observation


@dataclass
class EnvConfig:
    episode_seconds: float = 10.0
    randomize: bool = True  # the paper's randomization + pushes (RandomizationConfig.paper())
    body_frame: str = "world"  # "world": body positions against the reference's world path; "anchor": BeyondMimic's
    reward_weights: dict[str, float] = field(default_factory=dict)  # overrides of mdp.REWARDS weights
    # BeyondMimic's reset noise
    pose_noise_xy: float = 0.05  # m
    pose_noise_z: float = 0.01
    pose_noise_rp: float = 0.1  # rad, roll and pitch
    pose_noise_yaw: float = 0.2
    velocity_noise: float = 0.2  # m/s, rad/s
    joint_noise: float = 0.1  # rad
    soft_limit: float = 0.9  # share of the joint range inside which joint_limits does not penalize
    adaptive_alpha: float = 0.1
    adaptive_uniform: float = 0.1


def _rpy_quat(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(r / 2), np.sin(r / 2), np.cos(p / 2), np.sin(p / 2), np.cos(y / 2), np.sin(y / 2)
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])  # fmt: skip


@dataclass
class _Kinematic:
    """A reference's tracked bodies over time (world), precomputed once."""

    pos: np.ndarray  # [T, B, 3]
    quat: np.ndarray  # [T, B, 4]
    lin_vel: np.ndarray  # [T, B, 3]
    ang_vel: np.ndarray  # [T, B, 3]
    root_lin_vel: np.ndarray  # [T, 3] world
    root_ang_vel_b: np.ndarray  # [T, 3] pelvis frame


def _angular_velocity(quat: np.ndarray, dt: float) -> np.ndarray:
    """World angular velocity ``[T, ..., 3]`` of orientations ``[T, ..., 4]`` (forward differences)."""
    if len(quat) < 2:
        return np.zeros(quat.shape[:-1] + (3,))
    w = quat_rotvec(quat_mul(quat[1:], quat_conj(quat[:-1]))) / dt
    return np.concatenate([w, w[-1:]])


def reference_kinematics(ref: Reference, kinematics) -> _Kinematic:
    pos, quat = kinematics.forward(ref.dof_pos, ref.root_pos, ref.root_quat)
    dt = 1.0 / FPS
    lin = np.gradient(pos, dt, axis=0) if len(pos) > 1 else np.zeros_like(pos)
    ang = _angular_velocity(quat, dt)
    root_lin = np.gradient(ref.root_pos, dt, axis=0) if len(pos) > 1 else np.zeros((len(pos), 3))
    root_ang_w = _angular_velocity(ref.root_quat, dt)
    root_ang_b = np.einsum("tji,tj->ti", quat_to_mat(ref.root_quat), root_ang_w)
    return _Kinematic(pos, quat, lin, ang, root_lin, root_ang_b)


class TrackingShard:
    """``num_envs`` G1 simulations tracking references; numpy in, numpy out."""

    def __init__(self, refs: list[Reference], config: EnvConfig, num_envs: int, seed: int) -> None:
        from uniact_beyondmimic.distill import STUDENT_LAYOUT, student_metadata
        from uniact_core.kinematics import G1Kinematics

        self.refs, self.config, self.n = refs, config, num_envs
        self.rng = np.random.default_rng(seed)
        randomization = RandomizationConfig.paper() if config.randomize else RandomizationConfig()
        self.sims = [G1Sim(SimConfig(randomization=randomization)) for _ in range(num_envs)]
        self.views = [RobotView(s) for s in self.sims]
        kin = G1Kinematics(body_names=mdp.BODIES)
        self.kin = [reference_kinematics(r, kin) for r in refs]
        sim = self.sims[0]
        self.bodies = np.array([sim.model.body(name).id for name in mdp.BODIES])
        allowed = set(sim.feet) | {sim.model.body(n).id for n in ("left_wrist_yaw_link", "right_wrist_yaw_link")}
        self._allowed_contacts = allowed
        meta = student_metadata()
        self.layout = STUDENT_LAYOUT
        self.default = np.asarray(meta["default_joint_pos"])
        self.scale = np.asarray(meta["action_scale"])
        self.clip = float(meta["action_clip"])
        self.perm = np.arange(29)
        spec = g1()
        mid, half = (spec.upper + spec.lower) / 2, (spec.upper - spec.lower) / 2
        self.soft_lower, self.soft_upper = mid - config.soft_limit * half, mid + config.soft_limit * half
        self.max_steps = round(config.episode_seconds * FPS)
        self.ref_id = np.zeros(num_envs, dtype=np.int64)
        self.start = np.zeros(num_envs, dtype=np.int64)
        self.t = np.zeros(num_envs, dtype=np.int64)  # steps since the episode's start
        self.action = np.zeros((num_envs, 29))
        self.prev_action = np.zeros((num_envs, 29))

    # -- episodes --------------------------------------------------------------------------
    def frame(self, i: int) -> int:
        return int(min(self.start[i] + self.t[i], self.refs[self.ref_id[i]].num_frames - 1))

    def reset(self, ids: list[int], starts: list[tuple[int, int]]) -> None:
        c, rng = self.config, self.rng
        for i, (r, f) in zip(ids, starts):
            ref, kin, sim = self.refs[r], self.kin[r], self.sims[i]
            self.ref_id[i], self.start[i], self.t[i] = r, f, 0
            sim.reset(ref.dof_pos[f], seed=int(rng.integers(2**31)))
            noise = _rpy_quat(*rng.uniform(-1, 1, 3) * [c.pose_noise_rp, c.pose_noise_rp, c.pose_noise_yaw])
            pos = ref.root_pos[f] + rng.uniform(-1, 1, 3) * [c.pose_noise_xy, c.pose_noise_xy, c.pose_noise_z]
            v = c.velocity_noise
            sim.set_state(pos, quat_mul(ref.root_quat[f], noise), ref.dof_pos[f] + rng.uniform(-c.joint_noise, c.joint_noise, 29),
                          kin.root_lin_vel[f] + rng.uniform(-v, v, 3), kin.root_ang_vel_b[f] + rng.uniform(-v, v, 3),
                          ref.dof_vel[f])  # fmt: skip
            self.action[i] = 0.0
            self.prev_action[i] = 0.0

    # -- observations ----------------------------------------------------------------------
    def _state(self, ids: list[int] | None = None) -> tuple[mdp.TrackState, np.ndarray]:
        ids = list(range(self.n)) if ids is None else ids
        n, nb = len(ids), len(self.bodies)
        bp, bq, bl, ba = (np.empty((n, nb, 3)), np.empty((n, nb, 4)), np.empty((n, nb, 3)), np.empty((n, nb, 3)))
        rp, rq, rl, ra = (np.empty((n, nb, 3)), np.empty((n, nb, 4)), np.empty((n, nb, 3)), np.empty((n, nb, 3)))
        q = np.empty((n, 29))
        contacts = np.zeros(n)
        lin_b = np.empty((n, 3))
        for j, i in enumerate(ids):
            sim = self.sims[i]
            bp[j], bq[j], bl[j], ba[j] = sim.body_states(self.bodies)
            k, f = self.kin[self.ref_id[i]], self.frame(i)
            rp[j], rq[j], rl[j], ra[j] = k.pos[f], k.quat[f], k.lin_vel[f], k.ang_vel[f]
            q[j] = sim.dof_pos()
            lin_b[j] = sim.lin_vel_b()
            contacts[j] = len(set(sim.floor_contacts()) - self._allowed_contacts)
        s = mdp.TrackState(bp, bq, bl, ba, rp, rq, rl, ra, q, self.action[ids], self.prev_action[ids], contacts,
                           self.soft_lower, self.soft_upper, self.config.body_frame)  # fmt: skip
        return s, lin_b

    def _actor_obs(self, ids: list[int]) -> np.ndarray:
        out = np.empty((len(ids), sum(d for _, d, _ in self.layout)))
        for j, i in enumerate(ids):
            ref, f = self.refs[self.ref_id[i]], self.frame(i)
            ctx = ObsContext(self.views[i], ref.dof_pos[f], ref.dof_vel[f], self.default, self.action[i], self.perm)
            out[j] = build_observation(ctx, self.layout)
        return out

    def _observe(self, s: mdp.TrackState, lin_b: np.ndarray, ids: list[int]) -> tuple[np.ndarray, np.ndarray]:
        actor = self._actor_obs(ids)
        return actor, np.concatenate([actor, mdp.privileged(s, lin_b)], axis=1)

    def observations(self, ids: list[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(actor [n, 151], critic [n, 151 + P])`` of environments ``ids`` (all by default)."""
        ids = list(range(self.n)) if ids is None else ids
        return self._observe(*self._state(ids), ids)

    # -- stepping --------------------------------------------------------------------------
    def step(self, actions: np.ndarray) -> dict:
        a = np.clip(np.asarray(actions, dtype=np.float64), -self.clip, self.clip)
        self.prev_action, self.action = self.action, a
        for i, sim in enumerate(self.sims):
            sim.step(self.default + self.scale * a[i])
        self.t += 1
        s, lin_b = self._state()
        rew, terms = mdp.reward(s, 1.0 / FPS, self.config.reward_weights)
        term, hits = mdp.terminated(s)
        ends = np.array([self.start[i] + self.t[i] >= self.refs[self.ref_id[i]].num_frames - 1 for i in range(self.n)])
        trunc = ~term & ((self.t >= self.max_steps) | ends)
        episodes = [(int(self.ref_id[i]), int(self.start[i]), self.frame(i), bool(term[i]))
                    for i in np.flatnonzero(term | trunc)]  # fmt: skip
        actor, critic = self._observe(s, lin_b, list(range(self.n)))  # stale for the envs about to be reset
        return {"reward": rew, "actor": actor, "critic": critic, "terminated": term, "truncated": trunc, "episodes": episodes,
                "terms": {k: float(v.mean()) for k, v in terms.items()},
                "hits": {k: float(v.mean()) for k, v in hits.items()}}  # fmt: skip


def _worker(conn, refs, config, num_envs, seed) -> None:
    import torch

    torch.set_num_threads(1)
    shard = TrackingShard(refs, config, num_envs, seed)
    while True:
        cmd, arg = conn.recv()
        if cmd == "close":
            conn.close()
            return
        conn.send(getattr(shard, cmd)(*arg))


class _Remote:
    def __init__(self, ctx, refs, config, num_envs, seed) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, refs, config, num_envs, seed), daemon=True)
        self.proc.start()
        child.close()

    def call(self, cmd: str, *arg):
        self.conn.send((cmd, arg))

    def result(self):
        return self.conn.recv()

    def close(self) -> None:
        with contextlib.suppress(BrokenPipeError, OSError):  # the shard process has already exited
            self.conn.send(("close", ()))
        self.proc.join(timeout=5)


class _Local:
    def __init__(self, refs, config, num_envs, seed) -> None:
        self.shard = TrackingShard(refs, config, num_envs, seed)
        self._out = None

    def call(self, cmd: str, *arg):
        self._out = getattr(self.shard, cmd)(*arg)

    def result(self):
        return self._out

    def close(self) -> None:
        """Nothing to release: the shard lives in this process."""


def _vec_env_base():
    from rsl_rl.env import VecEnv

    return VecEnv


class TrackingVecEnv(_vec_env_base()):
    """rsl-rl's VecEnv over :class:`TrackingShard` s; ``workers`` processes (0: this one)."""

    def __init__(self, refs: list[Reference], config: EnvConfig, num_envs: int, workers: int = 0, seed: int = 0,
                 device: str = "cpu") -> None:  # fmt: skip
        import torch

        self.refs, self.cfg, self.num_envs, self.device = refs, config, num_envs, device
        self.num_actions = 29
        self.max_episode_length = round(config.episode_seconds * FPS)
        self.episode_length_buf = torch.zeros(num_envs, dtype=torch.long, device=device)
        self.rng = np.random.default_rng([seed, 11])
        self.sampler = AdaptiveSampler([r.num_frames for r in refs], source_weights(refs), alpha=config.adaptive_alpha,
                                       uniform=config.adaptive_uniform)  # fmt: skip
        shards = max(1, workers)
        sizes = [num_envs // shards + (k < num_envs % shards) for k in range(shards)]
        sizes = [s for s in sizes if s > 0]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)])
        if workers > 0:
            ctx = mp.get_context("spawn")
            self.shards = [_Remote(ctx, refs, config, s, seed * 1000 + k) for k, s in enumerate(sizes)]
        else:
            self.shards = [_Local(refs, config, s, seed * 1000 + k) for k, s in enumerate(sizes)]
        self.episodes_done = 0
        self.falls = 0
        self._reset_envs(list(range(num_envs)))
        self._obs = self._gather_obs()

    def _split(self, ids: list[int]) -> list[list[int]]:
        out: list[list[int]] = [[] for _ in self.shards]
        for i in ids:
            k = int(np.searchsorted(self.offsets, i, side="right") - 1)
            out[k].append(i - int(self.offsets[k]))
        return out

    def _reset_envs(self, ids: list[int]) -> None:
        per = self._split(ids)
        for shard, local in zip(self.shards, per):
            shard.call("reset", local, [self.sampler.sample(self.rng) for _ in local])
        for shard in self.shards:
            shard.result()

    def _gather_obs(self, actor: np.ndarray | None = None, critic: np.ndarray | None = None, ids: list[int] | None = None):
        """Observations of all envs: fresh ones for ``ids`` (all when ``actor`` is None), the
        given arrays for the rest."""
        import torch
        from tensordict import TensorDict

        ids = list(range(self.num_envs)) if actor is None else ids
        per = self._split(ids)
        for shard, local in zip(self.shards, per):
            if local:
                shard.call("observations", local)
        parts = [shard.result() if local else None for shard, local in zip(self.shards, per)]
        if actor is None:
            actor, critic = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
        else:
            for k, (local, p) in enumerate(zip(per, parts)):
                if local:
                    rows = np.asarray(local) + self.offsets[k]
                    actor[rows], critic[rows] = p
        actor = torch.as_tensor(actor, dtype=torch.float32, device=self.device)
        critic = torch.as_tensor(critic, dtype=torch.float32, device=self.device)
        return TensorDict({"actor": actor, "critic": critic}, batch_size=[self.num_envs], device=self.device)

    def get_observations(self):
        return self._obs

    def step(self, actions):
        import torch

        a = actions.detach().to("cpu").numpy()
        for k, shard in enumerate(self.shards):
            shard.call("step", a[self.offsets[k] : self.offsets[k + 1]])
        outs = [shard.result() for shard in self.shards]
        reward = np.concatenate([o["reward"] for o in outs])
        term = np.concatenate([o["terminated"] for o in outs])
        trunc = np.concatenate([o["truncated"] for o in outs])
        for o in outs:
            for ref, start, end, failed in o["episodes"]:
                self.sampler.update(ref, start, end, failed)
                self.episodes_done += 1
                self.falls += failed
        done = term | trunc
        self.episode_length_buf += 1
        ids = np.flatnonzero(done).tolist()
        actor = np.concatenate([o["actor"] for o in outs])
        critic = np.concatenate([o["critic"] for o in outs])
        if ids:
            self._reset_envs(ids)
            self.episode_length_buf[torch.as_tensor(ids, device=self.device)] = 0
        self._obs = self._gather_obs(actor, critic, ids)
        weights = np.array([s[1] - s[0] for s in zip(self.offsets[:-1], self.offsets[1:])], dtype=np.float64)
        weights /= weights.sum()
        log = {f"Episode_Reward/{k}": sum(w * o["terms"].get(k, 0.0) for w, o in zip(weights, outs)) for k in outs[0]["terms"]}
        log |= {f"Episode_Termination/{k}": sum(w * o["hits"][k] for w, o in zip(weights, outs)) for k in outs[0]["hits"]}
        extras = {"time_outs": torch.as_tensor(trunc, device=self.device), "log": log}
        return (self._obs, torch.as_tensor(reward, dtype=torch.float32, device=self.device),
                torch.as_tensor(done, device=self.device), extras)  # fmt: skip

    def close(self) -> None:
        for shard in self.shards:
            shard.close()
