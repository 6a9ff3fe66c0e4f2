"""EDTDeorbit-v1: any tether, orbit and launch date, drawn per episode; the observation
carries what a policy needs to act on a system it never saw."""

from __future__ import annotations

from dataclasses import fields

from edt_gym.envs.config_v1 import EnvConfigV1
from edt_gym.envs.deorbit import EDTDeorbitEnv
from edt_gym.performance import DEFAULT_DEORBIT_WEIGHT

CONFIG_FIELDS_V1 = tuple(f.name for f in fields(EnvConfigV1))

Range = float | tuple[float, float]


class EDTDeorbitEnvV1(EDTDeorbitEnv):
    """
    ## Description

    EDTDeorbit-v0's problem (the full model of docs/model.md; the agent sets the tether
    current every 60 s to bring the semi-major axis down to a goal without tumbling) for
    any electrodynamic tether: the main and sub-satellite masses, the tether's length,
    linear density and diameter, the largest current I_max, the start altitude and the
    goal below it, the inclination (0-175 deg, retrograde included), the eccentricity, the
    epoch (any date of the field model's span) and the solar activity are each a number or
    a (low, high) range drawn per episode from `self.np_random`. A single policy trained
    over these ranges (domain randomisation) is meant for designs it never saw.

    ## Action Space

    `Box(-1, 1, (1,), float32)`: the current over the episode's I_max, held for the 60 s
    step; with `action_frame="emf"`, the current over I_max sgn(E_m) (a = 1 always a
    drag: `edt_gym.actions`). Outside [-1, 1] or non-finite raises `ValueError`. With
    `switch_chi_deg` > 0 the paper's energy switch, decided on the observation the agent
    saw, sets the current to 0 outside that libration limit unless it damps; given as a
    (low, high) range, the limit is drawn per episode. With `switch_energy_cap_deg` > 0 it
    also sets to 0, inside the limit too, every current that would pump a libration whose
    energy has reached the cap; with `switch_energy_cap_high_authority`, only on systems
    whose C_u I_max is above 1 (the whole cap from 2).

    ## Observation Space

    `Box(low, high, (21,), float32)`: v0's 14 entries (`EDTDeorbitEnv`'s table), with
    index 12 measured against this episode's drop, and seven more
    (`edt_gym.observation`, each of order one):

    | index | meaning | min | max |
    |---|---|---|---|
    | 0-11, 13 | as v0 (libration, rates, field, E_m, switch terms, u, last current) | | |
    | 12 | (a - a_goal) / (the drop from start to goal): 1 at the start, 0 at the goal | -20 | 20 |
    | 14 | C_u I_max: the Lorentz torque at full current per gravity-gradient stiffness, C_u = mu_m (m_M - m_S) / (2 m m* mu) (paper's system: 0.88) | -50 | 50 |
    | 15 | I_max / 0.1 A | 0 | 100 |
    | 16 | I_max l / m over the paper system's (the deorbit authority) | 0 | 100 |
    | 17 | cos i | -1 | 1 |
    | 18 | omega_O over the circular orbital rate at 500 km | 0 | 5 |
    | 19 | F10.7 / 150 sfu | 0 | 3 |
    | 20 | e / 0.01 | 0 | 100 |
    | 21 | only with `observe_switch_chi`: the episode's switch limit chi / 30 deg | 0 | 3 |

    With `observe_switch_chi` the space is `Box(low, high, (22,), float32)`.

    ## Rewards

    As v0 (`reward="paper"` or `"hinge"`, every term in `info`); the deorbit term is
    scaled by the episode's own I_max. With `libration_energy_weight` w > 0, plus
    `info["libration_energy"]` = -w (h' - h), h the libration's Jacobi energy
    (`edt_gym.envs.reward`): a shaping that charges each step with the energy it pumps
    into the libration (potential-based but for the discount on the next state's
    potential, which leaves a small state cost on h: see `edt_gym.envs.reward`). With
    `libration_energy_threshold_deg` > 0, only the energy above that of a pitch libration
    of that amplitude is charged (h replaced by max(0, h - 1.5 sin^2 amplitude)).
    With `deorbit_scaling="dipole"` the deorbit term is multiplied by the episode's
    `edt_gym.envs.reward.dipole_deorbit_scale` (1 / the RMS orbit-normal component of a
    10 deg tilted dipole: 1.02 at the equator, 8.1 at 90 deg), so that a policy trained
    over all inclinations trades deorbit speed against libration on one scale
    (`"dipole_low_authority"`: faded back to 1 as C_u I_max goes from 1 to 2); with
    `tumble_penalty_scaled` the tumble penalty is multiplied by the same factor. With
    `libration_energy_high_authority` the shaping's weight is the episode's: w times
    `edt_gym.observation.high_authority_share` of its C_u I_max (0 at or below 1, 1 from 2).

    ## Starting State

    The system, orbit and environment drawn from the ranges; the libration as v0's
    (`libration_deg`, `libration_rate`). `start_progress` (a range, for training) starts
    that fraction of the drop lower, so that short episodes see the whole way down.

    ## Episode End

    As v0: terminated at the goal (R_E + initial altitude - goal drop, by `goal`'s
    definition) or on a tumble; truncated by the registration's `max_episode_steps`
    (EDTDeorbit-v1: 4320; EDTDeorbitFull-v1: 525600) and at the field model's span.

    ## Arguments

    v0's arguments (`max_current` and `initial_altitude` may now be ranges) and:

    | parameter | type | default | description |
    |---|---|---|---|
    | main_mass | float or (low, high) | 600 | m_M [kg] |
    | sub_mass | float or (low, high) | 0.8 | m_S [kg] |
    | tether_length | float or (low, high) | 1000 | l [m] |
    | tether_linear_density | float or (low, high) | 1e-3 | [kg/m] |
    | tether_diameter | float or (low, high) | 0.69e-3 | [m] |
    | goal_drop | float or (low, high) | 50e3 | the goal below the start [m] |
    | eccentricity | float or (low, high) | 0 | initial eccentricity, up to 0.1 |
    | arg_perigee_deg | float or (low, high) | 0 | argument of perigee [deg] |
    | start_progress | float or (low, high) | 0 | fraction of the drop flown at the start |
    | log_uniform | list of names | () | ranges drawn uniformly in their logarithm (masses, tether, I_max, goal_drop) |
    | libration_energy_weight | float | 0 | the reward's shaping on the libration energy |
    | libration_energy_threshold_deg | float | 0 | pitch amplitude [deg, 0-89] whose energy the shaping leaves free |
    | high_authority_fraction | float | 0 | fraction [0-1] of episodes whose system is redrawn until C_u I_max >= high_authority_min |
    | high_authority_min | float | 1 | the least C_u I_max of those systems (below what the ranges can reach) |
    | action_frame | str | "current" | "current": I = a I_max; "emf": I = a I_max sgn(E_m); "tilt": I = clip(f + a, -1, 1) I_max sgn(E_m), f the tilt hold's drag fraction on the observation (``edt_gym.actions.tilt_fraction``): a residual on it; "tilt_wide": I = clip(f + 2 a, -1, 1) I_max sgn(E_m), every current within reach from every f |
    | switch_chi_deg | float or (low, high) | 0 | the paper's energy switch [deg, 0-90] on the current (0: none); a range is drawn per episode (also a reset option) |
    | observe_switch_chi | bool | False | append the episode's switch limit to the observation (index 21) |
    | deorbit_scaling | str | "none" | "none", "dipole" or "dipole_low_authority": the deorbit reward's factor per episode |
    | tumble_penalty_scaled | bool | False | the tumble penalty times the same factor |
    | libration_energy_high_authority | bool | False | the shaping only where C_u I_max > 1 (all of it from 2) |
    | switch_energy_cap_deg | float | 0 | the switch's energy cap [deg, 0-89, as a pure pitch amplitude]: a current that would add energy to the libration is withheld, inside chi too, while the libration's energy is at or above it (0: none; needs a switch) |
    | switch_energy_cap_high_authority | bool | False | the cap only where C_u I_max > 1 (all of it from 2; between, from the separatrix's energy down to the cap) |
    | switch_energy_cap_low_authority_deg | float | 0 | with the high-authority cap, the cap [deg] where C_u I_max <= 1 (0: none), from which it falls to switch_energy_cap_deg over 1-2 |
    | switch_energy_cap_low_inclination_deg | float | 0 | with the high-authority cap, its level [deg] on orbits within 30 deg of the equatorial plane (0: switch_energy_cap_deg everywhere), falling to switch_energy_cap_deg over 30-60 deg |

    Every range is checked against physics at construction: positive masses, the goal
    below the start, and the tether's end above the atmosphere model's floor down to the
    lowest goal (the lowest start less the largest drop, at the largest eccentricity, less
    the longest tether).

    ## Version History

    - v1 (later additions; without them observations, rewards and draws are as before):
      `log_uniform`, ranges drawn log-uniformly; `libration_energy_weight`, the
      libration-energy shaping (and `info["libration_energy"]`, 0 without it, in v0 too);
      `action_frame`, the action as a fraction of the drag current I_max sgn(E_m);
      `libration_energy_threshold_deg`, the energy the shaping leaves free;
      `high_authority_fraction` and `high_authority_min`, more episodes where the Lorentz
      torque overpowers the gravity gradient; `switch_chi_deg`, the agent's current
      behind the paper's energy switch (index 13 shows the current that flowed), then as
      a range drawn per episode, and `observe_switch_chi`, that limit as index 21 (a
      22-entry observation; without it the 21 entries are as before); `deorbit_scaling`,
      the deorbit reward on one scale over inclinations, and `tumble_penalty_scaled`;
      `libration_energy_high_authority`, the shaping faded out where the gravity gradient
      is the stiffer; `switch_energy_cap_deg`, the switch's energy cap, and
      `switch_energy_cap_high_authority`, that cap faded out where the gravity gradient is
      the stiffer, and `switch_energy_cap_low_authority_deg`, a wider cap there;
      `switch_energy_cap_low_inclination_deg`, a wider high-authority cap near the equator;
      `action_frame="tilt"`, the action as a residual on the tilt hold's drag fraction;
      `action_frame="tilt_wide"`, that residual doubled, so that a reversal is within reach.
    - v1: the whole system, orbit, epoch and solar activity as per-episode ranges; seven
      observation entries appended (14-20) and index 12 measured against the episode's
      drop instead of 100 km; the goal a drop below the start. v0 is unchanged.
    - v0: the paper's system (`EDTDeorbitEnv`).
    """

    def __init__(self, render_mode: str | None = None, *, max_current: Range = 0.1,
                 deorbit_weight: float = DEFAULT_DEORBIT_WEIGHT, reward: str = "paper",
                 hinge_limit_deg: float = 45.0, hinge_weight: float = 20.0,
                 tumble_penalty: float = 100.0, goal: str = "osculating",
                 initial_altitude: Range = 500.0e3, inclination_deg: Range = 44.0,
                 libration_deg: Range = 0.0, libration_rate: Range = 0.0,
                 arg_latitude_deg: Range = 0.0, greenwich_angle_deg: Range = 0.0,
                 epoch_offset_days: Range = 0.0, f107: Range = 70.0, ap: Range = 5.0,
                 field_model: str = "igrf13", atmosphere: str = "nrlmsise00",
                 epoch: str = "2024-01-01T00:00:00", main_mass: Range = 600.0,
                 sub_mass: Range = 0.8, tether_length: Range = 1000.0,
                 tether_linear_density: Range = 1.0e-3, tether_diameter: Range = 0.69e-3,
                 goal_drop: Range = 50.0e3, eccentricity: Range = 0.0,
                 arg_perigee_deg: Range = 0.0, start_progress: Range = 0.0,
                 log_uniform: tuple[str, ...] = (), libration_energy_weight: float = 0.0,
                 libration_energy_threshold_deg: float = 0.0, action_frame: str = "current",
                 high_authority_fraction: float = 0.0, high_authority_min: float = 1.0,
                 switch_chi_deg: Range = 0.0, observe_switch_chi: bool = False,
                 deorbit_scaling: str = "none", tumble_penalty_scaled: bool = False,
                 libration_energy_high_authority: bool = False,
                 switch_energy_cap_deg: float = 0.0,
                 switch_energy_cap_high_authority: bool = False,
                 switch_energy_cap_low_authority_deg: float = 0.0,
                 switch_energy_cap_low_inclination_deg: float = 0.0):
        self._setup(render_mode, EnvConfigV1,
                    {k: v for k, v in locals().items() if k in CONFIG_FIELDS_V1})
