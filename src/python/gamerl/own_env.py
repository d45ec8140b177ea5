"""The base of the single-agent envs where Gymnasium is not importable (ecosystem.py): the part of
gymnasium.Env's API an env and its users rely on, with Gymnasium's seeding, so the envs are the
same classes either way: `reset(seed=...)` (through `super().reset(seed=seed)`) makes
`np_random`, the Generator Gymnasium's seeding.np_random makes from that seed."""
import numpy as np


def seeded_generator(seed=None):
    """(Generator, seed) as gymnasium.utils.seeding.np_random: PCG64 over SeedSequence(seed); with
    no seed, one drawn from the OS's entropy (and returned)."""
    if seed is not None and not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise ValueError(f"seed must be a non-negative integer or None, got {seed!r}")
    sequence = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(sequence)), sequence.entropy


class Env:
    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None
    _np_random_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, self._np_random_seed = seeded_generator(seed)

    def step(self, action):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, self._np_random_seed = seeded_generator()
        return self._np_random

    @np_random.setter
    def np_random(self, generator):
        self._np_random, self._np_random_seed = generator, -1

    @property
    def np_random_seed(self):
        if self._np_random_seed is None:
            self._np_random, self._np_random_seed = seeded_generator()
        return self._np_random_seed

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __str__(self):
        return f"<{type(self).__name__} instance>" if self.spec is None else f"<{type(self).__name__}<{self.spec.id}>>"
