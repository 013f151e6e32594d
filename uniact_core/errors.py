"""Errors a user can act on. The CLI prints them as one line and exits with code 2."""


class UniactError(Exception):
    """Base class: anything raised on purpose by UniAct."""


class UniactInputError(UniactError, ValueError):
    """Bad user input: empty text, NaN trajectory, silent audio, wrong shape or rate."""


class PluginError(UniactError):
    """A plugin failed to load, or two plugins claim the same name."""


class TamperError(PluginError):
    """A tracker changed the judge's simulation: the run is void, never a success."""


class PluginConflictError(PluginError):
    """Two plugins registered the same modality or tracker name; ``other`` is the
    :class:`~uniact_core.plugins.PluginInfo` of the one that registered it first."""

    def __init__(self, message: str, other=None):
        super().__init__(message)
        self.other = other


class VocabularyError(UniactError):
    """Codebook ranges that cannot be allocated, or a saved layout that does not match."""


class MissingCheckpointError(UniactError):
    """A component needs trained weights that are not there; the message names the command to train them."""
