"""Reference motions that belong to the judge, not to a tracker: holosoma's 131.5 s dance, the
benchmark's "unseen" motion (it is stored inside the ``holosoma-wbt`` ONNX as constants, read by
running the graph once per ``time_step``; the holosoma wheel must be cached)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from uniact_core.motion import MotionClip

DANCE_FRAMES = 6574  # 131.5 s at 50 Hz


@lru_cache(maxsize=1)
def wbt_onnx_bytes() -> bytes:
    """The holosoma whole-body tracker ONNX (``ppo_g1_29dof_dancing.onnx``) from the cached wheel:
    the dance's source (the policy in it is the tracker plugin's)."""
    from uniact_core.holosoma_assets import WBT_ONNX, holosoma_wheel, read_member

    return read_member(holosoma_wheel(), WBT_ONNX)


@lru_cache(maxsize=1)
def dance_arrays() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint positions, velocities and torso orientations (wxyz, world) of the embedded dance."""
    import onnxruntime as ort

    session = ort.InferenceSession(wbt_onnx_bytes(), providers=["CPUExecutionProvider"])
    obs = np.zeros((1, 154), np.float32)
    names = ["joint_pos", "joint_vel", "ref_quat_xyzw"]
    rows = [session.run(names, {"obs": obs, "time_step": np.array([[t]], np.float32)}) for t in range(DANCE_FRAMES)]
    jp = np.stack([r[0][0] for r in rows]).astype(np.float64)
    jv = np.stack([r[1][0] for r in rows]).astype(np.float64)
    xyzw = np.stack([r[2][0] for r in rows]).astype(np.float64)
    return jp, jv, np.concatenate([xyzw[:, 3:], xyzw[:, :3]], axis=1)


def holosoma_dance_clip() -> MotionClip:
    """The 131.5 s dance embedded in the WBT ONNX (its ``joint_pos`` output per ``time_step``)."""
    return MotionClip(dance_arrays()[0], 50.0, meta={"source": "holosoma ppo_g1_29dof_dancing.onnx"})
