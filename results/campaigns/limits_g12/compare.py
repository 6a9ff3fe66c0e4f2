"""The two tables of this folder that `edt-gym report` does not make, from the committed
run tables: generalist12 behind each limit on the paper's system (and the explorations of
generalist13 and 14 behind 30) against the hinge-30 specialists and strategy 2 (`paper.md`), and
strategy 3 on the designs where the switch binds (`strategy3.md`). Run from the repository root:
`python results/campaigns/limits_g12/compare.py`. Ratios: the mean over the starts both
reached the goal of days / the reference's days, with a 95 % paired bootstrap interval
(`campaigns.stats.paired_bootstrap`, as the reports)."""

from pathlib import Path

from campaigns.analysis import mean_paired_ratio
from campaigns.engine import read_runs
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
PAPER64 = Path("results/campaigns/paper64/sources")
EXPLORED = [f"shield:30:runs/sweeps/generalist{g}/runs/ppo-generalist{g}-seed{s}"
            for g, s in ((13, 0), (13, 1), (14, 2))]
"""Explorations behind chi 30, not shipped (validation_g13, _g14): generalist13's seeds 0
and 1 (seed 1 at 44 deg only) and generalist14's seed 2."""
DESIGNS = Path("results/campaigns/designs32/sources/designs32_baselines")
G12 = "results/agents/generalist12"
PAPER_G12 = (PAPER64 / "baselines64", PAPER64 / "agents64_ppo",
             Path("results/campaigns/paper32_g12/sources/paper32_g12_44"),
             Path("results/campaigns/paper32_g12/sources/paper32_g12_65"),
             *(HERE / "sources" / f for f in ("paper32_g12_chi30_44", "paper32_g12_chi30_65",
                                              "limits_g12_p44", "limits_g12_p65")))
"""The paper's system: strategy 2, the specialists, and generalist12 behind every limit."""


def rows_of(*folders, starts=32):
    rows = [r for f in folders for r in read_runs(Path(f) / "runs.parquet")
            if r["start"] < starts]
    for r in rows:
        # The specialists were flown from another checkout: their specs are its paths.
        if r["policy"].startswith("/"):
            r["policy"] = r["policy"].split("/")[-1]
    return rows


def ratio_cell(rows, policy, reference, case):
    ratio = mean_paired_ratio(rows, policy, reference, case)
    return "-" if ratio is None else "{:.3f} [{:.3f}, {:.3f}]".format(*ratio)


def table(rows, case, policies, references):
    lines = [f"### {case}", "", "| policy | tumbles | median d | p95 peak [deg] | " +
             " | ".join(f"ratio to {name}" for name in references) + " |",
             "|" + "---|" * (4 + len(references))]
    for policy in policies:
        mine = [r for r in rows if r["case"] == case and r["policy"] == policy]
        s = policy_summary(mine)
        days = s["days_osculating_median"]
        cells = [ratio_cell(rows, policy, ref, case) if ref != policy else "-"
                 for ref in references.values()]
        lines.append(f"| {policy} | {s['tumbles']} / {s['runs']} | "
                     f"{'-' if days is None else f'{days:.1f}'} | "
                     f"{s['peak_libration_p95']:.1f} | " + " | ".join(cells) + " |")
    return lines + [""]


def paper():
    rows = rows_of(*PAPER_G12,
                   "results/campaigns/validation_g13/paper32_g13s0_chi30",
                   "results/campaigns/validation_g13/paper32_g13s1_chi30_44",
                   "results/campaigns/validation_g14/paper32_g14s2_chi30")
    out = ["# The paper's system: generalist12 behind each limit (K = 32, paired)", ""]
    for case, limits, best in (("44 deg", (21, 25, 30), 21), ("65 deg", (18, 21, 25, 30), 18)):
        refs = {f"hinge 30 seed {s}": f"ppo-hinge30-seed{s}" for s in range(3)}
        refs[f"strategy 2 at {best}"] = f"strategy2:{best}"
        present = {r["policy"] for r in rows if r["case"] == case}
        policies = [f"shield:{c}:{G12}" for c in limits] + [
            p for p in EXPLORED if p in present] + list(refs.values())
        out += table(rows, case, policies, refs)
    (HERE / "paper.md").write_text("\n".join(out))


def strategy3():
    rows = rows_of(DESIGNS, HERE / "sources" / "s3_designs_0107_10",
                   "results/campaigns/designs32_g12/sources/designs32_g12_chi25",
                   "results/campaigns/designs32_g12/sources/designs32_g12_chi8",
                   HERE / "sources" / "limits_g12_0107", HERE / "sources" / "limits_g12_10")
    out = ["# Where the switch binds: strategy 3 (w_E 0.6) and generalist12 (K = 32, paired)",
           ""]
    for case, best, limits in (("design 01", 25, (25, 30)), ("design 07", 25, (25, 30)),
                               ("design 10", 8, (8, 30))):
        refs = {f"strategy 2 at {best}": f"strategy2:{best}", "rigid": "rigid"}
        policies = ["strategy3:0.6", *(f"shield:{c}:{G12}" for c in limits), *refs.values()]
        present = {r["policy"] for r in rows if r["case"] == case}
        out += table(rows, case, [p for p in policies if p in present], refs)
    (HERE / "strategy3.md").write_text("\n".join(out))


def limit_figure():
    """Median days against the limit generalist12 flew behind, per design and inclination,
    with strategy 2 at its best chi as a line, the hinge-30 specialists' medians as a band
    on the paper's system, and tumble-free points filled."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    src = Path("results/campaigns/designs32_g12/sources")
    rows = rows_of(DESIGNS, *src.iterdir(), HERE / "sources" / "limits_g12_0107",
                   HERE / "sources" / "limits_g12_10", *PAPER_G12)
    panels = (("design 01", 25), ("design 07", 25), ("design 10", 8), ("44 deg", 21),
              ("65 deg", 18))
    fig, axes = plt.subplots(1, len(panels), figsize=(15, 3.2))
    for ax, (case, best) in zip(axes, panels):
        points = []
        for chi in (8, 12, 16, 18, 20, 21, 25, 30):
            mine = [r for r in rows if r["case"] == case and r["policy"] == f"shield:{chi}:{G12}"]
            if mine:
                s = policy_summary(mine)
                points.append((chi, s["days_osculating_median"], s["tumbles"] == 0))
        chis, days, stable = zip(*points)
        ax.plot(chis, days, "-", color="C0")
        ax.scatter(chis, days, c=["C0" if ok else "white" for ok in stable], edgecolors="C0",
                   zorder=3, label="generalist12 behind chi")
        ref = policy_summary([r for r in rows if r["case"] == case
                              and r["policy"] == f"strategy2:{best}"])["days_osculating_median"]
        ax.axhline(ref, color="C1", ls="--", label=f"strategy 2 at its best chi ({best})")
        specialists = [policy_summary([r for r in rows if r["case"] == case and r["policy"]
                                       == f"ppo-hinge30-seed{k}"])["days_osculating_median"]
                       for k in range(3)]
        if all(d is not None for d in specialists):
            ax.axhspan(min(specialists), max(specialists), color="0.8",
                       label="hinge-30 specialists (3 seeds)")
            ax.legend(fontsize=7)
        ax.set_title(case)
        ax.set_xlabel("shield limit chi [deg]")
    axes[0].set_ylabel("median deorbit [days], K = 32")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "limit_sweep.png", dpi=110)


if __name__ == "__main__":
    paper()
    strategy3()
    limit_figure()
    print(f"wrote {HERE}/paper.md, strategy3.md and limit_sweep.png")
