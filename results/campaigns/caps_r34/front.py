"""Draws front07.png: held-out 07's speed-libration front from seed 0's 32 starts (365 d):
median deorbit days against the p95 peak libration, for strategy 2 over chi, generalist31
behind each energy cap (round 34, its rule's cap and the exploration's; round 36's at
strategy 2's peak plus 2, 39.1; round 38's at a roll's energy of that peak less 1, 42.9)
and uncapped (round 31), the planner without the repeat
(round 29) and the rigid tether. From the repository root:

    python results/campaigns/caps_r34/front.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from campaigns.engine import read_runs  # noqa: E402
from campaigns.stats import policy_summary  # noqa: E402

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
SOURCES = [CAMPAIGNS / "designs32" / "sources" / "designs32_baselines",
           CAMPAIGNS / "designs32" / "sources" / "designs32_s2wide",
           CAMPAIGNS / "designs32" / "sources" / "designs32_s2fine07",
           CAMPAIGNS / "planner_r29" / "heldout" / "planner07_s0",
           CAMPAIGNS / "imitation_r31" / "heldout" / "heldout_s0_d31_07",
           *sorted((HERE / "heldout").glob("heldout_s0_*")),
           *sorted((HERE / "explorations").glob("explore_s0_*")),
           CAMPAIGNS / "caps_r36" / "heldout" / "heldout_s0_07",
           CAMPAIGNS / "rollcap_r38" / "heldout" / "heldout_s0_07"]


def point(rows, policy):
    s = policy_summary([r for r in rows if r["policy"] == policy])
    return s["peak_libration_p95"], s["days_osculating_median"], s["tumbles"]


def main():
    rows = [r for f in SOURCES for r in read_runs(f / "runs.parquet") if r["case"] == "design 07"]
    policies = sorted({r["policy"] for r in rows})
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    chis = sorted((float(p.split(":")[1]), p) for p in policies if p.startswith("strategy2:"))
    s2 = [(chi, *point(rows, p)) for chi, p in chis]
    ok = [(chi, x, y) for chi, x, y, tumbles in s2 if y is not None and not tumbles]
    ax.plot([x for _, x, _ in ok], [y for _, _, y in ok], "o-", color="C0",
            label="strategy 2 over chi (no tumble in 32)")
    for chi, x, y in ok:
        ax.annotate(f"{chi:g}", (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
    capped = sorted((float(p.split(":")[1]), p) for p in policies if p.startswith("cap:"))
    uncapped = next(p for p in policies if "dagger31" in p)
    gen = [(f"cap {c:g}", *point(rows, p)) for c, p in capped] + \
        [("no cap", *point(rows, uncapped))]
    ax.plot([g[1] for g in gen], [g[2] for g in gen], "s-", color="C3",
            label="generalist31 behind chi 45, by energy cap")
    offsets = {"cap 39.1": (-48, -2), "cap 40": (-6, -14), "cap 42.9": (-30, -16),
               "cap 45": (4, 4)}  # the caps of 39-45 deg lie close together
    for name, x, y, _ in gen:
        ax.annotate(name, (x, y), fontsize=7, xytext=offsets.get(name, (-12, -12)),
                    textcoords="offset points")
    x, y, _ = point(rows, "planner:35:30")
    ax.plot([x], [y], "D", color="C2", label="planner:35:30 (round 29)")
    x, y, _ = point(rows, "rigid")
    ax.axhline(y, color="0.5", ls="--", lw=0.8, label=f"rigid tether ({y:.1f} d)")
    best = point(rows, "strategy2:24")
    ax.axhline(0.9 * best[1], color="C1", ls=":", lw=0.8,
               label="0.90 of strategy 2 at chi 24 (the aim)")
    ax.axvline(best[0], color="C1", ls=":", lw=0.8)
    ax.set_xlabel("p95 peak libration over 32 starts [deg]")
    ax.set_ylabel("median deorbit days")
    ax.set_title("held-out 07 (97.5 deg, C_u I_max 0.12), seed 0's 32 starts")
    ax.set_ylim(20, 75)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper center")
    fig.tight_layout()
    fig.savefig(HERE / "front07.png", dpi=90)
    print(f"wrote {HERE / 'front07.png'}")


if __name__ == "__main__":
    main()
