"""Which bases the envs stand on: Gymnasium's Env and spaces and PettingZoo's AECEnv where they
are importable (so gymnasium.make, its wrappers and vector envs, and PettingZoo's tests take the
envs as their own), else gamerl's own with the same API (own_env.py, spaces.py, own_aec.py).
GYMNASIUM and PETTINGZOO are the modules used, or None."""
try:
    import gymnasium as GYMNASIUM
    from gymnasium import Env
    from gymnasium.spaces import Box, Discrete
except ImportError:
    GYMNASIUM = None
    from .own_env import Env
    from .spaces import Box, Discrete

try:
    import pettingzoo as PETTINGZOO
    from pettingzoo import AECEnv
except ImportError:
    PETTINGZOO = None
    from .own_aec import AECEnv

__all__ = ["GYMNASIUM", "PETTINGZOO", "Env", "Box", "Discrete", "AECEnv"]
