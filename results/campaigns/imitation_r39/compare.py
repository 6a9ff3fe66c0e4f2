"""Writes results.md: round 39's candidate (generalist31 taught generalist25's actions on
the equatorial strong-current designs, DAgger) against generalist31 on PROTOCOL.md's rule,
which is round 37's (its compare.py, read for this round's flights), and its held-out
flights against strategy 2 at each design's best chi and generalist31's shipped flights.
From the repository root:

    python results/campaigns/imitation_r39/compare.py

The candidate's flights are in sources/val39_* (flown by imitation_r30/validate.sh with
ROUND=39), generalist31's are round 31's val31_* (the same network, byte for byte).
Held-out: generalist31's shipped flights are round 31's (heldout_s*_d31_*) and, on 07,
round 38's behind the roll cap.
"""

from pathlib import Path

from campaigns.analysis import best_stable_chi
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r37 = load_round_script(CAMPAIGNS / "imitation_r37" / "compare.py")  # the rule
r37.HERE, r37.ROUND = HERE, "39"
r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")  # aims
r30 = r37.r30  # runs_of, line, header, best_chi_text, SWEEP_FOLDERS
ROUND = "39"
"""The round whose held-out flights (heldout/heldout_s*_dROUND_*) heldout() reads; round
40, which reuses heldout(), sets it, HERE, SHIPPED and shipped_folder."""
SHIPPED = "generalist31"
"""The shipped generalist the held-out flights are compared with (shipped_folder's)."""


def shipped_folder(seed: int, number: str) -> Path:
    """generalist31's shipped flight of a held-out design from seed's starts."""
    if number == "07":
        return CAMPAIGNS / "rollcap_r38" / "heldout" / f"heldout_s{seed}_07"
    return CAMPAIGNS / "imitation_r31" / "heldout" / f"heldout_s{seed}_d31_{number}"


def heldout() -> list[str]:
    out = []
    for seed in (0, 1):
        flown = r30.runs_of(*sorted(HERE.glob(f"heldout/heldout_s{seed}_d{ROUND}_*")))
        if not flown:
            continue
        numbers = sorted({r["case"].split()[-1] for r in flown})
        shipped = r30.runs_of(*(shipped_folder(seed, n) for n in numbers))
        references = shipped + ([r for r in r30.runs_of(*r30.SWEEP_FOLDERS)
                                 if r["case"].split()[-1] in numbers] if seed == 0 else [])
        rows = references + flown
        columns = (f"ratio to {SHIPPED}'s shipped flight",) + (
            ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
             "strategy 2's best stable chi", "no later than 1 % after strategy 2",
             "switch binds: 10 % sooner and a lower p95 peak") if seed == 0 else ())
        out += [f"## Held-out designs, seed {seed}'s 32 starts (365 d)", ""] + \
            r30.header(columns)
        for case in r30.by_design({r["case"] for r in flown}):
            policy = next(r["policy"] for r in flown if r["case"] == case)
            reference = next(r["policy"] for r in shipped if r["case"] == case)
            if seed == 0:
                best = best_stable_chi(rows, case)["best"]
                text = r30.line(rows, case, policy, (reference, best, "rigid"))
                text = text[:-1] + f"| {r30.best_chi_text(rows, case)} | " \
                    f"{r36c.aims(rows, case, policy, best)} |"
            else:
                text = r30.line(rows, case, policy, (reference,))
            out += [text, r30.line(rows, case, reference, ("-",) * len(columns))]
        out.append("")
    return out


def main():
    out = ["# Round 39: generalist31 taught generalist25's equatorial actions, with DAgger",
           "", "Written by compare.py from the committed run tables.", ""]
    table_a, passed_a = r37.polar()
    table_b, passed_b = r37.others()
    out += table_a + table_b
    if passed_a is not None and passed_b is not None:
        out += r30.rule_verdict(passed_a, passed_b)
    out += heldout()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
