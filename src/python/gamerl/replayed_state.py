"""Pickling and copying an env (pickle, copy.deepcopy, multiprocessing) by its constructor
arguments and its state. The world inside is C++ (the car, a Box2D field), not Python data, but
its state is exactly where the episode started and the actions taken since: every draw of an
episode comes from its start seed and the physics is deterministic. So a copy is a new env of
the same arguments that replays them (an episode is at most a few thousand steps: milliseconds),
with the seed sequence, Gymnasium's np_random and spec as they were.

An env using it sets self._arguments (its __init__'s keyword arguments), self._seeds
(seeding.EpisodeSeeds) and self._episode (None before the first reset, else [start, actions]),
and defines _replay(start, actions)."""

_PYTHON_STATE = ("_np_random", "_np_random_seed", "spec")  # what Gymnasium's Env keeps on the instance


class ReplayedState:
    def __getstate__(self):
        episode = None if self._episode is None else (self._episode[0], self._episode[1][:])  # a copy, of whatever sequence the env keeps
        extra = {k: self.__dict__[k] for k in _PYTHON_STATE if k in self.__dict__}
        return {"arguments": dict(self._arguments), "seeds": self._seeds.state(), "episode": episode, "python": extra}

    def __setstate__(self, state):
        self.__init__(**state["arguments"])
        if state["episode"] is not None:
            self._replay(*state["episode"])
        self._seeds.restore(state["seeds"])
        self.__dict__.update(state["python"])
