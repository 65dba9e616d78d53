"""The project's error types: one base class, so callers can catch them all.

Every error that comes from bad input is a :class:`DpplaError`; those about
arguments also derive from :class:`ValueError`, so ``except ValueError`` works too.
"""


class DpplaError(Exception):
    """Base class of every error raised by dppla-bench on bad input."""


class InputError(DpplaError, ValueError):
    """An array or an argument cannot be used (shape, values, budget, name)."""


class RecordingError(DpplaError, ValueError):
    """A recording cannot be read or used: the message names the file."""


class GapError(RecordingError):
    """A channel has a gap longer than allowed: the message names file, channel, frames."""
