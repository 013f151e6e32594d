"""Hook specifications: the complete reference for plugin authors.

A plugin is a module (or object) with functions decorated by :data:`hookimpl`, exposed
through an entry point in the ``uniact`` group of its distribution::

    [project.entry-points.uniact]
    gesture = "uniact_gesture"

Every hook receives ``register``, a callable bound to your plugin. You register objects; you
never choose global token ids: the vocabulary allocator places every codebook, in a
deterministic order, when the unified vocabulary is built.
"""

from __future__ import annotations

import pluggy

hookspec = pluggy.HookspecMarker("uniact")
hookimpl = pluggy.HookimplMarker("uniact")


@hookspec
def register_modalities(register):
    """Register modality tokenizers.

    Call ``register(tokenizer)`` once per modality with an instance of
    :class:`uniact_core.tokenizer.ModalityTokenizer` (or :class:`~uniact_core.tokenizer.TextTokenizer`
    for a text vocabulary). Construction must not load weights: load them on first ``encode``.
    The tokenizer's ``name`` must be unique across all plugins (on a clash the plugin whose entry
    point sorts later is disabled and listed in ``uniact plugins``); its ``codebook_size`` decides
    how many ids the allocator reserves, and its ``order`` where they go (lower first, then by
    name). A condition's ``instruction()`` makes it an option of ``uniact generate`` and
    ``uniact client`` and a field of the streaming message, read with its ``load`` /
    ``from_message`` (docs/plugins/hooks.md).
    """


@hookspec
def register_trackers(register):
    """Register motion trackers.

    Call ``register(name, factory, description="", roles=(), paper_table2=None)`` once per
    tracker: ``factory(**options)`` returns a :class:`uniact_core.tracker.Tracker`, a controller
    (observation → PD targets or torques); the core's judge (:class:`uniact_core.sim.Judge`) steps
    the G1 and decides falls. ``roles`` declare what the core may pick it for when no tracker is
    named (:data:`uniact_core.plugins.TRACKER_ROLES`: ``default``, ``stream``, ``baseline``,
    ``bench``); the core never picks a tracker by its name. ``paper_table2``: the paper's Table 2
    rows of this tracker, if it reports any. Register only trackers that can run with what your
    distribution installs; the name must be unique across all plugins.
    """


@hookspec
def register_verifiers(register):
    """Register verifiers: how well a decoded motion window honours a condition.

    Call ``register(verifier)`` once per modality with an instance of
    :class:`uniact_core.verifier.Verifier`; its ``modality`` names the condition modality it
    scores (usually one your plugin registers). ``verifier.score(condition, motion, t0, t1)`` gets
    the condition as the modality's ``encode`` takes it and the motion decoded so far (frame 0 at
    the condition's time 0), and returns a float in ``[0, 1]``, higher is better, for the window
    ``[t0, t1)`` s. The core looks verifiers up by modality (``registry.verifier(name)``), never by
    name of a plugin; at most one verifier per modality across all plugins (on a clash the plugin
    whose entry point sorts later is disabled, as for modalities). Construction must not load
    weights: load them on first ``score``.
    """


@hookspec
def register_commands(app):
    """Add commands to the ``uniact`` command line.

    ``app`` is the root :class:`typer.Typer`. Add a sub-application with
    ``app.add_typer(sub, name="...")`` or a command with ``@app.command()``. Called once, from
    ``main()``, after all plugins are loaded; never at import time.
    """
