"""Checks of scene parameters where a scene reads them: type, finiteness and a sane range.

Every check raises :class:`~pysph_f.errors.CaseError` naming the parameter, so that a
scene built from Python fails the way a case file does. The ranges are wide (a
micrometre to a thousand kilometres): they exist to keep NaN, infinities and numbers
whose products overflow out of the geometry, not to second-guess a physical set-up;
what a run would cost is checked by :mod:`pysph_f.run.size` before it starts.
"""

from __future__ import annotations

import math
import numbers
import operator

from ..core.scheme import Scheme
from ..errors import CaseError

#: lengths [m]: tank sizes, depths, probe positions
LENGTH_MIN, LENGTH_MAX = 1e-6, 1e6
#: gravity [m/s^2]: a thousandth of the Earth's to a thousand times it
GRAVITY_MIN, GRAVITY_MAX = 1e-2, 1e4
#: particles across the scene's reference length (memory is checked separately)
RESOLUTION_MAX = 1_000_000
#: run lengths in the scene's own time unit (t_end_star, t_end_periods)
DURATION_MAX = 1e6


def excerpt(value, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters: an error echoes at most this much."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit - 5]}...{text[-2:]}"


def number(name: str, value, lo: float = -math.inf, hi: float = math.inf, *,
           positive: bool = False, unit: str = "") -> float:
    """``value`` as a finite float in [lo, hi], and above zero with ``positive``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise CaseError(name, f"must be a number, got {excerpt(value)}")
    try:
        result = float(value)
    except (OverflowError, TypeError, ValueError):
        raise CaseError(name, f"must be a finite number, got {excerpt(value)}") from None
    suffix = f" {unit}" if unit else ""
    if not math.isfinite(result):
        raise CaseError(name, f"must be a finite number, got {result}")
    if positive and not result > 0:
        raise CaseError(name, f"must be positive, got {result:g}{suffix}")
    if result < lo:
        raise CaseError(name, f"must be >= {lo:g}{suffix}, got {result:g}{suffix}")
    if result > hi:
        raise CaseError(name, f"must be <= {hi:g}{suffix}, got {result:g}{suffix}")
    return result


def length(name: str, value, positive: bool = True) -> float:
    """A length [m] in [LENGTH_MIN, LENGTH_MAX], or (``positive`` False: a coordinate
    or a signed amplitude) within +-LENGTH_MAX."""
    if not positive:
        return number(name, value, -LENGTH_MAX, LENGTH_MAX, unit="m")
    return number(name, value, LENGTH_MIN, LENGTH_MAX, positive=True, unit="m")


def gravity(name: str, value) -> float:
    return number(name, value, GRAVITY_MIN, GRAVITY_MAX, positive=True, unit="m/s^2")


def duration(name: str, value) -> float:
    """A positive run length in the scene's time unit."""
    return number(name, value, 0.0, DURATION_MAX, positive=True)


def scheme(name: str, value) -> None:
    if not isinstance(value, Scheme):
        raise CaseError(name, f"must be a pysph_f.Scheme, got {excerpt(value)}")


def integer(name: str, value, lo: int, hi: int, what: str = "an integer") -> int:
    if isinstance(value, bool):
        raise CaseError(name, f"must be {what}, got {excerpt(value)}")
    try:
        result = operator.index(value)
    except TypeError:
        raise CaseError(name, f"must be {what}, got {excerpt(value)}") from None
    if not lo <= result <= hi:
        shown = result if abs(result) < 10**15 else f"{float(result):.3g}"
        raise CaseError(name, f"must be {what} in [{lo}, {hi}], got {shown}")
    return result


def resolution(name: str, value, lo: int, what: str) -> int:
    """Particles across the scene's reference length (``what``: "H/dx", "L/dx")."""
    try:
        return integer(name, value, lo, RESOLUTION_MAX, what=f"an integer {what}")
    except CaseError as error:
        got = error.reason.rpartition(", got ")[2]
        raise CaseError(name, f"need an integer {what} >= {lo} and at most "
                              f"{RESOLUTION_MAX:,}, got {got}") from None


def boolean(name: str, value) -> bool:
    if not isinstance(value, bool):
        raise CaseError(name, f"must be true or false, got {excerpt(value)}")
    return value


def choice(name: str, value, options) -> str:
    if not isinstance(value, str) or value not in options:
        raise CaseError(name, f"{excerpt(value)} is not one of {', '.join(options)}")
    return value


def sequence(name: str, values, check) -> tuple[float, ...]:
    """A sequence of numbers, each passed through ``check(name, value)``."""
    if isinstance(values, (str, bytes, dict)) or not hasattr(values, "__iter__"):
        raise CaseError(name, f"must be a list of numbers, got {excerpt(values)}")
    values = list(values)
    if len(values) > 1000:
        raise CaseError(name, f"holds {len(values)} values; at most 1000")
    return tuple(check(name, value) for value in values)
