"""A perfect-model look-ahead over strategy 2's limit: how much sooner could strategy 2
deorbit if it knew which chi to fly next?

Every ``segment`` control periods, for each system, the look-ahead copies the simulator's
exact state into ``len(chis)`` copies, flies each under strategy 2 at one candidate chi
(the compiled law, the same model, field, atmosphere and solar activity as the flight)
for ``horizon`` orbits, and picks the chi whose copy took the most energy out of the orbit
(ended at the lowest osculating semi-major axis: every copy ends at the same time and
nearly the same place, so J2's short-period terms are the same in all) while its
libration stayed within ``peak_deg`` (both angles, over the whole horizon) and ended with
the libration's energy h no higher than now, or than that of a pure roll of
``target_deg`` (2 sin^2; ``edt_gym.core.libration``), whichever is higher. Where no
candidate keeps both, it picks the one that ends with the least libration energy. Then it
flies that chi for the segment. (With only the peak bound, the most work over one orbit
pumps the libration to the bound within days, and from there every candidate breaks it:
held-out 07's deorbits took 1.6-1.8 times strategy 2's.)

Two options widen the search. ``constants`` adds candidates that hold a fraction of I_max
(of either sign: the reverse current too) for the segment. ``continuation_chi_deg`` flies
each candidate for the segment only and strategy 2 at that chi for the rest of the
horizon (a rollout of strategy 2: the choice is judged by what it leaves the base law).

It is an oracle, not a controller a tether could carry: it sees the future exactly (the
field, the density, its own chaotic libration). What it answers is whether a current law
of strategy 2's form, with the limit changed as the state goes, can deorbit sooner at a
lower peak than any fixed limit, the question behind the issue's "10 % sooner where the
switch binds" on held-out 07. A policy that learns it would be the next step.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from baselines.direct import DirectStrategy
from edt_gym.core import layout as L
from edt_gym.core.libration import libration_energy, roll_amplitude_energy
from edt_gym.core.propagate import direct_current

DEFAULT_CHIS_DEG = (5.0, 16.0, 24.0, 32.0, 40.0)
DEFAULT_PEAK_DEG = 36.0
DEFAULT_TARGET_DEG = 30.0
DEFAULT_SEGMENT = 12
"""Control periods between decisions (12 min at the paper's 60 s period)."""


def strategy2_row(chi_deg: float, max_current: float) -> np.ndarray:
    """The compiled loop's control row of strategy 2 at chi [deg] and I_0 = I_max, literal
    test (``baselines.direct.DirectStrategy``'s)."""
    return DirectStrategy("signed", max_current, chi_deg, "literal", max_current).control_row()


def _libration_energies(readout: np.ndarray) -> np.ndarray:
    """(N,) h (``edt_gym.core.libration.libration_energy``) of each row of a readout."""
    return np.array([libration_energy(o[L.O_THETA], o[L.O_PHI], o[L.O_THETA_DOT],
                                      o[L.O_PHI_DOT], o[L.O_OMEGA_ORBIT]) for o in readout])


def row_currents(readout: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """(N,) the currents that control rows (N, N_CONTROL) set at a period's start from a
    readout (N, N_OUT): the compiled loop's own function (``direct_current``), so that the
    flight is the look-ahead's copy."""
    o = readout
    return np.array([direct_current(r[L.C_KIND], r[L.C_CURRENT], r[L.C_CHI],
                                    r[L.C_SWITCH_TEST], x[L.O_THETA], x[L.O_PHI],
                                    x[L.O_THETA_DOT], x[L.O_PHI_DOT], x[L.O_EMF],
                                    x[L.O_B_THETA], x[L.O_B_PHI])
                     for r, x in zip(rows, o)])


def _repeated(snapshot, m: int):
    def rows(a):
        return np.repeat(a, m, axis=0)

    def each(t):
        return tuple(x for x in t for _ in range(m))

    return dataclasses.replace(
        snapshot, states=rows(snapshot.states), run=rows(snapshot.run),
        params=rows(snapshot.params), ctrl=rows(snapshot.ctrl),
        systems=each(snapshot.systems), orbits=each(snapshot.orbits),
        librations=each(snapshot.librations), environments=each(snapshot.environments),
        goal_altitudes=each(snapshot.goal_altitudes), field_end=rows(snapshot.field_end))


class LookaheadOracle:
    """Strategy 2 with its chi chosen by the perfect-model look-ahead (module docstring).
    A Python policy ``policy(sim) -> currents``: ``attach(sim)`` first (the campaign
    harness does), then one call per control period."""

    name = "look-ahead oracle"

    def __init__(self, peak_deg: float = DEFAULT_PEAK_DEG,
                 target_deg: float = DEFAULT_TARGET_DEG, chis_deg=DEFAULT_CHIS_DEG,
                 segment: int = DEFAULT_SEGMENT, horizon_orbits: float = 1.0,
                 constants=(), continuation_chi_deg: float | None = None):
        if not 0.0 < float(peak_deg) < 90.0:
            raise ValueError(f"peak_deg = {peak_deg!r} must be in (0, 90)")
        if not 0.0 < float(target_deg) <= float(peak_deg):
            raise ValueError(f"target_deg = {target_deg!r} must be in (0, peak_deg = "
                             f"{peak_deg!r}]")
        chis = tuple(float(c) for c in chis_deg)
        if not chis or not all(0.0 < c < 90.0 for c in chis):
            raise ValueError(f"chis_deg = {chis_deg!r}: one or more limits in (0, 90) deg")
        if isinstance(segment, bool) or not isinstance(segment, int) or segment < 1:
            raise ValueError(f"segment = {segment!r} must be an integer >= 1 (periods)")
        if not 0.0 < float(horizon_orbits) <= 10.0:
            raise ValueError(f"horizon_orbits = {horizon_orbits!r} must be in (0, 10]")
        constants = tuple(float(c) for c in constants)
        if not all(-1.0 <= c <= 1.0 for c in constants):
            raise ValueError(f"constants = {constants!r}: fractions of I_max in [-1, 1]")
        if continuation_chi_deg is not None and not 0.0 < float(continuation_chi_deg) < 90.0:
            raise ValueError(f"continuation_chi_deg = {continuation_chi_deg!r} must be in "
                             "(0, 90) or None")
        self.peak_deg = float(peak_deg)
        self.chis_deg = chis
        self.constants = constants
        self.continuation_chi_deg = None if continuation_chi_deg is None else \
            float(continuation_chi_deg)
        self.segment = segment
        self.horizon_orbits = float(horizon_orbits)
        self.target_deg = float(target_deg)
        self.energy_target = roll_amplitude_energy(self.target_deg)
        self._look = None

    def attach(self, sim):
        """Build the look-ahead batch: each of the flight's systems once per candidate."""
        from edt_gym.simulator import Simulator

        m = self.n_candidates

        def each(seq):
            return [x for x in seq for _ in range(m)]

        self._look = Simulator(system=each(sim.systems), orbit=each(sim.orbits),
                               libration=each(sim.librations),
                               environment=each(sim.environments),
                               settings=sim.settings,
                               goal_altitude=each(sim.goal_altitudes))
        self._rows = np.concatenate([self._candidate_rows(imax) for imax in sim.max_current])
        if self.continuation_chi_deg is not None:
            self._continuation = np.concatenate(
                [np.tile(strategy2_row(self.continuation_chi_deg, imax), (m, 1))
                 for imax in sim.max_current])
        self._pick = np.full(sim.n, len(self.chis_deg) // 2)
        self._period = 0
        self.choices = np.zeros((sim.n, m), dtype=np.int64)
        self.fallbacks = np.zeros(sim.n, dtype=np.int64)
        period = sim.settings.control_period
        orbit = 2.0 * math.pi / float(np.min(sim.readout()[:, L.O_OMEGA_ORBIT]))
        self.horizon = max(1, int(math.ceil(self.horizon_orbits * orbit / period)))

    @property
    def n_candidates(self) -> int:
        return len(self.chis_deg) + len(self.constants)

    def labels(self) -> list[str]:
        """The candidates' names, in their order."""
        return [f"chi {c:g}" for c in self.chis_deg] + \
            [f"I/I_max {c:+g}" for c in self.constants]

    def _candidate_rows(self, max_current: float) -> np.ndarray:
        # A held fraction of I_max is the direct strategies' 'always-on' kind (its chi
        # unused).
        return np.array([strategy2_row(c, max_current) for c in self.chis_deg] +
                        [DirectStrategy("always-on", c * max_current,
                                        max_current=max_current).control_row()
                         for c in self.constants])

    def _decide(self, sim):
        m = self.n_candidates
        now = _libration_energies(sim.readout())
        limit = np.repeat(np.maximum(now, self.energy_target), m)
        snap = _repeated(sim.snapshot(), m)
        snap.run[:, L.R_MAX_THETA] = 0.0
        snap.run[:, L.R_MAX_PHI] = 0.0
        snap.run[:, L.R_WORK] = 0.0
        snap.ctrl[:] = self._rows
        self._look.restore(snap)
        if self.continuation_chi_deg is None:
            self._look.advance(self.horizon)
        else:
            # The candidate for the segment, then the base law: a rollout of it.
            self._look.advance(min(self.segment, self.horizon))
            self._look.set_control(self._continuation)
            self._look.advance(max(0, self.horizon - self.segment))
        run = np.array(self._look.run_record)
        out = self._look.readout()
        # Not the simulator's Lorentz work, which is F_L . v_rel: on near-polar orbits
        # the co-rotation term it holds is several per cent of the orbit's energy.
        work = -out[:, L.O_A_OSC]
        peak = np.maximum(run[:, L.R_MAX_THETA], run[:, L.R_MAX_PHI])
        tumbled = run[:, L.R_STATUS] == L.STATUS_TUMBLED
        energy = _libration_energies(out)
        kept = ~tumbled & (peak <= math.radians(self.peak_deg)) & \
            (energy <= limit)
        score = np.where(kept, work, -np.inf).reshape(-1, m)
        calm = np.where(tumbled, np.inf, energy).reshape(-1, m)
        any_kept = np.isfinite(score).any(axis=1)
        pick = np.where(any_kept, score.argmax(axis=1), calm.argmin(axis=1))
        running = sim.running
        self.choices[np.flatnonzero(running), pick[running]] += 1
        self.fallbacks += running & ~any_kept
        self._pick = pick

    def __call__(self, sim) -> np.ndarray:
        if self._look is None:
            self.attach(sim)
        if self._period % self.segment == 0:
            self._decide(sim)
        self._period += 1
        m = self.n_candidates
        return row_currents(sim.readout(), self._rows[np.arange(sim.n) * m + self._pick])

    def summary(self) -> dict:
        """The share of decisions per candidate chi and of fallbacks, over the batch."""
        total = max(1, int(self.choices.sum()))
        return {"candidates": self.labels(), "chis_deg": list(self.chis_deg),
                "constants": list(self.constants),
                "continuation_chi_deg": self.continuation_chi_deg,
                "chosen_share": [float(c) for c in self.choices.sum(axis=0) / total],
                "fallback_share": float(self.fallbacks.sum() / total),
                "peak_deg": self.peak_deg, "target_deg": self.target_deg,
                "segment": self.segment, "horizon_periods": self.horizon}
