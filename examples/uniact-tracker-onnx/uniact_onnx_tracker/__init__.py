"""Example tracker plugin (docs/plugins/tracker-tutorial.md): runs an ONNX policy exported with
UniAct metadata. Imports the core only; the core's judge steps the G1 and decides falls."""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.hookspecs import hookimpl
from uniact_core.paths import models_dir
from uniact_core.robot import g1
from uniact_core.sim.observations import ObsContext, build_observation
from uniact_core.tracker import Observation, Tracker


class OnnxTracker(Tracker):
    """Observation (the policy's declared terms) → ONNX → actions → PD targets."""

    name = "my-policy"

    def __init__(self, policy: str | os.PathLike | None = None) -> None:
        import onnxruntime as ort

        path = Path(policy) if policy else models_dir() / "trackers" / "beyondmimic" / "policy.onnx"
        if not path.is_file():
            raise UniactInputError(f"no ONNX policy at {path}")
        options = ort.SessionOptions()
        options.intra_op_num_threads = options.inter_op_num_threads = 1
        self.session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
        meta = {k: json.loads(v) for k, v in self.session.get_modelmeta().custom_metadata_map.items()
                if k != "uniact_format"}  # fmt: skip
        robot = g1()
        # the policy's joint order → UniAct's: policy joint k is UniAct joint perm[k]
        self.perm = np.array([robot.index(n) for n in meta["joint_names"]])
        to_uniact = np.argsort(self.perm)
        self.default_pos = np.asarray(meta["default_joint_pos"])[to_uniact]
        self.action_scale = np.asarray(meta["action_scale"])[to_uniact]
        self.kp, self.kd = np.asarray(meta["kp"])[to_uniact], np.asarray(meta["kd"])[to_uniact]
        self.layout = [(str(n), int(d), float(s)) for n, d, s in meta["observation_layout"]]
        self.clip = float(meta.get("action_clip", 100.0))
        self.to_uniact = to_uniact
        self.last_action = np.zeros(len(self.perm))

    def gains(self) -> tuple[np.ndarray, np.ndarray]:
        return self.kp, self.kd  # the gains the policy was trained with

    def reset(self, seed: int | None = None) -> None:
        self.last_action = np.zeros(len(self.perm))

    def act(self, obs: Observation) -> np.ndarray:
        ctx = ObsContext.of(obs, self.default_pos, self.last_action, self.perm)
        x = build_observation(ctx, self.layout).astype(np.float32)[None]
        action = self.session.run(None, {self.session.get_inputs()[0].name: x})[0][0].astype(np.float64)
        self.last_action = np.clip(action, -self.clip, self.clip)
        return self.default_pos + self.action_scale * self.last_action[self.to_uniact]


@hookimpl
def register_trackers(register):
    register("my-policy", OnnxTracker, "an ONNX policy with UniAct metadata (example plugin)")
