"""An exploration after round 49 (chooses nothing; no held-out, test or fresh design flown):
on the polar class's low-current corner (C_u I_max below 0.15, fixed before these flights),
does generalist42 gain from flying behind strategy 2's own fastest stable chi, as designs
outside the polar class do? There round 49's flight missed the 1 % aim on three designs
(round 49 test 02: 1.189 of strategy 2's time; pitchcap 03: 1.069; round 36's exploration 13:
1.022), and strategy 2's time is sharply shaped by chi (on test 02 chi 20, 25 and 30: 300,
271 and over 365 d; behind the polar caps at chi 45: 307).

The designs: every design of the corner already swept with strategy 2 (no new sweep), on
the starts of its sweep:
- round 36's validation designs (round 26's explorations 7, 9, 10, 11 and 13), seed 5's 8
  starts, 200 d;
- round 49's exploration designs pitchcap 03 and 04, seed 14's 8 starts, 365 d;
- round 49's test designs 02, 03, 04 and 06, seed 15's 16 starts, 365 d.

The flights, with CHI strategy 2's fastest stable chi in [8, 45] and C the polar roll cap
at its p95 peak less 1 deg (``campaigns.flights.polar_cap_deg``):
- today's (round 49's, already flown on these starts): ``pitch:20:cap:C:shield:45:AGENT``;
- A, the polar caps behind the shield at CHI: ``pitch:20:cap:C:shield:CHI:AGENT``;
- D, the flight outside the polar class (rule "elsewhere"): ``equator:45:shield:CHI:AGENT``;
- strategy 2 at CHI behind the polar caps, ``pitch:20:cap:C:strategy2:CHI`` (a reference).

The lanes were stopped after eight designs (every one but round 49's test 02, 04 and 06), to
free the cores for explore2.py. Behind the shield at CHI, generalist42 flew as strategy 2 at
CHI behind the same caps does (the same median days on all eight for A). Where today's flight
was sooner than strategy 2 (six designs), A was 4-27 % later than it and D 4-32 %. On the two
where today's was later (exploration 13, pitchcap 03), both reach strategy 2's time.

From the repository root, single-threaded:

    python results/campaigns/corner_r50/explorations/explore.py fly LANE   # 1 or 2
    python results/campaigns/corner_r50/explorations/explore.py compare
"""
import math
import statistics
import sys
from pathlib import Path

from campaigns import CampaignSpec, Case, run_campaign
from campaigns.analysis import best_stable_chi, flight_limit
from campaigns.designs import design_case
from campaigns.flights import FLIGHT_LIMIT_RANGE_DEG, SHIPPED_GENERALIST, polar_cap_deg
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary
from edt_gym.observation import control_authority
from edt_gym.params import TetherSystem

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
R49 = CAMPAIGNS / "pitchcap_r49"
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
CORNER_AUTHORITY = 0.15
"""C_u I_max below which a polar-class design is in the corner (fixed before the flights)."""
ROUND36 = ("exploration 7", "exploration 9", "exploration 10", "exploration 11",
           "exploration 13")
NAMES = ["today's flight", "A (polar caps, shield at CHI)", "D (the flight elsewhere)",
         "strategy 2 at CHI behind the polar caps"]
TITLE = ("# Exploration after round 49 (chooses nothing): strategy 2's own chi in the polar "
         "class's low-current corner")


class Group:
    """Designs swept on one set of starts: their cases, the sweep and today's flight's
    folders, and the starts."""

    def __init__(self, cases, sweep_folders, today_folders, starts, seed, max_days):
        self.cases, self.starts, self.seed, self.max_days = cases, starts, seed, max_days
        self.sweep_folders, self.today_folders = sweep_folders, today_folders


def groups() -> list[Group]:
    r36 = load_round_script(CAMPAIGNS / "caps_r36" / "flights.py")
    r36_cases = [c for c, _ in r36.validation_cases() if c.name in ROUND36]
    r36_today = [R49 / "explorations" / "explore2" / f"fly49_{c.name.replace(' ', '')}"
                 for c in r36_cases]
    pitchcap = load_round_script(R49 / "explorations" / "explore.py")
    drawn = [d for d in pitchcap.designs() if d["name"][-2:] in ("03", "04")]
    test = load_round_script(R49 / "test.py")
    tested = [d for d in test.explore.designs() if d["name"][-2:] in ("02", "03", "04", "06")]
    return [
        Group(r36_cases, list(r36.ROUND26), r36_today, 8, 5, 200.0),
        Group([design_case(d) for d in drawn],
              [pitchcap.folder("sweep", d) for d in drawn],
              [pitchcap.folder("fly", d) for d in drawn], 8, 14, 365.0),
        Group([design_case(d) for d in tested],
              [test.folder("sweep", d) for d in tested],
              [test.folder("fly", d) for d in tested], 16, 15, 365.0),
    ]


def authority(case: Case) -> float:
    return control_authority(TetherSystem(**case.system))


def runs_of(*folders) -> list[dict]:
    return r30.runs_of(*folders)


def flights(case: Case, sweep_rows) -> list[str]:
    """Today's flight, A, D and strategy 2 at CHI behind the polar caps."""
    limit = flight_limit(sweep_rows, case.name, *FLIGHT_LIMIT_RANGE_DEG)
    chi, cap = limit["chi_deg"], polar_cap_deg(limit["peak_p95_deg"])
    return [f"pitch:20:cap:{cap:g}:shield:45:{SHIPPED_GENERALIST}",
            f"pitch:20:cap:{cap:g}:shield:{chi:g}:{SHIPPED_GENERALIST}",
            f"equator:45:shield:{chi:g}:{SHIPPED_GENERALIST}",
            f"pitch:20:cap:{cap:g}:strategy2:{chi:g}"]


def folder(case: Case) -> Path:
    return HERE / f"fly50_{case.name.replace(' ', '')}"


def flown_cases():
    """(group, case) of every design, in the order the lanes take them."""
    return [(g, c) for g in groups() for c in g.cases]


def fly(lane: int):
    for k, (g, case) in enumerate(flown_cases()):
        if k % 2 != lane - 1:
            continue
        if authority(case) >= CORNER_AUTHORITY:
            raise ValueError(f"{case.name} is outside the corner (C_u I_max "
                             f"{authority(case):.3f})")
        new = flights(case, runs_of(*g.sweep_folders))[1:]
        spec = CampaignSpec(new, [case], starts=g.starts, seed=g.seed, max_days=g.max_days,
                            chunk_size=8, name=folder(case).name)
        print(folder(case).name, new, flush=True)
        run_campaign(spec, folder(case), executor="inline", progress=False, figures=False,
                     resume=True)


def compare():
    r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
    r45 = load_round_script(CAMPAIGNS / "midcurrent_r45" / "test.py")
    out = [TITLE, "", "Each design on its sweep's starts (K and horizon by group, in the "
           "script's docstring); a median past the horizon counts as the horizon in the "
           "geometric mean.", ""]
    out += r30.header(("ratio to strategy 2 at best chi", "ratio to today's flight",
                       "median peak pitch / roll [deg]", "strategy 2's best stable chi",
                       "no later than 1 % after strategy 2 (medians)",
                       "switch binds: 10 % sooner and a lower p95 peak"))
    logs, design_ratios = {}, {}
    for g in groups():
        for case, today_folder in zip(g.cases, g.today_folders):
            if not (folder(case) / "summary.json").exists():
                continue
            rows = runs_of(*g.sweep_folders, today_folder, folder(case))
            rows = [r for r in rows if r["case"] == case.name]
            best = best_stable_chi(rows, case.name)["best"]
            flown = flights(case, rows)
            for k, policy in enumerate(flown):
                mine = [r for r in rows if r["policy"] == policy]
                days = policy_summary(mine)["days_osculating_median"]
                logs.setdefault(k, []).append(math.log(min(days or g.max_days, g.max_days)))
                if k:
                    ratio = r45.design_ratio(mine, [r for r in rows if r["policy"] == flown[0]],
                                             g.max_days)[0]
                    design_ratios.setdefault(k, []).append((case.name, ratio))
                angles = (f"{statistics.median(r['max_abs_theta_deg'] for r in mine):.1f} / "
                          f"{statistics.median(r['max_abs_phi_deg'] for r in mine):.1f}")
                out.append(r30.line(rows, case.name, policy,
                                    (best, "-" if k == 0 else flown[0]))[:-1] +
                           f"| {angles} | {r30.best_chi_text(rows, case.name)} | "
                           f"{r36c.aims(rows, case.name, policy, best)} |")
    out += ["", "Geometric mean of the median days over the designs flown:", ""]
    out += [f"- {NAMES[k]}: {math.exp(statistics.fmean(v)):.2f} d" for k, v in logs.items()]
    out += ["", "Round 45's design ratio to today's flight (below 1: sooner):", ""]
    out += [f"- {NAMES[k]}: " + ", ".join(f"{n} {'-' if r is None else f'{r:.3f}'}"
                                         for n, r in v) for k, v in design_ratios.items()]
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


def main(argv):
    """fly LANE or compare."""
    if argv[1:] == ["compare"]:
        compare()
    elif len(argv) == 3 and argv[1] == "fly" and argv[2] in ("1", "2"):
        fly(int(argv[2]))
    else:
        sys.exit(f"usage: {Path(argv[0]).name} fly LANE (1 or 2), or "
                 f"{Path(argv[0]).name} compare")


if __name__ == "__main__":
    main(sys.argv)
