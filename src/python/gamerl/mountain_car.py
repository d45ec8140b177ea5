"""Mountain Car (mc2d = gym 0.26 MountainCar-v0, mc3d = its two-axis version) as a Gymnasium env:
the MDP env of every family (mdp_env.py), mc3d by default, and in Gymnasium's registry as
gamerl/MountainCar2D-v0 and gamerl/MountainCar3D-v0 (registration.py)."""
from . import env_classes, registration
from .mdp_env import MdpEnv


class MountainCarEnv(MdpEnv):
    def __init__(self, name="mc3d", max_episode_steps=5000, render_mode=None):
        super().__init__(name, max_episode_steps, render_mode)


env_classes.register("mc2d", MountainCarEnv)
registration.register_gymnasium({"mc2d": "gamerl/MountainCar2D-v0", "mc3d": "gamerl/MountainCar3D-v0"}, "gamerl.mountain_car:MountainCarEnv")
