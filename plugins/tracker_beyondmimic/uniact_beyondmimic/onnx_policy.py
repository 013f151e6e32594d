"""Load ONNX tracking policies exported by holosoma, BeyondMimic/mjlab or UniAct.

What a tracker needs from a policy file, read from its metadata:

* joint names (the policy's joint order), PD gains ``kp``/``kd``, default pose, action scale;
* the observation layout: an ordered list of ``(term, dim, scale)`` whose terms are functions in
  :mod:`uniact_core.sim.observations`.

Recognised formats:

* **UniAct** (``uniact_format`` key, written by :func:`uniact_beyondmimic.distill.export_onnx`):
  JSON values ``joint_names``, ``kp``, ``kd``, ``default_joint_pos``, ``action_scale``,
  ``observation_layout`` (``[[term, dim, scale], ...]``).
* **holosoma** (``experiment_config`` key): ``dof_names``, ``kp``, ``kd``; default pose and
  effort limits from ``experiment_config.robot``; actor terms sorted **alphabetically** (as
  holosoma concatenates them) with their scales; action scale 0.25·effort/kp.
* **mjlab / BeyondMimic** (``observation_names`` key): ``joint_names``, ``joint_stiffness``,
  ``joint_damping``, ``default_joint_pos``, ``action_scale``, observation names in order
  (comma-separated or JSON) and, as mjlab 1.6 writes them, ``observation_terms_scale`` (one
  scale per term; a term with history, clipping or per-element scales is refused). mjlab's
  tracking export has a second input ``time_step`` (fed 0) and the reference motion as extra
  outputs (ignored).

Any other file: pass ``layout=`` and the joint data explicitly.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.errors import UniactError
from uniact_core.robot import g1
from uniact_core.sim import observations as mdp


class PolicyFormatError(UniactError):
    """An ONNX file whose metadata does not describe a tracking policy."""


def _value(raw: str) -> Any:
    try:
        return json.loads(raw)
    except ValueError:
        if "," in raw:
            parts = [p.strip() for p in raw.split(",")]
            try:
                return [float(p) for p in parts]
            except ValueError:
                return parts
        return raw


def _listed(value: Any) -> list:
    """A metadata value that is a list (mjlab writes a one-element list as a bare value)."""
    return value if isinstance(value, list) else [value]


def _entries(value: Any) -> list[list[float]]:
    """mjlab's per-term metadata (``observation_terms_*``): comma between terms, ``;`` between the
    values of one term (a per-element scale, a ``[min, max]`` clip)."""
    return [[float(v) for v in str(e).split(";")] for e in _listed(value)]


def _mjlab_term_scales(meta: dict[str, Any], obs_names: list[str]) -> list[float]:
    """Scale of each observation term from mjlab's ``observation_terms_scale`` (1 when absent),
    after refusing what the layout cannot express: history, clipping, per-element scales."""

    def per_term(key: str) -> list[list[float]] | None:
        if key not in meta:
            return None
        entries = _entries(meta[key])
        if len(entries) != len(obs_names):
            raise PolicyFormatError(f"metadata {key} has {len(entries)} entries for {len(obs_names)} observation terms")
        return entries

    for n, h in zip(obs_names, per_term("observation_terms_history_length") or []):
        if h[0] > 0:
            raise PolicyFormatError(f"observation term {n!r} has a history of {h[0]:g} steps; UniAct's layout has none")
    for n, c in zip(obs_names, per_term("observation_terms_clip") or []):
        if np.isfinite(c).any():
            raise PolicyFormatError(f"observation term {n!r} is clipped to {c}; UniAct's layout does not clip")
    scales = []
    for n, s in zip(obs_names, per_term("observation_terms_scale") or [[1.0]] * len(obs_names)):
        if not np.allclose(s, s[0]):
            raise PolicyFormatError(f"observation term {n!r} has per-element scales; UniAct's layout has one per term")
        scales.append(s[0])
    return scales


def _dim_of(term_name: str, num_joints: int) -> int:
    dim = mdp.term(term_name)[1]
    return dim if dim not in (29, 58) else num_joints * dim // 29


@dataclass
class PolicySpec:
    joint_names: tuple[str, ...]
    kp: np.ndarray
    kd: np.ndarray
    default_pos: np.ndarray  # policy joint order
    action_scale: np.ndarray  # policy joint order
    layout: list[tuple[str, int, float]]
    action_clip: float = 100.0
    format: str = "uniact"

    @property
    def obs_dim(self) -> int:
        return sum(d for _, d, _ in self.layout)


def spec_from_metadata(meta: dict[str, Any]) -> PolicySpec:
    if "uniact_format" in meta:
        return PolicySpec(
            joint_names=tuple(meta["joint_names"]),
            kp=np.asarray(meta["kp"], float),
            kd=np.asarray(meta["kd"], float),
            default_pos=np.asarray(meta["default_joint_pos"], float),
            action_scale=np.asarray(meta["action_scale"], float),
            layout=[(str(n), int(d), float(s)) for n, d, s in meta["observation_layout"]],
            action_clip=float(meta.get("action_clip", 100.0)),
            format="uniact",
        )
    if "experiment_config" in meta:
        config = meta["experiment_config"]
        names = tuple(meta["dof_names"])
        robot = config["robot"]
        defaults = robot.get("init_state", {}).get("default_joint_angles") or {}
        default = np.array([float(defaults.get(n, 0.0)) for n in names]) if defaults else None
        effort = robot.get("dof_effort_limit_list")
        kp = np.asarray(meta["kp"], float)
        if default is None or effort is None:  # fall back on UniAct's G1 table (same robot)
            spec = g1()
            idx = [spec.index(n) for n in names]
            default = np.asarray(spec.default_pos)[idx] if default is None else default
            effort = np.asarray(spec.effort_limit)[idx] if effort is None else effort
        terms = config["observation"]["groups"]["actor_obs"]["terms"]
        layout = [(n, _dim_of(n, len(names)), float(terms[n].get("scale", 1.0))) for n in sorted(terms)]
        return PolicySpec(
            joint_names=names,
            kp=kp,
            kd=np.asarray(meta["kd"], float),
            default_pos=np.asarray(default, float),
            action_scale=0.25 * np.asarray(effort, float) / kp,
            layout=layout,
            format="holosoma",
        )
    if "observation_names" in meta:
        names = tuple(_listed(meta["joint_names"]))
        obs_names = [str(n) for n in _listed(meta["observation_names"])]
        scale = np.broadcast_to(np.asarray(meta.get("action_scale", 0.25), float), (len(names),)).copy()
        return PolicySpec(
            joint_names=names,
            kp=np.asarray(meta["joint_stiffness"], float),
            kd=np.asarray(meta["joint_damping"], float),
            default_pos=np.asarray(meta["default_joint_pos"], float),
            action_scale=scale,
            layout=[(n, _dim_of(n, len(names)), s) for n, s in zip(obs_names, _mjlab_term_scales(meta, obs_names))],
            format="mjlab",
        )
    raise PolicyFormatError(
        "ONNX metadata has none of uniact_format / experiment_config / observation_names; "
        "pass the observation layout and joint data explicitly"
    )


class OnnxPolicy:
    """An ONNX policy on onnxruntime (CPU, one thread by default): ``act(obs) -> actions``."""

    def __init__(self, source: str | os.PathLike | bytes, spec: PolicySpec | Callable[[dict], PolicySpec] | None = None,
                 threads: int = 1) -> None:  # fmt: skip
        """``spec``: the observation/action layout, or a function of the model's metadata that makes
        it (a policy whose metadata has no experiment config); by default read from the metadata."""
        import onnxruntime as ort

        what = "policy bytes" if isinstance(source, bytes) else Path(source).name
        try:
            data = source if isinstance(source, bytes) else Path(source).read_bytes()
        except OSError as exc:
            raise PolicyFormatError(f"cannot read policy {source}: {exc.strerror or exc}") from None
        self.sha256 = hashlib.sha256(data).hexdigest()
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = threads
        try:
            self.session = ort.InferenceSession(data, options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # noqa: BLE001 - onnxruntime raises InvalidProtobuf, Fail, ... for a file that is not a model
            reason = str(exc).split(" : ")[-1].strip() or type(exc).__name__
            raise PolicyFormatError(f"{what} is not a loadable ONNX model ({reason})") from None
        self.metadata = {k: _value(v) for k, v in self.session.get_modelmeta().custom_metadata_map.items()}
        if spec is None:
            spec = spec_from_metadata
        self.spec = spec(self.metadata) if callable(spec) else spec
        inputs = self.session.get_inputs()
        self._obs_name = inputs[0].name
        self._extra = {}
        for extra in inputs[1:]:  # e.g. holosoma's time_step: the actions do not depend on it
            dtype = np.int64 if "int" in extra.type else np.float32
            shape = [d if isinstance(d, int) else 1 for d in extra.shape]
            self._extra[extra.name] = np.zeros(shape, dtype=dtype)
        self._out = [self.session.get_outputs()[0].name]
        width = inputs[0].shape[-1]
        if isinstance(width, int) and width != self.spec.obs_dim:
            raise PolicyFormatError(f"policy input is {width}-D but its layout adds up to {self.spec.obs_dim}")

    def act(self, obs: np.ndarray) -> np.ndarray:
        feed = {self._obs_name: np.asarray(obs, dtype=np.float32).reshape(1, -1), **self._extra}
        return self.session.run(self._out, feed)[0][0].astype(np.float64)
