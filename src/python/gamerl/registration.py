"""Tasks in Gymnasium's registry, where Gymnasium is importable: a family's module registers its
ids (mountain_car.py: gymnasium.make("gamerl/MountainCar3D-v0") after `import gamerl`). An env
made by gamerl.make carries the spec gymnasium.make would give it, so Gymnasium's checker and
tools that remake an env from its spec (check_env, env.spec.make()) treat both alike."""
import dataclasses

from .ecosystem import GYMNASIUM

GYMNASIUM_IDS = {}  # task name -> Gymnasium id, as the families register them


def register_gymnasium(ids, entry_point):
    """Registers each task name -> id of `ids`, made by `entry_point` ("module:Class") with name=task."""
    GYMNASIUM_IDS.update(ids)
    if GYMNASIUM is None:
        return
    for task, env_id in ids.items():
        if env_id not in GYMNASIUM.registry:
            GYMNASIUM.register(id=env_id, entry_point=entry_point, kwargs={"name": task})


def with_spec(env, kwargs):
    """`env` (made with keyword arguments `kwargs`) with its Gymnasium spec, where it has one."""
    if GYMNASIUM is not None and env.name in GYMNASIUM_IDS:
        registered = GYMNASIUM.spec(GYMNASIUM_IDS[env.name])
        env.spec = dataclasses.replace(registered, kwargs={**registered.kwargs, **kwargs})
    return env
