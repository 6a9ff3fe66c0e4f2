"""edt-gym: electrodynamic tether deorbit, a validated simulator, the paper's control
strategies as baselines, and the Gymnasium environment ``EDTDeorbit-v0``.

- The environment: ``gym.make("EDTDeorbit-v0")`` (3-day episodes, for training) and
  ``gym.make("EDTDeorbitFull-v0")`` (whole deorbits, 365-day limit), both the class
  :class:`edt_gym.envs.EDTDeorbitEnv`, whose docstring is the manual (observation table,
  rewards, arguments, version history); ``gym.make_vec("EDTDeorbit-v0", num_envs=N)`` is
  the batched :class:`edt_gym.envs.EDTDeorbitVectorEnv` (one compiled call per step).
  ``EDTDeorbit-v1`` / ``EDTDeorbitFull-v1`` (:class:`edt_gym.envs.EDTDeorbitEnvV1`) draw
  the whole system, orbit and solar activity per episode. Importing ``edt_gym`` registers
  them.
- The simulator: :class:`Simulator` over the frozen parameter dataclasses
  :class:`TetherSystem`, :class:`InitialOrbit`, :class:`InitialLibration`,
  :class:`Environment` and :class:`Settings`; the model is docs/model.md.
- The paper's strategies: the ``baselines`` package; trained agents: ``agents``.
"""

from edt_gym._version import __version__
from edt_gym.params import Environment, InitialLibration, InitialOrbit, Settings, TetherSystem
from edt_gym.results import DeorbitResult
from edt_gym.simulator import Simulator

ENV_ID = "EDTDeorbit-v0"
FULL_ENV_ID = "EDTDeorbitFull-v0"
ENV_ID_V1 = "EDTDeorbit-v1"
FULL_ENV_ID_V1 = "EDTDeorbitFull-v1"


def _register():
    from gymnasium.envs.registration import register, registry

    from edt_gym.envs.core import FULL_DEORBIT_HORIZON, TRAINING_HORIZON

    for env_id, horizon, single, vector in (
            (ENV_ID, TRAINING_HORIZON, "deorbit:EDTDeorbitEnv", "vector:EDTDeorbitVectorEnv"),
            (FULL_ENV_ID, FULL_DEORBIT_HORIZON, "deorbit:EDTDeorbitEnv",
             "vector:EDTDeorbitVectorEnv"),
            (ENV_ID_V1, TRAINING_HORIZON, "deorbit_v1:EDTDeorbitEnvV1",
             "vector:EDTDeorbitVectorEnvV1"),
            (FULL_ENV_ID_V1, FULL_DEORBIT_HORIZON, "deorbit_v1:EDTDeorbitEnvV1",
             "vector:EDTDeorbitVectorEnvV1")):
        if env_id not in registry:
            register(id=env_id, entry_point=f"edt_gym.envs.{single}",
                     vector_entry_point=f"edt_gym.envs.{vector}", max_episode_steps=horizon)


_register()

__all__ = ["Environment", "InitialLibration", "InitialOrbit", "Settings", "TetherSystem",
           "Simulator", "DeorbitResult", "ENV_ID", "FULL_ENV_ID", "ENV_ID_V1", "FULL_ENV_ID_V1",
           "__version__"]
