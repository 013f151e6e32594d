"""The robot every motion in UniAct is expressed for: its joints, limits, stance and PD gains.

All numbers come from one data file (``data/g1_29dof.yaml``); nothing else in the code base
hard-codes a joint index or a limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np
import yaml

# Paper, supplement "Motion tracking": natural frequency 10 Hz, damping ratio 2.
PD_NATURAL_FREQUENCY = 2.0 * math.pi * 10.0
PD_DAMPING_RATIO = 2.0


@dataclass(frozen=True)
class RobotSpec:
    name: str
    joint_names: tuple[str, ...]
    lower: np.ndarray  # rad, [D]
    upper: np.ndarray  # rad, [D]
    effort_limit: np.ndarray  # N m, [D]
    armature: np.ndarray  # kg m^2, [D]
    default_pos: np.ndarray  # rad, [D]
    lower_body: np.ndarray  # bool, [D]; pelvis and legs

    @property
    def num_dof(self) -> int:
        return len(self.joint_names)

    @property
    def kp(self) -> np.ndarray:
        return self.armature * PD_NATURAL_FREQUENCY**2

    @property
    def kd(self) -> np.ndarray:
        return 2.0 * self.armature * PD_DAMPING_RATIO * PD_NATURAL_FREQUENCY

    def index(self, joint_name: str) -> int:
        return self.joint_names.index(joint_name)

    def clip(self, dof_pos: np.ndarray) -> np.ndarray:
        return np.clip(dof_pos, self.lower, self.upper)


def _read_spec(table: dict) -> RobotSpec:
    rows = table["joints"]
    motors = table["motors"]
    column = lambda i: np.array([row[i] for row in rows], dtype=np.float64)  # noqa: E731
    spec = RobotSpec(
        name=table["name"],
        joint_names=tuple(row[0] for row in rows),
        lower=column(1),
        upper=column(2),
        effort_limit=column(3),
        armature=np.array([motors[row[4]] for row in rows], dtype=np.float64),
        default_pos=column(5),
        lower_body=np.array([row[6] == "lower" for row in rows]),
    )
    for array in (spec.lower, spec.upper, spec.effort_limit, spec.armature, spec.default_pos, spec.lower_body):
        array.flags.writeable = False
    return spec


@lru_cache(maxsize=None)
def g1() -> RobotSpec:
    """The Unitree G1 29-DoF specification (cached, read-only arrays)."""
    text = resources.files("uniact_core").joinpath("data/g1_29dof.yaml").read_text()
    return _read_spec(yaml.safe_load(text))
