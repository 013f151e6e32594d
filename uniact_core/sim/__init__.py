"""The judge: the G1 in MuJoCo (PD at 200 Hz, 50 Hz control, randomization), the fall rule,
observation terms and tracking metrics. Imports the core only (never a plugin).

* :mod:`.g1` — :class:`G1Sim`, :class:`SimConfig`, :class:`RandomizationConfig`, :class:`RobotView`
* :mod:`.fall` — the fall rule, one small function per term
* :mod:`.judge` — :class:`Judge`: steps a :class:`~uniact_core.tracker.Tracker` and judges it
* :mod:`.observations` — observation terms a tracker may build its policy input from
* :mod:`.metrics` — joint error, MPJPE, velocity errors of a tracked run
* :mod:`.references` — the holosoma dance (the benchmark's unseen motion)
* :mod:`.commands` — ``uniact track``
"""

from uniact_core.sim.fall import FallConfig
from uniact_core.sim.g1 import G1Sim, RandomizationConfig, RobotView, SimConfig
from uniact_core.sim.judge import Judge, track

__all__ = ["FallConfig", "G1Sim", "Judge", "RandomizationConfig", "RobotView", "SimConfig", "track"]
