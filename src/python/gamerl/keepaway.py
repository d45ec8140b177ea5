"""Keepaway N vs M as a PettingZoo AEC environment (pettingzoo.AECEnv where PettingZoo is
importable, ecosystem.py): only a keeper with the ball decides, so `agent_selection` is that
keeper; `last()` gives its observation (the 4N + 2M - 3 state variables from its view) and its
reward, the simulated seconds since its own last decision (the SMDP reward of Stone, Sutton &
Kuhlmann 2005); `step(action)` carries out Hold (0) or Pass k (k - 1) and runs the world on to
the next decision. `observe(agent)` is the field now from that keeper's view, so once the
episode ends each keeper observes the final state. When it ends every keeper is terminated
(ball out, ball taken) or truncated (the time limit) and receives its last reward; PettingZoo's
protocol then steps None for each (`_was_dead_step`: its entries leave rewards, terminations,
truncations and infos) until `agents` is empty.

Parallel form: one keeper decides at a time, at irregular times, so the env is turn-based, not
parallelizable (metadata["is_parallelizable"] is False: PettingZoo's aec_to_parallel would ask
every keeper for an action every cycle, which the others, on their fixed skills, never take).
PettingZoo's turn-based conversion is its parallel form: parallel_env() below."""
import numpy as np

from . import _envs, arguments
from .ecosystem import PETTINGZOO, AECEnv, Box, Discrete
from .replayed_state import ReplayedState
from .seeding import EpisodeSeeds
from .spaces import as_action

CYCLE_SECONDS = 0.1
_COLOURS = {"field": (46, 125, 50), "line": (235, 235, 235), "keeper": (21, 101, 192), "taker": (198, 40, 40),
            "ball": (255, 255, 255), "decider": (255, 213, 79)}
_TEXT_CELLS = 25  # the text frame's rows and columns


class KeepawayEnv(ReplayedState, AECEnv):
    metadata = {"render_modes": ["human", "rgb_array", "ansi"], "render_fps": round(1 / CYCLE_SECONDS), "is_parallelizable": False,
                "name": "keepaway"}

    def __init__(self, name="keepaway-3v2", render_mode=None, noise=True, max_episode_seconds=600.0, pixels_per_metre=16):
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self._arguments = {"name": name, "render_mode": render_mode, "noise": noise, "max_episode_seconds": max_episode_seconds,
                           "pixels_per_metre": pixels_per_metre}
        self._task = _envs.Keepaway(arguments.name(name, "name", "make"), arguments.flag(noise, "noise", "make"),
                                    arguments.number(max_episode_seconds, "max_episode_seconds", "make"))
        if not arguments.number(pixels_per_metre, "pixels_per_metre", "make") > 0:
            raise ValueError(f"make: pixels_per_metre must be > 0, got {pixels_per_metre!r}")
        spec = self._task.spec()
        self.name = spec["name"]
        self.metadata = dict(self.metadata, name=self.name)
        self.variable_names = [v[0] for v in spec["variables"]]
        self.action_names = list(spec["actions"])
        self.possible_agents = [f"keeper_{k}" for k in range(self._task.keepers)]
        low, high = np.array([v[1] for v in spec["variables"]]), np.array([v[2] for v in spec["variables"]])
        # One space object per keeper, so seeding one keeper's space leaves the others' draws alone.
        self.observation_spaces = {a: Box(low, high, dtype=np.float64) for a in self.possible_agents}
        self.action_spaces = {a: Discrete(len(self.action_names)) for a in self.possible_agents}
        self.render_mode = render_mode
        self.pixels_per_metre = pixels_per_metre
        self._seeds = EpisodeSeeds()
        self._episode = None  # [start seed, actions since], for copies (replayed_state.py)
        self.agents = []
        self.rewards, self._cumulative_rewards, self.terminations, self.truncations, self.infos = {}, {}, {}, {}, {}
        self.agent_selection = None  # until reset

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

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
        """Starts an episode (seeded as reset(seed) seeds Mountain Car). Keepaway has no reset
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
        return 0.0 if at is None else (self._task.cycle - at) * CYCLE_SECONDS

    def _after_step(self):
        self.rewards = {a: 0.0 for a in self.agents}
        if not self._task.done:
            agent = f"keeper_{self._task.decider}"
            self.rewards[agent] = self._elapsed(agent)
            self.agent_selection = agent
        else:
            taken_or_out = self._task.end != "time_limit"
            for a in self.agents:
                self.rewards[a] = self._elapsed(a)
                self.terminations[a] = taken_or_out
                self.truncations[a] = not taken_or_out
                self.infos[a] = {"end": self._task.end, "seconds": self._task.seconds}
            self.agent_selection = self.agents[0]
        self._accumulate_rewards()

    def observe(self, agent):
        if agent not in self.observation_spaces:
            raise ValueError(f"observe: unknown agent {agent!r} (agents: {', '.join(self.possible_agents)})")
        return self._task.state_of(self.possible_agents.index(agent))

    def step(self, action):
        if not self.agents:
            raise RuntimeError("step() called before reset(): call env.reset() to start an episode" if self.agent_selection is None else
                               "step() called after the episode ended and every keeper left: call env.reset() to start another")
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._was_dead_step(action)
            self._episode[1].append(None)
            return
        action = as_action(action)
        if not self.action_spaces[agent].contains(action):
            raise ValueError(f"step: action {action!r} out of range 0..{self.action_spaces[agent].n - 1} ({', '.join(self.action_names)})")
        self._cumulative_rewards[agent] = 0.0
        decided_at = self._task.cycle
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
        """The CLI's fixed keepers ('random', 'hold', 'handcoded') as a function of the
        observation, seeded as `game env rollout --policy NAME --seed S` seeds them with
        derive_seed(S, AGENT_STREAM)."""
        keeper = _envs.FixedKeeper(arguments.name(name, "name", "fixed_policy"), self._task, arguments.seed(seed, "fixed_policy"))
        return lambda observation: keeper.choose(self._task.decider, np.asarray(observation, dtype=np.float64).reshape(-1), self._task.cycle)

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
        """rgb_array: the field as an image; ansi: as text; human: that text printed (no window
        toolkit is assumed), returning None, as after every reset and decision."""
        if self.render_mode == "rgb_array":
            return self._image()
        if self.render_mode == "ansi":
            return self._text()
        if self.render_mode == "human":
            print(self._text(), flush=True)
        return None

    def _players(self):
        """(x, y, kind) of every player, then the ball; kind: 'keeper', 'taker' or 'ball'."""
        positions, _ = self._task.snapshot()
        keepers = self._task.keepers
        return [(x, y, "keeper" if i < keepers else "taker") for i, (x, y) in enumerate(positions[:-1])] + [(*positions[-1], "ball")]

    def _image(self):
        ppm = self.pixels_per_metre
        side = int(round(self._task.field_size * ppm))
        image = np.empty((side, side, 3), dtype=np.uint8)
        image[:] = _COLOURS["field"]
        image[[0, -1], :] = _COLOURS["line"]
        image[:, [0, -1]] = _COLOURS["line"]
        ys, xs = np.mgrid[0:side, 0:side]

        def disc(x, y, radius, colour):
            cx, cy = x * ppm, (self._task.field_size - y) * ppm  # y up, as the viewer draws it
            image[(xs - cx) ** 2 + (ys - cy) ** 2 <= (radius * ppm) ** 2] = colour

        for i, (x, y, kind) in enumerate(self._players()):
            if kind == "ball":
                disc(x, y, 0.25, _COLOURS["ball"])
                continue
            if i == self._task.decider:
                disc(x, y, 0.55, _COLOURS["decider"])
            disc(x, y, 0.45, _COLOURS[kind])
        return image

    def _text(self):
        """Keeper k as its digit (* for the one deciding), takers T, the ball o, y up."""
        cells = [["."] * _TEXT_CELLS for _ in range(_TEXT_CELLS)]
        size = self._task.field_size

        def cell(x, y):
            return (min(_TEXT_CELLS - 1, max(0, int((size - y) / size * _TEXT_CELLS))), min(_TEXT_CELLS - 1, max(0, int(x / size * _TEXT_CELLS))))

        players = self._players()
        row, col = cell(*players[-1][:2])
        cells[row][col] = "o"
        for i, (x, y, kind) in enumerate(players[:-1]):
            row, col = cell(x, y)
            cells[row][col] = "T" if kind == "taker" else "*" if i == self._task.decider else str(i)
        end = self._task.end
        status = f"{self.agent_selection} decides" if end == "none" else f"episode over ({end})"
        return f"{self.name}  {self._task.seconds:.1f} s  {status}\n" + "\n".join("".join(r) for r in cells)

    def close(self):
        pass


def parallel_env(name="keepaway-3v2", **kwargs):
    """Keepaway in PettingZoo's parallel API, by PettingZoo's turn-based conversion: step(actions)
    carries out the action of the keeper whose decision is due (infos[agent]["active_agent"]
    names it) and ignores the others'. Needs PettingZoo."""
    if PETTINGZOO is None:
        raise ImportError("parallel_env: Keepaway's parallel form is PettingZoo's turn_based_aec_to_parallel, and PettingZoo is not importable")
    from pettingzoo.utils.conversions import turn_based_aec_to_parallel
    return turn_based_aec_to_parallel(KeepawayEnv(name, **kwargs))
