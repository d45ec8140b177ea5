"""Any SMDP task (a family of several deciders in simulated time, envs/decision_process.h) as a
PettingZoo AEC environment (pettingzoo.AECEnv where PettingZoo is importable, ecosystem.py):
only the decider whose decision is due acts, so `agent_selection` is that decider; `last()`
gives its observation (the task's state variables from its view) and its reward, the reward
per base step times the base steps since its own last decision (the SMDP reward);
`step(action)` carries out the action and runs the process on to the next decision.
`observe(agent)` is the state now from that decider's view, so once the episode ends each one
observes the final state. When it ends every decider is terminated (a terminal state) or
truncated (the time limit) and receives its last reward; PettingZoo's protocol then steps None
for each (`_was_dead_step`: its entries leave rewards, terminations, truncations and infos)
until `agents` is empty.

Parallel form: one decider decides at a time, at irregular times, so the env is turn-based, not
parallelizable (metadata["is_parallelizable"] is False: PettingZoo's aec_to_parallel would ask
every decider for an action every base step, which the others never take). PettingZoo's
turn-based conversion is its parallel form: as_parallel() below.

A family may give its own subclass (Keepaway's renders the field: keepaway.py), registered for
gamerl.make in env_classes.py; every other SMDP family's tasks get this class."""
import numpy as np

from . import _envs, arguments
from .ecosystem import PETTINGZOO, AECEnv, Box, Discrete
from .replayed_state import ReplayedState
from .seeding import EpisodeSeeds
from .spaces import as_action


class SmdpEnv(ReplayedState, AECEnv):
    metadata = {"render_modes": [], "is_parallelizable": False, "name": "smdp"}
    agent_prefix = "decider"  # agents are "decider_0", "decider_1", ...

    def __init__(self, name, render_mode=None):
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self._arguments = {"name": name, "render_mode": render_mode}
        self._task = self._make_task(arguments.name(name, "name", "make"))
        spec = self._task.spec()
        self.name = spec["name"]
        self.metadata = dict(self.metadata, name=self.name)
        self.variable_names = [v[0] for v in spec["variables"]]
        self.action_names = list(spec["actions"])
        self.possible_agents = [f"{self.agent_prefix}_{k}" for k in range(self._task.deciders)]
        low, high = np.array([v[1] for v in spec["variables"]]), np.array([v[2] for v in spec["variables"]])
        # One space object per decider, so seeding one decider's space leaves the others' draws alone.
        self.observation_spaces = {a: Box(low, high, dtype=np.float64) for a in self.possible_agents}
        self.action_spaces = {a: Discrete(len(self.action_names)) for a in self.possible_agents}
        self.render_mode = render_mode
        self._seeds = EpisodeSeeds()
        self._episode = None  # [start seed, actions since], for copies (replayed_state.py)
        self.agents = []
        self.rewards, self._cumulative_rewards, self.terminations, self.truncations, self.infos = {}, {}, {}, {}, {}
        self.agent_selection = None  # until reset

    def _make_task(self, name):
        """The C++ task the env runs (a subclass may make its family's own, with more to show)."""
        return _envs.DecisionTask(name)

    def _reward_for(self, steps):
        """A decider's reward for `steps` base steps since its decision."""
        return steps * self._task.reward_per_step

    def _end_info(self):
        """Each decider's info once the episode has ended."""
        return {"time": self._task.time}

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    def reset(self, seed=None, options=None):
        """Starts an episode (seeded as reset(seed) seeds the MDP envs). There are no reset
        options: a dict of them is ignored, as PettingZoo's envs ignore options they do not know
        (its api_test passes {"options": 1})."""
        if options is not None and not isinstance(options, dict):
            raise ValueError(f"reset: options is a dict or None, got {options!r}")
        self._start(self._seeds.next(seed))
        if self.render_mode == "human":
            self.render()

    def _start(self, episode_seed):
        self._task.reset(episode_seed)
        self._episode = [episode_seed, []]
        self.agents = list(self.possible_agents)
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        self._decided_at = {a: None for a in self.agents}
        self._skip_agent_selection = None
        self._after_step()

    def _elapsed(self, agent):
        at = self._decided_at[agent]
        return 0.0 if at is None else self._reward_for(self._task.time - at)

    def _after_step(self):
        self.rewards = {a: 0.0 for a in self.agents}
        if not self._task.done:
            agent = f"{self.agent_prefix}_{self._task.decider}"
            self.rewards[agent] = self._elapsed(agent)
            self.agent_selection = agent
        else:
            truncated = self._task.truncated
            for a in self.agents:
                self.rewards[a] = self._elapsed(a)
                self.terminations[a] = not truncated
                self.truncations[a] = truncated
                self.infos[a] = self._end_info()
            self.agent_selection = self.agents[0]
        self._accumulate_rewards()

    def observe(self, agent):
        if agent not in self.observation_spaces:
            raise ValueError(f"observe: unknown agent {agent!r} (agents: {', '.join(self.possible_agents)})")
        return self._task.state_of(self.possible_agents.index(agent))

    def step(self, action):
        if not self.agents:
            raise RuntimeError("step() called before reset(): call env.reset() to start an episode" if self.agent_selection is None else
                               f"step() called after the episode ended and every {self.agent_prefix} left: call env.reset() to start another")
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._was_dead_step(action)
            self._episode[1].append(None)
            return
        action = as_action(action)
        if not self.action_spaces[agent].contains(action):
            raise ValueError(f"step: action {action!r} out of range 0..{self.action_spaces[agent].n - 1} ({', '.join(self.action_names)})")
        self._cumulative_rewards[agent] = 0.0
        decided_at = self._task.time
        self._task.act(action)
        self._decided_at[agent] = decided_at
        self._episode[1].append(action)
        self._after_step()
        if self.render_mode == "human":
            self.render()

    def _replay(self, episode_seed, actions):
        render_mode, self.render_mode = self.render_mode, None  # a copy draws nothing while it catches up
        try:
            self._start(episode_seed)
            for action in actions:
                self.step(action)
        finally:
            self.render_mode = render_mode

    def fixed_policy(self, name, seed):
        """One of the family's fixed policies (self.fixed_policies()) as a function of the
        observation, seeded as `game env rollout --policy NAME --seed S` seeds it with
        derive_seed(S, AGENT_STREAM)."""
        chooser = _envs.FixedDecider(arguments.name(name, "name", "fixed_policy"), self._task, arguments.seed(seed, "fixed_policy"))
        return lambda observation: chooser.choose(self._task.decider, np.asarray(observation, dtype=np.float64).reshape(-1), self._task.time)

    def fixed_policies(self):
        """The names fixed_policy takes, the family's default first."""
        return list(self._task.fixed_policies())

    def play_episode(self, policy, seed=None):
        """One whole episode through the AEC protocol, `policy(observation) -> action` deciding
        for whichever decider's decision is due; returns the number of decisions."""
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
        return None

    def close(self):
        pass


def as_parallel(env):
    """`env` in PettingZoo's parallel API, by PettingZoo's turn-based conversion: step(actions)
    carries out the action of the decider whose decision is due (infos[agent]["active_agent"]
    names it) and ignores the others'. Needs PettingZoo."""
    if PETTINGZOO is None:
        raise ImportError(f"parallel_env: {env.name}'s parallel form is PettingZoo's turn_based_aec_to_parallel, and PettingZoo is not importable")
    from pettingzoo.utils.conversions import turn_based_aec_to_parallel
    return turn_based_aec_to_parallel(env)
