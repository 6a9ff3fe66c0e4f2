"""campaigns.flights: the shipped generalist's flight per design, checked against the specs
the committed held-out campaigns flew (round 42's, whose polar class flies behind round 38's
cap, which follows strategy 2's p95 peak on the design, and whose paper's system flies
behind the switch alone)."""

import json
from dataclasses import asdict

import pytest

from campaigns.analysis import best_chi_peak, flight_limit
from campaigns.designs import heldout_designs, select_designs
from campaigns.engine import read_runs
from campaigns.flights import SHIPPED_GENERALIST, generalist_flight, polar_cap_deg
from edt_gym.cli import DEFAULT_AGENTS, REPO
from edt_gym.params import TetherSystem

RESULTS = REPO / "results" / "campaigns"
ROUND38_AGENT = "results/agents/generalist31"
"""The agent round 38's validation and test campaigns flew."""


def shipping_campaign(n: str, seed: int = 0):
    """The held-out campaign that flew design n behind today's rules: round 47's for 10
    (the one that rounds 46 and 47's caps changed), round 49's for 07 (the polar class's,
    which its pitch cap changed), round 42's for the others."""
    if n == "10":
        return RESULTS / "peakceiling_r47" / "heldout" / f"heldout_s{seed}_d47_10"
    if n == "07":
        return RESULTS / "pitchcap_r49" / "heldout" / f"heldout_s{seed}_d49_07"
    return RESULTS / "imitation_r42" / "heldout" / f"heldout_s{seed}_d42_{n}"


def flown_spec(folder) -> str:
    """The one policy of a committed campaign, its agent path cut to the shipped one."""
    (policy,) = json.loads((folder / "campaign.json").read_text())["policies"]
    head, _, _ = policy.rpartition(":")
    return f"{head}:{SHIPPED_GENERALIST}"


def test_the_flight_per_held_out_design_is_what_its_shipping_campaigns_flew():
    """Strong-current designs where strategy 2 has no stable chi (04, 05, 08) need no limit
    or peak; 10, where it has one (chi 8 on the committed sweeps, p95 peak 69.7 deg), flies
    behind the cap at its ceiling, 58, as round 47 flew it, by round 46's rules behind the
    cap 3 deg below that peak as round 46 flew it, and by round 45's behind the equator cap
    as round 42 did; the polar class (07) takes
    strategy 2's p95 peak at its fastest stable chi (37.1 deg, from the committed fine
    sweep) and flies behind the cap at a roll's energy of 36.1 deg (asin(sqrt(4/3) sin 36.1
    deg) = 42.9) and, from round 49, a pitch cap of 20, as round 49 flew it (round 47's
    rules: the roll cap alone, as round 42's held-out 07 was flown); the
    rest take strategy 2's fastest stable chi, as the held-out campaigns were flown with
    it, and without it the error names limit_deg and its range."""
    for design in heldout_designs():
        n = design["name"][-2:]
        flown = flown_spec(shipping_campaign(n))
        if n == "10":
            for seed in (0, 1):
                assert flown_spec(shipping_campaign(n, seed)) == \
                    f"cap:58:shield:45:{SHIPPED_GENERALIST}"
                assert flown_spec(RESULTS / "peakcap_r46" / "heldout" /
                                  f"heldout_s{seed}_d46_10") == \
                    generalist_flight(design, strategy2_peak_deg=69.7, rules_round=46) == \
                    f"cap:66.7:shield:45:{SHIPPED_GENERALIST}"
            assert generalist_flight(design, strategy2_peak_deg=69.7) == flown
            assert generalist_flight(design, strategy2_peak_deg=69.7, rules_round=45) == \
                flown_spec(RESULTS / "imitation_r42" / "heldout" / "heldout_s0_d42_10") == \
                f"equator:45:shield:45:{SHIPPED_GENERALIST}"
            continue
        if n == "07":
            sweep = RESULTS / "designs32" / "sources" / "designs32_s2fine07" / "runs.parquet"
            peak = best_chi_peak(read_runs(sweep), "design 07")
            assert peak == 37.1
            for seed in (0, 1):
                flown = flown_spec(shipping_campaign(n, seed))
                assert flown == f"pitch:20:cap:42.9:shield:45:{SHIPPED_GENERALIST}"
                assert generalist_flight(design, strategy2_peak_deg=peak,
                                         strategy2_switch_binds=True) == flown
                before = flown_spec(RESULTS / "imitation_r42" / "heldout" /
                                    f"heldout_s{seed}_d42_07")
                assert before == f"cap:42.9:shield:45:{SHIPPED_GENERALIST}"
                assert generalist_flight(design, strategy2_peak_deg=peak,
                                         rules_round=47) == before
            with pytest.raises(ValueError, match=r"strategy2_peak_deg is needed .*\[1, 61\)"):
                generalist_flight(design)
            # 07 is in the polar class's low-current corner (C_u I_max 0.123), where round
            # 50's rule lifts the roll cap unless strategy 2's switch binds; it binds there
            # (7.1 % off at chi 24 on the fine sweep), so 07 keeps round 49's flight.
            limit = flight_limit(read_runs(sweep), "design 07", 8.0, 45.0)
            assert limit["switch_binds"] and limit["chi_deg"] == 24.0
            assert generalist_flight(design, strategy2_peak_deg=peak,
                                     strategy2_switch_binds=False) == \
                f"pitch:20:cap:89:shield:45:{SHIPPED_GENERALIST}"
            with pytest.raises(ValueError, match=r"strategy2_switch_binds is needed .* corner "
                                                 r"\(C_u I_max 0.123, below 0.15\)"):
                generalist_flight(design, strategy2_peak_deg=peak)
            continue
        if n in ("04", "05", "08"):
            assert generalist_flight(design) == flown
            continue
        limit = float(flown.split(":")[3])
        assert generalist_flight(design, limit) == flown
        with pytest.raises(ValueError, match=r"limit_deg is needed .*\[8, 45\] deg"):
            generalist_flight(design)


def test_the_papers_system_flies_the_default_campaigns_spec_and_bad_input_is_named():
    """The paper's system (C_u I_max 0.88) flies behind 45 with the caps lifted, as the
    default campaign does and round 42's shipping flight on it did; a limit outside the
    training range and a design without an inclination are errors."""
    paper = {**asdict(TetherSystem()), "inclination_deg": 65.0}
    assert generalist_flight(paper) in DEFAULT_AGENTS
    assert generalist_flight(paper) == f"cap:89:shield:45:{SHIPPED_GENERALIST}"
    assert generalist_flight(paper) == flown_spec(RESULTS / "imitation_r42" / "paper" /
                                                  "paper42")
    off_paper = {**paper, "sub_mass": 5.0}
    assert generalist_flight(off_paper, 20) == f"equator:45:shield:20:{SHIPPED_GENERALIST}"
    with pytest.raises(ValueError, match=r"limit_deg = 60 is outside .* \[8.0, 45.0\]"):
        generalist_flight(off_paper, 60)
    with pytest.raises(ValueError, match="design lacks inclination_deg"):
        generalist_flight(asdict(TetherSystem()))


def test_the_polar_cap_is_the_one_round_38_flew_on_its_validation_and_test_designs():
    """On each of round 38's validation designs the flight behind the roll cap at strategy
    2's peak less 1 deg (the rule's margin) is one the campaign flew, and on its test designs
    (its own four and round 36's) the first flight is generalist_flight's for the design and
    strategy 2's peak from the test sweep, by the rules before round 49's pitch cap (round
    38 flew generalist31, the rule is the same for any agent); a peak outside [1, 61) deg is
    refused by name."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "flights38", RESULTS / "rollcap_r38" / "flights.py")
    flights38 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(flights38)
    for case, peak in flights38.r36.validation_cases():
        folder = RESULTS / "rollcap_r38" / "validation" / f"val38_{case.name.replace(' ', '')}"
        policies = json.loads((folder / "campaign.json").read_text())["policies"]
        assert f"cap:{polar_cap_deg(peak):g}:shield:45:{ROUND38_AGENT}" in policies
        assert polar_cap_deg(peak) == flights38.roll_cap_deg(peak, 1.0)
    for designs, sweeps in ((flights38.test_designs(), RESULTS / "rollcap_r38" / "test"),
                            (flights38.r36.test_designs(), RESULTS / "caps_r36" / "test")):
        for design in designs:
            name = design["name"].replace(" ", "")
            sweep = next(sweeps.glob(f"sweep3?_{name}"))
            peak = best_chi_peak(read_runs(sweep / "runs.parquet"), design["name"])
            folder = RESULTS / "rollcap_r38" / "test" / f"test38_{name}"
            first = json.loads((folder / "campaign.json").read_text())["policies"][0]
            assert generalist_flight(design, agent=ROUND38_AGENT, strategy2_peak_deg=peak,
                                     rules_round=47) == first
    (d07,) = select_designs(heldout_designs(), ["07"])
    for bad in (0.5, 61.0, 95.0, float("nan")):
        with pytest.raises(ValueError, match=r"strategy2_peak_deg = .* \[1.0, 61.0\)"):
            generalist_flight(d07, strategy2_peak_deg=bad)


def test_limits_generalist_prints_the_flight_each_held_out_campaign_flew(capsys):
    """`edt-gym limits --generalist` on the committed strategy 2 sweeps of the held-out
    designs (the first sweep, the wide one and 07's fine one) prints, per design, the
    spec its shipping campaign flew (round 39's, read from their campaign.json), and says
    whether strategy 2's switch binds at its fastest stable chi (07: 7.1 % off at chi 24,
    the median's 95 % interval over the 32 starts 7.0-7.2 %, clear of 5 %).
    Another --range is refused by name."""
    from edt_gym.cli import main

    sweeps = RESULTS / "designs32" / "sources"
    folders = [str(sweeps / f) for f in ("designs32_baselines", "designs32_s2wide",
                                         "designs32_s2fine07")]
    assert main(["limits", *folders, "--generalist"]) == 0
    out = capsys.readouterr().out.splitlines()
    printed = dict(line.split(": generalist flight ") for line in out
                   if ": generalist flight " in line)
    assert len(printed) == 12
    (d07,) = [line for line in out if line.startswith("design 07: chi")]
    assert d07.startswith("design 07: chi 24 (fastest stable; strategy 2's p95 peak there "
                          "37.1 deg, the polar class's cap 42.9; its switch binds (off 7.1 % "
                          "[7.0, 7.2], more than 5 %)): shield:24:")
    for design in heldout_designs():
        n = design["name"][-2:]
        assert printed[design["name"]] == flown_spec(shipping_campaign(n)), n
    assert main(["limits", *folders, "--generalist", "--range", "8", "30"]) == 2
    assert "--generalist reads the limits in the generalist's training range, --range 8 45" \
        in capsys.readouterr().err


def test_sweep_flight_reads_the_flight_each_held_out_campaign_flew_from_the_sweep():
    """campaigns.flights.sweep_flight (flight_limit over 8-45 deg on strategy 2's committed
    held-out sweeps, then generalist_flight) gives, on every held-out design, the spec
    held-out campaign flew behind today's rules (its agent path cut to the shipped one)."""
    from campaigns.flights import sweep_flight

    sweeps = RESULTS / "designs32" / "sources"
    rows = [r for f in ("designs32_baselines", "designs32_s2wide", "designs32_s2fine07")
            for r in read_runs(sweeps / f / "runs.parquet")]
    for design in heldout_designs():
        n = design["name"][-2:]
        assert sweep_flight(design, rows) == flown_spec(shipping_campaign(n)), n


def test_designs_from_c_u_i_max_1_fly_the_strong_current_flight_without_a_limit():
    """Round 45's rule (round 44's candidate): from C_u I_max 1 (not 2) the strong-current
    flight, which needs no limit (nor, where strategy 2 has no stable chi, a peak); below it
    (and off the paper's system and the polar class) a limit is needed. The designs are the
    midcurrent exploration's (C_u I_max 1.02-1.89) and one with its current scaled to C_u
    I_max 0.95 (C_u I_max is proportional to I_max)."""
    from campaigns.designs import control_authority, draw_designs
    from campaigns.flights import STRONG_CURRENT_AUTHORITY

    assert STRONG_CURRENT_AUTHORITY == 1.0
    drawn = draw_designs(4, 2073, keep=lambda d: 1.0 <= d["control_authority"] < 2.0)
    for design in drawn:
        assert generalist_flight(design) == f"equator:45:shield:45:{SHIPPED_GENERALIST}"
    below = dict(drawn[0])
    below["max_current"] *= 0.95 / control_authority(below)
    assert control_authority(below) == pytest.approx(0.95)
    with pytest.raises(ValueError, match=r"C_u I_max 0.95, below 1,"):
        generalist_flight(below)
    assert generalist_flight(below, 20) == f"equator:45:shield:20:{SHIPPED_GENERALIST}"


def test_rounds_43_to_45_scripts_keep_the_flights_their_committed_campaigns_flew():
    """The scripts of rounds 43-45 read the shipped flight by the rules of their time
    (``rules_round``; until round 44 the strong-current flight from C_u I_max 2): on every design
    of round 43 (both seeds' sweeps), round 44 (exploration and test) and round 45's test
    it is the flight the committed campaign flew; fresh 02 (C_u I_max 1.89) flew behind
    strategy 2's chi 8, which today's rule replaces by the strong-current flight."""
    from campaigns.round_scripts import load_round_script

    r43 = load_round_script(RESULTS / "fresh_r43" / "flights.py")
    for seed in (0, 1):
        for design in r43.fresh_designs():
            flown = json.loads((r43.folder("generalist", design, seed) / "campaign.json")
                               .read_text())["policies"]
            assert [r43.flight(design, seed)] == flown, (design["name"], seed)
            if design["name"] == "fresh 02":
                assert flown == [f"equator:45:shield:8:{SHIPPED_GENERALIST}"]
                assert generalist_flight(design, 8) == \
                    f"equator:45:shield:45:{SHIPPED_GENERALIST}"
    for script in ("midcurrent_r44/explorations/explore.py", "midcurrent_r44/test.py",
                   "midcurrent_r45/test.py"):
        module = load_round_script(RESULTS / script)
        explore = getattr(module, "explore", module)
        for design in explore.designs():
            flown = json.loads((explore.folder("fly", design) / "campaign.json")
                               .read_text())["policies"]
            assert sorted({explore.shipped(design), explore.STRONG}) == flown, design["name"]
    design = r43.fresh_designs()[1]
    assert generalist_flight(design, 8, rules_round=44) == \
        f"equator:45:shield:8:{SHIPPED_GENERALIST}"
    for bad in (41, 51, 45.0):
        with pytest.raises(ValueError, match=r"rules_round = .* is outside the valid range "
                                             r"\[42, 50\]"):
            generalist_flight(design, 8, rules_round=bad)


def test_strong_current_designs_with_a_stable_chi_fly_the_cap_round_46_tested():
    """Round 46's rule: on each of its test designs (C_u I_max 1.0-3.9) the flight read from
    strategy 2's committed sweep is the cap 3 deg below strategy 2's p95 peak where the
    sweep has a stable chi, as the test flew it, and the strong-current flight where it has
    none; a peak that would put the cap outside 5-87 deg is refused by name."""
    from campaigns.flights import PEAK_CAP_MARGIN_DEG, peak_cap_deg, sweep_flight
    from campaigns.round_scripts import load_round_script

    assert PEAK_CAP_MARGIN_DEG == 3.0
    r46 = load_round_script(RESULTS / "peakcap_r46" / "test.py")
    explore = r46.explore
    capped = 0
    for design in r46.test_designs():
        rows = read_runs(explore.folder("sweep", design) / "runs.parquet")
        flown = json.loads((explore.folder("fly", design) / "campaign.json")
                           .read_text())["policies"]
        flight = sweep_flight(design, rows)
        assert flight in flown, design["name"]
        assert sweep_flight(design, rows, rules_round=45) == explore.STRONG
        if flight != explore.STRONG:
            capped += 1
            assert flight == explore.peak_caps(design)[0]
            peak = best_chi_peak(rows, design["name"])
            assert flight == f"cap:{peak_cap_deg(peak):g}:shield:45:{SHIPPED_GENERALIST}"
    assert capped >= 1
    for bad in (7.9, 90.5, float("nan")):
        with pytest.raises(ValueError, match=r"strategy2_peak_deg = .* \[8.0, 90.0\]"):
            peak_cap_deg(bad)
    with pytest.raises(ValueError, match=r"rules_round = 51 is outside the valid range"):
        peak_cap_deg(60.0, rules_round=51)


def test_the_cap_has_its_ceiling_where_round_46s_tumbled():
    """Round 47's ceiling: on its exploration's ceiling 05 (strategy 2's p95 peak 71.1 deg)
    the flight read from the sweep is the cap at 58, which flew there without a tumble;
    round 46's rules give the cap at 68.1, which tumbled in all 8 starts. Below the ceiling
    the cap is P - 3 under both rules."""
    from campaigns.flights import PEAK_CAP_CEILING_DEG, peak_cap_deg, sweep_flight
    from campaigns.round_scripts import load_round_script
    from campaigns.stats import policy_summary

    assert PEAK_CAP_CEILING_DEG == 58.0
    explore = load_round_script(RESULTS / "peakceiling_r47" / "explorations" / "explore.py")
    (design,) = [d for d in explore.designs() if d["name"] == "ceiling 05"]
    rows = read_runs(explore.folder("sweep", design) / "runs.parquet")
    flown = read_runs(explore.folder("fly", design) / "runs.parquet")
    assert best_chi_peak(rows, "ceiling 05") == 71.1
    today, before = sweep_flight(design, rows), sweep_flight(design, rows, rules_round=46)
    assert (today, before) == (f"cap:58:shield:45:{SHIPPED_GENERALIST}",
                               f"cap:68.1:shield:45:{SHIPPED_GENERALIST}")
    tumbles = {p: policy_summary([r for r in flown if r["policy"] == p])["tumbles"]
               for p in (today, before)}
    assert tumbles == {today: 0, before: 8}
    assert peak_cap_deg(55.0) == peak_cap_deg(55.0, rules_round=46) == 52.0
    assert peak_cap_deg(61.5) == 58.0 and peak_cap_deg(61.5, rules_round=46) == 58.5


def test_the_polar_class_flies_behind_the_pitch_cap_from_round_49():
    """Round 49's rule: on its test designs (six of the polar class) the two generalist
    flights its campaigns flew are generalist_flight's by round 47's rules (the roll cap at
    strategy 2's p95 peak less 1 deg) and by today's (that and a pitch cap of 20), read from
    each design's sweep; on its exploration's pitchcap 02, where the pitch carried the
    libration behind the roll cap alone (a p95 peak of 53.0 deg against strategy 2's 45.9),
    the pitch cap brought it below strategy 2's."""
    from campaigns.flights import POLAR_PITCH_CAP_DEG, sweep_flight
    from campaigns.round_scripts import load_round_script
    from campaigns.stats import policy_summary

    assert POLAR_PITCH_CAP_DEG == 20.0
    test = load_round_script(RESULTS / "pitchcap_r49" / "test.py")
    for design in test.test_designs():
        rows = read_runs(test.folder("sweep", design) / "runs.parquet")
        flown = json.loads((test.folder("fly", design) / "campaign.json").read_text())
        today = sweep_flight(design, rows, rules_round=49)
        before = sweep_flight(design, rows, rules_round=47)
        assert flown["policies"][:2] == [before, today]
        assert today == f"pitch:20:{before}" and before.startswith("cap:")
    explore = load_round_script(RESULTS / "pitchcap_r49" / "explorations" / "explore.py")
    (d02,) = [d for d in explore.designs() if d["name"] == "pitchcap 02"]
    rows = read_runs(explore.folder("sweep", d02) / "runs.parquet")
    flown = read_runs(explore.folder("fly", d02) / "runs.parquet")
    today, before = sweep_flight(d02, rows), sweep_flight(d02, rows, rules_round=47)
    assert today == sweep_flight(d02, rows, rules_round=49)  # C_u I_max 0.57: no corner
    peaks = {p: policy_summary([r for r in flown if r["policy"] == p])["peak_libration_p95"]
             for p in (today, before)}
    p = best_chi_peak(rows, "pitchcap 02")
    assert p == 45.9 and peaks[before] > p > peaks[today]


def test_the_polar_corner_flies_without_the_roll_cap_where_the_switch_does_not_bind():
    """Round 50's rule: on its test designs (eight of the polar class's low-current corner,
    C_u I_max below 0.15) the two flights its campaigns flew are generalist_flight's by round
    49's rules (the roll cap and the pitch cap) and the rule's, read from each design's sweep;
    by today's rules a design flies the rule's where strategy 2's switch does not bind at its
    fastest stable chi (five of the eight) and round 49's where it does (three)."""
    from campaigns.flights import POLAR_CORNER_AUTHORITY, sweep_flight
    from campaigns.round_scripts import load_round_script

    assert POLAR_CORNER_AUTHORITY == 0.15
    test = load_round_script(RESULTS / "corner_r50" / "test.py")
    lifted = kept = 0
    for design in test.designs():
        assert design["control_authority"] < POLAR_CORNER_AUTHORITY
        rows = read_runs(test.folder("sweep", design) / "runs.parquet")
        flown = json.loads((test.folder("fly", design) / "campaign.json").read_text())
        before = sweep_flight(design, rows, rules_round=49)
        assert flown["policies"] == [before, test.RULE]
        assert test.RULE == f"pitch:20:cap:89:shield:45:{SHIPPED_GENERALIST}"
        binds = flight_limit(rows, design["name"], 8.0, 45.0)["switch_binds"]
        assert binds == test.binds(design, rows)
        assert sweep_flight(design, rows) == (before if binds else test.RULE)
        lifted += not binds
        kept += binds
    assert (lifted, kept) == (5, 3)
