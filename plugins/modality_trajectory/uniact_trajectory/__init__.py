"""UniAct trajectory modality (paper §3.2): root paths, waypoint files, heading-change binning at 5 FPS.
Imports the core only, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_trajectory.tokenizer import Trajectory, TrajectoryStreamEncoder, TrajectoryTokenizer

__all__ = ["Trajectory", "TrajectoryStreamEncoder", "TrajectoryTokenizer"]


@hookimpl
def register_modalities(register):
    register(TrajectoryTokenizer())
