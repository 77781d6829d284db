"""Typed, key-naming reading of nested input (scenario TOML, window JSON).

Each reader raises the error class it is given (:class:`~minlp_track.core.errors.ScenarioError` by
default) with the dotted key of the offending field, the value found and the rule it broke, and
rejects unknown keys, so a misspelt key or a wrong unit suffix is never silently ignored.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

from .errors import ScenarioError

Point = tuple[float, float]
ErrorFactory = Callable[[str, Any, str, str], Exception]

#: Integers (steps, counts) are at most this unless a field says less: beyond 2**53 they are no
#: longer exact as the floats the models compute with.
INTEGER_MAX = 2**53


class Table:
    """Typed access to one table (a TOML table, a JSON object); remembers which keys were read
    to reject unknown ones; every failure is ``error(key, value, rule, source)``."""

    def __init__(self, data: Any, path: str, source: str, error: ErrorFactory = ScenarioError) -> None:
        if not isinstance(data, Mapping):
            raise error(path or "<top>", data, "must be a table (an object of named fields)", source)
        self.data = data
        self.path = path
        self.source = source
        self.error = error
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def fail(self, name: str, value: Any, rule: str) -> Exception:
        return self.error(self.key(name), value, rule, self.source)

    def raw(self, name: str, default: Any = ..., required: bool = True) -> Any:
        self.used.add(name)
        if name not in self.data:
            if default is not ...:
                return default
            if required:
                raise self.fail(name, None, "is required but missing")
            return None
        return self.data[name]

    def number(self, name: str, check: Callable[[float], bool] | None = None, rule: str = "",
               default: Any = ...) -> float:
        value = self.raw(name, default)
        if value is None and default is None:
            return None  # type: ignore[return-value]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(name, value, "must be a number")
        if not finite_number(value):
            raise self.fail(name, value, "must be finite")
        if check is not None and not check(float(value)):
            raise self.fail(name, value, rule)
        return float(value)

    def integer(self, name: str, minimum: int, default: Any = ..., maximum: int = INTEGER_MAX,
                why: str = "") -> int:
        """An integer in ``[minimum, maximum]``: a float (``1e18``, ``5.0``), a boolean or a
        string is refused, as is a value beyond ``maximum`` (by default :data:`INTEGER_MAX`; the
        refusal says ``why`` in brackets, if given)."""
        value = self.raw(name, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(name, value, "must be an integer")
        if value < minimum:
            raise self.fail(name, value, f"must be >= {minimum}")
        if value > maximum:
            raise self.fail(name, value, f"must be <= {maximum}" + (f" ({why})" if why else ""))
        return int(value)

    def string(self, name: str, choices: tuple[str, ...] | None = None, default: Any = ...) -> str:
        value = self.raw(name, default)
        if not isinstance(value, str):
            raise self.fail(name, value, "must be a string")
        if choices is not None and value not in choices:
            raise self.fail(name, value, f"must be one of {', '.join(choices)}")
        return value

    def name(self, name: str = "name") -> str:
        """A name (of a UAV, a target, a building): see :func:`name_problem`."""
        value = self.string(name)
        problem = name_problem(value)
        if problem is not None:
            raise self.fail(name, value, problem)
        return value

    def boolean(self, name: str, default: Any = ...) -> bool:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise self.fail(name, value, "must be true or false")
        return value

    def point(self, name: str, default: Any = ...) -> Point:
        value = self.raw(name, default)
        if value is None and default is None:
            return None  # type: ignore[return-value]
        return as_point(value, lambda rule: self.fail(name, value, rule))

    def points(self, name: str, minimum: int) -> tuple[Point, ...]:
        value = self.raw(name)
        if not isinstance(value, list) or len(value) < minimum:
            raise self.fail(name, value, f"must be a list of at least {minimum} [x, y] points")
        out = []
        for i, p in enumerate(value):
            def fail(rule: str, i: int = i, p: Any = p) -> Exception:
                return self.fail(f"{name}[{i}]", p, rule)

            out.append(as_point(p, fail))
        return tuple(out)

    def rectangle(self, name: str, default: Any = ...) -> tuple[Point, Point] | None:
        """``[[x_min, y_min], [x_max, y_max]]`` (m), a non-empty rectangle (None where the field is
        absent or null and ``default`` is None)."""
        raw = self.raw(name, default)
        if raw is None and default is None:
            return None
        if not isinstance(raw, list) or len(raw) != 2:
            raise self.fail(name, raw, "must be [[x_min, y_min], [x_max, y_max]]")
        lo = as_point(raw[0], lambda r: self.fail(name, raw, r))
        hi = as_point(raw[1], lambda r: self.fail(name, raw, r))
        if not (lo[0] < hi[0] and lo[1] < hi[1]):
            raise self.fail(name, raw, "x_min < x_max and y_min < y_max are required")
        return (lo, hi)

    def table(self, name: str) -> Table:
        return Table(self.raw(name), self.key(name), self.source, self.error)

    def tables(self, name: str, minimum: int) -> list[Table]:
        value = self.raw(name)
        if not isinstance(value, list) or len(value) < minimum:
            raise self.fail(name, value, f"must be an array of at least {minimum} tables")
        return [Table(v, f"{self.key(name)}[{i}]", self.source, self.error) for i, v in enumerate(value)]

    def done(self) -> None:
        unknown = sorted(set(self.data) - self.used)
        if unknown:
            raise self.fail(unknown[0], self.data[unknown[0]],
                            "unknown key (check spelling and units suffix)")


def as_point(value: Any, fail: Callable[[str], Exception]) -> Point:
    if (not isinstance(value, list) or len(value) != 2
            or any(isinstance(c, bool) or not isinstance(c, (int, float)) for c in value)):
        raise fail("must be a point [x, y] of two numbers in metres")
    if not all(finite_number(c) for c in value):
        raise fail("must be finite")
    if any(abs(float(c)) > COORDINATE_MAX_M for c in value):
        raise fail(f"must lie within +-{COORDINATE_MAX_M:g} m of the origin")
    return (float(value[0]), float(value[1]))


#: Names are printed in one-line messages, tables, plot legends and NetCDF labels.
NAME_LENGTH_MAX = 64


def name_problem(name: str) -> str | None:
    """What makes ``name`` unusable as the name of a UAV, a target or a building, or None: it
    must be non-empty, printable (no newline or other control character), without leading or
    trailing blanks, and at most :data:`NAME_LENGTH_MAX` characters."""
    if not name.strip():
        return "must not be empty or blank"
    if name != name.strip():
        return "must not begin or end with blanks"
    if not name.isprintable():
        return "must be printable (no newline, tab or other control character)"
    if len(name) > NAME_LENGTH_MAX:
        return f"must be at most {NAME_LENGTH_MAX} characters"
    return None


def finite_number(value: int | float) -> bool:
    """Finite, and representable as a float (a 400-digit integer is neither)."""
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


#: Every coordinate (m) of a point lies within this distance of the origin: beyond it the
#: squared distances the models form lose their digits.
COORDINATE_MAX_M = 1e7
#: A point this close to a building's wall or roof (m) is on it: a UAV or target there is
#: neither inside nor outside in floating point (its line-of-sight and inside tests answer by
#: rounding), so inputs that put one there are refused like one inside.
TOUCH_M = 1e-6


def between(lo: float, hi: float, unit: str, lo_open: bool = False) -> tuple[Callable[[float], bool], str]:
    """A ``(check, rule)`` pair for a physical range: ``lo <= x <= hi`` (``lo < x`` if ``lo_open``).

    Upper ends exist because the arithmetic does not: a 1e300 process noise, a 1e-300 importance
    σ or a 1e308 s step overflow the Kalman recursion or γ into NaN, which would be reported as
    numbers. Each range is far beyond any physical use.
    """
    low = "(" if lo_open else "["
    return ((lambda x: lo < x <= hi) if lo_open else (lambda x: lo <= x <= hi),
            f"must be in {low}{lo:g}, {hi:g}] {unit}")


#: The ranges of the physical quantities (the same for scenarios and windows).
#: A step below a millisecond is no step of a UAV's plan: at 1e-300 s the objective fell to a
#: subnormal 1e-302 and the process noise q dt^3 / 3 to zero.
DT_S = between(1e-3, 3600.0, "s")
SPEED_MPS = between(0.0, 1e3, "m/s")
SPEED_MAX_MPS = between(0.0, 1e3, "m/s", lo_open=True)
LENGTH_M = between(0.0, 1e7, "m", lo_open=True)
HEIGHT_M = between(0.0, 1e4, "m", lo_open=True)
MARGIN_M = between(0.0, 100.0, "m")
SEPARATION_M = between(0.0, 1e4, "m")
SIGMA_M = between(1e-2, 1e7, "m")
PROCESS_NOISE = between(1e-9, 1e6, "m^2/s^3")
VELOCITY_STD_MPS = between(1e-3, 1e4, "m/s")
HEADING_DEG = between(-3600.0, 3600.0, "degrees")
HEADING_RAD = between(-1e4, 1e4, "rad")

