"""UA-Net-mini, the procedural benchmark: text→motion, music→dance and trajectory→walk synthesis and
``uniact data synth``. Imports the core only (dataset format, motion, robot, odometry), never a plugin.

* :mod:`.synth` — the builder: scales, one seeded random stream per modality
* :mod:`.text_motions` — 101 verbs as parametric joint-space primitives, with descriptions
* :mod:`.music_dance` — numpy-synthesized music in five genres, beat-locked dances
* :mod:`.trajectory_walks` — a joint-space gait expanded by motion matching along target paths
"""

from uniact_core.hookspecs import hookimpl

__all__ = ["register_commands"]


@hookimpl
def register_commands(app):
    from uniact_core.cli import group
    from uniact_ua_net_mini.commands import data_synth_command

    group(app, "data").command("synth")(data_synth_command)
