"""Writes explorations.md: validation round 10's explorations of generalist16's seed 0 (and,
on the paper's system, of generalist15's seed 2, the ninth round's candidate; K = 32, 365 d,
seed 0; never entered into a selection), from the committed run tables:

- the paper's system behind chi 30, against the hinge-30 specialists, strategy 2 at its best
  chi (21 at 44 deg, 18 at 65), and generalist12 and generalist13 behind 30;
- held-out designs behind round 4's limits, against strategy 2 at the design's best chi,
  generalist12 (the same limit) and generalist15's seed 2.

Ratios: the mean over the starts both reached the goal of days / the reference's days, with
a 95 % paired bootstrap interval (`campaigns.analysis.mean_paired_ratio`). From the
repository root:

    python results/campaigns/validation_g16/explorations/compare.py
"""

from pathlib import Path

from campaigns.analysis import best_stable_chi, mean_paired_ratio
from campaigns.engine import read_runs
from campaigns.round_scripts import load_round_script
from campaigns.stats import policy_summary

HERE = Path(__file__).parent
CAMPAIGNS = HERE.parents[1]
_limits_g12 = load_round_script(CAMPAIGNS / "limits_g12" / "compare.py", "limits_g12_compare")
rows_of = _limits_g12.rows_of
"""The committed runs of folders, their first 32 starts, with the specialists' specs
(flown from another checkout) reduced to their run folder's name."""
PAPER_REFERENCES = (CAMPAIGNS / "paper64" / "sources" / "baselines64",
                    CAMPAIGNS / "paper64" / "sources" / "agents64_ppo",
                    CAMPAIGNS / "limits_g12" / "sources" / "paper32_g12_chi30_44",
                    CAMPAIGNS / "limits_g12" / "sources" / "paper32_g12_chi30_65",
                    CAMPAIGNS / "validation_g13" / "paper32_g13s0_chi30")
HELDOUT_REFERENCES = (CAMPAIGNS / "designs32" / "sources" / "designs32_baselines",
                      *sorted((CAMPAIGNS / "designs32_g12" / "sources").glob("*")),
                      *sorted((CAMPAIGNS / "validation_g15" / "explorations").glob(
                          "heldout_g15s2_*")))
BEST_CHI = {"44 deg": 21, "65 deg": 18}
"""Strategy 2's best stable chi on the paper's system (limits_g12/paper.md); on a held-out
design it is found from the committed sweep (``campaigns.analysis.best_stable_chi``)."""
G12 = "results/agents/generalist12"
G13 = "runs/sweeps/generalist13/runs/ppo-generalist13-seed0"


def cell(rows, policy, reference, case):
    if not any(r["policy"] == reference and r["case"] == case for r in rows):
        return "not flown"
    ratio = mean_paired_ratio(rows, policy, reference, case)
    if ratio is None:
        return "-"
    if ratio[1] != ratio[1]:  # the bootstrap's NaN: every start's ratio the same
        return f"{ratio[0]:.3f} (no spread)"
    return "{:.3f} [{:.3f}, {:.3f}]".format(*ratio)


def line(rows, runs, references, flight):
    case, policy = runs[0]["case"], runs[0]["policy"]
    s = policy_summary(runs)
    days = s["days_osculating_median"]
    return (f"| {flight} | {case} | {s['tumbles']} / {s['runs']} | "
            f"{'-' if days is None else f'{days:.1f}'} | {s['peak_libration_p95']:.1f} | " +
            " | ".join(cell(rows, policy, ref, case) if ref else "none stable"
                       for ref in references) + " |")


def section(here: Path, flights: dict, reference_folders, references_of) -> list[str]:
    """The table rows of each flight label's folders (glob patterns under here), each flight
    read once and paired with the reference folders' runs; references_of(rows, runs) names
    the specs each flight is compared with (None: 'none stable')."""
    flown = {label: [read_runs(f / "runs.parquet") for f in sorted(here.glob(pattern))]
             for label, pattern in flights.items()}
    rows = rows_of(*reference_folders) + [r for runs_list in flown.values()
                                          for runs in runs_list for r in runs]
    return [line(rows, runs, references_of(rows, runs), label)
            for label, runs_list in flown.items() for runs in runs_list]


def same_limit(rows, runs, name):
    """The spec of name's flight (a policy spec containing it) on the case of runs, behind
    the same shield limit; "none" if it was not flown."""
    case, limit = runs[0]["case"], runs[0]["policy"].split(":")[1]
    return next((r["policy"] for r in rows if r["case"] == case and name in r["policy"]
                 and r["policy"].split(":")[1] == limit), "none")


def paper_references(rows, runs):
    return (*(f"ppo-hinge30-seed{s}" for s in range(3)),
            f"strategy2:{BEST_CHI[runs[0]['case']]}", f"shield:30:{G12}", f"shield:30:{G13}")


def heldout_references(rows, runs):
    case, limit = runs[0]["case"], runs[0]["policy"].split(":")[1]
    g12 = next(r["policy"] for r in rows if r["case"] == case and
               r["policy"].endswith(G12) and r["policy"].split(":")[1] == limit)
    g15 = next((r["policy"] for r in rows
                if r["case"] == case and "generalist15" in r["policy"]), "none")
    return best_stable_chi(rows, case)["best"], g12, g15


PAPER_COLUMNS = ("ratio to hinge 30 seed 0", "seed 1", "seed 2",
                 "ratio to strategy 2 at best chi", "ratio to generalist12 behind 30",
                 "ratio to generalist13 seed 0 behind 30")


def explorations(here: Path, title: str, paper_flights: dict, heldout_flights: dict,
                 paper_limit: int | str = 30, extra_paper=None):
    """Writes here/explorations.md: each flight label's folders (glob patterns under here)
    on the paper's system (behind chi paper_limit) and on held-out designs, against the
    references above; extra_paper (column heading, folders, spec) adds a paper reference."""
    columns, folders, refs = PAPER_COLUMNS, PAPER_REFERENCES, paper_references
    if extra_paper:
        name, extra_folders, spec = extra_paper
        columns, folders = (*columns, name), (*folders, *extra_folders)

        def refs(rows, runs):
            return (*paper_references(rows, runs), spec)
    out = [f"# {title} (K = 32, 365 d, paired)", "",
           f"## The paper's system, behind chi {paper_limit}", "",
           "| flight | case | tumbles | median d | p95 peak [deg] | " + " | ".join(columns) +
           " |", "|" + "---|" * (5 + len(columns))]
    out += section(here, paper_flights, folders, refs)
    out += ["", "## Held-out designs, behind round 4's limits", "",
            "| flight | case | tumbles | median d | p95 peak [deg] | ratio to strategy 2 at "
            "best chi | ratio to generalist12 | ratio to generalist15 seed 2 |", "|" + "---|" * 8]
    out += section(here, heldout_flights, HELDOUT_REFERENCES, heldout_references)
    (here / "explorations.md").write_text("\n".join(out) + "\n")
    print("\n".join(out))


def main():
    explorations(HERE, "generalist16 seed 0: explorations",
                 {"generalist16 seed 0": "paper32_g16s0_*",
                  "generalist15 seed 2": "paper32_g15s2_*"},
                 {"generalist16 seed 0": "heldout_g16s0_*"})


if __name__ == "__main__":
    main()
