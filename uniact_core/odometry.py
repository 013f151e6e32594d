"""Where a root-less motion would walk: the root path implied by its stance feet.

Generated references carry joints only. Assuming the stance foot (the lower one) does not slip —
the same assumption the dataset's gait generator is built on — the pelvis yaw follows from the
stance foot's yaw relative to the pelvis, and the root position from keeping that foot fixed.
Used to score trajectory following of a generated motion before any physics.
"""

from __future__ import annotations

import numpy as np

from uniact_core.g1_model import FOOT_SITES
from uniact_core.kinematics import shared_kinematics
from uniact_core.rotations import rotate_xy, yaw_of, yaw_quat


def lower_foot(feet_rel: np.ndarray, hysteresis: float = 1e-3) -> np.ndarray:
    """Stance foot per frame (0 left, 1 right) of foot sites ``[N, 2, 3]``: the lower one, with
    ``hysteresis`` (m) so that feet at equal height do not flicker."""
    z = feet_rel[:, :, 2]
    stance = np.empty(len(z), dtype=np.int64)
    cur = int(np.argmin(z[0]))
    for i, (zl, zr) in enumerate(z.tolist()):
        if cur == 0 and zr < zl - hysteresis:
            cur = 1
        elif cur == 1 and zl < zr - hysteresis:
            cur = 0
        stance[i] = cur
    return stance


def root_from_stance(feet_rel: np.ndarray, yaw: np.ndarray, stance: np.ndarray, start=(0.0, 0.0),
                     soles: np.ndarray | None = None) -> np.ndarray:
    """Root positions ``[N, 3]`` that keep the stance foot fixed in the world and on the floor.

    ``feet_rel`` are the foot sites in the (upright, yaw-only) pelvis frame; at each stance
    change the new stance foot is anchored where it is at that frame. With ``soles`` (lowest sole points, pelvis
    frame, ``[N, 2]``) the root is raised where a tilted foot would otherwise dip below the floor.
    """
    world = np.concatenate([rotate_xy(yaw[:, None], feet_rel[..., :2]), feet_rel[..., 2:]], axis=-1)
    n = len(yaw)
    root = np.empty((n, 3))
    change = np.flatnonzero(np.diff(stance)) + 1
    starts = np.concatenate([[0], change])
    ends = np.concatenate([change, [n]])
    anchor = np.asarray(start, dtype=np.float64) + world[0, stance[0], :2]
    prev = stance[0]
    for a, b in zip(starts.tolist(), ends.tolist()):
        leg = stance[a]
        if a > 0:
            root_a = anchor - world[a, prev, :2]
            anchor = root_a + world[a, leg, :2]
        root[a:b, :2] = anchor - world[a:b, leg, :2]
        root[a:b, 2] = -world[a:b, leg, 2]
        prev = leg
    if soles is not None:
        root[:, 2] = np.maximum(root[:, 2], -soles.min(axis=1))
    return root


def kinematic_root(dof_pos: np.ndarray, start_xy=(0.0, 0.0), start_yaw: float = 0.0,
                   tilt: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Root positions ``[N, 3]`` and yaw ``[N]`` implied by the stance feet of ``dof_pos [N, 29]``;
    the pelvis upright, or with ``tilt`` (``[N, 4]`` wxyz, roll and pitch only) where a captured
    motion has it."""
    dof_pos = np.asarray(dof_pos, dtype=np.float64)
    kin = shared_kinematics(FOOT_SITES)
    feet, quats = kin.forward(dof_pos, root_pos=np.zeros(3), root_quat=np.array([1.0, 0, 0, 0]) if tilt is None else tilt)
    stance = lower_foot(feet)
    yaw = yaw_from_stance(yaw_of(quats), stance, start_yaw)
    return root_from_stance(feet, yaw, stance, start=start_xy), yaw


def yaw_from_stance(rel_yaw: np.ndarray, stance: np.ndarray, start_yaw: float = 0.0) -> np.ndarray:
    """Pelvis yaw ``[N]`` that keeps the stance foot from twisting on the floor.

    ``rel_yaw [N, 2]`` is each foot's yaw in the pelvis frame. While a foot is planted its world
    yaw stays what it was when it became the stance foot; the pelvis turns about it."""
    stance = np.asarray(stance)
    rel = np.asarray(rel_yaw, dtype=np.float64)[np.arange(len(stance)), stance]  # the planted foot's
    change = np.flatnonzero(np.diff(stance)) + 1
    # At a change frame the pelvis yaw still follows from the old foot (as root_from_stance anchors
    # positions); the new foot's world yaw is that yaw plus its own relative yaw. Anchoring it on the
    # pelvis yaw of the frame before lost one frame of turning per step (6 degrees over a 12 s walk).
    steps = np.zeros(len(change) + 1)
    steps[1:] = rel[change] - np.asarray(rel_yaw, dtype=np.float64)[change, stance[change - 1]]
    foot_yaw = start_yaw + rel[0] + np.cumsum(steps)
    run = np.searchsorted(change, np.arange(len(stance)), side="right")
    return foot_yaw[run] - rel


def path_start(path: np.ndarray) -> tuple[tuple[float, float], float]:
    """Where a target path ``[K, 2|3]`` starts and the heading of its first move (0 if it never moves)."""
    path = np.asarray(path, dtype=np.float64)[:, :2]
    moves = np.diff(path, axis=0)
    moving = np.flatnonzero(np.linalg.norm(moves, axis=1) > 1e-6)
    yaw = float(np.arctan2(moves[moving[0], 1], moves[moving[0], 0])) if len(moving) else 0.0
    return (float(path[0, 0]), float(path[0, 1])), yaw


def walked_root(dof_pos: np.ndarray, start_xy=(0.0, 0.0), start_yaw: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Root pose of a root-less motion, ``root_pos [N, 3]`` and ``root_quat [N, 4]`` (wxyz).

    Horizontal position and yaw from the stance feet (:func:`kinematic_root`); the height is the
    one that puts the lowest sole point on the floor (:meth:`G1Kinematics.ground_root`), whose
    upright orientation carries no yaw, so the yaw composes with it directly. A generated walk
    saved with this root is drawn, scored and tracked along the path it implies.
    """
    dof_pos = np.asarray(dof_pos, dtype=np.float64)
    grounded, _ = shared_kinematics().ground_root(dof_pos)
    walked, yaw = kinematic_root(dof_pos, start_xy=start_xy, start_yaw=start_yaw)
    root = np.array(grounded, dtype=np.float64)
    root[:, :2] = walked[:, :2]
    return root, yaw_quat(yaw)


def thin_path(points: np.ndarray, step: float = 0.05) -> np.ndarray:
    """Points at least ``step`` m apart, first and last kept: a path small enough to draw with
    MuJoCo's geom budget or to record in a clip's metadata."""
    points = np.asarray(points, dtype=np.float64)
    kept = [points[0]]
    for p in points[1:]:
        if np.linalg.norm(p[:2] - kept[-1][:2]) >= step:
            kept.append(p)
    if len(points) > 1 and np.any(kept[-1] != points[-1]):
        kept.append(points[-1])
    return np.asarray(kept)
