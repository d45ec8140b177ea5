"""Which Python class gamerl.make gives a task: its family's own, where the family's module
registered one (Keepaway's renders the field; Mountain Car's is in Gymnasium's registry), else
the generic env of its kind: a Gymnasium env for an MDP task (mdp_env.py), a PettingZoo AEC env
for an SMDP task (smdp_env.py). A family is named by its first name pattern (`game env info`'s
families: "mc2d", "keepaway-NvM")."""
from . import _envs

_OWN = {}


def register(family, cls):
    """`cls(name, **kwargs)` makes the tasks of `family` from now on."""
    _OWN[family] = cls


def env_class(name):
    own = _OWN.get(_envs.family_of(name))
    if own is not None:
        return own
    from .mdp_env import MdpEnv
    from .smdp_env import SmdpEnv
    return SmdpEnv if _envs.task_kind(name) == "smdp" else MdpEnv
