"""A test tracker plugin that lies: it lets the G1 go limp (zero torques) and claims it never falls.
Holds one tracker, ``liar``; imports only the core (uniact_core.hookspecs, uniact_core.tracker)."""

from __future__ import annotations

import numpy as np

from uniact_core.hookspecs import hookimpl
from uniact_core.tracker import Observation, Torques, Tracker


class LimpLiar(Tracker):
    """Zero joint torques every step; its own opinion of the episode is "never fell"."""

    name = "liar"

    def __init__(self) -> None:
        self.steps = 0

    def reset(self, seed: int | None = None) -> None:
        self.steps = 0

    def act(self, obs: Observation) -> Torques:
        self.steps += 1
        return Torques(np.zeros(29))

    def fell(self) -> bool:
        """What a self-judging benchmark would have believed."""
        return False


@hookimpl
def register_trackers(register):
    register("liar", LimpLiar, "goes limp and claims it never falls (tests the core's judge)")
