"""The fall rule: one termination for every tracker, checked by the judge after every control
step (terms as small functions, mjlab style; see docs/TRACKERS.md).

1. **Torso tilt**: ``|g_z(robot torso) − g_z(reference torso)| > gravity_z_threshold`` (0.8),
   where ``g_z`` is the z component of world gravity in the ``torso_link`` frame (BeyondMimic's
   anchor-orientation termination). The reference torso comes from FK with an upright pelvis (or,
   when the reference has a root, its root orientation) and the lowest sole on the floor, so a
   deep squat (torso 0.45 m, pelvis pitched by the waist) or a box lift (pelvis pitched ~40°) is
   compared with itself, not with "standing", and is no fall.
2. **Floor contact**: a body touches the floor that the reference does not put near it. The
   feet are always allowed; any other body only while the reference has that body's origin
   below ``allowed_contact_height`` (0.15 m) — e.g. hands on the floor, kneeling.

There is deliberately no "pelvis below X m" rule: the holosoma dance squats to a 0.454 m torso.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from uniact_core.rotations import gravity_in_frame

if TYPE_CHECKING:
    from uniact_core.sim.g1 import G1Sim


@dataclass
class FallConfig:
    gravity_z_threshold: float = 0.8  # BeyondMimic anchor orientation termination
    allowed_contact_height: float = 0.15  # m, reference body origin height that allows contact
    check_contacts: bool = True


def torso_tilt(sim: G1Sim, frame: dict, config: FallConfig) -> str | None:
    g_robot = gravity_in_frame(sim.torso_quat())[2]
    g_ref = gravity_in_frame(frame["torso_quat"])[2]
    if abs(g_robot - g_ref) > config.gravity_z_threshold:
        return f"torso tilt: gravity z {g_robot:+.2f} vs reference {g_ref:+.2f}"
    return None


def floor_contact(sim: G1Sim, frame: dict, config: FallConfig) -> str | None:
    if not config.check_contacts:
        return None
    allowed = set(sim.feet)
    allowed.update(sim.body_of_k[np.asarray(frame["body_z"]) < config.allowed_contact_height].tolist())
    for body in sim.floor_contacts():
        if body not in allowed:
            return f"floor contact: {sim.model.body(body).name}"
    return None


#: The terms, in the order they are checked (the first that fires is the reason).
TERMS = (torso_tilt, floor_contact)


def fall_reason(sim: G1Sim, ref_dof_pos: np.ndarray, config: FallConfig | None = None,
                ref_root_quat: np.ndarray | None = None) -> str | None:  # fmt: skip
    """Why the robot in ``sim`` has fallen while tracking ``ref_dof_pos``, or ``None``. With the
    reference's root orientation the reference frame is oriented by it instead of upright."""
    config = config or FallConfig()
    frame = sim.reference_frame(ref_dof_pos, ref_root_quat)
    for term in TERMS:
        reason = term(sim, frame, config)
        if reason is not None:
            return reason
    return None
