"""The Gymnasium environment EDTDeorbit-v0, single and vectorised."""

from edt_gym.envs.core import EnvConfig
from edt_gym.envs.deorbit import EDTDeorbitEnv
from edt_gym.envs.vector import EDTDeorbitVectorEnv

ENV_ID = "EDTDeorbit-v0"

__all__ = ["ENV_ID", "EDTDeorbitEnv", "EDTDeorbitVectorEnv", "EnvConfig"]
