"""EDTDeorbit-v0: the tether current as the action, the paper's index as the reward."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from edt_gym.core import layout as L
from edt_gym.core.outputs import X_A_OSC, first_bad_action
from edt_gym.envs.core import CONFIG_FIELDS, EnvConfig, EpisodeBatch
from edt_gym.observation import HIGH, LOW


def check_actions(actions, n):
    """Actions as (n,) float64 currents-over-I_max; out of [-1, 1] or non-finite raises."""
    a = np.asarray(actions, dtype=np.float64)
    if a.size != n:
        raise ValueError(f"action must hold {n} value(s) in [-1, 1], got shape {a.shape}")
    a = a.reshape(n)
    bad = first_bad_action(a)
    if bad >= 0:
        raise ValueError(f"action[{bad}] = {a[bad]!r} is outside [-1, 1] (the current over "
                         "I_max) or not finite; it is not clipped")
    return a


class EDTDeorbitEnv(gym.Env):
    """
    ## Description

    An electrodynamic tether (EDT): a 600 kg satellite and a 0.8 kg sub-satellite joined by
    a 1 km conductive tether, starting on a 500 km circular orbit (inclination 44 deg by
    default). A current I through the tether crossing the geomagnetic field makes a Lorentz
    force; with the sign of the motional EMF E_m it is a drag that lowers the orbit, and it
    also pumps the tether's libration (pitch theta, roll phi). The agent sets the current
    every 60 s. The dynamics are the full model of Yan et al. (2024) as written in
    `docs/model.md`: dumbbell libration, modified equinoctial orbit, Lorentz force and
    torques, NRLMSISE-00 drag, J2, IGRF-13. The goal is to bring the semi-major axis down to
    R_E + 450 km without tumbling.

    ## Action Space

    `Box(-1, 1, (1,), float32)`: the current over I_max; the tether carries `a * I_max`
    (I_max = `max_current`, 0.1 A by default), positive from the main satellite to the
    sub-satellite, held for the 60 s step. An action outside [-1, 1] or non-finite raises
    `ValueError` (it is not clipped).

    ## Observation Space

    `Box(low, high, (14,), float32)`, physical quantities over fixed scales
    (`edt_gym.observation`):

    | index | meaning | unit of the scale | min | max |
    |---|---|---|---|---|
    | 0 | pitch theta / (pi/2) | rad | -2 | 2 |
    | 1 | roll phi / (pi/2) | rad | -2 | 2 |
    | 2 | theta_dot / omega_O (non-dimensional rate) | - | -20 | 20 |
    | 3 | phi_dot / omega_O | - | -20 | 20 |
    | 4 | B_x (radial) / 6e-5 T | T | -2 | 2 |
    | 5 | B_y (along-track) / 6e-5 T | T | -2 | 2 |
    | 6 | B_z (orbit normal) / 6e-5 T | T | -2 | 2 |
    | 7 | E_m / 0.5 V/m, motional EMF per length | V/m | -2 | 2 |
    | 8 | b_theta / 6e-5 T, switch term (e_t x B) . de_t/dtheta | T | -2 | 2 |
    | 9 | b_phi / 6e-5 T, switch term (e_t x B) . de_t/dphi | T | -2 | 2 |
    | 10 | sin u, u the argument of latitude | - | -1 | 1 |
    | 11 | cos u | - | -1 | 1 |
    | 12 | (a - a_goal) / 100 km, osculating semi-major axis above the goal | m | -20 | 20 |
    | 13 | last current / I_max | A | -1 | 1 |

    The paper's direct strategies act on this observation alone (`baselines.direct`).

    ## Rewards

    Minus the integral over the step of the paper's performance integrand (MODEL.md
    section 9, `edt_gym.performance.performance_integrand`) on the argument-of-latitude
    clock nu, by the trapezoid rule:
    `f_F = theta^2 + phi^2 + w_E (I/I_max)(-E_m/E_0)`, `E_0 = (mu_m/R^3)|v_rel|`,
    `mu_m = 8e15 T m^3`, `w_E = deorbit_weight` (0.4). `info["libration"]` and
    `info["deorbit_work"]` are the two terms (the second is positive while the current
    deorbits); `info["tumble_penalty"]` is `-tumble_penalty` on the step that tumbles,
    else 0. The reward is their sum.

    ## Starting State

    The paper's: 500 km circular orbit, RAAN 0, argument of latitude 0, theta = phi = 0 at
    rest, epoch 2024-01-01, F10.7 = 70, Ap = 5. Each of inclination, initial libration and
    rates, argument of latitude, Earth rotation phase, epoch offset, F10.7 and Ap can be
    drawn per episode from `self.np_random` (constructor arguments or `reset(options=...)`
    with the same names, a number or a (low, high) range).

    ## Episode End

    - Termination: the osculating semi-major axis reaches R_E + 450 km (the paper's
      deorbit definition), or |theta| or |phi| passes 85 deg (tumbled; with the penalty).
    - Truncation: after `max_episode_steps` steps (4320 = 3 days by default, for training);
      `full_deorbit=True` sets 365 days (the whole deorbit takes 110-230 days). An episode
      is also truncated where it would run past the end of the field model's span
      (2025-01-01 for IGRF-13), e.g. a full deorbit from a late epoch offset.

    ## Arguments

    | parameter | type | default | description |
    |---|---|---|---|
    | max_current | float | 0.1 | I_max [A] |
    | max_episode_steps | int | 4320 | truncation [60 s steps] |
    | full_deorbit | bool | False | evaluate a whole deorbit (365-day limit) |
    | deorbit_weight | float | 0.4 | w_E of f_F |
    | initial_altitude | float | 500e3 | initial a - R_E [m] |
    | tumble_penalty | float | 100 | subtracted on tumbling |
    | inclination_deg | float or (low, high) | 44 | initial inclination [deg] |
    | libration_deg | float or (low, high) | 0 | initial angle bound [deg] |
    | libration_rate | float or (low, high) | 0 | initial non-dimensional rate bound |
    | arg_latitude_deg | float or (low, high) | 0 | initial argument of latitude [deg] |
    | greenwich_angle_deg | float or (low, high) | 0 | Earth rotation phase at t = 0 [deg] |
    | epoch_offset_days | float or (low, high) | 0 | shift of the epoch [days] |
    | f107 | float or (low, high) | 70 | F10.7 = F10.7a [sfu] |
    | ap | float or (low, high) | 5 | daily Ap |
    | field_model | str | "igrf13" | "igrf13", "igrf14" or "dipole" |
    | atmosphere | str | "nrlmsise00" | or "none" |
    | epoch | str | "2024-01-01T00:00:00" | UTC epoch |
    | render_mode | str or None | None | "rgb_array" |

    ## Version History

    - v0: first version.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, render_mode: str | None = None, **kwargs):
        unknown = set(kwargs) - set(CONFIG_FIELDS)
        if unknown:
            raise ValueError(f"unknown argument(s) {sorted(unknown)}; valid: "
                             f"{sorted(CONFIG_FIELDS)} and render_mode")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode = {render_mode!r}; valid: None or 'rgb_array'")
        self.config = EnvConfig(**kwargs)
        self._kwargs = dict(kwargs, render_mode=render_mode)
        self.render_mode = render_mode
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        self.observation_space = spaces.Box(LOW, HIGH, dtype=np.float32)
        self._batch = EpisodeBatch(self.config, 1)
        self._history: list[tuple[float, float, float, float]] = []
        self._done = True

    # Pickling rebuilds the simulator from the constructor arguments and the state.
    def __getstate__(self):
        sim = self._batch.sim
        return {"kwargs": self._kwargs, "np_random": self._np_random,
                "states": sim._states.copy(), "run": sim._run.copy(),
                "params": sim.params.copy(), "orbits": sim.orbits, "librations": sim.librations,
                "environments": sim.environments, "steps": self._batch.steps.copy(),
                "a0": self._batch.a0.copy(), "limits": self._batch.limits.copy(),
                "history": self._history, "done": self._done}

    def __setstate__(self, state):
        self.__init__(**state["kwargs"])
        self._np_random = state["np_random"]
        b = self._batch
        b.sim.reset_systems([0], state["orbits"], state["librations"], state["environments"])
        b.sim._states[:] = state["states"]
        b.sim._run[:] = state["run"]
        b.sim.params[:] = state["params"]
        b.sim._update_field_slack()
        b.steps[:], b.a0[:], b.limits[:] = state["steps"], state["a0"], state["limits"]
        b._refresh()
        self._history = state["history"]
        self._done = state["done"]

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._batch.reset([0], [self.np_random], options)
        self._done = False
        self._history = [self._sample()]
        return self._batch.obs[0].copy(), self._batch.info(0, 0.0, 0.0, 0.0)

    def _sample(self):
        s = self._batch.sim._states[0]
        return (float(self._batch.sim._run[0, L.R_TIME]), float(self._batch.aux[0, X_A_OSC]),
                float(s[L.S_THETA]), float(s[L.S_PHI]))

    def step(self, action):
        if self._done:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        current = check_actions(action, 1) * self.config.max_current
        b = self._batch
        lib, dep, tumbled, goal, truncated = b.step(current)
        penalty = -self.config.tumble_penalty if tumbled[0] else 0.0
        reward = float(lib[0] + dep[0] + penalty)
        terminated = bool(tumbled[0] or goal[0])
        trunc = bool(truncated[0]) and not terminated
        self._done = terminated or trunc
        if self.render_mode is not None:
            self._history.append(self._sample())
        if not math.isfinite(reward):
            raise FloatingPointError(f"reward went non-finite at step {int(b.steps[0])}")
        return (b.obs[0].copy(), reward, terminated, trunc,
                b.info(0, lib[0], dep[0], penalty))

    @property
    def simulator(self):
        """The underlying one-system ``Simulator`` (read it, do not step it directly)."""
        return self._batch.sim

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from edt_gym.envs.render import render_frame

        return render_frame(self._batch.sim, self._history)
