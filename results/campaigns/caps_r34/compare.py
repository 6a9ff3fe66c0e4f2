"""Writes results.md: round 34's energy cap at flight on the polar class for generalist31
(PROTOCOL.md), and its held-out 07 flights behind that cap, paired. From the repository
root:

    python results/campaigns/caps_r34/compare.py

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

from pathlib import Path

from campaigns.analysis import ratio_cell
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
# round 32's helpers: short, finished, geometric_mean
r32 = load_round_script(CAMPAIGNS / "limits_r32" / "compare.py", "compare32")
UNCAPPED = CAMPAIGNS / "imitation_r31" / "sources" / "val31_polar"
HELDOUT31 = CAMPAIGNS / "imitation_r31" / "heldout"
CAPS = (30.0, 35.0, 40.0, 45.0)
SHARE = 0.90
"""The aim's 10 %: a cap qualifies at most at this share of strategy 2's geometric mean."""


def spec_at(rows, cap) -> str | None:
    return next((r["policy"] for r in rows if r["policy"].startswith(f"cap:{cap:g}:")), None)


def validation() -> tuple[list[str], float | None]:
    rows = r32.finished(r32.STRATEGY2, UNCAPPED, *sorted((HERE / "validation").glob("val34_*")))
    bar = r32.strategy2_bar(rows)
    uncapped = next(r["policy"] for r in rows if r["policy"].startswith("equator:45:"))
    out = ["## The cap on validation 10-13 (K = 8, seed 1, 200 d)", ""] + bar[4] + \
        r32.table_head("cap [deg]")
    chosen = None
    for cap in CAPS:
        row, ok = r32.qualifying_row(rows, f"{cap:g}", spec_at(rows, cap), bar)
        out.append(row)
        if ok and chosen is None:
            chosen = cap
    out.append(r32.qualifying_row(rows, "none (the shipped flight)", uncapped, bar)[0])
    flown_all = all(spec_at(rows, cap) for cap in CAPS)
    if flown_all:
        verdict = ("none qualifies: the polar class keeps its flight" if chosen is None
                   else f"{chosen:g}")
        out += ["", f"**The cap: {verdict}** (the lowest qualifying).", ""]
    return out, chosen if flown_all else None


def heldout() -> list[str]:
    return r32.heldout_07(HERE / "heldout", lambda seed: (
        HELDOUT31 / f"heldout_s{seed}_d31_07",), ("dagger31",))


def exploration() -> list[str]:
    """Held-out 07 behind the caps the rule did not choose, flown after its flights: the
    front on that design, a reference that chooses nothing."""
    flown = r32.finished(*sorted((HERE / "explorations").glob("explore_s0_*")))
    if not flown:
        return []
    rows = flown + r32.finished(*sorted((HERE / "heldout").glob("heldout_s0_*")),
                                HELDOUT31 / "heldout_s0_d31_07") + [
        r for r in r32.finished(r32.SWEEPS / "designs32_s2fine07") if r["case"] == "design 07"]
    policies = sorted({r["policy"] for r in rows if r["policy"].startswith("cap:")})
    policies += [next(r["policy"] for r in rows if "dagger31" in r["policy"])]
    out = ["## Exploration: held-out 07 behind every cap (seed 0's 32 starts, 365 d)", "",
           "Flown after the rule's flights; it chooses nothing.", "",
           "| flight | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at chi 24 |",
           "|---|---|---|---|---|"]
    for p in policies + ["strategy2:24"]:
        s = policy_summary([r for r in rows if r["policy"] == p])
        ratio = "-" if p == "strategy2:24" else ratio_cell(rows, p, "strategy2:24",
                                                            "design 07")
        out.append(f"| {r32.short(p)} | {s['tumbles']} / {s['runs']} | "
                   f"{s['days_osculating_median']:.1f} | {s['peak_libration_p95']:.1f} | "
                   f"{ratio} |")
    return out + [""]


def main():
    section, _ = validation()
    out = ["# Round 34: the polar class's energy cap at flight for generalist31", "",
           "Written by compare.py from the committed run tables; the ratio column is the "
           "first row's flight against each row's.", ""] + section + heldout() + exploration()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
