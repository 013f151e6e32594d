"""holosoma's pretrained G1 policies, the trackers ``holosoma-wbt`` and ``holosoma-loco`` run:
ONNX files read straight out of the cached ``holosoma-inference`` wheel (never installed; the
core's :func:`uniact_core.holosoma_assets.holosoma_wheel` finds or fetches it, and keeps what the
core itself reads from it: the G1 URDF and the dance the benchmark tracks)."""

from __future__ import annotations

from functools import lru_cache

from uniact_core.holosoma_assets import WBT_ONNX, holosoma_wheel, read_member

#: Velocity-command locomotion policy (``holosoma-loco``).
LOCO_ONNX = "holosoma_inference/models/loco/g1_29dof/ppo_g1_29dof.onnx"

__all__ = ["LOCO_ONNX", "WBT_ONNX", "loco_policy", "wbt_policy"]


@lru_cache(maxsize=1)
def wbt_policy() -> bytes:
    """The BeyondMimic-style whole-body tracker ``ppo_g1_29dof_dancing.onnx`` (``holosoma-wbt``)."""
    return read_member(holosoma_wheel(), WBT_ONNX)


def loco_policy() -> bytes:
    """The velocity-command walking policy ``ppo_g1_29dof.onnx`` (``holosoma-loco``)."""
    return read_member(holosoma_wheel(), LOCO_ONNX)
