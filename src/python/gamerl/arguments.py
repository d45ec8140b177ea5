"""The arguments of gamerl's public calls, checked in Python before anything runs or changes, so
that a wrong one is refused with one line naming the call and the argument: not silently
truncated (int(2.7) is 2), not wrapped past 2^64, not refused by pybind11's multi-line
"incompatible function arguments" listing, and not after the env's state has moved on.

- an integer is a Python int or a NumPy integer: never a bool, a float (even 1.0) or a string;
- a seed is an integer in [0, 2^64 - 1] (what the C++ side takes);
- a number is an int or a float (not a bool, not a string); a flag is a bool; a name is a str.

A wrong type raises TypeError, a value out of range ValueError; a seed that is not one raises
ValueError either way (as reset(seed=1.5) always has)."""
import numbers
import operator

import numpy as np

SEED_LIMIT = 2 ** 64  # seeds are C++ std::uint64_t
INT_MAX = 2 ** 31 - 1  # counts C++ takes as int


def _type_error(where, name, expected, value):
    return TypeError(f"{where}: {name} must be {expected}, got {value!r} ({type(value).__name__})")


def _is_integer(value):
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def integer(value, name, where, low=None, high=INT_MAX):
    """`value` as an int, refused unless it is an integer in [low, high] (a bound of None: open)."""
    if not _is_integer(value):
        raise _type_error(where, name, "an integer", value)
    value = operator.index(value)
    if low is not None and value < low:
        raise ValueError(f"{where}: {name} must be >= {low}, got {value}")
    if high is not None and value > high:
        raise ValueError(f"{where}: {name} must be <= {high}, got {value}")
    return value


def seed(value, where, name="seed", optional=False):
    """A seed as an int in [0, 2^64 - 1] (None passes where `optional`)."""
    if value is None and optional:
        return None
    if not _is_integer(value):
        expected = "a non-negative integer below 2^64" + (" or None" if optional else "")
        raise ValueError(f"{where}: {name} must be {expected}, got {value!r} ({type(value).__name__})")
    value = operator.index(value)
    if not 0 <= value < SEED_LIMIT:
        raise ValueError(f"{where}: {name} must be a non-negative integer below 2^64 (seeds are 64-bit), got {value}")
    return value


def number(value, name, where):
    """A real number as a float (its range is the caller's to check)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise _type_error(where, name, "a number", value)
    return float(value)


def flag(value, name, where):
    if not isinstance(value, (bool, np.bool_)):
        raise _type_error(where, name, "True or False", value)
    return bool(value)


def name(value, what, where):
    if not isinstance(value, str):
        raise _type_error(where, what, "a str", value)
    return value
