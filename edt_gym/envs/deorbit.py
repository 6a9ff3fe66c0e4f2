"""EDTDeorbit-v0: the tether current as the action, the paper's index as the reward."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from edt_gym.envs.core import CONFIG_FIELDS, EnvConfig, EpisodeBatch
from edt_gym.envs.reward import I_A_OSC, I_PHI, I_THETA, I_TIME_DAYS, first_bad_action
from edt_gym.performance import DEFAULT_DEORBIT_WEIGHT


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


class EDTDeorbitEnv(gym.Env, EzPickle):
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

    The reward is defined once, in `edt_gym.envs.reward`, from the simulator's
    performance integrals over the argument-of-latitude clock nu (trapezoid rule over the
    step; `edt_gym.performance`):

    - `reward="paper"` (default): minus the integral over the step of the paper's
      performance integrand (MODEL.md section 9, `performance_integrand`)
      `f_F = theta^2 + phi^2 + w_E (I/I_max)(-E_m/E_0)`, `E_0 = (mu_m/R^3)|v_rel|`,
      `mu_m = 8e15 T m^3`, `w_E = deorbit_weight` (0.4), minus `tumble_penalty` on the
      step that tumbles: `info["libration"] + info["deorbit_work"] + info["tumble_penalty"]`.
    - `reward="hinge"`: the deorbit work and the tumble penalty, and in place of the
      quadratic libration term a hinge on the libration beyond `hinge_limit_deg`:
      `info["libration_hinge"]` = minus `hinge_weight` times the integral of
      `max(0, |theta| - limit)^2 + max(0, |phi| - limit)^2` (angles in rad): deorbit as
      fast as possible while the libration stays inside the limit.

    `info` carries every term by name whichever reward is chosen (`deorbit_work` is
    positive while the current deorbits), so the paper's index of an episode is
    J = -(sum of `libration` + `deorbit_work`).

    ## Starting State

    The paper's: 500 km circular orbit, RAAN 0, argument of latitude 0, theta = phi = 0 at
    rest, epoch 2024-01-01, F10.7 = 70, Ap = 5. Each of inclination, initial libration and
    rates, argument of latitude, Earth rotation phase, epoch offset, F10.7 and Ap can be
    drawn per episode from `self.np_random` (constructor arguments or `reset(options=...)`
    with the same names, a number or a (low, high) range). Every drawn epoch must lie in
    the field model's span (checked at construction).

    ## Episode End

    - Termination: the goal is reached (`goal="osculating"`: the osculating semi-major
      axis at R_E + 450 km, the paper's deorbit definition; `goal="mean"`: its mean over
      a revolution, 15-40 days later), or |theta| or |phi| passes 85 deg (tumbled; with
      the penalty). `info["goal_osculating"]` and `info["goal_mean"]` (0 or 1) say which
      goals have been reached.
    - Truncation: by Gymnasium's `TimeLimit` at the registered `max_episode_steps`:
      4320 steps (3 days, for training) for `EDTDeorbit-v0`, 525600 (365 days) for
      `EDTDeorbitFull-v0` (a whole deorbit takes 110-230 days);
      `gym.make(..., max_episode_steps=N)` sets another. The env itself truncates only
      where an episode would run past the end of the field model's span (2025-01-01 for
      IGRF-13).

    ## Arguments

    | parameter | type | default | description |
    |---|---|---|---|
    | max_current | float | 0.1 | I_max [A] |
    | deorbit_weight | float | 0.4 | w_E of f_F |
    | reward | str | "paper" | "paper" or "hinge" |
    | hinge_limit_deg | float | 45 | the hinge reward's libration limit [deg] |
    | hinge_weight | float | 20 | the hinge reward's weight [1/rad^2] |
    | tumble_penalty | float | 100 | subtracted on tumbling |
    | goal | str | "osculating" | "osculating" or "mean": which goal terminates |
    | initial_altitude | float | 500e3 | initial a - R_E [m] |
    | inclination_deg | float or (low, high) | 44 | initial inclination [deg], 0-175 |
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
    | render_mode | str or None | None | "rgb_array" or "human" (a matplotlib window) |

    ## Version History

    - v0: first version. Since its first release, within v0 (no change to the dynamics,
      observation or paper reward): the horizon moved from a constructor argument to the
      registration (`max_episode_steps=4320`, Gymnasium's `TimeLimit`) with
      `EDTDeorbitFull-v0` for whole deorbits in place of `full_deorbit=True`; the hinge
      reward and the `goal` option became arguments; "human" rendering.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(self, render_mode: str | None = None, *, max_current: float = 0.1,
                 deorbit_weight: float = DEFAULT_DEORBIT_WEIGHT, reward: str = "paper",
                 hinge_limit_deg: float = 45.0, hinge_weight: float = 20.0,
                 tumble_penalty: float = 100.0, goal: str = "osculating",
                 initial_altitude: float = 500.0e3,
                 inclination_deg: float | tuple[float, float] = 44.0,
                 libration_deg: float | tuple[float, float] = 0.0,
                 libration_rate: float | tuple[float, float] = 0.0,
                 arg_latitude_deg: float | tuple[float, float] = 0.0,
                 greenwich_angle_deg: float | tuple[float, float] = 0.0,
                 epoch_offset_days: float | tuple[float, float] = 0.0,
                 f107: float | tuple[float, float] = 70.0,
                 ap: float | tuple[float, float] = 5.0,
                 field_model: str = "igrf13", atmosphere: str = "nrlmsise00",
                 epoch: str = "2024-01-01T00:00:00"):
        self._setup(render_mode, EnvConfig,
                    {k: v for k, v in locals().items() if k in CONFIG_FIELDS})

    def _setup(self, render_mode, config_class, kwargs):
        EzPickle.__init__(self, render_mode, **kwargs)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode = {render_mode!r}; valid: None, "
                             f"{', '.join(map(repr, self.metadata['render_modes']))}")
        self.config = config_class(**kwargs)
        self.render_mode = render_mode
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        self.observation_space = spaces.Box(*self.config.observation_bounds, dtype=np.float32)
        self._batch = EpisodeBatch(self.config, 1)
        self._history: list[tuple[float, float, float, float]] = []
        self._done = True
        self._window = None

    # Pickling: the constructor's arguments (EzPickle) plus the episode's state through
    # the Simulator's public snapshot, so a clone continues the episode identically.
    def __getstate__(self):
        state = EzPickle.__getstate__(self)
        state.update(np_random=self._np_random, batch=self._batch.snapshot(),
                     history=self._history, done=self._done)
        return state

    def __setstate__(self, state):
        EzPickle.__setstate__(self, state)
        self._np_random = state["np_random"]
        self._batch.restore(state["batch"])
        self._history = state["history"]
        self._done = state["done"]

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._batch.reset([0], [self.np_random], options)
        self._done = False
        self._history = [self._sample()]
        if self.render_mode == "human":
            self.render()
        return self._batch.out.obs[0].copy(), self._batch.info(0)

    def _sample(self):
        info = self._batch.out.info[0]
        return (float(info[I_TIME_DAYS]), float(info[I_A_OSC]), float(info[I_THETA]),
                float(info[I_PHI]))

    def step(self, action):
        if self._done:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        out = self._batch.step_actions(check_actions(action, 1))
        terminated = bool(out.terminated[0])
        truncated = bool(out.truncated[0])
        self._done = terminated or truncated
        if self.render_mode is not None:
            self._history.append(self._sample())
            if self.render_mode == "human":
                self.render()
        return (out.obs[0].copy(), float(out.rewards[0]), terminated, truncated,
                self._batch.info(0))

    @property
    def simulator(self):
        """The underlying one-system ``Simulator`` (read it, do not step it directly)."""
        return self._batch.sim

    def render(self):
        if self.render_mode is None:
            return None
        from edt_gym.envs.render import HumanWindow, render_frame

        if self.render_mode == "rgb_array":
            return render_frame(self._batch.sim, self._history)
        if self._window is None:
            self._window = HumanWindow()
        self._window.show(render_frame(self._batch.sim, self._history))
        return None

    def close(self):
        if self._window is not None:
            self._window.close()
            self._window = None
        super().close()
