"""Writes results.md: round 40's candidate (generalist39 taught the PPO hinge 40
specialist's actions on the paper's system, DAgger) against generalist39 on PROTOCOL.md's
rule, and, if it is chosen, its held-out flights against strategy 2 at each design's best
chi and generalist39's shipped flights, and its default campaign on the paper's system.
From the repository root:

    python results/campaigns/imitation_r40/compare.py

The candidate's flights are in sources/val40_* (flown by imitation_r30/validate.sh with
ROUND=40); generalist39's are round 39's val39_* (the same network, byte for byte), its
held-out flights round 39's heldout/heldout_s*_d39_*.
"""

from pathlib import Path

from scipy.stats import gmean

from agents.validation import load_validation_runs, validation_scores
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
ROUND39 = CAMPAIGNS / "imitation_r39"
TOLERANCE = 1.005
PAPER = ("validation paper 44 deg", "validation paper 65 deg")
ROUND = "40"
"""The round whose candidate (ppo-daggerROUND...) and flights (sources/valROUND_*,
heldout/heldout_s*_dROUND_*) are read; round 41, which keeps this rule, sets it, HERE and
TITLE."""
TITLE = ("# Round 40: generalist39 taught the hinge 40 specialist's actions on the paper's "
         "system, with DAgger")
r37 = load_round_script(CAMPAIGNS / "imitation_r37" / "compare.py")  # (a)
r37.REFERENCE_POLAR, r37.REFERENCE_NAME = ROUND39 / "sources" / "val39_polar", "generalist39"
r39 = load_round_script(ROUND39 / "compare.py")  # the held-out tables
r39.SHIPPED = "generalist39"
r39.shipped_folder = lambda seed, number: ROUND39 / "heldout" / f"heldout_s{seed}_d39_{number}"
r30 = r37.r30  # tables, verdict


def is_candidate(policy: str) -> bool:
    return f"dagger{ROUND}" in policy


def polar() -> tuple[list[str], bool | None]:
    """(a): round 37's, validation 10-13 behind chi 45 against generalist39's val39_polar."""
    r37.HERE, r37.ROUND, r37.TOLERANCE_A = HERE, ROUND, TOLERANCE
    return r37.polar()


def others() -> tuple[list[str], bool | None]:
    """(b): round 22's eleven cases: no more tumbles, the nine that are not the paper's
    system within TOLERANCE of generalist39's geometric mean, the paper's two below it."""
    mine = r30.other_validation_folders(HERE / "sources", ROUND)
    if len(mine) < 5:
        return [], None
    theirs = r30.other_validation_folders(ROUND39 / "sources", "39")
    r30.TOLERANCE_B = TOLERANCE
    out, _ = r30.eleven_cases(theirs, mine, "generalist39", is_candidate)
    out = out[:-3]  # the eleven-case verdict is not this round's (b)
    rows, max_days = load_validation_runs(list(theirs) + list(mine))
    scores = {("candidate" if is_candidate(s["policy"]) else "generalist39"): s
              for s in validation_scores(rows, max_days)}
    days = {name: s["median_days"] for name, s in scores.items()}
    nine = {name: gmean([v for c, v in d.items() if c not in PAPER])
            for name, d in days.items()}
    paper = {name: gmean([d[c] for c in PAPER]) for name, d in days.items()}
    tumbles = {name: s["tumbles"] for name, s in scores.items()}
    passed = tumbles["candidate"] <= tumbles["generalist39"] and \
        nine["candidate"] <= TOLERANCE * nine["generalist39"] and \
        paper["candidate"] < paper["generalist39"]
    out += ["", f"(b): the candidate {tumbles['candidate']} tumbles against "
            f"{tumbles['generalist39']}; on the nine cases that are not the paper's system a "
            f"geometric mean of {nine['candidate']:.2f} d against {TOLERANCE} x "
            f"{nine['generalist39']:.2f} = {TOLERANCE * nine['generalist39']:.2f}; on the "
            f"paper's two {paper['candidate']:.2f} d against {paper['generalist39']:.2f}: "
            + ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


def heldout() -> list[str]:
    """Round 39's held-out tables for this round's flights against generalist39's."""
    r39.HERE, r39.ROUND = HERE, ROUND
    return r39.heldout()


def main():
    out = [TITLE, "", "Written by compare.py from the committed run tables.", ""]
    table_a, passed_a = polar()
    table_b, passed_b = others()
    out += table_a + table_b
    if passed_a is not None and passed_b is not None:
        out += r30.rule_verdict(passed_a, passed_b)
    out += heldout()
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
