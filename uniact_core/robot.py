"""The robot every motion in UniAct is expressed for: its joints, limits, stance and PD gains,
and its rigid bodies (kinematic tree, inertia, collision shapes, named points).

All numbers come from one data file (``data/g1_29dof.yaml``); nothing else in the code base
hard-codes a joint index, a limit or a link length. :mod:`uniact_core.g1_model` turns the body
table into a MuJoCo model and :mod:`uniact_core.kinematics` does forward kinematics on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import yaml

# Paper, supplement "Motion tracking": natural frequency 10 Hz, damping ratio 2.
PD_NATURAL_FREQUENCY = 2.0 * math.pi * 10.0
PD_DAMPING_RATIO = 2.0


@dataclass(frozen=True)
class GeomSpec:
    """A primitive collision shape in its body's frame.

    ``sphere`` uses ``pos``; ``capsule`` and ``cylinder`` use ``fromto`` (the two end points of
    the axis segment: for a capsule the centres of its end caps, for a cylinder its end faces).
    """

    type: str  # "sphere" | "capsule" | "cylinder"
    radius: float
    pos: tuple[float, float, float] | None = None
    fromto: tuple[float, float, float, float, float, float] | None = None


@dataclass(frozen=True)
class BodySpec:
    """One rigid body and the hinge joint that connects it to its parent (none for the pelvis)."""

    name: str
    parent: str | None
    joint: str | None
    pos: tuple[float, float, float]  # joint/body frame origin in the parent frame (m)
    quat: tuple[float, float, float, float]  # body frame orientation in the parent frame, wxyz
    axis: tuple[float, float, float] | None  # hinge axis in the body frame
    mass: float  # kg
    com: tuple[float, float, float]  # centre of mass in the body frame (m)
    inertia: tuple[float, float, float, float, float, float]  # about the CoM: ixx iyy izz ixy ixz iyz
    geoms: tuple[GeomSpec, ...] = ()


@dataclass(frozen=True)
class SiteSpec:
    """A named point fixed to a body (feet, hands, IMUs); its axes are the body's axes."""

    name: str
    body: str
    pos: tuple[float, float, float]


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
    bodies: tuple[BodySpec, ...] = ()  # parents before children; bodies[0] is the floating base
    sites: tuple[SiteSpec, ...] = ()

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

    @property
    def body_names(self) -> tuple[str, ...]:
        return tuple(body.name for body in self.bodies)

    @property
    def breadth_first_bodies(self) -> tuple[str, ...]:
        """Bodies level by level from the pelvis, siblings in table order: the order Isaac Lab gives
        an articulation's bodies and joints, so the array order of BeyondMimic and other Isaac Lab
        files (for the G1: left hip pitch, right hip pitch, waist yaw, left hip roll, ...)."""
        order, level = [], [self.bodies[0].name]
        while level:
            order += level
            level = [b.name for parent in level for b in self.bodies if b.parent == parent]
        return tuple(order)

    @property
    def breadth_first_joints(self) -> tuple[str, ...]:
        """The joints of :attr:`breadth_first_bodies` (each body's parent joint), the pelvis having none."""
        return tuple(j for j in (self.body(name).joint for name in self.breadth_first_bodies) if j is not None)

    @property
    def total_mass(self) -> float:
        return float(sum(body.mass for body in self.bodies))

    def body(self, name: str) -> BodySpec:
        for body in self.bodies:
            if body.name == name:
                return body
        raise KeyError(f"no body {name!r} in {self.name}")

    def site(self, name: str) -> SiteSpec:
        for site in self.sites:
            if site.name == name:
                return site
        raise KeyError(f"no site {name!r} in {self.name}")


def rpy_to_quat(roll: float, pitch: float, yaw: float) -> tuple[float, float, float, float]:
    """URDF roll-pitch-yaw (fixed axes, R = Rz(yaw) Ry(pitch) Rx(roll)) as a wxyz quaternion."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def _vector(values: list, size: int, what: str) -> tuple[float, ...]:
    if len(values) != size:
        raise ValueError(f"{what}: expected {size} numbers, got {len(values)}")
    return tuple(float(v) for v in values)


def _read_bodies(rows: list[dict], joint_names: tuple[str, ...]) -> tuple[BodySpec, ...]:
    bodies: list[BodySpec] = []
    for row in rows:
        name = row["name"]
        geoms = tuple(
            GeomSpec(
                type=g["type"],
                radius=float(g["radius"]),
                pos=_vector(g["pos"], 3, f"{name} geom pos") if "pos" in g else None,
                fromto=_vector(g["fromto"], 6, f"{name} geom fromto") if "fromto" in g else None,
            )
            for g in row.get("geoms", [])
        )
        for geom in geoms:
            needs = "pos" if geom.type == "sphere" else "fromto"
            if geom.type not in ("sphere", "capsule", "cylinder") or getattr(geom, needs) is None:
                raise ValueError(f"{name}: bad collision geom {geom}")
        bodies.append(
            BodySpec(
                name=name,
                parent=row.get("parent"),
                joint=row.get("joint"),
                pos=_vector(row.get("pos", [0, 0, 0]), 3, f"{name} pos"),
                quat=rpy_to_quat(*_vector(row.get("rpy", [0, 0, 0]), 3, f"{name} rpy")),
                axis=_vector(row["axis"], 3, f"{name} axis") if "axis" in row else None,
                mass=float(row["mass"]),
                com=_vector(row["com"], 3, f"{name} com"),
                inertia=_vector(row["inertia"], 6, f"{name} inertia"),
                geoms=geoms,
            )
        )
    # The model builder and every qpos layout rely on these invariants; check them once here.
    if bodies:
        if bodies[0].parent is not None or any(b.parent is None for b in bodies[1:]):
            raise ValueError("the first body, and only it, must be the floating base")
        seen = {bodies[0].name}
        for body in bodies[1:]:
            if body.parent not in seen:
                raise ValueError(f"{body.name}: parent {body.parent!r} must be listed before it")
            seen.add(body.name)
        if tuple(b.joint for b in bodies[1:]) != joint_names:
            raise ValueError("the body table's joints must be the joint table's joints, in the same order")
    return tuple(bodies)


def _read_spec(table: dict) -> RobotSpec:
    rows = table["joints"]
    motors = table["motors"]
    column = lambda i: np.array([row[i] for row in rows], dtype=np.float64)
    spec = RobotSpec(
        name=table["name"],
        joint_names=tuple(row[0] for row in rows),
        lower=column(1),
        upper=column(2),
        effort_limit=column(3),
        armature=np.array([motors[row[4]] for row in rows], dtype=np.float64),
        default_pos=column(5),
        lower_body=np.array([row[6] == "lower" for row in rows]),
        bodies=_read_bodies(table.get("bodies", []), tuple(row[0] for row in rows)),
        sites=tuple(
            SiteSpec(name=s["name"], body=s["body"], pos=_vector(s["pos"], 3, f"site {s['name']}"))
            for s in table.get("sites", [])
        ),
    )
    for array in (spec.lower, spec.upper, spec.effort_limit, spec.armature, spec.default_pos, spec.lower_body):
        array.flags.writeable = False
    return spec


@cache
def g1() -> RobotSpec:
    """The Unitree G1 29-DoF specification (cached, read-only arrays)."""
    text = resources.files("uniact_core").joinpath("data/g1_29dof.yaml").read_text()
    return _read_spec(yaml.safe_load(text))
