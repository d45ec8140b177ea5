"""Any MDP task (a family with a step interface, envs/environment.h) as a Gymnasium env
(gymnasium.Env where Gymnasium is importable, ecosystem.py): reset(seed=None, options=None) ->
(obs, info), step(action) -> (obs, reward, terminated, truncated, info). The same seed gives the
episode `game env rollout --seed` runs; Gymnasium's np_random is seeded by it too (the env's own
draws come from the C++ env, seeded as the CLI seeds it). A family may give its own subclass
(mountain_car.py), registered for gamerl.make in env_classes.py."""
from array import array

import numpy as np

from . import _envs, arguments
from .ecosystem import Box, Discrete, Env
from .replayed_state import ReplayedState
from .seeding import EpisodeSeeds
from .spaces import as_action


class MdpEnv(ReplayedState, Env):
    metadata = {"render_modes": []}

    def __init__(self, name, max_episode_steps=5000, render_mode=None):
        if render_mode is not None:
            raise ValueError(f"render_mode: {name} does not render, got {render_mode!r} (render_modes: none)")
        self._arguments = {"name": name, "max_episode_steps": max_episode_steps}
        self._env = _envs.StepEnv(arguments.name(name, "name", "make"), arguments.integer(max_episode_steps, "max_episode_steps", "make", 1))
        spec = self._env.spec()
        self.name = spec["name"]
        self.variable_names = [v[0] for v in spec["variables"]]
        self.action_names = list(spec["actions"])
        self.observation_space = Box(np.array([v[1] for v in spec["variables"]]), np.array([v[2] for v in spec["variables"]]), dtype=np.float64)
        self.action_space = Discrete(len(self.action_names))
        self.render_mode = None
        self._seeds = EpisodeSeeds()
        self._episode = None  # [start, actions since (int64s, 8 bytes each)], for copies (replayed_state.py)

    def reset(self, *, seed=None, options=None):
        """Starts an episode. `seed` fixes the start draw; without one, the episodes go on
        from the last seed given (or 0). options={"start": [...]} starts from that state."""
        # Everything is checked before the env moves: a refused reset leaves it as it was.
        seed = arguments.seed(seed, "reset", optional=True)
        if options is not None and not isinstance(options, dict):
            raise ValueError(f"reset: options is a dict or None, got {options!r}")
        options = options or {}
        unknown = set(options) - {"start"}
        if unknown:
            raise ValueError(f"reset: unknown option(s) {sorted(unknown)} (known: start)")
        state = [arguments.number(x, "options['start'] values", "reset") for x in options["start"]] if "start" in options else None
        before = self._seeds.state()
        episode_seed = self._seeds.next(seed)
        try:
            obs = self._start(("seed", episode_seed) if state is None else ("state", state))
        except BaseException:
            self._seeds.restore(before)  # the start state was refused (outside the bounds)
            raise
        super().reset(seed=seed)
        return obs, {}

    def _start(self, start):
        kind, value = start
        obs = self._env.reset_to(value) if kind == "state" else self._env.reset(value)
        self._episode = [start, array("q")]
        return obs

    def step(self, action):
        action = as_action(action)
        if not 0 <= action < self.action_space.n:  # C++'s words, for an action past int64 too
            raise ValueError(f"{self.name}: action {action} out of range 0..{self.action_space.n - 1}")
        obs, reward, terminated, truncated = self._env.step(action)
        self._episode[1].append(action)
        return obs, reward, terminated, truncated, {}

    def step_many(self, actions, autoreset=False):
        """Runs many actions in one call (no Python per step): arrays of observations [k, n],
        rewards, terminated and truncated for the k steps taken. Stops at the end of an episode
        unless `autoreset`, which restarts as reset() would (the next episodes of the seed's
        sequence, going on across calls) and goes on. Actions are a one-dimensional sequence of
        integers (any other shape is refused, not flattened), each checked as step() checks it,
        before any is taken."""
        actions = np.asarray(actions)
        if actions.ndim != 1:  # a [k, 1] or [1, k] batch, or one action: flattening would guess what was meant
            raise ValueError(f"step_many: actions is a one-dimensional sequence of actions, got an array of shape {list(actions.shape)}")
        # floats, NaN, strings, uint64 past int64, and bools (True is not an action index)
        if actions.size and (actions.dtype == np.bool_ or not np.can_cast(actions.dtype, np.int64, "safe")):
            raise TypeError(f"step_many: actions are integers, got an array of {actions.dtype}")
        actions = np.ascontiguousarray(actions, dtype=np.int64)
        autoreset = arguments.flag(autoreset, "autoreset", "step_many")
        obs, rewards, terminated, truncated = self._env.step_many(actions, autoreset, self._seeds.base or 0, self._seeds.episode)
        ends = np.flatnonzero(terminated | truncated)
        if autoreset and len(ends):
            self._seeds.started_elsewhere(len(ends))
            self._episode = [("seed", self._seeds.seed_of(self._seeds.episode)), array("q", actions[ends[-1] + 1:len(obs)].tobytes())]
        else:
            self._episode[1].frombytes(actions[:len(obs)].tobytes())
        return obs, rewards, terminated, truncated

    def _replay(self, start, actions):
        self._start(start)
        self._env.step_many(np.array(actions, dtype=np.int64))
        self._episode[1] = array("q", actions)

    def render(self):
        return None

    def close(self):
        pass
