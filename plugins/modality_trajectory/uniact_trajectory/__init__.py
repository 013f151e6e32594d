"""UniAct trajectory modality (paper §3.2): root paths, waypoint files, heading-change binning at 5 FPS,
and ``uniact data trajectory-pairs`` (real walking as trajectory clips). Imports the core only, never another plugin."""

from uniact_core.hookspecs import hookimpl
from uniact_trajectory.tokenizer import Trajectory, TrajectoryStreamEncoder, TrajectoryTokenizer

__all__ = ["Trajectory", "TrajectoryStreamEncoder", "TrajectoryTokenizer"]


@hookimpl
def register_modalities(register):
    register(TrajectoryTokenizer())


@hookimpl
def register_verifiers(register):
    from uniact_trajectory.verifier import TrajectoryVerifier

    register(TrajectoryVerifier())


@hookimpl
def register_commands(app):
    from uniact_core.cli import group
    from uniact_trajectory.commands import data_trajectory_pairs_command

    group(app, "data").command("trajectory-pairs")(data_trajectory_pairs_command)
