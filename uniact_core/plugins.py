"""Finding plugins, calling their hooks, and remembering who registered what.

Built-in and third-party plugins load the same way: through entry points of group ``uniact``.
Loading happens once, on first use of :func:`get_registry`.

Environment:
  ``UNIACT_LOAD_PLUGINS=a,b``        load only these (entry-point or distribution names); empty = none
  ``UNIACT_DISABLE_PLUGIN_AUTOLOAD`` load no entry points at all (tests register plugins by hand)
"""

from __future__ import annotations

import inspect
import os
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from typing import TYPE_CHECKING, Any

import pluggy

from uniact_core import hookspecs
from uniact_core.errors import PluginConflictError, PluginError, UniactError, UniactInputError
from uniact_core.target import MotionTarget
from uniact_core.tokenizer import ModalityTokenizer
from uniact_core.tracker import Tracker
from uniact_core.verifier import Verifier

if TYPE_CHECKING:
    from uniact_core.sim.judge import Judge

ENTRY_POINT_GROUP = "uniact"


@dataclass(frozen=True)
class PluginInfo:
    name: str  # pluggy registration name (the entry-point name)
    distribution: str | None
    version: str | None


@dataclass(frozen=True)
class ModalityEntry:
    tokenizer: ModalityTokenizer
    plugin: PluginInfo


#: What a tracker may be registered as (``register(name, factory, description, roles=(...))``); the
#: core picks trackers by these, never by name.
TRACKER_ROLES = {
    "default": "`uniact track` without --tracker",
    "stream": "the tracker streamed motion goes to unless one is named: the viewer's tracked mode, `bench latency`",
    "baseline": "the tracker `bench latency` falls back to when no stream tracker loads (it needs nothing to run)",
    "bench": "one of the trackers `uniact bench trackers` compares without --trackers",
}


@dataclass(frozen=True)
class TrackerEntry:
    name: str
    factory: Callable[..., Tracker]
    description: str
    plugin: PluginInfo
    #: Roles it is registered with (:data:`TRACKER_ROLES`).
    roles: tuple[str, ...] = ()
    #: The paper's Table 2 rows of this tracker, by our route: ``{route: (row as printed, (MPJPE,
    #: velocity error, success %) for each of low quality, unseen, reconstruction)}``; shown beside
    #: ours by ``uniact eval report``. ``None``: the paper reports no rows of it.
    paper_table2: dict[str, tuple[str, tuple[float, ...]]] | None = None


@dataclass(frozen=True)
class VerifierEntry:
    verifier: Verifier
    plugin: PluginInfo


@dataclass(frozen=True)
class PluginFailure:
    name: str
    distribution: str | None
    error: str
    #: For a name clash: the distribution (or plugin) that kept the name; this one was disabled.
    conflicts_with: str | None = None


@dataclass
class Registry:
    """Everything the loaded plugins registered, with the plugin that registered it."""

    manager: pluggy.PluginManager
    plugins: dict[str, PluginInfo] = field(default_factory=dict)
    modalities: dict[str, ModalityEntry] = field(default_factory=dict)
    trackers: dict[str, TrackerEntry] = field(default_factory=dict)
    verifiers: dict[str, VerifierEntry] = field(default_factory=dict)  # by the modality they score
    failures: list[PluginFailure] = field(default_factory=list)
    hooks_of: dict[str, list[str]] = field(default_factory=dict)

    # -- registration ------------------------------------------------------------------------
    def add_plugin(self, plugin: Any, name: str, distribution: str | None = None, version: str | None = None) -> None:
        """Register a plugin object and collect what its hooks register.

        Used for entry points and, in tests, for plugins defined in place.
        """
        if name in self.plugins:
            raise PluginError(f"a plugin named {name!r} is already loaded")
        info = PluginInfo(name, distribution, version)
        self.manager.register(plugin, name=name)
        self.plugins[name] = info
        self.hooks_of[name] = sorted(
            impl_hook for impl_hook in _HOOK_NAMES if self._impl_of(impl_hook, name) is not None
        )
        try:
            self._collect(info)
        except Exception:
            self.remove_plugin(name)
            raise

    def remove_plugin(self, name: str) -> None:
        self.manager.unregister(name=name)
        self.plugins.pop(name, None)
        self.hooks_of.pop(name, None)
        self.modalities = {k: v for k, v in self.modalities.items() if v.plugin.name != name}
        self.trackers = {k: v for k, v in self.trackers.items() if v.plugin.name != name}
        self.verifiers = {k: v for k, v in self.verifiers.items() if v.plugin.name != name}

    def _impl_of(self, hook_name: str, plugin_name: str):
        for impl in getattr(self.manager.hook, hook_name).get_hookimpls():
            if impl.plugin_name == plugin_name:
                return impl
        return None

    def _collect(self, info: PluginInfo) -> None:
        def register_modality(tokenizer: ModalityTokenizer) -> None:
            if not isinstance(tokenizer, ModalityTokenizer):
                raise PluginError(f"plugin {_who(info)} registered {tokenizer!r}, which is not a ModalityTokenizer")
            size = tokenizer.codebook_size
            if not isinstance(size, int) or size <= 0:
                raise PluginError(f"plugin {_who(info)}: modality {tokenizer.name!r} has invalid codebook_size {size!r}")
            if tokenizer.name in self.modalities:
                other = self.modalities[tokenizer.name].plugin
                raise PluginConflictError(
                    f"modality {tokenizer.name!r} is registered by both {_who(other)} and {_who(info)}", other
                )
            self.modalities[tokenizer.name] = ModalityEntry(tokenizer, info)

        def register_tracker(name: str, factory: Callable[..., Tracker], description: str = "",
                             roles: tuple[str, ...] = (), paper_table2: dict | None = None) -> None:  # fmt: skip
            if isinstance(roles, str) or not all(isinstance(r, str) for r in roles):
                raise PluginError(f"plugin {_who(info)}: tracker {name!r}: roles must be a tuple of names, got {roles!r}")
            unknown = sorted(set(roles) - set(TRACKER_ROLES))
            if unknown:
                raise PluginError(f"plugin {_who(info)}: tracker {name!r} has unknown roles {unknown}; "
                                  f"known: {', '.join(TRACKER_ROLES)}")  # fmt: skip
            if name in self.trackers:
                other = self.trackers[name].plugin
                raise PluginConflictError(f"tracker {name!r} is registered by both {_who(other)} and {_who(info)}", other)
            self.trackers[name] = TrackerEntry(name, factory, description, info, tuple(roles), paper_table2)

        def register_verifier(verifier: Verifier) -> None:
            if not isinstance(verifier, Verifier):
                raise PluginError(f"plugin {_who(info)} registered {verifier!r}, which is not a uniact_core.verifier.Verifier")
            modality = getattr(verifier, "modality", None)
            if not isinstance(modality, str) or not modality:
                raise PluginError(f"plugin {_who(info)}: verifier {verifier!r} names no modality (set its `modality`)")
            if modality in self.verifiers:
                other = self.verifiers[modality].plugin
                raise PluginConflictError(
                    f"a verifier of modality {modality!r} is registered by both {_who(other)} and {_who(info)}", other
                )
            self.verifiers[modality] = VerifierEntry(verifier, info)

        hooks = (("register_modalities", register_modality), ("register_trackers", register_tracker),
                 ("register_verifiers", register_verifier))  # fmt: skip
        for hook_name, register in hooks:
            impl = self._impl_of(hook_name, info.name)
            if impl is not None:
                impl.function(register=register)

    # -- use ---------------------------------------------------------------------------------
    def modality(self, name: str) -> ModalityTokenizer:
        try:
            return self.modalities[name].tokenizer
        except KeyError:
            raise PluginError(f"unknown modality {name!r}; loaded: {', '.join(sorted(self.modalities)) or 'none'}") from None

    def text(self) -> ModalityTokenizer:
        """The text vocabulary (the one tokenizer with ``is_text``), whatever its name."""
        texts = [e.tokenizer for e in self.modalities.values() if e.tokenizer.is_text]
        if len(texts) != 1:
            raise PluginError(f"exactly one text vocabulary is needed, found {len(texts)}: {[t.name for t in texts]}")
        return texts[0]

    def target(self) -> MotionTarget:
        """The motion target (the one registered :class:`~uniact_core.target.MotionTarget`): what a
        new generator decodes into, the tokenizer of the FSQ route of ``bench trackers``."""
        targets = [e.tokenizer for e in self.modalities.values() if isinstance(e.tokenizer, MotionTarget)]
        if len(targets) != 1:
            found = ", ".join(t.name for t in targets) or "none"
            raise PluginError(f"exactly one motion target (a uniact_core.target.MotionTarget) is needed, found {found}")
        return targets[0]

    def categories(self) -> tuple[str, ...]:
        """The evaluation categories the modalities declare (``evaluation_category``), text first,
        then in codebook order."""
        tokenizers = sorted((e.tokenizer for e in self.modalities.values()), key=lambda t: (not t.is_text, t.order, t.name))
        return tuple(dict.fromkeys(t.evaluation_category for t in tokenizers if t.evaluation_category))

    def path_modality(self) -> ModalityTokenizer:
        """The condition modality whose inputs are root paths to walk (it implements ``target_path``):
        the files ``render --trajectory`` and ``track --render --trajectory`` draw on the floor."""
        found = sorted((e.tokenizer for e in self.modalities.values()
                        if type(e.tokenizer).target_path is not ModalityTokenizer.target_path), key=lambda t: (t.order, t.name))  # fmt: skip
        if not found:
            raise PluginError("no loaded modality gives a path to walk (none implements target_path)")
        return found[0]

    def trackers_with(self, role: str) -> list[str]:
        """The trackers registered with ``role`` (:data:`TRACKER_ROLES`), in load order."""
        if role not in TRACKER_ROLES:
            raise PluginError(f"unknown tracker role {role!r}; known: {', '.join(TRACKER_ROLES)}")
        return [name for name, entry in self.trackers.items() if role in entry.roles]

    def default_tracker(self, role: str = "default") -> str:
        """The name of the first tracker registered with ``role`` (plugins load in entry-point name order)."""
        names = self.trackers_with(role)
        if not names:
            raise PluginError(f"no loaded tracker has the role {role!r} ({TRACKER_ROLES[role]}); "
                              f"name one (loaded: {', '.join(sorted(self.trackers)) or 'none'})")  # fmt: skip
        return names[0]

    def verifier(self, modality: str) -> Verifier | None:
        """The verifier registered for conditions of ``modality``, or ``None`` when no plugin
        ships one (a search scores only the modalities that have one)."""
        entry = self.verifiers.get(modality)
        return None if entry is None else entry.verifier

    def tracker(self, name: str, sim_config: Any = None, isolate: bool = False, **options: Any) -> Judge:
        """The tracker ``name`` (``factory(**options)``) inside the core's judge: a
        :class:`uniact_core.sim.Judge` with its own G1 simulation (``sim_config``: a
        :class:`uniact_core.sim.SimConfig`, e.g. with randomization). ``isolate``: the controller
        runs in a process of its own and sees copies only (:mod:`uniact_core.sim.isolation`)."""
        try:
            entry = self.trackers[name]
        except KeyError:
            raise PluginError(f"unknown tracker {name!r}; loaded: {', '.join(sorted(self.trackers)) or 'none'}") from None
        try:
            signature = inspect.signature(entry.factory)
        except ValueError:  # no signature to check (a builtin): the call itself decides
            signature = None
        if signature is not None:  # an option the tracker does not take is the user's mistake: say which
            try:
                signature.bind(**options)
            except TypeError as exc:
                raise UniactInputError(f"tracker {name!r} does not take {', '.join(sorted(options))}: {exc}") from None
        if isolate:
            from uniact_core.sim.isolation import IsolatedTracker

            controller = IsolatedTracker(entry.factory, options, name)
        else:
            controller = entry.factory(**options)
        if not isinstance(controller, Tracker):
            raise PluginError(f"tracker {name!r} of {_who(entry.plugin)}: its factory returned {controller!r}, "
                              "not a uniact_core.tracker.Tracker")  # fmt: skip
        from uniact_core.sim.judge import Judge  # mujoco: only when a tracker is used

        return Judge(controller, sim_config)

    def register_commands(self, app: Any) -> None:
        """Let every plugin add its commands; one that raises is recorded in ``failures`` (its
        commands are missing) and the others' commands, and the core's, still work."""
        for impl in self.manager.hook.register_commands.get_hookimpls():
            try:
                impl.function(app=app)
            except Exception as exc:  # noqa: BLE001 - a plugin's broken command stays its own failure
                info = self.plugins.get(impl.plugin_name)
                self.failures.append(PluginFailure(impl.plugin_name, info.distribution if info else None,
                                                   f"its commands failed to load: {type(exc).__name__}: {exc}"))  # fmt: skip


_HOOK_NAMES = ("register_modalities", "register_trackers", "register_verifiers", "register_commands")


def _dist_of(info: PluginInfo | None) -> str | None:
    return None if info is None else info.distribution or info.name


def _who(info: PluginInfo) -> str:
    return f"{info.distribution or info.name} (plugin {info.name!r})" if info.distribution else f"plugin {info.name!r}"


def new_registry() -> Registry:
    manager = pluggy.PluginManager(ENTRY_POINT_GROUP)
    manager.add_hookspecs(hookspecs)
    return Registry(manager)


def _selected(entry_point: metadata.EntryPoint) -> bool:
    wanted = os.environ.get("UNIACT_LOAD_PLUGINS")
    if wanted is None:
        return True
    names = {part.strip() for part in wanted.split(",") if part.strip()}
    dist = entry_point.dist.name if entry_point.dist else None
    return entry_point.name in names or dist in names


def load_entry_points(registry: Registry) -> None:
    """Load every selected entry point; a failing plugin is recorded by name, the others still load.

    Entry points load in name order, so when two claim one modality or tracker name the later
    one is disabled — the same one on every machine — and recorded in ``failures`` with both
    distributions; nothing it registered stays behind."""
    if os.environ.get("UNIACT_DISABLE_PLUGIN_AUTOLOAD"):
        return
    entry_points = sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda ep: ep.name)
    for entry_point in entry_points:
        if not _selected(entry_point):
            continue
        dist = entry_point.dist
        dist_name, version = (dist.name, dist.version) if dist else (None, None)
        try:
            plugin = entry_point.load()
            registry.add_plugin(plugin, entry_point.name, dist_name, version)
        except PluginConflictError as exc:
            registry.failures.append(PluginFailure(entry_point.name, dist_name, str(exc), _dist_of(exc.other)))
        except UniactError as exc:
            registry.failures.append(PluginFailure(entry_point.name, dist_name, str(exc)))
        except Exception as exc:  # noqa: BLE001 - a broken third-party plugin must not hide the others
            registry.failures.append(PluginFailure(entry_point.name, dist_name, f"{type(exc).__name__}: {exc}"))


_registry: Registry | None = None
_lock = threading.Lock()


def get_registry() -> Registry:
    """The process-wide registry, loaded on first call."""
    global _registry
    with _lock:
        if _registry is None:
            registry = new_registry()
            load_entry_points(registry)
            _registry = registry
        return _registry


def reset_registry() -> None:
    """Forget loaded plugins (tests, or after installing a plugin in a running process)."""
    global _registry
    with _lock:
        _registry = None
