"""The Mountain Car envs in Gymnasium's registry, where Gymnasium is importable:
gymnasium.make("gamerl/MountainCar3D-v0") after `import gamerl`. An env made by gamerl.make
carries the spec gymnasium.make would give it, so Gymnasium's checker and tools that remake an
env from its spec (check_env, env.spec.make()) treat both alike."""
import dataclasses

from .ecosystem import GYMNASIUM

GYMNASIUM_IDS = {"mc2d": "gamerl/MountainCar2D-v0", "mc3d": "gamerl/MountainCar3D-v0"}
_ENTRY_POINT = "gamerl.mountain_car:MountainCarEnv"


def _register():
    for task, env_id in GYMNASIUM_IDS.items():
        if env_id not in GYMNASIUM.registry:
            GYMNASIUM.register(id=env_id, entry_point=_ENTRY_POINT, kwargs={"name": task})


def with_spec(env, kwargs):
    """`env` (made with keyword arguments `kwargs`) with its Gymnasium spec, where it has one."""
    if GYMNASIUM is not None and env.name in GYMNASIUM_IDS:
        registered = GYMNASIUM.spec(GYMNASIUM_IDS[env.name])
        env.spec = dataclasses.replace(registered, kwargs={**registered.kwargs, **kwargs})
    return env


if GYMNASIUM is not None:
    _register()
