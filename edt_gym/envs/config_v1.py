"""EDTDeorbit-v1's configuration: v0's arguments plus the whole system, each a number or a
(low, high) range drawn per episode from the env's generator, checked against physics at
construction (the tether's end above the atmosphere model's floor down to the lowest goal,
masses positive, the goal below the start)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from edt_gym.actions import ACTION_FRAMES, authority_energy_cap, inclination_energy_cap
from edt_gym.constants import R_EARTH
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.envs.core import (
    EnvConfig,
    EpisodeDraw,
    draw_environment,
    draw_libration,
    loguniform,
    uniform,
)
from edt_gym.envs.reward import (
    DEORBIT_SCALINGS,
    authority_faded_scale,
    dipole_deorbit_scale,
)
from edt_gym.observation import (
    HIGH_V1,
    HIGH_V1_CHI,
    LOW_V1,
    LOW_V1_CHI,
    N_OBS_V1,
    N_OBS_V1_CHI,
    control_authority,
    high_authority_share,
    static_features,
)
from edt_gym.params import (
    ATMOSPHERE_FLOOR,
    InitialOrbit,
    TetherSystem,
    check_bool,
    check_choice,
)

MAX_HIGH_AUTHORITY_TRIES = 100_000
"""Redraws of one episode's system before a high-authority floor is declared out of reach."""


@dataclass(frozen=True)
class EnvConfigV1(EnvConfig):
    """Every tunable of EDTDeorbit-v1 (``EDTDeorbitEnvV1``'s docstring is the manual)."""

    max_current: float | tuple = 0.1
    """[A] I_max, or a (low, high) range."""
    initial_altitude: float | tuple = 500.0e3
    """[m] the start: semi-major axis minus R_E, or a range."""
    main_mass: float | tuple = 600.0
    """[kg] m_M, or a range."""
    sub_mass: float | tuple = 0.8
    """[kg] m_S, or a range."""
    tether_length: float | tuple = 1000.0
    """[m] l, or a range."""
    tether_linear_density: float | tuple = 1.0e-3
    """[kg/m], or a range."""
    tether_diameter: float | tuple = 0.69e-3
    """[m], or a range."""
    goal_drop: float | tuple = 50.0e3
    """[m] the goal below the start (the goal's semi-major axis is the start's minus it)."""
    eccentricity: float | tuple = 0.0
    """[-] of the initial orbit, or a range."""
    arg_perigee_deg: float | tuple = 0.0
    """[deg] argument of perigee, or a range."""
    start_progress: float | tuple = 0.0
    """[-] fraction of the drop already flown at the start (training episodes of a few
    days see the whole way down when it is drawn in [0, 0.9]); 0 at evaluation."""
    action_frame: str = "current"  # a field here, where v0's EnvConfig has a property
    """How an action a becomes the current (``edt_gym.actions``): 'current', I = a I_max;
    'emf', I = a I_max sgn(E_m)."""
    libration_energy_weight: float = 0.0
    """The reward's libration-energy shaping: minus this times each step's increase of the
    libration energy h (``edt_gym.envs.reward.libration_energy``); 0: none."""
    libration_energy_threshold_deg: float = 0.0
    """[deg] the shaping charges only the energy above that of a pure pitch libration of this
    amplitude (h_0 = 1.5 sin^2); 0: all of it."""
    high_authority_fraction: float = 0.0
    """The fraction of episodes whose system is redrawn (from the same ranges) until its
    control authority C_u I_max is at least ``high_authority_min``: the ranges' draws
    reach C_u I_max > 2, where the Lorentz torque at full current overpowers the gravity
    gradient, in only a few per cent of the episodes. 0: every system as drawn."""
    high_authority_min: float = 1.0
    """[-] the least C_u I_max of those episodes' systems."""
    switch_chi_deg: float | tuple = 0.0
    """[deg] the paper's energy switch on the agent's current (MODEL.md section 8, the
    physical test; ``edt_gym.actions.energy_switch``): the current passes while |theta|
    and |phi| are within this limit, and outside it only while its torque takes energy
    out of the libration; or a range in (0, 90), the limit drawn per episode. An agent
    trained so flies behind the same switch (the campaigns' ``shield:CHI:AGENT``). 0: no
    switch, the current as the action asks."""
    switch_energy_cap_deg: float = 0.0
    """[deg] the switch's energy cap (``edt_gym.actions.energy_switch``): a current whose
    torque would add energy to the libration is withheld, inside chi too, while the
    libration's energy h is at or above that of a pure pitch libration of this amplitude
    (1.5 sin^2). The campaigns' ``cap:DEG:shield:CHI:AGENT``. 0: no cap. Needs a switch."""
    switch_energy_cap_high_authority: bool = False
    """The cap only where the Lorentz torque can overpower the gravity gradient
    (``edt_gym.actions.authority_energy_cap`` of the episode's C_u I_max: none at or below
    1, the whole cap from 2, between them falling from the separatrix's energy). Needs a
    switch_energy_cap_deg."""
    switch_energy_cap_low_authority_deg: float = 0.0
    """[deg] with switch_energy_cap_high_authority, the cap where C_u I_max <= 1 (0: none),
    from which the cap falls to switch_energy_cap_deg over 1-2."""
    switch_energy_cap_low_inclination_deg: float = 0.0
    """[deg] with switch_energy_cap_high_authority, the high-authority cap on orbits within
    30 deg of the equatorial plane (0: switch_energy_cap_deg at every inclination), from
    which it falls to switch_energy_cap_deg over 30-60 deg
    (``edt_gym.actions.inclination_energy_cap``)."""
    observe_switch_chi: bool = False
    """Append the episode's switch limit to the observation (index 21, chi / 30 deg), so
    that one policy trained over a range of limits can be flown behind the one a user
    picks. Needs a switch."""
    deorbit_scaling: str = "none"
    """The factor on the reward's deorbit term per episode: 'none' (1, as v0), 'dipole'
    (``edt_gym.envs.reward.dipole_deorbit_scale`` of the episode's inclination: every
    inclination's deorbit reward on the scale of an equatorial one's) or
    'dipole_low_authority' (that scale faded to 1 as C_u I_max goes from 1 to 2:
    ``authority_faded_scale``)."""
    tumble_penalty_scaled: bool = False
    """The tumble penalty times the episode's deorbit scale, so that a tumble costs the same
    in units of the scaled deorbit reward at every inclination. Needs a deorbit_scaling."""
    libration_energy_high_authority: bool = False
    """The libration-energy shaping only where the Lorentz torque can overpower the gravity
    gradient: its weight times ``edt_gym.observation.high_authority_share`` of the
    episode's C_u I_max (none at or below 1, all of it from 2). Needs a
    libration_energy_weight."""
    log_uniform: tuple = ()
    """Names of the ranges drawn log-uniformly (uniformly in their logarithm) instead of
    uniformly: any of LOG_UNIFORM_FIELDS. A range over a decade or more drawn uniformly
    almost never visits its low end (light sub-satellites, short tethers), where the
    control authority C_u I_max is largest."""

    NUMBERS: ClassVar[dict] = dict(
        {k: v for k, v in EnvConfig.NUMBERS.items()
         if k not in ("max_current", "initial_altitude")},
        libration_energy_weight=(0.0, 1e6, False),
        libration_energy_threshold_deg=(0.0, 89.0, False),
        high_authority_fraction=(0.0, 1.0, False),
        high_authority_min=(0.0, 100.0, True),
        switch_energy_cap_deg=(0.0, 89.0, False),
        switch_energy_cap_low_authority_deg=(0.0, 89.0, False),
        switch_energy_cap_low_inclination_deg=(0.0, 89.0, False))
    PAIRS: ClassVar[dict] = dict(
        EnvConfig.PAIRS, max_current=(0.0, 10.0), initial_altitude=(200.0e3, 2000.0e3),
        main_mass=(1.0, 1.0e5), sub_mass=(0.01, 1.0e5), tether_length=(10.0, 1.0e5),
        tether_linear_density=(1.0e-5, 1.0), tether_diameter=(1.0e-5, 0.1),
        goal_drop=(1.0e3, 1.0e6), eccentricity=(0.0, 0.1), arg_perigee_deg=(-360.0, 360.0),
        start_progress=(0.0, 0.95), epoch_offset_days=(0.0, 60000.0),
        switch_chi_deg=(0.0, 90.0))

    LOG_UNIFORM_FIELDS: ClassVar[tuple] = (
        "main_mass", "sub_mass", "tether_length", "tether_linear_density", "tether_diameter",
        "max_current", "goal_drop")

    def __post_init__(self):
        super().__post_init__()
        check_choice("action_frame", self.action_frame, ACTION_FRAMES)
        check_choice("deorbit_scaling", self.deorbit_scaling, DEORBIT_SCALINGS)
        object.__setattr__(self, "tumble_penalty_scaled",
                           check_bool("tumble_penalty_scaled", self.tumble_penalty_scaled))
        object.__setattr__(self, "libration_energy_high_authority",
                           check_bool("libration_energy_high_authority",
                                      self.libration_energy_high_authority))
        if self.libration_energy_high_authority and self.libration_energy_weight == 0.0:
            raise ValueError("libration_energy_high_authority = True needs a shaping to "
                             "fade: libration_energy_weight > 0")
        if self.tumble_penalty_scaled and self.deorbit_scaling == "none":
            raise ValueError("tumble_penalty_scaled = True needs a deorbit scale: "
                             f"deorbit_scaling in {DEORBIT_SCALINGS[1:]}")
        lo, hi = self.switch_chi_deg
        if hi > 0.0 and not 0.0 < lo <= hi < 90.0:
            raise ValueError(f"switch_chi_deg = {self.switch_chi_deg!r}: the switch's limit "
                             "must lie in (0, 90) deg (0 alone: no switch)")
        if self.switch_energy_cap_deg > 0.0 and hi == 0.0:
            raise ValueError(f"switch_energy_cap_deg = {self.switch_energy_cap_deg:g} needs a "
                             "switch to cap: switch_chi_deg in (0, 90) deg, a number or a "
                             "range")
        object.__setattr__(self, "switch_energy_cap_high_authority",
                           check_bool("switch_energy_cap_high_authority",
                                      self.switch_energy_cap_high_authority))
        if self.switch_energy_cap_high_authority and self.switch_energy_cap_deg == 0.0:
            raise ValueError("switch_energy_cap_high_authority = True needs a cap to fade: "
                             "switch_energy_cap_deg in (0, 89] deg")
        if self.switch_energy_cap_low_authority_deg > 0.0 and \
                not self.switch_energy_cap_high_authority:
            raise ValueError(
                f"switch_energy_cap_low_authority_deg = "
                f"{self.switch_energy_cap_low_authority_deg:g} is the high-authority cap's "
                "level where C_u I_max <= 1: it needs switch_energy_cap_high_authority = True")
        if self.switch_energy_cap_low_inclination_deg > 0.0 and \
                not self.switch_energy_cap_high_authority:
            raise ValueError(
                f"switch_energy_cap_low_inclination_deg = "
                f"{self.switch_energy_cap_low_inclination_deg:g} is the high-authority cap's "
                "level near the equator: it needs switch_energy_cap_high_authority = True")
        object.__setattr__(self, "observe_switch_chi",
                           check_bool("observe_switch_chi", self.observe_switch_chi))
        if self.observe_switch_chi and hi == 0.0:
            raise ValueError("observe_switch_chi = True needs a switch: switch_chi_deg in "
                             "(0, 90) deg, a number or a range")
        names = (self.log_uniform,) if isinstance(self.log_uniform, str) else self.log_uniform
        try:
            names = tuple(names)
        except TypeError:
            raise ValueError(f"log_uniform = {self.log_uniform!r} must be a list of names; "
                             f"valid: {', '.join(self.LOG_UNIFORM_FIELDS)}") from None
        unknown = [n for n in names if n not in self.LOG_UNIFORM_FIELDS]
        if unknown:
            raise ValueError(f"log_uniform = {list(names)!r}: {unknown} cannot be drawn "
                             f"log-uniformly; valid: {', '.join(self.LOG_UNIFORM_FIELDS)}")
        object.__setattr__(self, "log_uniform", names)
        if self.high_authority_fraction > 0.0:
            self._check_high_authority_reachable()
        if self.max_current[0] <= 0.0:
            raise ValueError(f"max_current = {self.max_current!r}: I_max must be > 0")
        floor = ATMOSPHERE_FLOOR[self.atmosphere]
        # The lowest point any draw can reach: the lowest goal's perigee with the most
        # eccentric orbit, less the longest tether (either end may swing below).
        lowest = (R_EARTH + self.initial_altitude[0] - self.goal_drop[1]) * \
            (1.0 - self.eccentricity[1]) - R_EARTH - self.tether_length[1]
        if lowest < floor:
            raise ValueError(
                f"initial_altitude {self.initial_altitude}, goal_drop {self.goal_drop}, "
                f"eccentricity {self.eccentricity} and tether_length {self.tether_length} "
                f"can take the tether's end to {lowest / 1e3:.0f} km, below the floor of "
                f"atmosphere model {self.atmosphere!r} ({floor / 1e3:.0f} km); valid: "
                "(R_E + lowest start - largest drop)(1 - largest e) - R_E - longest tether "
                f">= {floor / 1e3:.0f} km")

    def _control_authority_bound(self) -> float:
        """The largest C_u I_max the system ranges allow (C_u falls with m_S and rises
        with m_M, I_max scales it, and the tether's mass only lowers it)."""
        extreme = TetherSystem(main_mass=self.main_mass[1], sub_mass=self.sub_mass[0],
                               tether_length=self.tether_length[0],
                               tether_linear_density=self.tether_linear_density[0],
                               tether_diameter=self.tether_diameter[0],
                               max_current=self.max_current[1])
        return control_authority(extreme)

    def _check_high_authority_reachable(self):
        bound = self._control_authority_bound()
        if bound < 1.05 * self.high_authority_min:
            raise ValueError(
                f"high_authority_min = {self.high_authority_min}: the system ranges reach "
                f"C_u I_max = {bound:.3g} at most (lightest sub-satellite, heaviest main "
                "satellite, strongest current); valid: high_authority_min < "
                f"{bound / 1.05:.3g}, or wider ranges")

    @property
    def n_obs(self) -> int:
        return N_OBS_V1_CHI if self.observe_switch_chi else N_OBS_V1

    @property
    def observation_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return (LOW_V1_CHI, HIGH_V1_CHI) if self.observe_switch_chi else (LOW_V1, HIGH_V1)

    @property
    def energy_floor(self) -> float:
        return pitch_amplitude_energy(self.libration_energy_threshold_deg)

    @property
    def switch_energy_cap(self) -> float:
        return pitch_amplitude_energy(self.switch_energy_cap_deg)

    def episode_energy_cap(self, draw: EpisodeDraw) -> float:
        if self.switch_energy_cap_high_authority:
            # From C_u I_max as the observation carries it (float32), so that a shield
            # reading the observation caps float for float as training did.
            # The inclination's cosine as the observation's index 17 carries it at the start
            # (float32); the shield reads it from every observation, the osculating one,
            # which drifts by hundredths of a degree: the two caps agree exactly outside
            # the fade's 30-60 deg.
            cos_inclination = float(np.float32(math.cos(math.radians(
                draw.orbit.inclination_deg))))
            cap = inclination_energy_cap(
                self.switch_energy_cap, cos_inclination,
                pitch_amplitude_energy(self.switch_energy_cap_low_inclination_deg))
            return authority_energy_cap(
                cap, float(np.float32(control_authority(draw.system))),
                pitch_amplitude_energy(self.switch_energy_cap_low_authority_deg))
        return self.switch_energy_cap

    def deorbit_scale(self, draw: EpisodeDraw) -> float:
        if self.deorbit_scaling == "none":
            return 1.0
        scale = dipole_deorbit_scale(math.radians(draw.orbit.inclination_deg))
        if self.deorbit_scaling == "dipole_low_authority":
            return authority_faded_scale(scale, control_authority(draw.system))
        return scale

    def episode_energy_weight(self, draw: EpisodeDraw) -> float:
        if self.libration_energy_high_authority:
            return self.libration_energy_weight * high_authority_share(
                control_authority(draw.system))
        return self.libration_energy_weight

    def episode_tumble_penalty(self, draw: EpisodeDraw) -> float:
        if self.tumble_penalty_scaled:
            return self.tumble_penalty * self.deorbit_scale(draw)
        return self.tumble_penalty

    def draw(self, rng: np.random.Generator) -> EpisodeDraw:
        """One episode: the system, orbit, libration, environment and goal, all drawn.

        The design (system, altitudes, eccentricity) is drawn first, then v0's draws in
        v0's order: with the design fixed (no draws), a v1 draw is the v0 draw of the same
        generator."""
        def draw(name):
            return (loguniform if name in self.log_uniform else uniform)(getattr(self, name), rng)

        def draw_system():
            return TetherSystem(main_mass=draw("main_mass"), sub_mass=draw("sub_mass"),
                                tether_length=draw("tether_length"),
                                tether_linear_density=draw("tether_linear_density"),
                                tether_diameter=draw("tether_diameter"),
                                max_current=draw("max_current"))

        # No generator draw for the coin when the fraction is 0: such configurations keep
        # their draws as before the option existed.
        high = self.high_authority_fraction > 0.0 and rng.random() < self.high_authority_fraction
        system = draw_system()
        tries = 1
        while high and control_authority(system) < self.high_authority_min:
            if tries == MAX_HIGH_AUTHORITY_TRIES:
                raise ValueError(
                    f"high_authority_min = {self.high_authority_min}: no system of the "
                    f"ranges reached it in {tries} draws; valid: a lower floor or wider "
                    "ranges")
            system = draw_system()
            tries += 1
        start = uniform(self.initial_altitude, rng)
        drop = draw("goal_drop")
        altitude = start - uniform(self.start_progress, rng) * drop
        eccentricity = uniform(self.eccentricity, rng)
        argp = uniform(self.arg_perigee_deg, rng)
        libration = draw_libration(self, rng, altitude)
        orbit = InitialOrbit(altitude=altitude, eccentricity=eccentricity,
                             inclination_deg=uniform(self.inclination_deg, rng),
                             arg_perigee_deg=argp,
                             true_anomaly_deg=uniform(self.arg_latitude_deg, rng) - argp)
        environment = draw_environment(self, rng)
        # Drawn last (and only from a range), so fixed limits keep every other draw.
        chi = math.radians(uniform(self.switch_chi_deg, rng))
        return EpisodeDraw(system, orbit, libration, environment, start - drop, drop, chi)

    def static_features(self, draws) -> np.ndarray:
        """(len(draws), N_FEATURES) the per-episode observation entries."""
        return np.array([static_features(d.system, d.environment, d.drop, d.switch_chi)
                         for d in draws])
