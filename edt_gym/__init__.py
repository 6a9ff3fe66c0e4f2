"""edt-gym: electrodynamic tether deorbit simulator, baselines and Gymnasium environment."""

from edt_gym.params import Environment, InitialLibration, InitialOrbit, Settings, TetherSystem
from edt_gym.simulator import DeorbitResult, Simulator

__version__ = "0.1.0"


def _register():
    from gymnasium.envs.registration import register, registry

    if "EDTDeorbit-v0" not in registry:
        register(id="EDTDeorbit-v0", entry_point="edt_gym.envs.deorbit:EDTDeorbitEnv",
                 vector_entry_point="edt_gym.envs.vector:EDTDeorbitVectorEnv")


_register()

__all__ = ["Environment", "InitialLibration", "InitialOrbit", "Settings", "TetherSystem",
           "Simulator", "DeorbitResult", "__version__"]
