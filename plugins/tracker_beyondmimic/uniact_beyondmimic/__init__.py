"""UniAct trackers (controllers the core's judge steps in MuJoCo): PD baseline, holosoma's BeyondMimic-style
tracker, holosoma's velocity-command walking policy, UniAct's distilled 151-D student, and its DAgger training. Imports the core only. See docs/TRACKERS.md."""

from uniact_core.hookspecs import hookimpl

__all__ = ["register_commands", "register_trackers"]


def _pd(**options):
    from uniact_beyondmimic.trackers import PDTracker

    options.pop("policy", None)
    return PDTracker(**options)


def _wbt(**options):
    from uniact_beyondmimic.trackers import HolosomaWBTTracker

    return HolosomaWBTTracker(**options)


def _loco(**options):
    from uniact_beyondmimic.loco import HolosomaLocoTracker

    return HolosomaLocoTracker(**options)


def _student(**options):
    from uniact_beyondmimic.trackers import BeyondMimicTracker

    return BeyondMimicTracker(**options)


@hookimpl
def register_trackers(register):
    from uniact_beyondmimic.paper import PAPER_TABLE2

    # roles (uniact_core.plugins.TRACKER_ROLES): what the core picks each for when none is named
    register("pd", _pd, "reference joints straight to PD targets (baseline)", roles=("baseline", "bench"))
    register("holosoma-wbt", _wbt, "holosoma pretrained whole-body tracker (ONNX, 154-D obs, Apache-2.0)",
             roles=("default", "bench"))
    register("holosoma-loco", _loco, "holosoma pretrained velocity-command walking (ONNX, 100-D obs): legs walk the reference's root velocity, arms from the reference",
             roles=("bench",))
    register("beyondmimic", _student, "UniAct tracker, 151-D obs without global orientation (distilled student)",
             roles=("stream", "bench"), paper_table2=PAPER_TABLE2)


@hookimpl
def register_commands(app):
    from uniact_beyondmimic.cli import register

    register(app)
