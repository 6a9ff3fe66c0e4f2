"""edt-gym: electrodynamic tether deorbit simulator, baselines and Gymnasium environment."""

from edt_gym.params import Environment, InitialLibration, InitialOrbit, Settings, TetherSystem
from edt_gym.simulator import DeorbitResult, Simulator

__version__ = "0.1.0"

__all__ = ["Environment", "InitialLibration", "InitialOrbit", "Settings", "TetherSystem",
           "Simulator", "DeorbitResult", "__version__"]
