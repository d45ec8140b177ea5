"""gamerl: GAME's environments and mapping tools in Python.

    import gamerl
    env = gamerl.make("mc3d")                    # a Gymnasium env (gymnasium.Env where installed)
    obs, info = env.reset(seed=1)
    aec = gamerl.make("keepaway-3v2")            # a PettingZoo AEC env (pettingzoo.AECEnv where installed)
    problem = gamerl.load_mapping_problem("models.pt", "d_source.pt")   # loads LibTorch

Any pair of tasks (these load LibTorch on first use; `import gamerl` alone does not):
    task = gamerl.Task(states=[("x", -1.2, 0.6), ...], actions=["Left", ...], name="my-task")
    source = gamerl.Dataset.from_arrays(task, states, actions, next_states)   # or gamerl.collect(env, episodes)
    models = gamerl.train_models(gamerl.collect(gamerl.make("mc3d"), 50))
    best = gamerl.MappingProblem(models, source).evolve("game", fes=240, trials=10)["best"]
"""
from . import _envs, arguments
from .ecosystem import Box, Discrete
from .env_classes import env_class
from .keepaway import KeepawayEnv, parallel_env  # the families' own env classes register on import
from .mdp_env import MdpEnv
from .mountain_car import MountainCarEnv
from .registration import GYMNASIUM_IDS, with_spec
from .smdp_env import SmdpEnv
from .task import Task



def derive_seed(base, stream, index=0):
    """The project's seed derivation, as the CLI derives episode and agent seeds (each argument a
    seed: an integer in [0, 2^64 - 1])."""
    return _envs.derive_seed(*(arguments.seed(value, "derive_seed", name) for name, value in (("base", base), ("stream", stream), ("index", index))))


EPISODE_STREAM = _envs.EPISODE_STREAM
AGENT_STREAM = _envs.AGENT_STREAM

# Names whose modules bring LibTorch in, imported on first use (PEP 562).
_LAZY = {"Dataset": "dataset", "collect": "collection", "ModelBundle": "models", "train_models": "models", "load_models": "models",
         "MappingProblem": "mapping"}

__all__ = ["make", "MdpEnv", "SmdpEnv", "MountainCarEnv", "KeepawayEnv", "parallel_env", "Box", "Discrete", "Task", "load_mapping_problem", "derive_seed",
           "EPISODE_STREAM", "AGENT_STREAM", "environment_names", "GYMNASIUM_IDS", *_LAZY]


def __getattr__(name):
    if name in _LAZY:
        import importlib
        value = globals()[name] = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        return value
    raise AttributeError(f"module 'gamerl' has no attribute {name!r}")


def environment_names():
    return list(_envs.environment_names())


def make(name, **kwargs):
    """Any registered task (environment_names()): an MDP task as a Gymnasium env, an SMDP task as
    a PettingZoo AEC env; its family's own class where it has one (env_classes.py)."""
    env = env_class(arguments.name(name, "name", "make"))(name, **kwargs)
    return with_spec(env, kwargs)


def load_mapping_problem(models, source):
    from .mapping import load
    return load(models, source)
