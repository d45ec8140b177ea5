"""Gymnasium's reset(seed=None) convention, shared by the environments: a seed fixes the
episode's draw; without one, episodes go on from the last seed given (or 0), episode k after
it starting from derive_seed(seed, EPISODE_STREAM, k), as the CLI numbers episodes."""
from . import _envs, arguments


class EpisodeSeeds:
    def __init__(self):
        self.base = None
        self._episode = 0

    def next(self, seed=None):
        """The seed of the episode a reset(seed) starts; a seed that is not one (a float, a
        bool, past 2^64) is refused before the sequence moves."""
        seed = arguments.seed(seed, "reset", optional=True)
        if seed is not None:
            self.base, self._episode = seed, 0
        elif self.base is None:
            self.base = 0
        else:
            self._episode += 1
        return self.seed_of(self._episode)

    def seed_of(self, episode):
        """The seed episode `episode` after the last seed given starts from."""
        return self.base if episode == 0 else _envs.derive_seed(self.base, _envs.EPISODE_STREAM, episode)

    @property
    def episode(self):
        """The index of the episode running (0 after reset(seed))."""
        return self._episode

    def started_elsewhere(self, episodes):
        """Counts episodes an env restarted itself (step_many's autoreset), so the next reset()
        goes on after them instead of replaying their starts."""
        self._episode += episodes

    def state(self):
        """Where the sequence stands, for pickling: (base, episode)."""
        return self.base, self._episode

    def restore(self, state):
        self.base, self._episode = state
