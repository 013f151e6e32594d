"""UniAct trajectory modality (paper §3.2): a root path as heading changes at 5 FPS."""

from uniact_core.hookspecs import hookimpl

from uniact_trajectory.tokenizer import Trajectory, TrajectoryStreamEncoder, TrajectoryTokenizer

__all__ = ["Trajectory", "TrajectoryTokenizer", "TrajectoryStreamEncoder"]


@hookimpl
def register_modalities(register):
    register(TrajectoryTokenizer())
