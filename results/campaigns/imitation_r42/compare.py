"""Writes results.md: round 42's shipping flights (PROTOCOL.md), round 41's candidate with
the paper's system behind cap:89:shield:45: the default campaign's cases on the paper's
system against the specialists, strategy 2 at chi 18 and generalist39, paired, and the
held-out designs against strategy 2 at each design's best chi and generalist39's shipped
flights (round 40's compare.py, read for this round's flights). From the repository root:

    python results/campaigns/imitation_r42/compare.py

The default campaign's references are the one of 2026-12-23 (`edt-gym evaluate`, K = 16,
seed 0), copied to paper/default_20261223; generalist39's flight of the same starts is
round 39's paper/paper39.
"""

from pathlib import Path

from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r40 = load_round_script(CAMPAIGNS / "imitation_r40" / "compare.py")
r40.HERE, r40.ROUND = HERE, "42"
r30 = r40.r30
DEFAULT = HERE / "paper" / "default_20261223"


def paper() -> list[str]:
    mine = r30.runs_of(HERE / "paper" / "paper42")
    if not mine:
        return []
    rows = mine + r30.runs_of(DEFAULT, CAMPAIGNS / "imitation_r39" / "paper" / "paper39")
    policies = sorted({r["policy"] for r in rows})
    hinge40 = next(p for p in policies if p.endswith("ppo_hinge40"))
    hinge30 = next(p for p in policies if p.endswith("ppo_hinge30"))
    g39 = next(p for p in policies if "dagger39" in p)
    out = ["## The paper's system: the default campaign's cases and starts (K = 16, seed 0, "
           "365 d)", ""] + r30.header(("ratio to strategy 2 at chi 18", "ratio to hinge 40"))
    for case in ("44 deg", "65 deg"):
        for policy in (mine[0]["policy"], g39, hinge40, hinge30, "strategy2:18"):
            out.append(r30.line(rows, case, policy, ("strategy2:18", hinge40)))
    return out + [""]


if __name__ == "__main__":
    out = ["# Round 42: round 41's candidate, the paper's system behind the switch without caps",
           "", "Written by compare.py from the committed run tables.", ""]
    out += paper() + r40.heldout()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))
