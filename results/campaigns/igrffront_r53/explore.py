"""Round 53 (PROTOCOL.md; chooses nothing, changes no rule, teaches nothing): the planner on
the simulator's IGRF field without the roll cap, behind the switch's cap at 45 as round 29
flew it, at two plan bounds, on round 51's two exploration designs and their starts (round
49's test 04, seed 15, the first 8 starts, 365 d; round 36's exploration 11, seed 5, the
first 8, 200 d). Compared with round 51's committed rows of strategy 2 at its best chi and
T, and with round 52's IGRF planner behind the roll cap, on the same starts.

From the repository root, single-threaded:

    python results/campaigns/igrffront_r53/explore.py fly LANE    # 1 (test 04) or 2
    python results/campaigns/igrffront_r53/explore.py compare
    python results/campaigns/igrffront_r53/explore.py figure   # frontier.png

``figure`` draws every flight of rounds 51-53 on these starts as its p95 peak against its
mean paired ratio to strategy 2, one panel a design: the frontier of time against peak.
"""
import json
import sys
from pathlib import Path

import numpy as np

from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
ROUND52 = load_round_script(HERE.parent / "igrfplan_r52" / "explore.py")
EXPLORE51 = ROUND52.EXPLORE51
FLIGHTS = {"planner 35 / 30 on the IGRF field, no roll cap": "planner:35:30:2:igrf",
           "planner 33 / 29 on the IGRF field, no roll cap": "planner:33:29:2:igrf"}
QUALIFYING_RATIO = 0.90
CAPPED52 = "planner 35 / 30 on the IGRF field behind the roll cap (round 52)"


def folder(design) -> Path:
    return HERE / f"fly53_{design.case.name.replace(' ', '')}"


def fly(lane: int, executor: str = "inline"):
    ROUND52.fly(lane, executor, lambda design: list(FLIGHTS.values()), folder)


def compare():
    out = ["# Round 53: the IGRF planner without the roll cap (chooses nothing)", "",
           f"Round 51's two exploration designs, the first {EXPLORE51.STARTS} starts of each "
           "sweep's seed; ratios are paired means over the starts (bootstrap 95 % interval "
           "against strategy 2 at its best chi, CHI). Rows of earlier rounds on the same "
           "starts: strategy 2 and T (round 51), the IGRF planner behind the roll cap "
           "(round 52).", "",
           "| flight | tumbles | median d | p95 peak [deg] | on-time | ratio to strategy 2 "
           "at CHI [95 % CI] | ratio to T |", "|---|---|---|---|---|---|---|"]
    verdicts = []
    for design in EXPLORE51.designs():
        every = flights_of(design)
        by = {name: every[name] for name in ("strategy 2 at CHI", "T (today's flight)",
                                             CAPPED52, *FLIGHTS)}
        out += ROUND52.design_rows(design, by)
        for name in FLIGHTS:
            verdicts.append(verdict(design, name, by[name], by["strategy 2 at CHI"]))
    out += ["", f"The protocol's test (a mean paired ratio to strategy 2 of at most "
            f"{QUALIFYING_RATIO:g} and a p95 peak below strategy 2's):", "", *verdicts]
    (HERE / "results.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


def verdict(design, name, runs, reference) -> str:
    from campaigns.stats import quantile

    days = {r["start"]: r["days_goal_osculating"] for r in reference}
    ratio = sum(r["days_goal_osculating"] / days[r["start"]] for r in runs) / len(runs)
    peak = quantile([r["peak_libration_deg"] for r in runs], 0.95)
    bar = quantile([r["peak_libration_deg"] for r in reference], 0.95)
    ok = ratio <= QUALIFYING_RATIO and peak < bar
    return (f"- {design.case.name}, {name}: {ratio:.3f} at {peak:.1f} deg against "
            f"{bar:.1f}: {'qualifies' if ok else 'does not qualify'}")


def flights_of(design) -> dict:
    """name -> rows of every flight of rounds 51-53 on the design's starts."""
    old = read_runs(design.folder() / "runs.parquet")
    by = {name: [r for r in old if r["policy"] == spec]
          for name, spec in design.flights().items()}
    transformed = design.folder() / "transformed.json"
    by.update(json.loads(transformed.read_text()))
    by[CAPPED52] = [r for r in read_runs(ROUND52.folder(design) / "runs.parquet")
                    if r["policy"] == ROUND52.spec(design)]
    mine = read_runs(folder(design) / "runs.parquet")
    for name, spec in FLIGHTS.items():
        by[name] = [r for r in mine if r["policy"] == spec]
    return by


def figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from campaigns.stats import quantile

    designs = EXPLORE51.designs()
    fig, axes = plt.subplots(1, len(designs), figsize=(6.5 * len(designs), 7.0))
    for ax, design in zip(axes, designs, strict=True):
        by = flights_of(design)
        reference = {r["start"]: r["days_goal_osculating"] for r in by["strategy 2 at CHI"]}
        for k, (name, runs) in enumerate(by.items(), 1):
            ratio = np.mean([r["days_goal_osculating"] / reference[r["start"]] for r in runs])
            peak = quantile([r["peak_libration_deg"] for r in runs], 0.95)
            igrf = "IGRF" in name
            marker = "*" if name.startswith("strategy 2") else ("s" if igrf else "o")
            ax.plot(peak, ratio, marker, ms=11 if marker == "*" else 7, label=f"{k}. {name}",
                    color="black" if marker == "*" else ("tab:red" if igrf else "tab:blue"))
            ax.annotate(str(k), (peak, ratio), fontsize=8, xytext=(5, 3),
                        textcoords="offset points")
        bar = quantile([r["peak_libration_deg"] for r in by["strategy 2 at CHI"]], 0.95)
        ax.axvline(bar, color="grey", lw=0.8, ls="--")
        ax.axhline(QUALIFYING_RATIO, color="grey", lw=0.8, ls=":")
        ax.set_title(f"{design.case.name}, {EXPLORE51.STARTS} starts", fontsize=10)
        ax.set_xlabel("p95 peak libration [deg]")
        ax.set_ylabel("deorbit time / strategy 2's at its best chi (paired mean)")
        ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1,
                  frameon=False)
    fig.suptitle("Time against peak where the switch binds (rounds 51-53). The aim: left of "
                 "the dashed line (strategy 2's peak), below the dotted (0.90). Red squares: "
                 "plans on the IGRF field", fontsize=9)
    fig.tight_layout()
    fig.savefig(HERE / "frontier.png", dpi=130)
    print(HERE / "frontier.png")


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else ""
    if command == "fly" and len(sys.argv) in (3, 4):
        fly(int(sys.argv[2]), *sys.argv[3:])
    elif command == "compare":
        compare()
    elif command == "figure":
        figure()
    else:
        sys.exit(__doc__)
