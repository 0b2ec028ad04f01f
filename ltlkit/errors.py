"""The exception hierarchy of ltlkit.

Every error that bad input can cause derives from :class:`LtlkitError`, so a
caller (or the command line) can catch one class.  Errors about text carry a
position.
"""

from __future__ import annotations

__all__ = [
    "LtlkitError",
    "ParseError",
    "HOAError",
    "TraceError",
    "ScenarioError",
    "GeometryError",
    "NoAcceptingRun",
    "BackendUnavailable",
    "OptionError",
    "LimitError",
    "FormulaLimitError",
    "HOALimitError",
    "TraceLimitError",
    "ArgumentTypeError",
    "UnknownKey",
    "PositionError",
]


class LtlkitError(Exception):
    """Base class of every ltlkit error."""


class ParseError(LtlkitError, ValueError):
    """A formula could not be parsed.

    Parameters
    ----------
    message : str
        What is wrong, without the position.
    text : str
        The text that was parsed.
    line, column : int
        1-based position of the problem.
    """

    def __init__(self, message: str, text: str, line: int, column: int):
        self.message = message
        self.text = text
        self.line = line
        self.column = column
        super().__init__(f"{self.one_line()}\n{self.snippet()}")

    def one_line(self) -> str:
        """The error on a single line: ``line L, column C: message``."""
        return f"line {self.line}, column {self.column}: {self.message}"

    def snippet(self) -> str:
        """The offending line with a caret under the problem."""
        lines = self.text.splitlines() or [""]
        src, col = lines[min(self.line, len(lines)) - 1], self.column
        if len(src) > 80:  # a window around the problem, not a megabyte of formula
            start = max(0, col - 40)
            src = ("..." if start else "") + src[start:start + 80] + ("..." if start + 80 < len(src) else "")
            col = col - start + (3 if start else 0)
        return f"  {src}\n  {' ' * (col - 1)}^"


class HOAError(LtlkitError, ValueError):
    """A HOA text is malformed or uses a feature ltlkit does not support.

    Parameters
    ----------
    message : str
        What is wrong, without the position.
    line : int or None
        1-based line of the problem in the HOA text (None when the problem is
        the file itself: missing, binary, not UTF-8).
    """

    def __init__(self, message: str, line: int | None = None):
        self.message = message
        self.line = line
        super().__init__(message if line is None else f"HOA line {line}: {message}")


class TraceError(LtlkitError, ValueError):
    """A trace, trajectory or lasso is malformed."""


class ScenarioError(LtlkitError, ValueError):
    """A scenario file is malformed; the message names the offending key."""


class GeometryError(ScenarioError):
    """A region, an obstacle or a list of points is invalid (regions usually come from scenarios)."""


class NoAcceptingRun(LtlkitError):
    """No run of the system satisfies the mission; the message says why."""


class BackendUnavailable(LtlkitError, ImportError):
    """An optional dependency is missing; the message says what to install."""


class OptionError(LtlkitError, ValueError):
    """An option has an unknown or invalid value."""


class ArgumentTypeError(LtlkitError, TypeError):
    """An argument has the wrong type (a formula given as a number, say)."""


class UnknownKey(LtlkitError, KeyError):
    """A key that is not known (a source identifier, say)."""


class PositionError(LtlkitError, IndexError):
    """A position outside a word or a trace."""


class LimitError(LtlkitError, ValueError):
    """An input exceeds a documented limit of :mod:`ltlkit.limits`.

    Raised before the large object is allocated.  The concrete classes are
    also the usual error of their input (:class:`FormulaLimitError` is a
    :class:`ParseError`, ...).

    Attributes
    ----------
    limit : str
        The name of the constant in :mod:`ltlkit.limits`, such as ``"MAX_FORMULA_DEPTH"``.
    maximum : int
        Its value.
    """

    limit: str
    maximum: int


class FormulaLimitError(ParseError, LimitError):
    """A formula is longer, deeper or larger than :mod:`ltlkit.limits` allows."""

    def __init__(self, message: str, text: str, line: int, column: int, *, limit: str, maximum: int):
        self.limit, self.maximum = limit, maximum
        super().__init__(message, text, line, column)


class HOALimitError(HOAError, LimitError):
    """A HOA automaton has more states, edges or propositions than :mod:`ltlkit.limits` allows."""

    def __init__(self, message: str, line: int | None = None, *, limit: str, maximum: int):
        self.limit, self.maximum = limit, maximum
        super().__init__(message, line)


class TraceLimitError(TraceError, LimitError):
    """A trace or trajectory is longer than :mod:`ltlkit.limits` allows."""

    def __init__(self, message: str, *, limit: str, maximum: int):
        self.limit, self.maximum = limit, maximum
        super().__init__(message)
