"""A task as GAME sees one: named state variables with the bounds that scale each to [0, 1]
(for the networks, the fitness and tile coding), and named actions. Any pair of tasks can be
mapped: a name no registered family knows (mc2d, mc3d, keepaway-NvM) is a user's own task, and
a registered name must be exactly that task. Checked as a file's task is (C++ rl/task_json.h):
finite bounds low < high, distinct names; ValueError with the CLI's message otherwise.

    gamerl.Task(states=[("x", -1.2, 0.6), ("x_dot", -0.07, 0.07)], actions=["Left", "Neutral", "Right"], name="my-car")
"""
import numpy as np

from . import _envs


class Task:
    def __init__(self, states, actions, name="task"):
        if isinstance(states, (str, bytes)) or isinstance(actions, (str, bytes)):
            raise ValueError("Task: states is a list of (name, low, high) and actions a list of names")
        variables = []
        for state in states:
            try:
                variable, low, high = state
            except (TypeError, ValueError):
                raise ValueError(f"Task: a state variable is (name, low, high), got {state!r}") from None
            variables.append((str(variable), float(low), float(high)))
        checked = _envs.check_task({"name": str(name), "variables": variables, "actions": [str(a) for a in actions]})
        self.name = checked["name"]
        self.states = [tuple(v) for v in checked["variables"]]
        self.actions = list(checked["actions"])

    @classmethod
    def from_json(cls, task):
        """From the form `game env info` prints and `game data import --task` reads."""
        try:
            return cls([(v["name"], v["low"], v["high"]) for v in task["state_variables"]], task["actions"], task["name"])
        except (KeyError, TypeError) as e:
            raise ValueError(f"Task.from_json: not a task ({e!r}); a task is {{'name', 'state_variables': [{{'name', 'low', 'high'}}], 'actions'}}") from None

    def to_json(self):
        """{"name", "state_variables": [{"name", "low", "high"}], "actions"}: json.dump it for `game data import --task`."""
        return {"name": self.name, "state_variables": [{"name": n, "low": lo, "high": hi} for n, lo, hi in self.states], "actions": list(self.actions)}

    def _dict(self):
        return {"name": self.name, "variables": self.states, "actions": self.actions}

    @property
    def variable_names(self):
        return [v[0] for v in self.states]

    @property
    def low(self):
        return np.array([v[1] for v in self.states])

    @property
    def high(self):
        return np.array([v[2] for v in self.states])

    def __eq__(self, other):
        return isinstance(other, Task) and (self.name, self.states, self.actions) == (other.name, other.states, other.actions)

    def __repr__(self):
        return f"Task(states={self.states!r}, actions={self.actions!r}, name={self.name!r})"


def task_of(spec):
    """A Task from a C++ task dict {"name", "variables", "actions"} (already checked there)."""
    return Task(spec["variables"], spec["actions"], spec["name"])
