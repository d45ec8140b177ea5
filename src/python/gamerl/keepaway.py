"""Keepaway N vs M as a multi-agent environment in PettingZoo's AEC style: only a keeper with
the ball decides, so `agent_selection` is that keeper; `last()` gives its observation (the
4N + 2M - 3 state variables from its view) and its reward, the simulated seconds since its own
last decision (the SMDP reward of Stone, Sutton & Kuhlmann 2005); `step(action)` carries out
Hold (0) or Pass k (k - 1) and runs the world on to the next decision. When the episode ends
every keeper is terminated (ball out, ball taken) or truncated (the time limit) and receives
its last reward; PettingZoo's protocol then steps None for each until `agents` is empty."""
import numpy as np

from . import _envs
from .seeding import EpisodeSeeds
from .spaces import Box, Discrete, as_action

CYCLE_SECONDS = 0.1
_COLOURS = {"field": (46, 125, 50), "line": (235, 235, 235), "keeper": (21, 101, 192), "taker": (198, 40, 40),
            "ball": (255, 255, 255), "decider": (255, 213, 79)}


class KeepawayEnv:
    metadata = {"render_modes": ["rgb_array"], "is_parallelizable": False}

    def __init__(self, name="keepaway-3v2", render_mode=None, noise=True, max_episode_seconds=600.0, pixels_per_metre=16):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._task = _envs.Keepaway(name, noise, max_episode_seconds)
        spec = self._task.spec()
        self.name = spec["name"]
        self.metadata = dict(self.metadata, name=self.name)
        self.variable_names = [v[0] for v in spec["variables"]]
        self.action_names = list(spec["actions"])
        self.possible_agents = [f"keeper_{k}" for k in range(self._task.keepers)]
        self._observation_space = Box([v[1] for v in spec["variables"]], [v[2] for v in spec["variables"]])
        self._action_space = Discrete(len(self.action_names))
        self.render_mode = render_mode
        self.pixels_per_metre = pixels_per_metre
        self._seeds = EpisodeSeeds()
        self.agents = []
        self.agent_selection = None  # until reset

    def observation_space(self, agent):
        return self._observation_space

    def action_space(self, agent):
        return self._action_space

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    # Where the simulation stands, for policies and tests.
    @property
    def cycle(self):
        return self._task.cycle

    @property
    def seconds(self):
        return self._task.seconds

    @property
    def episode_end(self):
        """'none' while running, else 'ball_out', 'taken' or 'time_limit'."""
        return self._task.end

    def reset(self, seed=None, options=None):
        if options:
            raise ValueError(f"reset: Keepaway takes no options, got {sorted(options)}")
        self._task.reset(self._seeds.next(seed))
        self.agents = list(self.possible_agents)
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        self._observations = {a: np.zeros(self._observation_space.shape) for a in self.agents}
        self._decided_at = {a: None for a in self.agents}
        self._after_step()

    def _elapsed(self, agent):
        at = self._decided_at[agent]
        return 0.0 if at is None else (self._task.cycle - at) * CYCLE_SECONDS

    def _after_step(self):
        self.rewards = {a: 0.0 for a in self.agents}
        if not self._task.done:
            agent = f"keeper_{self._task.decider}"
            self.rewards[agent] = self._elapsed(agent)
            self._observations[agent] = self._task.state()
            self.agent_selection = agent
        else:
            taken_or_out = self._task.end != "time_limit"
            for a in self.agents:
                self.rewards[a] = self._elapsed(a)
                self.terminations[a] = taken_or_out
                self.truncations[a] = not taken_or_out
                self.infos[a] = {"end": self._task.end, "seconds": self._task.seconds}
            self.agent_selection = self.agents[0]
        for a in self.agents:
            self._cumulative_rewards[a] += self.rewards[a]

    def observe(self, agent):
        return self._observations[agent]

    def last(self, observe=True):
        a = self.agent_selection
        return (self.observe(a) if observe else None), self._cumulative_rewards[a], self.terminations[a], self.truncations[a], self.infos[a]

    def step(self, action):
        if not self.agents:
            raise RuntimeError("step() called before reset(): call env.reset() to start an episode" if self.agent_selection is None else
                               "step() called after the episode ended and every keeper left: call env.reset() to start another")
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            if action is not None:
                raise ValueError(f"step: {agent} is done; step(None) removes it")
            self.agents.remove(agent)
            del self._cumulative_rewards[agent]
            if self.agents:
                self.agent_selection = self.agents[0]
            return
        action = as_action(action)
        if not self._action_space.contains(action):
            raise ValueError(f"step: action {action!r} out of range 0..{self._action_space.n - 1} ({', '.join(self.action_names)})")
        self._cumulative_rewards[agent] = 0.0
        self._decided_at[agent] = self._task.cycle
        self._task.act(action)
        self._after_step()

    def fixed_policy(self, name, seed):
        """The CLI's fixed keepers ('random', 'hold', 'handcoded') as a function of the
        observation, seeded as `game env rollout --policy NAME --seed S` seeds them with
        derive_seed(S, AGENT_STREAM)."""
        keeper = _envs.FixedKeeper(name, self._task, int(seed))
        return lambda observation: keeper.choose(self._task.decider, observation, self._task.cycle)

    def play_episode(self, policy, seed=None):
        """One whole episode through the AEC protocol, `policy(observation) -> action` deciding
        for whichever keeper has the ball; returns the number of decisions."""
        self.reset(seed=seed)
        decisions = 0
        while self.agents:
            obs, _, terminated, truncated, _ = self.last()
            if terminated or truncated:
                self.step(None)
            else:
                self.step(policy(obs))
                decisions += 1
        return decisions

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        ppm = self.pixels_per_metre
        side = int(round(self._task.field_size * ppm))
        image = np.empty((side, side, 3), dtype=np.uint8)
        image[:] = _COLOURS["field"]
        image[[0, -1], :] = _COLOURS["line"]
        image[:, [0, -1]] = _COLOURS["line"]
        positions, _ = self._task.snapshot()
        ys, xs = np.mgrid[0:side, 0:side]
        keepers = self._task.keepers
        decider = self._task.decider

        def disc(x, y, radius, colour):
            cx, cy = x * ppm, (self._task.field_size - y) * ppm  # y up, as the viewer draws it
            image[(xs - cx) ** 2 + (ys - cy) ** 2 <= (radius * ppm) ** 2] = colour

        for i, (x, y) in enumerate(positions[:-1]):
            if i == decider:
                disc(x, y, 0.55, _COLOURS["decider"])
            disc(x, y, 0.45, _COLOURS["keeper"] if i < keepers else _COLOURS["taker"])
        disc(*positions[-1], 0.25, _COLOURS["ball"])
        return image

    def close(self):
        pass
