"""A side exploration after round 47 (chooses nothing; no held-out, test or fresh design
flown): on near-polar designs the roll's amplitude under generalist42's polar flight swings
from orbit to orbit below the cap, and a drag current crossing the vertical takes energy
out of the roll while doing little work (the EMF comes from the roll). Would withholding
such currents below the cap, to keep the roll's energy, add work? The rule tried here, a
wrapper on the flight (not in the library): while the libration's energy is below the cap,
withhold a current that takes energy out of the libration when |E_m| / 0.5 V/m < ETA
|b_theta theta' + b_phi phi'| / (6e-5 T omega_O) (the observation's entries 7 and 8, 9
with 2, 3). Over 10 days from seed 14's first 4 starts of round 36's validation designs
exploration 8 and 12 (P 36.1 and 39.0, like held-out 07's 37.1). From the repository
root, single-threaded:

    python results/campaigns/pitchcap_r49/explorations/keeper.py
"""
from pathlib import Path

import numpy as np

from campaigns.execute import PredictPolicy
from campaigns.flights import SHIPPED_GENERALIST, polar_cap_deg
from campaigns.policies import build
from campaigns.round_scripts import load_round_script
from campaigns.starts import draw_starts, simulator_of
from edt_gym.core.libration import pitch_amplitude_energy
from edt_gym.observation import ANGLE_SCALE

HERE = Path(__file__).parent
r36 = load_round_script(HERE.parents[1] / "caps_r36" / "flights.py")
CASES = ("exploration 8", "exploration 12")
ETAS = (None, 0.05, 0.1, 0.2, 0.5, 1.0)
STARTS, START_SEED, DAYS = 4, 14, 10.0


class Keeper:
    """A shielded policy whose damping currents with little work are withheld below the
    cap (the shield's own decisions unchanged otherwise)."""

    def __init__(self, shield, eta: float, cap_deg: float):
        self.shield, self.eta = shield, eta
        self.cap = pitch_amplitude_energy(cap_deg)
        self.n_obs, self.action_frame = shield.n_obs, shield.action_frame

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        a, state = self.shield.predict(obs, state, episode_start, deterministic)
        a = np.array(a, dtype=np.float32).reshape(obs.shape[0], -1)
        o = np.asarray(obs, dtype=np.float64)
        c = a[:, 0] * np.sign(o[:, 7])  # the shield acts in the EMF frame
        theta, phi = o[:, 0] * ANGLE_SCALE, o[:, 1] * ANGLE_SCALE
        c2 = np.cos(phi) ** 2
        h = 0.5 * (o[:, 2] ** 2 * c2 + o[:, 3] ** 2) - 0.5 * c2 * (1 + 3 * np.cos(theta) ** 2) + 2
        pumping = o[:, 8] * o[:, 2] + o[:, 9] * o[:, 3]
        weak_damping = (c * pumping < 0) & (np.abs(o[:, 7]) < self.eta * np.abs(pumping))
        a[(h < self.cap) & weak_damping, 0] = 0.0
        return a, state


def fly(spec, case, eta, cap_deg) -> dict:
    starts = draw_starts("random", START_SEED, list(range(STARTS)), case)
    sim = simulator_of(starts)
    policy = build(spec, case.max_current)
    assert policy.action_frame == "emf"
    if eta:
        policy = Keeper(policy, eta, cap_deg)
    control = PredictPolicy(policy, sim.n, sim, [s.drop for s in starts])
    result = sim.run_deorbit(control, max_days=DAYS, progress=False, until_field_end=True)
    rows = [result.summary(j) for j in range(STARTS)]
    return {"work": np.median([-m["lorentz_work"] / m["days_simulated"] / 1e6 for m in rows]),
            "peak": max(max(m["max_abs_theta_deg"], m["max_abs_phi_deg"]) for m in rows),
            "on": np.mean([m["on_fraction"] for m in rows])}


def main():
    out = ["# Side exploration after round 47 (chooses nothing): keeping the roll's energy "
           "below the cap", "", f"Seed {START_SEED}'s first {STARTS} starts, {DAYS:g} d; "
           "median Lorentz work a day [MJ], the largest peak over the starts [deg], the "
           "mean on-time.", "", "| design (P, cap) | ETA | work a day [MJ] | largest peak "
           "[deg] | on-time |", "|---|---|---|---|---|"]
    for case, peak in r36.validation_cases():
        if case.name not in CASES:
            continue
        cap = polar_cap_deg(peak)
        spec = f"cap:{cap:g}:shield:45:{SHIPPED_GENERALIST}"
        for eta in ETAS:
            r = fly(spec, case, eta, cap)
            out.append(f"| {case.name} ({peak:.1f}, {cap:g}) | "
                       f"{'none (today' + chr(39) + 's flight)' if eta is None else f'{eta:g}'} "
                       f"| {r['work']:.3f} | {r['peak']:.1f} | {100 * r['on']:.0f} % |")
            print(out[-1], flush=True)
    (HERE / "keeper.md").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
