"""The Gymnasium environment EDTDeorbit-v0 (and EDTDeorbitFull-v0), single and vectorised."""

from edt_gym import ENV_ID, ENV_ID_V1, FULL_ENV_ID, FULL_ENV_ID_V1
from edt_gym.envs.config_v1 import EnvConfigV1
from edt_gym.envs.core import EnvConfig
from edt_gym.envs.deorbit import EDTDeorbitEnv
from edt_gym.envs.deorbit_v1 import EDTDeorbitEnvV1
from edt_gym.envs.vector import EDTDeorbitVectorEnv, EDTDeorbitVectorEnvV1

__all__ = ["ENV_ID", "ENV_ID_V1", "FULL_ENV_ID", "FULL_ENV_ID_V1", "EDTDeorbitEnv",
           "EDTDeorbitEnvV1", "EDTDeorbitVectorEnv", "EDTDeorbitVectorEnvV1", "EnvConfig",
           "EnvConfigV1"]
