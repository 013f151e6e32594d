"""Body-part composition (supplement "Compositional cross-modal control").

Upper body from clip A (e.g. a text-conditioned gesture), lower body — pelvis and legs — from
clip B (e.g. trajectory-conditioned walking). The partition is ``g1().lower_body``.
"""

from __future__ import annotations

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def compose_body_parts(upper: MotionClip, lower: MotionClip, blend_seconds: float = 0.3) -> MotionClip:
    """Upper-body joints of ``upper`` over the lower body (and root) of ``lower``.

    The result lasts as long as ``lower``. Where ``upper`` is shorter, its upper body eases back
    to the default stance over ``blend_seconds`` instead of jumping.
    """
    if blend_seconds < 0:
        raise UniactInputError("blend_seconds must be ≥ 0")
    upper = upper.resample(lower.fps)
    spec = g1()
    out = lower.dof_pos.copy()
    n = lower.num_frames
    upper_part = np.tile(spec.default_pos.astype(np.float32), (n, 1))
    m = min(n, upper.num_frames)
    upper_part[:m] = upper.dof_pos[:m]
    blend = round(blend_seconds * lower.fps)
    if m < n and blend > 0:
        weight = 0.5 - 0.5 * np.cos(np.linspace(0.0, np.pi, min(blend, n - m) + 1)[1:])
        last = upper.dof_pos[m - 1]
        span = slice(m, m + len(weight))
        upper_part[span] = (1 - weight[:, None]) * last + weight[:, None] * spec.default_pos
    out[:, ~spec.lower_body] = upper_part[:, ~spec.lower_body]
    meta = {"composed": {"upper": upper.meta.get("id"), "lower": lower.meta.get("id")}}
    return MotionClip(out, lower.fps, root_pos=lower.root_pos, root_quat=lower.root_quat, meta=meta)
