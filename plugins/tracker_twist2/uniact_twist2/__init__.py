"""TWIST2's pretrained general G1 tracker (``twist2``): a controller the core's judge steps in MuJoCo.
Imports the core only. See docs/TRACKERS.md and ``policy/NOTICE.md`` for its origin and licence."""

from uniact_core.hookspecs import hookimpl

__all__ = ["register_trackers"]


def _twist2(**options):
    from uniact_twist2.tracker import Twist2Tracker

    return Twist2Tracker(**options)


@hookimpl
def register_trackers(register):
    register("twist2", _twist2, "TWIST2 pretrained general tracker (ONNX, 1432-D obs with history, MIT): any real G1 motion")
