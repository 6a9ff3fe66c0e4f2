"""Writes results.md: round 26's flights of the switch split by angle (roll 35, pitch 10),
paired. From the repository root:

    python results/campaigns/roll_r26/compare.py

- Explorations (seed 2040's designs, K = 8, seed 5, 200 d): each flight against strategy 2
  at its fastest stable chi of 8-30.
- Validation (the polar validation designs 10-13, K = 8, seed 1, 200 d): the roll flight,
  the law and generalist25's shipped flight (behind `edt-gym limits`' limit from
  `val26_s2`) against strategy 2 at its fastest stable chi, and the rule of PROTOCOL.md.
- Held-out 07 (seed 0's and seed 1's 32 starts, 365 d), if flown: against strategy 2 at its
  fastest stable chi over the committed sweeps (the fine grid included), at chi 25, the
  rigid tether and generalist25's shipped flight (round 25's `heldout/`).

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.mean_paired_ratio`).
"""

import math
from pathlib import Path

from campaigns.analysis import best_stable_chi, ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
SWEEPS = CAMPAIGNS / "designs32" / "sources"
ROUND25 = CAMPAIGNS / "imitation_r25" / "heldout"
HORIZON = 200.0
"""[d] the validation campaigns' max_days: a median that does not arrive counts as it."""


def runs_of(*folders, finished_only: bool = True) -> list[dict]:
    """The runs of the folders; with finished_only, only of those whose campaign finished
    (a campaign writes summary.json at its end; designs32's baseline sweep was committed
    without one)."""
    rows = []
    for f in folders:
        if not finished_only or (Path(f) / "summary.json").exists():
            rows += read_runs(Path(f) / "runs.parquet")
    return rows


def short(policy: str) -> str:
    """The spec with its run folder's path cut to the folder's name."""
    head, _, run = policy.rpartition(":")
    return f"{head}:{run.rsplit('/', 1)[-1]}" if "/" in run else policy


def cell(rows, policy, reference, case) -> str:
    if reference is None or not any(r["policy"] == reference and r["case"] == case
                                    for r in rows):
        return "-"
    return ratio_cell(rows, policy, reference, case)


def line(rows, case, policy, references) -> str:
    s = policy_summary([r for r in rows if r["case"] == case and r["policy"] == policy])
    days = s["days_osculating_median"]
    return (f"| {case} | {short(policy)} | {s['tumbles']} / {s['runs']} | "
            f"{'-' if days is None else f'{days:.1f}'} | {s['peak_libration_p95']:.1f} | " +
            " | ".join(cell(rows, policy, ref, case) for ref in references) + " |")


def table(rows, flights_of, references_of, columns) -> list[str]:
    out = ["| case | flight | tumbles | median d | p95 peak [deg] | " +
           " | ".join(columns) + " |", "|" + "---|" * (5 + len(columns))]
    for case in sorted({r["case"] for r in rows}, key=lambda c: (len(c), c)):
        for policy in flights_of(rows, case):
            out.append(line(rows, case, policy, references_of(rows, case)))
    return out


def strategy2_cell(rows, case) -> str:
    best = best_stable_chi(rows, case)
    if best["best"] is None:
        return "none stable"
    return f"{best['chi_deg']:g} (off {100 * best['off_fraction']:.0f} %)"


EXPLORATIONS = {
    "explore": "Explorations (seed 2040's designs, K = 8, seed 5, 200 d; the rule's tuning)",
    "explore2": "Explorations after the held-out flight (seed 2043's near-polar designs with "
                "a heavy sub-satellite, K = 8, seed 5, 200 d; no held-out design flown)",
    "explore3": "Explorations after the held-out flight (seed 2044's, drawn as seed 2043's)"}


def explorations() -> list[str]:
    out = []
    for folder, title in EXPLORATIONS.items():
        out += exploration(HERE / "explorations" / folder, title)
    return out


def exploration(folder, title) -> list[str]:
    rows = runs_of(folder)
    if not rows:
        return []

    def flights(rows, case):
        return sorted({r["policy"] for r in rows if r["case"] == case and
                       not r["policy"].startswith("strategy2:")})

    def refs(rows, case):
        return (best_stable_chi(rows, case)["best"],)

    out = [f"## {title}", ""]
    out += [f"- {c}: strategy 2's fastest stable chi {strategy2_cell(rows, c)}"
            for c in sorted({r["case"] for r in rows})]
    return out + [""] + table(rows, flights, refs, ("ratio to strategy 2 at best chi",)) + [""]


def geometric_mean_days(rows, policies_of) -> tuple[float, int, int]:
    """(geometric mean of the median days, 200 where the median does not arrive; tumbles;
    runs) of the flight policies_of(case) names on each case."""
    logs, tumbles, runs = [], 0, 0
    for case in sorted({r["case"] for r in rows}):
        policy = policies_of(case)
        s = policy_summary([r for r in rows if r["case"] == case and r["policy"] == policy])
        d = s["days_osculating_median"]
        logs.append(math.log(HORIZON if d is None else min(d, HORIZON)))
        tumbles += s["tumbles"]
        runs += s["runs"]
    return math.exp(sum(logs) / len(logs)), tumbles, runs


def validation() -> list[str]:
    sources = HERE / "sources"
    rows = runs_of(*sorted(sources.glob("val26_*")))
    if not any(r["policy"].startswith("roll:35:equator") for r in rows):
        return []
    shipped = {r["case"]: r["policy"] for r in rows if r["policy"].startswith("equator:")}
    roll = next(r["policy"] for r in rows if r["policy"].startswith("roll:35:equator"))

    def flights(rows, case):
        return [p for p in (roll, "roll:35:strategy2:10", shipped.get(case))
                if p and any(r["policy"] == p and r["case"] == case for r in rows)]

    def refs(rows, case):
        return best_stable_chi(rows, case)["best"], shipped.get(case)

    out = ["## Validation (polar validation designs 10-13, K = 8, seed 1, 200 d)", ""]
    out += [f"- {c}: strategy 2's fastest stable chi {strategy2_cell(rows, c)}"
            for c in sorted({r["case"] for r in rows})]
    out += [""] + table(rows, flights, refs, ("ratio to strategy 2 at best chi",
                                              "ratio to the shipped flight"))
    cases = sorted({r["case"] for r in rows})
    if all(c in shipped for c in cases):
        g_roll, t_roll, n_roll = geometric_mean_days(rows, lambda c: roll)
        g_ship, t_ship, n_ship = geometric_mean_days(rows, lambda c: shipped[c])
        passed = t_roll == 0 and g_roll <= g_ship
        out += ["", f"Rule: the roll flight {t_roll} / {n_roll} tumbles, geometric mean "
                f"{g_roll:.1f} d; the shipped flight {t_ship} / {n_ship}, {g_ship:.1f} d: "
                + ("**passes**" if passed else "**fails**") + "."]
    return out


def heldout() -> list[str]:
    out = []
    for seed in (0, 1):
        flown = runs_of(*sorted((HERE / "heldout").glob(f"heldout_s{seed}_*")))
        if not flown:
            continue
        shipped = runs_of(ROUND25 / f"heldout_s{seed}_d25r0s0_07")
        sweep = runs_of(SWEEPS / "designs32_baselines", SWEEPS / "designs32_s2wide",
                        SWEEPS / "designs32_s2fine07", finished_only=False) \
            if seed == 0 else []
        rows = [r for r in sweep + shipped if r["case"] == "design 07"] + flown
        g25 = shipped[0]["policy"] if shipped else None
        best = best_stable_chi(rows, "design 07")["best"] if sweep else None

        def flights(rows, case, flown=flown):
            return sorted({r["policy"] for r in flown})

        def refs(rows, case, best=best, g25=g25, seed=seed):
            return (best, "strategy2:25", "rigid", g25) if seed == 0 else (g25,)

        columns = ("ratio to strategy 2 at best chi", "ratio to strategy 2 at chi 25",
                   "ratio to the rigid tether", "ratio to generalist25's shipped flight") \
            if seed == 0 else ("ratio to generalist25's shipped flight",)
        out += [f"## Held-out 07, seed {seed}'s 32 starts (365 d)", ""]
        if seed == 0:
            out += [f"- strategy 2's fastest stable chi {strategy2_cell(rows, 'design 07')} "
                    "over designs32's sweeps (5-70 and the fine grid 22-28)", ""]
        out += table(rows, flights, refs, columns) + [""]
    return out


def main():
    out = ["# Round 26: the switch split by angle (roll 35, pitch 10), paired", ""]
    for section in (explorations(), validation(), heldout()):
        if section:
            out += section + [""]
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
