"""Checks of the arguments the package hands its compiled core, so that a wrong
one is a one-line TypeError or ValueError naming it: pybind11's own error for an
argument of the wrong type, or a whole number too large for its C++ type, is a
list of signatures over several lines."""
import numbers
from typing import Any

INT32_MAX = 2**31 - 1
INT64_MAX = 2**63 - 1
UINT64_MAX = 2**64 - 1


def whole_number(name: str, value: Any, low: int, high: int) -> int:
    """value as an int, if it is a whole number (not a bool) in low..high."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError("%s must be a whole number (got %s)" % (name, type(value).__name__))
    if not low <= value <= high:
        raise ValueError("%s must be in %d..%d (got %d)" % (name, low, high, value))
    return int(value)


def text(name: str, value: Any) -> str:
    if not isinstance(value, str):
        raise TypeError("%s must be a str (got %s)" % (name, type(value).__name__))
    return value
