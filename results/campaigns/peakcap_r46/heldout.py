"""Round 46's held-out flights (PROTOCOL.md: flown only if its rule is adopted): held-out 10,
the one held-out design whose flight the rule changes (C_u I_max 3.26, strategy 2's fastest
stable chi in 8-45 is 8 on the committed sweeps, p95 peak 69.7 deg, so the cap at 66.7), from
seed 0's and seed 1's 32 starts, 365 d, against strategy 2 at its best chi (seed 0; the
held-out sweeps, 10's fine one included), the rigid tether and round 42's shipped flight on
the same starts. From the repository root, single-threaded:

    python results/campaigns/peakcap_r46/heldout.py fly SEED    # SEED 0 or 1
    python results/campaigns/peakcap_r46/heldout.py compare     # writes heldout/results.md
"""
import sys
from pathlib import Path

from campaigns import CampaignSpec, run_campaign
from campaigns.analysis import best_stable_chi
from campaigns.designs import design_case, heldout_designs, select_designs
from campaigns.flights import SHIPPED_GENERALIST, sweep_flight
from campaigns.round_scripts import load_round_script

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parent
r39 = load_round_script(CAMPAIGNS / "imitation_r39" / "heldout.py")  # the sweeps' rows
r30 = load_round_script(CAMPAIGNS / "imitation_r30" / "compare.py")
r36c = load_round_script(CAMPAIGNS / "caps_r36" / "compare.py")
ROUND = 46
RULES_ROUND = 46
"""The rules its flight follows (round 47's heldout.py sets both, and the reference)."""
TITLE = "# Round 46's held-out flights: held-out 10 behind the cap at strategy 2's peak"
REFERENCE = "round 42's flight"
NOTE = ("Round 42's flight names the candidate path it flew, ppo-dagger41r1-seed0, of which "
        "results/agents/generalist42 is a byte copy.")


def design() -> dict:
    (d10,) = select_designs(heldout_designs(), ["10"])
    return d10


def folder(seed: int) -> Path:
    return HERE / "heldout" / f"heldout_s{seed}_d{ROUND}_10"


def reference(seed: int) -> Path:
    """The campaign of the flight it replaced, from the same starts."""
    return CAMPAIGNS / "imitation_r42" / "heldout" / f"heldout_s{seed}_d42_10"


def flight() -> str:
    """The flight on held-out 10 by round RULES_ROUND's rules (46: the cap at P - 3 without
    a ceiling)."""
    return sweep_flight(design(), r39.sweep_rows(), SHIPPED_GENERALIST,
                        rules_round=RULES_ROUND)


def compare():
    case = design()["name"]
    columns = ("ratio to strategy 2 at best chi", "ratio to the rigid tether",
               f"ratio to {REFERENCE}", "strategy 2's best stable chi",
               "no later than 1 % after strategy 2 (medians)",
               "switch binds: 10 % sooner and a lower p95 peak")
    out = [TITLE, "", "Written by heldout.py from the committed run tables; K = 32 paired "
           "starts from each seed, 365 d. Strategy 2's sweeps are seed 0's only."
           + (f" {NOTE}" if NOTE else ""), ""]
    for seed in (0, 1):
        rows = r30.runs_of(*([*r30.SWEEP_FOLDERS] if seed == 0 else []), reference(seed),
                           folder(seed))
        new = flight()
        if not any(r["policy"] == new for r in rows):
            continue
        (old,) = {r["policy"] for r in r30.runs_of(reference(seed))}
        best = best_stable_chi(rows, case)["best"] if seed == 0 else None
        out += [f"## Seed {seed}'s starts", "", *r30.header(columns)]
        for policy, replaced in ((new, old), (old, "-")):
            refs = (best, "rigid", replaced) if seed == 0 else ("-", "-", replaced)
            text = r30.line(rows, case, policy, refs)
            out.append(text[:-1] + f"| {r30.best_chi_text(rows, case) if seed == 0 else '-'}"
                       f" | {r36c.aims(rows, case, policy, best)} |")
        if best is not None:
            out.append(r30.line(rows, case, best, ("-",) * 3) + " - | - | - |")
        out.append("")
    (HERE / "heldout" / "results.md").write_text("\n".join(out))
    print("\n".join(out))


def main(argv):
    if argv[1:] == ["compare"]:
        compare()
    elif len(argv) == 3 and argv[1] == "fly" and argv[2] in ("0", "1"):
        seed = int(argv[2])
        folder(seed).parent.mkdir(exist_ok=True)
        spec = CampaignSpec([flight()], [design_case(design())], starts=32, seed=seed,
                            max_days=365.0, chunk_size=8, name=folder(seed).name)
        print(spec.name, spec.policies[0], flush=True)
        run_campaign(spec, folder(seed), executor="inline", progress=False, figures=False,
                     resume=True)
    else:
        sys.exit("usage: heldout.py fly SEED (0 or 1), or heldout.py compare")


if __name__ == "__main__":
    main(sys.argv)
