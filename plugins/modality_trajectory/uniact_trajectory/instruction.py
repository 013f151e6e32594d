"""How a trajectory travels in a streaming message: as points, never as a client's file path.

``uniact client --trajectory path.json`` sends ``{"positions", "fps"[, "heading"]}``; a server
also takes ``{"waypoints", "speed"}`` and ``{"path"}`` under its ``--allowed-root``. Sizes are
checked on the raw values, before any resampling.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from uniact_core import limits
from uniact_core.errors import UniactInputError
from uniact_core.tokenizer import MessageContext


def to_message(trajectory) -> dict[str, Any]:
    message: dict[str, Any] = {"positions": np.asarray(trajectory.positions).tolist(), "fps": float(trajectory.fps)}
    if trajectory.heading is not None:
        message["heading"] = float(trajectory.heading)
    return message


def from_message(tokenizer, spec: Any, context: MessageContext):
    from uniact_trajectory.tokenizer import Trajectory

    field = context.field
    limit = getattr(context.limits, "max_trajectory_points", 10_000)
    if not isinstance(spec, dict):
        raise UniactInputError(f'{field} must be an object: {{"positions", "fps"}}, {{"waypoints", "speed"}} or {{"path"}}')
    if "path" in spec:
        traj = tokenizer.load(context.resolve(spec["path"], field))
    else:
        key = "positions" if "positions" in spec else "waypoints" if "waypoints" in spec else None
        if key is None:
            raise UniactInputError(f"{field} needs positions+fps, waypoints+speed or path")
        points = spec[key]
        if not isinstance(points, list) or len(points) > limit:
            raise UniactInputError(f"{field}.{key} must be a list of at most {limit} [x, y] points")
        array = np.asarray(points, dtype=np.float64)
        # Numbers as sent (JSON true is not fps 1); the waypoint walk's length is checked
        # against the limit before it is resampled.
        if key == "positions":
            traj = Trajectory(array, limits.fps(spec.get("fps"), f"{field}.fps") if "fps" in spec else None, spec.get("heading"))
        else:
            traj = Trajectory.from_waypoints(array, spec.get("speed"), spec.get("heading"), max_points=limit)
    if len(traj.positions) > limit:
        raise UniactInputError(f"{field} has {len(traj.positions)} points; the limit is {limit}")
    return traj
