"""Writes results.md: round 37's candidate (generalist31 taught round 24's planner again on
the equatorial strong-current designs, DAgger) against generalist31 on PROTOCOL.md's rule.
It was not chosen, so its held-out flights were not flown. From the repository root:

    python results/campaigns/imitation_r37/compare.py

The candidate's flights are in sources/val37_* (flown by imitation_r30/validate.sh with
ROUND=37), generalist31's are round 31's val31_* (the same network, byte for byte).
"""

import math
from pathlib import Path

from agents.validation import load_validation_runs, validation_scores
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
# runs_of, geometric_mean_days, eleven_cases, rule_verdict
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py", "compare30")
r30.TOLERANCE_B = 1.0  # this round's (b): at most generalist31's geometric mean
ROUND31 = CAMPAIGNS / "imitation_r31" / "sources"
TOLERANCE_A = 1.005
EQUATORIAL = ("validation 03", "validation 07", "validation 08", "validation 09")
"""The strong-current cases within 60 deg of the equatorial plane among the eleven."""
ROUND = "37"
"""The round whose candidate (ppo-daggerROUND...) and flights (sources/valROUND_*) are read;
round 39, which keeps this rule, sets it and HERE and TITLE."""
TITLE = "# Round 37: generalist31 taught round 24's planner again, with DAgger"
REFERENCE_POLAR = ROUND31 / "val31_polar"
"""(a)'s reference flights; round 40, which keeps (a), sets them and REFERENCE_NAME."""
REFERENCE_NAME = "generalist31"


def is_candidate(policy: str) -> bool:
    return f"dagger{ROUND}" in policy


def polar() -> tuple[list[str], bool | None]:
    """(a): the candidate on validation 10-13 behind chi 45, no cap at flight, against
    REFERENCE_NAME's REFERENCE_POLAR (generalist31's val31_polar)."""
    mine = r30.runs_of(HERE / "sources" / f"val{ROUND}_polar")
    if not mine:
        return [], None
    rows = mine + r30.runs_of(REFERENCE_POLAR)
    out = ["## (a) Polar validation designs 10-13 (K = 8, seed 1, 200 d, behind chi 45)", ""]
    out += r30.header((f"ratio to {REFERENCE_NAME}",))
    reference = next(r["policy"] for r in rows if not is_candidate(r["policy"]))
    candidate = mine[0]["policy"]
    for case in r30.by_design({r["case"] for r in mine}):
        out += [r30.line(rows, case, candidate, (reference,)),
                r30.line(rows, case, reference, ("-",))]
    g_new, t_new, n_new = r30.geometric_mean_days(mine, lambda c: candidate)
    g_old, _, _ = r30.geometric_mean_days(rows, lambda c: reference)
    passed = t_new == 0 and g_new <= TOLERANCE_A * g_old
    out += ["", f"(a): the candidate {t_new} / {n_new} tumbles, geometric mean {g_new:.1f} d "
            f"against {TOLERANCE_A} x {g_old:.1f} = {TOLERANCE_A * g_old:.1f}: "
            + ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


def others() -> tuple[list[str], bool | None]:
    """(b): round 22's eleven cases, and the equatorial strong-current ones among them."""
    mine = r30.other_validation_folders(HERE / "sources", ROUND)
    if len(mine) < 5:
        return [], None
    theirs = r30.other_validation_folders(ROUND31, "31")
    out, passed = r30.eleven_cases(theirs, mine, "generalist31", is_candidate)
    rows, max_days = load_validation_runs(list(theirs) + list(mine))
    scores = {("candidate" if is_candidate(s["policy"]) else "generalist31"): s
              for s in validation_scores(rows, max_days)}
    g = {name: math.exp(sum(math.log(s["median_days"][c]) for c in EQUATORIAL) /
                        len(EQUATORIAL)) for name, s in scores.items()}
    faster = g["candidate"] < g["generalist31"]
    out += [f"On {', '.join(EQUATORIAL)}: geometric mean {g['candidate']:.2f} d against "
            f"generalist31's {g['generalist31']:.2f}: "
            + ("**lower**" if faster else "**not lower**") + ".", ""]
    return out, passed and faster


def main():
    out = [TITLE, "",
           "Written by compare.py from the committed run tables.", ""]
    table_a, passed_a = polar()
    table_b, passed_b = others()
    out += table_a + table_b
    if passed_a is not None and passed_b is not None:
        out += r30.rule_verdict(passed_a, passed_b)
    (HERE / "results.md").write_text("\n".join(out))
    print("\n".join(out))


if __name__ == "__main__":
    main()
