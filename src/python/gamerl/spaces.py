"""Box and Discrete with gymnasium.spaces' API (low, high, shape, dtype, n, start, seed(),
np_random, sample(), contains()), the spaces the envs use where Gymnasium is not importable
(ecosystem.py), so code written against gymnasium.spaces reads them unchanged."""
import operator

import numpy as np

from .own_env import seeded_generator


def as_action(action, where="step"):
    """An action as an int: Python and NumPy integers pass; anything else (a string, a float,
    NaN, None, a bool) raises TypeError, as Gymnasium's Discrete does not contain it."""
    try:
        if isinstance(action, bool):  # True would be action 1
            raise TypeError
        return operator.index(action)
    except TypeError:
        raise TypeError(f"{where}: an action is an integer, got {action!r} ({type(action).__name__})") from None


class Space:
    def __init__(self, shape, dtype, seed=None):
        self._shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random, seed = seeded_generator(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """A box in R^n: low <= x <= high, elementwise."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        shape = np.shape(low) if shape is None else tuple(shape)
        super().__init__(shape, dtype, seed)
        self.low = np.full(shape, low, dtype=dtype)
        self.high = np.full(shape, high, dtype=dtype)

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
        return {"both": below and above, "below": below, "above": above}[manner]

    def contains(self, x):
        x = np.asarray(x)
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape and np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, mask=None, probability=None):
        if mask is not None or probability is not None:
            raise ValueError("Box.sample: gamerl's own Box (Gymnasium is not installed) samples without a mask or probability")
        return self.np_random.uniform(self.low, self.high).astype(self.dtype)

    def __eq__(self, other):
        return isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype and np.array_equal(
            self.low, other.low) and np.array_equal(self.high, other.high)

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


class Discrete(Space):
    """The integers start .. start + n - 1."""

    def __init__(self, n, seed=None, start=0):
        super().__init__((), np.int64, seed)
        self.n = np.int64(n)
        self.start = np.int64(start)

    def contains(self, x):
        if isinstance(x, np.ndarray) and x.shape != ():
            return False
        if isinstance(x, (np.generic, np.ndarray)) and not np.issubdtype(x.dtype, np.integer):
            return False
        try:
            return bool(self.start <= as_action(x) < self.start + self.n)
        except TypeError:
            return False

    def sample(self, mask=None, probability=None):
        if mask is not None or probability is not None:
            raise ValueError("Discrete.sample: gamerl's own Discrete (Gymnasium is not installed) samples without a mask or probability")
        return np.int64(self.start + self.np_random.integers(self.n))

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"
