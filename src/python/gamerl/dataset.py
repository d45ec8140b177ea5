"""A dataset of transitions (s, a, r, s', terminated) of one task, the project's .pt format
(what `game data collect` writes and `torch.load(path, weights_only=True)` reads). Made from
arrays of any task (`Dataset.from_arrays`, checked as `game data import` checks an .npz: the
same ValueError messages), from a Gymnasium env (`gamerl.collect`), or loaded from a file.
Loading it brings LibTorch in (`import gamerl` alone does not). Immutable: its arrays are
read-only NumPy views."""
import numpy as np

from .paths import checked_path
from .task import Task, task_of

ARRAYS = ("states", "actions", "rewards", "next_states", "terminated", "durations")


def _mapping():
    from . import _mapping as module  # LibTorch, loaded on first use
    return module


def _array(values, integers=False):
    """`values` as a C-order NumPy array of its own type (C++ judges the type); integer actions of
    any width become int64 where that loses nothing."""
    array = np.asarray(values)
    if integers and array.dtype.kind in "iu" and array.dtype != np.int64 and np.can_cast(array.dtype, np.int64):
        array = array.astype(np.int64)
    return np.require(array, requirements="C")


class Dataset:
    def __init__(self, handle):
        self._handle = handle
        self.task = task_of(handle.task)

    @classmethod
    def from_arrays(cls, task, states, actions, next_states, rewards=None, terminated=None):
        """states and next_states [N, m] float32 or float64 inside the task's bounds, actions [N]
        integers 0..v-1, rewards [N] floats (default 0), terminated [N] bool (default False)."""
        return cls._from_arrays(task, states, actions, next_states, rewards, terminated, origin="Dataset.from_arrays")

    @classmethod
    def _from_arrays(cls, task, states, actions, next_states, rewards, terminated, origin, collection="arrays", episodes=0, seed=0):
        if not isinstance(task, Task):
            raise TypeError(f"{origin}: task is a gamerl.Task, got {type(task).__name__}")
        handle = _mapping().Dataset.from_arrays(task._dict(), _array(states), _array(actions, integers=True), _array(next_states),
                                                None if rewards is None else _array(rewards), None if terminated is None else _array(terminated),
                                                origin, collection, int(episodes), int(seed))
        return cls(handle)

    @classmethod
    def load(cls, path):
        return cls(_mapping().Dataset.load(checked_path(path, "dataset")))

    def save(self, path):
        """Writes the .pt file (atomically: a temporary beside it, renamed into place)."""
        self._handle.save(checked_path(path, "dataset"))

    def array(self, which):
        """One of states, actions, rewards, next_states, terminated, durations: a read-only view."""
        if which not in ARRAYS:
            raise ValueError(f"unknown array {which!r} (known: {', '.join(ARRAYS)})")
        return self._handle.array(which)

    states = property(lambda self: self.array("states"))
    actions = property(lambda self: self.array("actions"))
    rewards = property(lambda self: self.array("rewards"))
    next_states = property(lambda self: self.array("next_states"))
    terminated = property(lambda self: self.array("terminated"))
    durations = property(lambda self: self.array("durations"))

    @property
    def origin(self):
        """The path it was loaded from, or what made it."""
        return self._handle.origin

    @property
    def collection(self):
        return self._handle.collection

    @property
    def episodes(self):
        return self._handle.episodes

    def __len__(self):
        return len(self._handle)

    def __repr__(self):
        return f"<gamerl.Dataset of {self.task.name}: {len(self)} tuples, {self.collection}, from {self.origin}>"
