"""gamerl: GAME's environments and mapping tools in Python.

    import gamerl
    env = gamerl.make("mc3d")                    # a Gymnasium env (gymnasium.Env where installed)
    obs, info = env.reset(seed=1)
    aec = gamerl.make("keepaway-3v2")            # a PettingZoo AEC env (pettingzoo.AECEnv where installed)
    problem = gamerl.load_mapping_problem("models.pt", "d_source.pt")   # loads LibTorch
"""
from . import _envs
from .ecosystem import Box, Discrete
from .keepaway import KeepawayEnv, parallel_env
from .mountain_car import MountainCarEnv
from .registration import GYMNASIUM_IDS, with_spec

derive_seed = _envs.derive_seed
EPISODE_STREAM = _envs.EPISODE_STREAM
AGENT_STREAM = _envs.AGENT_STREAM

__all__ = ["make", "MountainCarEnv", "KeepawayEnv", "parallel_env", "Box", "Discrete", "load_mapping_problem", "derive_seed",
           "EPISODE_STREAM", "AGENT_STREAM", "environment_names", "GYMNASIUM_IDS"]


def environment_names():
    return list(_envs.environment_names())


def make(name, **kwargs):
    """mc2d / mc3d: a Gymnasium env; keepaway-NvM[-LxL]: a PettingZoo AEC env."""
    if isinstance(name, str) and name.startswith("keepaway-"):
        return KeepawayEnv(name, **kwargs)
    return with_spec(MountainCarEnv(name, **kwargs), kwargs)


def load_mapping_problem(models, source):
    from .mapping import load
    return load(models, source)
