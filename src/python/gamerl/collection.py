"""Transitions from any Gymnasium env with a Box observation space (one dimension) and a
Discrete action space, as a Dataset: random actions (the space's own sample(), seeded by `seed`)
or a policy's. The task is the env's own where gamerl knows it (gamerl.make's envs), else named
by the env's id with variables s0.. and actions a0..; the bounds are the observation space's, or
`task`'s where the space is unbounded (or to give names). The first reset takes `seed`, the
next go on from it, as Gymnasium's convention has it."""
import numpy as np

from . import arguments
from .dataset import Dataset
from .task import Task


def _default_task(env):
    unwrapped = env.unwrapped
    space, actions = env.observation_space, env.action_space
    if hasattr(unwrapped, "variable_names") and hasattr(unwrapped, "action_names"):  # a gamerl env: its registered task
        names, action_names, name = unwrapped.variable_names, unwrapped.action_names, unwrapped.name
    else:
        names = [f"s{j}" for j in range(space.shape[0])]
        action_names = [f"a{int(actions.start) + i}" for i in range(int(actions.n))]
        name = env.spec.id if getattr(env, "spec", None) is not None else type(unwrapped).__name__
    try:
        return Task(list(zip(names, space.low.tolist(), space.high.tolist())), action_names, name)
    except ValueError as e:
        raise ValueError(f"collect: the observation space {space} gives no task ({e}); pass task=gamerl.Task(...) with bounds that hold") from None


def _check_spaces(env, task):
    space, actions = env.observation_space, env.action_space
    if not (hasattr(space, "low") and hasattr(space, "high") and len(space.shape) == 1):
        raise ValueError(f"collect: the observation space is {space}; collect needs a one-dimensional Box (FlattenObservation makes one)")
    if not (hasattr(actions, "n") and hasattr(actions, "start") and actions.shape == ()):
        raise ValueError(f"collect: the action space is {actions}; collect needs a Discrete one")
    if len(task.states) != space.shape[0] or len(task.actions) != int(actions.n):
        raise ValueError(f"collect: task '{task.name}' has {len(task.states)} state variables and {len(task.actions)} actions, "
                         f"the env {space.shape[0]} and {int(actions.n)}")


def collect(env, episodes, policy=None, seed=None, task=None):
    """`episodes` whole episodes of `env` (until terminated or truncated), policy(obs) -> action
    deciding (random actions without one). A policy's action outside the action space raises
    ValueError; so does an observation outside the task's bounds (Dataset.from_arrays's check)."""
    if not all(hasattr(env, a) for a in ("reset", "step", "observation_space", "action_space", "unwrapped")):
        raise TypeError(f"collect: env is a Gymnasium env (reset, step, observation_space, action_space), got {type(env).__name__}")
    episodes = arguments.integer(episodes, "episodes", "collect", 1)
    seed = arguments.seed(seed, "collect", optional=True)
    if task is not None and not isinstance(task, Task):
        raise TypeError(f"collect: task is a gamerl.Task or None, got {type(task).__name__}")
    if task is None:
        task = _default_task(env)
    _check_spaces(env, task)
    actions = env.action_space
    start = int(actions.start)
    if policy is None:
        actions.seed(seed)
    decide = policy if policy is not None else (lambda observation: actions.sample())
    states, chosen, rewards, next_states, terminal = [], [], [], [], []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed if episode == 0 else None)
        while True:
            action = decide(obs)
            if not actions.contains(action):
                raise ValueError(f"collect: the policy returned {action!r}, outside the action space {actions}")
            next_obs, reward, terminated, truncated, _ = env.step(action)
            states.append(obs)
            chosen.append(int(action) - start)
            rewards.append(reward)
            next_states.append(next_obs)
            terminal.append(bool(terminated))
            obs = next_obs
            if terminated or truncated:
                break
    name = env.spec.id if getattr(env, "spec", None) is not None else task.name
    return Dataset._from_arrays(task, np.array(states), np.array(chosen, dtype=np.int64), np.array(next_states), np.array(rewards, dtype=np.float64),
                                np.array(terminal, dtype=bool), origin=f"collect({name})", collection="random" if policy is None else "policy",
                                episodes=episodes, seed=seed or 0)
