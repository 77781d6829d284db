"""Errors raised for bad input: each names the offending field, its value and the rule it broke."""

from __future__ import annotations

from typing import Any


class ScenarioError(ValueError):
    """A scenario file (or dictionary) broke a validation rule.

    Attributes
    ----------
    key:
        Dotted path of the offending field, e.g. ``"buildings[2].footprint_m"``.
    value:
        The value found there (as read from the file).
    rule:
        The rule it broke, in words.
    source:
        Where the scenario came from (a path, or ``"<dict>"``).
    """

    def __init__(self, key: str, value: Any, rule: str, source: str = "<dict>") -> None:
        self.key = key
        self.value = value
        self.rule = rule
        self.source = source
        super().__init__(f"{source}: {key} = {_short(value)}: {rule}")


class WindowFileError(ValueError):
    """A window file is missing, unreadable or malformed (names the file and the field)."""


class WindowFieldError(WindowFileError):
    """A field of a window file broke a validation rule (the same rules as a scenario's).

    Attributes are those of :class:`ScenarioError`.
    """

    def __init__(self, key: str, value: Any, rule: str, source: str = "<dict>") -> None:
        self.key = key
        self.value = value
        self.rule = rule
        self.source = source
        super().__init__(f"{source}: {key} = {_short(value)}: {rule}")


def _short(value: Any, limit: int = 120) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class SolverMissingError(RuntimeError):
    """A solver is not installed; the message says how to install it."""
