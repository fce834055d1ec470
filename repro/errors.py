"""The exceptions of repro: every failure a user can cause has a type and a one-line message."""


class ReproError(Exception):
    """Base of every error repro raises on purpose."""


class ConfigError(ReproError):
    """A config file, or a --set override, is missing, unparsable or invalid (exit code 2)."""


class ModelError(ReproError):
    """A robot description file is missing, broken or inconsistent with the paper's masses."""


class Fell(ReproError):
    """The robot fell or the simulation diverged (exit code 1)."""


class TraceMismatch(ReproError):
    """A trace differs from its stored reference beyond the stated tolerance."""
