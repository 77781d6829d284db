"""Errors raised for bad input: each names the offending field, its value and the rule it broke."""

from __future__ import annotations

from typing import Any


class FieldError(ValueError):
    """A field of some input broke a validation rule.

    Attributes
    ----------
    key:
        Dotted path of the offending field, e.g. ``"buildings[2].footprint_m"``.
    value:
        The value found there (as read from the file).
    rule:
        The rule it broke, in words.
    source:
        Where the input came from (a path, or ``"<dict>"``).
    """

    def __init__(self, key: str, value: Any, rule: str, source: str = "<dict>") -> None:
        self.key = key
        self.value = value
        self.rule = rule
        self.source = source
        super().__init__(f"{source}: {key} = {_short(value)}: {rule}")


class ScenarioError(FieldError):
    """A scenario file (or dictionary) broke a validation rule (attributes: :class:`FieldError`)."""


class WindowFileError(ValueError):
    """A window file is missing, unreadable or malformed (names the file and the field)."""


class WindowFieldError(FieldError, WindowFileError):
    """A field of a window file broke a validation rule, the same rules as a scenario's
    (attributes: :class:`FieldError`)."""


def _short(value: Any, limit: int = 120) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class SolverMissingError(RuntimeError):
    """A solver is not installed; the message says how to install it."""
