"""The pitch's own energy cap (edt_gym.actions.pitch_capped_energy_switch, the shield's
pitch_cap_deg, the campaigns' pitch:DEG: specs): on hand-made observations against its rule
written out, and flown against an independent numpy law on the simulator's readout."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agents.shield import SwitchShield
from baselines.direct import FullCandidate
from campaigns import CampaignSpec, Case, run_campaign
from campaigns.policies import build, describe, unwrap
from edt_gym import InitialOrbit, Simulator
from edt_gym.actions import energy_switch, pitch_capped_energy_switch
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.observation import ANGLE_SCALE, N_OBS
from edt_gym.simulator import READOUT_COLUMNS as COL


def _observations(n, seed=0):
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(n, N_OBS))
    obs[:, 0:2] = rng.uniform(-0.4, 0.4, size=(n, 2))  # angles over +-36 deg
    obs[:, 2:4] *= 0.5
    return obs.astype(np.float32)


def _pitch_energy(theta, theta_rate):
    """h of the pitch alone, written out: the libration's Jacobi integral with the roll at
    rest in the vertical (1.5 sin^2 of a pure pitch amplitude)."""
    return 0.5 * theta_rate ** 2 + 1.5 * np.sin(theta) ** 2


def test_the_pitch_cap_withholds_what_pumps_the_pitch_at_or_above_it():
    """A current passes the pitch-capped switch exactly when it passes the plain switch
    (chi and the whole libration's cap) and, where the pitch's own energy is at or above
    its cap, takes energy out of the pitch (c b_theta theta' < 0), whatever it does to the
    roll; a zero pitch cap is the plain switch."""
    n = 4000
    obs = _observations(n)
    c = np.where(np.arange(n) % 2, 1.0, -1.0)
    chis = np.full(n, math.radians(30.0))
    caps = np.full(n, pitch_amplitude_energy(40.0))
    pitch_cap = pitch_amplitude_energy(15.0)
    got = pitch_capped_energy_switch(c, obs, chis, caps, np.full(n, pitch_cap))
    plain = energy_switch(c, obs, chis, caps)
    theta = obs[:, 0].astype(float) * ANGLE_SCALE
    h_pitch = _pitch_energy(theta, obs[:, 2].astype(float))
    pumps_pitch = c * obs[:, 8].astype(float) * obs[:, 2] >= 0
    rule = plain & ~(pumps_pitch & (h_pitch >= pitch_cap))
    np.testing.assert_array_equal(got, rule)
    # every branch is exercised: the plain switch withholding, the pitch cap withholding,
    # and currents passing above the pitch cap because they take energy out of the pitch
    for mask in (~plain, plain & pumps_pitch & (h_pitch >= pitch_cap),
                 plain & ~pumps_pitch & (h_pitch >= pitch_cap), plain & (h_pitch < pitch_cap)):
        assert mask.sum() > 100
    np.testing.assert_array_equal(
        pitch_capped_energy_switch(c, obs, chis, caps, np.zeros(n)), plain)


class ReadoutPitchCapped:
    """Strategy 2 behind both caps written out on the readout in float64 (an independent
    implementation): I_max sgn(E_m), withheld where it would add energy to a libration at
    or above the whole cap, or to a pitch at or above the pitch's cap. Its chi (89 deg) is
    beyond any angle the flight reaches, so the angle test never decides."""

    def __init__(self, cap_deg, pitch_cap_deg):
        self.cap = pitch_amplitude_energy(cap_deg)
        self.pitch_cap = pitch_amplitude_energy(pitch_cap_deg)

    def __call__(self, sim):
        r = sim.readout()
        c = np.sign(r[:, COL["emf"]]) * sim.max_current
        w = r[:, COL["omega_orbit"]]
        theta, phi = r[:, COL["theta"]], r[:, COL["phi"]]
        td, pd = r[:, COL["theta_dot"]] / w, r[:, COL["phi_dot"]] / w
        c2 = np.cos(phi) ** 2
        h = 0.5 * (td ** 2 * c2 + pd ** 2) - 0.5 * c2 * (1 + 3 * np.cos(theta) ** 2) + 2
        pumps = c * (r[:, COL["b_theta"]] * td + r[:, COL["b_phi"]] * pd) >= 0
        pumps_pitch = c * r[:, COL["b_theta"]] * td >= 0
        withheld = (pumps & (h >= self.cap)) | \
            (pumps_pitch & (_pitch_energy(theta, td) >= self.pitch_cap))
        return np.where(~withheld & sim.running, c, 0.0)


def test_pitch_capped_strategy_2_flies_as_the_rule_on_the_readout():
    """pitch:8:cap:20:strategy2:89 (the shield on FullCandidate, float32 observations) and
    the readout law above give the same currents, to 1e-12 A, over 0.3 day of a near-polar
    orbit (the paper's system at 97 deg); each cap withholds currents the other lets
    through (the flight differs from strategy 2 behind either cap alone)."""
    from campaigns.execute import PredictPolicy

    spec = "pitch:8:cap:20:strategy2:89"
    assert describe(spec).family == "strategy 2 (energy cap 20) (pitch cap 8)"
    assert describe(spec).parameter == 89.0
    runs = {}
    for name, policy in (("spec", PredictPolicy(build(spec, 0.1), 1)),
                         ("readout", ReadoutPitchCapped(20.0, 8.0)),
                         ("cap alone", PredictPolicy(build("cap:20:strategy2:89", 0.1), 1)),
                         ("pitch alone", PredictPolicy(build("pitch:8:strategy2:89", 0.1), 1))):
        sim = Simulator(orbit=InitialOrbit(inclination_deg=97.0))
        runs[name] = sim.run_deorbit(policy, max_days=0.3, record_interval=60.0,
                                     progress=False).history[0]
    a, b = runs["spec"], runs["readout"]
    assert np.max(np.abs(a["theta"])) < math.radians(89.0)
    np.testing.assert_allclose(a["current"], b["current"], rtol=0, atol=1e-12)
    assert 0.02 < np.mean(a["current"] == 0.0) < 0.98
    for alone in ("cap alone", "pitch alone"):
        assert np.mean(runs[alone]["current"] != a["current"]) > 0.01


def test_the_pitch_cap_changes_a_flight_only_where_it_binds():
    """Behind a pitch cap above any pitch the flight reaches the currents are the plain
    capped flight's, and behind a low one the pitch's peak is lower (the paper's system at
    97 deg over a day, strategy 2 at chi 45 behind the whole libration's cap at 40 deg)."""
    peaks = {}
    for spec in ("cap:40:strategy2:45", "pitch:80:cap:40:strategy2:45",
                 "pitch:10:cap:40:strategy2:45"):
        from campaigns.execute import PredictPolicy

        sim = Simulator(orbit=InitialOrbit(inclination_deg=97.0))
        h = sim.run_deorbit(PredictPolicy(build(spec, 0.1), 1), max_days=1.0,
                            record_interval=60.0, progress=False).history[0]
        peaks[spec] = (np.max(np.abs(h["theta"])), h["current"])
    plain, high, low = peaks.values()
    np.testing.assert_array_equal(plain[1], high[1])
    assert low[0] < plain[0]


def test_pitch_specs_wrap_shields_and_strategy_2_and_refuse_the_rest():
    """pitch:DEG: wraps strategy 2 and a shielded generalist behind a plain cap (keeping its
    chi and its cap), names its family, unwraps, and is refused around a bare law, strategy
    1, a high-authority cap and a cap out of range."""
    from edt_gym.cli import REPO

    flight = f"cap:42.9:shield:45:{REPO / 'results/agents/generalist42'}"
    plain, capped = build(flight), build(f"pitch:20:{flight}")
    assert isinstance(capped, SwitchShield) and capped.pitch_cap_deg == 20.0
    assert (capped.chi_deg, capped.energy_cap_deg) == (plain.chi_deg, plain.energy_cap_deg)
    assert plain.pitch_cap_deg == 0.0
    assert describe(f"pitch:20:{flight}").family == describe(flight).family + " (pitch cap 20)"
    assert unwrap(f"pitch:20:{flight}") == ("pitch:20:cap:42.9:", flight.split(":", 2)[2])
    law = build("pitch:15:strategy2:45")
    assert isinstance(law.agent, FullCandidate) and law.energy_cap_deg == 0.0
    assert law.summary()["shield_pitch_cap_deg"] == 15.0
    for bad, message in (("pitch:15:rigid", "the pitch cap is a switch's"),
                         ("pitch:15:strategy1:10", "the pitch cap is a switch's"),
                         ("pitch:15:strategy2:10:physical", "the pitch cap is a switch's"),
                         (f"pitch:15:equator:45:shield:45:{REPO / 'results/agents/generalist42'}",
                          "the pitch cap is a switch's"),
                         ("pitch:95:strategy2:10", "pitch cap"),
                         ("pitch:0:strategy2:10", "pitch cap")):
        with pytest.raises(ValueError, match=message):
            describe(bad)
    with pytest.raises(ValueError, match="pitch_cap_deg"):
        SwitchShield(FullCandidate("emf"), 10.0, pitch_cap_deg=90.0)
    with pytest.raises(ValueError, match="pitch_cap_deg"):
        SwitchShield(FullCandidate("emf"), 10.0, pitch_cap_deg=20.0, roll_chi_deg=30.0)


def test_a_campaign_flies_a_pitch_spec(tmp_path):
    """A short campaign runs pitch:15:cap:40:strategy2:45 beside strategy 2 on the same
    starts."""
    spec = CampaignSpec(["pitch:15:cap:40:strategy2:45", "strategy2:45"], [Case(97.0)],
                        starts=2, max_days=0.1, name="pitch")
    result = run_campaign(spec, tmp_path, executor="inline", progress=False, figures=False)
    assert not result.failed
    assert {r["family"] for r in result.rows} == {
        "strategy 2", "strategy 2 (energy cap 40) (pitch cap 15)"}
