"""Writes results.md: round 32's switch limit on the polar class for round 31's candidate
(PROTOCOL.md), and its held-out 07 flights behind that limit, paired. From the repository
root:

    python results/campaigns/limits_r32/compare.py

Ratios: the mean over the starts both reached of the paired ratio of days, with its 95 %
bootstrap interval (`campaigns.analysis.ratio_cell`).
"""

import math
from pathlib import Path

from campaigns.analysis import best_stable_chi, ratio_cell
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
STRATEGY2 = CAMPAIGNS / "roll_r26" / "sources" / "val26_s2"
AT_45 = CAMPAIGNS / "imitation_r31" / "sources" / "val31_polar"
HELDOUT45 = CAMPAIGNS / "imitation_r31" / "heldout"
SHIPPED25 = CAMPAIGNS / "imitation_r25" / "heldout"
SWEEPS = CAMPAIGNS / "designs32" / "sources"
CHIS = (30.0, 35.0, 45.0)
SHARE = 0.90
"""The aim's 10 %: a limit qualifies at most at this share of strategy 2's geometric mean."""


def short(policy: str) -> str:
    """The spec with its run folder's path cut to the folder's name."""
    head, _, run = policy.rpartition(":")
    return f"{head}:{run.rsplit('/', 1)[-1]}" if "/" in run else policy


def finished(*folders) -> list[dict]:
    return [r for f in folders if (Path(f) / "summary.json").exists()
            for r in read_runs(Path(f) / "runs.parquet")]


def geometric_mean(rows, policy, cases) -> float | None:
    """Of the median days over the cases (None if a median does not arrive)."""
    logs = []
    for c in cases:
        d = policy_summary([r for r in rows if r["case"] == c and
                            r["policy"] == policy])["days_osculating_median"]
        if d is None:
            return None
        logs.append(math.log(d))
    return math.exp(sum(logs) / len(logs))


def spec_at(rows, chi) -> str | None:
    return next((r["policy"] for r in rows if r["policy"].startswith(
        f"equator:45:shield:{chi:g}:")), None)


def strategy2_bar(rows) -> tuple[list[str], dict, list[str], float, list[str]]:
    """Of validation rows with strategy 2's sweep: the cases, strategy 2's fastest stable
    chi per case, the cases that have one, its geometric mean of median days over them, and
    the lines that say so and state the bar (SHARE of it)."""
    cases = sorted({r["case"] for r in rows})
    best = {c: best_stable_chi(rows, c)["best"] for c in cases}
    stable = [c for c in cases if best[c]]
    logs = [math.log(policy_summary([r for r in rows if r["case"] == c and r["policy"] ==
                                     best[c]])["days_osculating_median"]) for c in stable]
    s2 = math.exp(sum(logs) / len(logs))
    text = [f"Strategy 2 at its fastest stable chi ({', '.join(f'{c}: {best[c]}' for c in stable)}"
            f"; none stable on {', '.join(c for c in cases if not best[c]) or 'none'}): "
            f"geometric mean {s2:.1f} d over {', '.join(stable)}; the bar is {SHARE} of it, "
            f"{SHARE * s2:.1f} d.", ""]
    return cases, best, stable, s2, text


def table_head(first: str) -> list[str]:
    return [f"| {first} | tumbles | geometric mean [d] | share of strategy 2's | p95 peak per "
            "design [deg] | ratio to strategy 2 at best chi per design | qualifies |",
            "|---|---|---|---|---|---|---|"]


def qualifying_row(rows, name, spec, bar) -> tuple[str, bool]:
    """The table's row of one flight (spec None: not flown) and whether it qualifies: no
    tumble and a geometric mean at most SHARE of strategy 2's (bar: strategy2_bar's)."""
    if spec is None:
        return f"| {name} | not flown | | | | | |", False
    cases, best, stable, s2, _ = bar
    mine = [r for r in rows if r["policy"] == spec]
    tumbles = sum(bool(r["tumbled"]) for r in mine)
    g = geometric_mean(rows, spec, stable)
    ok = tumbles == 0 and g is not None and g <= SHARE * s2
    peaks = ", ".join(
        f"{policy_summary([r for r in mine if r['case'] == c])['peak_libration_p95']:.1f}"
        for c in cases)
    ratios = ", ".join(ratio_cell(rows, spec, best[c], c) for c in stable)
    return (f"| {name} | {tumbles} / {len(mine)} | "
            f"{'-' if g is None else f'{g:.1f}'} | "
            f"{'-' if g is None else f'{g / s2:.3f}'} | {peaks} | {ratios} | "
            f"{'yes' if ok else 'no'} |"), ok


def validation() -> tuple[list[str], float | None]:
    rows = finished(STRATEGY2, AT_45, *sorted((HERE / "validation").glob("val32_*")))
    bar = strategy2_bar(rows)
    out = ["## The limit on validation 10-13 (K = 8, seed 1, 200 d)", ""] + bar[4] + \
        table_head("limit")
    chosen = None
    for chi in CHIS:
        row, ok = qualifying_row(rows, f"{chi:g}", spec_at(rows, chi), bar)
        out.append(row)
        if ok and chosen is None:
            chosen = chi
    flown_all = all(spec_at(rows, chi) for chi in CHIS)
    if flown_all:
        out += ["", f"**The limit: {45.0 if chosen is None else chosen:g}** (the lowest "
                "qualifying; 45 if none below it qualifies).", ""]
    return out, (chosen or 45.0) if flown_all else None


def heldout_07(flown_dir: Path, reference_folders, markers) -> list[str]:
    """Held-out 07's tables per seed: the flight of flown_dir's heldout_s{seed}_* folders
    against strategy 2 at chi 24 (seed 0's sweep) and the first policy of
    reference_folders(seed) whose spec holds each of markers, paired."""
    out = []
    for seed in (0, 1):
        flown = finished(*sorted(flown_dir.glob(f"heldout_s{seed}_*")))
        if not flown:
            continue
        refs = finished(*reference_folders(seed))
        if seed == 0:
            refs += [r for r in finished(SWEEPS / "designs32_s2fine07")
                     if r["case"] == "design 07"]
        rows = refs + flown
        policy = flown[0]["policy"]
        others = ["strategy2:24"] if seed == 0 else []
        others += [next(r["policy"] for r in refs if m in r["policy"]) for m in markers]
        out += [f"## Held-out 07, seed {seed}'s 32 starts (365 d)", "",
                "| flight | tumbles | median d | p95 peak [deg] | ratio to it |",
                "|---|---|---|---|---|"]
        for p in [policy] + others:
            s = policy_summary([r for r in rows if r["policy"] == p])
            ratio = "-" if p == policy else ratio_cell(rows, policy, p, "design 07")
            out.append(f"| {short(p)} | "
                       f"{s['tumbles']} / {s['runs']} | {s['days_osculating_median']:.1f} | "
                       f"{s['peak_libration_p95']:.1f} | {ratio} |")
        out.append("")
    return out


def heldout() -> list[str]:
    return heldout_07(HERE / "heldout", lambda seed: (
        HELDOUT45 / f"heldout_s{seed}_d31_07", SHIPPED25 / f"heldout_s{seed}_d25r0s0_07"),
        ("dagger31", "dagger25"))


def main():
    section, _ = validation()
    out = ["# Round 32: the polar class's switch limit for round 31's candidate", "",
           "Written by compare.py from the committed run tables; the ratio column is the "
           "first row's flight against each row's.", ""] + section + heldout()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
