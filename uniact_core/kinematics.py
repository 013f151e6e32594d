"""Forward kinematics of the G1: the one implementation the dataset, the evaluator and the
trackers share, so a "torso height" or a "foot contact" means the same everywhere.

It runs MuJoCo's own ``mj_kinematics`` on the model of :mod:`uniact_core.g1_model`, one frame
at a time (a few microseconds each), so kinematics and physics can never disagree.

Reference motions are 29 joint angles with no root. :meth:`G1Kinematics.ground_root` supplies
the root they imply: pelvis upright, at the height that puts the lowest sole point on the floor.
Quaternions are ``wxyz`` throughout, as in MuJoCo.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence

import mujoco
import numpy as np

from uniact_core.g1_model import (
    FOOT_SITES,
    HAND_SITES,
    JOINT_QPOS,
    TORSO_BODY,
    build_model,
    foot_geom_ids,
    geom_bottom_z,
    joint_qpos_addresses,
)
from uniact_core.robot import g1

Array = np.ndarray


def _frames(array: Array | None, width: int, n: int, what: str, fill: Sequence[float]) -> Array:
    if array is None:
        return np.broadcast_to(np.asarray(fill, dtype=np.float64), (n, width))
    array = np.asarray(array, dtype=np.float64)
    if array.shape[-1] != width or array.ndim > 2 or (array.ndim == 2 and array.shape[0] not in (1, n)):
        raise ValueError(f"{what} must be [{width}] or [{n}, {width}], got {array.shape}")
    return np.broadcast_to(array.reshape(-1, width), (n, width))


class G1Kinematics:
    """Forward kinematics for a fixed list of bodies (and/or sites) of the G1.

    ``body_names`` defaults to every body, pelvis first, parents before children. A site name
    (``left_foot``, ``right_hand``, ...) may stand in the list too: its position is the site's,
    its orientation that of the body it is fixed to.

    One instance owns one ``MjData``; use one instance per thread.
    """

    def __init__(self, body_names: Sequence[str] | None = None, model: mujoco.MjModel | None = None) -> None:
        self.model = model if model is not None else build_model(scene=False)
        self.data = mujoco.MjData(self.model)
        self.body_names: tuple[str, ...] = tuple(body_names) if body_names is not None else g1().body_names
        if not np.array_equal(joint_qpos_addresses(self.model), np.arange(JOINT_QPOS.start, JOINT_QPOS.stop)):
            raise ValueError("model qpos layout is not [free joint, 29 joints in g1() order]")
        # Each requested name becomes a row of the sweep's point buffer (body origins, then
        # sites); orientations always come from a body.
        self._point = np.zeros(len(self.body_names), dtype=np.int64)
        self._quat_body = np.zeros(len(self.body_names), dtype=np.int64)
        for k, name in enumerate(self.body_names):
            body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
            if body >= 0:
                self._point[k] = self._quat_body[k] = body
                continue
            site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
            if site < 0:
                raise KeyError(f"{name!r} is neither a body nor a site of the G1 model")
            if not np.allclose(self.model.site_quat[site], [1, 0, 0, 0]):
                raise ValueError(f"site {name!r} is rotated in its body; its orientation is not the body's")
            self._point[k] = self.model.nbody + site
            self._quat_body[k] = self.model.site_bodyid[site]
        self._torso = self.model.body(TORSO_BODY).id
        left, right = foot_geom_ids(self.model)
        self._foot_geoms = np.concatenate([left, right])
        self._foot_split = len(left)

    def index(self, name: str) -> int:
        """Position of ``name`` in :attr:`body_names` (the ``B`` axis of :meth:`forward`)."""
        return self.body_names.index(name)

    # -- the sweep: one mj_kinematics per frame -------------------------------------------------

    def _sweep(self, dof_pos: Array, root_pos: Array | None, root_quat: Array | None) -> dict[str, Array]:
        dof_pos = np.asarray(dof_pos, dtype=np.float64)
        if dof_pos.shape[-1] != 29 or dof_pos.ndim > 2:
            raise ValueError(f"dof_pos must be [29] or [N, 29], got {dof_pos.shape}")
        q = dof_pos.reshape(-1, 29)
        n = q.shape[0]
        qpos = np.empty((n, self.model.nq))
        qpos[:, 0:3] = _frames(root_pos, 3, n, "root_pos", (0.0, 0.0, 0.0))
        quat = _frames(root_quat, 4, n, "root_quat", (1.0, 0.0, 0.0, 0.0))
        qpos[:, 3:7] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
        qpos[:, JOINT_QPOS] = q
        m, d = self.model, self.data
        # Body origins and sites share one buffer so a single take() serves any mix of names.
        points = np.empty((n, m.nbody + m.nsite, 3))
        xquat = np.empty((n, m.nbody, 4))
        geom_xpos = np.empty((n, m.ngeom, 3))
        geom_xmat = np.empty((n, m.ngeom, 9))
        # MjData attribute access builds a new numpy view each time (~1-4 us): take the views
        # once. Whole-array copies are plain memcpys; rows are selected once, vectorized, after.
        d_qpos, d_xpos, d_xquat, d_site, d_gpos, d_gmat = d.qpos, d.xpos, d.xquat, d.site_xpos, d.geom_xpos, d.geom_xmat
        nbody = m.nbody
        kinematics = mujoco.mj_kinematics
        for i in range(n):
            d_qpos[:] = qpos[i]
            kinematics(m, d)
            frame = points[i]
            frame[:nbody] = d_xpos
            frame[nbody:] = d_site
            xquat[i] = d_xquat
            geom_xpos[i] = d_gpos
            geom_xmat[i] = d_gmat
        g = self._foot_geoms
        bottoms = geom_bottom_z(m, g, geom_xpos[:, g, 2], geom_xmat[:, g, 8])
        feet = np.stack(
            [bottoms[:, : self._foot_split].min(axis=1), bottoms[:, self._foot_split :].min(axis=1)], axis=1
        )
        return {"points": points, "xquat": xquat, "feet": feet, "single": dof_pos.ndim == 1}

    def _select(self, sweep: dict[str, Array]) -> tuple[Array, Array]:
        return np.take(sweep["points"], self._point, axis=1), np.take(sweep["xquat"], self._quat_body, axis=1)

    @staticmethod
    def _shape(sweep: dict[str, Array], *arrays: Array) -> tuple[Array, ...]:
        return tuple(a[0] for a in arrays) if sweep["single"] else arrays

    def _grounded_sweep(self, dof_pos: Array) -> tuple[dict[str, Array], Array]:
        """Sweep with the pelvis upright at the origin, then lift everything onto the floor."""
        sweep = self._sweep(dof_pos, None, None)
        height = -sweep["feet"].min(axis=1)
        sweep["points"][..., 2] += height[:, None]
        sweep["feet"] = sweep["feet"] + height[:, None]
        return sweep, height

    # -- public API ------------------------------------------------------------------------------

    def forward(
        self,
        dof_pos: Array,
        root_pos: Array | None = None,
        root_quat: Array | None = None,
        on_floor: bool = False,
    ) -> tuple[Array, Array]:
        """World positions ``[N, B, 3]`` and orientations ``[N, B, 4]`` (wxyz) of :attr:`body_names`.

        ``dof_pos`` is ``[N, 29]`` or ``[29]`` (then the ``N`` axis is dropped). The pelvis is at
        ``root_pos`` / ``root_quat`` (``[3]``/``[4]`` or per frame), by default at the origin,
        upright. With ``on_floor`` the pelvis is upright at the height of :meth:`ground_root`.
        """
        if on_floor:
            if root_pos is not None or root_quat is not None:
                raise ValueError("on_floor places the root itself; pass no root_pos/root_quat")
            sweep, _ = self._grounded_sweep(dof_pos)
        else:
            sweep = self._sweep(dof_pos, root_pos, root_quat)
        return self._shape(sweep, *self._select(sweep))

    def ground_root(self, dof_pos: Array) -> tuple[Array, Array]:
        """Root pose a root-less reference frame implies: ``root_pos [N, 3]`` = ``(0, 0, h)`` with
        ``h`` putting the lowest sole point on ``z = 0``, and an upright ``root_quat [N, 4]``."""
        sweep, height = self._grounded_sweep(dof_pos)
        n = height.shape[0]
        root_pos = np.zeros((n, 3))
        root_pos[:, 2] = height
        root_quat = np.tile([1.0, 0.0, 0.0, 0.0], (n, 1))
        return self._shape(sweep, root_pos, root_quat)

    def _sweep_for(self, dof_pos: Array, root_pos: Array | None, root_quat: Array | None) -> dict[str, Array]:
        if root_pos is None and root_quat is None:
            return self._grounded_sweep(dof_pos)[0]
        return self._sweep(dof_pos, root_pos, root_quat)

    def feet_heights(self, dof_pos: Array, root_pos: Array | None = None, root_quat: Array | None = None) -> Array:
        """Height of the lowest sole point of the left and right foot, ``[N, 2]`` (m).

        Without a root the frame is put on the floor (:meth:`ground_root`), so the lower foot
        reads 0 and the other its clearance.
        """
        sweep = self._sweep_for(dof_pos, root_pos, root_quat)
        return self._shape(sweep, sweep["feet"])[0]

    def foot_contacts(
        self,
        dof_pos: Array,
        root_pos: Array | None = None,
        root_quat: Array | None = None,
        threshold: float = 0.02,
    ) -> Array:
        """Whether each foot's sole is within ``threshold`` metres of the floor, bool ``[N, 2]``."""
        return self.feet_heights(dof_pos, root_pos, root_quat) < threshold

    def torso_height(self, dof_pos: Array, root_pos: Array | None = None, root_quat: Array | None = None) -> Array:
        """Height of the ``torso_link`` origin (waist joint), ``[N]``; on the floor without a root."""
        sweep = self._sweep_for(dof_pos, root_pos, root_quat)
        return self._shape(sweep, sweep["points"][:, self._torso, 2])[0]

    def torso_pose(
        self, dof_pos: Array, root_pos: Array | None = None, root_quat: Array | None = None
    ) -> tuple[Array, Array]:
        """World position ``[N, 3]`` and orientation ``[N, 4]`` of ``torso_link`` (the anchor body
        of BeyondMimic-style trackers); on the floor without a root."""
        sweep = self._sweep_for(dof_pos, root_pos, root_quat)
        return self._shape(sweep, sweep["points"][:, self._torso], sweep["xquat"][:, self._torso])


_SHARED = threading.local()


def shared_kinematics(body_names: Sequence[str] | None = None) -> G1Kinematics:
    """This thread's :class:`G1Kinematics` for ``body_names`` (default: every body), built once.

    For callers that only read FK: building one compiles the G1 model, which costs more than the
    sweep of a short clip. Per thread, since an instance owns one ``MjData`` that every sweep
    overwrites; the results are fresh arrays, so a later call never changes an earlier one's.
    """
    cache = _SHARED.__dict__.setdefault("by_names", {})
    key = None if body_names is None else tuple(body_names)
    if key not in cache:
        cache[key] = G1Kinematics(key)
    return cache[key]


def position_sensitivity(dof_pos: Array, step: float = 1e-3) -> Array:
    """Mean squared root-relative displacement (m²) of the G1's bodies, hands and feet per rad²
    of each joint ``[29]``, to first order (central differences), averaged over ``dof_pos
    [N, 29]``: how much an error in each joint angle shows in :func:`mpjpe`. A waist joint moves
    the whole upper body and a wrist almost nothing."""
    frames = np.asarray(dof_pos, dtype=np.float64).reshape(-1, 29)
    kinematics = G1Kinematics(g1().body_names + FOOT_SITES + HAND_SITES)
    offsets = np.concatenate([np.eye(29), -np.eye(29)]) * step
    total = np.zeros(29)
    for q in frames:
        points, _ = kinematics.forward(q + offsets)
        points = points - points[:, :1]
        jacobian = (points[:29] - points[29:]) / (2 * step)
        total += (jacobian**2).sum(axis=-1).mean(axis=-1)
    return total / len(frames)


def mpjpe(body_pos_a: Array, body_pos_b: Array, root_index: int = 0) -> float:
    """Root-relative mean per-joint position error (m) between ``[..., B, 3]`` body positions.

    Both sets are translated so that their own body ``root_index`` (the pelvis in the default
    :class:`G1Kinematics` list) is at the origin, frame by frame (orientations are kept: a turned
    body counts as an error), then the Euclidean distances are averaged over bodies and frames.
    """
    a = np.asarray(body_pos_a, dtype=np.float64)
    b = np.asarray(body_pos_b, dtype=np.float64)
    if a.shape != b.shape or a.shape[-1] != 3 or a.ndim < 2:
        raise ValueError(f"body positions must both be [..., B, 3], got {a.shape} and {b.shape}")
    a = a - a[..., root_index : root_index + 1, :]
    b = b - b[..., root_index : root_index + 1, :]
    return float(np.linalg.norm(a - b, axis=-1).mean())
