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

import importlib.util
import math
from pathlib import Path

from agents.validation import load_validation_runs, validation_scores
from campaigns.analysis import best_stable_chi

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


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


r30 = _load("compare30", CAMPAIGNS / "imitation_r30" / "compare.py")  # tables, verdict
r36c = _load("compare36", CAMPAIGNS / "caps_r36" / "compare.py")  # aims


def is_candidate(policy: str) -> bool:
    return f"dagger{ROUND}" in policy


def geometric_mean(values) -> float:
    values = list(values)
    return math.exp(sum(math.log(v) for v in values) / len(values))


def polar() -> tuple[list[str], bool | None]:
    """(a): validation 10-13 behind chi 45 against generalist39's val39_polar."""
    mine = r30.runs_of(HERE / "sources" / f"val{ROUND}_polar")
    if not mine:
        return [], None
    rows = mine + r30.runs_of(ROUND39 / "sources" / "val39_polar")
    out = ["## (a) Polar validation designs 10-13 (K = 8, seed 1, 200 d, behind chi 45)", ""]
    out += r30.header(("ratio to generalist39",))
    reference = next(r["policy"] for r in rows if not is_candidate(r["policy"]))
    candidate = mine[0]["policy"]
    for case in r30.by_design({r["case"] for r in mine}):
        out += [r30.line(rows, case, candidate, (reference,)),
                r30.line(rows, case, reference, ("-",))]
    g_new, t_new, n_new = r30.geometric_mean_days(mine, lambda c: candidate)
    g_old, _, _ = r30.geometric_mean_days(rows, lambda c: reference)
    passed = t_new == 0 and g_new <= TOLERANCE * g_old
    out += ["", f"(a): the candidate {t_new} / {n_new} tumbles, geometric mean {g_new:.1f} d "
            f"against {TOLERANCE} x {g_old:.1f} = {TOLERANCE * g_old:.1f}: "
            + ("**passes**" if passed else "**fails**") + ".", ""]
    return out, passed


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
    nine = {name: geometric_mean(v for c, v in d.items() if c not in PAPER)
            for name, d in days.items()}
    paper = {name: geometric_mean(d[c] for c in PAPER) for name, d in days.items()}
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
    out = []
    for seed in (0, 1):
        flown = r30.runs_of(*sorted(HERE.glob(f"heldout/heldout_s{seed}_d{ROUND}_*")))
        if not flown:
            continue
        numbers = sorted({r["case"].split()[-1] for r in flown})
        shipped = r30.runs_of(*(ROUND39 / "heldout" / f"heldout_s{seed}_d39_{n}"
                                for n in numbers))
        sweeps = [r for r in r30.runs_of(*r30.SWEEP_FOLDERS)
                  if r["case"].split()[-1] in numbers] if seed == 0 else []
        rows = shipped + sweeps + flown
        columns = ("ratio to generalist39's shipped flight",) + (
            ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
             "strategy 2's best stable chi", "no later than 1 % after strategy 2",
             "switch binds: 10 % sooner and a lower p95 peak") if seed == 0 else ())
        out += [f"## Held-out designs, seed {seed}'s 32 starts (365 d)", ""] + \
            r30.header(columns)
        for case in r30.by_design({r["case"] for r in flown}):
            policy = next(r["policy"] for r in flown if r["case"] == case)
            g39 = next(r["policy"] for r in shipped if r["case"] == case)
            if seed == 0:
                best = best_stable_chi(rows, case)["best"]
                text = r30.line(rows, case, policy, (g39, best, "rigid"))
                text = text[:-1] + f"| {r30.best_chi_text(rows, case)} | " \
                    f"{r36c.aims(rows, case, policy, best)} |"
            else:
                text = r30.line(rows, case, policy, (g39,))
            out += [text, r30.line(rows, case, g39, ("-",) * len(columns))]
        out.append("")
    return out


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
