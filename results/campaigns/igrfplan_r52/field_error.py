"""How far is the planner's frozen-orbit dipole field from the simulator's IGRF field along
the flight: instantaneous, and as a prediction 1 and 2 orbits ahead."""
import math, sys
import numpy as np
sys.path.insert(0, "results/campaigns/frontier_r51/explorations")
import explore
from baselines.optimal.dipole import Dipole, dipole_field_hat
from baselines.optimal.model import horizon_context
from campaigns.starts import draw_starts, simulator_of
from baselines.direct import strategy_2
from edt_gym.constants import MU_EARTH

for d in explore.designs():
    starts = draw_starts("random", d.seed, [0], d.case)
    sim = simulator_of(starts)
    dip = Dipole.from_environment(sim.environments[0])
    s = starts[0]
    print(d.case.name, "inc", math.degrees(float(sim.inclination[0])), "e", float(sim.eccentricity[0]),
          "alt km", float(sim.altitude[0]) / 1e3)
    law = strategy_2(d.chi)
    rec = []
    period = 2 * math.pi / float(sim.mean_motion[0])
    ctx0 = None
    # record every control period for 3 orbits
    t0 = float(sim.time[0])
    hist = []
    while float(sim.time[0]) - t0 < 3 * period:
        ctx = horizon_context(sim, dip, 1.0)
        u = float(sim.argument_of_latitude[0]); t = float(sim.time[0])
        b = sim.field_orbital[0]
        hist.append((t, u, ctx, b, float(sim.semi_major_axis[0])))
        sim.step(np.array([0.0]))
    def angle(a, b):
        a = np.asarray(a); b = np.asarray(b)
        return math.degrees(math.acos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1)))
    n = float(sim.mean_motion[0])
    for lag_orbits in (0.0, 1.0, 2.0):
        errs, mags = [], []
        t_start, u_start, ctx, _, a0 = hist[0]
        for (t, u, c, b, a) in hist:
            if lag_orbits == 0.0:
                use = c; sarg = 0.0
            else:
                # prediction from the horizon that started lag orbits earlier
                k = [j for j, h in enumerate(hist) if h[0] <= t - lag_orbits * period + 1e-6]
                if not k: continue
                h0 = hist[k[-1]]; use = h0[2]
                sarg = (u - h0[1]) % (2 * math.pi) + 2 * math.pi * round(((t - h0[0]) * n - ((u - h0[1]) % (2*math.pi))) / (2*math.pi))
            inc, u0, lam0, lam_rate = use[0], use[1], use[2], use[3]
            bh = np.array(dipole_field_hat(u0 + sarg, inc, lam0 + lam_rate * sarg, math.radians(dip.tilt_deg)))
            bm = bh * dip.moment / a**3
            errs.append(angle(bm, b)); mags.append(np.linalg.norm(bm) / np.linalg.norm(b))
        print(f"  lag {lag_orbits} orbits: direction error median {np.median(errs):.2f} p95 {np.percentile(errs,95):.2f} max {max(errs):.2f} deg; |B| ratio {np.percentile(mags,5):.3f}-{np.percentile(mags,95):.3f}")
