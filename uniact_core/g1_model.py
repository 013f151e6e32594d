"""The MuJoCo model of the Unitree G1 29-DoF, built from the body table in ``data/g1_29dof.yaml``.

One model serves physics (trackers) and kinematics (dataset, evaluator):

* a free joint on the pelvis, then the 29 hinges in :func:`uniact_core.robot.g1` joint order,
  so ``qpos = [pelvis xyz, pelvis quat wxyz, 29 joint angles]`` and ``qvel = [6, 29]``;
* joint limits, armature (reflected rotor inertia) from the joint table, no joint damping or
  friction: the trackers compute PD torques themselves;
* one torque motor per joint (``gear 1``), ``ctrlrange`` = the effort limit;
* 200 Hz (``timestep 0.005``), ``implicitfast`` integrator;
* collision shapes collide with the floor only (robot geoms ``contype 1 conaffinity 0``, floor
  ``contype 0 conaffinity 1``); the floor has ``priority 1`` so its friction alone sets the
  contact friction and randomizing it has an effect (MuJoCo otherwise takes the larger of the two);
* sites at the feet (sole centre), hands (palm), IMUs and the top of the head.
"""

from __future__ import annotations

from functools import cache
from xml.sax.saxutils import quoteattr

import mujoco
import numpy as np

from uniact_core.robot import BodySpec, GeomSpec, RobotSpec, g1

TIMESTEP = 0.005
FLOOR_FRICTION = 1.0

#: ``qpos`` / ``qvel`` layout of the model (checked against the compiled model in the tests).
ROOT_QPOS = slice(0, 7)  # pelvis position (3) and orientation quaternion wxyz (4), world frame
ROOT_QVEL = slice(0, 6)  # pelvis linear velocity (world) and angular velocity (pelvis frame)
JOINT_QPOS = slice(7, 36)
JOINT_QVEL = slice(6, 35)
NQ, NV = 36, 35

#: The bodies whose collision shapes are the soles, left first.
FOOT_BODIES = ("left_ankle_roll_link", "right_ankle_roll_link")
#: Named points (sites) on the model.
FOOT_SITES = ("left_foot", "right_foot")
HAND_SITES = ("left_hand", "right_hand")
TORSO_BODY = "torso_link"
ROOT_BODY = "pelvis"

_ROBOT_RGBA = "0.7 0.7 0.7 1"
_FOOT_RGBA = "0.2 0.2 0.2 1"


def _num(values: tuple[float, ...] | list[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def _geom_xml(body: BodySpec, index: int, geom: GeomSpec, rgba: str) -> str:
    name = quoteattr(f"{body.name}_collision{index}")
    if geom.type == "sphere":
        shape = f'type="sphere" size="{geom.radius!r}" pos="{_num(geom.pos)}"'
    else:
        shape = f'type="{geom.type}" size="{geom.radius!r}" fromto="{_num(geom.fromto)}"'
    return f'<geom name={name} {shape} rgba="{rgba}"/>'


def _body_xml(spec: RobotSpec, body: BodySpec, children: dict[str, list[BodySpec]], indent: str) -> list[str]:
    lines = []
    if body.parent is None:
        lines.append(f"{indent}<body name={quoteattr(body.name)}>")
        lines.append(f'{indent}  <freejoint name="root"/>')
    else:
        lines.append(f'{indent}<body name={quoteattr(body.name)} pos="{_num(body.pos)}" quat="{_num(body.quat)}">')
        j = spec.index(body.joint)
        lines.append(
            f"{indent}  <joint name={quoteattr(body.joint)} axis=\"{_num(body.axis)}\" "
            f'range="{_num([spec.lower[j], spec.upper[j]])}" armature="{_num([spec.armature[j]])}"/>'
        )
    lines.append(
        f'{indent}  <inertial pos="{_num(body.com)}" mass="{body.mass!r}" fullinertia="{_num(body.inertia)}"/>'
    )
    rgba = _FOOT_RGBA if body.name in FOOT_BODIES else _ROBOT_RGBA
    lines += [f"{indent}  {_geom_xml(body, i, g, rgba)}" for i, g in enumerate(body.geoms)]
    lines += [
        f'{indent}  <site name={quoteattr(s.name)} pos="{_num(s.pos)}" size="0.01"/>'
        for s in spec.sites
        if s.body == body.name
    ]
    for child in children.get(body.name, []):
        lines += _body_xml(spec, child, children, indent + "  ")
    lines.append(f"{indent}</body>")
    return lines


@cache
def mjcf(scene: bool = True) -> str:
    """The MJCF text of the G1 (with a lit floor plane when ``scene``)."""
    spec = g1()
    if not spec.bodies:
        raise ValueError(f"{spec.name}: the data file has no body table")
    known = {b.name for b in spec.bodies}
    for site in spec.sites:
        if site.body not in known:
            raise ValueError(f"site {site.name!r} is on unknown body {site.body!r}")
    children: dict[str, list[BodySpec]] = {}
    for body in spec.bodies[1:]:
        children.setdefault(body.parent, []).append(body)
    actuators = [
        f"    <motor name={quoteattr(n)} joint={quoteattr(n)} gear=\"1\" "
        f'ctrlrange="{_num([-spec.effort_limit[j], spec.effort_limit[j]])}"/>'
        for j, n in enumerate(spec.joint_names)
    ]
    floor = []
    assets = []
    if scene:
        assets = [
            "  <asset>",
            ('    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.35 0.4 0.45" '
            'width="512" height="512"/>'),
            '    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true"/>',
            "  </asset>",
        ]
        floor = [
            '    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>',
            (f'    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="0" conaffinity="1" '
            f'priority="1" friction="{FLOOR_FRICTION!r} 0.005 0.0001"/>'),
        ]
    lines = [
        f"<mujoco model={quoteattr(spec.name)}>",
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{TIMESTEP!r}" integrator="implicitfast"/>',
        "  <default>",
        '    <joint damping="0" frictionloss="0"/>',
        '    <geom contype="1" conaffinity="0" condim="3"/>',
        "  </default>",
        *assets,
        "  <worldbody>",
        *floor,
        *_body_xml(spec, spec.bodies[0], children, "    "),
        "  </worldbody>",
        "  <actuator>",
        *actuators,
        "  </actuator>",
        "</mujoco>",
    ]
    return "\n".join(lines) + "\n"


def build_model(scene: bool = True) -> mujoco.MjModel:
    """A fresh compiled G1 model (callers may change it, e.g. randomize friction or masses).

    The MJCF text is cached; compiling it takes a few milliseconds.
    """
    return mujoco.MjModel.from_xml_string(mjcf(scene))


def joint_qpos_addresses(model: mujoco.MjModel) -> np.ndarray:
    """``qpos`` index of each of the 29 joints, in :func:`uniact_core.robot.g1` order."""
    return np.array([model.jnt_qposadr[model.joint(n).id] for n in g1().joint_names], dtype=np.int64)


def joint_dof_addresses(model: mujoco.MjModel) -> np.ndarray:
    """``qvel`` (dof) index of each of the 29 joints, in :func:`uniact_core.robot.g1` order."""
    return np.array([model.jnt_dofadr[model.joint(n).id] for n in g1().joint_names], dtype=np.int64)


def actuator_ids(model: mujoco.MjModel) -> np.ndarray:
    """``ctrl`` index of each joint's motor, in :func:`uniact_core.robot.g1` order."""
    return np.array([model.actuator(n).id for n in g1().joint_names], dtype=np.int64)


def body_ids(model: mujoco.MjModel, names: tuple[str, ...] | list[str]) -> np.ndarray:
    return np.array([model.body(n).id for n in names], dtype=np.int64)


def foot_geom_ids(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Geom ids of the left and right sole shapes."""
    left, right = (model.body(n).id for n in FOOT_BODIES)
    return np.flatnonzero(model.geom_bodyid == left), np.flatnonzero(model.geom_bodyid == right)


def geom_bottom_z(
    model: mujoco.MjModel, geom_ids: np.ndarray, center_z: np.ndarray, axis_z: np.ndarray
) -> np.ndarray:
    """Height of the lowest point of spheres/capsules given their world centre height and the
    z component of their world axis (``geom_xmat[:, 8]``); shapes broadcast over leading dims.

    This is the one place the sole geometry turns into "how far above the floor is the foot".
    """
    types = model.geom_type[geom_ids]
    if np.any((types != mujoco.mjtGeom.mjGEOM_CAPSULE) & (types != mujoco.mjtGeom.mjGEOM_SPHERE)):
        raise ValueError("only sphere and capsule geoms have a closed-form lowest point here")
    radius = model.geom_size[geom_ids, 0]
    half_length = np.where(types == mujoco.mjtGeom.mjGEOM_CAPSULE, model.geom_size[geom_ids, 1], 0.0)
    return center_z - np.abs(axis_z) * half_length - radius


def default_qpos(model: mujoco.MjModel | None = None) -> np.ndarray:
    """``qpos`` of the robot standing in the default pose, pelvis upright, soles on the floor."""
    from uniact_core.kinematics import G1Kinematics  # kinematics builds on this module

    kinematics = G1Kinematics(model=model)
    spec = g1()
    root_pos, root_quat = kinematics.ground_root(spec.default_pos)
    return np.concatenate([root_pos, root_quat, spec.default_pos])
