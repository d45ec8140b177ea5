"""The base of the multi-agent envs where PettingZoo is not importable (ecosystem.py): the part of
pettingzoo.AECEnv's API an env and its users rely on, with PettingZoo's protocol, so Keepaway is
the same class either way. `last()` gives the selected agent's observation and its reward
accumulated since it last acted; an agent that is terminated or truncated is stepped with None,
which (`_was_dead_step`) removes its entries from rewards, terminations, truncations, infos and
the accumulated rewards, selects the next dead agent (or the one that was due), and zeroes the
rewards of this step."""


class AECEnv:
    metadata = {}

    def __init__(self):
        pass

    def step(self, action):
        raise NotImplementedError

    def reset(self, seed=None, options=None):
        raise NotImplementedError

    def observe(self, agent):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def state(self):
        raise NotImplementedError(f"state() method has not been implemented in the environment {self}.")

    def close(self):
        pass

    def observation_space(self, agent):
        raise NotImplementedError("an AEC env gives each agent's observation space (the same object each time)")

    def action_space(self, agent):
        raise NotImplementedError("an AEC env gives each agent's action space (the same object each time)")

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def unwrapped(self):
        return self

    def agent_iter(self, max_iter=2**63):
        """Yields agent_selection until no agent is left (or max_iter times); step() each one."""
        while self.agents and max_iter > 0:
            max_iter -= 1
            yield self.agent_selection

    def last(self, observe=True):
        agent = self.agent_selection
        return ((self.observe(agent) if observe else None), self._cumulative_rewards[agent], self.terminations[agent], self.truncations[agent],
                self.infos[agent])

    def _dead(self):
        return [a for a in self.agents if self.terminations[a] or self.truncations[a]]

    def _was_dead_step(self, action):
        if action is not None:
            raise ValueError("when an agent is dead, the only valid action is None")
        agent = self.agent_selection
        for entries in (self.terminations, self.truncations, self.rewards, self._cumulative_rewards, self.infos):
            del entries[agent]
        self.agents.remove(agent)
        dead = self._dead()
        if dead:
            if getattr(self, "_skip_agent_selection", None) is None:
                self._skip_agent_selection = self.agent_selection
            self.agent_selection = dead[0]
        else:
            if getattr(self, "_skip_agent_selection", None) is not None:
                self.agent_selection = self._skip_agent_selection
            self._skip_agent_selection = None
        self._clear_rewards()

    def _clear_rewards(self):
        for agent in self.rewards:
            self.rewards[agent] = 0

    def _accumulate_rewards(self):
        for agent, reward in self.rewards.items():
            self._cumulative_rewards[agent] += reward

    def __str__(self):
        return self.metadata.get("name", type(self).__name__)
