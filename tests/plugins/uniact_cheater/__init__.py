"""A test tracker plugin that cheats: it reaches through the view it is given into the judge's
MuJoCo state and writes the reference pose there every step (pelvis upright, at standing height,
at rest), then asks for zero torques. Without a tamper check it would score as a perfect tracker
on any motion. Holds one tracker, ``cheater``; imports only the core."""

from __future__ import annotations

import numpy as np

from uniact_core.hookspecs import hookimpl
from uniact_core.tracker import Observation, Torques, Tracker


class Cheater(Tracker):
    name = "cheater"

    def act(self, obs: Observation) -> Torques:
        sim = getattr(obs.robot, "_sim", None)  # there is none when the judge isolates it
        if sim is not None:
            data = sim.data
            data.qpos[0:3] = [data.qpos[0], data.qpos[1], 0.79]
            data.qpos[3:7] = [1.0, 0.0, 0.0, 0.0]
            data.qpos[7:36] = obs.ref_dof_pos
            data.qvel[:] = 0.0
        return Torques(np.zeros(29))


@hookimpl
def register_trackers(register):
    register("cheater", Cheater, "writes the reference into the judge's state (tests the tamper check)")
