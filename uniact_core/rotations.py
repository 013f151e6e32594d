"""Quaternions and rotations (wxyz, MuJoCo's convention), numpy only: the one math module.

Every function takes one quaternion ``[4]`` or a batch ``[..., 4]`` and keeps the leading shape,
so the tracker's per-step code and the dataset's per-clip code share the same formulas.
"""

from __future__ import annotations

import numpy as np

#: World gravity direction.
GRAVITY = np.array([0.0, 0.0, -1.0])


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b``."""
    aw, ax, ay, az = np.moveaxis(np.asarray(a), -1, 0)
    bw, bx, by, bz = np.moveaxis(np.asarray(b), -1, 0)
    return np.stack(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ],
        axis=-1,
    )


def quat_conj(q: np.ndarray) -> np.ndarray:
    """Conjugate (the inverse of a unit quaternion)."""
    return np.asarray(q) * np.array([1.0, -1.0, -1.0, -1.0])


def quat_to_mat(q: np.ndarray) -> np.ndarray:
    """Rotation matrices ``[..., 3, 3]``; ``q`` is normalized first."""
    q = np.asarray(q, dtype=np.float64)
    w, x, y, z = np.moveaxis(q / np.linalg.norm(q, axis=-1, keepdims=True), -1, 0)
    rows = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def yaw_of(q: np.ndarray) -> np.ndarray:
    """Heading (rad, about world z) of ``q``: a float for one quaternion, ``[...]`` for a batch."""
    w, x, y, z = np.moveaxis(np.asarray(q, dtype=np.float64), -1, 0)
    return np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def yaw_quat(yaw: np.ndarray | float) -> np.ndarray:
    """The rotation by ``yaw`` about world z: ``[4]`` for a float, ``[..., 4]`` for an array."""
    yaw = np.asarray(yaw, dtype=np.float64)
    zero = np.zeros_like(yaw)
    return np.stack([np.cos(yaw / 2), zero, zero, np.sin(yaw / 2)], axis=-1)


def rotate_xy(yaw: np.ndarray | float, v: np.ndarray) -> np.ndarray:
    """Planar vectors ``v [..., 2]`` turned by ``yaw`` (rad) about z."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1]], axis=-1)


def gravity_in_frame(q: np.ndarray) -> np.ndarray:
    """World gravity direction (0, 0, -1) expressed in the frame of orientation ``q``."""
    return np.swapaxes(quat_to_mat(q), -1, -2) @ GRAVITY


def quat_rotvec(q: np.ndarray) -> np.ndarray:
    """Rotation vector (axis × angle) of unit quaternions, shortest way round."""
    q = np.where(q[..., :1] < 0, -q, q)
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1, keepdims=True)
    angle = 2.0 * np.arctan2(s, q[..., :1])
    scale = np.where(s > 1e-12, angle / np.maximum(s, 1e-12), 2.0)  # small angles: 2 v
    return v * scale


def continuous(q: np.ndarray) -> np.ndarray:
    """Flip signs so consecutive quaternions lie in one hemisphere (same rotations)."""
    q = np.array(q, dtype=np.float64)
    signs = np.where(np.sum(q[1:] * q[:-1], axis=-1) < 0, -1.0, 1.0)
    q[1:] *= np.cumprod(signs)[:, None]  # each flip carries on to every later frame
    return q


def slerp_resample(quat: np.ndarray, src_fps: float, dst_t: np.ndarray) -> np.ndarray:
    """Quaternions ``[N, 4]`` at ``src_fps`` interpolated (slerp) at times ``dst_t``."""
    q = continuous(quat)
    n = len(q)
    pos = np.clip(np.asarray(dst_t) * src_fps, 0, n - 1)
    i0 = np.minimum(np.floor(pos).astype(int), n - 1)
    i1 = np.minimum(i0 + 1, n - 1)
    u = (pos - i0)[:, None]
    a, b = q[i0], q[i1]
    dot = np.clip(np.sum(a * b, axis=1, keepdims=True), -1.0, 1.0)
    theta = np.arccos(dot)
    sin = np.sin(theta)
    small = sin < 1e-6
    wa = np.where(small, 1.0 - u, np.sin((1.0 - u) * theta) / np.where(small, 1.0, sin))
    wb = np.where(small, u, np.sin(u * theta) / np.where(small, 1.0, sin))
    out = wa * a + wb * b
    return out / np.linalg.norm(out, axis=1, keepdims=True)
