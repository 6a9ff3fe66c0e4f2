"""The Gymnasium environment EDTDeorbit-v0 (and EDTDeorbitFull-v0), single and vectorised."""

from edt_gym import ENV_ID, FULL_ENV_ID
from edt_gym.envs.core import EnvConfig
from edt_gym.envs.deorbit import EDTDeorbitEnv
from edt_gym.envs.vector import EDTDeorbitVectorEnv

__all__ = ["ENV_ID", "FULL_ENV_ID", "EDTDeorbitEnv", "EDTDeorbitVectorEnv", "EnvConfig"]
