"""Mountain Car (mc2d = gym 0.26 MountainCar-v0, mc3d = its two-axis version) in Gymnasium's
API: reset(seed=None, options=None) -> (obs, info), step(action) -> (obs, reward, terminated,
truncated, info). The same seed gives the episode `game env rollout --seed` runs."""
import numpy as np

from . import _envs
from .seeding import EpisodeSeeds
from .spaces import Box, Discrete, as_action


class MountainCarEnv:
    metadata = {"render_modes": []}

    def __init__(self, name="mc3d", max_episode_steps=5000):
        self._env = _envs.StepEnv(name, max_episode_steps)
        spec = self._env.spec()
        self.name = spec["name"]
        self.variable_names = [v[0] for v in spec["variables"]]
        self.action_names = list(spec["actions"])
        self.observation_space = Box([v[1] for v in spec["variables"]], [v[2] for v in spec["variables"]])
        self.action_space = Discrete(len(self.action_names))
        self.render_mode = None
        self._seeds = EpisodeSeeds()

    def reset(self, seed=None, options=None):
        """Starts an episode. `seed` fixes the start draw; without one, the episodes go on
        from the last seed given (or 0). options={"start": [...]} starts from that state."""
        episode_seed = self._seeds.next(seed)
        options = options or {}
        unknown = set(options) - {"start"}
        if unknown:
            raise ValueError(f"reset: unknown option(s) {sorted(unknown)} (known: start)")
        if "start" in options:
            obs = self._env.reset_to([float(x) for x in options["start"]])
        else:
            obs = self._env.reset(episode_seed)
        return obs, {}

    def step(self, action):
        obs, reward, terminated, truncated = self._env.step(as_action(action))
        return obs, reward, terminated, truncated, {}

    def step_many(self, actions, autoreset=False):
        """Runs many actions in one call (no Python per step): arrays of observations [k, n],
        rewards, terminated and truncated for the k steps taken. Stops at the end of an episode
        unless `autoreset`, which restarts as reset() would (the next episodes of the seed's
        sequence, going on across calls) and goes on. Actions are integers, each checked as
        step() checks it, before any is taken."""
        actions = np.asarray(actions)
        if actions.size and not np.can_cast(actions.dtype, np.int64, "safe"):  # floats, NaN, strings, uint64 past int64
            raise TypeError(f"step_many: actions are integers, got an array of {actions.dtype}")
        obs, rewards, terminated, truncated = self._env.step_many(np.ascontiguousarray(actions, dtype=np.int64), autoreset,
                                                                  self._seeds.base or 0, self._seeds.episode)
        if autoreset:
            self._seeds.started_elsewhere(int(np.count_nonzero(terminated | truncated)))
        return obs, rewards, terminated, truncated

    def render(self):
        return None

    def close(self):
        pass
