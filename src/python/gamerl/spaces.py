"""Observation and action spaces with Gymnasium's attribute names (low, high, shape, dtype, n),
so code written against gymnasium.spaces.Box and Discrete reads them unchanged."""
import operator

import numpy as np


def as_action(action, where="step"):
    """An action as an int: Python and NumPy integers pass; anything else (a string, a float,
    NaN, None) raises TypeError, as Gymnasium's Discrete does not contain it."""
    try:
        return operator.index(action)
    except TypeError:
        raise TypeError(f"{where}: an action is an integer, got {action!r} ({type(action).__name__})") from None


class Box:
    """A box in R^n: low <= x <= high, elementwise."""

    def __init__(self, low, high, dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng=None):
        rng = rng if rng is not None else np.random.default_rng()
        return rng.uniform(self.low, self.high).astype(self.dtype)

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers 0 .. n - 1."""

    def __init__(self, n):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.start = 0

    def contains(self, x):
        try:
            return 0 <= as_action(x) < self.n
        except TypeError:
            return False

    def sample(self, rng=None):
        rng = rng if rng is not None else np.random.default_rng()
        return int(rng.integers(self.n))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Discrete({self.n})"
