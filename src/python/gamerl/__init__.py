"""gamerl: GAME's environments and mapping tools in Python.

    import gamerl
    env = gamerl.make("mc3d")                    # Gymnasium API
    obs, info = env.reset(seed=1)
    aec = gamerl.make("keepaway-3v2")            # PettingZoo AEC API
    problem = gamerl.load_mapping_problem("models.pt", "d_source.pt")   # loads LibTorch
"""
from . import _envs
from .keepaway import KeepawayEnv
from .mountain_car import MountainCarEnv
from .spaces import Box, Discrete

derive_seed = _envs.derive_seed
EPISODE_STREAM = _envs.EPISODE_STREAM
AGENT_STREAM = _envs.AGENT_STREAM

__all__ = ["make", "MountainCarEnv", "KeepawayEnv", "Box", "Discrete", "load_mapping_problem", "derive_seed",
           "EPISODE_STREAM", "AGENT_STREAM", "environment_names"]


def environment_names():
    return list(_envs.environment_names())


def make(name, **kwargs):
    """mc2d / mc3d: a Gymnasium-style env; keepaway-NvM[-LxL]: a PettingZoo AEC-style env."""
    if isinstance(name, str) and name.startswith("keepaway-"):
        return KeepawayEnv(name, **kwargs)
    return MountainCarEnv(name, **kwargs)


def load_mapping_problem(models, source):
    from .mapping import load
    return load(models, source)


def _register_with_gymnasium():
    try:
        import gymnasium
    except ImportError:
        return
    for env_id, task in (("gamerl/MountainCar2D-v0", "mc2d"), ("gamerl/MountainCar3D-v0", "mc3d")):
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="gamerl.mountain_car:MountainCarEnv", kwargs={"name": task})


_register_with_gymnasium()
